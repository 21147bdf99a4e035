//! A garment folded several times (a fold sequence): the state after each fold, so that the
//! next fold can be planned on the folded stack.
//!
//! Every fold is along a line parallel to an edge of the current footprint, so the
//! footprint stays a rectangle with edges along the garment's own axes (the frame of its
//! first fold: x the first folding direction, y along the first folding line, origin on
//! the first folding line). The state is:
//!
//! - the footprint, an axis-aligned rectangle in that frame;
//! - the layers, piecewise constant on a grid of cuts (every fold line and its mirror
//!   images), so an off-centre fold is tracked too;
//! - the fold loops: each fold leaves a loop along its line, of the height h_m of the
//!   folded state of the strip it folded ([`super::hm`]), standing on the layers under
//!   that strip;
//! - the moving part of each fold: its length (the strip's moving length L), its width
//!   along the line, its layer count n, and the strip the fold path model is given.
//!
//! The moving part of a fold after the first is a stack of n layers. Two models, by
//! [`LayerModel`]:
//!
//! - **Sliding** (default): the layers slide freely on each other, so the stack bends as n
//!   independent layers. The bending stiffness is n EI, the weight n w, so the stack is a
//!   strip of thickness n h with eta unchanged. This is the lower bound of the stack's
//!   stiffness (the layers of a towel fold are held only by friction).
//! - **Bonded**: the layers are glued, so the stack is one plate of thickness n h. Its
//!   stiffness is n^3 EI (E b (n h)^3 / 12) for the weight n w: eta / n^2. This is the
//!   upper bound (a seamed or starched stack).
//!
//! Both follow from eta = w / (E I) per unit width (GARMENT-MODEL.md) and the plate's
//! second moment b t^3 / 12; the fold path model itself is the one-strip model.
//!
//! A fold must move the part on the negative side of its folding direction onto the rest:
//! the moving part may not be longer than the part that stays (it would hang over the
//! edge, and the footprint would stop being the fixed part). Both are refused with the
//! reason.

use super::error::GarmentError;
use super::strip::Strip;

/// How the layers of a folded stack bend together (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LayerModel {
    /// Layers slide freely: thickness n h, eta unchanged.
    Sliding,
    /// Layers bonded into one plate: thickness n h, eta / n^2.
    Bonded,
}

impl LayerModel {
    /// The stack of `n` layers as a strip: (thickness, eta).
    pub fn stack(self, n: u32, thickness: f64, eta: f64) -> (f64, f64) {
        let n = n.max(1) as f64;
        match self {
            LayerModel::Sliding => (n * thickness, eta),
            LayerModel::Bonded => (n * thickness, eta / (n * n)),
        }
    }

    /// Name in files and output.
    pub fn name(self) -> &'static str {
        match self {
            LayerModel::Sliding => "sliding",
            LayerModel::Bonded => "bonded",
        }
    }
}

/// One fold of a sequence, in the garment frame: the folding line x = `at` (axis X) or
/// y = `at` (axis Y), and the folding direction's sign along that axis (+1: the part
/// below `at` moves onto the part above it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GarmentFold {
    /// The axis the folding direction runs along: 0 for x, 1 for y.
    pub axis: usize,
    /// The folding line's coordinate on that axis, m.
    pub at: f64,
    /// +1 or -1: the folding direction along the axis.
    pub direction: f64,
}

impl GarmentFold {
    /// The fold of the line through `origin` (garment frame, m) whose folding direction
    /// has angle `yaw` (rad) from the garment's x axis; `None` unless the direction is
    /// along an axis (within 1e-6 rad).
    pub fn from_line(origin: [f64; 2], yaw: f64) -> Option<GarmentFold> {
        let quarter = yaw / std::f64::consts::FRAC_PI_2;
        let k = quarter.round();
        if (quarter - k).abs() * std::f64::consts::FRAC_PI_2 > 1e-6 {
            return None;
        }
        let k = (k as i64).rem_euclid(4);
        let (axis, direction) = match k {
            0 => (0, 1.0),
            1 => (1, 1.0),
            2 => (0, -1.0),
            _ => (1, -1.0),
        };
        Some(GarmentFold {
            axis,
            at: origin[axis],
            direction,
        })
    }
}

