//! Robustness to a wrong eta (GARMENT-MODEL.md 5.2): fold material eta_m with a path
//! designed for eta_t and report the signed displacement d of the grasped edge.
//!
//! **Execution model.** The gripper pose (position and held-edge angle) of the path
//! becomes the boundary condition at the end of string 2; the garment leaves the table
//! at an unknown touchdown x_t heading back with M = 0, and does not slide on the table,
//! so the free length is `l = x_t - x_e` (the far end stays put). Unknowns V(0), T(0), l.
//! The equilibria are followed along the path by natural-parameter continuation in p
//! with the sign of det F_Y monitored at every state: a step over which it changes sign
//! (Newton went past a limit point) is redone shorter, so that the march stalls at a limit
//! point of the family (the strip snaps through: a quasi-static path cannot follow it)
//! rather than jumping it; from the stall, arclength continuation ([`super::branch`])
//! finds and locates the limit point. (Before the monitor, 21 of the 624 executions of the
//! displacement table, the diagonal cells from eta = 2.46e3 on, crossed a sign change in a
//! single step of about 0.01 in p: Newton had carried them past the branch point their
//! design passes, see below.)
//!
//! **One stopping rule** for every (eta_t, eta_m), the diagonal included: the fold stops
//! when the gap between the lowest point of the forward-heading part of the string (or the
//! held edge itself) and the lower layer (z = 3h/2) first falls to
//! [`defaults::TOUCH_TOL_Z`], located by regula falsi on the arclength; or at a limit
//! point reached before that ([`Execution::snapped`], [`Execution::limit_point`]).
//!
//! **One definition of d.** At the stop the lowest point is at x_c, arc length s_c from
//! the touchdown. Laying the rest down without sliding puts the grasped edge at
//! `x_land = x_c + (l - s_c)`; `d = x_land - (x_f + L)`, the edge's signed distance from
//! its target (positive: beyond it, towards the far end), as in the published study. A
//! design's own prediction is off the target by its phase-3 slip
//! ([`super::phases::FoldPhases::rolling_slip`]), +7.5, +3.6 and +1.7 mm at eta = 1e3,
//! 1e4 and 1e5 on a 1 m strip. From about eta = 2.5e3 on, a design passes a branch point
//! of its own execution late in the bend phase (det F_Y changes sign along its own
//! states), so d jumps at eta_m = eta_t: a material more pliable than the design snaps
//! early and lands centimetres beyond the target, a stiffer one lands near the prediction
//! (docs/garment.md has the figures). After a snap the strip falls onto the lower layer with the
//! gripper where it was at the limit point: [`super::landing`] finds that contact state,
//! and d is laid down from its contact by the same rule (`x_land = x_c + l2`, l2 the
//! free length beyond the contact). Where no admissible landing is found the d given is
//! laid down from the lowest point of the limit-point state, an estimate
//! ([`Execution::d_estimated`]), and the reason is kept.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

use super::branch::{Branch, BranchPoint};
use super::bvp::{Cond, Coupling, Problem, StringShape, P};
use super::continuation::{solve_at, trace, Family, Step};
use super::elastica::{MOM, TENSION, THETA, X, Z};
use super::error::GarmentError;
use super::landing::{land, Landing};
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
    /// Solved states per physics design path. 320: with 160 the spline between the
    /// states moves the branch point a design passes through (module doc) by 0.1-1 % in
    /// eta; from 320 states on it sits on the diagonal (measured at 5e4 with 320 and 640).
    pub const DESIGN_STATES: usize = 320;
    /// Bisection tolerance on p of the first touch.
    pub const TOUCH_TOL_P: f64 = 1e-9;
    /// Gap (metres) between the upper and lower layer that counts as touching.
    pub const TOUCH_TOL_Z: f64 = 1e-4;
    /// Longest free string of an execution, as a multiple of L (its mesh length).
    pub const LEN_MAX_PER_L: f64 = 1.6;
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
    /// Signed displacement d = x_land - x_target, metres.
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
    /// Where the edge should land: x_f + L.
    pub x_target: f64,
    /// True when the held edge itself touched first.
    pub edge_touched: bool,
    /// True when the executed family ended at a limit point (snap-through) before the
    /// layers touched; the touch is then taken at the lowest point of the last
    /// equilibrium (gap `gap` above the lower layer).
    pub snapped: bool,
    /// Gap between the lowest forward point and the lower layer at the recorded state.
    pub gap: f64,
    /// Progress p of the limit point where the executed family turned back (the snap),
    /// located to |t_p| <= 1e-6 of the unit tangent.
    pub limit_point: Option<f64>,
    /// Where the natural-parameter march stalled (its step below
    /// [`defaults::MIN_DP`]) when the strip snapped.
    pub stalled_at: Option<f64>,
    /// The shooting nodes of the limit-point state (for a branch diagram or a check).
    #[serde(skip)]
    pub limit_nodes: Option<Vec<[f64; 7]>>,
    /// Where the strip came to rest after the snap ([`super::landing`]); d, the contact
    /// and the free length are then the landed state's.
    pub landing: Option<Landing>,
    /// Why no landing was found after a snap (d is then laid down from the lowest point
    /// of the limit-point state, an estimate).
    pub landing_error: Option<String>,
}

