//! Pseudo-arclength continuation (Keller 1977) of a one-parameter family of boundary
//! value problems `F(Y, c) = 0`, with a limit-point monitor.
//!
//! The natural-parameter continuation of [`super::continuation`] steps the control `c`
//! and solves for `Y`; where the family turns back in `c` (a limit point, or fold, of the
//! equilibria: the strip snaps through) Newton fails there and a march cannot tell that
//! from a solver failure. Here the arc length `s` along the curve `(Y(s), c(s))` is the
//! parameter instead: each step predicts along the unit tangent and corrects with Newton
//! on `F = 0` plus the arclength condition `<u - u_k, t_k> = ds`, solved by bordering
//! (two solves with one banded factorisation). The tangent's `c` component `t_c` changes
//! sign exactly at a limit point in `c`; the sign of `det F_Y` changes there too (and at a
//! branch point, where `t_c` keeps its sign). A limit point is located by regula falsi on
//! the step length for `t_c = 0`.
//!
//! The inner product weighs the `7 n` unknowns by `1 / n` (n segments) and the control by
//! `c_scale^2`, so a step `ds` is about `ds` metres of the state's movement per node, and
//! of `c_scale * dc` in the control.

use super::bvp::{NewtonOptions, Problem};
use super::continuation::{end_state, Step};

/// Continuation tuning defaults.
pub mod defaults {
    /// Newton iterations of one corrector.
    pub const CORRECTOR_ITERATIONS: usize = 12;
    /// Step of the central difference of F in the control.
    pub const DC_FD: f64 = 1e-7;
    /// Regula-falsi iterations locating a limit point.
    pub const LOCATE_ITERATIONS: usize = 30;
    /// |t_c| (of the unit tangent) at which a limit point counts as located.
    pub const LOCATE_TC: f64 = 1e-6;
}

/// A point of the branch with its unit tangent.
#[derive(Debug, Clone)]
pub struct BranchPoint {
    /// The solved state (its `c` is the control).
    pub step: Step,
    /// Tangent, unknowns part (flattened like the nodes).
    pub t_y: Vec<f64>,
    /// Tangent, control part: positive while the control grows along the branch.
    pub t_c: f64,
    /// Sign of det F_Y at the point.
    pub det_sign: f64,
}

/// A family `F(Y, c) = 0` set up for arclength continuation.
pub struct Branch<'a> {
    /// The problem at a control value (only its conditions' values may depend on c).
    pub build: &'a dyn Fn(f64) -> Problem,
    /// Weight of the control in the arclength norm.
    pub c_scale: f64,
    /// Newton tolerance (infinity norm of F).
    pub tol: f64,
}

fn flat(nodes: &[[f64; 7]]) -> Vec<f64> {
    nodes.iter().flat_map(|y| y.iter().copied()).collect()
}

fn unflat(v: &[f64]) -> Vec<[f64; 7]> {
    v.chunks(7)
        .map(|c| {
            let mut y = [0.0; 7];
            y.copy_from_slice(c);
            y
        })
        .collect()
}

