//! Exact nearest-neighbour index over runtime-dimension points.
//!
//! Points have a runtime dimension D, and the kd-tree ([`super::kdtree`]) a
//! compile-time one. So this index:
//! - maps each point (D entries) to K coordinates, K = D for 2 <= D <= 8, K = 2 for
//!   D = 1 and K = 8 for D > 8 (per-dimension dispatch), by a fixed projection P:
//!   orthonormal rows when D > K (so ||P(a - b)|| is a lower bound of the Euclidean
//!   distance ||a - b||), the identity when D = K, and a tight frame when D < K
//!   (each coordinate repeated and scaled, so ||P(a - b)|| = ||a - b||). A kd-tree
//!   over a tight frame of more axes than D splits on redundant axes: for points on
//!   the unit sphere (D = 3) a query of a 4-axis tree cost 1.9x the instructions of
//!   a 3-axis one (1,500 points, callgrind);
//! - adds each projected point to one incremental kd-tree, which keeps every point
//!   (equal coordinates, locked axes and duplicates included). It replaced a forest
//!   of immutable kiddo trees of doubling sizes with a scanned buffer of the newest
//!   points: the sphere problem's seeds 0-19 took 19.4 % fewer instructions, with the
//!   same plans (callgrind). kiddo 6.3's mutable tree lost a stored point after 4,096
//!   insertions from the torus maze (a query no longer found it);
//! - answers exact queries for any distance d that satisfies d(a, b) >= ||a - b||
//!   (Euclidean, the workspace distance of a chain, arc length on an angle given as
//!   (cos, sin)): a first candidate comes from the tree's nearest neighbour in the
//!   projection, then every point whose lower bound is within the best true
//!   distance is evaluated. Where that bound prunes little (a query evaluated more
//!   than half of the points), [`PointIndex::nearest_by`] scans instead for a while,
//!   with the best distance so far bounding each evaluation; points added meanwhile
//!   are only stored (every query evaluates them) and join the tree at the next query
//!   through it.
use super::kdtree::KdTree;

/// How many queries of [`PointIndex::nearest_by`] scan every point after a query
/// through the tree that evaluated more than half of them.
pub const SCAN_RUN: usize = 32;

/// Best (index, distance) so far.
type Best = Option<(usize, f64)>;
/// Evaluates a candidate index against the best so far.
type Consider<'a> = dyn FnMut(usize, &mut Best) + 'a;

/// The projection and the tree for one K.
struct ProjectedTree<const K: usize> {
    proj: Vec<f64>,
    tree: KdTree<K>,
}

impl<const K: usize> ProjectedTree<K> {
    fn new(dim: usize) -> Self {
        Self {
            proj: projection(dim, K),
            tree: KdTree::default(),
        }
    }

    fn project(&self, x: &[f64]) -> [f64; K] {
        let dim = x.len();
        let mut out = [0.0; K];
        for (r, o) in out.iter_mut().enumerate() {
            let row = &self.proj[r * dim..(r + 1) * dim];
            *o = row.iter().zip(x).map(|(a, b)| a * b).sum();
        }
        out
    }

    fn insert(&mut self, id: usize, x: &[f64]) {
        let p = self.project(x);
        self.tree.insert(id, p);
    }

    fn nearest(
        &self,
        q: &[f64],
        best: &mut Option<(usize, f64)>,
        consider: &mut Consider<'_>,
        exact: bool,
    ) {
        let pq = self.project(q);
        if let Some((i, _)) = self.tree.nearest(&pq, f64::INFINITY) {
            consider(i, best);
        }
        if exact {
            return;
        }
        let Some((_, bd)) = *best else {
            return;
        };
        let r2 = bd * bd * (1.0 + 1e-12) + 1e-300;
        self.tree.within(&pq, r2, &mut |i| consider(i, best));
    }