impl Execution {
    /// True when d is an estimate: the strip snapped and its landing was not found.
    pub fn d_estimated(&self) -> bool {
        self.snapped && self.landing.is_none()
    }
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
pub(crate) fn exec_problem(
    eta: f64,
    h: f64,
    x_e: f64,
    len_max: f64,
    pose: (f64, f64, f64),
) -> Problem {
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
        coupling: Coupling::default(),
        end: vec![
            Cond::fix(THETA, pose.2 + PI),
            Cond::fix(X, pose.0),
            Cond::fix(Z, pose.1),
        ],
    }
}

/// The executed-fold problem of material `eta_m` at progress p of `path` (the strip
/// folded at `x_f`, its free string at most [`defaults::LEN_MAX_PER_L`] L long): the
/// family the march follows.
pub(crate) fn exec_family<'a>(
    path: &'a dyn FoldPath,
    eta_m: f64,
    h: f64,
    x_f: f64,
) -> impl Fn(f64) -> Problem + 'a {
    let big_l = path.length_moving();
    move |p: f64| {
        let q = path.pose(p);
        let len_max = defaults::LEN_MAX_PER_L * big_l;
        exec_problem(eta_m, h, x_f - big_l, len_max, (q.x, q.z, q.angle))
    }
}

/// Execute `path` on material `eta_m` (strip folded in the middle at the path's x_f);
/// `x_target` is where the edge should land (x_f + L; the module doc defines d).
///
/// `breaks` are progress values the march must step on exactly (the corners of the
/// path: phase junctions of a physics path, the apex of the linear path): a physics
/// design forms its contact at a corner, where the touch function reaches zero without
/// changing sign, so a touch counts when it is within [`defaults::TOUCH_TOL_Z`].
pub fn execute(
    path: &dyn FoldPath,
    breaks: &[f64],
    x_target: f64,
    strip: &Strip,
    eta_m: f64,
    x_f: f64,
) -> Result<Execution, GarmentError> {
    execute_observed(path, breaks, x_target, strip, eta_m, x_f, &mut |_| {})
}

