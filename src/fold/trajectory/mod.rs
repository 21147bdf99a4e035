//! The executable trajectory of a plan: a smooth geometric path per step, timed
//! time-optimally under the robot's velocity and acceleration limits and the garment's
//! tool-speed limit, sampled into plan states that carry velocities and accelerations.
//!
//! Each step is one piece that starts and ends at rest (the gripper closes at the end of
//! the grasp and opens at the end of the fold). A piece's geometry is the natural cubic
//! spline ([`crate::planner::spline`]) through knots taken from the step's planned states,
//! parametrised by chord length over all coordinates. The spline is sampled on a grid (no
//! joint moves more than [`TimingOptions::sample_step`] between grid points); in a
//! closed-chain step every sample is projected back onto the step's manifold with its locks
//! and its progress value held, so closure holds at every state. TOPP-RA
//! ([`crate::planner::toppra`]) times the grid. The states are the grid points, or, with a
//! controller rate, the trajectory sampled at that rate.
//!
//! The plan is then checked by [`verify()`](crate::fold::verify::verify). Where a state or a segment of the samples
//! fails a geometric check (collision, closure, range, joint step), the spline left the
//! planned path there: the knot interval that owns it gets a knot more (one of the planned
//! states between its knots, or a new state halfway, projected), and the step is built
//! again, up to [`TimingOptions::refinements`] times.

use serde::{Deserialize, Serialize};

use super::failure::AttemptFailure;
use super::plan::{Plan, PlanState};
use super::verify::{verify_until, VerifyOptions, VerifyReport};
use crate::manifold::{
    project, project_bounded, BoundedOptions, Fixed, ProjectOptions, ProjectScratch,
};
use crate::planner::geodesic::dist;
use crate::planner::spline::{quintic, CubicSpline, MonotoneCubic};
use crate::planner::toppra::{parametrise, JointBounds, Parametrisation, PathGrid, Scheme};
use crate::planner::Deadline;
use crate::robot::FkData;
use crate::task::{FoldTask, StepKind};

mod piece;

use piece::{build_piece, distinct, refine, sample, time_piece, Piece, Scratch};

/// Largest joint move between consecutive grid points of the timing, rad: fine enough
/// that the limits kept at the grid points hold between them within a few per mille
/// (the curved-path test of [`crate::planner::toppra`] converges on grids this fine),
/// and well under the plan's joint step.
pub const SAMPLE_STEP: f64 = 0.02;

/// The fraction of each acceleration limit the timing uses. The timing keeps its limits
/// at both ends of every grid interval; inside one the acceleration q' sddot + q'' sdot^2
/// can exceed them by the change of the path's curvature over the interval, which
/// reached 2.1 % on the towel's fold step (a finite-difference acceleration of 5.105
/// rad/s^2 under a 5 rad/s^2 limit, seed 1, 2026-12-17). 3 % below the limit keeps the
/// motion within it, for about 1.5 % more time where accelerations bind.
pub const ACCELERATION_MARGIN: f64 = 0.97;

/// How many times the knots of a step may be refined before the attempt is given up.
pub const TIMING_REFINEMENTS: usize = 8;

/// The settings of the timing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimingOptions {
    /// Largest joint move between grid points, rad.
    pub sample_step: f64,
    /// Largest speed of any tool centre point while it holds the garment (grasp, fold,
    /// release), m/s.
    pub tool_speed: f64,
    /// Sample the timed path at this rate, Hz, instead of at the grid points.
    pub rate: Option<f64>,
    /// Knot refinements allowed.
    pub refinements: usize,
    /// Closure tolerance of the projections of the spline's samples onto their step's
    /// manifold ([`crate::fold::FoldPlanOptions::from_task`] sets it as the continuation's:
    /// the plan's tolerance times [`crate::fold::options::FOLLOW_TOLERANCE_FACTOR`]).
    pub tolerance: f64,
    /// When to give up (the time limit of the search the timing is part of; not part of
    /// a plan file).
    #[serde(skip)]
    pub deadline: Deadline,
}

