//! Free-space motion of the robot joints (the approach): the straight joint-space segment
//! if it is free, else the generic projection RRT-Connect ([`ProjectionRrt`]; LaValle and
//! Kuffner 2000) on an unconstrained space of the robot joints, shortcut and resampled.
//! Free means free in the task's collision model padded by [`APPROACH_PADDING`] (less
//! where an end state has less clearance). The virtual coordinates stay at the goal's values.

use std::fmt;
use std::sync::Arc;

use crate::collision::PaddingError;
use crate::manifold::{AtlasParams, Unconstrained};
use crate::planner::postprocess::{partial_shortcut, subdivide, thin, Scan};
use crate::planner::{
    Budget, Deadline, Goal, PlanError, PlannerOptions, ProjectionRrt, Space, SpaceError,
};
use crate::task::FoldTask;

use super::validity::FreeInModel;

/// Geodesic step of the approach's RRT-Connect, rad (Euclidean over the robot joints):
/// long, since free space has no curvature to follow and the segment check works at the
/// check resolution anyway. The earlier joint-space RRT stepped 0.3 rad in the max norm;
/// this is the same number in the Euclidean norm, so shorter steps when several joints
/// move (not tuned further).
pub const APPROACH_STEP: f64 = 0.3;

/// Iterations of the approach's RRT-Connect before it gives up (the earlier joint-space
/// RRT's budget; an approach that needs more is a sign of a start that cannot be reached
/// from home, which the next start attempt is better spent on).
pub const APPROACH_ITERATIONS: usize = 2000;

/// Collision padding of the approach, m, where its end states allow it
/// ([`crate::collision::CollisionModel::padded`]: every pair that counts stays at least this far apart). At
/// the check resolution of 0.01 rad a link point 1 m from a moving joint moves 1 cm
/// between check points, so 1 cm of padding at the check points keeps the outer links
/// free between them. Without it an approach passed 8 um from contact at a check point
/// and touched between two of them, which verify at a finer resolution found
/// (tests/fold_range.rs, towel, x_f = 0.26).
pub const APPROACH_PADDING: f64 = 0.01;

/// Partial shortcuts of the approach's corners
/// ([`crate::planner::postprocess::partial_shortcut`]): on the towel at x_f = 0.4 seed 3's
/// approach moved 5.74 rad without them, 5.67 with 50 and 4.77 with 300 (the straight line
/// from home is 4.66 rad); seed 1's 5.18, 4.98 and 4.98.
pub const APPROACH_SHORTCUTS: usize = 300;

/// A partial shortcut of the approach is tried only if it is this fraction shorter than
/// the stretch it replaces.
pub const APPROACH_MIN_GAIN: f64 = 0.02;

/// Settings of [`free_motion`].
#[derive(Debug, Clone)]
pub struct ApproachOptions {
    /// Joint-space resolution of segment collision checks, rad.
    pub check_resolution: f64,
    /// Largest joint step between consecutive states of the result, rad.
    pub max_joint_step: f64,
    /// Seed of the RRT-Connect.
    pub seed: u64,
    /// Iteration budget of the RRT-Connect.
    pub iterations: usize,
    /// When to give up (the time limit of the search the approach is part of).
    pub deadline: Deadline,
}

/// Why no free-space motion was found.
#[derive(Debug, Clone, PartialEq)]
pub enum ApproachFailure {
    /// The joint space could not be set up (bad limits or resolution).
    Space(SpaceError),
    /// The collision model could not be padded.
    Padding(PaddingError),
    /// The planner found no path (or refused the start or goal).
    Planner(PlanError),
}

impl fmt::Display for ApproachFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ApproachFailure::Space(e) => write!(f, "the joint space: {e}"),
            ApproachFailure::Padding(e) => write!(f, "padding the collision model: {e}"),
            ApproachFailure::Planner(e) => write!(f, "no collision-free joint-space motion: {e}"),
        }
    }
}