/// [`execute`], with `observe` called on every state the march accepts (the first on the
/// path included, the touch or limit point excluded).
pub fn execute_observed(
    path: &dyn FoldPath,
    breaks: &[f64],
    x_target: f64,
    strip: &Strip,
    eta_m: f64,
    x_f: f64,
    observe: &mut dyn FnMut(&Step),
) -> Result<Execution, GarmentError> {
    strip.validate()?;
    check_eta(eta_m)?;
    let h = strip.thickness;
    let big_l = path.length_moving();
    let x_e = x_f - big_l;
    let len_max = defaults::LEN_MAX_PER_L * big_l;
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
            coupling: Coupling::default(),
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

    // 4. March along the path until the first touch (the one stopping rule of the
    // module doc); where the march stalls, the arclength continuation looks for the limit
    // point it stalled at.
    let build_p = exec_family(path, eta_m, h, x_f);
    let touch = |s: &Step| -> (f64, f64, f64, f64) {
        let sh = s.problem.shapes(&s.nodes).remove(0);
        let (z, sc, xc) = lowest_forward(&sh);
        (z - 1.5 * h, sc, xc, sh.length())
    };
    let g = |s: &Step| touch(s).0 - defaults::TOUCH_TOL_Z;
    let mut prev: Option<Step> = None;
    let mut dp = 0.02;
    let mut g_cur = g(&cur);
    if g_cur <= 0.0 {
        return Err(GarmentError::NoTouch { eta_m });
    }
    let mut marched = 0usize;
    let mut sign_cur = det_sign(&cur);
    observe(&cur);
    loop {
        marched += 1;
        if cur.c >= 1.0 || marched > 20_000 {
            return Err(GarmentError::NoTouch { eta_m });
        }
        let mut halvings = 0;
        let (next, sign_next) = loop {
            let mut pn = (cur.c + dp).min(1.0);
            if let Some(&b) = breaks.iter().find(|&&b| b > cur.c + 1e-12 && b < pn) {
                pn = b;
            }
            let guess = match &prev {
                Some(pv) if pv.c != cur.c => extrap(pv, &cur, pn),
                _ => cur.nodes.clone(),
            };
            match solve_at(phase, "path progress p", pn, build_p(pn), guess) {
                Ok(s) if s.nodes[0][P] > 0.0 && s.nodes[0][P] < 2.0 * big_l => {
                    let sign = det_sign(&s);
                    if sign != sign_cur && dp >= defaults::MIN_DP && halvings < 14 {
                        // det F_Y changed sign over the step: Newton went past a limit
                        // (or branch) point. Redo it shorter, so that the march stalls at
                        // a limit point instead of jumping it.
                        halvings += 1;
                        dp *= 0.5;
                        continue;
                    }
                    break (s, sign);
                }
                Ok(_) => return Err(GarmentError::NoTouch { eta_m }),
                Err(e) => {
                    halvings += 1;
                    if dp < defaults::MIN_DP && halvings > 3 {
                        // The march cannot go on: the strip snaps through. The touch is
                        // taken at the lowest point of the limit-point state if the
                        // arclength continuation finds one, else of the last state.
                        let branch = Branch {
                            build: &build_p,
                            c_scale: path_travel(path),
                            tol: 1e-10,
                        };
                        let lp = find_limit_point(&branch, cur.clone(), spacing, &g);
                        let at = lp.as_ref().map_or(&cur, |b| &b.step);
                        let mut r = record(at, x_target, &touch);
                        r.snapped = true;
                        r.limit_point = lp.as_ref().map(|b| b.step.c);
                        r.stalled_at = Some(cur.c);
                        r.limit_nodes = lp.as_ref().map(|b| b.step.nodes.clone());
                        if let Some(lp) = &lp {
                            match land(&lp.step, path, eta_m, h, x_e, len_max) {
                                Ok(landing) => {
                                    r.x_contact = landing.x_contact;
                                    r.s_contact = landing.s_contact;
                                    r.free_length = landing.free_length;
                                    r.x_land =
                                        landing.x_contact + landing.free_length - landing.s_contact;
                                    r.d = r.x_land - x_target;
                                    r.edge_touched = false;
                                    r.landing = Some(landing);
                                }
                                Err(e) => r.landing_error = Some(e.to_string()),
                            }
                        } else {
                            r.landing_error = Some("no limit point was located".into());
                        }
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
        let g_next = g(&next);
        if g_next <= 0.0 {
            // Regula falsi (Illinois) on p in [cur.c, next.c] for gap = TOUCH_TOL_Z.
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
                let gm = g(&sm);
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
            }
            return Ok(record(&best, x_target, &touch));
        }
        let f = if moved > 0.0 {
            (spacing / moved).clamp(0.5, 2.0)
        } else {
            2.0
        };
        dp = (dp * f).min(0.05);
        observe(&next);
        prev = Some(std::mem::replace(&mut cur, next));
        g_cur = g_next;
        sign_cur = sign_next;
    }
}

/// Sign of det F_Y at a solved state (None if singular).
fn det_sign(s: &Step) -> Option<f64> {
    s.problem.assemble(&s.nodes, true).1?.solve_many(&mut [])
}

/// Gripper travel along `path` over p in [0, 1] (100 chords), metres.
pub(crate) fn path_travel(path: &dyn FoldPath) -> f64 {
    (1..=100)
        .map(|k| {
            let (a, b) = (
                path.pose((k - 1) as f64 / 100.0),
                path.pose(k as f64 / 100.0),
            );
            ((b.x - a.x).powi(2) + (b.z - a.z).powi(2)).sqrt()
        })
        .sum()
}

/// The limit point ahead of `from` (where a natural-parameter march stalled): the family
/// followed by arclength continuation on `branch` in steps of a tenth of `spacing` until
/// its tangent turns back in p, then located. None if the layers touch first (`g` <= 0),
/// the continuation fails, or no turn is met within 40 steps.
fn find_limit_point(
    branch: &Branch<'_>,
    from: Step,
    spacing: f64,
    g: &dyn Fn(&Step) -> f64,
) -> Option<BranchPoint> {
    let mut pt = branch.point(from, None)?;
    let ds = 0.1 * spacing;
    for _ in 0..40 {
        let next = branch.step(&pt, ds)?;
        if next.t_c <= 0.0 {
            let lp = branch.locate_limit(&pt, ds, &next);
            return (g(&lp.step) > 0.0).then_some(lp);
        }
        if g(&next.step) <= 0.0 {
            return None;
        }
        pt = next;
    }
    None
}

fn record(best: &Step, x_target: f64, touch: &dyn Fn(&Step) -> (f64, f64, f64, f64)) -> Execution {
    let (gap, sc, xc, l) = touch(best);
    let edge = (l - sc).abs() < 1e-12;
    let x_land = xc + (l - sc);
    Execution {
        d: x_land - x_target,
        p_touch: best.c,
        x_contact: xc,
        s_contact: sc,
        free_length: l,
        x_land,
        x_target,
        edge_touched: edge,
        snapped: false,
        gap,
        limit_point: None,
        stalled_at: None,
        limit_nodes: None,
        landing: None,
        landing_error: None,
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

/// Where a physics design itself lands the edge: laid down from the contact-forming
/// state of its phase 3 (x_f + L plus its own error).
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
    let (path, breaks) = design_path(design, strip)?;
    execute(
        path.as_ref(),
        &breaks,
        strip.moving_length(),
        strip,
        eta_m,
        0.0,
    )
}

/// The gripper path of `design` for `strip` folded in the middle at x_f = 0, with the
/// corners a march steps on.
pub fn design_path(
    design: Design,
    strip: &Strip,
) -> Result<(Box<dyn FoldPath>, Vec<f64>), GarmentError> {
    let big_l = strip.moving_length();
    Ok(match design {
        Design::Physics(eta_t) => {
            let path = PhysicsPath::solve(strip, eta_t, 0.0, defaults::DESIGN_STATES)?;
            let breaks = path.junctions().to_vec();
            (Box::new(path), breaks)
        }
        Design::Linear => (Box::new(LinearPath::new(0.0, big_l)?), vec![0.5]),
        Design::Circular => (Box::new(CircularPath::new(0.0, big_l)?), vec![]),
    })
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
    /// True when the march stalled before the layers touched: the strip snaps through.
    pub snapped: bool,
    /// Progress of the limit point located there (None if none was found).
    pub limit_point: Option<f64>,
    /// True when a snapped strip's landing was found ([`super::landing`]): d is the
    /// landed state's. A snapped row without it has d estimated (module doc).
    pub landed: bool,
    /// Largest distance a material point moves in the snap, metres (landed rows).
    pub jump: Option<f64>,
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
               x_target: f64,
               rows: &mut Vec<DisplacementRow>| {
        for &eta_m in etas_m {
            let r = execute(path, breaks, x_target, strip, eta_m, 0.0);
            rows.push(DisplacementRow {
                design: design.name(),
                eta_t: design.eta_t(),
                eta_m,
                d: r.as_ref().ok().map(|e| e.d),
                snapped: r.as_ref().is_ok_and(|e| e.snapped),
                limit_point: r.as_ref().ok().and_then(|e| e.limit_point),
                landed: r.as_ref().is_ok_and(|e| e.landing.is_some()),
                jump: r
                    .as_ref()
                    .ok()
                    .and_then(|e| e.landing.as_ref().map(|l| l.jump)),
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
            big_l,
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

#[cfg(test)]
#[path = "displacement_tests.rs"]
mod tests;
