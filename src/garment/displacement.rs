//! Robustness to a wrong eta (GARMENT-MODEL.md 5.2): fold material eta_m with a path
//! designed for eta_t and report the signed displacement d of the grasped edge.
//!
//! **Execution model.** The gripper pose (position and held-edge angle) of the path
//! becomes the boundary condition at the end of string 2; the garment leaves the table
//! at an unknown touchdown x_t heading back with M = 0, and does not slide on the table,
//! so the free length is `l = x_t - x_e` (the far end stays put). Unknowns V(0), T(0), l.
//! The path is followed in p until the upper layer first touches the lower layer: the
//! lowest point of the forward-heading part of the string (or the held edge itself)
//! reaches z = 3h/2. The touch is located by bisection in p.
//!
//! **Definition of d.** At first touch the contact is at x_c, arc length s_c from the
//! touchdown. Laying the rest down without sliding puts the grasped edge at
//! `x_land = x_c + (l - s_c)`. The design predicts `x_pred`: for a physics design the
//! same quantity on its own contact-forming state (start of its phase 3); for the
//! linear and circular paths the target `x_f + L`. Then `d = x_land - x_pred`
//! (positive: the edge lands beyond the prediction, towards the far end). With
//! eta_t = eta_m, d measures only the numerics (path interpolation, touch location);
//! how far the design's own prediction is from `x_f + L` is the sliding of its phase-3
//! contact ([`super::phases::FoldPhases::rolling_slip`]), reported separately.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

use super::bvp::{Cond, Problem, StringShape, P};
use super::continuation::{solve_at, trace, Family, Step};
use super::elastica::{MOM, TENSION, THETA, X, Z};
use super::error::GarmentError;
use super::path::{CircularPath, FoldPath, LinearPath, PhysicsPath};
use super::phases::string_mesh;
use super::strip::{check_eta, Strip};
use serde::Serialize;
use std::f64::consts::PI;

/// Tuning defaults of the execution simulation.
pub mod defaults {
    /// Gripper travel between executed states, as a fraction of L.
    pub const SPACING_PER_L: f64 = 0.03;
    /// Heights (fractions of L) tried, in order, for the first executed state.
    pub const START_HEIGHTS_PER_L: [f64; 4] = [0.25, 0.2, 0.32, 0.15];
    /// Solved states per physics design path.
    pub const DESIGN_STATES: usize = 160;
    /// Bisection tolerance on p of the first touch.
    pub const TOUCH_TOL_P: f64 = 1e-9;
    /// Gap (metres) between the upper and lower layer that counts as touching.
    pub const TOUCH_TOL_Z: f64 = 1e-4;
    /// Smallest progress step before the march is declared stuck (limit point).
    pub const MIN_DP: f64 = 1e-7;
}

/// Which path a design is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Design {
    /// Physics-based path designed for this eta_t.
    Physics(f64),
    /// Gravity fold.
    Linear,
    /// Rigid hinge fold.
    Circular,
}

impl Design {
    /// `physics`, `linear` or `circular`.
    pub fn name(&self) -> &'static str {
        match self {
            Design::Physics(_) => "physics",
            Design::Linear => "linear",
            Design::Circular => "circular",
        }
    }
    /// eta_t of a physics design, NaN-free: 0 for the material-free paths.
    pub fn eta_t(&self) -> f64 {
        match self {
            Design::Physics(e) => *e,
            _ => 0.0,
        }
    }
}

/// Outcome of one executed fold.
#[derive(Debug, Clone, Serialize)]
pub struct Execution {
    /// Signed displacement d = x_land - x_pred, metres.
    pub d: f64,
    /// Progress at first touch.
    pub p_touch: f64,
    /// Contact x at first touch.
    pub x_contact: f64,
    /// Arc length from the touchdown to the contact.
    pub s_contact: f64,
    /// Free length at first touch.
    pub free_length: f64,
    /// Where the edge lands (x_c + l - s_c).
    pub x_land: f64,
    /// Where the design predicts it lands.
    pub x_pred: f64,
    /// True when the held edge itself touched first.
    pub edge_touched: bool,
    /// True when the executed family ended at a limit point (snap-through) before the
    /// layers touched; the touch is then taken at the lowest point of the last
    /// equilibrium (gap `gap` above the lower layer).
    pub snapped: bool,
    /// Gap between the lowest forward point and the lower layer at the recorded state.
    pub gap: f64,
}

