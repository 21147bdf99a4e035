//! Exact nearest-neighbour index over runtime-dimension points, built on kiddo.
//!
//! kiddo's dimension is a compile-time constant and its mutable tree silently
//! drops points when many share a coordinate on one axis (a locked joint makes a
//! whole axis constant; DEPENDENCIES.md). So this index:
//! - maps each point (D entries) to K coordinates, K = D for 2 <= D <= 8, K = 2 for
//!   D = 1 and K = 8 for D > 8 (per-dimension dispatch), by a fixed projection P:
//!   orthonormal rows when D > K (so ||P(a - b)|| is a lower bound of the Euclidean
//!   distance ||a - b||), the identity when D = K, and a tight frame when D < K
//!   (each coordinate repeated and scaled, so ||P(a - b)|| = ||a - b||). A kd-tree
//!   over a tight frame of more axes than D splits on redundant axes: for points on
//!   the unit sphere (D = 3) a query of a 4-axis tree cost 1.9x the instructions of
//!   a 3-axis one (1,500 points, callgrind);
//! - keeps the newest points in a brute-force buffer of at most 16 points and the
//!   rest in immutable kiddo trees of growing sizes (the newest tree is merged with
//!   the one before and rebuilt while it is at least as large: sizes at least double,
//!   so a point is rebuilt about log2(n / 16) times and there are as many trees at
//!   most), and no point is ever refused. Against a buffer of 64 and merging while
//!   the newest tree was a quarter of the one before (about 6.7 rebuilds per point at
//!   2,000 points), the sphere problem took 4.8 % fewer instructions (callgrind);
//!   a block of fewer than [`SCANNED_BLOCK`] points gets no kiddo tree, and queries scan
//!   its projected points (and, where the projection preserves distances, the buffer's)
//!   by squared distances: cheaper than building and querying the small trees (the
//!   sphere's seeds 0-19 2.5 % fewer instructions, the same plans);
//! - answers exact queries for any distance d that satisfies d(a, b) >= ||a - b||
//!   (Euclidean, the workspace distance of a chain, arc length on an angle given as
//!   (cos, sin)): a first candidate comes from each tree's nearest neighbour in the
//!   projection, then every point whose lower bound is within the best true
//!   distance is evaluated. Where that bound prunes little (a query evaluated more
//!   than half of the points), [`PointIndex::nearest_by`] scans instead for a while,
//!   with the best distance so far bounding each evaluation; points added meanwhile
//!   wait in the brute-force range and join the trees, as one tree, at the next query
//!   through them (the chain's index then builds its trees about once per 33 queries
//!   instead of log2(n / 16) times per point).
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use std::ops::Range;

/// Size of the brute-force buffer of newest points.
pub const BUFFER: usize = 16;

/// How many queries of [`PointIndex::nearest_by`] scan every point after a query
/// through the trees that evaluated more than half of them.
pub const SCAN_RUN: usize = 32;

/// Best (index, distance) so far.
type Best = Option<(usize, f64)>;
/// Evaluates a candidate index against the best so far.
type Consider<'a> = dyn FnMut(usize, &mut Best) + 'a;

struct Block<const K: usize> {
    start: usize,
    len: usize,
    /// None for a block below [`SCANNED_BLOCK`] points, which queries scan.
    tree: Option<ImmutableKdTree<f64, K>>,
}

impl<const K: usize> Block<K> {
    /// The indices of its points.
    fn range(&self) -> Range<usize> {
        self.start..self.start + self.len
    }
}

/// Squared distance of two projected points, summed over the axes in order.
fn squared_k<const K: usize>(p: &[f64; K], q: &[f64; K]) -> f64 {
    let mut d2 = 0.0;
    for k in 0..K {
        let d = p[k] - q[k];
        d2 += d * d;
    }
    d2
}

/// Blocks of fewer points than this get no kiddo tree: queries scan their projected
/// points by squared distances.
pub const SCANNED_BLOCK: usize = 64;

/// Projected points and their trees for one K.
struct Forest<const K: usize> {
    proj: Vec<f64>,
    projected: Vec<[f64; K]>,
    blocks: Vec<Block<K>>,
}

