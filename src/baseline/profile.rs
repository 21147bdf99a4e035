//! Profiles: the torso and each arm's elevation sampled at every path point, as Descartes
//! samples a redundant axis and a toleranced orientation per waypoint, instead of one
//! constant torso angle and one ramped elevation per candidate.
//!
//! A torso carries every arm, so its angle at a path point must suit all of them at once.
//! The ladder of the full problem (nodes: torso angle x every arm's elevation x one IK
//! branch per arm) grows with the product of the arms' branches; the baseline instead
//! decides in two levels:
//!
//! 1. Per arm and azimuth, a *reach map* over (path point, torso angle on a grid of
//!    [`super::IkOptions::torso_step`], elevation on the grid of
//!    [`super::IkOptions::elevation_values`]): whether that arm alone has a
//!    collision-free IK solution there ([`reach_map`]), on every [`REACH_STRIDE`]-th path
//!    point (a row). The elevation is 0 in the grasp and at the start of the fold, as the
//!    task's path has it. The first row is solved from the fixed and random seeds (on
//!    every [`FIRST_ROW_STRIDE`]-th torso value, spread to the others); every later cell
//!    continues the branch of the cell before it on the path, or of that cell's
//!    neighbours (the cells a profile can come from), then those of its neighbours on its
//!    own row, so that reach spreads across the grid. A row that nothing continues into
//!    gets a last chance from the fixed seeds, which find other IK branches. Solves from
//!    a neighbour's solution stop after [`NEAR_SEED_ITERATIONS`].
//! 2. For a combination of azimuths, the profile is the cheapest path through the cells
//!    every arm reaches ([`profile`]): between rows the torso and every elevation move by
//!    at most one grid step, and in the release the elevations are held. The cost is the
//!    travel of the torso (counted from home) and of the elevations, plus one torso step
//!    for every state next to one that some arm cannot reach, so that the profile keeps
//!    away from the reach boundary where it can.
//!
//! Each arm's ladder then follows the profile ([`super::ladder`]), the arms one after the
//! other as with a constant torso, the profile linear between rows. The decoupling is the
//! approximation: a profile every arm reaches cell by cell may still need a branch flip
//! of some arm, or make the arms collide with each other, which the ladders find and
//! report; the next combination is tried then.

use std::collections::HashSet;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::candidates::PathPoint;
use super::context::{Ctx, SearchStop};
use crate::robot::ik::{fixed_arm_seeds, solve_arm_ik_matrix, IkScratch, IkSolveOptions, IkStop};

/// Path points between the reach maps' rows (4 x the 5 mm position step of the path
/// points: reach changes little over 2 cm, and the solver continues across it easily).
pub const REACH_STRIDE: usize = 4;

/// Torso grid steps between the first row's cells that are solved from every seed.
pub const FIRST_ROW_STRIDE: usize = 3;

/// Iteration limit of the reach map's solves from a neighbouring cell's solution: from so
/// close a seed the solver converges in a few iterations where a solution exists, and most
/// such solves are at the reach boundary, where none does.
pub const NEAR_SEED_ITERATIONS: usize = 20;

/// Torso angles on a grid of `step` through zero inside `[lo, hi]`, in increasing order
/// (the range's midpoint alone when no grid value fits).
pub fn torso_grid(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let (a, b) = ((lo / step).ceil() as i64, (hi / step).floor() as i64);
    let mut v: Vec<f64> = (a..=b).map(|k| k as f64 * step).collect();
    if v.is_empty() {
        v.push(0.5 * (lo + hi));
    }
    v
}

/// `values` (at least 2) elevations evenly over `[-h, h]` through zero, in increasing
/// order (an even count gets one more, for the zero); `[0]` when `h` is 0.
pub fn elevation_grid(h: f64, values: usize) -> Vec<f64> {
    let m = (values / 2).max(1) as i64;
    if h == 0.0 {
        return vec![0.0];
    }
    (-m..=m).map(|k| h * k as f64 / m as f64).collect()
}

/// The grids the profiles are sampled on.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileGrids {
    /// Torso angles, increasing.
    pub torso: Vec<f64>,
    /// Elevations, increasing, with a zero.
    pub elevation: Vec<f64>,
}

