//! Shortening of a closed-chain step on its manifold, in two passes that keep closure at
//! every state:
//! - random shortcuts (Geraerts and Overmars, "Creating high-quality paths for motion
//!   planning", IJRR 26(8), 2007, on a constraint manifold as in OMPL's constrained path
//!   simplification): two states of the step are joined by the straight line between them,
//!   sampled every [`LINE_STEPS`] joint steps and each sample projected back onto the step's manifold with
//!   the step's locks and the progress coordinate (interpolated, so it stays monotone)
//!   held. The new stretch replaces the old one if it is shorter in joint space, every
//!   projected state is in range and at least [`SHORTEN_CLEARANCE`] from contact (less
//!   where its ends are closer), its segments are free at the planner's check resolution,
//!   and no joint jumps between neighbours. Shortcuts straighten the path on the large
//!   scale;
//! - relaxation of waypoints (the discrete geodesic of an elastic band): the path is
//!   reduced to waypoints about [`WAYPOINT_SPACING`] apart, and each waypoint is moved
//!   towards the midpoint of its neighbours, [`RELAX_OVER`] times the way there
//!   (over-relaxation) or else the plain way, and projected (progress included, so it
//!   stays monotone) where that is in range, keeps its clearance and shortens the path,
//!   over up to [`RELAX_SWEEPS`] sweeps or until a sweep gains less than [`RELAX_GAIN`];
//!   the last waypoint may slide within the step's end. A sweep moves the odd waypoints,
//!   then the even ones (red-black Gauss-Seidel): no two waypoints moved together are
//!   neighbours, so each half-sweep's moves are independent and run on two threads.
//!   The waypoints are then joined by projected lines checked as the shortcuts are. This
//!   removes the small-scale detours that no shortcut between two states of the path can
//!   remove, because each waypoint leaves the path.
//!
//! Closure, ranges and collisions along the timing's spline through these states are left
//! to the timing, which verifies its samples and adds these states back as knots where a
//! check fails.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::manifold::{
    project, project_bounded, BoundedOptions, Fixed, ProjectOptions, ProjectScratch,
};
use crate::planner::geodesic::dist;
use crate::planner::{max_abs_diff, SegmentWalk};
use crate::task::{FoldTask, Step, StepKind, TaskScratch};

/// How hard to try.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortenOptions {
    /// Shortcut attempts.
    pub attempts: usize,
    /// Sweeps of the waypoint relaxation after the shortcuts; 0 for none.
    pub sweeps: usize,
    /// The relaxation may move the last state within the step's end (its progress and
    /// the locks held); the caller then plans the next step from where this one ends.
    pub free_end: bool,
    /// The plan's joint step, rad: a projected line's samples are [`LINE_STEPS`] of it
    /// apart.
    pub max_joint_step: f64,
    /// Closure tolerance of the projected states (the continuation's,
    /// [`super::continuation::FollowOptions::tolerance`]).
    pub tolerance: f64,
    /// Seed of the choice of the states joined.
    pub seed: u64,
}

/// Spacing of a projected line's samples, in joint steps ([`ShortenOptions::max_joint_step`]):
/// the shortened states are the knots' candidates ([`super::pipeline::KNOT_SPACING`], 5
/// joint steps) and the states the timing adds back as knots, not the plan's states (the
/// timing's spline samples, which verify checks at the joint step), and the segments
/// between them are walked at the check resolution as before. Over the towel's seeds 1-40
/// (2026-12-25), against samples one joint step apart: the main job's planning time median
/// 0.088 -> 0.078 s, the plans' joint paths 562.75 -> 561.39 rad and durations 366.84 ->
/// 365.60 s in all, the smallest clearance of the 40 plans 4 -> 5 mm (their sum 0.504 ->
/// 0.443 m); seeds 41-80 alike (579.98 -> 576.93 rad, 377.45 -> 376.24 s). Three steps
/// took the smallest clearance to 2 mm, four lengthened the plans (575.64 rad on 1-40).
pub const LINE_STEPS: f64 = 2.0;

