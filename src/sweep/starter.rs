//! A starter problem for a robot nobody has written one for (`fold-plan init`): the
//! grippers from its SRDF, a home, and a table and garment placed where the robot can fold
//! them, found by a coarse search over placements, each tried with the fold pipeline.
//!
//! The search, in order, stops at the first placement that plans and verifies:
//! garments from the towel down to a napkin (two grippers) or a strip (one); table heights
//! below the arms' shoulders; directions around the robot starting with the one its
//! grippers face at home; distances from the shoulders outwards. Every candidate is first
//! screened by the reach bound and by sampling its start and goal, so most cost a few
//! milliseconds; a plan is tried only where both exist.

use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use crate::fold::{plan_fold, FoldPlanOptions};
use crate::robot::{FkData, FrameId, Geometry, JointKind, Robot, Srdf};
use crate::task::{
    build_path, home_configuration, Corner, Endpoint, FoldSpec, FoldTask, GripperSpec, PathKind,
    RobotSpec, TcpSpec, TOWEL_TOML,
};

/// Settings of [`starter_problem`].
#[derive(Debug, Clone)]
pub struct StarterOptions {
    /// Seed of every planning try.
    pub seed: u64,
    /// Time limit of one planning try, s.
    pub seconds_per_plan: f64,
    /// Stop after this many placements were planned (not merely screened).
    pub max_plans: usize,
}

impl Default for StarterOptions {
    fn default() -> Self {
        StarterOptions {
            seed: 1,
            seconds_per_plan: 10.0,
            max_plans: 40,
        }
    }
}

/// The problem found, and how the search went.
#[derive(Debug, Clone)]
pub struct Starter {
    /// The problem (it plans with `seed`).
    pub spec: FoldSpec,
    /// Placements screened and placements planned.
    pub screened: usize,
    /// Placements the fold pipeline was run on.
    pub planned: usize,
    /// Planning time of the successful try, s.
    pub seconds: f64,
}

/// Why no starter problem came out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StarterError {
    /// The robot's SRDF names no arm to fold with.
    #[error("{0}")]
    NoArms(String),
    /// No home configuration could be found.
    #[error("{0}")]
    NoHome(String),
    /// No placement planned.
    #[error("no placement of a towel, napkin or strip could be folded ({screened} screened, {planned} planned; last: {last})")]
    NoPlacement {
        /// Placements screened.
        screened: usize,
        /// Placements planned.
        planned: usize,
        /// The last failure.
        last: String,
    },
}

/// How the grippers grasp the edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Grasp {
    /// From above, the tool held (follow = 0).
    Pinch,
    /// The towel problem's flat finger under the edge (the tool turns with the cloth).
    Edge,
}

/// One arm to fold with.
struct Arm {
    name: String,
    end_effector: Option<String>,
    frame: FrameId,
    tcp: Option<f64>,
    /// Links below the hand's root (pinch).
    table_links: Vec<String>,
    /// Every link of the hand with geometry (an edge grasp lays the hand on the table).
    hand_links: Vec<String>,
}

