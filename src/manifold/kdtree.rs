//! An incremental bucket kd-tree over points of K coordinates, for the point index.
//!
//! A point goes down to its leaf and is stored there. A leaf of more than [`LEAF`]
//! points is split at the median of its widest axis (every point below the split
//! value goes left, every other right, and both sides get at least one point), so
//! equal coordinates and duplicates never stop an insertion: a leaf whose points are
//! all equal stays one leaf and grows. When an insertion path gets deeper than
//! twice the depth of a balanced tree plus [`DEPTH_SLACK`], the whole tree is
//! rebuilt balanced (median splits from the root), which bounds the depth of the
//! queries' recursion.
//!
//! Queries are exact: a subtree is skipped only when the squared distance from the
//! query to its cell (accumulated per axis, as Arya and Mount's incremental distance)
//! exceeds the bound. kiddo 6.3's mutable tree was measured here first: after
//! 4,096 insertions from the torus maze planner, one stored point was no longer found
//! (docs/benchmarks.md).

/// Most points a leaf holds before it is split (unless they are all equal).
pub const LEAF: usize = 32;

/// Extra levels an insertion path may reach beyond twice a balanced tree's depth
/// before the tree is rebuilt.
pub const DEPTH_SLACK: usize = 8;

enum Node<const K: usize> {
    Split {
        axis: usize,
        /// Points with a coordinate below this on `axis` are in `left`, the others in
        /// `right`.
        value: f64,
        left: usize,
        right: usize,
    },
    Leaf {
        ids: Vec<usize>,
        points: Vec<[f64; K]>,
    },
}

/// Squared distance of two points, summed over the axes in order.
pub fn squared<const K: usize>(p: &[f64; K], q: &[f64; K]) -> f64 {
    let mut d2 = 0.0;
    for k in 0..K {
        let d = p[k] - q[k];
        d2 += d * d;
    }
    d2
}

/// See the module doc.
pub struct KdTree<const K: usize> {
    nodes: Vec<Node<K>>,
    len: usize,
    leaves: usize,
}

impl<const K: usize> Default for KdTree<K> {
    fn default() -> Self {
        Self {
            nodes: vec![Node::Leaf {
                ids: Vec::new(),
                points: Vec::new(),
            }],
            len: 0,
            leaves: 1,
        }
    }
}

impl<const K: usize> KdTree<K> {
    /// Number of points stored.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True if no point is stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Depth of the deepest leaf (the root is depth 0).
    pub fn depth(&self) -> usize {
        let mut stack = vec![(0, 0)];
        let mut deepest = 0;
        while let Some((n, d)) = stack.pop() {
            deepest = deepest.max(d);
            if let Node::Split { left, right, .. } = &self.nodes[n] {
                stack.push((*left, d + 1));
                stack.push((*right, d + 1));
            }
        }
        deepest
    }

    /// Adds point `p` under the caller's index `id`.
    pub fn insert(&mut self, id: usize, p: [f64; K]) {
        let mut n = 0;
        let mut depth = 0;
        while let Node::Split {
            axis,
            value,
            left,
            right,
        } = &self.nodes[n]
        {
            n = if p[*axis] < *value { *left } else { *right };
            depth += 1;
        }
        let Node::Leaf { ids, points } = &mut self.nodes[n] else {
            unreachable!("the descent ends at a leaf");
        };
        ids.push(id);
        points.push(p);
        self.len += 1;
        if ids.len() <= LEAF {
            return;
        }
        let items: Vec<(usize, [f64; K])> = ids.drain(..).zip(points.drain(..)).collect();
        self.leaves -= 1;
        self.build(n, items);
        let balanced = (usize::BITS - self.leaves.leading_zeros()) as usize;
        if depth + 1 > 2 * balanced + DEPTH_SLACK {
            self.rebuild();
        }
    }