/// One step as planned: its dense states, and which of them start as the spline's knots.
#[derive(Debug, Clone)]
pub struct StepStates {
    /// The step.
    pub kind: StepKind,
    /// Its states as planned (every straight segment between them passes verify).
    pub states: Vec<Vec<f64>>,
    /// Indices into `states` of the first knots, increasing, first and last included.
    pub knots: Vec<usize>,
}

/// The timing of one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepTiming {
    /// The step.
    pub step: StepKind,
    /// Knots of its spline.
    pub knots: usize,
    /// Grid points of its timing.
    pub grid: usize,
    /// Its duration, s.
    pub duration: f64,
}

/// What the timing did, for the plan file and the summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimingReport {
    /// The method.
    pub method: String,
    /// Velocity limits used, rad/s (or m/s), per robot joint.
    pub velocity_limits: Vec<f64>,
    /// Acceleration limits used per robot joint (None where the robot gives none).
    pub acceleration_limits: Vec<Option<f64>>,
    /// The tool-speed limit, m/s.
    pub tool_speed: f64,
    /// The rate the states were sampled at, Hz (None: the grid points).
    pub rate: Option<f64>,
    /// Rounds of knot refinement taken.
    pub refinements: usize,
    /// Per step.
    pub steps: Vec<StepTiming>,
    /// Time spent, s, verify's included.
    pub seconds: f64,
    /// Verify's share of it, s.
    pub verify_seconds: f64,
}

