//! Free-space motion of the robot joints (the approach): a straight joint-space segment
//! if it is free, else a seeded RRT-Connect in joint space (LaValle and Kuffner 2000),
//! shortcut and resampled. The virtual coordinates stay at the goal's values.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::follow::segment_collision;
use super::max_abs_diff;
use crate::task::FoldTask;

/// Settings of [`free_motion`].
#[derive(Debug, Clone)]
pub struct FreeOptions {
    pub check_resolution: f64,
    pub max_joint_step: f64,
    pub seed: u64,
    pub iterations: usize,
}

struct Tree {
    nodes: Vec<Vec<f64>>,
    parent: Vec<usize>,
}

impl Tree {
    fn nearest(&self, q: &[f64]) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, n) in self.nodes.iter().enumerate() {
            let d: f64 = n.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }
    fn path_to_root(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = vec![self.nodes[i].clone()];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i].clone());
        }
        out
    }
}

/// A collision-free joint-space path from `from` to `to` (full states; only the robot
/// joints differ), or why none was found.
pub fn free_motion(
    task: &FoldTask,
    from: &[f64],
    to: &[f64],
    opts: &FreeOptions,
) -> Result<Vec<Vec<f64>>, String> {
    let nr = task.robot().dof();
    let free =
        |a: &[f64], b: &[f64]| segment_collision(task, a, b, opts.check_resolution).is_none();
    let path = if free(from, to) {
        vec![from.to_vec(), to.to_vec()]
    } else {
        let (lo, hi) = (task.robot().lower_limits(), task.robot().upper_limits());
        let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
        let step = 0.3;
        let mut a = Tree {
            nodes: vec![from.to_vec()],
            parent: vec![0],
        };
        let mut b = Tree {
            nodes: vec![to.to_vec()],
            parent: vec![0],
        };
        let mut found = None;
        'search: for it in 0..opts.iterations {
            let mut q = to.to_vec();
            for j in 0..nr {
                q[j] = rng.random_range(
                    lo[j].max(-std::f64::consts::PI)..hi[j].min(std::f64::consts::PI),
                );
            }
            let (ta, tb) = if it % 2 == 0 {
                (&mut a, &mut b)
            } else {
                (&mut b, &mut a)
            };
            // Extend ta towards q by one step.
            let near = ta.nearest(&q);
            let base = ta.nodes[near].clone();
            let d = max_abs_diff(&base, &q);
            let mut new = q.clone();
            if d > step {
                for j in 0..nr {
                    new[j] = base[j] + (q[j] - base[j]) * step / d;
                }
            }
            if !free(&base, &new) {
                continue;
            }
            ta.nodes.push(new.clone());
            ta.parent.push(near);
            let ia = ta.nodes.len() - 1;
            // Connect tb to the new node greedily.
            let mut jb = tb.nearest(&new);
            loop {
                let cur = tb.nodes[jb].clone();
                let d = max_abs_diff(&cur, &new);
                let mut nxt = new.clone();
                if d > step {
                    for j in 0..nr {
                        nxt[j] = cur[j] + (new[j] - cur[j]) * step / d;
                    }
                }
                if !free(&cur, &nxt) {
                    break;
                }
                tb.nodes.push(nxt);
                tb.parent.push(jb);
                jb = tb.nodes.len() - 1;
                if d <= step {
                    found = Some((it % 2 == 0, ia, jb));
                    break 'search;
                }
            }
        }
        let Some((a_is_from, ia, jb)) = found else {
            return Err(format!(
                "no collision-free joint-space motion found in {} RRT-Connect iterations",
                opts.iterations
            ));
        };
        let (ifrom, ito) = if a_is_from { (ia, jb) } else { (jb, ia) };
        let mut p = a.path_to_root(ifrom);
        p.reverse();
        let mut tail = b.path_to_root(ito);
        tail.remove(0);
        p.extend(tail);
        shortcut(&p, &free)
    };
    Ok(resample(&path, opts.max_joint_step))
}

fn shortcut(path: &[Vec<f64>], free: &dyn Fn(&[f64], &[f64]) -> bool) -> Vec<Vec<f64>> {
    let mut out = vec![path[0].clone()];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = path.len() - 1;
        while j > i + 1 && !free(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j].clone());
        i = j;
    }
    out
}

/// Inserts states on straight segments so that no joint moves more than `max_step`.
pub fn resample(path: &[Vec<f64>], max_step: f64) -> Vec<Vec<f64>> {
    let mut out = vec![path[0].clone()];
    for w in path.windows(2) {
        let d = max_abs_diff(&w[0], &w[1]);
        let n = ((d / max_step).ceil() as usize).max(1);
        for k in 1..=n {
            let t = k as f64 / n as f64;
            out.push(
                w[0].iter()
                    .zip(&w[1])
                    .map(|(a, b)| a + (b - a) * t)
                    .collect(),
            );
        }
    }
    out
}