impl ProfileGrids {
    /// The index of the zero elevation.
    pub fn zero_elevation(&self) -> usize {
        self.elevation
            .iter()
            .position(|&e| e == 0.0)
            .unwrap_or(self.elevation.len() / 2)
    }
}

/// The path points the reach maps sample (their rows): every [`REACH_STRIDE`]-th, and the
/// first and last point of every phase. The profile is interpolated in between, and the
/// ladders check every point.
pub fn reach_rows(points: &[PathPoint]) -> Vec<usize> {
    let n = points.len();
    (0..n)
        .filter(|&i| {
            i % REACH_STRIDE == 0
                || i + 1 == n
                || points[i + 1].phase != points[i].phase
                || (i > 0 && points[i - 1].phase != points[i].phase)
        })
        .collect()
}

/// Whether the elevation must be zero at this point: in the grasp and where the fold
/// starts (the same pose as the grasp's end).
fn elevation_held_at_zero(pt: PathPoint) -> bool {
    pt.phase == 0 || (pt.phase == 1 && pt.u == 0.0)
}

/// Where one arm reaches, per row, torso grid value and elevation grid value.
#[derive(Debug, Clone)]
pub struct ReachMap {
    /// Torso grid values.
    pub nt: usize,
    /// Elevation grid values.
    pub ne: usize,
    /// `cells[(r * nt + j) * ne + e]`: the arm joint values that reach row r with the
    /// torso at grid value j and the elevation at grid value e, if any.
    pub cells: Vec<Option<Vec<f64>>>,
    /// The first path point no cell reaches (the map stops there), if any.
    pub dead_at: Option<usize>,
    /// Whether IK solutions existed there, all colliding.
    pub dead_by_collision: bool,
}

impl ReachMap {
    /// Whether cell (r, j, e) is reached.
    pub fn at(&self, r: usize, j: usize, e: usize) -> bool {
        self.cells[(r * self.nt + j) * self.ne + e].is_some()
    }

    /// The arm joint values that reach cell (r, j, e), if any.
    pub fn config(&self, r: usize, j: usize, e: usize) -> Option<&[f64]> {
        self.cells[(r * self.nt + j) * self.ne + e].as_deref()
    }
}