/// Lowest point of the forward-heading part of a string (cos theta > 0), or its end:
/// (z, s, x). Refined between samples with the cubic Hermite of z (z' = sin theta).
pub(crate) fn lowest_forward(sh: &StringShape) -> (f64, f64, f64) {
    let n = sh.q.len();
    let mut best = (sh.q[n - 1][Z], sh.s[n - 1], sh.q[n - 1][X]);
    for i in 1..n - 1 {
        let q = &sh.q[i];
        if q[THETA].cos() <= 0.0 {
            continue;
        }
        if q[Z] < best.0 && q[Z] <= sh.q[i - 1][Z] && q[Z] <= sh.q[i + 1][Z] {
            // Local minimum sample: Newton on z'(s) = sin(theta(s)) = 0 using the linear
            // model of theta between neighbours, then a second-order estimate of z.
            let (th0, th1, th2) = (sh.q[i - 1][THETA], q[THETA], sh.q[i + 1][THETA]);
            let (s0, s1, s2) = (sh.s[i - 1], sh.s[i], sh.s[i + 1]);
            let (sa, ta, sb, tb) = if th1 > 0.0 {
                (s0, th0, s1, th1)
            } else {
                (s1, th1, s2, th2)
            };
            let sm = if tb != ta {
                sa - ta * (sb - sa) / (tb - ta)
            } else {
                s1
            };
            let sm = sm.clamp(s0, s2);
            // z(s) ~ z1 + sin(th1) (s - s1) + cos(th1) kappa (s - s1)^2 / 2, kappa = theta'.
            let kappa = (th2 - th0) / (s2 - s0);
            let ds = sm - s1;
            let z = q[Z] + th1.sin() * ds + 0.5 * th1.cos() * kappa * ds * ds;
            let x = q[X] + th1.cos() * ds - 0.5 * th1.sin() * kappa * ds * ds;
            if z < best.0 {
                best = (z, sm, x);
            }
        }
    }
    best
}

/// The executed-fold BVP for gripper pose (x, z, angle).
fn exec_problem(eta: f64, h: f64, x_e: f64, len_max: f64, pose: (f64, f64, f64)) -> Problem {
    let mut c = Cond::fix(X, x_e);
    c.coef[P] = -1.0; // x(0) - l = x_e: no sliding on the table
    Problem {
        eta,
        strings: vec![string_mesh(eta, len_max, 0.0, 1.0)],
        start: vec![
            Cond::fix(THETA, PI),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.5 * h),
            c,
        ],
        junction: vec![],
        jump: [0.0; 7],
        end: vec![
            Cond::fix(THETA, pose.2 + PI),
            Cond::fix(X, pose.0),
            Cond::fix(Z, pose.1),
        ],
    }
}

