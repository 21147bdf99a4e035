//! The one motion check of the crate: which points of a straight segment between two
//! states are looked at. The planners' edges, post-processing, the independent path
//! check, the fold pipeline's continuation, thinning and approach, the IK baseline and
//! the fold's `verify` all walk segments through [`SegmentWalk`], so a segment one of
//! them accepts, the others look at in the same places.
//!
//! The rule: the segment a -> b is cut into k equal parts, k the smallest even number
//! that is at least `min_parts` and at least span / resolution, where the span is the
//! largest change of any coordinate (the max norm, short way round for wrapped angles);
//! its k - 1 interior points are checked in order. The end points are states and are
//! checked as states by the caller. This is OMPL's `DiscreteMotionValidator` (interior
//! points at the resolution) with two changes, each for a blind spot found in this
//! project: the max norm over *every* coordinate, because the robot joints can barely
//! move while a progress coordinate (and with it the prescribed pose) runs on, and an
//! even k, so the midpoint, where the chord of a curved manifold leaves it most, is
//! always looked at.

/// Largest absolute difference of two equally long vectors: the span of a segment
/// (over robot joints: the joint-space step between two states, the quantity plans
/// bound).
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Into how many equal parts a segment of the given span is cut: the smallest even number
/// that is at least `min_parts` (and 2) and at least `span / resolution`. A span that is
/// not a finite number gives `min_parts` (rounded up to even): the caller's state checks
/// refuse such states.
pub fn segment_parts(span: f64, resolution: f64, min_parts: usize) -> usize {
    let by_resolution = if span.is_finite() && resolution > 0.0 {
        // A span of 1e300 at a tiny resolution saturates at usize::MAX instead of
        // wrapping; callers bound resolutions from below.
        (span / resolution).ceil().min(usize::MAX as f64 / 2.0) as usize
    } else {
        0
    };
    let k = by_resolution.max(min_parts).max(2);
    k + k % 2
}

/// Reusable buffers for walking segments (nothing is allocated per segment).
#[derive(Debug, Clone, Default)]
pub struct SegmentWalk {
    delta: Vec<f64>,
    point: Vec<f64>,
    /// The intervals still open in [`SegmentWalk::interior_along_coarse_first`].
    spans: std::collections::VecDeque<(usize, usize)>,
}

impl SegmentWalk {
    /// Buffers for states of `n` coordinates (they grow on demand).
    pub fn new(n: usize) -> Self {
        Self {
            delta: vec![0.0; n],
            point: vec![0.0; n],
            spans: Default::default(),
        }
    }

    /// Calls `check(t, z)` at the interior points z = a + t (b - a) of the straight
    /// segment a -> b, t = m / k for m = 1..k with k = [`segment_parts`], in order, until
    /// a check returns false; returns whether every check passed.
    pub fn interior(
        &mut self,
        a: &[f64],
        b: &[f64],
        resolution: f64,
        min_parts: usize,
        check: impl FnMut(f64, &[f64]) -> bool,
    ) -> bool {
        self.delta.resize(a.len(), 0.0);
        for ((d, x), y) in self.delta.iter_mut().zip(a).zip(b) {
            *d = y - x;
        }
        self.walk_in(a, resolution, min_parts, false, check)
    }

    /// [`SegmentWalk::interior`] for a segment given by its start and its difference
    /// `delta` = b - a (a space with wrapped angles passes the short-way difference).
    pub fn interior_along(
        &mut self,
        a: &[f64],
        delta: &[f64],
        resolution: f64,
        min_parts: usize,
        check: impl FnMut(f64, &[f64]) -> bool,
    ) -> bool {
        self.along(a, delta, resolution, min_parts, false, check)
    }

    /// [`SegmentWalk::interior_along`] with the same points checked coarse to fine: the
    /// midpoint first (t = m / k at m = k / 2), then the midpoints of the two halves, and
    /// so on, level by level, down to the points in between. Whether every check passes is
    /// the same in either order; a segment through an obstacle wider than a few points is
    /// refused after a few checks instead of after the walk up to it (OMPL's discrete
    /// motion validator checks in this order).
    pub fn interior_along_coarse_first(
        &mut self,
        a: &[f64],
        delta: &[f64],
        resolution: f64,
        min_parts: usize,
        check: impl FnMut(f64, &[f64]) -> bool,
    ) -> bool {
        self.along(a, delta, resolution, min_parts, true, check)
    }

    /// The walk of the segment from `a` by `delta`: in order
    /// ([`SegmentWalk::interior_along`]) or, with `coarse_first`, coarse to fine
    /// ([`SegmentWalk::interior_along_coarse_first`]).
    pub(crate) fn along(
        &mut self,
        a: &[f64],
        delta: &[f64],
        resolution: f64,
        min_parts: usize,
        coarse_first: bool,
        check: impl FnMut(f64, &[f64]) -> bool,
    ) -> bool {
        self.delta.clear();
        self.delta.extend_from_slice(delta);
        self.walk_in(a, resolution, min_parts, coarse_first, check)
    }

