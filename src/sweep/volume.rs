//! The volume of the feasible set of garment placements (`fold-plan sweep volume`): over
//! the box of folding-line positions x_f, garment distances (near side) and fold-line yaws,
//! per relaxation case, by adaptive refinement instead of a full fine grid.
//!
//! The points are a lattice: on each axis start + i step, i = 0..=n, where step is the
//! finest resolution. The first cells are 2^levels lattice steps on a side (the last one
//! on an axis shorter where n is not a multiple). A cell whose eight corners agree is a
//! leaf, inside (all plan) or outside (none plans); a cell whose corners disagree is split
//! at the middle of every axis longer than one step, and at one step on every axis it is a
//! boundary leaf. So the lower bound of the volume is the inside leaves' volume and the
//! upper bound adds the boundary leaves; both assume that the set does not enter or leave
//! a cell between corners that agree (a feature smaller than a first cell can be missed:
//! the first grid must resolve the set).
//!
//! Every point is planned as a sweep cell (the same budget, seed and recorded reason), so
//! its outcome depends on nothing but its coordinates and case: a finer run over the same
//! first grid refines the coarser run's tree, and its bounds lie inside the coarser ones.
//! The refinement itself ([`refine`]) is a pure function of the known points, which is
//! what makes a run resumable from its CSV and shardable: each round plans the corners
//! the tree needs next that are not known yet.

use std::collections::{BTreeSet, HashMap};

use super::grid::{grid_values, RangeError};
use crate::task::RelaxCase;

/// One axis of the box: start + i step for i = 0..=steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First value (m or rad).
    pub start: f64,
    /// Finest resolution (m or rad).
    pub step: f64,
    /// Number of steps from start to stop.
    pub steps: usize,
}

impl Axis {
    /// The axis start..=stop at resolution `step` (which must divide the span, as a
    /// sweep's range: [`grid_values`]).
    pub fn new(start: f64, stop: f64, step: f64) -> Result<Axis, RangeError> {
        let values = grid_values(start, stop, step)?;
        Ok(Axis {
            start,
            step,
            steps: values.len() - 1,
        })
    }

    /// Value of lattice index i, rounded to 1e-9 as a sweep's grid values.
    pub fn value(&self, i: usize) -> f64 {
        ((self.start + i as f64 * self.step) * 1e9).round() / 1e9
    }

    /// The lattice index of `v`, if it is a lattice value (within 1e-7 of a step).
    pub fn index_of(&self, v: f64) -> Option<usize> {
        let k = (v - self.start) / self.step;
        let i = k.round();
        ((k - i).abs() < 1e-7 && i >= 0.0 && i <= self.steps as f64).then_some(i as usize)
    }

    /// stop - start.
    pub fn span(&self) -> f64 {
        self.steps as f64 * self.step
    }
}

/// The box: x_f (m), near side (m), yaw (rad), in that order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VolumeBox {
    /// The three axes.
    pub axes: [Axis; 3],
    /// Refinement levels: first cells of 2^levels steps.
    pub levels: u32,
}

/// A lattice point: indices on the three axes.
pub type Point = [usize; 3];

/// Most lattice points per case a volume run accepts (a full grid of 1e7 would not be
/// run anyway; the bound keeps the index arithmetic and memory plain).
pub const MAX_POINTS: usize = 10_000_000;

/// Most refinement levels.
pub const MAX_LEVELS: u32 = 10;