    /// Rebuilds the whole tree balanced.
    fn rebuild(&mut self) {
        let mut items = Vec::with_capacity(self.len);
        for node in &mut self.nodes {
            if let Node::Leaf { ids, points } = node {
                items.extend(ids.drain(..).zip(points.drain(..)));
            }
        }
        items.sort_unstable_by_key(|&(id, _)| id);
        self.nodes.truncate(1);
        self.leaves = 0;
        self.build(0, items);
    }

    /// Makes node `n` a balanced subtree of `items`: a leaf if they fit or are all
    /// equal, else a split at the median of their widest axis.
    fn build(&mut self, n: usize, mut items: Vec<(usize, [f64; K])>) {
        let split = (items.len() > LEAF).then(|| widest_axis(&items)).flatten();
        let Some(axis) = split else {
            let (ids, points) = items.into_iter().unzip();
            self.nodes[n] = Node::Leaf { ids, points };
            self.leaves += 1;
            return;
        };
        items.sort_by(|a, b| a.1[axis].total_cmp(&b.1[axis]).then(a.0.cmp(&b.0)));
        let at = split_index(&items, axis);
        let value = items[at].1[axis];
        let right_items = items.split_off(at);
        let (left, right) = (self.nodes.len(), self.nodes.len() + 1);
        for _ in 0..2 {
            self.nodes.push(Node::Leaf {
                ids: Vec::new(),
                points: Vec::new(),
            });
        }
        self.nodes[n] = Node::Split {
            axis,
            value,
            left,
            right,
        };
        self.build(left, items);
        self.build(right, right_items);
    }

    /// The stored point nearest to `q` with its squared distance, if the squared
    /// distance is below `bound` (among equal ones, the first found).
    pub fn nearest(&self, q: &[f64; K], bound: f64) -> Option<(usize, f64)> {
        let mut best = (usize::MAX, bound);
        let mut off = [0.0; K];
        self.nearest_in(0, q, 0.0, &mut off, &mut best);
        (best.0 != usize::MAX).then_some(best)
    }

    fn nearest_in(
        &self,
        n: usize,
        q: &[f64; K],
        rd: f64,
        off: &mut [f64; K],
        best: &mut (usize, f64),
    ) {
        match &self.nodes[n] {
            Node::Leaf { ids, points } => {
                for (id, p) in ids.iter().zip(points) {
                    let d2 = squared(p, q);
                    if d2 < best.1 {
                        *best = (*id, d2);
                    }
                }
            }
            Node::Split {
                axis,
                value,
                left,
                right,
            } => {
                let diff = q[*axis] - value;
                let (near, far) = if diff < 0.0 {
                    (*left, *right)
                } else {
                    (*right, *left)
                };
                self.nearest_in(near, q, rd, off, best);
                let old = off[*axis];
                let far_rd = rd - old * old + diff * diff;
                if far_rd < best.1 {
                    off[*axis] = diff;
                    self.nearest_in(far, q, far_rd, off, best);
                    off[*axis] = old;
                }
            }
        }
    }

    /// Calls `visit` with the index of every stored point within squared distance
    /// `r2` of `q`, in an order that is a function of the tree and the query.
    pub fn within(&self, q: &[f64; K], r2: f64, visit: &mut dyn FnMut(usize)) {
        let mut off = [0.0; K];
        self.within_in(0, q, r2, 0.0, &mut off, visit);
    }

    fn within_in(
        &self,
        n: usize,
        q: &[f64; K],
        r2: f64,
        rd: f64,
        off: &mut [f64; K],
        visit: &mut dyn FnMut(usize),
    ) {
        match &self.nodes[n] {
            Node::Leaf { ids, points } => {
                for (id, p) in ids.iter().zip(points) {
                    if squared(p, q) <= r2 {
                        visit(*id);
                    }
                }
            }
            Node::Split {
                axis,
                value,
                left,
                right,
            } => {
                let diff = q[*axis] - value;
                let (near, far) = if diff < 0.0 {
                    (*left, *right)
                } else {
                    (*right, *left)
                };
                self.within_in(near, q, r2, rd, off, visit);
                let old = off[*axis];
                let far_rd = rd - old * old + diff * diff;
                if far_rd <= r2 {
                    off[*axis] = diff;
                    self.within_in(far, q, r2, far_rd, off, visit);
                    off[*axis] = old;
                }
            }
        }
    }
}

