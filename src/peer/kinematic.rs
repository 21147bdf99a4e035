//! kinematic: a planar 5-link chain whose tip stays on the line y = L
//! (OMPL `ConstrainedPlanningKinematicChain` with `KinematicChainSpace`).
use super::PeerProblem;
use crate::manifold::constraint::FD_STEP;
use crate::manifold::{Constraint, Workspace};
use crate::planner::{Metric, Space};
use nalgebra::DMatrix;
use std::f64::consts::PI;
use std::sync::Arc;

/// Number of links.
pub const LINKS: usize = 5;
/// Link length L = 1 / 5.
pub const LINK_LENGTH: f64 = 0.2;
const MAX_LINKS: usize = 16;

/// f(theta) = sum_i L sin(theta_1 + ... + theta_i) - L (codim 1). No analytic
/// Jacobian, as in the reference: central finite differences (1 x links).
pub struct ChainConstraint {
    links: usize,
    length: f64,
}

impl ChainConstraint {
    /// A chain of `links` (<= 16) links of `length`.
    pub fn new(links: usize, length: f64) -> Self {
        assert!(links <= MAX_LINKS && links > 0, "1..=16 links");
        Self { links, length }
    }
}

impl Constraint for ChainConstraint {
    fn ambient_dim(&self) -> usize {
        self.links
    }
    fn codim(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], out: &mut [f64], _ws: &mut Workspace) {
        let mut phi = 0.0;
        let mut y = 0.0;
        for &t in &x[..self.links] {
            phi += t;
            y += self.length * phi.sin();
        }
        out[0] = y - self.length;
    }
    /// `fd_jacobian_into` on `eval`, bit for bit, without evaluating again the links
    /// before the perturbed joint: column j's sums start from the unperturbed partial
    /// sums up to link j - 1 (the same terms added in the same order), so a Jacobian
    /// takes 2 (n + ... + 1) sines instead of 2 n^2.
    fn jacobian(&self, x: &[f64], out: &mut DMatrix<f64>, _ws: &mut Workspace) {
        let n = self.links;
        // Angle and partial sum of the unperturbed chain before each link.
        let (mut phi0, mut y0) = ([0.0; MAX_LINKS], [0.0; MAX_LINKS]);
        let (mut phi, mut y) = (0.0, 0.0);
        for i in 0..n {
            phi0[i] = phi;
            y0[i] = y;
            phi += x[i];
            y += self.length * phi.sin();
        }
        let tail = |j: usize, xj: f64| {
            let (mut phi, mut y) = (phi0[j] + xj, y0[j]);
            y += self.length * phi.sin();
            for &t in &x[j + 1..n] {
                phi += t;
                y += self.length * phi.sin();
            }
            y - self.length
        };
        for j in 0..n {
            let h = FD_STEP * x[j].abs().max(1.0);
            let (fp, fm) = (tail(j, x[j] + h), tail(j, x[j] - h));
            out[(0, j)] = (fp - fm) * (0.5 / h);
        }
    }
}

/// The reference distance: d(a, b) = sum_i ||P_i(a) - P_i(b)|| over the joint and
/// tip positions P_i (workspace, metres). Features: the 2 x links positions.
pub struct ChainMetric {
    links: usize,
    length: f64,
}

impl ChainMetric {
    /// Metric of a chain of `links` links of `length`.
    pub fn new(links: usize, length: f64) -> Self {
        Self { links, length }
    }
}

impl Metric for ChainMetric {
    fn feature_dim(&self) -> usize {
        2 * self.links
    }
    fn features(&self, x: &[f64], out: &mut [f64]) {
        let (mut phi, mut px, mut py) = (0.0, 0.0, 0.0);
        for i in 0..self.links {
            phi += x[i];
            let (sin, cos) = phi.sin_cos();
            px += self.length * cos;
            py += self.length * sin;
            out[2 * i] = px;
            out[2 * i + 1] = py;
        }
    }
    fn distance(&self, fa: &[f64], fb: &[f64]) -> f64 {
        self.distance_below(fa, fb, f64::INFINITY)
    }
    /// The terms are non-negative and added in order, and floating-point addition of
    /// a non-negative term never decreases a sum, so the sum is at least its last term
    /// and at least each partial sum: the tip's term (the most spread) is measured
    /// first, and the sum returned early once the tip's term or a partial sum is above
    /// `bound`.
    fn distance_below(&self, fa: &[f64], fb: &[f64], bound: f64) -> f64 {
        let term = |i: usize| {
            ((fa[2 * i] - fb[2 * i]).powi(2) + (fa[2 * i + 1] - fb[2 * i + 1]).powi(2)).sqrt()
        };
        let last = self.links - 1;
        let tip = term(last);
        if tip > bound {
            return tip;
        }
        let mut s = 0.0;
        for i in 0..last {
            s += term(i);
            if s > bound {
                return s;
            }
        }
        s + tip
    }
}