/// A shortcut is tried only if its chord is this fraction shorter than the stretch it
/// would replace.
const MIN_GAIN: f64 = 0.02;

/// Largest joint move between the waypoints of the relaxation, rad: the knot spacing of the
/// timing's spline ([`super::pipeline::KNOT_SPACING`]), so that the relaxation moves the
/// states the spline is built through and no finer wobble is left to the spline.
pub const WAYPOINT_SPACING: f64 = 0.25;

/// Sweeps of the waypoint relaxation, at most: on the towel's fold (seed 1, ends fixed) the
/// waypoints' length fell from 8.45 to 8.34 rad within 15 sweeps and not at all after
/// them; 100 sweeps gave the joint paths of 30 on seeds 1-5 within 0.02 rad (an earlier
/// build of the relaxation).
pub const RELAX_SWEEPS: usize = 30;

/// The relaxation stops after a sweep that shortened the waypoints' path by less than this
/// fraction of its length (towel, seed 4: 1e-4 of 7.94 rad, at sweep 12 of 30, where the
/// sweeps to 30 gain 0.006 rad more).
pub const RELAX_GAIN: f64 = 1e-4;

/// Over-relaxation of the waypoint moves: an interior waypoint moves this many times the
/// way to its neighbours' midpoint (1 is plain red-black Gauss-Seidel; below 2 the move
/// stays between the neighbours' progress).
pub const RELAX_OVER: f64 = 1.5;

/// Clearance a shortened path keeps, m: every new state at least this far from contact, or
/// as far as the states it joins where they are closer. Shortcuts and the relaxation pull
/// the path towards whatever it bends around; without a floor the towel's fold came within
/// 1.2 mm of contact (seed 2, against 19 mm as planned). 1 cm is the approach's padding
/// ([`super::approach::APPROACH_PADDING`]) for the same reason: at the check resolution of
/// 0.01 rad a link point 1 m from a moving joint moves 1 cm between check points.
pub const SHORTEN_CLEARANCE: f64 = 0.01;

/// Length of a path in the robot joints (the first `nr` coordinates).
fn joint_length(path: &[Vec<f64>], nr: usize) -> f64 {
    path.windows(2)
        .map(|w| dist(&w[0][..nr], &w[1][..nr]))
        .sum()
}

/// Projected lines of one step: its locks held, the progress moved per sample.
struct Lines<'a> {
    task: &'a FoldTask,
    step: &'a Step,
    /// The projections of a line's samples from its start, and of single states.
    front: Projector<'a>,
    /// The projections of a line's samples from its end, on the other thread.
    back: Projector<'a>,
    scratch: TaskScratch,
    /// The other thread's scratch.
    other_scratch: TaskScratch,
    max_joint_step: f64,
    walk: SegmentWalk,
    resolution: f64,
    nr: usize,
}

/// One thread's projections onto a step's manifold with its locks held: the constraint
/// (whose held progress changes per sample), the ranges and buffers.
struct Projector<'a> {
    task: &'a FoldTask,
    step: &'a Step,
    c: Fixed<'a>,
    ps: ProjectScratch,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// A reduced state and a full one.
    zr: Vec<f64>,
    full: Vec<f64>,
    popts: ProjectOptions,
}

impl<'a> Projector<'a> {
    fn new(task: &'a FoldTask, step: &'a Step, start: &[f64], tolerance: f64) -> Self {
        let mut held = step.lock_values(start);
        held.extend(step.progress.map(|p| (p, 0.0)));
        let c = Fixed::new(task, &held);
        let ps = ProjectScratch::for_constraint(&c);
        let (lower, upper) = (c.reduce(&step.lower), c.reduce(&step.upper));
        Projector {
            task,
            step,
            c,
            ps,
            lower,
            upper,
            zr: Vec::new(),
            full: vec![0.0; task.coordinates().len()],
            popts: ProjectOptions {
                tolerance,
                ..ProjectOptions::default()
            },
        }
    }

