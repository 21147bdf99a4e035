//! What a planner plans in: the constraint plus bounds, locks, validity, a
//! distance, wrapping angles and monotone coordinates.
//!
//! Locked coordinates are handled as extra equality constraints x_i = v_i
//! ([`WithLocks`]): they are not free, the tangent space has no component along
//! them, and projection keeps them at their value exactly.
use super::motion::SegmentWalk;
use crate::manifold::{residual_norm, Constraint, WithLocks, Workspace};
use std::f64::consts::PI;
use std::sync::Arc;
use thiserror::Error;

/// Whether a state is valid (collision free, ...). Any `Fn(&[f64]) -> bool` that is
/// `Send + Sync` is one. Like a [`Constraint`], the predicate is immutable and takes the
/// caller's [`Workspace`] for whatever it needs per thread (cached kinematics, say).
pub trait StateValidity: Send + Sync {
    /// A fresh workspace for `is_valid` (default: empty).
    fn workspace(&self) -> Workspace {
        Workspace::new()
    }
    /// True if the state `x` (ambient coordinates, wrapped angles in range) is valid.
    fn is_valid(&self, x: &[f64], ws: &mut Workspace) -> bool;
}

impl<F: Fn(&[f64]) -> bool + Send + Sync> StateValidity for F {
    fn is_valid(&self, x: &[f64], _ws: &mut Workspace) -> bool {
        self(x)
    }
}

/// Per-thread scratch of a [`Space`]'s validity queries: the predicate's workspace and
/// the buffers of wrapping and segment walks. Made by [`Space::scratch`].
#[derive(Debug)]
pub struct SpaceScratch {
    validity: Workspace,
    walk: SegmentWalk,
    delta: Vec<f64>,
    wrapped: Vec<f64>,
}

/// A distance for nearest-neighbour search, computed on cached features.
///
/// Contract: `distance(fa, fb) >= ||fa - fb||` (Euclidean on the features), which
/// lets the kd index prune exactly. Euclidean on x, arc length of a wrapped angle
/// given as (cos, sin), and sums of norms of blocks all satisfy it.
pub trait Metric: Send + Sync {
    /// Number of features per state.
    fn feature_dim(&self) -> usize;
    /// Features of state `x` into `out` (`feature_dim` entries).
    fn features(&self, x: &[f64], out: &mut [f64]);
    /// Distance between two states given by their features.
    fn distance(&self, fa: &[f64], fb: &[f64]) -> f64;
    /// `distance` when that is at most `bound`, else any value above `bound` (a
    /// metric that sums terms may stop once the partial sum passes it). Used by the
    /// nearest-neighbour queries with the best distance so far as the bound.
    fn distance_below(&self, fa: &[f64], fb: &[f64], bound: f64) -> f64 {
        let _ = bound;
        self.distance(fa, fb)
    }
    /// True if `distance` is exactly the Euclidean distance of the features
    /// (enables the index's exact Euclidean fast path).
    fn is_euclidean(&self) -> bool {
        false
    }
}

/// Euclidean distance, with wrapped coordinates measured the short way round.
/// Features: x_i, or (cos x_i, sin x_i) for a wrapped coordinate.
pub struct EuclideanMetric {
    wrapped: Vec<bool>,
}

impl EuclideanMetric {
    /// Metric for `wrapped.len()` coordinates.
    pub fn new(wrapped: Vec<bool>) -> Self {
        Self { wrapped }
    }
}

impl Metric for EuclideanMetric {
    fn feature_dim(&self) -> usize {
        self.wrapped.iter().map(|&w| if w { 2 } else { 1 }).sum()
    }
    fn features(&self, x: &[f64], out: &mut [f64]) {
        let mut k = 0;
        for (i, &w) in self.wrapped.iter().enumerate() {
            if w {
                let (sin, cos) = x[i].sin_cos();
                out[k] = cos;
                out[k + 1] = sin;
                k += 2;
            } else {
                out[k] = x[i];
                k += 1;
            }
        }
    }
    fn is_euclidean(&self) -> bool {
        !self.wrapped.iter().any(|&w| w)
    }
    fn distance(&self, fa: &[f64], fb: &[f64]) -> f64 {
        let mut s = 0.0;
        let mut k = 0;
        for &w in &self.wrapped {
            if w {
                let chord = ((fa[k] - fb[k]).powi(2) + (fa[k + 1] - fb[k + 1]).powi(2)).sqrt();
                let arc = 2.0 * (0.5 * chord).min(1.0).asin();
                s += arc * arc;
                k += 2;
            } else {
                s += (fa[k] - fb[k]).powi(2);
                k += 1;
            }
        }
        s.sqrt()
    }
}

