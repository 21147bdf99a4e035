//! Post-processing that keeps a path on the manifold: shortcutting with
//! projected interpolation, refinement to a maximum joint step (and to the
//! constraint tolerance along straight segments), and time scaling under joint
//! velocity limits.
use super::geodesic::{projected_geodesic, StepScratch};
use super::motion::SegmentWalk;
use super::space::Space;
use super::space::SpaceScratch;
use crate::manifold::{project, Constraint, ProjectOptions, ProjectScratch, WithLocks, Workspace};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why post-processing could not keep the path valid.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PostError {
    /// A midpoint could not be projected onto the manifold.
    #[error("segment {segment}: the midpoint does not project onto the manifold.")]
    Projection {
        /// Segment index in the input path.
        segment: usize,
    },
    /// A projected midpoint is invalid, out of range, or breaks monotonicity.
    #[error("segment {segment}: the projected midpoint is invalid or not monotone.")]
    InvalidMidpoint {
        /// Segment index in the input path.
        segment: usize,
    },
    /// Bisection did not meet the step or tolerance within 20 levels.
    #[error("segment {segment}: refinement did not converge within 20 bisections.")]
    TooDeep {
        /// Segment index in the input path.
        segment: usize,
    },
    /// A velocity limit is not positive or has the wrong length.
    #[error("velocity limits must be {dim} positive numbers.")]
    BadLimits {
        /// Ambient dimension.
        dim: usize,
    },
}

fn residual(c: &dyn Constraint, x: &[f64], f: &mut [f64], ws: &mut Workspace) -> f64 {
    c.eval(x, f, ws);
    f.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Reusable buffers of [`refine`]; planners use it to validate each step with
/// the same midpoints the final refinement will insert.
pub struct Refiner<'a> {
    space: &'a Space,
    system: WithLocks<'a>,
    system_mono: WithLocks<'a>,
    ps: ProjectScratch,
    ps_mono: ProjectScratch,
    popts: ProjectOptions,
    f: Vec<f64>,
    buf: Vec<f64>,
    walk: SegmentWalk,
    /// The user constraint's workspace.
    ws: Workspace,
    scratch: SpaceScratch,
    max_step: Option<f64>,
    /// A midpoint buffer per depth of the bisection.
    mids: Vec<Vec<f64>>,
    /// Whether a planner's edges are judged by [`Refiner::segment_plausible`] (set by
    /// [`Refiner::deferring`]) rather than [`Refiner::segment_ok`].
    defer: bool,
}

impl<'a> Refiner<'a> {
    /// Buffers for `space`; `max_step` as in [`refine`].
    pub fn new(space: &'a Space, max_step: Option<f64>) -> Self {
        let system = space.system();
        let (n, m) = (space.dim(), system.codim());
        let mut locks = space.locks().to_vec();
        locks.extend(space.monotone().iter().map(|&i| (i, 0.0)));
        Refiner {
            space,
            system,
            system_mono: WithLocks::new(space.constraint(), &locks),
            ps: ProjectScratch::new(n, m),
            ps_mono: ProjectScratch::new(n, m + space.monotone().len()),
            popts: ProjectOptions {
                tolerance: 0.5 * space.tolerance(),
                ..Default::default()
            },
            f: vec![0.0; space.constraint().codim()],
            buf: vec![0.0; n],
            walk: SegmentWalk::new(n),
            ws: space.constraint().workspace(),
            scratch: space.scratch(),
            max_step,
            mids: Vec::new(),
            defer: false,
        }
    }

    /// This refiner, judging a planner's edges by
    /// [`Refiner::segment_plausible`] if `defer`, else by [`Refiner::segment_ok`].
    pub fn deferring(mut self, defer: bool) -> Self {
        self.defer = defer;
        self
    }

    /// Whether [`Refiner::deferring`] set this refiner to defer the refined checks.
    pub fn defers(&self) -> bool {
        self.defer
    }

    /// True if the motion a-b of the refined path is valid; inserts nothing. When a-b
    /// needs no split, that is the straight segment a-b ([`Space::segment_valid`]);
    /// otherwise refining it must succeed (every inserted midpoint projects, is valid
    /// and in order, and every straight piece between them is valid), and the chord
    /// a-b itself, which the refined path does not contain, is not looked at.
    pub fn segment_ok(&mut self, a: &[f64], b: &[f64]) -> bool {
        if !self.needs_split(a, b) {
            return self.space.segment_valid(a, b, &mut self.scratch);
        }
        self.split(a, b, 0, 0, None).is_ok()
    }

