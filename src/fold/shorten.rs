//! Shortcuts of a closed-chain step on its manifold (the random shortcutting of Geraerts
//! and Overmars, "Creating high-quality paths for motion planning", IJRR 26(8), 2007, on a
//! constraint manifold as in OMPL's constrained path simplification): two states of the
//! step are joined by the straight line between them, sampled at the joint step and each
//! sample projected back onto the step's manifold with the step's locks and the progress
//! coordinate (interpolated, so it stays monotone) held. The new stretch replaces the old
//! one if every projected state is in range and free of collisions, no joint jumps between
//! neighbours, and it is shorter in joint space. The segments between the new states are
//! left to the timing, which verifies its samples and adds these states back as knots where
//! a check fails.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::manifold::{project, Fixed, ProjectOptions, ProjectScratch};
use crate::planner::geodesic::dist;
use crate::planner::max_abs_diff;
use crate::task::{FoldTask, StepKind};

/// How hard to try.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortenOptions {
    /// Shortcut attempts.
    pub attempts: usize,
    /// Largest joint move between the states of a shortcut, rad.
    pub max_joint_step: f64,
    /// Seed of the choice of the states joined.
    pub seed: u64,
}

/// A shortcut is tried only if its chord is this fraction shorter than the stretch it
/// would replace.
const MIN_GAIN: f64 = 0.02;

/// Length of a path in the robot joints (the first `nr` coordinates).
fn joint_length(path: &[Vec<f64>], nr: usize) -> f64 {
    path.windows(2)
        .map(|w| dist(&w[0][..nr], &w[1][..nr]))
        .sum()
}

/// The states of step `kind`, shortened by up to `opts.attempts` shortcuts; the first and
/// last state stay.
pub fn shorten_step(
    task: &FoldTask,
    kind: StepKind,
    states: Vec<Vec<f64>>,
    opts: &ShortenOptions,
) -> Vec<Vec<f64>> {
    let step = task.step(kind);
    if !step.closed || states.len() < 3 {
        return states;
    }
    let nr = task.robot().dof();
    let mut held = step.lock_values(&states[0]);
    held.extend(step.progress.map(|p| (p, 0.0)));
    // One reduced constraint for every projection; the progress value moves per sample.
    let mut c = Fixed::new(task, &held);
    let mut ps = ProjectScratch::for_constraint(&c);
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut scratch = task.scratch();
    let mut path = states;
    let popts = ProjectOptions {
        tolerance: 1e-10,
        ..ProjectOptions::default()
    };
    for _ in 0..opts.attempts {
        let n = path.len();
        if n < 3 {
            break;
        }
        let mut i = rng.random_range(0..n);
        let mut j = rng.random_range(0..n);
        if i > j {
            std::mem::swap(&mut i, &mut j);
        }
        if j < i + 2 {
            continue;
        }
        let (a, b) = (&path[i], &path[j]);
        // The projected line is at least as long as the chord: no gain, no try.
        let before = joint_length(&path[i..=j], nr);
        if dist(&a[..nr], &b[..nr]) >= before * (1.0 - MIN_GAIN) {
            continue;
        }
        let count = (max_abs_diff(&a[..nr], &b[..nr]) / opts.max_joint_step).ceil() as usize;
        let count = count.max(1);
        let mut stretch: Vec<Vec<f64>> = Vec::with_capacity(count);
        let mut ok = true;
        for k in 1..count {
            let u = k as f64 / count as f64;
            let mut z: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + u * (y - x)).collect();
            // The locks come back with the expansion; the progress is held where it is.
            if let Some(p) = step.progress {
                c.hold(p, z[p]);
            }
            let mut zr = c.reduce(&z);
            if !project(&c, &mut zr, &popts, &mut ps).converged() {
                ok = false;
                break;
            }
            c.expand(&zr, &mut z);
            let prev = stretch.last().unwrap_or(a);
            if task.range_violation(step, &z).is_some()
                || max_abs_diff(&prev[..nr], &z[..nr]) > 2.0 * opts.max_joint_step
            {
                ok = false;
                break;
            }
            stretch.push(z);
        }
        let last = stretch.last().unwrap_or(a);
        // Collisions last: the costliest check, on a stretch that is otherwise good.
        if !ok
            || max_abs_diff(&last[..nr], &b[..nr]) > 2.0 * opts.max_joint_step
            || !stretch.iter().all(|z| task.collision_free(z, &mut scratch))
        {
            continue;
        }
        let after = match (stretch.first(), stretch.last()) {
            (Some(first), Some(last)) => {
                dist(&a[..nr], &first[..nr])
                    + joint_length(&stretch, nr)
                    + dist(&last[..nr], &b[..nr])
            }
            _ => dist(&a[..nr], &b[..nr]),
        };
        if after < before {
            path.splice(i + 1..j, stretch);
        }
    }
    path
}