    /// `z` projected onto the step's manifold with its progress held, within the step's
    /// ranges (a projection that leaves them is done again inside them, as the timing
    /// does: the path then runs along the bound); false if neither converges.
    fn project(&mut self, z: &mut [f64]) -> bool {
        if let Some(p) = self.step.progress {
            self.c.hold(p, z[p]);
        }
        // z stays as given until a projection is accepted: the bounded one starts from it.
        self.c.reduce_into(z, &mut self.zr);
        if project(&self.c, &mut self.zr, &self.popts, &mut self.ps).converged() {
            self.c.expand(&self.zr, &mut self.full);
            if self.task.range_violation(self.step, &self.full).is_none() {
                z.copy_from_slice(&self.full);
                return true;
            }
        }
        let bopts = BoundedOptions {
            tolerance: self.popts.tolerance,
            ..BoundedOptions::default()
        };
        self.c.reduce_into(z, &mut self.zr);
        if !project_bounded(&self.c, &mut self.zr, &self.lower, &self.upper, &bopts).converged() {
            return false;
        }
        self.c.expand(&self.zr, z);
        self.task.range_violation(self.step, z).is_none()
    }

    /// The samples `ks` (of `count` parts) of the chord from `a` to `b`, each projected
    /// from its own point of the chord, chained from `end` (a or b, whichever `ks` starts
    /// next to), with the chain's joint length; None as soon as one does not project, a
    /// neighbour jumps more than `jump`, the line's length is bound to exceed `budget`, or
    /// `quit` is set (the other chain gave up). None sets `quit`.
    ///
    /// The bound: this chain's length, plus the chord from its last state to the other
    /// chain's last state, plus the other chain's length so far (`theirs`, which starts as
    /// the other end with length 0; this chain keeps `mine` so). Whatever the two chains
    /// add, the line runs through both last states, so it is at least this long.
    #[allow(clippy::too_many_arguments)]
    fn chain(
        &mut self,
        (a, b, count): (&[f64], &[f64], usize),
        end: &[f64],
        (mine, theirs): (&Mutex<ChainEnd>, &Mutex<ChainEnd>),
        ks: impl Iterator<Item = usize>,
        (jump, budget, nr): (f64, f64, usize),
        quit: &AtomicBool,
    ) -> Option<(Vec<Vec<f64>>, f64)> {
        let mut chain: Vec<Vec<f64>> = Vec::new();
        let mut length = 0.0;
        let give_up = || {
            quit.store(true, Ordering::Relaxed);
            None
        };
        for k in ks {
            if quit.load(Ordering::Relaxed) {
                return None;
            }
            let u = k as f64 / count as f64;
            let mut z: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + u * (y - x)).collect();
            if !self.project(&mut z) {
                return give_up();
            }
            let prev = chain.last().map_or(end, |s| s.as_slice());
            if max_abs_diff(&prev[..nr], &z[..nr]) > jump {
                return give_up();
            }
            length += dist(&prev[..nr], &z[..nr]);
            let bound = {
                let other = theirs.lock().unwrap_or_else(|e| e.into_inner());
                length + dist(&z[..nr], &other.state) + other.length
            };
            // The slack keeps rounding from refusing a line the final check would take.
            if bound > budget * (1.0 + BOUND_SLACK) {
                return give_up();
            }
            {
                let mut m = mine.lock().unwrap_or_else(|e| e.into_inner());
                m.length = length;
                m.state.copy_from_slice(&z[..nr]);
            }
            chain.push(z);
        }
        Some((chain, length))
    }
}

/// Relative slack of a chain's early refusal against a line's budget ([`Projector::chain`]).
const BOUND_SLACK: f64 = 1e-9;

/// Where one of a line's two chains has got to: the robot joints of its last state (the
/// line's end before its first sample) and its joint length so far.
struct ChainEnd {
    state: Vec<f64>,
    length: f64,
}

