//! Independent path check: re-evaluates the user's constraint, bounds, locks,
//! monotone coordinates and validity on every state and along every straight
//! (short-way) segment at the check resolution. Shares no code with the planners
//! beyond the [`Space`] description.
use super::motion::SegmentWalk;
use super::space::Space;
use serde::{Deserialize, Serialize};

/// Options of [`check_path`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CheckOptions {
    /// Tolerance on ||F|| at states and along segments.
    pub tolerance: f64,
    /// Resolution of the segment checks (the points of the one motion rule,
    /// [`super::motion`]).
    pub resolution: f64,
    /// Optional maximum joint step between consecutive states.
    pub max_step: Option<f64>,
}

impl CheckOptions {
    /// The space's tolerance and resolution, no step limit.
    pub fn for_space(space: &Space) -> Self {
        Self {
            tolerance: space.tolerance(),
            resolution: space.resolution(),
            max_step: None,
        }
    }
}

/// One thing wrong with a path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Violation {
    /// The path has no state.
    Empty,
    /// A state has the wrong number of coordinates.
    Dimension {
        /// State index.
        state: usize,
    },
    /// ||F|| above the tolerance at a state.
    OffManifold {
        /// State index.
        state: usize,
        /// ||F||.
        residual: f64,
    },
    /// ||F|| above the tolerance inside a segment.
    SegmentOffManifold {
        /// Segment index (state i to i + 1).
        segment: usize,
        /// Interpolation parameter.
        t: f64,
        /// ||F||.
        residual: f64,
    },
    /// A coordinate outside its bounds.
    OutOfBounds {
        /// State index.
        state: usize,
        /// Coordinate.
        coord: usize,
    },
    /// A locked coordinate moved.
    LockMoved {
        /// State index.
        state: usize,
        /// Coordinate.
        coord: usize,
    },
    /// A monotone coordinate decreased.
    NotMonotone {
        /// Segment index.
        segment: usize,
        /// Coordinate.
        coord: usize,
    },
    /// An invalid state.
    InvalidState {
        /// State index.
        state: usize,
    },
    /// An invalid point inside a segment.
    InvalidSegment {
        /// Segment index.
        segment: usize,
        /// Interpolation parameter.
        t: f64,
    },
    /// A joint step above the limit.
    StepTooLarge {
        /// Segment index.
        segment: usize,
        /// Largest joint step.
        step: f64,
    },
    /// The first state differs from the expected start or the last from the goal.
    Endpoint {
        /// "start" or "goal".
        which: String,
    },
}

/// What [`check_path`] found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckReport {
    /// Number of states checked.
    pub states: usize,
    /// Number of segment points checked.
    pub segment_points: usize,
    /// Largest ||F|| at a state.
    pub max_residual: f64,
    /// Largest ||F|| inside a segment.
    pub max_segment_residual: f64,
    /// Everything wrong (at most 100 entries).
    pub violations: Vec<Violation>,
}

impl CheckReport {
    /// True if no violation was found.
    pub fn ok(&self) -> bool {
        self.violations.is_empty()
    }
}

const MAX_VIOLATIONS: usize = 100;

/// Checks `path` against `space`; see the module doc.
pub fn check_path(space: &Space, path: &[Vec<f64>], opts: &CheckOptions) -> CheckReport {
    let mut rep = CheckReport {
        states: path.len(),
        segment_points: 0,
        max_residual: 0.0,
        max_segment_residual: 0.0,
        violations: Vec::new(),
    };
    let push = |rep: &mut CheckReport, v: Violation| {
        if rep.violations.len() < MAX_VIOLATIONS {
            rep.violations.push(v);
        }
    };
    if path.is_empty() {
        push(&mut rep, Violation::Empty);
        return rep;
    }
    let n = space.dim();
    let c = space.constraint();
    let mut f = vec![0.0; c.codim()];
    let mut ws = c.workspace();
    let mut res = |x: &[f64]| {
        c.eval(x, &mut f, &mut ws);
        f.iter().map(|a| a * a).sum::<f64>().sqrt()
    };
    let mut scratch = space.scratch();
    for (i, x) in path.iter().enumerate() {
        if x.len() != n {
            push(&mut rep, Violation::Dimension { state: i });
            return rep;
        }
        let r = res(x);
        rep.max_residual = rep.max_residual.max(r);
        if !(r <= opts.tolerance) {
            push(
                &mut rep,
                Violation::OffManifold {
                    state: i,
                    residual: r,
                },
            );
        }
        for j in 0..n {
            if !(space.wrapped()[j] || (x[j] >= space.lower()[j] && x[j] <= space.upper()[j])) {
                push(&mut rep, Violation::OutOfBounds { state: i, coord: j });
            }
        }
        for &(j, v) in space.locks() {
            if !((x[j] - v).abs() <= opts.tolerance) {
                push(&mut rep, Violation::LockMoved { state: i, coord: j });
            }
        }
        if !space.is_valid(x, &mut scratch) {
            push(&mut rep, Violation::InvalidState { state: i });
        }
    }
    let mut delta = vec![0.0; n];
    let mut walk = SegmentWalk::new(n);
    for (s, w) in path.windows(2).enumerate() {
        let (a, b) = (&w[0], &w[1]);
        for &j in space.monotone() {
            if b[j] < a[j] {
                push(
                    &mut rep,
                    Violation::NotMonotone {
                        segment: s,
                        coord: j,
                    },
                );
            }
        }
        if let Some(m) = opts.max_step {
            let step = space.max_joint_step(a, b);
            if step > m {
                push(&mut rep, Violation::StepTooLarge { segment: s, step });
            }
        }
        // The points of the one motion rule (super::motion): ||F|| and validity at
        // each, every point looked at (the report lists every violation).
        space.difference(a, b, &mut delta);
        walk.interior_along(a, &delta, opts.resolution, 2, |t, z| {
            rep.segment_points += 1;
            let r = res(z);
            rep.max_segment_residual = rep.max_segment_residual.max(r);
            if !(r <= opts.tolerance) {
                push(
                    &mut rep,
                    Violation::SegmentOffManifold {
                        segment: s,
                        t,
                        residual: r,
                    },
                );
            }
            if !space.is_valid(z, &mut scratch) {
                push(&mut rep, Violation::InvalidSegment { segment: s, t });
            }
            true
        });
    }
    rep
}

/// [`check_path`] plus: the path starts at `start` and ends at `goal` (short-way
/// distance at most the tolerance), if given.
pub fn check_query(
    space: &Space,
    path: &[Vec<f64>],
    start: &[f64],
    goal: Option<&[f64]>,
    opts: &CheckOptions,
) -> CheckReport {
    let mut rep = check_path(space, path, opts);
    if let (Some(first), Some(last)) = (path.first(), path.last()) {
        if space.segment_length(first, start) > opts.tolerance {
            rep.violations.push(Violation::Endpoint {
                which: "start".into(),
            });
        }
        if let Some(g) = goal {
            if space.segment_length(last, g) > opts.tolerance {
                rep.violations.push(Violation::Endpoint {
                    which: "goal".into(),
                });
            }
        }
    }
    rep
}
