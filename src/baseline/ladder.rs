//! One arm's ladder graph: IK branches at every path point, edges with bounded joint
//! jumps and collision-free segments, and the shortest joint-space path through it by
//! dynamic programming.

use std::fmt;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::candidates::ArmVirtual;
use super::context::{Ctx, Pair};
use crate::robot::ik::{fixed_arm_seeds, joint_distance, solve_arm_ik_matrix, IkScratch, IkStop};

/// The ladder checks its edges at twice verify's resolution: a cheap screen (the combined
/// path is checked again at verify's resolution before it is accepted).
pub const LADDER_RESOLUTION_FACTOR: f64 = 2.0;

/// A surviving arm path: joint values per path point.
#[derive(Debug, Clone)]
pub struct ArmPath {
    /// The virtual joints it was laddered for.
    pub virt: ArmVirtual,
    /// Arm joint values per path point.
    pub q: Vec<Vec<f64>>,
}

/// Why an arm's ladder ended at a path point.
#[derive(Debug, Clone, PartialEq)]
pub enum ArmStop {
    /// No IK solution there (from any seed).
    NoIk,
    /// Solutions, but none within the joint jump (rad) of the previous layer's.
    JointJump(f64),
    /// Every solution, or every edge to it, collides (the last pair found).
    Collision(Pair),
    /// The time limit or a cancel.
    Stopped,
    /// IK solutions, every one colliding (a reach map's verdict, which keeps no pair).
    AllColliding,
    /// The start branch asked for (first) does not exist (their number second).
    NoStart(usize, usize),
}

impl ArmStop {
    /// The kind of stop without its data (the key under which drops are counted).
    pub fn kind(&self) -> String {
        match self {
            ArmStop::Collision((a, _)) => format!("collision {a}"),
            other => other.to_string(),
        }
    }
}

impl fmt::Display for ArmStop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ArmStop::NoIk => f.write_str("no IK solution"),
            ArmStop::JointJump(limit) => write!(f, "joint jump above {limit} rad"),
            ArmStop::Collision((a, b)) => write!(f, "collision {a} <-> {b}"),
            ArmStop::Stopped => f.write_str("stopped: time limit or cancel"),
            ArmStop::AllColliding => f.write_str("every IK solution collides"),
            ArmStop::NoStart(b, n) => write!(f, "no start branch {b} (of {n})"),
        }
    }
}

/// Why an arm candidate failed, and where.
#[derive(Debug, Clone)]
pub struct ArmFail {
    /// The path point where it failed.
    pub at: usize,
    /// How far its ladder got (0 for a pre-screen failure).
    pub reached: usize,
    /// Why.
    pub why: ArmStop,
}