/// The arms: the SRDF's end effectors (the deepest one per arm group), else its chain
/// groups' tips; two whose chains share no joint but a torso, or one.
fn arms(robot: &Robot, srdf: &Srdf) -> Result<Vec<Arm>, StarterError> {
    // Depth in the link tree: of two end effectors on one arm (the Panda's flange and its
    // tool centre point), the deeper one is the tool.
    let depth = |f: FrameId| {
        let (mut n, mut l) = (0, f.0);
        while let Some(p) = robot.parent_link(l) {
            n += 1;
            l = p;
        }
        n
    };
    // Two end effectors are on one arm when the joints moving one are a prefix of the
    // joints moving the other.
    let mut by_arm: Vec<(Option<String>, FrameId, Option<String>)> = Vec::new();
    for e in &srdf.end_effectors {
        let chain: Vec<usize> = robot.chain_of(e.parent_link).collect();
        let same_arm = by_arm.iter().position(|o| {
            let other: Vec<usize> = robot.chain_of(o.1).collect();
            other.starts_with(&chain) || chain.starts_with(&other)
        });
        let c = (Some(e.name.clone()), e.parent_link, Some(e.group.clone()));
        match same_arm {
            Some(i) if depth(c.1) > depth(by_arm[i].1) => by_arm[i] = c,
            Some(_) => {}
            None => by_arm.push(c),
        }
    }
    if by_arm.is_empty() {
        for g in srdf.groups.iter().filter(|g| g.chain.is_some()) {
            let tip = g.chain.map(|(_, t)| t).expect("filtered");
            if !by_arm.iter().any(|c| c.1 == tip) {
                by_arm.push((None, tip, None));
            }
        }
    }
    if by_arm.is_empty() {
        return Err(StarterError::NoArms(format!(
            "{} names no end effector and no chain group: give the robot an SRDF with its arms",
            srdf.origin
        )));
    }
    // Two arms whose chains share only a common trunk.
    let chain = |f: FrameId| -> Vec<usize> { robot.chain_of(f).collect() };
    let mut pick = vec![0];
    'outer: for i in 0..by_arm.len() {
        for j in i + 1..by_arm.len() {
            let (a, b) = (chain(by_arm[i].1), chain(by_arm[j].1));
            let shared = a.iter().filter(|q| b.contains(q)).count();
            if a.len() - shared >= 6 && b.len() - shared >= 6 {
                pick = vec![i, j];
                break 'outer;
            }
        }
    }
    let names = ["a", "b"];
    Ok(pick
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let (ee, frame, hand) = &by_arm[i];
            let hand_links: Vec<usize> = hand
                .as_ref()
                .and_then(|h| srdf.group(h))
                .map(|g| g.links.clone())
                .unwrap_or_default();
            Arm {
                name: names[k].to_string(),
                end_effector: ee.clone(),
                frame: *frame,
                tcp: tcp_offset(robot, *frame, &hand_links),
                table_links: contact_links(robot, &hand_links),
                hand_links: hand_links
                    .iter()
                    .filter(|&&l| !robot.links()[l].collision.is_empty())
                    .map(|&l| robot.links()[l].name.clone())
                    .collect(),
            }
        })
        .collect())
}

/// The links of a hand that may touch the table while grasping: every link below the
/// hand's root (fingers, their pads, safety shapes), not the root body itself.
fn contact_links(robot: &Robot, hand: &[usize]) -> Vec<String> {
    let root = hand
        .iter()
        .copied()
        .find(|&l| robot.parent_link(l).is_none_or(|p| !hand.contains(&p)));
    let Some(root) = root else { return Vec::new() };
    let below = |mut l: usize| {
        while let Some(p) = robot.parent_link(l) {
            if p == root {
                return true;
            }
            l = p;
        }
        false
    };
    robot
        .links()
        .iter()
        .enumerate()
        .filter(|(l, link)| *l != root && !link.collision.is_empty() && below(*l))
        .map(|(_, link)| link.name.clone())
        .collect()
}

/// How far along its own z axis the hand's geometry reaches beyond `frame`, less 1 cm (a
/// tool centre point between the fingertips), if that is more than 2 cm: a frame at the
/// wrist flange gets a TCP at the fingers.
fn tcp_offset(robot: &Robot, frame: FrameId, hand: &[usize]) -> Option<f64> {
    let q: Vec<f64> = robot
        .active_joints()
        .map(|j| 0.0_f64.clamp(j.lower, j.upper))
        .collect();
    let mut fk = FkData::new(robot);
    robot.forward_kinematics(&q, &mut fk).ok()?;
    let inv = fk.pose(frame).inverse();
    let mut zmax = f64::NEG_INFINITY;
    for &l in hand {
        let pose = inv * fk.poses[l];
        for c in &robot.links()[l].collision {
            let points: Vec<Point3<f64>> = match &c.geometry {
                Geometry::Mesh(m) => m.hull.iter().copied().collect(),
                Geometry::Box { size } => {
                    let h = size / 2.0;
                    [-1.0, 1.0]
                        .iter()
                        .flat_map(|&sx| {
                            [-1.0, 1.0].iter().flat_map(move |&sy| {
                                [-1.0, 1.0]
                                    .iter()
                                    .map(move |&sz| Point3::new(sx * h.x, sy * h.y, sz * h.z))
                            })
                        })
                        .collect()
                }
                _ => vec![Point3::origin()],
            };
            for p in points {
                zmax = zmax.max((pose * (c.origin * p)).z);
            }
        }
    }
    (zmax > 0.02).then_some(zmax - 0.01)
}