/// Segment-segment intersection with the reference's float-epsilon tolerances
/// (touching end points of adjacent links do not count).
fn segments_intersect(s0: [f64; 4], s1: [f64; 4]) -> bool {
    let feps = f32::EPSILON as f64;
    let (s10x, s10y) = (s0[2] - s0[0], s0[3] - s0[1]);
    let (s32x, s32y) = (s1[2] - s1[0], s1[3] - s1[1]);
    let denom = s10x * s32y - s32x * s10y;
    if denom.abs() < f64::EPSILON {
        return false;
    }
    let pos = denom > 0.0;
    let (s02x, s02y) = (s0[0] - s1[0], s0[1] - s1[1]);
    let s_numer = s10x * s02y - s10y * s02x;
    if (s_numer < feps) == pos {
        return false;
    }
    let t_numer = s32x * s02y - s32y * s02x;
    if (t_numer < feps) == pos {
        return false;
    }
    if ((s_numer - denom > -feps) == pos) || ((t_numer - denom > feps) == pos) {
        return false;
    }
    true
}

/// The links of the chain at `x` as segments (x0, y0, x1, y1) from the base, then the
/// 0.001 stub at the tip; returns how many links (the stub is at that index).
fn chain_segments(x: &[f64], length: f64, segs: &mut [[f64; 4]; MAX_LINKS + 1]) -> usize {
    let n = x.len().min(MAX_LINKS);
    let (mut th, mut px, mut py) = (0.0, 0.0, 0.0);
    let (mut sin, mut cos) = (0.0, 1.0);
    for i in 0..n {
        th += x[i];
        (sin, cos) = th.sin_cos();
        let (nx, ny) = (px + cos * length, py + sin * length);
        segs[i] = [px, py, nx, ny];
        px = nx;
        py = ny;
    }
    segs[n] = [px, py, px + cos * 0.001, py + sin * 0.001];
    n
}

/// No self-intersection among the links plus a 0.001 stub at the tip.
pub fn is_valid_chain(x: &[f64], length: f64) -> bool {
    let mut segs = [[0.0; 4]; MAX_LINKS + 1];
    let n = chain_segments(x, length, &mut segs);
    // Adjacent segments are not tested: they share an end point bit for bit, so
    // `segments_intersect` finds s_numer = 0 and t_numer = denom exactly, and refuses
    // them (at the end point, for either sign of denom); the test
    // `adjacent_segments_never_intersect` holds it to that.
    for i in 0..=n {
        for j in (i + 2)..=n {
            if segments_intersect(segs[i], segs[j]) {
                return false;
            }
        }
    }
    true
}