impl<const K: usize> Forest<K> {
    fn new(dim: usize) -> Self {
        Self {
            proj: projection(dim, K),
            projected: Vec::new(),
            blocks: Vec::new(),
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

    /// Adds a point; when `flush_from` is given, the buffered points from there on
    /// become a new tree and equal-size trees are merged.
    fn insert(&mut self, x: &[f64], flush_from: Option<usize>) {
        let p = self.project(x);
        self.projected.push(p);
        if let Some(from) = flush_from {
            self.flush(from);
        }
    }

    /// The projected points from `from` on become a new tree, and trees are merged
    /// while the newest is at least as large as the one before.
    fn flush(&mut self, from: usize) {
        let len = self.projected.len() - from;
        self.push_block(from, len);
        while self.blocks.len() >= 2 {
            let l = self.blocks.len();
            // Merge while the newest tree is at least as large as the one
            // before: sizes at least double.
            if self.blocks[l - 2].len > self.blocks[l - 1].len {
                break;
            }
            let b = self.blocks.pop().expect("two blocks");
            let a = self.blocks.pop().expect("two blocks");
            self.push_block(a.start, a.len + b.len);
        }
    }

    fn push_block(&mut self, start: usize, len: usize) {
        let tree = (len >= SCANNED_BLOCK).then(|| {
            ImmutableKdTree::new_from_slice(&self.projected[start..start + len])
                .expect("kiddo builds an immutable tree from any finite slice")
        });
        self.blocks.push(Block { start, len, tree });
    }

    /// The point of `points` (a range of indices) nearest to `pq` in projected squared
    /// distance (the first of equal ones); `points.start` if the range is empty.
    fn scan_nearest(&self, points: Range<usize>, pq: &[f64; K]) -> usize {
        let (mut best, mut at) = (f64::INFINITY, points.start);
        for (i, p) in self.projected[points.clone()].iter().enumerate() {
            let d2 = squared_k(p, pq);
            if d2 < best {
                best = d2;
                at = points.start + i;
            }
        }
        at
    }

    /// The point from `from` on (the buffer) nearest to `q` in projected squared
    /// distance (the first of equal ones); None if there is none or the buffer is not
    /// projected yet.
    fn scan_buffer(&self, q: &[f64], from: usize) -> Option<usize> {
        let to = self.projected.len();
        (from < to).then(|| self.scan_nearest(from..to, &self.project(q)))
    }

    /// Calls `visit` with every point of `points` whose projected squared distance from
    /// `pq` is at most `r2`, in index order.
    fn scan_within(
        &self,
        points: Range<usize>,
        pq: &[f64; K],
        r2: f64,
        visit: &mut dyn FnMut(usize),
    ) {
        for (i, p) in self.projected[points.clone()].iter().enumerate() {
            if squared_k(p, pq) <= r2 {
                visit(points.start + i);
            }
        }
    }

    fn nearest(
        &self,
        q: &[f64],
        best: &mut Option<(usize, f64)>,
        consider: &mut Consider<'_>,
        exact: bool,
    ) {
        if self.blocks.is_empty() {
            return;
        }
        let pq = self.project(q);
        for block in &self.blocks {
            let i = match &block.tree {
                Some(tree) => {
                    let r = tree
                        .query(&pq)
                        .nearest_one::<SquaredEuclidean<f64>>()
                        .execute();
                    block.start + r.item as usize
                }
                None => self.scan_nearest(block.range(), &pq),
            };
            consider(i, best);
        }
        if exact {
            return;
        }
        let Some((_, bd)) = *best else {
            return;
        };
        let r2 = bd * bd * (1.0 + 1e-12) + 1e-300;
        for block in &self.blocks {
            let Some(tree) = &block.tree else {
                self.scan_within(block.range(), &pq, r2, &mut |i| consider(i, best));
                continue;
            };
            let res = tree
                .query(&pq)
                .within::<SquaredEuclidean<f64>>(r2)
                .unsorted()
                .execute();
            // kiddo's result order is a function of the tree and the query only,
            // so ties resolve deterministically.
            for r in res.iter() {
                consider(block.start + r.item as usize, best);
            }
        }
    }

    /// Calls `visit` with every point whose projection is within `radius` of `q`'s, in
    /// no particular order (a function of the trees and the query), without collecting
    /// them.
    fn within(&self, q: &[f64], radius: f64, visit: &mut dyn FnMut(usize)) {
        if self.blocks.is_empty() {
            return;
        }
        let pq = self.project(q);
        let r2 = radius * radius * (1.0 + 1e-12) + 1e-300;
        for block in &self.blocks {
            match &block.tree {
                Some(tree) => tree
                    .query(&pq)
                    .within::<SquaredEuclidean<f64>>(r2)
                    .unsorted()
                    .visit(|r| visit(block.start + r.item as usize)),
                None => self.scan_within(block.range(), &pq, r2, visit),
            }
        }
    }
}

enum Trees {
    K2(Forest<2>),
    K3(Forest<3>),
    K4(Forest<4>),
    K5(Forest<5>),
    K6(Forest<6>),
    K7(Forest<7>),
    K8(Forest<8>),
}

/// Runs `$body` with `$f` bound to the forest of whichever K `$trees` holds.
macro_rules! with_forest {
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
    buffered_from: usize,
    exact: bool,
    /// Queries of `nearest_by` left to answer by a scan.
    scans_left: usize,
    /// Points given to the trees (projected); the rest wait for a query through them.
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
            0..=2 => Trees::K2(Forest::new(dim)),
            3 => Trees::K3(Forest::new(dim)),
            4 => Trees::K4(Forest::new(dim)),
            5 => Trees::K5(Forest::new(dim)),
            6 => Trees::K6(Forest::new(dim)),
            7 => Trees::K7(Forest::new(dim)),
            _ => Trees::K8(Forest::new(dim)),
        };
        let exact = dim <= 8;
        Self {
            dim,
            points: Vec::new(),
            trees,
            buffered_from: 0,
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

    /// Number of kiddo trees currently held (for tests).
    pub fn trees(&self) -> usize {
        with_forest!(&self.trees, f => f.blocks.iter().filter(|b| b.tree.is_some()).count())
    }

    /// Adds a point and returns its index (indices are consecutive from 0).
    ///
    /// While [`PointIndex::nearest_by`] scans, the point only joins the brute-force
    /// range (every query evaluates it there), and the trees take it in at the next
    /// query through them, with every other point added since, as one tree.
    pub fn insert(&mut self, x: &[f64]) -> usize {
        debug_assert_eq!(x.len(), self.dim);
        let id = self.len();
        self.points.extend_from_slice(x);
        if self.scans_left > 0 || self.indexed < id {
            return id;
        }
        self.indexed = id + 1;
        let flush = (id + 1 - self.buffered_from >= BUFFER).then_some(self.buffered_from);
        with_forest!(&mut self.trees, f => f.insert(x, flush));
        if flush.is_some() {
            self.buffered_from = id + 1;
        }
        id
    }

    /// Projects the points that [`PointIndex::insert`] left out of the trees, and
    /// makes them (with the buffer) one tree if that reaches the buffer's size.
    fn catch_up(&mut self) {
        let n = self.len();
        if self.indexed == n {
            return;
        }
        let (dim, from, points) = (self.dim, self.indexed, &self.points);
        let buffered_from = self.buffered_from;
        let flush = n - buffered_from >= BUFFER;
        with_forest!(&mut self.trees, f => {
            for i in from..n {
                let p = f.project(&points[i * dim..(i + 1) * dim]);
                f.projected.push(p);
            }
            if flush {
                f.flush(buffered_from);
            }
        });
        if flush {
            self.buffered_from = n;
        }
        self.indexed = n;
    }

    /// Nearest point to `q` under a distance that is never below the Euclidean
    /// distance. `dist(p, bound)` is the distance from `q` to point `p` when that is at
    /// most `bound`, and otherwise any value above `bound` (so it may stop summing as
    /// soon as a partial sum passes the bound). Returns (index, distance); among equal
    /// distances the lowest index.
    ///
    /// Such a distance can be far above the Euclidean one (a chain's summed joint
    /// distances are up to sqrt(links) times it), and then the trees' bound prunes
    /// little: when a query through the trees evaluated more than half of the points,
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
        for i in self.buffered_from..n {
            consider(i, &mut best);
        }
        with_forest!(&self.trees, f => f.nearest(q, &mut best, &mut consider, false));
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
        // Where the projection preserves distances, the buffer's nearest by its projected
        // points (as a scanned block's); else every buffered point.
        let scanned = if self.exact && self.indexed == self.len() {
            with_forest!(&self.trees, f => f.scan_buffer(q, self.buffered_from))
        } else {
            None
        };
        match scanned {
            Some(i) => consider(i, &mut best),
            None => {
                for i in self.buffered_from..self.len() {
                    consider(i, &mut best);
                }
            }
        }
        // The projection preserves Euclidean distances when D <= K: then each
        // tree's nearest neighbour is exact.
        with_forest!(&self.trees, f => f.nearest(q, &mut best, &mut consider, self.exact));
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
        for i in self.buffered_from..self.len() {
            keep(i);
        }
        with_forest!(&self.trees, f => f.within(q, radius, &mut keep));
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
        assert!(idx.trees() >= 1, "trees are used");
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
    fn queries_are_exact_at_every_size_with_scanned_and_kiddo_blocks() {
        // Up to 300 points in 3-D (blocks of 16, 32, 64, 128, 256: the smaller ones
        // scanned) and in 12-D (projected, lower bounds): after each insertion the nearest
        // point and the points within a radius match brute force.
        for dim in [3, 12] {
            let mut rng = ChaCha8Rng::seed_from_u64(7 + dim as u64);
            let mut idx = PointIndex::new(dim);
            let mut pts: Vec<Vec<f64>> = Vec::new();
            for _ in 0..300 {
                let p: Vec<f64> = (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect();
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
            assert!(idx.trees() >= 1);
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
            let (mut scanned, mut through_trees, mut deferred) = (0, 0, 0);
            for k in 0..1500 {
                let p: Vec<f64> = if k % 7 == 6 {
                    // exact duplicates: ties, some in the buffer, some in the trees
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
                    through_trees += 1;
                }
                // Points left out of the trees while scanning are still found by the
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
                    assert_eq!(idx.indexed, idx.len(), "caught up before the trees' query");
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
                scanned >= SCAN_RUN && through_trees >= 10,
                "dim {dim}: both ways exercised ({scanned} scans, {through_trees} through the trees)"
            );
            assert!(
                deferred >= 20,
                "dim {dim}: at most {deferred} points waited for the trees"
            );
        }
    }
}