    /// Calls `visit` with every point whose projection is within `radius` of `q`'s, in
    /// no particular order (a function of the tree and the query), without collecting
    /// them.
    fn within(&self, q: &[f64], radius: f64, visit: &mut dyn FnMut(usize)) {
        let pq = self.project(q);
        let r2 = radius * radius * (1.0 + 1e-12) + 1e-300;
        self.tree.within(&pq, r2, visit);
    }
}

enum Trees {
    K2(ProjectedTree<2>),
    K3(ProjectedTree<3>),
    K4(ProjectedTree<4>),
    K5(ProjectedTree<5>),
    K6(ProjectedTree<6>),
    K7(ProjectedTree<7>),
    K8(ProjectedTree<8>),
}

/// Runs `$body` with `$f` bound to the projected tree of whichever K `$trees` holds.
macro_rules! with_tree {
    ($trees:expr, $f:ident => $body:expr) => {
        match $trees {
            Trees::K2($f) => $body,
            Trees::K3($f) => $body,
            Trees::K4($f) => $body,
            Trees::K5($f) => $body,
            Trees::K6($f) => $body,
            Trees::K7($f) => $body,
            Trees::K8($f) => $body,
        }
    };
}

/// Exact nearest-neighbour index; see the module doc.
pub struct PointIndex {
    dim: usize,
    points: Vec<f64>,
    trees: Trees,
    exact: bool,
    /// Queries of `nearest_by` left to answer by a scan.
    scans_left: usize,
    /// Points given to the tree; the rest wait for a query through it.
    indexed: usize,
}