/// The home: the SRDF's "home" state, else the first state that sets every arm joint, else
/// the all-zero configuration if it lies within the limits.
fn home(robot: &Robot, srdf: &Srdf, arms: &[Arm]) -> Result<RobotSpec, StarterError> {
    if srdf.named_state("home").is_some() {
        return Ok(RobotSpec::default());
    }
    let needed: Vec<usize> = arms
        .iter()
        .flat_map(|a| robot.chain_of(a.frame).collect::<Vec<_>>())
        .collect();
    for name in srdf.state_names() {
        let values = srdf.named_state(name).expect("listed");
        if needed.iter().all(|q| values.iter().any(|(i, _)| i == q)) {
            return Ok(RobotSpec {
                home: Some(name.to_string()),
                ..RobotSpec::default()
            });
        }
    }
    // The all-zero configuration if it is within the limits and free; else the freest of
    // seeded random arm configurations (the other joints at zero).
    let allowed = crate::collision::AllowedPairs::from_srdf(srdf, robot);
    let Ok(model) = crate::collision::CollisionModel::new(robot, &allowed, vec![]) else {
        return Err(StarterError::NoHome(
            "the collision model cannot be built".into(),
        ));
    };
    let mut fk = FkData::new(robot);
    let mut scratch = model.scratch();
    let ex = crate::collision::Exceptions::none();
    let zero: Vec<f64> = robot
        .active_joints()
        .map(|j| 0.0_f64.clamp(j.lower, j.upper))
        .collect();
    let free = |q: &[f64], fk: &mut FkData, s: &mut crate::collision::CollisionScratch| {
        robot.forward_kinematics(q, fk).is_ok() && model.is_free(fk, &ex, s)
    };
    let zero_in_limits = robot
        .active_joints()
        .all(|j| j.lower <= 0.0 && 0.0 <= j.upper);
    if zero_in_limits && free(&zero, &mut fk, &mut scratch) {
        return Ok(RobotSpec::default());
    }
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(HOME_SEED);
    let mut best: Option<(f64, Vec<f64>)> = None;
    for _ in 0..HOME_SAMPLES {
        let mut q = zero.clone();
        for &i in &needed {
            let (a, b) = robot
                .active_joints()
                .nth(i)
                .expect("index")
                .sampling_range();
            q[i] = rng.random_range(a..b);
        }
        if !free(&q, &mut fk, &mut scratch) {
            continue;
        }
        let clearance = model.clearance(&fk, &ex, &mut scratch).distance;
        if best.as_ref().is_none_or(|(c, _)| clearance > *c) {
            best = Some((clearance, q));
        }
    }
    if let Some((_, q)) = best {
        let names = robot.joint_names();
        let mut spec = RobotSpec::default();
        for &i in &needed {
            spec.home_joints
                .insert(names[i].to_string(), (q[i] * 1e4).round() / 1e4);
        }
        return Ok(spec);
    }
    Err(StarterError::NoHome(format!(
        "{} has no state that sets every arm joint, and the all-zero configuration is outside the joint limits: add a group_state to the SRDF",
        srdf.origin
    )))
}

/// Start and goal samples a placement must find one valid of before it is planned.
const SCREEN_SAMPLES: usize = 30;

/// Seed and number of the random configurations a home is searched among.
const HOME_SEED: u64 = 7;
const HOME_SAMPLES: usize = 400;

/// A joint both arms' chains share, for the torso relaxation.
fn torso(robot: &Robot, arms: &[Arm]) -> Option<String> {
    if arms.len() < 2 {
        return None;
    }
    let b: Vec<usize> = robot.chain_of(arms[1].frame).collect();
    robot
        .chain_of(arms[0].frame)
        .find(|q| b.contains(q))
        .filter(|&q| {
            robot
                .active_joints()
                .nth(q)
                .is_some_and(|j| j.kind != JointKind::Prismatic)
        })
        .map(|q| robot.joint_names()[q].to_string())
}

