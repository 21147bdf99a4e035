//! Multiple-shooting Newton solver for one or two elastica strings.
//!
//! Unknowns: the 7-vector `Y = [theta, M, V, T, x, z, p]` at the start of every shooting
//! segment, `p` being the one unknown length parameter of the problem (carried as a
//! constant state, p' = 0, so the Jacobian stays block bidiagonal). String j has length
//! `a_j + b_j p` (the rescaling s = e * l of GARMENT-MODEL.md 4.1), split into equal
//! segments, each integrated by fixed-step RK4 with its exact variational equations
//! (see [`super::elastica`]). Residual rows: start conditions, for every segment the
//! continuity `Y_end(k) + jump - Y(k+1) = 0` (with the junction conditions of a two-string
//! problem before the jump), and the end conditions. The banded Jacobian is factorised
//! by [`super::band::Band`]; Newton steps are backtracked when the residual grows.
//!
//! [`Problem::solve`] evaluates the exact Jacobian at every iterate. A continuation's
//! states use [`Problem::solve_reusing`] instead: chord steps with the factors of an
//! earlier Jacobian while they contract, and Jacobians from variational equations
//! integrated with half the steps; its residuals, and so its solutions, are those of
//! the same discrete problem. On the towel's 60-state path it evaluates about 1.1
//! Jacobians per state where Newton evaluated 2.5.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

use super::band::{Band, BandLu};
use super::elastica::{rk4, rk4_lanes, rk4_var, State};
use serde::{Deserialize, Serialize};

/// Why a Newton solve stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StopReason {
    /// Residual below tolerance.
    Converged,
    /// Ran out of iterations (or of backtracking halvings).
    IterationLimit,
    /// The Jacobian was singular to working precision.
    Singular,
    /// A residual or state became NaN or infinite.
    NonFinite,
}

/// Newton tuning defaults, gathered in one place.
#[derive(Debug, Clone, Copy)]
pub struct NewtonOptions {
    /// Maximum Newton iterations.
    pub max_iter: usize,
    /// Infinity norm of the residual (metres, radians, normalised forces) to stop at.
    pub tol: f64,
    /// Maximum step halvings per iteration.
    pub max_halvings: usize,
    /// Largest ratio of the residual's norm after a chord step (one with the factors of
    /// an earlier Jacobian, [`Problem::solve_reusing`]) to the norm before it for the step
    /// to be kept.
    pub chord_contraction: f64,
    /// Largest such ratio for a chord step's point to be kept at all (a Jacobian is then
    /// evaluated there); beyond it the Jacobian is evaluated at the step's start. Taking
    /// any decrease made a lift family of the displacement study run out of iterations.
    pub chord_progress: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            max_iter: 30,
            tol: 1e-10,
            max_halvings: 12,
            chord_contraction: 0.1,
            chord_progress: 0.5,
        }
    }
}

/// How the variational equations behind a Jacobian are integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Variational {
    /// With the residual's RK4 steps: the exact derivative of the discrete map.
    Exact,
    /// With half as many steps (rounded up): a Jacobian good to about (h rate)^4 with
    /// h rate <= 0.5 on the meshes of [`super::phases`], for the steps of
    /// [`Problem::solve_reusing`], whose residuals are always exact.
    Coarse,
}

/// Linear condition `coef . Y = value` on the 7 unknowns at one point.
#[derive(Debug, Clone, Copy)]
pub struct Cond {
    /// Coefficients on `[theta, M, V, T, x, z, p]`.
    pub coef: [f64; 7],
    /// Right-hand side.
    pub value: f64,
}

impl Cond {
    /// `Y[i] = value`.
    pub fn fix(i: usize, value: f64) -> Self {
        let mut coef = [0.0; 7];
        coef[i] = 1.0;
        Self { coef, value }
    }
}

/// Index of the length parameter in the 7-vector.
pub const P: usize = 6;