    /// Whether the motion a -> b (a before b in path order) may be taken before its
    /// refinement is checked ([`super::PlannerOptions::defer_refinement`]): a segment
    /// that needs no split as in [`Refiner::segment_ok`] (its straight segment), one that
    /// needs a split by its straight segment at twice the parts
    /// ([`Space::segment_valid_finer`]), without projecting its midpoints. The refined
    /// motion may still fail where an obstacle's boundary passes between the chord and
    /// the manifold; the path found is refined and checked once more for that.
    pub fn segment_plausible(&mut self, a: &[f64], b: &[f64]) -> bool {
        if !self.needs_split(a, b) {
            return self.space.segment_valid(a, b, &mut self.scratch);
        }
        self.space.segment_valid_finer(a, b, &mut self.scratch)
    }

    /// True if the straight segment a-b needs splitting: a joint step above the
    /// limit, or ||F|| above the tolerance at a point of the one motion rule.
    fn needs_split(&mut self, a: &[f64], b: &[f64]) -> bool {
        if let Some(s) = self.max_step {
            if self.space.max_joint_step(a, b) > s {
                return true;
            }
        }
        let tol = self.space.tolerance();
        self.space.difference(a, b, &mut self.buf);
        let (c, f, ws) = (self.space.constraint(), &mut self.f, &mut self.ws);
        !self
            .walk
            .interior_along(a, &self.buf, self.space.resolution(), 2, |_, z| {
                residual(c, z, f, ws) <= tol
            })
    }

    fn refine(
        &mut self,
        a: &[f64],
        b: &[f64],
        depth: usize,
        seg: usize,
        out: Option<&mut Vec<Vec<f64>>>,
    ) -> Result<(), PostError> {
        if !self.needs_split(a, b) {
            if let Some(o) = out {
                o.push(b.to_vec());
            }
            return Ok(());
        }
        self.split(a, b, depth, seg, out)
    }

    /// [`Refiner::refine`] of a segment that needs a split.
    fn split(
        &mut self,
        a: &[f64],
        b: &[f64],
        depth: usize,
        seg: usize,
        out: Option<&mut Vec<Vec<f64>>>,
    ) -> Result<(), PostError> {
        if depth >= 20 {
            return Err(PostError::TooDeep { segment: seg });
        }
        // The midpoint's buffer of this depth, given back before returning.
        if self.mids.len() <= depth {
            self.mids.resize_with(depth + 1, Vec::new);
        }
        let mut mid = std::mem::take(&mut self.mids[depth]);
        mid.resize(a.len(), 0.0);
        let result = self.split_at_midpoint(a, b, &mut mid, depth, seg, out);
        self.mids[depth] = mid;
        result
    }

    /// [`Refiner::refine`]'s split of a-b at its projected midpoint, in `mid` (a's length).
    fn split_at_midpoint(
        &mut self,
        a: &[f64],
        b: &[f64],
        mid: &mut [f64],
        depth: usize,
        seg: usize,
        mut out: Option<&mut Vec<Vec<f64>>>,
    ) -> Result<(), PostError> {
        self.space.interpolate(a, b, 0.5, mid);
        let converged = if self.space.monotone().is_empty() {
            project(&self.system, mid, &self.popts, &mut self.ps).converged()
        } else {
            // Hold the monotone coordinates at the chord midpoint while projecting,
            // so the new state lies between its neighbours in them.
            let first = self.space.locks().len();
            for (r, &i) in self.space.monotone().iter().enumerate() {
                self.system_mono.set_lock_value(first + r, mid[i]);
            }
            project(&self.system_mono, mid, &self.popts, &mut self.ps_mono).converged()
        };
        if !converged {
            return Err(PostError::Projection { segment: seg });
        }
        self.space.wrap(mid);
        if !self.space.state_ok(mid, &mut self.scratch)
            || !self.space.monotone_ok(a, mid, true)
            || !self.space.monotone_ok(mid, b, true)
            || !self.space.segment_valid(a, mid, &mut self.scratch)
            || !self.space.segment_valid(mid, b, &mut self.scratch)
        {
            return Err(PostError::InvalidMidpoint { segment: seg });
        }
        self.refine(a, mid, depth + 1, seg, out.as_deref_mut())?;
        self.refine(mid, b, depth + 1, seg, out)
    }
}