/// The axis along which `items` spread most, None if they are all equal.
fn widest_axis<const K: usize>(items: &[(usize, [f64; K])]) -> Option<usize> {
    let mut lo = [f64::INFINITY; K];
    let mut hi = [f64::NEG_INFINITY; K];
    for (_, p) in items {
        for k in 0..K {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let (axis, spread) =
        (0..K)
            .map(|k| (k, hi[k] - lo[k]))
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    (spread > 0.0).then_some(axis)
}

/// In `items` sorted along `axis` (not all equal there), the first index of the right
/// side: near the middle, with every point before it strictly below the point at it.
fn split_index<const K: usize>(items: &[(usize, [f64; K])], axis: usize) -> usize {
    let v = |i: usize| items[i].1[axis];
    let mid = items.len() / 2;
    let mut at = mid;
    while at > 0 && v(at - 1) == v(mid) {
        at -= 1;
    }
    if at == 0 {
        at = mid;
        while v(at) == v(mid) {
            at += 1;
        }
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn brute<const K: usize>(pts: &[[f64; K]], q: &[f64; K]) -> f64 {
        pts.iter()
            .map(|p| squared(p, q))
            .fold(f64::INFINITY, f64::min)
    }

    /// Inserts `pts` in order; after each insertion checks a nearest and a radius
    /// query against brute force, and at the end that every point is found.
    fn check<const K: usize>(pts: &[[f64; K]], rng: &mut ChaCha8Rng) -> KdTree<K> {
        let mut t = KdTree::<K>::default();
        for (i, p) in pts.iter().enumerate() {
            t.insert(i, *p);
            let q: [f64; K] = std::array::from_fn(|_| rng.random_range(-1.5..1.5));
            let (j, d2) = t.nearest(&q, f64::INFINITY).expect("nonempty");
            assert_eq!(d2, brute(&pts[..=i], &q), "{} points", i + 1);
            assert_eq!(squared(&pts[j], &q), d2);
            let r2 = d2 + 0.1;
            let mut got = Vec::new();
            t.within(&q, r2, &mut |k| got.push(k));
            got.sort_unstable();
            let want: Vec<usize> = (0..=i).filter(|&k| squared(&pts[k], &q) <= r2).collect();
            assert_eq!(got, want, "{} points", i + 1);
        }
        assert_eq!(t.len(), pts.len());
        for (i, p) in pts.iter().enumerate() {
            let mut found = false;
            t.within(p, 0.0, &mut |k| found |= k == i);
            assert!(found, "point {i} is found");
        }
        t
    }

    #[test]
    fn exact_for_random_points_locked_axes_grids_and_duplicates() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let random: Vec<[f64; 3]> = (0..1500)
            .map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0)))
            .collect();
        check(&random, &mut rng);
        // One axis locked, the others on a coarse grid: many equal coordinates.
        let grid: Vec<[f64; 4]> = (0..1500)
            .map(|_| {
                std::array::from_fn(|k| match k {
                    2 => 0.25,
                    _ => rng.random_range(0..5) as f64 * 0.2,
                })
            })
            .collect();
        check(&grid, &mut rng);
        // Every point equal: one leaf that grows.
        let same = vec![[0.5; 2]; 300];
        let t = check(&same, &mut rng);
        assert_eq!(t.depth(), 0);
    }

    #[test]
    fn sorted_insertions_keep_the_depth_bounded() {
        // Points inserted in order along a line: without the rebuild every split
        // would deepen the same branch.
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let line: Vec<[f64; 2]> = (0..5000).map(|i| [i as f64 * 1e-3, 0.0]).collect();
        let t = check(&line, &mut rng);
        let balanced = (usize::BITS - t.leaves.leading_zeros()) as usize;
        assert!(
            t.depth() <= 2 * balanced + DEPTH_SLACK,
            "depth {} with {} leaves",
            t.depth(),
            t.leaves
        );
    }
}