/// One string: length `a + b p`, `segments` shooting segments of `steps` RK4 steps.
#[derive(Debug, Clone, Copy)]
pub struct StringMesh {
    /// Constant part of the length, metres.
    pub a: f64,
    /// Coefficient of the length parameter p.
    pub b: f64,
    /// Number of shooting segments.
    pub segments: usize,
    /// RK4 steps per segment.
    pub steps: usize,
}

impl StringMesh {
    /// Length for parameter p.
    pub fn length(&self, p: f64) -> f64 {
        self.a + self.b * p
    }
}

/// A one- or two-string boundary value problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Weight-to-stiffness ratio.
    pub eta: f64,
    /// One or two strings, in order along the garment.
    pub strings: Vec<StringMesh>,
    /// Conditions at the start of string 0.
    pub start: Vec<Cond>,
    /// Conditions at the end of string 0 (two-string problems only).
    pub junction: Vec<Cond>,
    /// Added to the end state of string 0 to give the start of string 1 (shear jump).
    pub jump: [f64; 7],
    /// What else happens at the junction of a two-string problem: components that are
    /// not continuous there and the conditions that replace their continuity.
    pub coupling: Coupling,
    /// Conditions at the end of the last string.
    pub end: Vec<Cond>,
}

/// A linear condition `left . Y_end + right . Y_next = value` across the junction of a
/// two-string problem: `Y_end` is the end of string 0, `Y_next` the start of string 1.
#[derive(Debug, Clone, Copy)]
pub struct Link {
    /// Coefficients on the end of string 0.
    pub left: [f64; 7],
    /// Coefficients on the start of string 1.
    pub right: [f64; 7],
    /// Right-hand side.
    pub value: f64,
}

/// The junction beyond continuity (default: every component continuous up to `jump`).
///
/// A component listed in `free` has no continuity row: it becomes a free unknown of
/// string 1 (a point force of unknown size in the shear, a second unknown length in `p`,
/// a coordinate measured from another origin in `x`), and `links` give the conditions
/// that take the place of those rows, so `links.len()` plus the conditions at the start,
/// junction and end count `7 + free.len()`.
#[derive(Debug, Clone, Default)]
pub struct Coupling {
    /// Components not continuous at the junction.
    pub free: Vec<usize>,
    /// Conditions across the junction.
    pub links: Vec<Link>,
}

/// A converged solve: unknowns at the segment starts and solver statistics.
#[derive(Debug, Clone)]
pub struct Solution {
    /// `Y` at the start of every segment (all strings, in order).
    pub nodes: Vec<[f64; 7]>,
    /// Newton iterations used (chord steps included).
    pub iterations: usize,
    /// Jacobians evaluated.
    pub jacobians: usize,
    /// Final residual infinity norm.
    pub residual: f64,
}

/// Dense samples of one solved string: arc length and state.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct StringShape {
    /// Arc length from the start of the string, metres.
    pub s: Vec<f64>,
    /// State `[theta, M, V, T, x, z]` at each s.
    pub q: Vec<State>,
}

impl StringShape {
    /// Total length.
    pub fn length(&self) -> f64 {
        self.s.last().copied().unwrap_or(0.0)
    }
    /// Last state.
    pub fn end(&self) -> State {
        *self
            .q
            .last()
            .expect("a shape has at least its start sample")
    }
}

impl Problem {
    /// Total number of segments.
    pub fn n_segments(&self) -> usize {
        self.strings.iter().map(|s| s.segments).sum()
    }

