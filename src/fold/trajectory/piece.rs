//! A step's smooth path: the spline through its knots, its grid, its timing, and the
//! plan states sampled from it.

use super::*;
use crate::task::TaskScratch;
use rayon::prelude::*;

/// A step's smooth path, its grid and its timing.
pub(super) struct Piece {
    pub(super) kind: StepKind,
    /// The path: first the spline through the knots; once the grid is sampled, the spline
    /// through the grid states (so that its derivatives are those of the states). The
    /// knots, their states and `monotone` describe the first one, used to sample the grid.
    pub(super) spline: CubicSpline,
    /// The parameters of the knots the piece was built from.
    pub(super) knot_s: Vec<f64>,
    /// The progress coordinate through the knots, monotone as the step requires.
    pub(super) monotone: Option<MonotoneCubic>,
    /// The knots' states (exact at the knots).
    pub(super) knot_states: Vec<Vec<f64>>,
    /// Held coordinates of a closed-chain step, and its progress coordinate.
    pub(super) locks: Vec<(usize, f64)>,
    pub(super) progress: Option<usize>,
    pub(super) closed: bool,
    pub(super) grid: Vec<f64>,
    pub(super) grid_states: Vec<Vec<f64>>,
    /// q'(s), q''(s) of the robot joints at the grid points.
    pub(super) dq: Vec<Vec<f64>>,
    pub(super) ddq: Vec<Vec<f64>>,
    pub(super) timing: Parametrisation,
}

/// Buffers for the projections of one build: the reduced constraint of the step being
/// projected (its locks and progress held; the progress value moved per sample) and its
/// projection buffers.
pub(super) struct Scratch<'a> {
    pub(super) fixed: Option<(StepKind, Fixed<'a>, ProjectScratch)>,
    pub(super) y: Vec<f64>,
    pub(super) d1: Vec<f64>,
    pub(super) d2: Vec<f64>,
    /// Closure tolerance of the projections ([`TimingOptions::tolerance`]).
    pub(super) tolerance: f64,
}

impl Scratch<'_> {
    /// Empty buffers for `n` coordinates, projecting to `tolerance`.
    pub(super) fn new(n: usize, tolerance: f64) -> Self {
        Scratch {
            fixed: None,
            y: vec![0.0; n],
            d1: vec![0.0; n],
            d2: vec![0.0; n],
            tolerance,
        }
    }
}

impl Piece {
    /// The piece through `knot_states` at parameters `s`, not yet sampled or timed (None
    /// if the parameters do not increase).
    fn through(
        kind: StepKind,
        s: Vec<f64>,
        knot_states: Vec<Vec<f64>>,
        locks: Vec<(usize, f64)>,
        progress: Option<usize>,
        closed: bool,
    ) -> Option<Piece> {
        let spline = CubicSpline::natural(s.clone(), knot_states.clone())?;
        let monotone = progress.and_then(|p| {
            MonotoneCubic::new(s.clone(), knot_states.iter().map(|x| x[p]).collect())
        });
        Some(Piece {
            kind,
            spline,
            knot_s: s,
            monotone,
            knot_states,
            locks,
            progress,
            closed,
            grid: vec![],
            grid_states: vec![],
            dq: vec![],
            ddq: vec![],
            timing: Parametrisation {
                sd: vec![],
                sdd: vec![],
                t: vec![],
            },
        })
    }

    /// The knot intervals where the finite-difference velocity or acceleration of the
    /// grid states (verify's formulas) exceeds a limit by more than half of `slack`.
    pub(super) fn fast_intervals(
        &self,
        velocity: &[f64],
        limits: &[f64],
        slack: f64,
    ) -> Vec<usize> {
        let (x, t) = (&self.grid_states, &self.timing.t);
        let mut out: Vec<usize> = Vec::new();
        for i in 1..x.len().saturating_sub(1) {
            let (h1, h2) = (t[i] - t[i - 1], t[i + 1] - t[i]);
            if !(h1 > 0.0 && h2 > 0.0) {
                continue;
            }
            let fast = limits.iter().enumerate().any(|(j, &lim)| {
                let (v1, v2) = ((x[i][j] - x[i - 1][j]) / h1, (x[i + 1][j] - x[i][j]) / h2);
                let a = 2.0 * (v2 - v1) / (h1 + h2);
                let vl = velocity[j] * (1.0 + 0.5 * slack);
                a.abs() > lim * (1.0 + 0.5 * slack) || v1.abs() > vl || v2.abs() > vl
            });
            if fast {
                for s in [self.grid[i - 1], self.grid[i + 1]] {
                    let iv = self.knot_interval(s);
                    if !out.contains(&iv) {
                        out.push(iv);
                    }
                }
            }
        }
        out
    }