/// The ladder of one arm and candidate: IK branches at every path point, edges with
/// bounded joint jumps and collision-free segments, the shortest joint-space path.
/// `torso` holds the torso angle at every path point (a constant, or a profile), `virt`
/// the arm's virtual joints. `start` restricts the path to one branch of the first
/// layer (by index), so that a caller can try the others.
#[allow(clippy::too_many_arguments)]
pub(crate) fn arm_ladder(
    ctx: &Ctx,
    k: usize,
    torso: &[f64],
    virt: &ArmVirtual,
    placed: &[ArmPath],
    rng_seed: u64,
    start: Option<usize>,
    s: &mut IkScratch,
) -> Result<Laddered, ArmFail> {
    let robot = ctx.task.robot();
    let arm = &ctx.arms[k];
    let opts = ctx.opts;
    let n = ctx.points.len();
    debug_assert_eq!(torso.len(), n);
    let mut q = ctx.task.home().to_vec();
    // The robot's joints at home with the torso at path point i.
    let mut base = q.clone();
    let set_base = |base: &mut Vec<f64>, i: usize| {
        if let Some(t) = ctx.torso {
            base[t] = torso[i];
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(rng_seed);
    let solve = |q: &mut Vec<f64>, i: usize, s: &mut IkScratch| -> bool {
        let (pos, rot) = ctx.target(k, virt.azimuth, virt.elevation[i], ctx.points[i]);
        solve_arm_ik_matrix(robot, arm, &pos, &rot, q, &opts.solve, s) == IkStop::Converged
    };
    let random_arm = |rng: &mut ChaCha8Rng| -> Vec<f64> {
        let (lo, hi) = arm.limits();
        (0..arm.dof())
            .map(|i| rng.random_range(lo[i]..hi[i]))
            .collect()
    };
    // Pre-screen: an IK solution must exist at the ends of the fold and of the release.
    set_base(&mut base, 0);
    let mut screen_seeds = fixed_arm_seeds(arm, &base);
    for _ in 0..opts.start_seeds {
        screen_seeds.push(random_arm(&mut rng));
    }
    for i in [
        ctx.points
            .iter()
            .rposition(|p| p.phase == 1)
            .unwrap_or(n - 1),
        n - 1,
    ] {
        set_base(&mut base, i);
        let ok = screen_seeds.iter().any(|sd| {
            q.copy_from_slice(&base);
            arm.set(&mut q, sd);
            solve(&mut q, i, s)
        });
        if !ok {
            return Err(ArmFail {
                at: i,
                reached: 0,
                why: ArmStop::NoIk,
            });
        }
    }
    // Layers: (joint values, cost, back pointer).
    let mut layers: Vec<Vec<(Vec<f64>, f64, usize)>> = Vec::with_capacity(n);
    let mut first = Vec::new();
    set_base(&mut base, 0);
    let mut seeds = fixed_arm_seeds(arm, &base);
    for _ in 0..opts.start_seeds {
        seeds.push(random_arm(&mut rng));
    }
    let mut last_why = ArmStop::NoIk;
    for sd in &seeds {
        q.copy_from_slice(&base);
        arm.set(&mut q, sd);
        if !solve(&mut q, 0, s) {
            continue;
        }
        let v = arm.get(&q);
        if first
            .iter()
            .any(|(o, _, _): &(Vec<f64>, f64, usize)| joint_distance(o, &v) <= opts.distinct)
        {
            continue;
        }
        let x = ctx.arm_state(k, torso[0], &v, virt, 0, placed);
        if let Some(pair) = ctx.arm_collision(k, &x) {
            last_why = ArmStop::Collision(pair);
            continue;
        }
        first.push((v, 0.0, 0));
    }
    if first.is_empty() {
        return Err(ArmFail {
            at: 0,
            reached: 0,
            why: last_why,
        });
    }
    first.truncate(opts.max_branches);
    let starts = first.len();
    if let Some(b) = start {
        if b >= starts {
            return Err(ArmFail {
                at: 0,
                reached: 0,
                why: ArmStop::NoStart(b, starts),
            });
        }
        first = vec![first.swap_remove(b)];
    }
    layers.push(first);
    for i in 1..n {
        if i % 32 == 0 && ctx.stop().is_some() {
            return Err(ArmFail {
                at: i,
                reached: i,
                why: ArmStop::Stopped,
            });
        }
        set_base(&mut base, i);
        let prev = &layers[i - 1];
        let mut found: Vec<Vec<f64>> = Vec::new();
        let mut try_seed = |sd: &[f64], s: &mut IkScratch| {
            q.copy_from_slice(&base);
            arm.set(&mut q, sd);
            if solve(&mut q, i, s) {
                let v = arm.get(&q);
                if found.iter().all(|o| joint_distance(o, &v) > opts.distinct) {
                    found.push(v);
                }
            }
        };
        for (pq, _, _) in prev {
            try_seed(pq, s);
        }
        for _ in 0..opts.seeds_per_step {
            let sd = random_arm(&mut rng);
            try_seed(&sd, s);
        }
        let mut layer = Vec::new();
        let mut why = if found.is_empty() {
            ArmStop::NoIk
        } else {
            ArmStop::JointJump(opts.max_joint_jump)
        };
        for v in found {
            let mut preds: Vec<(f64, usize)> = prev
                .iter()
                .enumerate()
                .filter(|(_, (pq, _, _))| joint_distance(pq, &v) <= opts.max_joint_jump)
                .map(|(j, (pq, c, _))| {
                    let d: f64 = pq.iter().zip(&v).map(|(a, b)| (a - b) * (a - b)).sum();
                    (c + d.sqrt(), j)
                })
                .collect();
            if preds.is_empty() {
                continue;
            }
            let x = ctx.arm_state(k, torso[i], &v, virt, i, placed);
            if let Some(pair) = ctx.arm_collision(k, &x) {
                why = ArmStop::Collision(pair);
                continue;
            }
            preds.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (c, j) in preds {
                let xa = ctx.arm_state(k, torso[i - 1], &prev[j].0, virt, i - 1, placed);
                let seg =
                    ctx.segment_check(&xa, &x, LADDER_RESOLUTION_FACTOR * ctx.resolution, |z| {
                        ctx.arm_collision(k, z)
                    });
                match seg {
                    None => {
                        layer.push((v, c, j));
                        break;
                    }
                    Some(pair) => why = ArmStop::Collision(pair),
                }
            }
        }
        if layer.is_empty() {
            return Err(ArmFail {
                at: i,
                reached: i,
                why,
            });
        }
        layer.sort_by(|a, b| a.1.total_cmp(&b.1));
        layer.truncate(opts.max_branches);
        layers.push(layer);
    }
    // Back-track the cheapest path, and the start branch it came from.
    let last = &layers[n - 1];
    let mut j = (0..last.len())
        .min_by(|&a, &b| last[a].1.total_cmp(&last[b].1))
        .unwrap_or(0);
    let mut out = vec![Vec::new(); n];
    for i in (0..n).rev() {
        out[i] = layers[i][j].0.clone();
        j = layers[i][j].2;
    }
    Ok(Laddered {
        path: ArmPath {
            virt: virt.clone(),
            q: out,
        },
        start: start.unwrap_or(j),
        starts,
    })
}

/// A ladder's result: the path, which of the first layer's branches it starts on, and
/// how many there were.
pub(crate) struct Laddered {
    pub path: ArmPath,
    pub start: usize,
    pub starts: usize,
}