/// Execute `path` on material `eta_m` (strip folded in the middle at the path's x_f);
/// `x_pred` is where the design predicts the edge lands.
///
/// `breaks` are progress values the march must step on exactly (the corners of the
/// path: phase junctions of a physics path, the apex of the linear path): a physics
/// design forms its contact at a corner, where the touch function reaches zero without
/// changing sign, so a touch counts when it is within [`defaults::TOUCH_TOL_Z`].
pub fn execute(
    path: &dyn FoldPath,
    breaks: &[f64],
    x_pred: f64,
    strip: &Strip,
    eta_m: f64,
    x_f: f64,
) -> Result<Execution, GarmentError> {
    strip.validate()?;
    check_eta(eta_m)?;
    let h = strip.thickness;
    let big_l = path.length_moving();
    let x_e = x_f - big_l;
    let len_max = 1.6 * big_l;
    let spacing = defaults::SPACING_PER_L * big_l;
    let phase = "displacement (executed fold)";

    // Steps 1-3 bring the material onto the path at p0; a start height whose homotopy
    // fails is retried at the next height.
    let start_at = |z_frac: f64| -> Result<Step, GarmentError> {
        // 1. Lift the material with a free (M = 0) edge until the gripper is at z_a.
        let z0 = z_frac * big_l;
        let lift_mesh = string_mesh(eta_m, len_max, 0.0, 1.0);
        let build_lift = |l: f64| Problem {
            eta: eta_m,
            strings: vec![lift_mesh],
            start: vec![
                Cond::fix(THETA, PI),
                Cond::fix(MOM, 0.0),
                Cond::fix(TENSION, 0.0),
                Cond::fix(Z, 0.5 * h),
                Cond::fix(X, x_e + l),
                Cond::fix(P, l),
            ],
            junction: vec![],
            jump: [0.0; 7],
            end: vec![Cond::fix(MOM, 0.0)],
        };
        let guess_lift = |l: f64| {
            let pr = build_lift(l);
            let n = pr.n_segments();
            (0..n)
                .map(|k| {
                    let s = l * k as f64 / n as f64;
                    [
                        PI,
                        -l / 2.0 * s + s * s / 2.0,
                        -l / 2.0 + s,
                        0.0,
                        x_e + l - s,
                        0.5 * h,
                        l,
                    ]
                })
                .collect()
        };
        let fam = Family {
            phase,
            control_name: "lift length",
            build: &build_lift,
            first_guess: &guess_lift,
        };
        let lift = trace(
            &fam,
            0.0,
            z0,
            None,
            (0.2 * z0).min(0.5 * eta_m.powf(-1.0 / 3.0)),
            4.0 * spacing,
            3,
        )?;
        let a = lift.last().expect("lift has states");
        let ga = (a.grip[X], a.grip[Z], a.grip[THETA] - PI);

        // 2. Find p0 on the rising start of the path at the height of that state.
        let (mut lo, mut hi) = (0.0, 0.0);
        let mut pz = 0.0;
        while pz < 1.0 {
            pz += 0.01;
            if path.pose(pz).z >= ga.1 {
                hi = pz;
                break;
            }
            lo = pz;
        }
        if hi == 0.0 {
            return Err(GarmentError::NoTouch { eta_m });
        }
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if path.pose(m).z >= ga.1 {
                hi = m;
            } else {
                lo = m;
            }
        }
        let p0 = hi;
        let q0 = path.pose(p0);

        // 3. Homotopy from the lifted state's gripper pose to the path pose at p0.
        let build_h = |lam: f64| {
            let pose = (
                ga.0 + lam * (q0.x - ga.0),
                ga.1 + lam * (q0.z - ga.1),
                ga.2 + lam * (q0.angle - ga.2),
            );
            exec_problem(eta_m, h, x_e, len_max, pose)
        };
        let first = solve_at(phase, "homotopy lambda", 0.0, build_h(0.0), a.nodes.clone())?;
        let fam_h = Family {
            phase,
            control_name: "homotopy lambda",
            build: &build_h,
            first_guess: &|_| first.nodes.clone(),
        };
        let hom = trace(&fam_h, 0.0, 1.0, Some(first.clone()), 0.125, spacing, 3)?;
        let mut cur: Step = hom.last().expect("homotopy has states").clone();
        cur.c = p0;
        Ok(cur)
    };
    let mut started = Err(GarmentError::NoTouch { eta_m });
    for z_frac in defaults::START_HEIGHTS_PER_L {
        started = start_at(z_frac);
        if started.is_ok() {
            break;
        }
    }
    let mut cur = started?;

    // 4. March along the path until the first touch.
    let build_p = |p: f64| {
        let q = path.pose(p);
        exec_problem(eta_m, h, x_e, len_max, (q.x, q.z, q.angle))
    };
    let touch = |s: &Step| -> (f64, f64, f64, f64) {
        let sh = s.problem.shapes(&s.nodes).remove(0);
        let (z, sc, xc) = lowest_forward(&sh);
        (z - 1.5 * h, sc, xc, sh.length())
    };
    let mut prev: Option<Step> = None;
    let mut dp = 0.02;
    let (mut g_cur, ..) = touch(&cur);
    if g_cur <= 0.0 {
        return Err(GarmentError::NoTouch { eta_m });
    }
    let mut marched = 0usize;
    loop {
        marched += 1;
        if cur.c >= 1.0 || marched > 20_000 {
            return Err(GarmentError::NoTouch { eta_m });
        }
        let mut halvings = 0;
        let next = loop {
            let mut pn = (cur.c + dp).min(1.0);
            if let Some(&b) = breaks.iter().find(|&&b| b > cur.c + 1e-12 && b < pn) {
                pn = b;
            }
            let guess = match &prev {
                Some(pv) if pv.c != cur.c => extrap(pv, &cur, pn),
                _ => cur.nodes.clone(),
            };
            match solve_at(phase, "path progress p", pn, build_p(pn), guess) {
                Ok(s) if s.nodes[0][P] > 0.0 && s.nodes[0][P] < 2.0 * big_l => break s,
                Ok(_) => return Err(GarmentError::NoTouch { eta_m }),
                Err(e) => {
                    halvings += 1;
                    if dp < defaults::MIN_DP && halvings > 3 {
                        // Limit point of the quasi-static family: the garment snaps
                        // through; the touch is taken at the lowest point of the last
                        // equilibrium.
                        let mut r = record(&cur, x_pred, &touch);
                        r.snapped = true;
                        return Ok(r);
                    }
                    if halvings > 14 {
                        return Err(e);
                    }
                    dp *= 0.5;
                }
            }
        };
        let moved =
            ((next.grip[X] - cur.grip[X]).powi(2) + (next.grip[Z] - cur.grip[Z]).powi(2)).sqrt();
        let (g_next, ..) = touch(&next);
        if g_next.abs() <= defaults::TOUCH_TOL_Z && breaks.contains(&next.c) {
            return Ok(record(&next, x_pred, &touch));
        }
        if g_next <= 0.0 {
            // Bisection (regula falsi, Illinois) on p in [cur.c, next.c].
            let (mut pa, mut ga_, mut sa) = (cur.c, g_cur, cur.clone());
            let (mut pb, mut gb) = (next.c, g_next);
            let mut best = next.clone();
            for _ in 0..80 {
                if pb - pa < defaults::TOUCH_TOL_P {
                    break;
                }
                let mut pm = pb - gb * (pb - pa) / (gb - ga_);
                if !(pm > pa && pm < pb) {
                    pm = 0.5 * (pa + pb);
                }
                let sm = solve_at(
                    phase,
                    "path progress p (touch)",
                    pm,
                    build_p(pm),
                    sa.nodes.clone(),
                )?;
                let (gm, ..) = touch(&sm);
                if gm.abs() < 1e-12 {
                    best = sm;
                    break;
                }
                if gm > 0.0 {
                    pa = pm;
                    ga_ = gm;
                    sa = sm;
                    gb *= 0.5;
                } else {
                    pb = pm;
                    gb = gm;
                    best = sm;
                    ga_ *= 0.5;
                }
                best = if gm <= 0.0 { best } else { best.clone() };
            }
            return Ok(record(&best, x_pred, &touch));
        }
        let f = if moved > 0.0 {
            (spacing / moved).clamp(0.5, 2.0)
        } else {
            2.0
        };
        dp = (dp * f).min(0.05);
        prev = Some(std::mem::replace(&mut cur, next));
        g_cur = g_next;
    }
}