impl std::error::Error for ApproachFailure {}

/// Bounds of the approach's joint space: the joint limits; a joint without finite limits
/// (continuous) is searched over one turn around zero, widened to hold both ends; a joint
/// the task holds (on no gripper chain, or passive) stays where it is.
fn bounds(task: &FoldTask, from: &[f64], to: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let robot = task.robot();
    let (mut lo, mut hi) = (robot.lower_limits(), robot.upper_limits());
    for &j in task.held_joints() {
        lo[j] = from[j].min(to[j]);
        hi[j] = from[j].max(to[j]);
    }
    for j in 0..lo.len() {
        if !lo[j].is_finite() {
            lo[j] = (-std::f64::consts::PI).min(from[j]).min(to[j]);
        }
        if !hi[j].is_finite() {
            hi[j] = std::f64::consts::PI.max(from[j]).max(to[j]);
        }
    }
    (lo, hi)
}

/// A collision-free joint-space path from `from` to `to` (full states; only the robot
/// joints differ), or why none was found.
pub fn free_motion(
    task: &Arc<FoldTask>,
    from: &[f64],
    to: &[f64],
    opts: &ApproachOptions,
) -> Result<Vec<Vec<f64>>, ApproachFailure> {
    let nr = task.robot().dof();
    let (lower, upper) = bounds(task, from, to);
    let tail: Vec<f64> = to[nr..].to_vec();
    // The padding the end states allow: a padded pair of boxes may be flagged up to
    // sqrt(3) times the padding apart, so an end state with clearance c allows c / sqrt(3).
    let mut ts = task.scratch();
    let root3 = 3f64.sqrt();
    let mut allowed =
        |x: &[f64]| task.clearance_within(x, APPROACH_PADDING * root3, &mut ts) / root3;
    let padding = APPROACH_PADDING.min(allowed(from)).min(allowed(to));
    let model = task
        .collision()
        .padded(padding)
        .map_err(ApproachFailure::Padding)?;
    let validity = FreeInModel {
        task: task.clone(),
        model,
        tail: tail.clone(),
    };
    let space = Space::builder(Arc::new(Unconstrained::new(nr)))
        .bounds(lower, upper)
        .validity(validity)
        .resolution(opts.check_resolution)
        .build()
        .map_err(ApproachFailure::Space)?;
    let (q_from, q_to) = (&from[..nr], &to[..nr]);
    let mut scratch = space.scratch();
    let path = if space.segment_valid(q_from, q_to, &mut scratch) {
        vec![q_from.to_vec(), q_to.to_vec()]
    } else {
        let planner = ProjectionRrt::new(PlannerOptions {
            params: AtlasParams {
                delta: APPROACH_STEP,
                ..AtlasParams::default()
            },
            budget: Budget {
                seconds: opts.deadline.remaining(),
                iterations: opts.iterations,
                ..Budget::default()
            },
            seed: opts.seed,
            densify: false,
            ..PlannerOptions::default()
        });
        let found = planner
            .plan(&space, q_from, &Goal::State(q_to.to_vec()))
            .map_err(ApproachFailure::Planner)?;
        // Past the deadline every segment is refused, so the post-processing ends at once
        // (and the attempt with it).
        // Most segments these ask about cut through an obstacle: checked coarse to fine,
        // they are refused after a few points (the same verdicts as in order).
        let mut free = |a: &[f64], b: &[f64]| {
            !opts.deadline.passed() && space.segment_valid_coarse_first(a, b, &mut scratch)
        };
        let corners = thin(&found.path, Scan::Farthest, &mut free);
        partial_shortcut(
            &space,
            &corners,
            APPROACH_SHORTCUTS,
            APPROACH_MIN_GAIN,
            opts.seed,
            free,
        )
    };
    let path = subdivide(&space, &path, opts.max_joint_step);
    Ok(path
        .into_iter()
        .map(|mut q| {
            q.extend_from_slice(&tail);
            q
        })
        .collect())
}