impl ChainEnd {
    fn at(x: &[f64]) -> Mutex<ChainEnd> {
        Mutex::new(ChainEnd {
            state: x.to_vec(),
            length: 0.0,
        })
    }
}

impl<'a> Lines<'a> {
    fn new(task: &'a FoldTask, step: &'a Step, start: &[f64], opts: &ShortenOptions) -> Self {
        Lines {
            task,
            step,
            front: Projector::new(task, step, start, opts.tolerance),
            back: Projector::new(task, step, start, opts.tolerance),
            scratch: task.scratch(),
            other_scratch: task.scratch(),
            max_joint_step: opts.max_joint_step,
            walk: SegmentWalk::new(task.coordinates().len()),
            resolution: task.spec().planner.check_resolution,
            nr: task.robot().dof(),
        }
    }

    /// `z` projected onto the step's manifold ([`Projector::project`]).
    fn project(&mut self, z: &mut [f64]) -> bool {
        self.front.project(z)
    }

    /// The clearance a line from `a` to `b` keeps: [`SHORTEN_CLEARANCE`], or less where an
    /// end has less.
    fn floor(&mut self, a: &[f64], b: &[f64]) -> f64 {
        let mut c = SHORTEN_CLEARANCE;
        for x in [a, b] {
            c = c.min(self.task.clearance_within(x, c, &mut self.scratch));
        }
        c
    }

    /// The interior states of the projected line from `a` to `b`, if every one projects,
    /// is in range and keeps the clearance of [`Lines::floor`], no joint jumps more than
    /// twice the sample spacing between neighbours, and the line is shorter than `budget` in
    /// joint space; with `walk_segments`, also free along its segments.
    ///
    /// Every sample is projected from its own point of the chord, so the line does not
    /// depend on the order in which they are projected: the first half is chained from `a`
    /// and the second from `b`, on two threads, each given up as soon as a neighbour jumps
    /// (lines that leave the branch of an end do so near that end, and are found after a
    /// few samples) or the two chains' lengths plus the chord between their last states
    /// reach the budget. The line is the same as from one thread, and so is whether it is
    /// refused (only how soon).
    fn line(
        &mut self,
        a: &[f64],
        b: &[f64],
        budget: f64,
        walk_segments: bool,
    ) -> Option<Vec<Vec<f64>>> {
        let nr = self.nr;
        let spacing = LINE_STEPS * self.max_joint_step;
        let count = (max_abs_diff(&a[..nr], &b[..nr]) / spacing).ceil() as usize;
        let count = count.max(1);
        let jump = 2.0 * spacing;
        // Samples 1..=half from a, and count - 1 down to half + 1 from b.
        let half = (count - 1).div_ceil(2);
        let quit = AtomicBool::new(false);
        let (front, back) = (&mut self.front, &mut self.back);
        let limits = (jump, budget, nr);
        let (at_a, at_b) = (ChainEnd::at(&a[..nr]), ChainEnd::at(&b[..nr]));
        let (front, back) = rayon::join(
            || front.chain((a, b, count), a, (&at_a, &at_b), 1..=half, limits, &quit),
            || {
                let ks = (half + 1..count).rev();
                back.chain((a, b, count), b, (&at_b, &at_a), ks, limits, &quit)
            },
        );
        let ((front, length_front), (mut back, length_back)) = (front?, back?);
        let (f, g) = (
            front.last().map_or(a, |s| s.as_slice()),
            back.last().map_or(b, |s| s.as_slice()),
        );
        if max_abs_diff(&f[..nr], &g[..nr]) > jump {
            return None;
        }
        if count > 1 && length_front + length_back + dist(&f[..nr], &g[..nr]) >= budget {
            return None;
        }
        let mut stretch = front;
        back.reverse();
        stretch.extend(back);
        // Collisions last: the costliest check, on a stretch that is otherwise good; at
        // its states first, then (with `walk_segments`) along its segments at the
        // planner's check resolution (the continuation's guarantee: where the timing's
        // spline needs these states as knots, the path between them is free).
        let floor = self.floor(a, b);
        if !self.all_clear(&stretch, floor) {
            return None;
        }
        if walk_segments {
            let mut prev = a;
            for z in stretch
                .iter()
                .map(|z| z.as_slice())
                .chain(std::iter::once(b))
            {
                if !self.segment_free(prev, z) {
                    return None;
                }
                prev = z;
            }
        }
        Some(stretch)
    }