/// The reach map of arm k with azimuth `azimuth` (module docs).
pub(crate) fn reach_map(
    ctx: &Ctx,
    k: usize,
    azimuth: f64,
    grids: &ProfileGrids,
    rng_seed: u64,
    s: &mut IkScratch,
) -> Result<ReachMap, SearchStop> {
    let robot = ctx.task.robot();
    let arm = &ctx.arms[k];
    let opts = ctx.opts;
    let rows = reach_rows(&ctx.points);
    let (nt, ne) = (grids.torso.len(), grids.elevation.len());
    let e0 = grids.zero_elevation();
    let torso = ctx.torso;
    let mut rng = ChaCha8Rng::seed_from_u64(rng_seed);
    let home = ctx.task.home().to_vec();
    let mut fresh = fixed_arm_seeds(arm, &home);
    let fixed_count = fresh.len();
    let (lo, hi) = arm.limits();
    for _ in 0..opts.start_seeds {
        fresh.push(
            (0..arm.dof())
                .map(|i| rng.random_range(lo[i]..hi[i]))
                .collect(),
        );
    }
    let near = IkSolveOptions {
        max_iterations: NEAR_SEED_ITERATIONS.min(opts.solve.max_iterations),
        ..opts.solve.clone()
    };
    let cell = |j: usize, e: usize| j * ne + e;
    let mut cells = vec![None; rows.len() * nt * ne];
    // The branch found in each cell of the row before (arm joint values).
    let mut prev: Vec<Option<Vec<f64>>> = vec![None; nt * ne];
    let mut q = home.clone();
    let mut x = ctx.home_state();
    for (r, &i) in rows.iter().enumerate() {
        if r % 4 == 0 {
            if let Some(stop) = ctx.stop() {
                return Err(stop);
            }
        }
        let pt = ctx.points[i];
        let valid = |e: usize| e == e0 || !elevation_held_at_zero(pt);
        let targets: Vec<_> = grids
            .elevation
            .iter()
            .map(|&el| ctx.target(k, azimuth, el, pt))
            .collect();
        let mut cur: Vec<Option<Vec<f64>>> = vec![None; nt * ne];
        let mut solved = false;
        // Solves cell (j, e) from the first of `seeds` that gives a collision-free
        // solution.
        let mut fill = |j: usize,
                        e: usize,
                        seeds: &mut dyn Iterator<Item = &Vec<f64>>,
                        solve: &IkSolveOptions,
                        cur: &mut Vec<Option<Vec<f64>>>| {
            let c = cell(j, e);
            if cur[c].is_some() || !valid(e) {
                return;
            }
            let (pos, rot) = &targets[e];
            for sd in seeds {
                q.copy_from_slice(&home);
                if let Some(t) = torso {
                    q[t] = grids.torso[j];
                }
                arm.set(&mut q, sd);
                if solve_arm_ik_matrix(robot, arm, pos, rot, &mut q, solve, s) != IkStop::Converged
                {
                    continue;
                }
                solved = true;
                x[..q.len()].copy_from_slice(&q);
                ctx.set_virtual(&mut x, k, azimuth, grids.elevation[e], pt);
                if !ctx.alone_collision(k, &x) {
                    cur[c] = Some(arm.get(&q));
                    return;
                }
            }
        };
        if r == 0 {
            for j in (0..nt).filter(|j| j % FIRST_ROW_STRIDE == 0 || j + 1 == nt) {
                fill(j, e0, &mut fresh.iter(), &opts.solve, &mut cur);
            }
        }
        let neighbours = |j: usize, e: usize| {
            let js = j.saturating_sub(1)..=(j + 1).min(nt - 1);
            js.flat_map(move |jj| {
                (e.saturating_sub(1)..=(e + 1).min(ne - 1)).map(move |ee| (jj, ee))
            })
        };
        // Each cell continues the branch of the same cell on the row before, then, if that
        // fails, those of its neighbours there.
        for j in 0..nt {
            for e in 0..ne {
                fill(j, e, &mut prev[cell(j, e)].iter(), &near, &mut cur);
                if cur[cell(j, e)].is_none() {
                    let mut from = neighbours(j, e).filter_map(|(a, b)| prev[cell(a, b)].as_ref());
                    fill(j, e, &mut from, &near, &mut cur);
                }
            }
        }
        // Then from their neighbours on this row, both ways along each grid.
        for e in 0..ne {
            for j in 1..nt {
                if let Some(v) = cur[cell(j - 1, e)].clone() {
                    fill(j, e, &mut std::iter::once(&v), &near, &mut cur);
                }
            }
            for j in (0..nt.saturating_sub(1)).rev() {
                if let Some(v) = cur[cell(j + 1, e)].clone() {
                    fill(j, e, &mut std::iter::once(&v), &near, &mut cur);
                }
            }
        }
        for j in 0..nt {
            for e in 1..ne {
                if let Some(v) = cur[cell(j, e - 1)].clone() {
                    fill(j, e, &mut std::iter::once(&v), &near, &mut cur);
                }
            }
            for e in (0..ne.saturating_sub(1)).rev() {
                if let Some(v) = cur[cell(j, e + 1)].clone() {
                    fill(j, e, &mut std::iter::once(&v), &near, &mut cur);
                }
            }
        }
        // A row that nothing continued into: a last chance for the cells a profile could
        // come to (next to a cell reached on the row before), from the fixed seeds, which
        // find other branches.
        if r > 0 && cur.iter().all(|c| c.is_none()) {
            for j in 0..nt {
                for e in 0..ne {
                    if neighbours(j, e).any(|(a, b)| prev[cell(a, b)].is_some()) {
                        fill(
                            j,
                            e,
                            &mut fresh[..fixed_count].iter(),
                            &opts.solve,
                            &mut cur,
                        );
                    }
                }
            }
        }
        let base = r * nt * ne;
        for (c, v) in cur.iter().enumerate() {
            cells[base + c].clone_from(v);
        }
        if cur.iter().all(|c| c.is_none()) {
            return Ok(ReachMap {
                nt,
                ne,
                cells,
                dead_at: Some(i),
                dead_by_collision: solved,
            });
        }
        prev = cur;
    }
    Ok(ReachMap {
        nt,
        ne,
        cells,
        dead_at: None,
        dead_by_collision: false,
    })
}