    /// The walk over `self.delta` from `a`: in order, or coarse to fine.
    fn walk_in(
        &mut self,
        a: &[f64],
        resolution: f64,
        min_parts: usize,
        coarse_first: bool,
        mut check: impl FnMut(f64, &[f64]) -> bool,
    ) -> bool {
        let span = self.delta.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        let k = segment_parts(span, resolution, min_parts);
        self.point.resize(a.len(), 0.0);
        let (point, delta) = (&mut self.point, &self.delta);
        let mut check_at = |m: usize| {
            let t = m as f64 / k as f64;
            for ((z, x), d) in point.iter_mut().zip(a).zip(delta) {
                *z = x + t * d;
            }
            check(t, point)
        };
        if !coarse_first {
            return (1..k).all(check_at);
        }
        // Intervals (lo, hi) of parts whose interior points are still to check; each
        // point is the midpoint of exactly one of them, so is checked once.
        self.spans.clear();
        self.spans.push_back((0, k));
        while let Some((lo, hi)) = self.spans.pop_front() {
            if hi - lo < 2 {
                continue;
            }
            let m = lo + (hi - lo) / 2;
            if !check_at(m) {
                return false;
            }
            self.spans.push_back((lo, m));
            self.spans.push_back((m, hi));
        }
        true
    }
}

/// [`SegmentWalk::interior`] with fresh buffers (allocates; for one-off checks).
pub fn segment_interior(
    a: &[f64],
    b: &[f64],
    resolution: f64,
    min_parts: usize,
    check: impl FnMut(f64, &[f64]) -> bool,
) -> bool {
    SegmentWalk::new(a.len()).interior(a, b, resolution, min_parts, check)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_even_cover_the_resolution_and_include_the_midpoint() {
        assert_eq!(segment_parts(0.0, 0.1, 2), 2);
        assert_eq!(segment_parts(0.05, 0.1, 2), 2);
        assert_eq!(segment_parts(0.25, 0.1, 2), 4);
        assert_eq!(segment_parts(0.31, 0.1, 2), 4);
        assert_eq!(segment_parts(0.41, 0.1, 2), 6);
        assert_eq!(segment_parts(0.0, 0.1, 5), 6);
        assert_eq!(segment_parts(f64::NAN, 0.1, 2), 2);
        for span in [0.0, 0.01, 0.3, 1.7, 12.3] {
            let k = segment_parts(span, 0.07, 2);
            assert_eq!(k % 2, 0);
            assert!(span / k as f64 <= 0.07 + 1e-15, "{span}: {k}");
        }
    }

    #[test]
    fn the_walk_visits_interior_points_in_order_and_stops_at_a_refusal() {
        // Span 0.4 in the second coordinate (the first barely moves): 4 parts.
        let (a, b) = ([0.0, 0.0], [0.01, 0.4]);
        let mut seen = Vec::new();
        assert!(segment_interior(&a, &b, 0.1, 2, |t, z| {
            seen.push((t, z[1]));
            true
        }));
        let ts: Vec<f64> = seen.iter().map(|s| s.0).collect();
        assert_eq!(ts, vec![0.25, 0.5, 0.75]);
        assert!((seen[1].1 - 0.2).abs() < 1e-15);
        let mut calls = 0;
        assert!(!segment_interior(&a, &b, 0.1, 2, |t, _| {
            calls += 1;
            t < 0.5
        }));
        assert_eq!(calls, 2);
        // The short-way difference of a wrapped angle walks across the seam.
        let mut w = SegmentWalk::new(1);
        let mut pts = Vec::new();
        assert!(w.interior_along(&[3.0], &[0.2], 0.1, 2, |_, z| {
            pts.push(z[0]);
            true
        }));
        assert_eq!(pts.len(), 1);
        assert!((pts[0] - 3.1).abs() < 1e-12);
    }

    #[test]
    fn the_coarse_first_walk_checks_the_same_points_once_coarse_to_fine() {
        let mut w = SegmentWalk::new(2);
        for span in [0.0, 0.05, 0.3, 0.41, 0.97, 1.6, 3.3] {
            let (a, delta) = ([0.5, -0.2], [0.3 * span, span]);
            let mut in_order = Vec::new();
            assert!(w.interior_along(&a, &delta, 0.1, 2, |t, z| {
                in_order.push((t, z.to_vec()));
                true
            }));
            let mut spread = Vec::new();
            assert!(w.interior_along_coarse_first(&a, &delta, 0.1, 2, |t, z| {
                spread.push((t, z.to_vec()));
                true
            }));
            // The midpoint first (k is even).
            let k = in_order.len() + 1;
            assert_eq!(spread[0], in_order[k / 2 - 1], "span {span}");
            // A point is checked where it is in the walk in order, bit for bit.
            let mut sorted = spread.clone();
            sorted.sort_by(|x, y| x.0.total_cmp(&y.0));
            assert_eq!(sorted, in_order, "span {span}, {k} parts");
        }
        // A refusal stops it, and the verdict is the in-order walk's: an obstacle over
        // t in [0.6, 0.7] of 32 parts is met by the sixth check (t = 1/2, 1/4, 3/4, 1/8,
        // 3/8, 5/8),
        // against the 20th in order.
        let (a, delta) = ([0.0], [3.2]);
        let blocked = |t: f64| !(0.6..=0.7).contains(&t);
        let (mut calls, mut calls_in_order) = (0, 0);
        assert!(!w.interior_along_coarse_first(&a, &delta, 0.1, 2, |t, _| {
            calls += 1;
            blocked(t)
        }));
        assert!(!w.interior_along(&a, &delta, 0.1, 2, |t, _| {
            calls_in_order += 1;
            blocked(t)
        }));
        assert_eq!((calls, calls_in_order), (6, 20));
    }
}