    /// Whether every state of `states` keeps clearance `floor`: the halves on two threads,
    /// each stopping once either finds a state that does not.
    fn all_clear(&mut self, states: &[Vec<f64>], floor: f64) -> bool {
        let task = self.task;
        let refused = AtomicBool::new(false);
        let clear = |part: &[Vec<f64>], scratch: &mut TaskScratch| {
            part.iter().all(|z| {
                let ok = !refused.load(Ordering::Relaxed)
                    && task.clearance_within(z, floor, scratch) >= floor;
                if !ok {
                    refused.store(true, Ordering::Relaxed);
                }
                ok
            })
        };
        if states.len() < 2 {
            return clear(states, &mut self.scratch);
        }
        let (first, second) = states.split_at(states.len() / 2);
        let (sa, sb) = (&mut self.scratch, &mut self.other_scratch);
        let (a, b) = rayon::join(|| clear(first, sa), || clear(second, sb));
        a && b
    }

    /// Whether the straight segment a -> b is free at the planner's check resolution.
    fn segment_free(&mut self, a: &[f64], b: &[f64]) -> bool {
        let (task, scratch) = (self.task, &mut self.scratch);
        self.walk.interior(a, b, self.resolution, 2, |_, p| {
            task.collision_free(p, scratch)
        })
    }
}

/// What [`shorten_step`]'s `at_end` gave, with the moved last state it was given.
pub type AtEnd<T> = Option<(Vec<f64>, T)>;

/// The states of step `kind`, shortened by up to `opts.attempts` shortcuts and then
/// `opts.sweeps` sweeps of the waypoint relaxation; the first and last state stay (but
/// for the last with `opts.free_end`). Once `stop` says so (looked at before each shortcut
/// and each sweep), the states as given.
///
/// Where the relaxation moved the last state, `at_end` is run on it beside the joins of
/// the waypoints (for the step that follows from there); returned with that state, which
/// the states end at unless a join took it back. The states do not depend on `at_end`.
pub fn shorten_step<T: Send>(
    task: &FoldTask,
    kind: StepKind,
    states: Vec<Vec<f64>>,
    opts: &ShortenOptions,
    stop: &dyn Fn() -> bool,
    at_end: impl FnOnce(&[f64]) -> T + Send,
) -> (Vec<Vec<f64>>, AtEnd<T>) {
    let step = task.step(kind);
    if !step.closed || states.len() < 3 {
        return (states, None);
    }
    let mut lines = Lines::new(task, step, &states[0], opts);
    let Some(path) = shortcut(&mut lines, states.clone(), opts, stop) else {
        return (states, None);
    };
    if opts.sweeps == 0 {
        return (path, None);
    }
    let (relaxed, ahead) = relax(&mut lines, &path, opts.sweeps, opts.free_end, stop, at_end);
    match relaxed {
        _ if stop() => (states, None),
        Some(relaxed) => (relaxed, ahead),
        None => (path, None),
    }
}