impl VolumeBox {
    /// The box with `levels` refinement levels; `None` if it has more than
    /// [`MAX_POINTS`] points or more than [`MAX_LEVELS`] levels.
    pub fn new(axes: [Axis; 3], levels: u32) -> Option<VolumeBox> {
        let points = axes
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.steps + 1))?;
        (points <= MAX_POINTS && levels <= MAX_LEVELS).then_some(VolumeBox { axes, levels })
    }

    /// The physical coordinates of a point: (x_f, near side, yaw).
    pub fn coordinates(&self, p: Point) -> [f64; 3] {
        [0, 1, 2].map(|a| self.axes[a].value(p[a]))
    }

    /// The lattice point at these coordinates, if they are one.
    pub fn point_at(&self, c: [f64; 3]) -> Option<Point> {
        Some([
            self.axes[0].index_of(c[0])?,
            self.axes[1].index_of(c[1])?,
            self.axes[2].index_of(c[2])?,
        ])
    }

    /// Points of the full grid at the finest resolution.
    pub fn full_grid(&self) -> usize {
        self.axes.iter().map(|a| a.steps + 1).product()
    }

    /// Volume of one finest cell (m x m x rad).
    pub fn unit_volume(&self) -> f64 {
        self.axes.iter().map(|a| a.step).product()
    }

    /// Volume of the box.
    pub fn volume(&self) -> f64 {
        self.axes.iter().map(|a| a.span()).product()
    }

    /// The first cells.
    fn first_cells(&self) -> Vec<Cell> {
        let side = 1usize << self.levels;
        let cuts = |a: &Axis| -> Vec<(usize, usize)> {
            if a.steps == 0 {
                return vec![(0, 0)];
            }
            (0..a.steps)
                .step_by(side)
                .map(|lo| (lo, (lo + side).min(a.steps)))
                .collect()
        };
        let (cx, cn, cy) = (
            cuts(&self.axes[0]),
            cuts(&self.axes[1]),
            cuts(&self.axes[2]),
        );
        let mut out = Vec::new();
        for &(x0, x1) in &cx {
            for &(n0, n1) in &cn {
                for &(y0, y1) in &cy {
                    out.push(Cell {
                        lo: [x0, n0, y0],
                        hi: [x1, n1, y1],
                    });
                }
            }
        }
        out
    }
}

/// A box of lattice cells: lo..hi on each axis (lo == hi on an axis of one value).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cell {
    /// Lowest corner.
    pub lo: Point,
    /// Highest corner.
    pub hi: Point,
}

impl Cell {
    /// Its distinct corners.
    pub fn corners(&self) -> Vec<Point> {
        let mut out: Vec<Point> = Vec::with_capacity(8);
        for k in 0..8 {
            let p = [0, 1, 2].map(|a| {
                if k >> a & 1 == 1 {
                    self.hi[a]
                } else {
                    self.lo[a]
                }
            });
            if !out.contains(&p) {
                out.push(p);
            }
        }
        out
    }

    /// Finest cells in it (an axis of one value counts as one).
    pub fn units(&self) -> usize {
        (0..3).map(|a| (self.hi[a] - self.lo[a]).max(1)).product()
    }

    fn is_unit(&self) -> bool {
        (0..3).all(|a| self.hi[a] - self.lo[a] <= 1)
    }

    /// Halves along every axis longer than one step.
    fn children(&self) -> Vec<Cell> {
        let parts = |a: usize| -> Vec<(usize, usize)> {
            let (lo, hi) = (self.lo[a], self.hi[a]);
            if hi - lo <= 1 {
                vec![(lo, hi)]
            } else {
                let mid = lo + (hi - lo).div_ceil(2);
                vec![(lo, mid), (mid, hi)]
            }
        };
        let mut out = Vec::new();
        for &(x0, x1) in &parts(0) {
            for &(n0, n1) in &parts(1) {
                for &(y0, y1) in &parts(2) {
                    out.push(Cell {
                        lo: [x0, n0, y0],
                        hi: [x1, n1, y1],
                    });
                }
            }
        }
        out
    }

    /// Whether the finest cell at `unit` (its lowest corner) lies in this cell.
    pub fn contains_unit(&self, unit: Point) -> bool {
        (0..3).all(|a| {
            if self.hi[a] == self.lo[a] {
                unit[a] == self.lo[a]
            } else {
                self.lo[a] <= unit[a] && unit[a] < self.hi[a]
            }
        })
    }
}

/// What a leaf of the tree is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LeafKind {
    /// Every corner plans.
    Inside,
    /// No corner plans.
    Outside,
    /// The corners disagree at the finest resolution.
    Boundary,
}

/// A leaf of the refinement tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Leaf {
    /// Its cell.
    pub cell: Cell,
    /// Inside, outside or boundary.
    pub kind: LeafKind,
}

/// Where the refinement of one case stands given the known points.
#[derive(Debug, Clone, PartialEq)]
pub enum Refinement {
    /// The tree is complete.
    Done(Vec<Leaf>),
    /// These corners (sorted, distinct) must be planned before it can go on.
    Needs(Vec<Point>),
}