fn record(best: &Step, x_pred: f64, touch: &dyn Fn(&Step) -> (f64, f64, f64, f64)) -> Execution {
    let (gap, sc, xc, l) = touch(best);
    let edge = (l - sc).abs() < 1e-12;
    let x_land = xc + (l - sc);
    Execution {
        d: x_land - x_pred,
        p_touch: best.c,
        x_contact: xc,
        s_contact: sc,
        free_length: l,
        x_land,
        x_pred,
        edge_touched: edge,
        snapped: false,
        gap,
    }
}

fn extrap(a: &Step, b: &Step, c: f64) -> Vec<[f64; 7]> {
    let t = (c - b.c) / (b.c - a.c);
    b.nodes
        .iter()
        .zip(&a.nodes)
        .map(|(yb, ya)| {
            let mut y = *yb;
            for i in 0..7 {
                y[i] += t * (yb[i] - ya[i]);
            }
            y
        })
        .collect()
}

/// Predicted landing of the edge of a physics design: contact-forming state of its phase 3.
pub fn predicted_landing(path: &PhysicsPath) -> f64 {
    let ph = path.phases();
    let first = &ph.phases[2][0];
    let (xc, sc) = first.contact().expect("phase 3 has two strings");
    xc + (ph.l_total - sc)
}