/// Inserts projected midpoints (recursive bisection) until every segment has a
/// largest joint step of at most `max_step` (if given) and meets the constraint
/// tolerance at the check resolution along the straight segment. States are
/// projected with minimum-norm Newton steps (monotone coordinates held at the
/// chord midpoint) and checked (validity, bounds, locks, monotone order).
pub fn refine(
    space: &Space,
    path: &[Vec<f64>],
    max_step: Option<f64>,
) -> Result<Vec<Vec<f64>>, PostError> {
    let mut r = Refiner::new(space, max_step);
    let mut out = Vec::with_capacity(path.len());
    if let Some(first) = path.first() {
        out.push(first.clone());
    }
    for (seg, w) in path.windows(2).enumerate() {
        r.refine(&w[0], &w[1], 0, seg, Some(&mut out))?;
    }
    Ok(out)
}

/// Resampling to a maximum joint step: [`refine`] with `max_step`.
pub fn resample(
    space: &Space,
    path: &[Vec<f64>],
    max_step: f64,
) -> Result<Vec<Vec<f64>>, PostError> {
    refine(space, path, Some(max_step))
}

/// Subdivision of straight segments: each segment a -> b of `path` gets evenly spaced
/// states on it (short way round for wrapped coordinates) so that no coordinate moves
/// more than `max_step` between consecutive states. The motion does not change (the
/// states lie on the segments), so nothing is re-checked: for spaces whose straight
/// segments are the motion (unconstrained ones), after the segments were checked.
/// Codimension > 0 needs [`resample`], which projects its new states.
pub fn subdivide(space: &Space, path: &[Vec<f64>], max_step: f64) -> Vec<Vec<f64>> {
    let Some(first) = path.first() else {
        return Vec::new();
    };
    let mut out = vec![first.clone()];
    let mut x = vec![0.0; space.dim()];
    for w in path.windows(2) {
        let parts = ((space.max_joint_step(&w[0], &w[1]) / max_step).ceil() as usize).max(1);
        for k in 1..parts {
            space.interpolate(&w[0], &w[1], k as f64 / parts as f64, &mut x);
            space.wrap(&mut x);
            out.push(x.clone());
        }
        out.push(w[1].clone());
    }
    out
}

fn path_length(space: &Space, p: &[Vec<f64>]) -> f64 {
    p.windows(2)
        .map(|w| space.segment_length(&w[0], &w[1]))
        .sum()
}

/// Shortcutting with projected interpolation: `attempts` times, pick two states
/// i < j at random (seeded) and replace the states between them by the projected
/// geodesic from i to j (steps of `delta`, at most `lambda` times the straight
/// distance) if it is valid, monotone and shorter. The result is then refined so
/// that straight segments meet the tolerance.
pub fn shortcut(
    space: &Space,
    path: &[Vec<f64>],
    attempts: usize,
    delta: f64,
    lambda: f64,
    seed: u64,
) -> Result<Vec<Vec<f64>>, PostError> {
    let system = space.system();
    let mut s = StepScratch::new(space);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut p = path.to_vec();
    for _ in 0..attempts {
        if p.len() < 3 {
            break;
        }
        let i = rng.random_range(0..p.len() - 2);
        let j = rng.random_range(i + 2..p.len());
        let old = path_length(space, &p[i..=j]);
        if let Some(mut g) = projected_geodesic(space, &system, &p[i], &p[j], delta, lambda, &mut s)
        {
            for x in g.iter_mut() {
                space.wrap(x);
            }
            let mut cand = vec![p[i].clone()];
            cand.extend(g.iter().cloned());
            if path_length(space, &cand) + 1e-9 < old {
                let mut next = p[..=i].to_vec();
                next.extend(g);
                next.extend_from_slice(&p[j + 1..]);
                p = next;
            }
        }
    }
    refine(space, &p, None)
}