/// A [`Space`] could not be built; the message names the field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpaceError {
    /// A vector has the wrong length.
    #[error("{what} has {got} entries but the constraint's ambient dimension is {expected}.")]
    DimensionMismatch {
        /// Which input.
        what: &'static str,
        /// Ambient dimension n.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// lower > upper or a bound is not a number.
    #[error("coordinate {index} has bounds [{lower}, {upper}], which are empty or not numbers.")]
    BadBounds {
        /// Coordinate.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A coordinate index is out of range.
    #[error("{what} index {index} is out of range for ambient dimension {dim}.")]
    IndexOutOfRange {
        /// Which list.
        what: &'static str,
        /// Index given.
        index: usize,
        /// Ambient dimension.
        dim: usize,
    },
    /// A locked value lies outside its coordinate's bounds.
    #[error("coordinate {index} is locked at {value}, outside its bounds [{lower}, {upper}].")]
    LockOutOfBounds {
        /// Coordinate.
        index: usize,
        /// Locked value.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A positive number was expected.
    #[error("{what} must be a positive number, got {value}.")]
    NotPositive {
        /// Which setting.
        what: &'static str,
        /// Value given.
        value: f64,
    },
    /// The metric's feature dimension is zero.
    #[error("the metric has no features.")]
    EmptyMetric,
}

/// Builder of a [`Space`]; see [`Space::builder`].
pub struct SpaceBuilder {
    constraint: Arc<dyn Constraint>,
    lower: Option<Vec<f64>>,
    upper: Option<Vec<f64>>,
    locks: Vec<(usize, f64)>,
    wrapped: Vec<usize>,
    monotone: Vec<usize>,
    validity: Option<Arc<dyn StateValidity>>,
    metric: Option<Arc<dyn Metric>>,
    resolution: f64,
    tolerance: f64,
}

impl SpaceBuilder {
    /// Per-coordinate bounds (n entries each). Default: unbounded.
    pub fn bounds(mut self, lower: Vec<f64>, upper: Vec<f64>) -> Self {
        self.lower = Some(lower);
        self.upper = Some(upper);
        self
    }
    /// Locks coordinate `index` at `value` (held constant, not free).
    pub fn lock(mut self, index: usize, value: f64) -> Self {
        self.locks.push((index, value));
        self
    }
    /// Marks coordinate `index` as an angle that wraps within its bounds
    /// (bounds must span 2 pi; interpolation takes the short way round).
    pub fn wrap(mut self, index: usize) -> Self {
        self.wrapped.push(index);
        self
    }
    /// Marks coordinate `index` as monotone: it never decreases along a path.
    pub fn monotone(mut self, index: usize) -> Self {
        self.monotone.push(index);
        self
    }
    /// The validity predicate. Default: every state valid.
    pub fn validity(mut self, v: impl StateValidity + 'static) -> Self {
        self.validity = Some(Arc::new(v));
        self
    }
    /// The validity predicate, shared.
    pub fn validity_arc(mut self, v: Arc<dyn StateValidity>) -> Self {
        self.validity = Some(v);
        self
    }
    /// The nearest-neighbour distance. Default: [`EuclideanMetric`].
    pub fn metric(mut self, m: Arc<dyn Metric>) -> Self {
        self.metric = Some(m);
        self
    }
    /// Resolution at which segments are checked for validity (default 0.05).
    pub fn resolution(mut self, r: f64) -> Self {
        self.resolution = r;
        self
    }
    /// Tolerance on ||F|| (default 1e-4).
    pub fn tolerance(mut self, t: f64) -> Self {
        self.tolerance = t;
        self
    }

    /// Validates every input and builds the space.
    pub fn build(self) -> Result<Space, SpaceError> {
        let n = self.constraint.ambient_dim();
        let lower = self.lower.unwrap_or_else(|| vec![f64::NEG_INFINITY; n]);
        let upper = self.upper.unwrap_or_else(|| vec![f64::INFINITY; n]);
        for (what, v) in [("lower bounds", &lower), ("upper bounds", &upper)] {
            if v.len() != n {
                return Err(SpaceError::DimensionMismatch {
                    what,
                    expected: n,
                    got: v.len(),
                });
            }
        }
        for i in 0..n {
            if lower[i].is_nan() || upper[i].is_nan() || lower[i] > upper[i] {
                return Err(SpaceError::BadBounds {
                    index: i,
                    lower: lower[i],
                    upper: upper[i],
                });
            }
        }
        let check = |what, i: usize| {
            if i >= n {
                Err(SpaceError::IndexOutOfRange {
                    what,
                    index: i,
                    dim: n,
                })
            } else {
                Ok(())
            }
        };
        let mut wrapped = vec![false; n];
        for &i in &self.wrapped {
            check("wrapped", i)?;
            if !(lower[i].is_finite() && upper[i].is_finite()) {
                return Err(SpaceError::BadBounds {
                    index: i,
                    lower: lower[i],
                    upper: upper[i],
                });
            }
            wrapped[i] = true;
        }
        for &(i, v) in &self.locks {
            check("locked", i)?;
            if !(v >= lower[i] && v <= upper[i]) {
                return Err(SpaceError::LockOutOfBounds {
                    index: i,
                    value: v,
                    lower: lower[i],
                    upper: upper[i],
                });
            }
        }
        for &i in &self.monotone {
            check("monotone", i)?;
        }
        for (what, v) in [
            ("resolution", self.resolution),
            ("tolerance", self.tolerance),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(SpaceError::NotPositive { what, value: v });
            }
        }
        let metric = self
            .metric
            .unwrap_or_else(|| Arc::new(EuclideanMetric::new(wrapped.clone())));
        if metric.feature_dim() == 0 {
            return Err(SpaceError::EmptyMetric);
        }
        Ok(Space {
            constraint: self.constraint,
            lower,
            upper,
            locks: self.locks,
            wrapped,
            any_wrapped: !self.wrapped.is_empty(),
            monotone: self.monotone,
            validity: self.validity,
            metric,
            resolution: self.resolution,
            tolerance: self.tolerance,
        })
    }
}

/// The planning space; see the module doc. Build with [`Space::builder`].
pub struct Space {
    constraint: Arc<dyn Constraint>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    locks: Vec<(usize, f64)>,
    wrapped: Vec<bool>,
    any_wrapped: bool,
    monotone: Vec<usize>,
    validity: Option<Arc<dyn StateValidity>>,
    metric: Arc<dyn Metric>,
    resolution: f64,
    tolerance: f64,
}

/// `x.rem_euclid(span)`, without the division when x is already in [0, span) (where
/// the remainder is x itself, exactly): the same value, bit for bit.
#[inline]
fn rem_span(x: f64, span: f64) -> f64 {
    if (0.0..span).contains(&x) {
        x
    } else {
        x.rem_euclid(span)
    }
}

/// The difference `d` of a wrapped coordinate of period `span`, the short way round:
/// in [-span / 2, span / 2).
#[inline]
fn short_way(d: f64, span: f64) -> f64 {
    rem_span(d + 0.5 * span, span) - 0.5 * span
}

fn wrap_angle(v: f64, lo: f64, hi: f64) -> f64 {
    let span = hi - lo;
    let mut w = rem_span(v - lo, span) + lo;
    if w >= hi {
        w -= span;
    }
    w
}

impl Space {
    /// Starts a builder for the manifold of `constraint`.
    pub fn builder(constraint: Arc<dyn Constraint>) -> SpaceBuilder {
        SpaceBuilder {
            constraint,
            lower: None,
            upper: None,
            locks: Vec::new(),
            wrapped: Vec::new(),
            monotone: Vec::new(),
            validity: None,
            metric: None,
            resolution: crate::manifold::params::DEFAULT_DELTA,
            tolerance: crate::manifold::project::DEFAULT_TOLERANCE,
        }
    }

    /// The user's constraint (without locks).
    pub fn constraint(&self) -> &dyn Constraint {
        &*self.constraint
    }
    /// The constraint plus one row per lock: what planners project onto.
    pub fn system(&self) -> WithLocks<'_> {
        WithLocks::new(&*self.constraint, &self.locks)
    }
    /// Ambient dimension n.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }
    /// Dimension of the planning manifold: n - m - locks.
    pub fn manifold_dim(&self) -> usize {
        self.dim()
            .saturating_sub(self.constraint.codim() + self.locks.len())
    }
    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }
    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }
    /// Locks as (index, value).
    pub fn locks(&self) -> &[(usize, f64)] {
        &self.locks
    }
    /// Monotone coordinate indices.
    pub fn monotone(&self) -> &[usize] {
        &self.monotone
    }
    /// Which coordinates wrap.
    pub fn wrapped(&self) -> &[bool] {
        &self.wrapped
    }
    /// The nearest-neighbour metric.
    pub fn metric(&self) -> &dyn Metric {
        &*self.metric
    }
    /// Segment check resolution.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    /// Tolerance on ||F||.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// ||F(x)|| of the user's constraint (allocates; for checks, not inner loops).
    pub fn residual(&self, x: &[f64]) -> f64 {
        residual_norm(&*self.constraint, x)
    }

    /// Scratch for this space's validity queries (one per thread).
    pub fn scratch(&self) -> SpaceScratch {
        let n = self.dim();
        SpaceScratch {
            validity: self
                .validity
                .as_ref()
                .map_or_else(Workspace::new, |v| v.workspace()),
            walk: SegmentWalk::new(n),
            delta: vec![0.0; n],
            wrapped: vec![0.0; n],
        }
    }

    /// First coordinate outside its bounds (wrapped coordinates never are).
    pub fn out_of_bounds(&self, x: &[f64]) -> Option<usize> {
        (0..x.len())
            .find(|&i| !(self.wrapped[i] || (x[i] >= self.lower[i] && x[i] <= self.upper[i])))
    }

    /// First locked coordinate further than the tolerance from its value.
    pub fn lock_violated(&self, x: &[f64]) -> Option<usize> {
        self.locks
            .iter()
            .find(|&&(i, v)| !((x[i] - v).abs() <= self.tolerance))
            .map(|&(i, _)| i)
    }

    /// The validity predicate, applied to `x` with wrapped angles brought in range.
    pub fn is_valid(&self, x: &[f64], s: &mut SpaceScratch) -> bool {
        self.valid_with(x, &mut s.validity, &mut s.wrapped)
    }

    fn valid_with(&self, x: &[f64], ws: &mut Workspace, wrapped: &mut Vec<f64>) -> bool {
        let Some(v) = &self.validity else {
            return true;
        };
        if !self.any_wrapped {
            return v.is_valid(x, ws);
        }
        wrapped.clear();
        wrapped.extend_from_slice(x);
        self.wrap(wrapped);
        v.is_valid(wrapped, ws)
    }

    /// In bounds, locks held and valid.
    pub fn state_ok(&self, x: &[f64], s: &mut SpaceScratch) -> bool {
        self.out_of_bounds(x).is_none() && self.lock_violated(x).is_none() && self.is_valid(x, s)
    }

    /// Monotone rule of an edge: with `forward`, child_i >= parent_i for every
    /// monotone i (start tree, path order); otherwise child_i <= parent_i (goal tree).
    pub fn monotone_ok(&self, parent: &[f64], child: &[f64], forward: bool) -> bool {
        self.monotone.iter().all(|&i| {
            if forward {
                child[i] >= parent[i]
            } else {
                child[i] <= parent[i]
            }
        })
    }

    /// out = b - a, the short way round for wrapped coordinates.
    pub fn difference(&self, a: &[f64], b: &[f64], out: &mut [f64]) {
        for i in 0..a.len() {
            let mut d = b[i] - a[i];
            if self.wrapped[i] {
                d = short_way(d, self.upper[i] - self.lower[i]);
            }
            out[i] = d;
        }
    }

    /// Length of the straight (short-way) segment a-b.
    pub fn segment_length(&self, a: &[f64], b: &[f64]) -> f64 {
        let mut s = 0.0;
        for i in 0..a.len() {
            let mut d = b[i] - a[i];
            if self.wrapped[i] {
                d = short_way(d, self.upper[i] - self.lower[i]);
            }
            s += d * d;
        }
        s.sqrt()
    }

    /// Largest per-coordinate step |b_i - a_i| (short way).
    pub fn max_joint_step(&self, a: &[f64], b: &[f64]) -> f64 {
        let mut m: f64 = 0.0;
        for i in 0..a.len() {
            let mut d = b[i] - a[i];
            if self.wrapped[i] {
                d = short_way(d, self.upper[i] - self.lower[i]);
            }
            m = m.max(d.abs());
        }
        m
    }

    /// out = a + t (b - a) along the straight, short-way segment (not wrapped).
    pub fn interpolate(&self, a: &[f64], b: &[f64], t: f64, out: &mut [f64]) {
        self.difference(a, b, out);
        for i in 0..a.len() {
            out[i] = a[i] + t * out[i];
        }
    }

    /// out = the copy of `x` nearest to `reference` (wrapped coordinates shifted by
    /// whole turns), so that a straight step from `reference` goes the short way.
    pub fn unwrap_near(&self, reference: &[f64], x: &[f64], out: &mut [f64]) {
        self.difference(reference, x, out);
        for i in 0..x.len() {
            out[i] += reference[i];
        }
    }

    /// Brings wrapped coordinates into [lower, upper).
    pub fn wrap(&self, x: &mut [f64]) {
        if !self.any_wrapped {
            return;
        }
        for i in 0..x.len() {
            if self.wrapped[i] {
                x[i] = wrap_angle(x[i], self.lower[i], self.upper[i]);
            }
        }
    }

    /// True if every interior point of the straight (short-way) segment a-b is valid,
    /// at the points of the one motion rule ([`super::motion`]) at the space's
    /// resolution; the end points are checked separately, as states.
    pub fn segment_valid(&self, a: &[f64], b: &[f64], s: &mut SpaceScratch) -> bool {
        self.segment_valid_in(a, b, 1, false, s)
    }

    /// [`Space::segment_valid`] with the same points checked coarse to fine
    /// ([`SegmentWalk::interior_along_coarse_first`]): the same verdict, found sooner where
    /// most segments asked about are not free (shortcuts in free space). Walks that mostly
    /// pass keep the in-order walk, whose neighbouring points let the collision checks
    /// reuse their bounds.
    pub fn segment_valid_coarse_first(&self, a: &[f64], b: &[f64], s: &mut SpaceScratch) -> bool {
        self.segment_valid_in(a, b, 1, true, s)
    }

    /// [`Space::segment_valid`] at twice as many parts: the straight segment a-b cut into
    /// 2k equal parts, k the parts of the one motion rule at the space's resolution, and
    /// its 2k - 1 interior points checked in order. These are the points at which the two
    /// halves of a segment split at its midpoint are checked, each half cut into k parts
    /// as a segment of its span at most needs (with the midpoint on the chord rather than
    /// projected).
    pub fn segment_valid_finer(&self, a: &[f64], b: &[f64], s: &mut SpaceScratch) -> bool {
        self.segment_valid_in(a, b, 2, false, s)
    }

    /// The interior points of a-b valid, the segment cut into `factor` times the parts of
    /// the one motion rule at the space's resolution; checked in order, or coarse to fine.
    fn segment_valid_in(
        &self,
        a: &[f64],
        b: &[f64],
        factor: usize,
        coarse_first: bool,
        s: &mut SpaceScratch,
    ) -> bool {
        if self.validity.is_none() {
            return true;
        }
        s.delta.resize(a.len(), 0.0);
        self.difference(a, b, &mut s.delta);
        // Factor 1: the walk's own count (at least 2 parts); more: that count times it.
        let parts = if factor == 1 {
            2
        } else {
            let span = s.delta.iter().fold(0.0f64, |m, d| m.max(d.abs()));
            factor * super::motion::segment_parts(span, self.resolution, 2)
        };
        let (ws, wrapped) = (&mut s.validity, &mut s.wrapped);
        s.walk
            .along(a, &s.delta, self.resolution, parts, coarse_first, |_, z| {
                self.valid_with(z, ws, wrapped)
            })
    }

    /// Distance between two states under the metric (allocates).
    pub fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        let d = self.metric.feature_dim();
        let mut fa = vec![0.0; d];
        let mut fb = vec![0.0; d];
        self.metric.features(a, &mut fa);
        self.metric.features(b, &mut fb);
        self.metric.distance(&fa, &fb)
    }
}