    /// The interval of the knots the piece was built from that holds s.
    pub(super) fn knot_interval(&self, s: f64) -> usize {
        let k = &self.knot_s;
        k.partition_point(|&v| v <= s).clamp(1, k.len() - 1) - 1
    }

    /// The state at s: the spline's value, with the progress coordinate kept between its
    /// knots' values and, in a closed-chain step, projected onto the manifold with the
    /// locks and the progress held; exact at a knot.
    pub(super) fn state_at<'a>(
        &self,
        task: &'a FoldTask,
        s: f64,
        sc: &mut Scratch<'a>,
    ) -> Vec<f64> {
        let knots = self.spline.knots();
        if let Some(k) = knots.iter().position(|&v| v == s) {
            return self.knot_states[k].clone();
        }
        self.spline.eval(s, &mut sc.y, &mut sc.d1, &mut sc.d2);
        let mut x = sc.y.clone();
        if let (Some(p), Some(mono)) = (self.progress, &self.monotone) {
            x[p] = mono.eval(s);
        }
        self.project_sample(task, x, sc)
    }

    /// `x` with the piece's locks in place and, in a closed-chain step, projected onto
    /// the manifold with the locks and its progress value held (within the step's ranges
    /// if the plain projection leaves them).
    pub(super) fn project_sample<'a>(
        &self,
        task: &'a FoldTask,
        mut x: Vec<f64>,
        sc: &mut Scratch<'a>,
    ) -> Vec<f64> {
        for &(i, v) in &self.locks {
            x[i] = v;
        }
        if !self.closed {
            return x;
        }
        // One reduced constraint per step (a build times every step once, and a step's
        // locks are the same for all its samples); the progress value moves per sample.
        if !matches!(&sc.fixed, Some((k, _, _)) if *k == self.kind) {
            let mut held = self.locks.clone();
            held.extend(self.progress.map(|p| (p, x[p])));
            let c = Fixed::new(task, &held);
            let ps = ProjectScratch::for_constraint(&c);
            sc.fixed = Some((self.kind, c, ps));
        }
        let (_, c, ps) = sc.fixed.as_mut().expect("just set");
        if let Some(p) = self.progress {
            c.hold(p, x[p]);
        }
        let c = &*c;
        let start = c.reduce(&x);
        let mut xr = start.clone();
        let opts = ProjectOptions {
            tolerance: sc.tolerance,
            ..ProjectOptions::default()
        };
        // Not converging leaves the sample off the manifold; verify finds it and the
        // interval is refined.
        let _ = project(c, &mut xr, &opts, ps);
        let mut out = x.clone();
        c.expand(&xr, &mut out);
        let step = task.step(self.kind);
        if task.range_violation(step, &out).is_some() {
            // The spline overshoots a range next to a knot at its bound: projected within
            // the ranges instead (the path runs along the bound there).
            let mut xr = start;
            let bopts = BoundedOptions {
                tolerance: sc.tolerance,
                ..BoundedOptions::default()
            };
            let (lo, hi) = (c.reduce(&step.lower), c.reduce(&step.upper));
            if project_bounded(c, &mut xr, &lo, &hi, &bopts).converged() {
                c.expand(&xr, &mut out);
            }
        }
        out
    }
}

/// `knots` without the knots that repeat the one before (the last kept knot is replaced
/// by the step's last state).
pub(super) fn distinct(states: &[Vec<f64>], knots: &[usize]) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::with_capacity(knots.len());
    for &k in knots {
        match out.last() {
            Some(&prev) if dist(&states[prev], &states[k]) < 1e-12 => {
                if k + 1 == states.len() {
                    *out.last_mut().expect("not empty") = k;
                }
            }
            _ => out.push(k),
        }
    }
    out
}

