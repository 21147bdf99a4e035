//! Natural-parameter continuation with step control on gripper travel: each state is
//! solved from the previous ones (extrapolated through the last three, or two), with the
//! factors of the last Jacobian carried from state to state ([`Problem::solve_reusing`]);
//! the control step adapts so the gripper moves about a requested spacing, and is halved
//! when Newton fails.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

use super::band::BandLu;
use super::bvp::{NewtonOptions, Problem, P};
use super::elastica::{rk4, State};
use super::error::GarmentError;

/// Continuation tuning defaults.
pub mod defaults {
    /// Largest growth (and smallest shrink) of the control step between two states.
    pub const STEP_FACTOR: (f64, f64) = (0.5, 2.0);
    /// Step halvings allowed at one state before the phase is declared failed.
    pub const MAX_HALVINGS: usize = 14;
    /// A step moving the gripper more than this many spacings is redone shorter.
    pub const MAX_TRAVEL: f64 = 1.8;
    /// How many times one step may be redone for moving too far.
    pub const MAX_REJECTIONS: usize = 6;
    /// Smallest control step, relative to the control span, before a family is declared
    /// stalled (a limit point or a spurious branch).
    pub const MIN_STEP: f64 = 1e-9;
    /// Most states one family may have.
    pub const MAX_STATES: usize = 5000;
    /// Jacobians evaluated by one state's solve above which the next step is halved.
    /// The solve keeps a Jacobian while its steps contract well (1.1 per state on the
    /// towel's 60-state path, where Newton evaluated 2.5, one per iteration); the limit
    /// was 6 Newton iterations before.
    pub const SLOW_JACOBIANS: usize = 3;
}

/// One solved state of a family.
#[derive(Debug, Clone)]
pub struct Step {
    /// Control value.
    pub c: f64,
    /// The problem at this control.
    pub problem: Problem,
    /// Unknowns at the segment starts.
    pub nodes: Vec<[f64; 7]>,
    /// State at the end of the last string (the gripper).
    pub grip: State,
    /// Newton iterations used, chord steps included.
    pub iterations: usize,
    /// Jacobians evaluated.
    pub jacobians: usize,
}

/// State at the end of the last string of a solved problem.
pub fn end_state(prob: &Problem, nodes: &[[f64; 7]]) -> State {
    let mesh = prob.strings.last().expect("a problem has a string");
    let y = nodes.last().expect("a problem has a segment");
    let len = mesh.length(y[P]) / mesh.segments as f64;
    rk4(
        prob.eta,
        &[y[0], y[1], y[2], y[3], y[4], y[5]],
        len,
        mesh.steps,
        None,
    )
}

/// Solve one state from a guess by Newton's method; map failure to a phase error.
pub fn solve_at(
    phase: &'static str,
    control_name: &'static str,
    c: f64,
    prob: Problem,
    guess: Vec<[f64; 7]>,
) -> Result<Step, GarmentError> {
    solve_with(phase, control_name, c, prob, guess, None)
}

/// [`solve_at`] with the factors of a Jacobian of an earlier state, or nothing, in
/// `factors`, left holding those of the last Jacobian this solve evaluated
/// ([`Problem::solve_reusing`]).
pub fn solve_reusing(
    phase: &'static str,
    control_name: &'static str,
    c: f64,
    prob: Problem,
    guess: Vec<[f64; 7]>,
    factors: &mut Option<BandLu>,
) -> Result<Step, GarmentError> {
    solve_with(phase, control_name, c, prob, guess, Some(factors))
}

fn solve_with(
    phase: &'static str,
    control_name: &'static str,
    c: f64,
    prob: Problem,
    guess: Vec<[f64; 7]>,
    factors: Option<&mut Option<BandLu>>,
) -> Result<Step, GarmentError> {
    let opt = NewtonOptions::default();
    let solved = match factors {
        Some(f) => prob.solve_reusing(guess, &opt, f),
        None => prob.solve(guess, &opt),
    };
    match solved {
        Ok(sol) => {
            let grip = end_state(&prob, &sol.nodes);
            Ok(Step {
                c,
                problem: prob,
                nodes: sol.nodes,
                grip,
                iterations: sol.iterations,
                jacobians: sol.jacobians,
            })
        }
        Err(reason) => Err(GarmentError::NotConverged {
            phase,
            control_name,
            control: c,
            reason,
        }),
    }
}