/// Signed displacement d (metres) of folding material `eta_m` with `design`, for the
/// strip folded in the middle at x_f = 0 (see the module doc for the definition).
pub fn displacement(design: Design, eta_m: f64, strip: &Strip) -> Result<f64, GarmentError> {
    Ok(displacement_detail(design, eta_m, strip)?.d)
}

/// As [`displacement`] with the whole [`Execution`] record.
pub fn displacement_detail(
    design: Design,
    eta_m: f64,
    strip: &Strip,
) -> Result<Execution, GarmentError> {
    let big_l = strip.moving_length();
    match design {
        Design::Physics(eta_t) => {
            let path = PhysicsPath::solve(strip, eta_t, 0.0, defaults::DESIGN_STATES)?;
            execute(
                &path,
                path.junctions(),
                predicted_landing(&path),
                strip,
                eta_m,
                0.0,
            )
        }
        Design::Linear => execute(
            &LinearPath::new(0.0, big_l)?,
            &[0.5],
            big_l,
            strip,
            eta_m,
            0.0,
        ),
        Design::Circular => execute(
            &CircularPath::new(0.0, big_l)?,
            &[],
            big_l,
            strip,
            eta_m,
            0.0,
        ),
    }
}

/// One row of the displacement table.
#[derive(Debug, Clone, Serialize)]
pub struct DisplacementRow {
    /// `physics`, `linear` or `circular`.
    pub design: &'static str,
    /// Design eta (0 for linear and circular).
    pub eta_t: f64,
    /// Material eta.
    pub eta_m: f64,
    /// Signed displacement, metres; `None` when the execution failed (error text kept).
    pub d: Option<f64>,
    /// Why d is missing.
    pub error: Option<String>,
}

/// `n` log-spaced values in [lo, hi].
pub fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![lo];
    }
    (0..n)
        .map(|i| (lo.ln() + (hi.ln() - lo.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

/// The displacement table: every design (physics at each `etas_t`, then linear and
/// circular) on every material in `etas_m`. Physics paths are solved once per design.
pub fn displacement_table(
    etas_t: &[f64],
    etas_m: &[f64],
    strip: &Strip,
) -> Result<Vec<DisplacementRow>, GarmentError> {
    strip.validate()?;
    let big_l = strip.moving_length();
    let mut rows = Vec::new();
    let run = |design: Design,
               path: &dyn FoldPath,
               breaks: &[f64],
               x_pred: f64,
               rows: &mut Vec<DisplacementRow>| {
        for &eta_m in etas_m {
            let r = execute(path, breaks, x_pred, strip, eta_m, 0.0);
            rows.push(DisplacementRow {
                design: design.name(),
                eta_t: design.eta_t(),
                eta_m,
                d: r.as_ref().ok().map(|e| e.d),
                error: r.err().map(|e| e.to_string()),
            });
        }
    };
    for &eta_t in etas_t {
        let path = PhysicsPath::solve(strip, eta_t, 0.0, defaults::DESIGN_STATES)?;
        run(
            Design::Physics(eta_t),
            &path,
            path.junctions(),
            predicted_landing(&path),
            &mut rows,
        );
    }
    run(
        Design::Linear,
        &LinearPath::new(0.0, big_l)?,
        &[0.5],
        big_l,
        &mut rows,
    );
    run(
        Design::Circular,
        &CircularPath::new(0.0, big_l)?,
        &[],
        big_l,
        &mut rows,
    );
    Ok(rows)
}