/// One knot more in interval `iv` of a piece: the planned state halfway between its knots,
/// or, where they are neighbours, a new state halfway along their segment (projected in a
/// closed-chain step).
pub(super) fn refine<'a>(
    task: &'a FoldTask,
    piece: &Piece,
    raw: &mut Vec<Vec<f64>>,
    knots: &mut Vec<usize>,
    iv: usize,
    sc: &mut Scratch<'a>,
) -> bool {
    if iv + 1 >= knots.len() {
        return false;
    }
    let (a, b) = (knots[iv], knots[iv + 1]);
    if b > a + 1 {
        knots.insert(iv + 1, (a + b) / 2);
        return true;
    }
    let mid: Vec<f64> = raw[a]
        .iter()
        .zip(&raw[b])
        .map(|(x, y)| 0.5 * (x + y))
        .collect();
    let mid = if piece.closed {
        let line = Piece::through(
            piece.kind,
            vec![0.0, 1.0],
            vec![raw[a].clone(), raw[b].clone()],
            piece.locks.clone(),
            piece.progress,
            true,
        )
        .expect("two knots at 0 and 1");
        line.state_at(task, 0.5, sc)
    } else {
        mid
    };
    raw.insert(b, mid);
    for k in knots.iter_mut().skip(iv + 1) {
        *k += 1;
    }
    knots.insert(iv + 1, b);
    true
}

/// The spline through the knots and its grid, with every grid state.
// The step's planned states, its knots and their grid densities are three views of one
// step that the refinement loop edits separately.
#[allow(clippy::too_many_arguments)]
pub(super) fn build_piece<'a>(
    task: &'a FoldTask,
    kind: StepKind,
    raw: &[Vec<f64>],
    knots: &[usize],
    density: &[usize],
    timing: &TimingOptions,
    segment_tolerance: f64,
    sc: &mut Scratch<'a>,
) -> Result<Piece, String> {
    let nr = task.robot().dof();
    let step = task.step(kind);
    let knot_states: Vec<Vec<f64>> = knots.iter().map(|&k| raw[k].clone()).collect();
    let mut s = vec![0.0];
    for w in knot_states.windows(2) {
        s.push(s.last().expect("not empty") + dist(&w[0], &w[1]));
    }
    // The step's locks (the joints the task holds among them); the approach moves the
    // robot joints only.
    let mut locks = step.lock_values(&knot_states[0]);
    if !step.closed {
        for (i, &v) in knot_states[0].iter().enumerate().skip(nr) {
            if !locks.iter().any(|&(j, _)| j == i) {
                locks.push((i, v));
            }
        }
    }
    // A step that does not move is one state at rest.
    if knot_states.len() < 2 {
        let x = knot_states[0].clone();
        let mut p = Piece::through(
            kind,
            vec![0.0, 1.0],
            vec![x.clone(), x.clone()],
            locks,
            None,
            step.closed,
        )
        .expect("two knots at 0 and 1");
        p.progress = step.progress;
        p.grid = vec![0.0];
        p.grid_states = vec![x];
        p.dq = vec![vec![0.0; nr]];
        p.ddq = vec![vec![0.0; nr]];
        p.timing.sd = vec![0.0];
        p.timing.t = vec![0.0];
        return Ok(p);
    }
    let mut piece = Piece::through(
        kind,
        s.clone(),
        knot_states,
        locks,
        step.progress,
        step.closed,
    )
    .ok_or_else(|| "the knots are not distinct".to_string())?;
    let mut grid = vec![0.0];
    for k in 0..s.len() - 1 {
        let (a, b) = (&piece.knot_states[k], &piece.knot_states[k + 1]);
        let jump = crate::planner::max_abs_diff(&a[..nr], &b[..nr]);
        let m = ((jump / timing.sample_step).ceil() as usize).max(1) * density[k];
        for j in 1..m {
            grid.push(s[k] + (s[k + 1] - s[k]) * j as f64 / m as f64);
        }
        grid.push(s[k + 1]);
    }
    // Each grid state is its own projection (from the spline's point): on both threads,
    // the same states as one at a time.
    let n = piece.knot_states[0].len();
    let states: Vec<Vec<f64>> = grid
        .par_iter()
        .with_min_len(GRID_CHUNK)
        .map_init(
            || Scratch::new(n, timing.tolerance),
            |sc, &g| piece.state_at(task, g, sc),
        )
        .collect();
    piece.grid_states = states;
    // Where the chord between two grid states leaves the manifold by more than half the
    // segment tolerance at its quarter points (the path curves fast there), the interval
    // is halved, up to four times.
    if piece.closed {
        let far = |a: &[f64], b: &[f64], (ts, mid): &mut (TaskScratch, Vec<f64>)| {
            [0.25, 0.5, 0.75].iter().any(|&u| {
                for (m, (x, y)) in mid.iter_mut().zip(a.iter().zip(b)) {
                    *m = x + u * (y - x);
                }
                task.residual(mid, ts) > 0.5 * segment_tolerance
            })
        };
        let buffers = || (task.scratch(), vec![0.0; n]);
        // The first grid's intervals tested on both threads; an interval's test depends
        // on its ends alone, so the halvings below are those of testing one at a time.
        let gs = &piece.grid_states;
        let mut known: Vec<Option<bool>> = (0..grid.len() - 1)
            .into_par_iter()
            .with_min_len(GRID_CHUNK)
            .map_init(buffers, |b, i| Some(far(&gs[i], &gs[i + 1], b)))
            .collect();
        let mut b = buffers();
        let mut i = 0;
        let mut depth = vec![0u8; grid.len()];
        while i + 1 < grid.len() {
            let (a, c) = (&piece.grid_states[i], &piece.grid_states[i + 1]);
            let far = known[i].unwrap_or_else(|| far(a, c, &mut b));
            if depth[i] < 4 && far {
                let g = 0.5 * (grid[i] + grid[i + 1]);
                let x = piece.state_at(task, g, sc);
                grid.insert(i + 1, g);
                piece.grid_states.insert(i + 1, x);
                known[i] = None;
                known.insert(i + 1, None);
                depth[i] += 1;
                let d = depth[i];
                depth.insert(i + 1, d);
                continue;
            }
            i += 1;
        }
    }
    // The projection moves the samples off the first spline (by its distance from the
    // manifold, which vanishes at the knots): the path is the spline through the samples.
    piece.spline = CubicSpline::natural(grid.clone(), piece.grid_states.clone())
        .ok_or_else(|| "the grid is not increasing".to_string())?;
    for &g in &grid {
        piece.spline.eval(g, &mut sc.y, &mut sc.d1, &mut sc.d2);
        piece.dq.push(sc.d1[..nr].to_vec());
        piece.ddq.push(sc.d2[..nr].to_vec());
    }
    piece.grid = grid;
    Ok(piece)
}