/// The kinematic problem: theta in [-pi, pi]^5 (wrapping), start
/// (0, 0, 0, 0, pi/2), goal (pi, 0, 0, 0, -pi/2).
pub fn problem() -> PeerProblem {
    let mut b = Space::builder(Arc::new(ChainConstraint::new(LINKS, LINK_LENGTH)))
        .bounds(vec![-PI; LINKS], vec![PI; LINKS])
        .metric(Arc::new(ChainMetric::new(LINKS, LINK_LENGTH)))
        .validity(|x: &[f64]| is_valid_chain(x, LINK_LENGTH));
    for i in 0..LINKS {
        b = b.wrap(i);
    }
    let space = b.build().expect("the kinematic space is well formed");
    // pi wraps to -pi in [-pi, pi): use the wrapped representative.
    PeerProblem {
        name: "kinematic",
        space,
        start: vec![0.0, 0.0, 0.0, 0.0, PI / 2.0],
        goal: vec![-PI, 0.0, 0.0, 0.0, -PI / 2.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Angles in [-pi, pi], with the folded-back and straight ones the random draws miss.
    fn angle() -> impl Strategy<Value = f64> {
        prop_oneof![
            -PI..=PI,
            Just(PI),
            Just(-PI),
            Just(0.0),
            Just(PI / 2.0),
            Just(-PI / 2.0),
            (-1e-9..1e-9f64),
            (PI - 1e-9..=PI),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4000))]

        /// What `is_valid_chain` relies on to skip adjacent segments.
        #[test]
        fn adjacent_segments_never_intersect(x in proptest::collection::vec(angle(), 1..=8)) {
            let mut segs = [[0.0; 4]; MAX_LINKS + 1];
            let n = chain_segments(&x, LINK_LENGTH, &mut segs);
            for i in 0..n {
                prop_assert!(!segments_intersect(segs[i], segs[i + 1]), "{x:?}: {i}");
            }
        }

        /// `is_valid_chain` against every pair tested, adjacent ones included.
        #[test]
        fn validity_is_the_all_pairs_test(x in proptest::collection::vec(angle(), 5)) {
            let mut segs = [[0.0; 4]; MAX_LINKS + 1];
            let n = chain_segments(&x, LINK_LENGTH, &mut segs);
            let all_pairs = (0..=n).all(|i| {
                ((i + 1)..=n).all(|j| !segments_intersect(segs[i], segs[j]))
            });
            prop_assert_eq!(is_valid_chain(&x, LINK_LENGTH), all_pairs, "{:?}", x);
        }
    }

    proptest! {
        /// The Jacobian is `fd_jacobian_into` on `eval`, bit for bit.
        #[test]
        fn jacobian_is_the_central_differences(x in proptest::collection::vec(-7.0..7.0f64, 1..=16)) {
            let c = ChainConstraint::new(x.len(), LINK_LENGTH);
            let mut ws = Workspace::new();
            let mut fast = DMatrix::zeros(1, x.len());
            c.jacobian(&x, &mut fast, &mut ws);
            let mut fd = DMatrix::zeros(1, x.len());
            let eval = |y: &[f64], o: &mut [f64]| c.eval(y, o, &mut Workspace::new());
            let (mut xb, mut fp, mut fm) = (vec![0.0; x.len()], [0.0; 1], [0.0; 1]);
            crate::manifold::fd_jacobian_into(&eval, &x, &mut fd, &mut xb, &mut fp, &mut fm);
            for j in 0..x.len() {
                prop_assert_eq!(fast[(0, j)].to_bits(), fd[(0, j)].to_bits(), "column {}", j);
            }
        }
    }

    proptest! {
        /// `distance_below` is the distance when that is at most the bound and above
        /// the bound otherwise; `distance` is the sum of the joints' and the tip's
        /// distances in order from the base.
        #[test]
        fn bounded_distance_is_the_distance_or_above_the_bound(
            a in proptest::collection::vec(-PI..PI, 5),
            b in proptest::collection::vec(-PI..PI, 5),
            frac in 0.0..1.5f64,
        ) {
            let m = ChainMetric::new(5, LINK_LENGTH);
            let (mut fa, mut fb) = ([0.0; 10], [0.0; 10]);
            m.features(&a, &mut fa);
            m.features(&b, &mut fb);
            let mut sum = 0.0;
            for i in 0..5 {
                sum += (fa[2 * i] - fb[2 * i]).hypot(fa[2 * i + 1] - fb[2 * i + 1]);
            }
            let d = m.distance(&fa, &fb);
            prop_assert!((d - sum).abs() <= 1e-12, "{} vs {}", d, sum);
            let bound = frac * d;
            let below = m.distance_below(&fa, &fb, bound);
            if d <= bound {
                prop_assert_eq!(below.to_bits(), d.to_bits());
            } else {
                prop_assert!(below > bound, "{} at bound {} (distance {})", below, bound, d);
            }
            prop_assert_eq!(m.distance_below(&fa, &fb, d).to_bits(), d.to_bits());
        }
    }

    /// Both verdicts occur among the states the property above draws, and a chain folded
    /// onto itself two links apart is refused.
    #[test]
    fn crossing_chains_are_refused() {
        assert!(is_valid_chain(&[0.0, 0.0, 0.0, 0.0, PI / 2.0], LINK_LENGTH));
        // Links 0 and 2 cross: a tight zig-zag back over the first link.
        assert!(!is_valid_chain(&[0.0, 2.5, 2.5, 0.0, 0.0], LINK_LENGTH));
    }
}