/// Random shortcuts (module docs); None if a segment of theirs that survived is not free
/// and cannot be mended. The segments of a shortcut are walked once, at the end, if they
/// are still in the path then (most are replaced by later shortcuts), and a segment that
/// is not free gets the projected midpoint of its ends, up to [`MEND_DEPTH`] times.
fn shortcut(
    lines: &mut Lines,
    states: Vec<Vec<f64>>,
    opts: &ShortenOptions,
    cancelled: &dyn Fn() -> bool,
) -> Option<Vec<Vec<f64>>> {
    let nr = lines.nr;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut path = states;
    // Per segment (state k to k + 1): whether it is known to be free (the planned
    // path's are).
    let mut free = vec![true; path.len() - 1];
    for _ in 0..opts.attempts {
        if cancelled() {
            return None;
        }
        let n = path.len();
        if n < 3 {
            break;
        }
        let mut i = rng.random_range(0..n);
        let mut j = rng.random_range(0..n);
        if i > j {
            std::mem::swap(&mut i, &mut j);
        }
        if j < i + 2 {
            continue;
        }
        let (a, b) = (&path[i], &path[j]);
        // The projected line is at least as long as the chord: no gain, no try.
        let before = joint_length(&path[i..=j], nr);
        if dist(&a[..nr], &b[..nr]) >= before * (1.0 - MIN_GAIN) {
            continue;
        }
        let (a, b) = (a.clone(), b.clone());
        let Some(stretch) = lines.line(&a, &b, before, false) else {
            continue;
        };
        let after = match (stretch.first(), stretch.last()) {
            (Some(first), Some(last)) => {
                dist(&a[..nr], &first[..nr])
                    + joint_length(&stretch, nr)
                    + dist(&last[..nr], &b[..nr])
            }
            _ => dist(&a[..nr], &b[..nr]),
        };
        if after < before {
            free.splice(i..j, std::iter::repeat_n(false, stretch.len() + 1));
            path.splice(i + 1..j, stretch);
        }
    }
    // The surviving new segments, walked; from the back, so that mended segments do not
    // shift the ones still to walk.
    for k in (0..free.len()).rev() {
        if free[k] {
            continue;
        }
        let mid = mend(lines, &path[k], &path[k + 1], MEND_DEPTH)?;
        path.splice(k + 1..k + 1, mid);
    }
    Some(path)
}

/// Midpoints that make the segment a -> b free: none if it is; else the projected
/// midpoint (keeping the clearance floor) and what its two halves need, up to `depth`
/// halvings; None if that does not make it free.
fn mend(lines: &mut Lines, a: &[f64], b: &[f64], depth: usize) -> Option<Vec<Vec<f64>>> {
    if lines.segment_free(a, b) {
        return Some(Vec::new());
    }
    if depth == 0 {
        return None;
    }
    let mut m: Vec<f64> = a.iter().zip(b).map(|(x, y)| 0.5 * (x + y)).collect();
    let floor = lines.floor(a, b);
    if !lines.project(&mut m) || lines.task.clearance_within(&m, floor, &mut lines.scratch) < floor
    {
        return None;
    }
    let mut out = mend(lines, a, &m, depth - 1)?;
    let right = mend(lines, &m, b, depth - 1)?;
    out.push(m);
    out.extend(right);
    Some(out)
}

/// How many times a shortcut's segment that is not free may be halved.
const MEND_DEPTH: usize = 2;