/// Grid states a thread projects at least, in one go, when a piece's grid is projected on
/// several threads (a choice to keep the splits few; not measured against other values).
const GRID_CHUNK: usize = 16;

/// Times a piece from rest to rest: TOPP-RA under the joint limits and, while a gripper
/// holds the garment, the tool-speed limit (sdot <= v_tool / |dp/ds| for every tool
/// centre point p, dp/ds by differences of forward kinematics along the grid).
pub(super) fn time_piece(
    task: &FoldTask,
    piece: &mut Piece,
    timing: &TimingOptions,
    bounds: &JointBounds,
    slow: &[f64],
    fk: &mut FkData,
) -> Result<(), String> {
    let n = piece.grid.len();
    if n < 2 {
        return Ok(());
    }
    let robot = task.robot();
    let nr = robot.dof();
    let sd_max = if piece.closed {
        let frames = task.gripper_frames();
        let mut pos: Vec<Vec<nalgebra::Vector3<f64>>> = Vec::with_capacity(n);
        for x in &piece.grid_states {
            robot
                .forward_kinematics(&x[..nr], fk)
                .map_err(|e| format!("forward kinematics: {e}"))?;
            pos.push(
                frames
                    .iter()
                    .map(|(_, f)| fk.pose(*f).translation.vector)
                    .collect(),
            );
        }
        (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                let ds = piece.grid[b] - piece.grid[a];
                let speed = (0..frames.len())
                    .map(|k| (pos[b][k] - pos[a][k]).norm() / ds)
                    .fold(0.0, f64::max);
                if speed > 0.0 {
                    timing.tool_speed / speed
                } else {
                    f64::MAX
                }
            })
            .collect()
    } else {
        vec![]
    };
    let grid = PathGrid {
        s: piece.grid.clone(),
        dq: piece.dq.clone(),
        ddq: piece.ddq.clone(),
        sd_max,
        acceleration_scale: piece
            .grid
            .iter()
            .map(|&g| slow.get(piece.knot_interval(g)).copied().unwrap_or(1.0))
            .collect(),
    };
    piece.timing = parametrise(&grid, bounds, 0.0, 0.0).map_err(|e| e.to_string())?;
    Ok(())
}