/// A fold loop left in the stack.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldLoop {
    /// Which fold left it (0-based).
    pub fold: usize,
    /// The axis its fold ran along (the loop lies along the other axis).
    pub axis: usize,
    /// Its line's coordinate on that axis, m.
    pub at: f64,
    /// Its extent along the line, m.
    pub from: f64,
    /// ... to.
    pub to: f64,
    /// The loop's top above the table: h_m of the folded strip plus the layers beneath it.
    pub height: f64,
}

/// The moving part of one fold.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingPart {
    /// Its length along the folding direction (the strip's moving length L), m.
    pub length: f64,
    /// Its width along the folding line, m.
    pub width: f64,
    /// Its layers.
    pub layers: u32,
    /// The strip the fold path model folds: length 2 L, this width, thickness n h.
    pub strip: Strip,
    /// The stack's eta in the chosen [`LayerModel`], m^-3.
    pub eta: f64,
    /// The loop height h_m of its folded state, m.
    pub h_m: f64,
    /// The corners of its grasped edge (garment frame) and the stack's height at each (the
    /// top of the layers there, or of a loop of an earlier fold that ends there), m.
    pub grasp_corners: [([f64; 2], f64); 2],
    /// The layers that stay where its grasped edge is laid (the most across the width).
    pub landing_layers: u32,
}

impl MovingPart {
    /// How much its edge rises from its grasp to where it is laid, for layers of
    /// thickness `h`, m: heights are of the strip's middle surface, so an edge grasped on
    /// the table and laid on the m layers that stay rises by m h.
    pub fn landing_rise(&self, h: f64) -> f64 {
        self.landing_layers as f64 * h
    }
}

/// A garment and the folds done to it.
#[derive(Debug, Clone, PartialEq)]
pub struct GarmentStack {
    /// One layer's thickness, m.
    pub thickness: f64,
    /// One layer's eta, m^-3.
    pub eta: f64,
    /// The layer model of folded stacks.
    pub model: LayerModel,
    /// Cuts of the layer grid along x and y (sorted; the first and last bound the
    /// footprint).
    pub cuts: [Vec<f64>; 2],
    /// `layers[i][j]`: the layers of the cell between x cuts i, i+1 and y cuts j, j+1.
    pub layers: Vec<Vec<u32>>,
    /// The loops left so far.
    pub loops: Vec<FoldLoop>,
    /// The moving part of each fold so far.
    pub moved: Vec<MovingPart>,
}

const EPS: f64 = 1e-9;

impl GarmentStack {
    /// A flat garment of one layer on [x0, x0 + length] x [y0, y0 + width] in its frame.
    pub fn flat(
        x0: f64,
        y0: f64,
        length: f64,
        width: f64,
        thickness: f64,
        eta: f64,
        model: LayerModel,
    ) -> GarmentStack {
        GarmentStack {
            thickness,
            eta,
            model,
            cuts: [vec![x0, x0 + length], vec![y0, y0 + width]],
            layers: vec![vec![1]],
            loops: Vec::new(),
            moved: Vec::new(),
        }
    }

    /// The footprint: [x0, x1] x [y0, y1].
    pub fn footprint(&self) -> [[f64; 2]; 2] {
        [0, 1].map(|a| [self.cuts[a][0], *self.cuts[a].last().expect("two cuts")])
    }

    /// The layers at a point of the footprint (0 outside).
    pub fn layers_at(&self, p: [f64; 2]) -> u32 {
        let find = |a: usize| -> Option<usize> {
            let c = &self.cuts[a];
            if p[a] < c[0] - EPS || p[a] > c[c.len() - 1] + EPS {
                return None;
            }
            Some(
                c.partition_point(|&v| v <= p[a] + EPS)
                    .saturating_sub(1)
                    .min(c.len() - 2),
            )
        };
        match (find(0), find(1)) {
            (Some(i), Some(j)) => self.layers[i][j],
            _ => 0,
        }
    }

    /// The most layers anywhere.
    pub fn max_layers(&self) -> u32 {
        self.layers.iter().flatten().copied().max().unwrap_or(0)
    }