fn extrapolate(a: &Step, b: &Step, c: f64) -> Vec<[f64; 7]> {
    let dc = b.c - a.c;
    let t = if dc != 0.0 { (c - b.c) / dc } else { 0.0 };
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

/// Quadratic extrapolation of the nodes through three states to control `c` (linear
/// through the last two when two controls coincide). Against the linear one, the first
/// residual of the towel's states is about 3x smaller.
fn extrapolate3(a: &Step, b: &Step, d: &Step, c: f64) -> Vec<[f64; 7]> {
    let (ca, cb, cd) = (a.c, b.c, d.c);
    if ca == cb || cb == cd || ca == cd {
        return extrapolate(b, d, c);
    }
    let la = (c - cb) * (c - cd) / ((ca - cb) * (ca - cd));
    let lb = (c - ca) * (c - cd) / ((cb - ca) * (cb - cd));
    let ld = (c - ca) * (c - cb) / ((cd - ca) * (cd - cb));
    d.nodes
        .iter()
        .zip(&b.nodes)
        .zip(&a.nodes)
        .map(|((yd, yb), ya)| {
            let mut y = [0.0; 7];
            for i in 0..7 {
                y[i] = la * ya[i] + lb * yb[i] + ld * yd[i];
            }
            y
        })
        .collect()
}

/// What a family needs to be traced.
pub struct Family<'a> {
    /// Name used in errors (`phase 1 (lift)` ...).
    pub phase: &'static str,
    /// Name of the control in errors.
    pub control_name: &'static str,
    /// Problem at a control value.
    pub build: &'a dyn Fn(f64) -> Problem,
    /// Guess at a control value when no previous state is usable (first step only).
    pub first_guess: &'a dyn Fn(f64) -> Vec<[f64; 7]>,
}

/// Trace a family from `c0` to `c1`. `start` is the solved state at c0 when there is one
/// (it is returned first); otherwise c0 is a degenerate state the caller adds itself and
/// tracing starts at `c0 + dc0`. Steps adapt so consecutive gripper positions are about
/// `spacing` apart, with at least `min_states` states including the ends.
pub fn trace(
    fam: &Family<'_>,
    c0: f64,
    c1: f64,
    start: Option<Step>,
    dc0: f64,
    spacing: f64,
    min_states: usize,
) -> Result<Vec<Step>, GarmentError> {
    let span = c1 - c0;
    let dir = span.signum();
    let max_dc = span.abs() / (min_states.max(2) - 1) as f64;
    let mut dc = dc0.abs().min(max_dc).max(1e-12 * span.abs());
    let mut out: Vec<Step> = Vec::new();
    let mut prev_grip: Option<State> = start.as_ref().map(|s| s.grip);
    if let Some(s) = start {
        out.push(s);
    }
    let mut c = c0;
    // The factors of the last Jacobian, carried from state to state.
    let mut factors: Option<BandLu> = None;
    let stalled = |c: f64| GarmentError::NotConverged {
        phase: fam.phase,
        control_name: fam.control_name,
        control: c,
        reason: super::bvp::StopReason::IterationLimit,
    };
    while dir * (c1 - c) > 1e-12 * span.abs() {
        if dc < defaults::MIN_STEP * span.abs() || out.len() > defaults::MAX_STATES {
            return Err(stalled(c));
        }
        let mut halvings = 0;
        let mut rejections = 0;
        loop {
            let mut cn = c + dir * dc;
            if dir * (c1 - cn) < 0.3 * dc {
                cn = c1;
            }
            let guess = match out.len() {
                0 => (fam.first_guess)(cn),
                1 => out[0].nodes.clone(),
                2 => extrapolate(&out[0], &out[1], cn),
                n => extrapolate3(&out[n - 3], &out[n - 2], &out[n - 1], cn),
            };
            let solved = solve_reusing(
                fam.phase,
                fam.control_name,
                cn,
                (fam.build)(cn),
                guess,
                &mut factors,
            )
            .and_then(|s| {
                // A gripper below the table is a spurious branch (garment through the
                // table): treat it as a failed step.
                if s.grip[5] < 0.0 {
                    Err(GarmentError::NotConverged {
                        phase: fam.phase,
                        control_name: fam.control_name,
                        control: cn,
                        reason: super::bvp::StopReason::IterationLimit,
                    })
                } else {
                    Ok(s)
                }
            });
            match solved {
                Ok(step) => {
                    let moved = prev_grip.map(|g| {
                        ((step.grip[4] - g[4]).powi(2) + (step.grip[5] - g[5]).powi(2)).sqrt()
                    });
                    // Reject a step that moved the gripper much more than requested.
                    if let Some(m) = moved {
                        if m > defaults::MAX_TRAVEL * spacing
                            && rejections < defaults::MAX_REJECTIONS
                        {
                            rejections += 1;
                            dc = dir * (cn - c) * (spacing / m).max(0.1);
                            continue;
                        }
                    }
                    let mut f = match moved {
                        Some(m) if m > 0.0 => {
                            (spacing / m).clamp(defaults::STEP_FACTOR.0, defaults::STEP_FACTOR.1)
                        }
                        _ => defaults::STEP_FACTOR.1,
                    };
                    if step.jacobians > defaults::SLOW_JACOBIANS {
                        f = f.min(0.5);
                    }
                    dc = (dir * (cn - c) * f).min(max_dc);
                    c = cn;
                    prev_grip = Some(step.grip);
                    out.push(step);
                    break;
                }
                Err(e) => {
                    halvings += 1;
                    if halvings > defaults::MAX_HALVINGS {
                        return Err(e);
                    }
                    dc *= 0.5;
                }
            }
        }
    }
    Ok(out)
}