/// The refinement tree of a case from the points known so far (`known(p)`: whether p
/// plans, `None` if not planned yet): the leaves, or the corners it needs next.
pub fn refine(bx: &VolumeBox, known: &dyn Fn(Point) -> Option<bool>) -> Refinement {
    let mut cells = bx.first_cells();
    let mut leaves = Vec::new();
    loop {
        let mut missing = BTreeSet::new();
        for c in &cells {
            for p in c.corners() {
                if known(p).is_none() {
                    missing.insert(p);
                }
            }
        }
        if !missing.is_empty() {
            return Refinement::Needs(missing.into_iter().collect());
        }
        let mut next = Vec::new();
        for c in cells {
            let plans: Vec<bool> = c
                .corners()
                .iter()
                .map(|&p| known(p) == Some(true))
                .collect();
            let kind = if plans.iter().all(|&f| f) {
                Some(LeafKind::Inside)
            } else if plans.iter().all(|&f| !f) {
                Some(LeafKind::Outside)
            } else if c.is_unit() {
                Some(LeafKind::Boundary)
            } else {
                next.extend(c.children());
                None
            };
            if let Some(kind) = kind {
                leaves.push(Leaf { cell: c, kind });
            }
        }
        if next.is_empty() {
            return Refinement::Done(leaves);
        }
        cells = next;
    }
}

/// The measured set of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseVolume {
    /// The case.
    pub case: RelaxCase,
    /// The leaves.
    pub leaves: Vec<Leaf>,
    /// Lower bound: the inside leaves (m x m x rad).
    pub lower: f64,
    /// Upper bound: inside and boundary leaves.
    pub upper: f64,
    /// Lattice points the tree used (its corners): the planning queries it needed.
    pub queries: usize,
}

impl CaseVolume {
    /// The volume of a complete tree.
    pub fn new(bx: &VolumeBox, case: RelaxCase, leaves: Vec<Leaf>) -> CaseVolume {
        let unit = bx.unit_volume();
        let sum = |k: &[LeafKind]| -> f64 {
            leaves
                .iter()
                .filter(|l| k.contains(&l.kind))
                .map(|l| l.cell.units() as f64 * unit)
                // From +0.0: an empty f64 sum is -0.0.
                .fold(0.0, |a, b| a + b)
        };
        let corners: BTreeSet<Point> = leaves.iter().flat_map(|l| l.cell.corners()).collect();
        let (lower, upper) = (
            sum(&[LeafKind::Inside]),
            sum(&[LeafKind::Inside, LeafKind::Boundary]),
        );
        CaseVolume {
            case,
            lower,
            upper,
            queries: corners.len(),
            leaves,
        }
    }

    /// The kind of the leaf holding the finest cell at `unit`.
    pub fn kind_at(&self, unit: Point) -> Option<LeafKind> {
        self.leaves
            .iter()
            .find(|l| l.cell.contains_unit(unit))
            .map(|l| l.kind)
    }
}

/// The known points of a volume run, per case: whether each plans.
pub type Known = HashMap<(RelaxCase, Point), bool>;

/// The cases whose sets contain `case`'s set in the model: every relaxation of the
/// smaller case is on in the larger one (0 in all; 1 and 2 in 3).
pub fn containing_cases(case: RelaxCase) -> Vec<RelaxCase> {
    let on = |c: RelaxCase| {
        let (e, a, t) = c.relaxations();
        [e, a, t]
    };
    let small = on(case);
    [
        RelaxCase::None,
        RelaxCase::ElevationAzimuth,
        RelaxCase::ElevationTorso,
        RelaxCase::All,
    ]
    .into_iter()
    .filter(|&c| c != case && on(c).iter().zip(&small).all(|(l, s)| *l || !*s))
    .collect()
}