/// The torso and elevation grid indices of profile state `s` for `ng` arms over these
/// grids: (j, [e_0, e_1, ...]).
pub fn decode_state(s: usize, ng: usize, grids: &ProfileGrids) -> (usize, Vec<usize>) {
    let ne = grids.elevation.len();
    let per_j = ne.pow(ng as u32);
    let es = (0..ng)
        .map(|k| (s % per_j) / ne.pow(k as u32) % ne)
        .collect();
    (s / per_j, es)
}

/// A profile: the torso angle and every arm's elevation at every path point.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Torso angle per path point, rad.
    pub torso: Vec<f64>,
    /// Per arm, the elevation per path point, rad.
    pub elevation: Vec<Vec<f64>>,
    /// The state chosen on every row (what [`profile`]'s `blocked` takes).
    pub states: Vec<usize>,
}

/// The cheapest profile through the cells every map reaches (module docs), over the
/// reach maps' `rows` of `points` and linear in between, avoiding the `blocked` (row,
/// state) pairs (states as in [`Profile::states`]); or the first path point where no
/// profile can continue.
pub fn profile(
    maps: &[&ReachMap],
    grids: &ProfileGrids,
    home_torso: f64,
    rows: &[usize],
    points: &[PathPoint],
    blocked: &HashSet<(usize, usize)>,
) -> Result<Profile, usize> {
    let ng = maps.len();
    let (nt, ne) = (grids.torso.len(), grids.elevation.len());
    let nr = rows.len();
    let per_j = ne.pow(ng as u32);
    let states = nt * per_j;
    let step = if nt > 1 {
        grids.torso[1] - grids.torso[0]
    } else {
        0.0
    };
    // State s: torso index j = s / per_j, arm k's elevation index = (s % per_j) / ne^k % ne.
    let elev = |s: usize, k: usize| (s % per_j) / ne.pow(k as u32) % ne;
    let ok = |r: usize, s: usize| {
        let j = s / per_j;
        (0..ng).all(|k| maps[k].at(r, j, elev(s, k))) && !blocked.contains(&(r, s))
    };
    let penalty = |r: usize, s: usize| {
        let j = s / per_j;
        let edge = (j > 0 && !ok(r, s - per_j)) || (j + 1 < nt && !ok(r, s + per_j));
        if edge {
            step
        } else {
            0.0
        }
    };
    // Offsets of a predecessor: the torso by -1, 0, 1, each elevation by -1, 0, 1; stay
    // first so that ties resolve the same way always.
    let mut moves: Vec<Vec<i64>> = vec![Vec::new()];
    for _ in 0..=ng {
        moves = moves
            .into_iter()
            .flat_map(|m| {
                [0i64, -1, 1].into_iter().map(move |d| {
                    let mut m = m.clone();
                    m.push(d);
                    m
                })
            })
            .collect();
    }
    let mut cost: Vec<f64> = (0..states)
        .map(|s| {
            if ok(0, s) {
                (grids.torso[s / per_j] - home_torso).abs() + penalty(0, s)
            } else {
                f64::INFINITY
            }
        })
        .collect();
    if cost.iter().all(|c| c.is_infinite()) {
        return Err(rows[0]);
    }
    let mut back = vec![0usize; nr * states];
    for r in 1..nr {
        let held = points[rows[r]].phase == 2;
        let mut next = vec![f64::INFINITY; states];
        for (s, ns) in next.iter_mut().enumerate() {
            if !ok(r, s) {
                continue;
            }
            let j = (s / per_j) as i64;
            let mut best = (f64::INFINITY, s);
            'moves: for m in &moves {
                let jp = j + m[0];
                if jp < 0 || jp >= nt as i64 {
                    continue;
                }
                let mut sp = jp as usize * per_j;
                let mut travel = (grids.torso[j as usize] - grids.torso[jp as usize]).abs();
                for k in 0..ng {
                    let e = elev(s, k) as i64;
                    let ep = e + m[k + 1];
                    if ep < 0 || ep >= ne as i64 || (held && ep != e) {
                        continue 'moves;
                    }
                    sp += ep as usize * ne.pow(k as u32);
                    travel += (grids.elevation[e as usize] - grids.elevation[ep as usize]).abs();
                }
                let c = cost[sp] + travel;
                if c < best.0 {
                    best = (c, sp);
                }
            }
            if best.0.is_finite() {
                *ns = best.0 + penalty(r, s);
                back[r * states + s] = best.1;
            }
        }
        if next.iter().all(|c| c.is_infinite()) {
            return Err(rows[r]);
        }
        cost = next;
    }
    let mut s = (0..states)
        .min_by(|&a, &b| cost[a].total_cmp(&cost[b]))
        .unwrap_or(0);
    let mut at_rows = vec![0usize; nr];
    for r in (0..nr).rev() {
        at_rows[r] = s;
        s = back[r * states + s];
    }
    let n = points.len();
    let value = |r: usize, dim: Option<usize>| match dim {
        None => grids.torso[at_rows[r] / per_j],
        Some(k) => grids.elevation[elev(at_rows[r], k)],
    };
    let along = |dim: Option<usize>| -> Vec<f64> {
        let mut out = vec![value(nr - 1, dim); n];
        for (r, w) in rows.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            let (va, vb) = (value(r, dim), value(r + 1, dim));
            for (i, o) in out.iter_mut().enumerate().take(b).skip(a) {
                *o = va + (vb - va) * (i - a) as f64 / (b - a) as f64;
            }
        }
        out
    };
    Ok(Profile {
        torso: along(None),
        elevation: (0..ng).map(|k| along(Some(k))).collect(),
        states: at_rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map with one elevation: '#' reached.
    fn map(rows: &[&str]) -> ReachMap {
        let nt = rows[0].len();
        let cells = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| (c == '#').then(Vec::new)))
            .collect();
        ReachMap {
            nt,
            ne: 1,
            cells,
            dead_at: None,
            dead_by_collision: false,
        }
    }

    fn none() -> HashSet<(usize, usize)> {
        HashSet::new()
    }

    fn fold_points(n: usize) -> Vec<PathPoint> {
        (0..n)
            .map(|i| PathPoint {
                phase: 1,
                u: (i + 1) as f64 / n as f64,
            })
            .collect()
    }

    fn grids(nt: usize, ne: usize) -> ProfileGrids {
        ProfileGrids {
            torso: (0..nt).map(|j| j as f64).collect(),
            elevation: (0..ne).map(|e| e as f64 - (ne / 2) as f64).collect(),
        }
    }

    #[test]
    fn grids_run_through_zero_inside_the_limits() {
        let g = torso_grid(-0.26, 0.11, 0.1);
        assert_eq!(g.len(), 4);
        for (a, b) in g.iter().zip([-0.2, -0.1, 0.0, 0.1]) {
            assert!((a - b).abs() < 1e-12, "{g:?}");
        }
        assert_eq!(torso_grid(0.31, 0.39, 0.1), vec![0.35]);
        let e = elevation_grid(0.6, 7);
        assert_eq!(e.len(), 7);
        assert_eq!(e[3], 0.0);
        assert!((e[0] + 0.6).abs() < 1e-12 && (e[6] - 0.6).abs() < 1e-12);
        assert_eq!(
            elevation_grid(0.6, 4).len(),
            5,
            "an even count gets the zero"
        );
        assert_eq!(elevation_grid(0.0, 7), vec![0.0]);
    }

    #[test]
    fn profile_follows_the_common_cells_and_moves_one_step_at_a_time() {
        // Arm A reaches a band drifting right; arm B only the right half late on.
        let a = map(&["###...", ".###..", "..###.", "..####", "...###"]);
        let b = map(&["######", "######", "######", "...###", "...###"]);
        let rows: Vec<usize> = (0..5).collect();
        let p = profile(
            &[&a, &b],
            &grids(6, 1),
            0.0,
            &rows,
            &fold_points(5),
            &none(),
        )
        .unwrap();
        for (i, t) in p.torso.iter().enumerate() {
            let j = *t as usize;
            assert!(a.at(i, j, 0) && b.at(i, j, 0), "cell ({i}, {j}) of {p:?}");
        }
        for w in p.torso.windows(2) {
            assert!((w[1] - w[0]).abs() <= 1.0, "{p:?}");
        }
        assert!(p.torso[4] >= 3.0, "{p:?}");
        assert_eq!(p.elevation, vec![vec![0.0; 5], vec![0.0; 5]]);
        // Blocking the chosen state on row 2 moves the profile off it there.
        let blocked: HashSet<(usize, usize)> = [(2, p.states[2])].into_iter().collect();
        let q = profile(
            &[&a, &b],
            &grids(6, 1),
            0.0,
            &rows,
            &fold_points(5),
            &blocked,
        )
        .unwrap();
        assert_ne!(q.states[2], p.states[2]);
        assert!(a.at(2, q.states[2], 0) && b.at(2, q.states[2], 0));
    }

    #[test]
    fn profile_reports_where_the_arms_part() {
        let a = map(&["##....", "##....", "##...."]);
        let b = map(&["######", "######", "....##"]);
        let g = grids(6, 1);
        let pts = fold_points(3);
        assert_eq!(
            profile(&[&a, &b], &g, 0.0, &[0, 1, 2], &pts, &none()),
            Err(2)
        );
        // Reachable cells that the torso cannot get to in time (two steps in one row).
        let c = map(&["#.....", "..#..."]);
        assert_eq!(profile(&[&c], &g, 0.0, &[0, 1], &pts[..2], &none()), Err(1));
        // Rows 0 and 4 of five path points: in between the angle is interpolated.
        let d = map(&["#.....", ".#...."]);
        let p = profile(&[&d], &g, 0.0, &[0, 4], &fold_points(5), &none()).unwrap();
        assert_eq!(p.torso, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }

    #[test]
    fn elevations_move_one_step_per_row_and_are_held_in_the_release() {
        // One torso value, elevations -1, 0, 1. The fold reaches only elevation 1 at its
        // end; the release then reaches every elevation, and the profile must hold 1.
        let rows = ["010", "010", "001", "111", "111"];
        let ne = 3;
        let cells = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| (c == '1').then(Vec::new)))
            .collect();
        let m = ReachMap {
            nt: 1,
            ne,
            cells,
            dead_at: None,
            dead_by_collision: false,
        };
        let mut pts = fold_points(3);
        pts.push(PathPoint { phase: 2, u: 0.5 });
        pts.push(PathPoint { phase: 2, u: 1.0 });
        let p = profile(&[&m], &grids(1, ne), 0.0, &[0, 1, 2, 3, 4], &pts, &none()).unwrap();
        assert_eq!(p.elevation[0], vec![0.0, 0.0, 1.0, 1.0, 1.0], "{p:?}");
        // Two steps in one row are refused.
        let jump = ReachMap {
            nt: 1,
            ne,
            cells: "100001"
                .chars()
                .map(|c| (c == '1').then(Vec::new))
                .collect(),
            dead_at: None,
            dead_by_collision: false,
        };
        assert_eq!(
            profile(
                &[&jump],
                &grids(1, ne),
                0.0,
                &[0, 1],
                &fold_points(2),
                &none()
            ),
            Err(1)
        );
        // Held in the release: a release row that only reaches another elevation ends it.
        let held = ReachMap {
            nt: 1,
            ne,
            cells: "010001"
                .chars()
                .map(|c| (c == '1').then(Vec::new))
                .collect(),
            dead_at: None,
            dead_by_collision: false,
        };
        let rel = [
            PathPoint { phase: 2, u: 0.0 },
            PathPoint { phase: 2, u: 1.0 },
        ];
        assert_eq!(
            profile(&[&held], &grids(1, ne), 0.0, &[0, 1], &rel, &none()),
            Err(1)
        );
    }
}