/// Wraps `v` into [-pi, pi).
pub fn wrap_pi(v: f64) -> f64 {
    wrap_angle(v, -PI, PI)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manifold::constraint::tests::Sphere;

    #[test]
    fn builder_refuses_bad_input_with_a_sentence() {
        let c: Arc<dyn Constraint> = Arc::new(Sphere);
        let e = Space::builder(c.clone())
            .bounds(vec![0.0; 2], vec![1.0; 3])
            .build()
            .err()
            .unwrap();
        assert!(e.to_string().contains("lower bounds has 2 entries"));
        let e = Space::builder(c.clone())
            .bounds(vec![0.0; 3], vec![1.0, -1.0, 1.0])
            .build()
            .err()
            .unwrap();
        assert!(matches!(e, SpaceError::BadBounds { index: 1, .. }));
        let e = Space::builder(c.clone())
            .lock(3, 0.0)
            .build()
            .err()
            .unwrap();
        assert!(e.to_string().contains("locked index 3"));
        let e = Space::builder(c.clone())
            .bounds(vec![-1.0; 3], vec![1.0; 3])
            .lock(0, 2.0)
            .build()
            .err()
            .unwrap();
        assert!(matches!(e, SpaceError::LockOutOfBounds { .. }));
        let e = Space::builder(c).resolution(0.0).build().err().unwrap();
        assert!(e.to_string().ends_with('.'));
    }

    #[test]
    fn wrapping_takes_the_short_way() {
        let c: Arc<dyn Constraint> = Arc::new(Sphere);
        let s = Space::builder(c)
            .bounds(vec![-PI; 3], vec![PI; 3])
            .wrap(0)
            .build()
            .unwrap();
        let a = [3.0, 0.0, 0.0];
        let b = [-3.0, 0.0, 0.0];
        assert!((s.segment_length(&a, &b) - (2.0 * PI - 6.0)).abs() < 1e-12);
        let mut m = [0.0; 3];
        s.interpolate(&a, &b, 0.5, &mut m);
        s.wrap(&mut m);
        assert!((m[0].abs() - PI).abs() < 1e-12);
        assert!((s.distance(&a, &b) - (2.0 * PI - 6.0)).abs() < 1e-9);
        assert_eq!(s.out_of_bounds(&[7.0, 0.0, 0.0]), None);
        assert_eq!(s.out_of_bounds(&[0.0, 7.0, 0.0]), Some(1));
    }

    #[test]
    fn the_short_way_skips_only_the_division() {
        // Against rem_euclid itself, bit for bit, across and beyond the period, with
        // signed zeros and the period's ends.
        let span = 2.0 * PI;
        let mut v: Vec<f64> = vec![0.0, -0.0, span, -span, 0.5 * span, -0.5 * span, 1e-300];
        let mut x: u64 = 7;
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            v.push(((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 8.0 * span);
        }
        for d in v {
            let reference = (d + 0.5 * span).rem_euclid(span) - 0.5 * span;
            assert_eq!(short_way(d, span).to_bits(), reference.to_bits(), "{d}");
            assert_eq!(
                rem_span(d, span).to_bits(),
                d.rem_euclid(span).to_bits(),
                "{d}"
            );
        }
    }
}