impl Branch<'_> {
    fn n(&self, y: &[f64]) -> f64 {
        (y.len() / 7) as f64
    }

    fn inner(&self, a: &[f64], ac: f64, b: &[f64], bc: f64) -> f64 {
        let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
        d / self.n(a) + self.c_scale * self.c_scale * ac * bc
    }

    /// dF/dc at (y, c) by central differences of the residual.
    fn f_c(&self, nodes: &[[f64; 7]], c: f64) -> Vec<f64> {
        let h = defaults::DC_FD;
        let (rp, _) = (self.build)(c + h).assemble(nodes, false);
        let (rm, _) = (self.build)(c - h).assemble(nodes, false);
        rp.iter()
            .zip(&rm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect()
    }

    /// The unit tangent at a solved state, oriented along `prev` (or with c growing).
    pub fn point(&self, step: Step, prev: Option<(&[f64], f64)>) -> Option<BranchPoint> {
        let (_, jac) = step.problem.assemble(&step.nodes, true);
        let mut jac = jac?;
        let mut b: Vec<f64> = self.f_c(&step.nodes, step.c).iter().map(|v| -v).collect();
        let det_sign = jac.solve_many(&mut [&mut b])?;
        let norm = self.inner(&b, 1.0, &b, 1.0).sqrt();
        let mut t_y: Vec<f64> = b.iter().map(|v| v / norm).collect();
        let mut t_c = 1.0 / norm;
        let flip = match prev {
            Some((py, pc)) => self.inner(&t_y, t_c, py, pc) < 0.0,
            None => t_c < 0.0,
        };
        if flip {
            t_y.iter_mut().for_each(|v| *v = -*v);
            t_c = -t_c;
        }
        Some(BranchPoint {
            step,
            t_y,
            t_c,
            det_sign,
        })
    }

    /// The point at arclength `ds` from `from` along its tangent, or None when the
    /// corrector does not converge.
    pub fn step(&self, from: &BranchPoint, ds: f64) -> Option<BranchPoint> {
        let y0 = flat(&from.step.nodes);
        let c0 = from.step.c;
        let mut y: Vec<f64> = y0.iter().zip(&from.t_y).map(|(a, t)| a + ds * t).collect();
        let mut c = c0 + ds * from.t_c;
        let opts = NewtonOptions::default();
        for _ in 0..defaults::CORRECTOR_ITERATIONS {
            let prob = (self.build)(c);
            let nodes = unflat(&y);
            let (r, jac) = prob.assemble(&nodes, true);
            let dy: Vec<f64> = y.iter().zip(&y0).map(|(a, b)| a - b).collect();
            let arc = self.inner(&dy, c - c0, &from.t_y, from.t_c) - ds;
            let rn = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if !rn.is_finite() {
                return None;
            }
            if rn <= self.tol.max(opts.tol) && arc.abs() <= 1e-10 * ds.abs().max(1e-12) + 1e-14 {
                return self.finish(prob, nodes, c, from);
            }
            let mut a: Vec<f64> = r.iter().map(|v| -v).collect();
            let mut b: Vec<f64> = self.f_c(&nodes, c).iter().map(|v| -v).collect();
            jac?.solve_many(&mut [&mut a, &mut b])?;
            // dY = a + b dc; the arclength row fixes dc.
            let n = self.n(&y);
            let ta: f64 = from.t_y.iter().zip(&a).map(|(t, v)| t * v).sum::<f64>() / n;
            let tb: f64 = from.t_y.iter().zip(&b).map(|(t, v)| t * v).sum::<f64>() / n;
            let denom = tb + self.c_scale * self.c_scale * from.t_c;
            if denom == 0.0 || !denom.is_finite() {
                return None;
            }
            let dc = (-arc - ta) / denom;
            for i in 0..y.len() {
                y[i] += a[i] + b[i] * dc;
            }
            c += dc;
        }
        let prob = (self.build)(c);
        let nodes = unflat(&y);
        let rn = prob.residual_norm(&nodes);
        (rn <= self.tol.max(opts.tol)).then(|| self.finish(prob, nodes, c, from))?
    }

    fn finish(
        &self,
        problem: Problem,
        nodes: Vec<[f64; 7]>,
        c: f64,
        from: &BranchPoint,
    ) -> Option<BranchPoint> {
        let grip = end_state(&problem, &nodes);
        let step = Step {
            c,
            problem,
            nodes,
            grip,
            iterations: 0,
            jacobians: 0,
        };
        self.point(step, Some((&from.t_y, from.t_c)))
    }

    /// The limit point between `a` (t_c > 0) and `b` = the point `ds` further, where t_c
    /// has turned negative: regula falsi on the step length from `a` for t_c = 0.
    pub fn locate_limit(&self, a: &BranchPoint, ds: f64, b: &BranchPoint) -> BranchPoint {
        let (mut sa, mut fa) = (0.0, a.t_c);
        let (mut sb, mut fb) = (ds, b.t_c);
        let mut best = if fa.abs() < fb.abs() {
            a.clone()
        } else {
            b.clone()
        };
        for _ in 0..defaults::LOCATE_ITERATIONS {
            if best.t_c.abs() <= defaults::LOCATE_TC {
                break;
            }
            let mut s = sb - fb * (sb - sa) / (fb - fa);
            if !(s > sa.min(sb) && s < sa.max(sb)) {
                s = 0.5 * (sa + sb);
            }
            let Some(p) = self.step(a, s) else {
                break;
            };
            if p.t_c.abs() < best.t_c.abs() {
                best = p.clone();
            }
            if p.t_c > 0.0 {
                sa = s;
                fa = p.t_c;
                fb *= 0.5;
            } else {
                sb = s;
                fb = p.t_c;
                fa *= 0.5;
            }
        }
        best
    }
}