/// Builds the pieces, times them, samples them into a plan and verifies it, refining the
/// knots where the samples fail a geometric check.
pub fn timed_plan(
    task: &FoldTask,
    steps: &[StepStates],
    timing: &TimingOptions,
    vopts: &VerifyOptions,
) -> Result<(Plan, VerifyReport, TimingReport), AttemptFailure> {
    let clock = std::time::Instant::now();
    let mut raw: Vec<Vec<Vec<f64>>> = steps.iter().map(|s| s.states.clone()).collect();
    let mut knots: Vec<Vec<usize>> = steps
        .iter()
        .map(|s| distinct(&s.states, &s.knots))
        .collect();
    // Factor on the acceleration limits per knot interval.
    let mut slow: Vec<Vec<f64>> = knots
        .iter()
        .map(|k| vec![1.0; k.len().saturating_sub(1)])
        .collect();
    // Grid points per knot interval, as a multiple of what the sample step asks for.
    let mut density: Vec<Vec<usize>> = knots
        .iter()
        .map(|k| vec![1; k.len().saturating_sub(1)])
        .collect();
    let robot = task.robot();
    let nr = robot.dof();
    let bounds = JointBounds {
        velocity: robot.velocity_limits(),
        acceleration: robot
            .acceleration_limits()
            .iter()
            .map(|a| a.map_or(f64::INFINITY, |a| a * ACCELERATION_MARGIN))
            .collect(),
        scheme: Scheme::Interpolation,
    };
    let mut sc = Scratch::new(task.coordinates().len(), timing.tolerance);
    let mut verify_seconds = 0.0;
    let accel: Vec<f64> = robot
        .acceleration_limits()
        .iter()
        .map(|a| a.unwrap_or(f64::INFINITY))
        .collect();
    // A step's piece is a function of its states, knots, densities and slow factors: one
    // whose inputs did not change since it was built is used again as it is.
    let mut pieces: Vec<Piece> = Vec::with_capacity(steps.len());
    let mut stale = vec![true; steps.len()];
    for round in 0..=timing.refinements {
        // The steps whose pieces are stale, built side by side (each from its own inputs
        // only, so in any order the same); the first failure in step order is the one
        // returned, as one at a time.
        let mut prev: Vec<Option<Piece>> =
            std::mem::take(&mut pieces).into_iter().map(Some).collect();
        prev.resize_with(steps.len(), || None);
        let mut built: Vec<Option<Result<(Piece, bool), AttemptFailure>>> =
            (0..steps.len()).map(|_| None).collect();
        let inputs = raw
            .iter_mut()
            .zip(knots.iter_mut())
            .zip(density.iter_mut())
            .zip(slow.iter_mut())
            .map(|(((r, k), d), s)| StepInputs {
                raw: r,
                knots: k,
                density: d,
                slow: s,
            });
        let limits = (&bounds, accel.as_slice());
        rayon::scope(|scope| {
            for ((((st, old), out), inputs), &stale_k) in steps
                .iter()
                .zip(prev)
                .zip(built.iter_mut())
                .zip(inputs)
                .zip(stale.iter())
            {
                match old {
                    Some(p) if !stale_k => *out = Some(Ok((p, false))),
                    _ => scope.spawn(move |_| {
                        *out = Some(build_step(task, st, inputs, timing, vopts, limits));
                    }),
                }
            }
        });
        for (k, b) in built.into_iter().enumerate() {
            let (piece, again) = b.expect("every step is built or kept")?;
            stale[k] = again;
            pieces.push(piece);
        }
        let (plan, owners) = sample(task, &pieces, timing, nr, &mut sc);
        let tv = std::time::Instant::now();
        let Some(report) = verify_until(task, &plan, vopts, &|| timing.deadline.passed()) else {
            return Err(AttemptFailure::TimeLimit);
        };
        verify_seconds += tv.elapsed().as_secs_f64();
        let report_timing = || TimingReport {
            method: "TOPP-RA on a natural cubic spline per step".into(),
            velocity_limits: bounds.velocity.clone(),
            acceleration_limits: robot.acceleration_limits(),
            tool_speed: timing.tool_speed,
            rate: timing.rate,
            refinements: round,
            steps: pieces
                .iter()
                .map(|p| StepTiming {
                    step: p.kind,
                    knots: p.knot_states.len(),
                    grid: p.grid.len(),
                    duration: p.timing.duration(),
                })
                .collect(),
            seconds: clock.elapsed().as_secs_f64(),
            verify_seconds,
        };
        if report.valid {
            return Ok((plan, report, report_timing()));
        }
        // The knot intervals to refine; the plan as it is (for the caller to refuse) if
        // no violation is one a knot more can mend, or the refinements are spent.
        let mut todo: Vec<(usize, usize)> = Vec::new();
        let mut denser: Vec<(usize, usize)> = Vec::new();
        for v in &report.violations {
            let list = if GEOMETRIC.contains(&v.what.as_str()) {
                &mut todo
            } else if DYNAMIC.contains(&v.what.as_str()) {
                &mut denser
            } else {
                continue;
            };
            for i in [v.state.saturating_sub(1), v.state, v.state + 1] {
                if let Some(&o) = owners.get(i) {
                    if !list.contains(&o) {
                        list.push(o);
                    }
                }
            }
        }
        denser.retain(|&(k, iv)| {
            density[k].get(iv).is_some_and(|&d| d < MAX_DENSITY)
                || slow[k].get(iv).is_some_and(|&s| s > MIN_SLOW)
        });
        if (todo.is_empty() && denser.is_empty()) || round == timing.refinements {
            return Ok((plan, report, report_timing()));
        }
        for &(k, iv) in &denser {
            if density[k][iv] < MAX_DENSITY {
                density[k][iv] *= 2;
                stale[k] = true;
            } else if slow[k][iv] > MIN_SLOW {
                slow[k][iv] *= SLOWER;
                stale[k] = true;
            }
        }
        todo.sort_unstable();
        // From the back, so that inserted states do not shift the intervals still to do.
        for &(k, iv) in todo.iter().rev() {
            if refine(task, &pieces[k], &mut raw[k], &mut knots[k], iv, &mut sc) {
                let (d, f) = (density[k][iv], slow[k][iv]);
                density[k].insert(iv, d);
                slow[k].insert(iv, f);
                stale[k] = true;
            }
        }
    }
    unreachable!("the last round returns")
}

/// One step's inputs to its piece, refined as its piece is built.
struct StepInputs<'a> {
    raw: &'a mut Vec<Vec<f64>>,
    knots: &'a mut Vec<usize>,
    density: &'a mut Vec<usize>,
    slow: &'a mut Vec<f64>,
}