/// Points where the nesting of the model does not hold in the measurement: planned in
/// `small` and not in a case that contains it (both known), as (point, small, large).
pub fn nesting_violations(
    known: &Known,
    cases: &[RelaxCase],
) -> Vec<(Point, RelaxCase, RelaxCase)> {
    let mut out = Vec::new();
    let mut points: Vec<&(RelaxCase, Point)> = known.keys().collect();
    points.sort();
    for &&(small, p) in &points {
        if known[&(small, p)] && cases.contains(&small) {
            for large in containing_cases(small) {
                if cases.contains(&large) && known.get(&(large, p)) == Some(&false) {
                    out.push((p, small, large));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bx(n: usize, levels: u32) -> VolumeBox {
        let a = Axis::new(0.0, 1.0, 1.0 / n as f64).unwrap();
        VolumeBox::new([a, a, a], levels).unwrap()
    }

    /// Runs the refinement to the end against a known set.
    fn measure(b: &VolumeBox, inside: &dyn Fn([f64; 3]) -> bool) -> (CaseVolume, usize) {
        let mut known: HashMap<Point, bool> = HashMap::new();
        let mut rounds = 0;
        loop {
            match refine(b, &|p| known.get(&p).copied()) {
                Refinement::Done(leaves) => {
                    return (CaseVolume::new(b, RelaxCase::All, leaves), rounds);
                }
                Refinement::Needs(points) => {
                    rounds += 1;
                    for p in points {
                        known.insert(p, inside(b.coordinates(p)));
                    }
                }
            }
        }
    }

    #[test]
    fn a_ball_is_bracketed_and_the_bounds_nest() {
        // A ball of radius 0.35 about the centre of the unit cube: 4/3 pi r^3 = 0.1796.
        let ball =
            |c: [f64; 3]| c.iter().map(|v| (v - 0.5) * (v - 0.5)).sum::<f64>() < 0.35f64.powi(2);
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.35f64.powi(3);
        let (coarse, _) = measure(&bx(16, 2), &ball);
        let (fine, rounds) = measure(&bx(32, 3), &ball);
        for v in [&coarse, &fine] {
            assert!(
                v.lower <= exact && exact <= v.upper,
                "{} {exact} {}",
                v.lower,
                v.upper
            );
        }
        // The finer tree refines the coarser (the same first cells, a superset lattice).
        assert!(fine.lower >= coarse.lower - 1e-12 && fine.upper <= coarse.upper + 1e-12);
        assert!(fine.upper - fine.lower < 0.6 * (coarse.upper - coarse.lower));
        assert_eq!(rounds, 4, "one round per level and the first");
        // Fewer queries than the full grid.
        assert!(fine.queries < bx(32, 3).full_grid() / 2, "{}", fine.queries);
    }

    #[test]
    fn cells_split_and_cover_unevenly_sized_axes() {
        let a = Axis::new(0.0, 7.0, 1.0).unwrap();
        let one = Axis::new(0.5, 0.5, 1.0).unwrap();
        let b = VolumeBox::new([a, a, one], 2).unwrap();
        let first = b.first_cells();
        assert_eq!(first.len(), 4);
        let units: usize = first.iter().map(|c| c.units()).sum();
        assert_eq!(units, 49);
        let mut kids = first[3].children();
        assert_eq!(kids.len(), 4, "{:?}", first[3]);
        kids.sort();
        assert_eq!(
            kids.iter().map(|c| c.units()).sum::<usize>(),
            first[3].units()
        );
        assert_eq!(b.point_at(b.coordinates([3, 5, 0])), Some([3, 5, 0]));
        assert_eq!(b.point_at([3.5, 0.0, 0.5]), None);
    }

    #[test]
    fn nesting_follows_the_relaxations() {
        assert_eq!(
            containing_cases(RelaxCase::None),
            vec![
                RelaxCase::ElevationAzimuth,
                RelaxCase::ElevationTorso,
                RelaxCase::All
            ]
        );
        assert_eq!(
            containing_cases(RelaxCase::ElevationTorso),
            vec![RelaxCase::All]
        );
        assert!(containing_cases(RelaxCase::All).is_empty());
        let mut known = Known::new();
        known.insert((RelaxCase::ElevationAzimuth, [1, 2, 3]), true);
        known.insert((RelaxCase::All, [1, 2, 3]), false);
        known.insert((RelaxCase::None, [1, 2, 3]), false);
        let v = nesting_violations(
            &known,
            &[RelaxCase::None, RelaxCase::ElevationAzimuth, RelaxCase::All],
        );
        assert_eq!(
            v,
            vec![([1, 2, 3], RelaxCase::ElevationAzimuth, RelaxCase::All)]
        );
    }
}
