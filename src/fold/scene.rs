//! A plan as a 3D scene, for the plan viewer (`fold-plan --html`): the robot's collision
//! geometry, the pose of every link that carries some at every state, the table, both
//! gripper paths and the garment's shape along the plan. Plain data (serde), in the
//! robot's root frame, SI units; the viewer interpolates between states.

use serde::Serialize;

use super::plan::Plan;
use crate::collision::TriangleMesh;
use crate::robot::{FkData, RobotError};
use crate::task::FoldTask;

/// Samples of the garment polyline per state: the fixed part and the held part get
/// [`GARMENT_POINTS`] / 2 each.
pub const GARMENT_POINTS: usize = 96;

/// A mesh, flattened for the viewer.
#[derive(Debug, Clone, Serialize)]
pub struct SceneMesh {
    /// Index into [`Scene::links`] for a robot body; `None` for an environment object.
    pub link: Option<usize>,
    /// The object's name (the link's, or the environment object's).
    pub name: String,
    /// x, y, z of each vertex (the link frame for a body, the root frame otherwise), m.
    pub positions: Vec<f32>,
    /// Three vertex indices per triangle.
    pub indices: Vec<u32>,
}

/// The states of one step: `from..to`.
#[derive(Debug, Clone, Serialize)]
pub struct StepSpan {
    /// The step's name.
    pub name: &'static str,
    /// First state.
    pub from: usize,
    /// One past the last state.
    pub to: usize,
}

/// One gripper's tool centre point at every state.
#[derive(Debug, Clone, Serialize)]
pub struct GripperTrack {
    /// The gripper's name.
    pub name: String,
    /// Position in the root frame at each state, m.
    pub path: Vec<[f32; 3]>,
}

/// The garment at every state, as a polyline in the fold plane swept across its width.
#[derive(Debug, Clone, Serialize)]
pub struct GarmentTrack {
    /// The fold frame in the root frame: x, y, z, then the quaternion qx, qy, qz, qw.
    pub fold_frame: [f64; 7],
    /// Garment width (across the fold plane), m.
    pub width: f64,
    /// Samples per polyline.
    pub points: usize,
    /// The first `fixed_points` samples are the part that stays on the table, the rest
    /// the held part.
    pub fixed_points: usize,
    /// Where the shape comes from: "equilibrium" (the physics model's solved strip) or
    /// "chord" (the held part drawn straight from the folding line to the edge).
    pub shape: &'static str,
    /// Per state: x0, z0, x1, z1, ... in the fold plane (origin on the folding line), m.
    pub frames: Vec<Vec<f32>>,
    /// A fold sequence's later folds: from state `from` on, the polylines lie in that
    /// fold's frame and the strip has its width (empty for a single fold).
    pub later: Vec<GarmentSegment>,
}

/// Where a later fold of a sequence takes over the garment track.
#[derive(Debug, Clone, Serialize)]
pub struct GarmentSegment {
    /// Its first state.
    pub from: usize,
    /// Its fold frame in the root frame: x, y, z, qx, qy, qz, qw.
    pub fold_frame: [f64; 7],
    /// Its strip's width, m.
    pub width: f64,
}

/// A plan as a scene.
#[derive(Debug, Clone, Serialize)]
pub struct Scene {
    /// A heading for the viewer.
    pub title: String,
    /// A line under it.
    pub summary: String,
    /// Names of the links that carry collision geometry (the ones that are drawn).
    pub links: Vec<String>,
    /// The robot's collision bodies, each in its link's frame.
    pub bodies: Vec<SceneMesh>,
    /// The environment (the table and fixed objects), in the root frame.
    pub env: Vec<SceneMesh>,
    /// Time of each state, s (the state index times 0.02 s for a plan that is not timed).
    pub times: Vec<f64>,
    /// The steps as state ranges.
    pub steps: Vec<StepSpan>,
    /// Per state: x, y, z, qx, qy, qz, qw of each link of [`Scene::links`], concatenated.
    pub poses: Vec<Vec<f32>>,
    /// The grippers' tool centre points.
    pub grippers: Vec<GripperTrack>,
    /// The garment.
    pub garment: GarmentTrack,
}