    /// (string index, mesh) of each segment.
    fn segment_meshes(&self) -> impl Iterator<Item = (usize, &StringMesh)> + '_ {
        self.strings
            .iter()
            .enumerate()
            .flat_map(|(j, m)| std::iter::repeat_n((j, m), m.segments))
    }

    fn check_counts(&self, nodes: &[[f64; 7]]) {
        let k = self.start.len() + self.junction.len() + self.coupling.links.len() + self.end.len();
        let need = 7 + self.coupling.free.len();
        assert_eq!(
            k, need,
            "a problem needs {need} boundary conditions, has {k}"
        );
        assert_eq!(nodes.len(), self.n_segments(), "one node per segment");
        assert!(self.strings.len() == 1 || self.strings.len() == 2);
    }

    /// Residual and banded Jacobian at `nodes`.
    pub(crate) fn assemble(&self, nodes: &[[f64; 7]], with_jac: bool) -> (Vec<f64>, Option<Band>) {
        self.assemble_with(nodes, with_jac.then_some(Variational::Exact))
    }

    /// Residual, and with `jac` the banded Jacobian integrated as it says. A coarse
    /// Jacobian's residual is not the problem's: its caller takes the residual from a
    /// pass without one.
    fn assemble_with(
        &self,
        nodes: &[[f64; 7]],
        jac_by: Option<Variational>,
    ) -> (Vec<f64>, Option<Band>) {
        let with_jac = jac_by.is_some();
        let nseg = nodes.len();
        let n = 7 * nseg;
        let mut r = vec![0.0; n];
        let mut jac = with_jac.then(|| Band::zeros(n, 13, 13));
        let mut row = 0;
        for c in &self.start {
            r[row] = dot(&c.coef, &nodes[0]) - c.value;
            if let Some(j) = jac.as_mut() {
                for (i, &v) in c.coef.iter().enumerate() {
                    j.set(row, i, v);
                }
            }
            row += 1;
        }
        let last_of_string0 = self.strings[0].segments - 1;
        let ends = (!with_jac).then(|| self.segment_ends(nodes));
        for (k, (_, mesh)) in self.segment_meshes().enumerate() {
            let y0 = &nodes[k];
            let p = y0[P];
            let len = mesh.length(p) / mesh.segments as f64;
            let dlen = mesh.b / mesh.segments as f64;
            let st: State = [y0[0], y0[1], y0[2], y0[3], y0[4], y0[5]];
            let (yend6, phi) = if with_jac {
                let steps = match jac_by {
                    Some(Variational::Coarse) => mesh.steps.div_ceil(2),
                    _ => mesh.steps,
                };
                rk4_var(self.eta, &st, len, dlen, steps)
            } else {
                (ends.as_ref().expect("ends integrated")[k], [[0.0; 7]; 6])
            };
            let yend = [
                yend6[0], yend6[1], yend6[2], yend6[3], yend6[4], yend6[5], p,
            ];
            // d(yend)/d(node k): phi rows plus the constant p row.
            let drow = |i: usize| -> [f64; 7] {
                if i < 6 {
                    phi[i]
                } else {
                    let mut e = [0.0; 7];
                    e[P] = 1.0;
                    e
                }
            };
            let put_cond = |row: usize, c: &Cond, r: &mut Vec<f64>, jac: &mut Option<Band>| {
                r[row] = dot(&c.coef, &yend) - c.value;
                if let Some(j) = jac.as_mut() {
                    for col in 0..7 {
                        let v: f64 = (0..7).map(|i| c.coef[i] * drow(i)[col]).sum();
                        j.set(row, 7 * k + col, v);
                    }
                }
            };
            if k + 1 == nseg {
                for c in &self.end {
                    put_cond(row, c, &mut r, &mut jac);
                    row += 1;
                }
            } else {
                let mut jump = [0.0; 7];
                let mut free: &[usize] = &[];
                let y1 = &nodes[k + 1];
                if self.strings.len() == 2 && k == last_of_string0 {
                    for c in &self.junction {
                        put_cond(row, c, &mut r, &mut jac);
                        row += 1;
                    }
                    for link in &self.coupling.links {
                        r[row] = dot(&link.left, &yend) + dot(&link.right, y1) - link.value;
                        if let Some(j) = jac.as_mut() {
                            for col in 0..7 {
                                let v: f64 = (0..7).map(|i| link.left[i] * drow(i)[col]).sum();
                                j.set(row, 7 * k + col, v);
                                j.set(row, 7 * (k + 1) + col, link.right[col]);
                            }
                        }
                        row += 1;
                    }
                    jump = self.jump;
                    free = &self.coupling.free;
                }
                for i in 0..7 {
                    if free.contains(&i) {
                        continue;
                    }
                    r[row] = yend[i] + jump[i] - y1[i];
                    if let Some(j) = jac.as_mut() {
                        let d = drow(i);
                        for (col, &v) in d.iter().enumerate() {
                            j.set(row, 7 * k + col, v);
                        }
                        j.set(row, 7 * (k + 1) + i, -1.0);
                    }
                    row += 1;
                }
            }
        }
        debug_assert_eq!(row, n);
        (r, jac)
    }

    /// The end state of every segment from its node, by [`rk4`]; runs of segments with
    /// the same number of steps are integrated side by side ([`rk4_lanes`]), each with
    /// the arithmetic of [`rk4`].
    fn segment_ends(&self, nodes: &[[f64; 7]]) -> Vec<State> {
        let segs: Vec<(State, f64, usize)> = self
            .segment_meshes()
            .zip(nodes)
            .map(|((_, mesh), y)| {
                let len = mesh.length(y[P]) / mesh.segments as f64;
                ([y[0], y[1], y[2], y[3], y[4], y[5]], len, mesh.steps)
            })
            .collect();
        let mut ends = Vec::with_capacity(segs.len());
        let mut k = 0;
        while k < segs.len() {
            let steps = segs[k].2;
            let run = segs[k..].iter().take_while(|s| s.2 == steps).count();
            // Pairs: four strings side by side ran slower (registers spilled).
            if run >= 2 {
                let g = &segs[k..k + 2];
                ends.extend(rk4_lanes(
                    self.eta,
                    [g[0].0, g[1].0],
                    [g[0].1, g[1].1],
                    steps,
                ));
                k += 2;
            } else {
                ends.push(rk4(self.eta, &segs[k].0, segs[k].1, steps, None));
                k += 1;
            }
        }
        ends
    }

    /// Residual infinity norm at `nodes` (NaN propagates as infinity).
    pub fn residual_norm(&self, nodes: &[[f64; 7]]) -> f64 {
        norm(&self.assemble(nodes, false).0)
    }

    /// Newton's method from `guess`.
    pub fn solve(&self, guess: Vec<[f64; 7]>, opt: &NewtonOptions) -> Result<Solution, StopReason> {
        self.check_counts(&guess);
        let mut x = guess;
        let (mut r, mut jac) = self.assemble(&x, true);
        let mut rn = norm(&r);
        if !rn.is_finite() {
            return Err(StopReason::NonFinite);
        }
        let mut jacobians = 1;
        for it in 0..opt.max_iter {
            if rn <= opt.tol {
                return Ok(Solution {
                    nodes: x,
                    iterations: it,
                    jacobians,
                    residual: rn,
                });
            }
            let mut dx: Vec<f64> = r.iter().map(|v| -v).collect();
            let mut j = jac.take().expect("jacobian assembled");
            if !j.solve(&mut dx) {
                return Err(StopReason::Singular);
            }
            // Trials are checked with the residual alone (plain RK4, about a fifth of the
            // cost of the variational pass); the Jacobian is integrated only when the
            // accepted point has not converged yet.
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..=opt.max_halvings {
                let trial = stepped(&x, &dx, alpha);
                let (rt, _) = self.assemble(&trial, false);
                let tn = norm(&rt);
                if tn.is_finite() && (tn < rn || tn <= opt.tol) {
                    x = trial;
                    rn = tn;
                    if rn <= opt.tol {
                        return Ok(Solution {
                            nodes: x,
                            iterations: it + 1,
                            jacobians,
                            residual: rn,
                        });
                    }
                    let (ra, ja) = self.assemble(&x, true);
                    r = ra;
                    jac = ja;
                    jacobians += 1;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                return Err(StopReason::IterationLimit);
            }
        }
        if rn <= opt.tol {
            Ok(Solution {
                nodes: x,
                iterations: opt.max_iter,
                jacobians,
                residual: rn,
            })
        } else {
            Err(StopReason::IterationLimit)
        }
    }

    /// Newton's method from `guess` with a Jacobian kept while it serves, for a
    /// continuation: `factors` holds the LU factors of a Jacobian at an earlier point (of
    /// the previous state, if of the same size) or nothing, and is left holding those of
    /// the last Jacobian evaluated (nothing after a failure).
    ///
    /// A step with factors from an earlier point (a chord step) is taken when it shrinks
    /// the residual's norm to `opt.chord_progress` of what it was; unless it shrinks it
    /// to `opt.chord_contraction` or below, a Jacobian is then evaluated at the new point
    /// (at the old one when the step was not taken) and the next step is Newton's,
    /// backtracked as in [`Problem::solve`]. That Jacobian is integrated with half the
    /// residual's RK4 steps (`Variational::Coarse`) until a step with a coarse one
    /// contracts less than chord steps must; from then on in this solve it is the exact
    /// one. Every residual
    /// is exact, so the solution meets the same tolerance as [`Problem::solve`]'s.
    pub fn solve_reusing(
        &self,
        guess: Vec<[f64; 7]>,
        opt: &NewtonOptions,
        factors: &mut Option<BandLu>,
    ) -> Result<Solution, StopReason> {
        self.check_counts(&guess);
        let n = 7 * guess.len();
        let mut lu: Option<BandLu> = factors.take().filter(|f| f.n() == n);
        // Whether `lu` is of the Jacobian at x, and how the next Jacobian is integrated.
        let mut fresh = false;
        let mut by = Variational::Coarse;
        let mut x = guess;
        let mut r = self.assemble(&x, false).0;
        let mut rn = norm(&r);
        if !rn.is_finite() {
            return Err(StopReason::NonFinite);
        }
        let mut jacobians = 0;
        for it in 0..opt.max_iter {
            if rn <= opt.tol {
                *factors = lu;
                return Ok(Solution {
                    nodes: x,
                    iterations: it,
                    jacobians,
                    residual: rn,
                });
            }
            if lu.is_none() {
                let j = self
                    .assemble_with(&x, Some(by))
                    .1
                    .expect("jacobian assembled");
                lu = Some(j.factor().ok_or(StopReason::Singular)?);
                fresh = true;
                jacobians += 1;
            }
            let mut dx: Vec<f64> = r.iter().map(|v| -v).collect();
            lu.as_ref().expect("factors at hand").solve(&mut dx);
            if !dx.iter().all(|v| v.is_finite()) {
                return Err(StopReason::Singular);
            }
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..=opt.max_halvings {
                let trial = stepped(&x, &dx, alpha);
                let (rt, _) = self.assemble(&trial, false);
                let tn = norm(&rt);
                let contracts = tn <= opt.tol || tn <= opt.chord_contraction * rn;
                // A Newton step is kept if it shrinks the residual at all, a chord step if
                // it shrinks it to `chord_progress` of what it was.
                let enough = if fresh { rn } else { opt.chord_progress * rn };
                if tn.is_finite() && (contracts || tn < enough) {
                    x = trial;
                    r = rt;
                    rn = tn;
                    if fresh && !contracts && by == Variational::Coarse {
                        by = Variational::Exact;
                        lu = None;
                    }
                    if !fresh && !contracts {
                        // A chord step that shrinks the residual, but too little to go on
                        // with these factors: its point is kept, and a Jacobian evaluated
                        // there.
                        lu = None;
                    }
                    accepted = true;
                    break;
                }
                if !fresh {
                    // A chord step that does not shrink the residual enough: a Jacobian
                    // at x.
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                if !fresh {
                    lu = None;
                    continue;
                }
                return Err(StopReason::IterationLimit);
            }
            fresh = false;
        }
        if rn <= opt.tol {
            *factors = lu;
            Ok(Solution {
                nodes: x,
                iterations: opt.max_iter,
                jacobians,
                residual: rn,
            })
        } else {
            Err(StopReason::IterationLimit)
        }
    }

    /// Dense shapes (every RK4 step) of the strings of a solution.
    pub fn shapes(&self, nodes: &[[f64; 7]]) -> Vec<StringShape> {
        let mut out: Vec<StringShape> = Vec::with_capacity(self.strings.len());
        let mut k = 0;
        for mesh in &self.strings {
            let mut shape = StringShape::default();
            let y0 = nodes[k];
            shape.s.push(0.0);
            shape.q.push([y0[0], y0[1], y0[2], y0[3], y0[4], y0[5]]);
            let len = mesh.length(y0[P]) / mesh.segments as f64;
            for seg in 0..mesh.segments {
                let y = nodes[k + seg];
                let st: State = [y[0], y[1], y[2], y[3], y[4], y[5]];
                let mut samples = Vec::with_capacity(mesh.steps);
                rk4(self.eta, &st, len, mesh.steps, Some(&mut samples));
                for (i, q) in samples.into_iter().enumerate() {
                    shape
                        .s
                        .push(len * (seg as f64 + (i + 1) as f64 / mesh.steps as f64));
                    shape.q.push(q);
                }
            }
            k += mesh.segments;
            out.push(shape);
        }
        out
    }

    /// Fill nodes by integrating from a start 7-vector (single shooting), with the
    /// junction jump applied between strings: an initial guess for [`Problem::solve`].
    pub fn shoot_guess(&self, y0: [f64; 7]) -> Vec<[f64; 7]> {
        let mut nodes = Vec::with_capacity(self.n_segments());
        let mut y = y0;
        for (j, mesh) in self.strings.iter().enumerate() {
            if j == 1 {
                for i in 0..7 {
                    y[i] += self.jump[i];
                }
            }
            let len = mesh.length(y0[P]) / mesh.segments as f64;
            for _ in 0..mesh.segments {
                nodes.push(y);
                let st: State = [y[0], y[1], y[2], y[3], y[4], y[5]];
                let e = rk4(self.eta, &st, len, mesh.steps, None);
                y = [e[0], e[1], e[2], e[3], e[4], e[5], y[P]];
            }
        }
        nodes
    }
}

/// `x + alpha dx`, node by node.
fn stepped(x: &[[f64; 7]], dx: &[f64], alpha: f64) -> Vec<[f64; 7]> {
    x.iter()
        .enumerate()
        .map(|(k, y)| {
            let mut t = *y;
            for i in 0..7 {
                t[i] += alpha * dx[7 * k + i];
            }
            t
        })
        .collect()
}

#[inline]
fn dot(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(r: &[f64]) -> f64 {
    r.iter().fold(0.0f64, |m, v| {
        if v.is_finite() {
            m.max(v.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Resample a solution's nodes onto a problem with other segment counts (same strings,
/// same parameter): evaluates the old dense shape at the new segment starts.
pub fn remesh(old: &Problem, nodes: &[[f64; 7]], new: &Problem) -> Vec<[f64; 7]> {
    let shapes = old.shapes(nodes);
    let p = nodes[0][P];
    let mut out = Vec::with_capacity(new.n_segments());
    for (j, mesh) in new.strings.iter().enumerate() {
        let sh = &shapes[j];
        let len = mesh.length(p);
        for seg in 0..mesh.segments {
            let s = len * seg as f64 / mesh.segments as f64;
            let q = interp_shape(sh, s);
            out.push([q[0], q[1], q[2], q[3], q[4], q[5], p]);
        }
    }
    // The second string must start with the jump applied at its first node; the old
    // shape's first sample already includes it.
    out
}

/// Linear interpolation of a dense shape at arc length s (clamped to the shape).
pub fn interp_shape(sh: &StringShape, s: f64) -> State {
    let n = sh.s.len();
    if n == 1 || s <= sh.s[0] {
        return sh.q[0];
    }
    if s >= sh.s[n - 1] {
        return sh.q[n - 1];
    }
    let i = sh.s.partition_point(|&v| v <= s).min(n - 1);
    let (s0, s1) = (sh.s[i - 1], sh.s[i]);
    let t = if s1 > s0 { (s - s0) / (s1 - s0) } else { 0.0 };
    let mut q = sh.q[i - 1];
    for k in 0..6 {
        q[k] += t * (sh.q[i][k] - q[k]);
    }
    q
}