fn euclid(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// A fixed k x D projection: a tight frame when D <= k (row r copies coordinate
/// r mod D, scaled by 1/sqrt(multiplicity), so P^T P = I), else pseudo-random
/// orthonormal rows (Gram-Schmidt of a deterministic random matrix).
fn projection(dim: usize, k: usize) -> Vec<f64> {
    let mut p = vec![0.0; k * dim];
    if dim <= k {
        for r in 0..k {
            let c = r % dim;
            let mult = (k - c).div_ceil(dim);
            p[r * dim + c] = 1.0 / (mult as f64).sqrt();
        }
        return p;
    }
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for r in 0..k {
        for c in 0..dim {
            p[r * dim + c] = next() + next() + next();
        }
        for q in 0..r {
            let d: f64 = (0..dim).map(|c| p[r * dim + c] * p[q * dim + c]).sum();
            for c in 0..dim {
                p[r * dim + c] -= d * p[q * dim + c];
            }
        }
        let n: f64 = (0..dim).map(|c| p[r * dim + c].powi(2)).sum::<f64>().sqrt();
        for c in 0..dim {
            p[r * dim + c] /= n;
        }
    }
    p
}

impl PointIndex {
    /// An empty index for points of `dim` coordinates.
    pub fn new(dim: usize) -> Self {
        let trees = match dim {
            0..=2 => Trees::K2(ProjectedTree::new(dim)),
            3 => Trees::K3(ProjectedTree::new(dim)),
            4 => Trees::K4(ProjectedTree::new(dim)),
            5 => Trees::K5(ProjectedTree::new(dim)),
            6 => Trees::K6(ProjectedTree::new(dim)),
            7 => Trees::K7(ProjectedTree::new(dim)),
            _ => Trees::K8(ProjectedTree::new(dim)),
        };
        let exact = dim <= 8;
        Self {
            dim,
            points: Vec::new(),
            trees,
            exact,
            scans_left: 0,
            indexed: 0,
        }
    }

    /// Number of points stored.
    pub fn len(&self) -> usize {
        self.points.len() / self.dim.max(1)
    }

    /// True if no point is stored.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Point `i` (D entries).
    pub fn point(&self, i: usize) -> &[f64] {
        &self.points[i * self.dim..(i + 1) * self.dim]
    }

    /// Adds a point and returns its index (indices are consecutive from 0).
    ///
    /// While [`PointIndex::nearest_by`] scans, the point is only stored (every query
    /// evaluates it), and the tree takes it in at the next query through it.
    pub fn insert(&mut self, x: &[f64]) -> usize {
        debug_assert_eq!(x.len(), self.dim);
        let id = self.len();
        self.points.extend_from_slice(x);
        if self.scans_left == 0 && self.indexed == id {
            with_tree!(&mut self.trees, f => f.insert(id, x));
            self.indexed = id + 1;
        }
        id
    }

    /// Gives the tree the points that [`PointIndex::insert`] only stored.
    fn catch_up(&mut self) {
        let (dim, points) = (self.dim, &self.points);
        for id in self.indexed..self.len() {
            with_tree!(&mut self.trees, f => f.insert(id, &points[id * dim..(id + 1) * dim]));
        }
        self.indexed = self.len();
    }

    /// Nearest point to `q` under a distance that is never below the Euclidean
    /// distance. `dist(p, bound)` is the distance from `q` to point `p` when that is at
    /// most `bound`, and otherwise any value above `bound` (so it may stop summing as
    /// soon as a partial sum passes the bound). Returns (index, distance); among equal
    /// distances the lowest index.
    ///
    /// Such a distance can be far above the Euclidean one (a chain's summed joint
    /// distances are up to sqrt(links) times it), and then the tree's bound prunes
    /// little: when a query through the tree evaluated more than half of the points,
    /// the next [`SCAN_RUN`] queries scan every point in index order instead, with the
    /// best distance so far as the bound. Both ways give the same answer.
    pub fn nearest_by(
        &mut self,
        q: &[f64],
        mut dist: impl FnMut(&[f64], f64) -> f64,
    ) -> Option<(usize, f64)> {
        if self.scans_left == 0 {
            self.catch_up();
        }
        let dim = self.dim;
        let points = &self.points;
        let mut evaluated = 0;
        let mut consider = |i: usize, best: &mut Option<(usize, f64)>| {
            evaluated += 1;
            let bound = best.map_or(f64::INFINITY, |(_, bd)| bd);
            let d = dist(&points[i * dim..(i + 1) * dim], bound);
            if best.is_none_or(|(bi, bd)| d < bd || (d == bd && i < bi)) {
                *best = Some((i, d));
            }
        };
        let mut best: Option<(usize, f64)> = None;
        let n = points.len() / dim.max(1);
        if self.scans_left > 0 {
            self.scans_left -= 1;
            for i in 0..n {
                consider(i, &mut best);
            }
            return best;
        }
        with_tree!(&self.trees, f => f.nearest(q, &mut best, &mut consider, false));
        if 2 * evaluated > n {
            self.scans_left = SCAN_RUN;
        }
        best
    }

    /// Nearest point to `q` in Euclidean distance.
    pub fn nearest(&self, q: &[f64]) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        let mut consider = |i: usize, best: &mut Option<(usize, f64)>| {
            let d = euclid(q, self.point(i));
            if best.is_none_or(|(_, bd)| d < bd) {
                *best = Some((i, d));
            }
        };
        for i in self.indexed..self.len() {
            consider(i, &mut best);
        }
        // The projection preserves Euclidean distances when D <= K: then the
        // tree's nearest neighbour is exact.
        with_tree!(&self.trees, f => f.nearest(q, &mut best, &mut consider, self.exact));
        best
    }

    /// All points within `radius` of `q` under `dist` (never below Euclidean),
    /// sorted by distance then index.
    pub fn within_by(
        &self,
        q: &[f64],
        radius: f64,
        mut dist: impl FnMut(usize) -> f64,
    ) -> Vec<(usize, f64)> {
        let mut out: Vec<(usize, f64)> = Vec::new();
        let mut keep = |i: usize| {
            let d = dist(i);
            if d <= radius {
                out.push((i, d));
            }
        };
        for i in self.indexed..self.len() {
            keep(i);
        }
        with_tree!(&self.trees, f => f.within(q, radius, &mut keep));
        out.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        out
    }

    /// All points within Euclidean `radius` of `q`, sorted by distance.
    pub fn within(&self, q: &[f64], radius: f64) -> Vec<(usize, f64)> {
        self.within_by(q, radius, |i| euclid(q, self.point(i)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn brute(points: &[Vec<f64>], q: &[f64]) -> (usize, f64) {
        let mut best = (0, f64::INFINITY);
        for (i, p) in points.iter().enumerate() {
            let d = euclid(p, q);
            if d < best.1 {
                best = (i, d);
            }
        }
        best
    }

    fn check_dim(dim: usize, locked: &[usize], n: usize) {
        let mut rng = ChaCha8Rng::seed_from_u64(dim as u64);
        let mut idx = PointIndex::new(dim);
        let mut pts: Vec<Vec<f64>> = Vec::new();
        for i in 0..n {
            let p: Vec<f64> = if i % 7 == 3 && !pts.is_empty() {
                // exact duplicates of an earlier point
                pts[rng.random_range(0..pts.len())].clone()
            } else {
                (0..dim)
                    .map(|c| {
                        if locked.contains(&c) {
                            0.25
                        } else {
                            // a coarse grid: many equal coordinates per axis
                            (rng.random_range(0..6) as f64) * 0.1
                        }
                    })
                    .collect()
            };
            assert_eq!(idx.insert(&p), i);
            pts.push(p);
        }
        // Every point is found (distance zero) and nothing is lost.
        for p in pts.iter() {
            let (_, d) = idx.nearest(p).unwrap();
            assert_eq!(d, 0.0);
        }
        for _ in 0..50 {
            let q: Vec<f64> = (0..dim).map(|_| rng.random_range(-0.1..0.6)).collect();
            let (_, d) = idx.nearest(&q).unwrap();
            let (_, bd) = brute(&pts, &q);
            assert!((d - bd).abs() < 1e-12, "dim {dim}: {d} vs {bd}");
            let r = bd + 0.15;
            let got = idx.within(&q, r);
            let want = pts.iter().filter(|p| euclid(p, &q) <= r).count();
            assert_eq!(got.len(), want);
        }
    }

    #[test]
    fn queries_are_exact_at_every_size() {
        // After each insertion the nearest point and the points within a radius match
        // brute force: in 3-D, in 12-D (projected, lower bounds) and in 3-D with a
        // locked axis.
        for (dim, locked) in [(3, None), (12, None), (3, Some(1))] {
            let mut rng = ChaCha8Rng::seed_from_u64(7 + dim as u64);
            let mut idx = PointIndex::new(dim);
            let mut pts: Vec<Vec<f64>> = Vec::new();
            for _ in 0..600 {
                let p: Vec<f64> = (0..dim)
                    .map(|c| match locked {
                        Some(l) if l == c => 0.5,
                        _ => rng.random_range(-1.0..1.0),
                    })
                    .collect();
                idx.insert(&p);
                pts.push(p);
                let q: Vec<f64> = (0..dim).map(|_| rng.random_range(-1.2..1.2)).collect();
                let (i, d) = idx.nearest(&q).unwrap();
                let (bi, bd) = brute(&pts, &q);
                assert_eq!((i, d), (bi, bd), "dim {dim}, {} points", pts.len());
                let r = bd + 0.3;
                let mut got: Vec<usize> = idx.within(&q, r).into_iter().map(|x| x.0).collect();
                got.sort_unstable();
                let want: Vec<usize> = (0..pts.len())
                    .filter(|&k| euclid(&pts[k], &q) <= r)
                    .collect();
                assert_eq!(got, want, "dim {dim}, {} points", pts.len());
            }
        }
    }

    #[test]
    fn exact_with_locked_axes_and_duplicates() {
        // Every per-dimension forest (K = 2..8, D = 1 on a tight frame) and the
        // projected one (D > 8).
        check_dim(1, &[], 300);
        check_dim(2, &[], 400);
        check_dim(3, &[], 700);
        check_dim(4, &[3], 500);
        check_dim(5, &[1, 2], 600);
        check_dim(6, &[], 400);
        check_dim(7, &[0, 6], 400);
        check_dim(8, &[5], 500);
        check_dim(19, &[4, 7, 8], 900);
        check_dim(36, &[0], 300);
    }

    #[test]
    fn all_points_kept_when_everything_is_equal() {
        let mut idx = PointIndex::new(19);
        let p = vec![0.5; 19];
        for _ in 0..500 {
            idx.insert(&p);
        }
        assert_eq!(idx.len(), 500);
        assert_eq!(idx.within(&p, 1e-9).len(), 500);
    }

    /// Sum over coordinate pairs of their planar distances (a chain's workspace
    /// distance: never below the Euclidean distance, up to sqrt(D / 2) times it),
    /// stopping once a partial sum passes `bound`.
    fn pair_sum(a: &[f64], b: &[f64], bound: f64) -> f64 {
        let mut s = 0.0;
        for (pa, pb) in a.chunks(2).zip(b.chunks(2)) {
            s += pa
                .iter()
                .zip(pb)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt();
            if s > bound {
                return s;
            }
        }
        s
    }

    #[test]
    fn nearest_by_is_the_lowest_index_nearest_scanning_or_not() {
        for dim in [4, 10] {
            let mut rng = ChaCha8Rng::seed_from_u64(100 + dim as u64);
            let mut idx = PointIndex::new(dim);
            let mut pts: Vec<Vec<f64>> = Vec::new();
            let (mut scanned, mut through_tree, mut deferred) = (0, 0, 0);
            for k in 0..1500 {
                let p: Vec<f64> = if k % 7 == 6 {
                    // exact duplicates: ties, some waiting, some in the tree
                    pts[rng.random_range(0..pts.len())].clone()
                } else {
                    (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect()
                };
                idx.insert(&p);
                pts.push(p);
                if k % 3 != 0 {
                    continue;
                }
                let q: Vec<f64> = if k % 2 == 0 {
                    pts[rng.random_range(0..pts.len())].clone()
                } else {
                    (0..dim).map(|_| rng.random_range(-1.2..1.2)).collect()
                };
                if idx.scans_left > 0 {
                    scanned += 1;
                } else {
                    through_tree += 1;
                }
                // Points left out of the tree while scanning are still found by the
                // Euclidean queries.
                deferred = deferred.max(idx.len() - idx.indexed);
                let (_, d) = idx.nearest(&q).unwrap();
                let (_, bd) = brute(&pts, &q);
                assert!((d - bd).abs() < 1e-12, "dim {dim}: {d} vs {bd}");
                let within = idx.within(&q, 1.1 * bd).len();
                let want = pts.iter().filter(|p| euclid(p, &q) <= 1.1 * bd).count();
                assert_eq!(within, want, "dim {dim}, {} points", pts.len());
                let through = idx.scans_left == 0;
                let got = idx.nearest_by(&q, |p, bound| pair_sum(&q, p, bound));
                if through {
                    assert_eq!(idx.indexed, idx.len(), "caught up before the tree's query");
                }
                let mut want: Option<(usize, f64)> = None;
                for (i, p) in pts.iter().enumerate() {
                    let d = pair_sum(&q, p, f64::INFINITY);
                    if want.is_none_or(|(_, bd)| d < bd) {
                        want = Some((i, d));
                    }
                }
                assert_eq!(got, want, "dim {dim}, {} points", pts.len());
            }
            assert!(
                scanned >= SCAN_RUN && through_tree >= 10,
                "dim {dim}: both ways exercised ({scanned} scans, {through_tree} through the tree)"
            );
            assert!(
                deferred >= 20,
                "dim {dim}: at most {deferred} points waited for the tree"
            );
        }
    }
}