/// One step's piece, built and timed: where a sample leaves the step's ranges, its knot
/// interval gets a knot more; where the finite-difference accelerations of its states
/// exceed the limits, the grid is made denser there (or the interval's limits stricter);
/// and the step is built again, up to [`DENSER_TRIES`] times. Returns the piece and
/// whether its inputs changed after it was built (then it is stale).
fn build_step(
    task: &FoldTask,
    st: &StepStates,
    w: StepInputs<'_>,
    timing: &TimingOptions,
    vopts: &VerifyOptions,
    (bounds, accel): (&JointBounds, &[f64]),
) -> Result<(Piece, bool), AttemptFailure> {
    let mut sc = Scratch::new(task.coordinates().len(), timing.tolerance);
    let mut fk = FkData::new(task.robot());
    let mut tries = 0;
    loop {
        if timing.deadline.passed() {
            return Err(AttemptFailure::TimeLimit);
        }
        let p = build_piece(
            task,
            st.kind,
            w.raw,
            w.knots,
            w.density,
            timing,
            vopts.segment_tolerance,
            &mut sc,
        )
        .and_then(|mut p| {
            time_piece(task, &mut p, timing, bounds, w.slow, &mut fk)?;
            Ok(p)
        })
        .map_err(|why| AttemptFailure::Timing(format!("{} step: {why}", st.kind.name())))?;
        let mut again = false;
        // A sample outside the step's ranges: the spline overshoots between its knots
        // there, and gets a knot more (from the back, so that the knots still to refine
        // keep their places).
        let step = task.step(st.kind);
        let mut outside: Vec<usize> = Vec::new();
        for (x, &g) in p.grid_states.iter().zip(&p.grid) {
            if task.range_violation(step, x).is_some() {
                let iv = p.knot_interval(g);
                if !outside.contains(&iv) {
                    outside.push(iv);
                }
            }
        }
        for &iv in outside.iter().rev() {
            if refine(task, &p, w.raw, w.knots, iv, &mut sc) {
                let (d, f) = (w.density[iv], w.slow[iv]);
                w.density.insert(iv, d);
                w.slow.insert(iv, f);
                again = true;
            }
        }
        if outside.is_empty() {
            for iv in p.fast_intervals(&bounds.velocity, accel, vopts.dynamics_slack) {
                let Some(d) = w.density.get_mut(iv) else {
                    continue;
                };
                if *d < MAX_DENSITY {
                    *d *= 2;
                    again = true;
                } else if w.slow[iv] > MIN_SLOW {
                    // As dense as allowed: a stricter limit on this interval.
                    w.slow[iv] *= SLOWER;
                    again = true;
                }
            }
        }
        tries += 1;
        if !again || tries > DENSER_TRIES {
            // Out of tries, the inputs changed after this piece: stale.
            return Ok((p, again));
        }
    }
}

/// Violations a knot more can mend: the spline left the planned path there.
const GEOMETRIC: [&str; 7] = [
    "closure",
    "segment closure",
    "collision",
    "segment collision",
    "range",
    "joint step",
    "progress",
];

/// Violations a denser grid can mend: the limits hold at the grid points, and the path's
/// curvature changed too fast between them.
const DYNAMIC: [&str; 5] = [
    "velocity",
    "acceleration",
    "jerk",
    "stated acceleration",
    "stated velocity",
];

/// How many times a step is built again (knots added where samples leave the ranges, a
/// denser grid where accelerations exceed the limits) before verify sees it.
const DENSER_TRIES: usize = 5;

/// Where the grid is as dense as allowed and accelerations still exceed the limits
/// between its points (next to a sharp turn of the path, where the timing nearly stops),
/// the interval's limits are lowered by this factor, down to [`MIN_SLOW`].
const SLOWER: f64 = 0.85;

/// See [`SLOWER`].
const MIN_SLOW: f64 = 0.3;

/// The densest grid, as a multiple of the sample step's.
const MAX_DENSITY: usize = 16;