/// Searches for a starter problem; see the module doc.
pub fn starter_problem(
    robot: Arc<Robot>,
    srdf: &Srdf,
    opts: &StarterOptions,
) -> Result<Starter, StarterError> {
    let arms = arms(&robot, srdf)?;
    let home_spec = home(&robot, srdf, &arms)?;
    let torso = torso(&robot, &arms);
    let base = FoldSpec::from_toml_str(TOWEL_TOML, "towel").expect("shipped towel parses");
    // Where the arms hang from, and where their grippers point at home.
    let mut fk = FkData::new(&robot);
    let q = home_configuration(&robot, srdf, &home_spec).map_err(StarterError::NoHome)?;
    let _ = robot.forward_kinematics(&q, &mut fk);
    let anchors: Vec<Vector3<f64>> = arms
        .iter()
        .map(|a| {
            robot
                .reach_bound(a.frame)
                .map(|(anchor, _)| fk.pose(anchor).translation.vector)
                .unwrap_or_else(|| fk.pose(a.frame).translation.vector)
        })
        .collect();
    let shoulder = anchors.iter().sum::<Vector3<f64>>() / anchors.len() as f64;
    let tips: Vector3<f64> = arms
        .iter()
        .map(|a| fk.pose(a.frame).translation.vector)
        .sum::<Vector3<f64>>()
        / arms.len() as f64;
    let reference_z = tips.z;
    let front = {
        let d = tips - shoulder;
        if d.x.hypot(d.y) > 1e-3 {
            d.y.atan2(d.x)
        } else {
            0.0
        }
    };
    let garments: Vec<(&str, f64, f64)> = if arms.len() == 2 {
        vec![("towel", 0.59, 0.36), ("napkin", 0.30, 0.20)]
    } else {
        vec![("strip", 0.30, 0.05)]
    };
    let mut screened = 0;
    let mut planned = 0;
    let mut last = String::from("nothing tried");
    let mut candidates = Vec::new();
    // A pinch needs fingers that may touch the table; a hand without them grasps edges.
    let grasps = if arms.iter().any(|a| a.table_links.is_empty()) {
        vec![Grasp::Edge]
    } else {
        vec![Grasp::Pinch, Grasp::Edge]
    };
    let half_pi = std::f64::consts::FRAC_PI_2;
    for &(garment, length, width) in &garments {
        for &grasp in &grasps {
            // The fold away from the robot, then sideways (CloPeMa's towel folds along the
            // robot's front).
            for sideways in [0.0, half_pi, -half_pi] {
                for drop in [0.3, 0.45, 0.6, 0.2, 0.75] {
                    for turn in [0.0, 0.5, -0.5, std::f64::consts::PI] {
                        for lateral in [0.0, 0.4, -0.4] {
                            for step in 0..12 {
                                candidates.push((
                                    garment, length, width, grasp, sideways, drop, turn, lateral,
                                    step,
                                ));
                            }
                        }
                    }
                }
            }
        }
    }
    let mut paths: Vec<(f64, Arc<dyn crate::garment::FoldPath>)> = Vec::new();
    for (garment, length, width, grasp, sideways, drop, turn, lateral, step) in candidates {
        let heading = front + turn;
        // How far the garment reaches towards the robot from its centre.
        let depth = if sideways == 0.0 { length } else { width } / 2.0;
        let distance = 0.15 + 0.05 * step as f64 + depth;
        let mut spec = base.clone();
        spec.name = format!("{}-{garment}", robot.name());
        spec.robot = home_spec.clone();
        // Round to a millimetre and a microradian: the file says what was planned.
        let mm = |v: f64| (v * 1e3).round() / 1e3;
        let heading = (heading * 1e6).round() / 1e6;
        let dir = nalgebra::Vector2::new(heading.cos(), heading.sin());
        let side = nalgebra::Vector2::new(-heading.sin(), heading.cos());
        let c = shoulder.xy() + dir * distance + side * lateral;
        let c = nalgebra::Vector2::new(mm(c.x), mm(c.y));
        let top = mm(reference_z - drop);
        // The table reaches 1 cm behind the garment's near edge and 0.3 m past its far
        // edge, so it keeps clear of the robot behind the garment.
        let fold_yaw = ((heading + sideways) * 1e6).round() / 1e6;
        let (along, across) = (length + 0.32, width + 0.5);
        let behind = if sideways == 0.0 { 0.145 } else { 0.24 };
        let t = c + dir * behind;
        spec.table.centre = [mm(t.x), mm(t.y)];
        spec.table.top_z = top;
        spec.table.thickness = Some(0.03);
        spec.table.size = [mm(along), mm(across)];
        spec.table.yaw = fold_yaw;
        spec.table.legs = None;
        spec.garment.length = length;
        spec.garment.width = width;
        spec.fold.x_f = c.x;
        spec.fold.yaw = fold_yaw;
        spec.fold.offset = 0.0;
        spec.fold.moving_length = None;
        spec.fold.path = PathKind::Physics;
        // The fold frame's origin (x_f, -(near_side + width / 2)) is the garment's
        // centre: put it at c.
        spec.garment.near_side = mm(-c.y - width / 2.0);
        let corners = if arms.len() == 2 {
            vec![Corner::Far, Corner::Near]
        } else {
            vec![Corner::Middle]
        };
        spec.grippers = arms
            .iter()
            .zip(corners)
            .map(|(a, corner)| GripperSpec {
                name: a.name.clone(),
                frame: a
                    .end_effector
                    .is_none()
                    .then(|| robot.frame_name(a.frame).to_string()),
                end_effector: a.end_effector.clone(),
                group: None,
                tcp: a.tcp.map(|z| TcpSpec {
                    xyz: [0.0, 0.0, z],
                    rpy: [0.0; 3],
                }),
                finger_link: None,
                table_links: match grasp {
                    Grasp::Pinch => a.table_links.clone(),
                    Grasp::Edge => a.hand_links.clone(),
                },
                align_rpy: None,
                follow: (grasp == Grasp::Pinch).then_some(0.0),
                corner,
                opening: None,
            })
            .collect();
        match grasp {
            Grasp::Pinch => {
                spec.tool.align_rpy = [0.0, std::f64::consts::PI, 0.0];
                spec.tool.grasp_depth = 0.01;
                spec.tool.approach_gap = 0.02;
                spec.relax.azimuth_half_range = 1.0;
                spec.relax.elevation_half_range = 1.2;
            }
            // The towel problem's own edge grasp (a flat finger under the edge).
            Grasp::Edge => {}
        }
        spec.tool.table_contact_height = 0.08;
        spec.relax.azimuth = true;
        spec.relax.elevation = true;
        spec.relax.torso = torso.is_some();
        spec.relax.torso_joint = torso.clone();
        spec.planner.time_limit = opts.seconds_per_plan;
        spec.planner.seed = opts.seed;
        screened += 1;
        let path = match paths.iter().find(|(l, _)| *l == length) {
            Some((_, p)) => p.clone(),
            None => match build_path(&spec) {
                Ok(p) => {
                    paths.push((length, p.clone()));
                    p
                }
                Err(e) => {
                    last = e.to_string();
                    continue;
                }
            },
        };
        let task = match FoldTask::new(robot.clone(), srdf, spec.clone(), path) {
            Ok(t) => Arc::new(t),
            Err(e) => {
                last = e.to_string();
                continue;
            }
        };
        if let Some(why) = task.unreachable() {
            last = why.to_string();
            continue;
        }
        let seed = opts.seed;
        if task
            .sample_endpoint(Endpoint::GraspStart, SCREEN_SAMPLES, seed)
            .valid
            == 0
            || task
                .sample_endpoint(Endpoint::FoldEnd, SCREEN_SAMPLES, seed)
                .valid
                == 0
        {
            last = format!("{garment} at {distance:.2} m: no valid start or goal");
            continue;
        }
        planned += 1;
        let plan_opts = FoldPlanOptions::from_task(&task);
        match plan_fold(&task, &plan_opts, None) {
            Ok((_, stats, report)) if report.valid => {
                return Ok(Starter {
                    spec,
                    screened,
                    planned,
                    seconds: stats.planning_seconds,
                })
            }
            Ok(_) => last = "a plan failed verify".into(),
            Err(f) => last = f.reason.to_string(),
        }
        if planned >= opts.max_plans {
            break;
        }
    }
    Err(StarterError::NoPlacement {
        screened,
        planned,
        last,
    })
}