/// The relaxation's moves of waypoints `ks` (none two neighbours) from the waypoints `w`
/// with clearances `clear`: for each, the moved waypoint and its clearance, or None where
/// no move projects, shortens the path between its neighbours and keeps its clearance.
fn relax_moves(
    proj: &mut Projector<'_>,
    scratch: &mut TaskScratch,
    step: &Step,
    w: &[Vec<f64>],
    clear: &[f64],
    ks: &[usize],
) -> Vec<Option<(Vec<f64>, f64)>> {
    let (task, nr, n) = (proj.task, proj.task.robot().dof(), w.len());
    let mut z = vec![0.0; w[0].len()];
    ks.iter()
        .map(|&k| {
            // Interior: the midpoint of the neighbours. The end: halfway to its neighbour,
            // at its own progress.
            let (a, b) = if k < n - 1 {
                (&w[k - 1], &w[k + 1])
            } else {
                (&w[k - 1], &w[k])
            };
            // Over-relaxed first; where that does not shorten or keep clearance, plain.
            let omegas: &[f64] = if k < n - 1 {
                &[RELAX_OVER, 1.0]
            } else {
                &[1.0]
            };
            for &omega in omegas {
                for (((zi, ai), bi), wi) in z.iter_mut().zip(a).zip(b).zip(&w[k]) {
                    *zi = wi + omega * (0.5 * (ai + bi) - wi);
                }
                if let (true, Some(p)) = (k == n - 1, step.progress) {
                    z[p] = w[k][p];
                }
                if !proj.project(&mut z) {
                    continue;
                }
                let span = |x: &[f64]| {
                    dist(&w[k - 1][..nr], &x[..nr])
                        + w.get(k + 1).map_or(0.0, |b| dist(&x[..nr], &b[..nr]))
                };
                if span(&z) >= span(&w[k]) - 1e-9 {
                    continue;
                }
                let c = task.clearance_within(&z, SHORTEN_CLEARANCE, scratch);
                if c < clear[k].min(SHORTEN_CLEARANCE) {
                    continue;
                }
                return Some((z.clone(), c));
            }
            None
        })
        .collect()
}

/// The waypoints whose last move was refused and whose neighbours have not moved since.
/// A move is a function of the waypoint and its neighbours only (and of the clearance of
/// the waypoint, which changes only when it moves), so the same move would be refused
/// again: it is not tried, and the relaxation is the same as with every move tried. Over
/// the towel's seeds 1, 2 and 4-7 (2026-12-25), 447 of 1,610 moves were such repeats.
struct Refused(Vec<bool>);

impl Refused {
    fn new(n: usize) -> Self {
        Refused(vec![false; n])
    }

    /// Whether waypoint `k`'s move is known to be refused.
    fn skip(&self, k: usize) -> bool {
        self.0[k]
    }

    /// Waypoint `k`'s move was refused.
    fn refuse(&mut self, k: usize) {
        self.0[k] = true;
    }

    /// Waypoint `k` moved: its neighbours' moves are tried again (its own was not
    /// refused).
    fn moved(&mut self, k: usize) {
        for i in [k.wrapping_sub(1), k + 1] {
            if let Some(r) = self.0.get_mut(i) {
                *r = false;
            }
        }
    }
}

