//! Exact nearest-neighbour index over runtime-dimension points, built on kiddo.
//!
//! kiddo's dimension is a compile-time constant and its mutable tree silently
//! drops points when many share a coordinate on one axis (a locked joint makes a
//! whole axis constant; DEPENDENCIES.md). So this index:
//! - maps each point (D entries) to K = 8 coordinates by a fixed orthonormal
//!   projection P (the identity, zero-padded, when D <= K), so ||P(a - b)|| is a
//!   lower bound of the Euclidean distance ||a - b||;
//! - keeps the newest points in a brute-force buffer of at most 64 points and the
//!   rest in immutable kiddo trees of doubling sizes (a binary counter: two trees of
//!   equal size are merged and rebuilt), so no point is ever refused;
//! - answers exact queries for any distance d that satisfies d(a, b) >= ||a - b||
//!   (Euclidean, the workspace distance of a chain, arc length on an angle given as
//!   (cos, sin)): candidates come in order of the projected lower bound and the
//!   search stops when the bound exceeds the best true distance.
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use std::num::NonZeroUsize;

/// Number of projected coordinates indexed by kiddo.
pub const K: usize = 8;
/// Size of the brute-force buffer of newest points.
pub const BUFFER: usize = 64;

struct Block {
    start: usize,
    len: usize,
    tree: ImmutableKdTree<f64, K>,
}

/// Exact nearest-neighbour index; see the module doc.
pub struct PointIndex {
    dim: usize,
    points: Vec<f64>,
    proj: Vec<f64>,
    projected: Vec<[f64; K]>,
    blocks: Vec<Block>,
    buffered_from: usize,
}

fn euclid(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// A fixed pseudo-random orthonormal K x D projection (Gram-Schmidt of a
/// deterministic Gaussian-like matrix), or the padded identity when D <= K.
fn projection(dim: usize) -> Vec<f64> {
    let mut p = vec![0.0; K * dim];
    if dim <= K {
        for i in 0..dim {
            p[i * dim + i] = 1.0;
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
    for r in 0..K {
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
        Self {
            dim,
            points: Vec::new(),
            proj: projection(dim),
            projected: Vec::new(),
            blocks: Vec::new(),
            buffered_from: 0,
        }
    }

    /// Number of points stored.
    pub fn len(&self) -> usize {
        self.projected.len()
    }

    /// True if no point is stored.
    pub fn is_empty(&self) -> bool {
        self.projected.is_empty()
    }

    /// Point `i` (D entries).
    pub fn point(&self, i: usize) -> &[f64] {
        &self.points[i * self.dim..(i + 1) * self.dim]
    }

    /// Number of kiddo trees currently held (for tests).
    pub fn trees(&self) -> usize {
        self.blocks.len()
    }

    fn project_point(&self, x: &[f64]) -> [f64; K] {
        let mut out = [0.0; K];
        for (r, o) in out.iter_mut().enumerate() {
            let row = &self.proj[r * self.dim..(r + 1) * self.dim];
            *o = row.iter().zip(x).map(|(a, b)| a * b).sum();
        }
        out
    }

    /// Adds a point and returns its index (indices are consecutive from 0).
    pub fn insert(&mut self, x: &[f64]) -> usize {
        debug_assert_eq!(x.len(), self.dim);
        let id = self.len();
        self.points.extend_from_slice(x);
        let p = self.project_point(x);
        self.projected.push(p);
        if self.len() - self.buffered_from >= BUFFER {
            self.push_block(self.buffered_from, self.len() - self.buffered_from);
            self.buffered_from = self.len();
            while self.blocks.len() >= 2 {
                let l = self.blocks.len();
                if self.blocks[l - 2].len > self.blocks[l - 1].len {
                    break;
                }
                let b = self.blocks.pop().expect("two blocks");
                let a = self.blocks.pop().expect("two blocks");
                self.push_block(a.start, a.len + b.len);
            }
        }
        id
    }

    fn push_block(&mut self, start: usize, len: usize) {
        let tree = ImmutableKdTree::new_from_slice(&self.projected[start..start + len])
            .expect("kiddo builds an immutable tree from any finite slice");
        self.blocks.push(Block { start, len, tree });
    }

    /// Nearest point to `q` under a distance `dist(i)` (distance from `q` to point
    /// i) that is never below the Euclidean distance. Returns (index, distance).
    pub fn nearest_by(
        &self,
        q: &[f64],
        mut dist: impl FnMut(usize) -> f64,
    ) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        let mut consider = |i: usize, best: &mut Option<(usize, f64)>| {
            let d = dist(i);
            if best.is_none_or(|(_, bd)| d < bd) {
                *best = Some((i, d));
            }
        };
        for i in self.buffered_from..self.len() {
            consider(i, &mut best);
        }
        if self.blocks.is_empty() {
            return best;
        }
        let pq = self.project_point(q);
        for block in &self.blocks {
            let mut m = 8.min(block.len);
            let mut done = 0;
            loop {
                let res = block
                    .tree
                    .query(&pq)
                    .nearest_n::<SquaredEuclidean<f64>>(NonZeroUsize::new(m).expect("m > 0"))
                    .execute();
                let mut pruned = false;
                for r in res.iter().skip(done) {
                    let lb = r.distance.max(0.0).sqrt();
                    if best.is_some_and(|(_, bd)| lb > bd) {
                        pruned = true;
                        break;
                    }
                    consider(block.start + r.item as usize, &mut best);
                }
                done = res.len();
                if pruned || m >= block.len {
                    break;
                }
                m = (m * 4).min(block.len);
            }
        }
        best
    }

    /// Nearest point to `q` in Euclidean distance.
    pub fn nearest(&self, q: &[f64]) -> Option<(usize, f64)> {
        self.nearest_by(q, |i| euclid(q, self.point(i)))
    }

    /// All points within `radius` of `q` under `dist` (never below Euclidean),
    /// sorted by distance then index.
    pub fn within_by(
        &self,
        q: &[f64],
        radius: f64,
        mut dist: impl FnMut(usize) -> f64,
    ) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        for i in self.buffered_from..self.len() {
            let d = dist(i);
            if d <= radius {
                out.push((i, d));
            }
        }
        if !self.blocks.is_empty() {
            let pq = self.project_point(q);
            let r2 = radius * radius * (1.0 + 1e-12) + 1e-300;
            for block in &self.blocks {
                let res = block
                    .tree
                    .query(&pq)
                    .within::<SquaredEuclidean<f64>>(r2)
                    .execute();
                for r in res {
                    let i = block.start + r.item as usize;
                    let d = dist(i);
                    if d <= radius {
                        out.push((i, d));
                    }
                }
            }
        }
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
    fn exact_with_locked_axes_and_duplicates() {
        check_dim(3, &[], 700);
        check_dim(5, &[1, 2], 600);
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
}