/// Partial shortcuts (Geraerts and Overmars, "Creating high-quality paths for motion
/// planning", IJRR 26(8), 2007) of a path whose straight segments are the motion
/// (unconstrained spaces): `attempts` times, two points at random arc lengths along the
/// path, on its segments rather than only at its states, are joined by the straight
/// segment between them if it is at least `min_gain` (a fraction) shorter than the stretch
/// it replaces and `valid` accepts it. Shortcuts between states alone cannot cut a corner
/// of a path with few states; these can.
pub fn partial_shortcut(
    space: &Space,
    path: &[Vec<f64>],
    attempts: usize,
    min_gain: f64,
    seed: u64,
    mut valid: impl FnMut(&[f64], &[f64]) -> bool,
) -> Vec<Vec<f64>> {
    let mut p = path.to_vec();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = space.dim();
    let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
    let mut cum = Vec::new();
    for _ in 0..attempts {
        if p.len() < 3 {
            break;
        }
        cum.clear();
        cum.push(0.0);
        for w in p.windows(2) {
            cum.push(cum[cum.len() - 1] + space.segment_length(&w[0], &w[1]));
        }
        let total = cum[cum.len() - 1];
        let (mut u, mut v) = (rng.random::<f64>() * total, rng.random::<f64>() * total);
        if u > v {
            std::mem::swap(&mut u, &mut v);
        }
        // The segments the two points lie on.
        let seg = |s: f64| (cum.partition_point(|&c| c <= s).max(1) - 1).min(p.len() - 2);
        let (i, j) = (seg(u), seg(v));
        if i == j {
            continue;
        }
        let before = v - u;
        let at = |k: usize, s: f64, out: &mut Vec<f64>| {
            let len = cum[k + 1] - cum[k];
            let t = if len > 0.0 { (s - cum[k]) / len } else { 0.0 };
            space.interpolate(&p[k], &p[k + 1], t.clamp(0.0, 1.0), out);
            space.wrap(out);
        };
        at(i, u, &mut a);
        at(j, v, &mut b);
        if space.segment_length(&a, &b) > before * (1.0 - min_gain) || !valid(&a, &b) {
            continue;
        }
        let mut next = p[..=i].to_vec();
        next.push(a.clone());
        next.push(b.clone());
        next.extend_from_slice(&p[j + 1..]);
        p = next;
    }
    p
}

/// How [`thin`] looks for the next state to keep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scan {
    /// From the far end of the path backwards: the farthest later state whose segment is
    /// accepted (the shortest result; O(n^2) checks, for short paths such as a tree's).
    Farthest,
    /// Forwards until the first refusal: O(n) checks, for long dense paths (a
    /// continuation's states).
    Forward,
}

/// Greedy thinning: keeps the first state, then from each kept state the next kept one is
/// the latest state found by `scan` whose straight segment `keep(a, b)` accepts (the
/// immediate successor if none), until the last state, which is always kept. With a
/// `keep` that is the check a plan must pass, no interior state of the result can be
/// dropped without failing it (for [`Scan::Forward`]), so deleting a state of the result
/// is caught by that check.
pub fn thin(
    path: &[Vec<f64>],
    scan: Scan,
    keep: impl FnMut(&[f64], &[f64]) -> bool,
) -> Vec<Vec<f64>> {
    thin_indices(path, scan, keep)
        .into_iter()
        .map(|i| path[i].clone())
        .collect()
}

/// [`thin`], as the indices of the kept states.
pub fn thin_indices(
    path: &[Vec<f64>],
    scan: Scan,
    mut keep: impl FnMut(&[f64], &[f64]) -> bool,
) -> Vec<usize> {
    if path.len() <= 2 {
        return (0..path.len()).collect();
    }
    let mut out = vec![0];
    let mut i = 0;
    while i + 1 < path.len() {
        let j = match scan {
            Scan::Farthest => {
                let mut j = path.len() - 1;
                while j > i + 1 && !keep(&path[i], &path[j]) {
                    j -= 1;
                }
                j
            }
            Scan::Forward => {
                let mut j = i + 1;
                while j + 1 < path.len() && keep(&path[i], &path[j + 1]) {
                    j += 1;
                }
                j
            }
        };
        out.push(j);
        i = j;
    }
    out
}

/// A time-parametrised path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Time of each state (s), starting at 0.
    pub times: Vec<f64>,
    /// The states.
    pub states: Vec<Vec<f64>>,
}