    /// The stack's top at `p`: its layers, or a loop through p (within 1 mm), m.
    pub fn height_at(&self, p: [f64; 2]) -> f64 {
        let layers = self.layers_at(p) as f64 * self.thickness;
        self.loops
            .iter()
            .filter(|l| {
                let o = 1 - l.axis;
                (p[l.axis] - l.at).abs() < 1e-3 && p[o] >= l.from - 1e-3 && p[o] <= l.to + 1e-3
            })
            .map(|l| l.height)
            .fold(layers, f64::max)
    }

    fn add_cut(&mut self, axis: usize, v: f64) {
        let c = &self.cuts[axis];
        if c.iter().any(|x| (x - v).abs() < EPS) || v <= c[0] || v >= c[c.len() - 1] {
            return;
        }
        let k = c.partition_point(|&x| x < v);
        self.cuts[axis].insert(k, v);
        // The cell k - 1 along the axis is split in two with the same layers.
        if axis == 0 {
            let row = self.layers[k - 1].clone();
            self.layers.insert(k, row);
        } else {
            for row in &mut self.layers {
                let v = row[k - 1];
                row.insert(k, v);
            }
        }
    }

    /// Folds the stack along `fold`: the part on the negative side of the folding
    /// direction is turned over onto the rest. Returns the moving part.
    pub fn fold(&mut self, fold: GarmentFold) -> Result<&MovingPart, GarmentError> {
        let a = fold.axis;
        let o = 1 - a;
        let d = fold.direction;
        let [lo, hi] = self.footprint()[a];
        let [olo, ohi] = self.footprint()[o];
        let c = fold.at;
        let (moving, staying) = if d > 0.0 {
            (c - lo, hi - c)
        } else {
            (hi - c, c - lo)
        };
        if !(moving > EPS && staying > EPS) {
            return Err(GarmentError::InvalidInput {
                name: "fold line",
                value: c,
                requirement: "inside the footprint (the garment on both sides of the line)",
            });
        }
        if moving > staying + EPS {
            return Err(GarmentError::InvalidInput {
                name: "fold line",
                value: c,
                requirement: "no nearer the grasped edge than the middle: the moving part may not be longer than the part that stays",
            });
        }
        let at = |along: f64, across: f64| -> [f64; 2] {
            let mut p = [0.0; 2];
            p[a] = along;
            p[o] = across;
            p
        };
        // Before the fold: the moving part's layers, the layers next to the line on the
        // staying side, and the stack's height at the grasped edge's corners.
        self.add_cut(a, c);
        let ocuts = self.cuts[o].clone();
        let omids: Vec<f64> = ocuts.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let cuts = self.cuts[a].clone();
        let n = cuts
            .windows(2)
            .map(|w| 0.5 * (w[0] + w[1]))
            .filter(|m| (m - c) * d < 0.0)
            .flat_map(|m| omids.iter().map(move |&t| (m, t)))
            .map(|(m, t)| self.layers_at(at(m, t)))
            .max()
            .unwrap_or(1);
        let under = omids
            .iter()
            .map(|&t| self.layers_at(at(c + d * 1e-7, t)))
            .max()
            .unwrap_or(1);
        let edge = c - d * moving;
        let landing_layers = omids
            .iter()
            .map(|&t| self.layers_at(at(c + d * (moving - 1e-7), t)))
            .max()
            .unwrap_or(1);
        let grasp_corners =
            [olo, ohi].map(|t| (at(edge, t), self.height_at(at(edge + d * 1e-7, t))));
        // The loops of earlier folds on the moving side turn over with it: each lands on
        // the staying layers at its mirror image, its top raised by them (a loop across the
        // line is cut there, its moving part turned over).
        let mirror = |x: f64| 2.0 * c - x;
        let moving_side = |x: f64| (x - c) * d < -EPS;
        let staying_under = |s: &Self, along: [f64; 2], across: [f64; 2]| -> u32 {
            let (a0, a1) = (along[0].min(along[1]), along[0].max(along[1]));
            let samples = 9;
            (0..samples)
                .flat_map(|i| {
                    let u = a0 + (a1 - a0) * i as f64 / (samples - 1) as f64;
                    (0..samples).map(move |j| {
                        (
                            u,
                            across[0] + (across[1] - across[0]) * j as f64 / (samples - 1) as f64,
                        )
                    })
                })
                .map(|(u, v)| s.layers_at(at(u, v)))
                .max()
                .unwrap_or(0)
        };
        let mut loops = Vec::with_capacity(self.loops.len() + 1);
        for l in std::mem::take(&mut self.loops) {
            if l.axis == a {
                if moving_side(l.at) {
                    let m = mirror(l.at);
                    let under = staying_under(self, [m, m], [l.from, l.to]);
                    loops.push(FoldLoop {
                        at: m,
                        height: l.height + under as f64 * self.thickness,
                        ..l
                    });
                } else {
                    loops.push(l);
                }
                continue;
            }
            // Along the folding direction: the part on the moving side turns over.
            let (f, t) = (l.from.min(l.to), l.from.max(l.to));
            let (inside_lo, inside_hi) = if d > 0.0 {
                (f, t.min(c))
            } else {
                (f.max(c), t)
            };
            if inside_hi - inside_lo > EPS {
                let (m0, m1) = (mirror(inside_lo), mirror(inside_hi));
                let under = staying_under(self, [m0, m1], [l.at, l.at]);
                loops.push(FoldLoop {
                    from: m0.min(m1),
                    to: m0.max(m1),
                    height: l.height + under as f64 * self.thickness,
                    ..l.clone()
                });
            }
            let (keep_lo, keep_hi) = if d > 0.0 {
                (f.max(c), t)
            } else {
                (f, t.min(c))
            };
            if keep_hi - keep_lo > EPS {
                loops.push(FoldLoop {
                    from: keep_lo,
                    to: keep_hi,
                    ..l
                });
            }
        }
        self.loops = loops;
        // The grid gets the mirror images of the moving part's cuts; each staying cell
        // then gains the layers of its mirror image.
        for m in cuts
            .iter()
            .filter(|&&x| (x - c) * d < 0.0)
            .map(|&x| 2.0 * c - x)
            .collect::<Vec<_>>()
        {
            self.add_cut(a, m);
        }
        let cuts = self.cuts[a].clone();
        let cell = |v: f64| {
            cuts.partition_point(|&x| x <= v)
                .saturating_sub(1)
                .min(cuts.len() - 2)
        };
        let layer = |s: &Self, i: usize, j: usize| {
            if a == 0 {
                s.layers[i][j]
            } else {
                s.layers[j][i]
            }
        };
        let new_cuts: Vec<f64> = cuts
            .iter()
            .copied()
            .filter(|&x| (x - c) * d >= -EPS)
            .collect();
        let grid: Vec<Vec<u32>> = new_cuts
            .windows(2)
            .map(|w| {
                let m = 0.5 * (w[0] + w[1]);
                let mirror = 2.0 * c - m;
                let mi = (mirror > cuts[0] && mirror < cuts[cuts.len() - 1]).then(|| cell(mirror));
                (0..omids.len())
                    .map(|j| layer(self, cell(m), j) + mi.map_or(0, |mi| layer(self, mi, j)))
                    .collect()
            })
            .collect();
        self.layers = if a == 0 {
            grid
        } else {
            (0..omids.len())
                .map(|j| grid.iter().map(|row| row[j]).collect())
                .collect()
        };
        self.cuts[a] = new_cuts;
        let width = ohi - olo;
        let (thickness, eta) = self.model.stack(n, self.thickness, self.eta);
        let strip = Strip::new(2.0 * moving, width, thickness)?;
        let h_m = super::hm(eta, &strip)?;
        self.loops.push(FoldLoop {
            fold: self.moved.len(),
            axis: a,
            at: c,
            from: olo,
            to: ohi,
            height: h_m + under.saturating_sub(n) as f64 * self.thickness,
        });
        self.moved.push(MovingPart {
            length: moving,
            width,
            layers: n,
            strip,
            eta,
            h_m,
            grasp_corners,
            landing_layers,
        });
        Ok(self.moved.last().expect("just pushed"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn towel(model: LayerModel) -> GarmentStack {
        // The towel of problems/towel.toml in its first fold's frame: 0.59 m x 0.36 m,
        // the moving half at x < 0.
        GarmentStack::flat(-0.295, -0.18, 0.59, 0.36, 1e-3, 5.8e4, model)
    }

    #[test]
    fn a_towel_in_half_then_in_quarters() {
        let mut g = towel(LayerModel::Sliding);
        let m1 = g
            .fold(GarmentFold::from_line([0.0, 0.0], 0.0).unwrap())
            .unwrap()
            .clone();
        assert_eq!(m1.layers, 1);
        assert!((m1.length - 0.295).abs() < 1e-12 && (m1.width - 0.36).abs() < 1e-12);
        assert_eq!(g.footprint(), [[0.0, 0.295], [-0.18, 0.18]]);
        assert_eq!(g.max_layers(), 2);
        assert_eq!(g.layers_at([0.1, 0.0]), 2);
        // The first loop is the single towel's h_m.
        let single = super::super::hm(5.8e4, &Strip::new(0.59, 0.36, 1e-3).unwrap()).unwrap();
        assert!((g.loops[0].height - single).abs() < 1e-12);
        let loop1 = g.loops[0].height;
        // Across the first fold (folding towards +y): the near half onto the far half.
        let m2 = g
            .fold(GarmentFold::from_line([0.1, 0.0], std::f64::consts::FRAC_PI_2).unwrap())
            .unwrap()
            .clone();
        assert_eq!(m2.layers, 2);
        assert!((m2.length - 0.18).abs() < 1e-12 && (m2.width - 0.295).abs() < 1e-12);
        assert_eq!(m2.strip.thickness, 2e-3);
        assert_eq!(m2.eta, 5.8e4, "sliding layers keep eta");
        assert_eq!(g.footprint(), [[0.0, 0.295], [0.0, 0.18]]);
        assert_eq!(g.max_layers(), 4);
        assert_eq!(g.layers_at([0.2, 0.1]), 4);
        // The second grasp: its edge y = -0.18; the corner at x = 0 lies on the first
        // fold's loop, the corner at x = 0.295 on two layers.
        let [(p0, h0), (p1, h1)] = m2.grasp_corners;
        assert_eq!(p0, [0.0, -0.18]);
        assert_eq!(p1, [0.295, -0.18]);
        assert!((h0 - loop1).abs() < 1e-12, "{h0}");
        assert!((h1 - 2e-3).abs() < 1e-12, "{h1}");
        // The second loop: a two-layer strip of 0.36 m, stiffer per unit length than the
        // towel's own: a different h_m than the first.
        let double = super::super::hm(5.8e4, &Strip::new(0.36, 0.295, 2e-3).unwrap()).unwrap();
        let second = g.loops.iter().find(|l| l.fold == 1).unwrap();
        assert!((second.height - double).abs() < 1e-12);
    }

    #[test]
    fn earlier_loops_turn_over_with_the_moving_part() {
        let single = super::super::hm(5.8e4, &Strip::new(0.59, 0.36, 1e-3).unwrap()).unwrap();
        // In half twice along x: the first loop (x = 0) is on the second fold's moving
        // side; it lands at x = 0.295 on the two staying layers.
        let mut g = towel(LayerModel::Sliding);
        for at in [0.0, 0.1475] {
            g.fold(GarmentFold::from_line([at, 0.0], 0.0).unwrap())
                .unwrap();
        }
        assert_eq!(g.loops.len(), 2);
        let first = &g.loops[0];
        assert!((first.at - 0.295).abs() < 1e-12, "{first:?}");
        assert!((first.height - (single + 2e-3)).abs() < 1e-12, "{first:?}");
        assert!((g.loops[1].at - 0.1475).abs() < 1e-12);
        // A third fold across (towards +y) grasps the edge y = -0.18, whose corners are on
        // the two loops: each corner's stack height is its loop's top.
        let loop2 = g.loops[1].height;
        let m3 = g
            .fold(GarmentFold::from_line([0.2, 0.0], std::f64::consts::FRAC_PI_2).unwrap())
            .unwrap()
            .clone();
        assert_eq!(m3.layers, 4);
        let heights: Vec<f64> = m3.grasp_corners.iter().map(|c| c.1).collect();
        assert!((heights[0] - loop2).abs() < 1e-12, "{heights:?}");
        assert!((heights[1] - (single + 2e-3)).abs() < 1e-12, "{heights:?}");
        // The third fold cut both earlier loops at y = 0: their near halves turned over
        // onto their far halves, raised by the layers there (4, except on the loops).
        for fold in [0, 1] {
            let parts: Vec<&FoldLoop> = g.loops.iter().filter(|l| l.fold == fold).collect();
            assert_eq!(parts.len(), 2, "{parts:?}");
            for p in &parts {
                assert!(p.from >= -1e-12 && (p.to - 0.18).abs() < 1e-12, "{p:?}");
            }
            assert!(parts[0].height < parts[1].height || parts[1].height < parts[0].height);
        }
        assert_eq!(g.footprint(), [[0.1475, 0.295], [0.0, 0.18]]);
        assert_eq!(g.max_layers(), 8);
    }

    #[test]
    fn bonded_layers_are_stiffer_and_off_centre_folds_keep_their_layers() {
        let mut s = towel(LayerModel::Sliding);
        let mut b = towel(LayerModel::Bonded);
        for g in [&mut s, &mut b] {
            g.fold(GarmentFold::from_line([0.0, 0.0], 0.0).unwrap())
                .unwrap();
            g.fold(GarmentFold::from_line([0.0, 0.0], std::f64::consts::FRAC_PI_2).unwrap())
                .unwrap();
        }
        assert_eq!(b.moved[1].eta, 5.8e4 / 4.0);
        // A stiffer stack (smaller eta) makes a larger loop.
        let second = |g: &GarmentStack| g.loops.iter().find(|l| l.fold == 1).unwrap().height;
        assert!(second(&b) > second(&s));
        // An off-centre fold: 0.1 m of a 0.4 m strip folded over; three regions.
        let mut g = GarmentStack::flat(0.0, 0.0, 0.4, 0.2, 1e-3, 5.8e4, LayerModel::Sliding);
        g.fold(GarmentFold {
            axis: 0,
            at: 0.1,
            direction: 1.0,
        })
        .unwrap();
        assert_eq!(g.footprint()[0], [0.1, 0.4]);
        assert_eq!(g.layers_at([0.15, 0.1]), 2);
        assert_eq!(g.layers_at([0.3, 0.1]), 1);
        // Folding the far end back (direction -x) over the single layer onto the double.
        g.fold(GarmentFold {
            axis: 0,
            at: 0.25,
            direction: -1.0,
        })
        .unwrap();
        assert_eq!(g.footprint()[0], [0.1, 0.25]);
        assert_eq!(g.moved[1].layers, 1);
        assert_eq!(g.layers_at([0.15, 0.1]), 3);
        assert_eq!(g.layers_at([0.22, 0.1]), 2);
        // Layer count is conserved: the area-weighted layers stay the garment's area.
        let area = |g: &GarmentStack| -> f64 {
            let mut sum = 0.0;
            for i in 0..g.cuts[0].len() - 1 {
                for j in 0..g.cuts[1].len() - 1 {
                    sum += g.layers[i][j] as f64
                        * (g.cuts[0][i + 1] - g.cuts[0][i])
                        * (g.cuts[1][j + 1] - g.cuts[1][j]);
                }
            }
            sum
        };
        assert!((area(&g) - 0.4 * 0.2).abs() < 1e-12, "{}", area(&g));
        assert!((area(&s) - 0.59 * 0.36).abs() < 1e-12);
    }

    #[test]
    fn folds_off_the_axes_or_past_the_middle_are_refused() {
        assert!(GarmentFold::from_line([0.0, 0.0], 0.3).is_none());
        assert_eq!(
            GarmentFold::from_line([0.1, 0.2], -std::f64::consts::FRAC_PI_2),
            Some(GarmentFold {
                axis: 1,
                at: 0.2,
                direction: -1.0
            })
        );
        let mut g = towel(LayerModel::Sliding);
        let e = g
            .fold(GarmentFold {
                axis: 0,
                at: 0.1,
                direction: 1.0,
            })
            .unwrap_err();
        assert!(
            e.to_string().contains("longer than the part that stays"),
            "{e}"
        );
        let e = g
            .fold(GarmentFold {
                axis: 0,
                at: 0.4,
                direction: 1.0,
            })
            .unwrap_err();
        assert!(e.to_string().contains("inside the footprint"), "{e}");
        assert_eq!(g.max_layers(), 1, "a refused fold changes nothing");
    }
}