/// The waypoint relaxation (module docs); None if the result is not shorter. With
/// `free_end` the last waypoint moves too, towards its neighbour within the step's end
/// (progress and locks held). Where two relaxed waypoints cannot be joined, both go back
/// to where they were (and the path between unmoved neighbours is the path as it was), so
/// the result is the relaxation of as many waypoints as keep every check.
fn relax<T: Send>(
    lines: &mut Lines,
    path: &[Vec<f64>],
    sweeps: usize,
    free_end: bool,
    cancelled: &dyn Fn() -> bool,
    at_end: impl FnOnce(&[f64]) -> T + Send,
) -> (Option<Vec<Vec<f64>>>, AtEnd<T>) {
    let nr = lines.nr;
    let task = lines.task;
    // Waypoints: from each, the last state within the spacing.
    let mut at: Vec<usize> = vec![0];
    for i in 1..path.len() {
        if i == path.len() - 1
            || max_abs_diff(&path[at[at.len() - 1]][..nr], &path[i + 1][..nr]) > WAYPOINT_SPACING
        {
            at.push(i);
        }
    }
    let n = at.len();
    if n < 3 {
        return (None, None);
    }
    let mut w: Vec<Vec<f64>> = at.iter().map(|&i| path[i].clone()).collect();
    let mut moved = vec![false; n];
    let mut refused = Refused::new(n);
    let mut clear: Vec<f64> = w
        .iter()
        .map(|x| task.clearance_within(x, SHORTEN_CLEARANCE, &mut lines.scratch))
        .collect();
    let movable = if free_end { n } else { n - 1 };
    let mut last_length = joint_length(&w, nr);
    for _ in 0..sweeps {
        if cancelled() {
            return (None, None);
        }
        let mut any = false;
        // Red-black: the odd waypoints, then the even ones. Waypoints of one parity have
        // no neighbour of that parity, so each move sees the same neighbours in any order;
        // the halves of a parity are moved on two threads.
        for parity in [1, 0] {
            let ks: Vec<usize> = (1..movable)
                .filter(|&k| k % 2 == parity && !refused.skip(k))
                .collect();
            let (first, second) = ks.split_at(ks.len().div_ceil(2));
            let (w_ref, clear_ref) = (&w, &clear);
            let step = lines.step;
            let (front, back) = (&mut lines.front, &mut lines.back);
            let (scratch_a, scratch_b) = (&mut lines.scratch, &mut lines.other_scratch);
            let (moves_a, moves_b) = rayon::join(
                || relax_moves(front, scratch_a, step, w_ref, clear_ref, first),
                || relax_moves(back, scratch_b, step, w_ref, clear_ref, second),
            );
            for (k, found) in first
                .iter()
                .chain(second)
                .zip(moves_a.into_iter().chain(moves_b))
            {
                let Some((z, c)) = found else {
                    refused.refuse(*k);
                    continue;
                };
                w[*k] = z;
                clear[*k] = c;
                moved[*k] = true;
                any = true;
                refused.moved(*k);
            }
        }
        // Stop where a sweep no longer shortens the waypoints' path by RELAX_GAIN of it.
        let length = joint_length(&w, nr);
        if !any || length > last_length * (1.0 - RELAX_GAIN) {
            break;
        }
        last_length = length;
    }
    // Join the waypoints; a pair that cannot be joined goes back, and its neighbours'
    // joins are made again. Beside them, `at_end` on a moved last waypoint.
    let mut joins: Vec<Option<Vec<Vec<f64>>>> = vec![None; n - 1];
    let end = moved[n - 1].then(|| w[n - 1].clone());
    let join_all = || loop {
        let mut back = false;
        for k in 0..n - 1 {
            if joins[k].is_some() {
                continue;
            }
            if !moved[k] && !moved[k + 1] {
                joins[k] = Some(path[at[k] + 1..at[k + 1]].to_vec());
                continue;
            }
            if let Some(l) = lines.line(&w[k], &w[k + 1], f64::INFINITY, true) {
                joins[k] = Some(l);
                continue;
            }
            for e in [k, k + 1] {
                if moved[e] {
                    w[e].copy_from_slice(&path[at[e]]);
                    moved[e] = false;
                    joins[e.saturating_sub(1)] = None;
                    if e < n - 1 {
                        joins[e] = None;
                    }
                }
            }
            back = true;
        }
        if !back {
            break;
        }
    };
    let ((), ahead) = rayon::join(join_all, || {
        end.map(|e| {
            let t = at_end(&e);
            (e, t)
        })
    });
    let mut out = vec![w[0].clone()];
    for (k, join) in joins.into_iter().enumerate() {
        out.extend(join.expect("every pair joined"));
        out.push(w[k + 1].clone());
    }
    (
        (joint_length(&out, nr) < joint_length(path, nr)).then_some(out),
        ahead,
    )
}

#[cfg(test)]
mod tests {
    use super::Refused;

    #[test]
    fn a_refused_move_is_tried_again_once_a_neighbour_moves() {
        let mut r = Refused::new(6);
        for k in [1, 3, 5] {
            r.refuse(k);
        }
        assert!([1, 3, 5].iter().all(|&k| r.skip(k)));
        assert!(!r.skip(2));
        // Waypoint 2 moves: 1 and 3 see a new neighbour, 5 does not.
        r.moved(2);
        assert_eq!((r.skip(1), r.skip(3), r.skip(5)), (false, false, true));
        // The last waypoint's neighbour; then the first's.
        r.moved(4);
        assert!(!r.skip(5));
        r.refuse(1);
        r.moved(0);
        assert!(!r.skip(1));
    }
}
