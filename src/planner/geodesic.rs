//! The projected geodesic step of the state space (OMPL keeps it in
//! `ProjectedStateSpace`, not in a planner): a step of at most delta from a state towards a
//! target, projected onto the manifold, and a whole projected geodesic between two states.
//! Planners extend with it and post-processing shortcuts with it.
use super::space::{Space, SpaceScratch};
use crate::manifold::{project, Constraint, ProjectOptions, ProjectScratch};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// A target uniform in the bounds (clamped to +-1e6), locked coordinates at their value.
pub fn sample_bounds(space: &Space, rng: &mut ChaCha8Rng, out: &mut [f64]) {
    let (lo, hi) = (space.lower(), space.upper());
    for i in 0..out.len() {
        let (l, h) = (lo[i].max(-1e6), hi[i].min(1e6));
        out[i] = if h > l { rng.random_range(l..h) } else { l };
    }
    for &(i, v) in space.locks() {
        out[i] = v;
    }
}

/// Euclidean distance of two states (ambient coordinates, as given).
pub fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Buffers of [`geodesic_step`] and [`projected_geodesic`].
pub struct StepScratch {
    project: ProjectScratch,
    opts: ProjectOptions,
    space: SpaceScratch,
}

impl StepScratch {
    /// Buffers for `space`.
    pub fn new(space: &Space) -> Self {
        let n = space.dim();
        let m = space.constraint().codim() + space.locks().len();
        Self {
            project: ProjectScratch::new(n, m),
            opts: ProjectOptions {
                tolerance: space.tolerance(),
                ..Default::default()
            },
            space: space.scratch(),
        }
    }
}

/// One projected step of length <= delta from `x` towards `target` (both
/// unwrapped consistently) into `out`. Returns the step length if the projection
/// converged, the step is at most lambda * delta, and it brings the point closer
/// to the target; validity is not checked here.
pub fn geodesic_step(
    system: &dyn Constraint,
    x: &[f64],
    target: &[f64],
    delta: f64,
    lambda: f64,
    out: &mut [f64],
    s: &mut StepScratch,
) -> Option<f64> {
    let d = dist(x, target);
    if d < 1e-12 {
        return None;
    }
    let t = (delta / d).min(1.0);
    for i in 0..x.len() {
        out[i] = x[i] + t * (target[i] - x[i]);
    }
    if !project(system, out, &s.opts, &mut s.project).converged() {
        return None;
    }
    let step = dist(x, out);
    if !(step > 1e-12 && step <= lambda * delta) {
        return None;
    }
    if dist(out, target) >= d {
        return None;
    }
    Some(step)
}

/// A projected geodesic from `a` to `b` in path order (monotone coordinates must
/// not decrease), checked state by state and segment by segment. Returns the
/// states after `a` up to and including `b`, or None if blocked.
pub fn projected_geodesic(
    space: &Space,
    system: &dyn Constraint,
    a: &[f64],
    b: &[f64],
    delta: f64,
    lambda: f64,
    s: &mut StepScratch,
) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let mut target = vec![0.0; n];
    space.unwrap_near(a, b, &mut target);
    let limit = lambda * dist(a, &target);
    let mut x = a.to_vec();
    let mut y = vec![0.0; n];
    let mut out = Vec::new();
    let mut travelled = 0.0;
    loop {
        if dist(&x, &target) <= delta {
            if space.monotone_ok(&x, &target, true)
                && space.segment_valid(&x, &target, &mut s.space)
            {
                out.push(b.to_vec());
                return Some(out);
            }
            return None;
        }
        let step = geodesic_step(system, &x, &target, delta, lambda, &mut y, s)?;
        travelled += step;
        if travelled > limit
            || !space.state_ok(&y, &mut s.space)
            || !space.monotone_ok(&x, &y, true)
            || !space.segment_valid(&x, &y, &mut s.space)
        {
            return None;
        }
        out.push(y.clone());
        std::mem::swap(&mut x, &mut y);
    }
}