/// The plan's states, and for each the (piece, knot interval) it belongs to. At the grid
/// points: each grid state with v = x' sdot and a = x' sddot + x'' sdot^2 (sddot of the
/// interval that starts there). At a rate: between two grid points every coordinate
/// follows the quintic in time that meets both ends' position, velocity and acceleration
/// (the interval's sddot at both ends, where the timing keeps the limits), which is how a
/// trajectory controller interpolates them; the samples of a closed-chain step are then
/// projected onto its manifold.
pub(super) fn sample<'a>(
    task: &'a FoldTask,
    pieces: &[Piece],
    timing: &TimingOptions,
    nr: usize,
    sc: &mut Scratch<'a>,
) -> (Plan, Vec<(usize, usize)>) {
    let mut states = Vec::new();
    let mut owners = Vec::new();
    let mut t0 = 0.0;
    for (k, p) in pieces.iter().enumerate() {
        let n = p.grid.len();
        if n < 2 {
            states.push(PlanState {
                step: p.kind,
                x: p.grid_states[0].clone(),
                t: t0,
                v: vec![0.0; nr],
                a: vec![0.0; nr],
            });
            owners.push((k, 0));
            continue;
        }
        let dim = p.spline.dim();
        // x' and x'' of every coordinate at the grid points.
        let (mut y, mut d1s, mut d2s) =
            (vec![0.0; dim], Vec::with_capacity(n), Vec::with_capacity(n));
        for &g in &p.grid {
            let (mut d1, mut d2) = (vec![0.0; dim], vec![0.0; dim]);
            p.spline.eval(g, &mut y, &mut d1, &mut d2);
            d1s.push(d1);
            d2s.push(d2);
        }
        let (sd, sdd) = (&p.timing.sd, &p.timing.sdd);
        // Velocity and acceleration of every coordinate at grid point i, on interval `iv`.
        let motion = |i: usize, iv: usize| -> (Vec<f64>, Vec<f64>) {
            (
                (0..dim).map(|j| d1s[i][j] * sd[i]).collect(),
                (0..dim)
                    .map(|j| d1s[i][j] * sdd[iv] + d2s[i][j] * sd[i] * sd[i])
                    .collect(),
            )
        };
        let mut push = |x: Vec<f64>, t: f64, v: &[f64], a: &[f64], s: f64| {
            states.push(PlanState {
                step: p.kind,
                x,
                t: t0 + t,
                v: v[..nr].to_vec(),
                a: a[..nr].to_vec(),
            });
            owners.push((k, p.knot_interval(s)));
        };
        match timing.rate {
            None => {
                for i in 0..n {
                    let (v, a) = motion(i, i.min(n - 2));
                    push(p.grid_states[i].clone(), p.timing.t[i], &v, &a, p.grid[i]);
                }
            }
            Some(rate) => {
                let total = p.timing.duration();
                let count = (total * rate).floor() as usize;
                let mut times: Vec<f64> = (0..=count).map(|c| c as f64 / rate).collect();
                if total - times.last().copied().unwrap_or(0.0) > 1e-9 {
                    times.push(total);
                }
                let mut i = 0;
                for &t in &times {
                    while i + 2 < n && p.timing.t[i + 1] <= t {
                        i += 1;
                    }
                    let (t_a, t_b) = (p.timing.t[i], p.timing.t[i + 1]);
                    let h = t_b - t_a;
                    let tau = ((t - t_a) / h).clamp(0.0, 1.0);
                    if tau == 0.0 || tau == 1.0 {
                        let g = if tau == 0.0 { i } else { i + 1 };
                        let (v, a) = motion(g, i);
                        push(p.grid_states[g].clone(), t, &v, &a, p.grid[g]);
                        continue;
                    }
                    let ((v0, a0), (v1, a1)) = (motion(i, i), motion(i + 1, i));
                    let (xa, xb) = (&p.grid_states[i], &p.grid_states[i + 1]);
                    let mut x = vec![0.0; dim];
                    let (mut v, mut a) = (vec![0.0; dim], vec![0.0; dim]);
                    for j in 0..dim {
                        (x[j], v[j], a[j]) =
                            quintic([xa[j], v0[j], a0[j]], [xb[j], v1[j], a1[j]], h, tau);
                    }
                    if let Some(pi) = p.progress {
                        x[pi] = x[pi].clamp(xa[pi].min(xb[pi]), xa[pi].max(xb[pi]));
                    }
                    let s = p.grid[i] + tau * (p.grid[i + 1] - p.grid[i]);
                    let x = p.project_sample(task, x, sc);
                    push(x, t, &v, &a, s);
                }
            }
        }
        t0 += p.timing.duration();
    }
    let plan = Plan {
        coordinates: task.coordinates().to_vec(),
        robot_joints: task
            .robot()
            .joint_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        states,
        timing: None,
    };
    (plan, owners)
}