/// Time scaling under joint velocity limits: each segment takes
/// max_i |dx_i| / vmax_i, so no joint exceeds its limit under linear interpolation.
pub fn time_scale(space: &Space, path: &[Vec<f64>], vmax: &[f64]) -> Result<Trajectory, PostError> {
    let n = space.dim();
    if vmax.len() != n || vmax.iter().any(|v| !(*v > 0.0)) {
        return Err(PostError::BadLimits { dim: n });
    }
    let mut d = vec![0.0; n];
    let mut times = Vec::with_capacity(path.len());
    let mut t = 0.0;
    for (k, x) in path.iter().enumerate() {
        if k > 0 {
            space.difference(&path[k - 1], x, &mut d);
            let dt = d
                .iter()
                .zip(vmax)
                .map(|(a, v)| a.abs() / v)
                .fold(0.0, f64::max);
            t += dt;
        }
        times.push(t);
    }
    Ok(Trajectory {
        times,
        states: path.to_vec(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::peer::sphere::SphereConstraint;
    use crate::planner::rrt::edge_ok;
    use crate::planner::{check_path, CheckOptions};
    use std::sync::Arc;

    /// Two points on the unit sphere 0.05 apart (the default step): the chord's midpoint
    /// lies 3.1e-4 inside the sphere, beyond the tolerance 1e-4, so the refinement splits
    /// the segment at the projected midpoint (the arc's midpoint).
    fn ends() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let h = 0.025f64;
        let c = (1.0 - h * h).sqrt();
        (vec![-h, 0.0, c], vec![h, 0.0, c], vec![0.0, 0.0, 1.0])
    }

    fn space(valid: impl Fn(&[f64]) -> bool + Send + Sync + 'static) -> Space {
        Space::builder(Arc::new(SphereConstraint))
            .validity(valid)
            .build()
            .unwrap()
    }

    fn norm(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    /// Valid farther than `r` from `c`: a ball-shaped obstacle.
    fn away_from(c: Vec<f64>, r: f64) -> impl Fn(&[f64]) -> bool + Send + Sync + 'static {
        move |x: &[f64]| {
            let d: f64 = x.iter().zip(&c).map(|(p, q)| (p - q) * (p - q)).sum();
            d.sqrt() > r
        }
    }

    #[test]
    fn a_split_segment_is_judged_by_its_refined_pieces_not_its_chord() {
        let (a, b, _) = ends();
        // Invalid deep inside the sphere: the chord's midpoint (radius 0.99969) is, the
        // refined pieces' interior points (radius above 0.9999) are not.
        let s = space(|x: &[f64]| norm(x) > 0.9997);
        let mut scratch = s.scratch();
        assert!(
            !s.segment_valid(&a, &b, &mut scratch),
            "the chord is invalid"
        );
        let mut r = Some(Refiner::new(&s, None));
        // A planner's edge check, both directions of growth.
        assert!(edge_ok(&s, &mut scratch, &mut r, &a, &b, true));
        assert!(edge_ok(&s, &mut scratch, &mut r, &b, &a, false));
        // Without densifying, the chord is the motion and is refused.
        assert!(!edge_ok(&s, &mut scratch, &mut None, &a, &b, true));
        // The refined path the planner would return passes the independent check.
        let path = refine(&s, &[a.clone(), b.clone()], None).unwrap();
        assert_eq!(path.len(), 3);
        assert!(check_path(&s, &path, &CheckOptions::for_space(&s)).ok());
    }

    #[test]
    fn a_segment_whose_refined_midpoint_is_invalid_is_refused_though_its_chord_is_valid() {
        let (a, b, m) = ends();
        // An obstacle of radius 1e-4 around the arc's midpoint: the chord's midpoint is
        // 3.1e-4 from it.
        let s = space(away_from(m, 1e-4));
        let mut scratch = s.scratch();
        assert!(s.segment_valid(&a, &b, &mut scratch), "the chord is valid");
        let mut r = Refiner::new(&s, None);
        assert!(!r.segment_ok(&a, &b));
        assert!(refine(&s, &[a, b], None).is_err());
    }

    #[test]
    fn a_segment_that_needs_no_split_is_judged_by_its_chord() {
        // 0.01 apart: the chord's midpoint is 1.25e-5 inside, within the tolerance.
        let h = 0.005f64;
        let c = (1.0 - h * h).sqrt();
        let (a, b) = (vec![-h, 0.0, c], vec![h, 0.0, c]);
        let ok = space(|x: &[f64]| norm(x) > 0.99998);
        let bad = space(|x: &[f64]| x[0].abs() > 1e-6);
        assert!(Refiner::new(&ok, None).segment_ok(&a, &b));
        assert!(!Refiner::new(&bad, None).segment_ok(&a, &b));
        assert_eq!(refine(&ok, &[a.clone(), b.clone()], None).unwrap().len(), 2);
    }

    #[test]
    fn a_deferring_refiner_takes_a_split_segment_by_its_chord_at_the_pieces_check_points() {
        let (a, b, m) = ends();
        // The obstacle of radius 1e-4 at the arc's midpoint: the refined motion is refused;
        // the chord's points at t = 1/4, 1/2, 3/4 are 2.3e-4 to 3.1e-4 inside the sphere,
        // clear of it, so the deferred check takes the edge (and the path's refinement
        // fails later, which the planner catches).
        let s = space(away_from(m, 1e-4));
        let mut scratch = s.scratch();
        let mut r = Some(Refiner::new(&s, None).deferring(true));
        assert!(edge_ok(&s, &mut scratch, &mut r, &a, &b, true));
        assert!(edge_ok(&s, &mut scratch, &mut r, &b, &a, false));
        let mut eager = Some(Refiner::new(&s, None));
        assert!(!edge_ok(&s, &mut scratch, &mut eager, &a, &b, true));
        assert!(refine(&s, &[a.clone(), b.clone()], None).is_err());
        // An obstacle at the chord's quarter point, which the chord's own check (its
        // midpoint) does not look at: refused.
        let q: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x + 0.25 * (y - x)).collect();
        let s = space(away_from(q, 1e-6));
        let mut scratch = s.scratch();
        assert!(s.segment_valid(&a, &b, &mut scratch));
        assert!(!Refiner::new(&s, None)
            .deferring(true)
            .segment_plausible(&a, &b));
        // The chord's midpoint is among its points: invalid deep inside the sphere, the
        // deferred check refuses what the refined check takes.
        let s = space(|x: &[f64]| norm(x) > 0.9997);
        assert!(!Refiner::new(&s, None)
            .deferring(true)
            .segment_plausible(&a, &b));
        assert!(Refiner::new(&s, None).segment_ok(&a, &b));
    }

    #[test]
    fn a_deferring_refiner_judges_a_segment_that_needs_no_split_by_its_chord() {
        // 0.01 apart, within the tolerance unsplit: the chord at its own parts (its
        // midpoint only), as without deferral.
        let h = 0.005f64;
        let c = (1.0 - h * h).sqrt();
        let (a, b) = (vec![-h, 0.0, c], vec![h, 0.0, c]);
        let quarter = -0.5 * h;
        let s = space(move |x: &[f64]| (x[0] - quarter).abs() > 1e-6);
        let mut scratch = s.scratch();
        assert!(!s.segment_valid_finer(&a, &b, &mut scratch));
        assert!(Refiner::new(&s, None)
            .deferring(true)
            .segment_plausible(&a, &b));
        let bad = space(|x: &[f64]| x[0].abs() > 1e-6);
        assert!(!Refiner::new(&bad, None)
            .deferring(true)
            .segment_plausible(&a, &b));
    }

    #[test]
    fn the_finer_segment_check_looks_at_twice_the_parts() {
        use std::sync::Mutex;
        let seen = Arc::new(Mutex::new(Vec::<f64>::new()));
        let record = seen.clone();
        let s = space(move |x: &[f64]| {
            record.lock().unwrap().push(x[0]);
            true
        });
        let mut scratch = s.scratch();
        // Spans 0.04 and 0.12 at the default resolution 0.05: 2 and 4 parts, so 4 and 8.
        for (span, parts) in [(0.04, 4), (0.12, 8)] {
            let (a, b) = (vec![0.0, 0.0, 1.0], vec![span, 0.0, 1.0]);
            seen.lock().unwrap().clear();
            assert!(s.segment_valid_finer(&a, &b, &mut scratch));
            let xs = seen.lock().unwrap().clone();
            let want: Vec<f64> = (1..parts).map(|j| j as f64 / parts as f64 * span).collect();
            assert_eq!(xs.len(), want.len(), "span {span}");
            for (x, w) in xs.iter().zip(&want) {
                assert!((x - w).abs() < 1e-15, "span {span}: {xs:?}");
            }
        }
    }
}