fn flat(m: &TriangleMesh) -> (Vec<f32>, Vec<u32>) {
    (
        m.vertices
            .iter()
            .flat_map(|v| [v.x as f32, v.y as f32, v.z as f32])
            .collect(),
        m.triangles.iter().flatten().copied().collect(),
    )
}

/// A polyline in the fold plane, (x, z).
type Polyline = Vec<(f64, f64)>;

/// `n` points at equal arc length along `pts` (both ends included).
fn resample(pts: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    let mut cum = vec![0.0];
    for w in pts.windows(2) {
        let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
        cum.push(cum.last().copied().unwrap_or(0.0) + d);
    }
    let total = cum.last().copied().unwrap_or(0.0);
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let s = total * k as f64 / (n - 1).max(1) as f64;
        while j + 2 < cum.len() && cum[j + 1] < s {
            j += 1;
        }
        if pts.len() < 2 {
            out.push(pts.first().copied().unwrap_or((0.0, 0.0)));
            continue;
        }
        let span = cum[j + 1] - cum[j];
        let f = if span > 0.0 {
            ((s - cum[j]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (a, b) = (pts[j], pts[j + 1]);
        out.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
    }
    out
}

/// `pts` cut at arc length `s` into the part before and the part after (the cut point in
/// both).
fn split_at(pts: &[(f64, f64)], s: f64) -> (Polyline, Polyline) {
    let mut before = vec![pts[0]];
    let mut acc = 0.0;
    for (i, w) in pts.windows(2).enumerate() {
        let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
        if acc + d >= s {
            let f = if d > 0.0 { (s - acc) / d } else { 0.0 };
            let cut = (
                w[0].0 + f * (w[1].0 - w[0].0),
                w[0].1 + f * (w[1].1 - w[0].1),
            );
            before.push(cut);
            let mut after = vec![cut];
            after.extend_from_slice(&pts[i + 1..]);
            return (before, after);
        }
        acc += d;
        before.push(w[1]);
    }
    let end = *pts.last().expect("not empty");
    (before, vec![end, end])
}

/// The scene of `plan` on `task`, with the given heading and summary line. Fails only if
/// a state does not fit the task's robot.
pub fn scene(
    task: &FoldTask,
    plan: &Plan,
    title: String,
    summary: String,
) -> Result<Scene, RobotError> {
    sequence_scene(&[(task, 0..plan.states.len())], plan, title, summary)
}

fn frame_of(task: &FoldTask) -> [f64; 7] {
    let w = task.geometry().pose_world_fold;
    let (t, r) = (w.translation.vector, w.rotation.quaternion().coords);
    [t.x, t.y, t.z, r.x, r.y, r.z, r.w]
}

/// The scene of a fold sequence's joined `plan`: `folds` gives each fold's task and its
/// states (in order, covering the plan); the robot and table are the first task's, each
/// state's garment is its fold's strip in its fold's frame.
pub fn sequence_scene(
    folds: &[(&FoldTask, std::ops::Range<usize>)],
    plan: &Plan,
    title: String,
    summary: String,
) -> Result<Scene, RobotError> {
    let task = folds[0].0;
    let robot = task.robot();
    let model = task.collision();
    let bodies_raw = model.body_meshes();
    let mut drawn: Vec<usize> = Vec::new();
    for (l, _) in &bodies_raw {
        if !drawn.contains(l) {
            drawn.push(*l);
        }
    }
    let links: Vec<String> = drawn
        .iter()
        .map(|&l| robot.links()[l].name.clone())
        .collect();
    let bodies = bodies_raw
        .iter()
        .map(|(l, m)| {
            let (positions, indices) = flat(m);
            SceneMesh {
                link: drawn.iter().position(|d| d == l),
                name: robot.links()[*l].name.clone(),
                positions,
                indices,
            }
        })
        .collect();
    let env = model
        .env_meshes()
        .iter()
        .map(|(name, m)| {
            let (positions, indices) = flat(m);
            SceneMesh {
                link: None,
                name: name.clone(),
                positions,
                indices,
            }
        })
        .collect();

    let timed = plan.duration() > 0.0;
    let times: Vec<f64> = plan
        .states
        .iter()
        .enumerate()
        .map(|(i, s)| if timed { s.t } else { 0.02 * i as f64 })
        .collect();
    let mut steps: Vec<StepSpan> = Vec::new();
    for (i, s) in plan.states.iter().enumerate() {
        match steps.last_mut() {
            Some(last) if last.name == s.step.name() => last.to = i + 1,
            _ => steps.push(StepSpan {
                name: s.step.name(),
                from: i,
                to: i + 1,
            }),
        }
    }

    let nr = robot.dof();
    let frames = task.gripper_frames();
    let mut fk = FkData::new(robot);
    let mut poses = Vec::with_capacity(plan.states.len());
    let mut paths: Vec<Vec<[f32; 3]>> = vec![Vec::new(); frames.len()];
    let nf = GARMENT_POINTS / 2;
    let mut garment_frames = Vec::with_capacity(plan.states.len());
    let mut shape_kind = "chord";
    let ip = task.fold_index();
    for (i, s) in plan.states.iter().enumerate() {
        let this = folds
            .iter()
            .find(|(_, r)| r.contains(&i))
            .or(folds.last())
            .map_or(task, |f| f.0);
        let spec = this.spec();
        let fixed = spec.garment.length - spec.moving_length();
        let path = this.path();
        let q = s.x.get(..nr).ok_or(RobotError::JointCount {
            expected: nr,
            got: s.x.len(),
        })?;
        robot.forward_kinematics(q, &mut fk)?;
        let mut row = Vec::with_capacity(7 * drawn.len());
        for &l in &drawn {
            let pose = &fk.poses[l];
            let t = pose.translation.vector;
            let r = pose.rotation.quaternion().coords;
            row.extend([t.x, t.y, t.z, r.x, r.y, r.z, r.w].map(|v| v as f32));
        }
        poses.push(row);
        for (k, (_, f)) in frames.iter().enumerate() {
            let p = fk.pose(*f).translation.vector;
            paths[k].push([p.x as f32, p.y as f32, p.z as f32]);
        }
        let p = s.x.get(ip).copied().unwrap_or(0.0).clamp(0.0, 1.0);
        let polyline = match path.garment_shape(p) {
            Some(pts) if pts.len() >= 2 => {
                shape_kind = "equilibrium";
                pts
            }
            _ => {
                let e = path.pose(p);
                vec![(fixed, 0.0), (0.0, 0.0), (e.x, e.z)]
            }
        };
        let (a, b) = split_at(&polyline, fixed);
        let mut row = Vec::with_capacity(2 * GARMENT_POINTS);
        for (x, z) in resample(&a, nf)
            .into_iter()
            .chain(resample(&b, GARMENT_POINTS - nf))
        {
            row.extend([x as f32, z as f32]);
        }
        garment_frames.push(row);
    }
    let grippers = frames
        .iter()
        .zip(paths)
        .map(|((name, _), path)| GripperTrack {
            name: name.clone(),
            path,
        })
        .collect();
    Ok(Scene {
        title,
        summary,
        links,
        bodies,
        env,
        times,
        steps,
        poses,
        grippers,
        garment: GarmentTrack {
            fold_frame: frame_of(task),
            width: task.spec().garment.width,
            points: GARMENT_POINTS,
            fixed_points: nf,
            shape: shape_kind,
            frames: garment_frames,
            later: folds[1..]
                .iter()
                .map(|(t, r)| GarmentSegment {
                    from: r.start,
                    fold_frame: frame_of(t),
                    width: t.spec().garment.width,
                })
                .collect(),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resampling_keeps_the_ends_and_spaces_evenly() {
        let pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 3.0)];
        let r = resample(&pts, 5);
        assert_eq!(r.len(), 5);
        assert_eq!(r[0], (0.0, 0.0));
        assert!((r[4].0 - 1.0).abs() < 1e-12 && (r[4].1 - 3.0).abs() < 1e-12);
        // Total length 4: samples every 1 m along the polyline.
        assert!(
            (r[1].0 - 1.0).abs() < 1e-12 && r[1].1.abs() < 1e-12,
            "{:?}",
            r[1]
        );
        assert!((r[2].1 - 1.0).abs() < 1e-12, "{:?}", r[2]);
        let (a, b) = split_at(&pts, 0.5);
        assert_eq!(a, vec![(0.0, 0.0), (0.5, 0.0)]);
        assert_eq!(b, vec![(0.5, 0.0), (1.0, 0.0), (1.0, 3.0)]);
    }
}
