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
//! Every node keeps the bounding box of its points. Queries are exact: a subtree is
//! skipped only when the squared distance from the query to its box is not below the
//! bound, and of two children the nearer box is searched first. Against the cell
//! bound (the distance to the splits' half-spaces, accumulated per axis as in Arya and
//! Mount), the boxes took the sphere problem's seeds 0-19 from 527.4e6 to 483.1e6
//! instructions: its queries often lie far outside the points, where the border cells
//! are unbounded.
//!
//! kiddo 6.3's mutable tree was tried first: after 4,096 insertions from the torus
//! maze planner, one stored point was no longer found by a query (docs/benchmarks.md).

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

/// The box of no point.
fn empty_box<const K: usize>() -> ([f64; K], [f64; K]) {
    ([f64::INFINITY; K], [f64::NEG_INFINITY; K])
}

/// Squared distance from `q` to the box (lo, hi); 0 inside.
fn box_distance<const K: usize>(q: &[f64; K], b: &([f64; K], [f64; K])) -> f64 {
    let mut d2 = 0.0;
    for k in 0..K {
        let d = (b.0[k] - q[k]).max(q[k] - b.1[k]).max(0.0);
        d2 += d * d;
    }
    d2
}

/// See the module doc.
pub struct KdTree<const K: usize> {
    nodes: Vec<Node<K>>,
    /// Each node's bounding box of its points (lower and upper corners).
    boxes: Vec<([f64; K], [f64; K])>,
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
            boxes: vec![empty_box()],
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
        grow(&mut self.boxes[0], &p);
        while let Node::Split {
            axis,
            value,
            left,
            right,
        } = &self.nodes[n]
        {
            n = if p[*axis] < *value { *left } else { *right };
            depth += 1;
            grow(&mut self.boxes[n], &p);
        }
        let Node::Leaf { ids, points } = &mut self.nodes[n] else {
            unreachable!("the descent ends at a leaf");
        };
        ids.push(id);
        points.push(p);
        self.len += 1;
        // A leaf of equal points (its box a point) stays as it is.
        if ids.len() <= LEAF || widest_axis(&self.boxes[n]).is_none() {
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
        self.boxes.truncate(1);
        self.leaves = 0;
        self.build(0, items);
    }

    /// Makes node `n` a balanced subtree of `items`: a leaf if they fit or are all
    /// equal, else a split at the median of their widest axis.
    fn build(&mut self, n: usize, items: Vec<(usize, [f64; K])>) {
        let mut b = empty_box();
        for (_, p) in &items {
            grow(&mut b, p);
        }
        self.boxes[n] = b;
        let split = (items.len() > LEAF).then(|| widest_axis(&b)).flatten();
        let Some(axis) = split else {
            let mut ids = Vec::with_capacity(LEAF + 1);
            let mut points = Vec::with_capacity(LEAF + 1);
            for (id, p) in items {
                ids.push(id);
                points.push(p);
            }
            self.nodes[n] = Node::Leaf { ids, points };
            self.leaves += 1;
            return;
        };
        let value = split_value(&items, axis);
        // A stable partition: each side keeps the points' order (ties in the queries
        // go to the first found).
        let mut items = items;
        let mut right_items = Vec::with_capacity(items.len());
        items.retain(|it| {
            let below = it.1[axis] < value;
            if !below {
                right_items.push(*it);
            }
            below
        });
        let (left, right) = (self.nodes.len(), self.nodes.len() + 1);
        for _ in 0..2 {
            self.nodes.push(Node::Leaf {
                ids: Vec::new(),
                points: Vec::new(),
            });
            self.boxes.push(empty_box());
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
        let d0 = box_distance(q, &self.boxes[0]);
        if d0 < bound {
            self.nearest_in(0, q, &mut best);
        }
        (best.0 != usize::MAX).then_some(best)
    }

    fn nearest_in(&self, n: usize, q: &[f64; K], best: &mut (usize, f64)) {
        match &self.nodes[n] {
            Node::Leaf { ids, points } => {
                for (id, p) in ids.iter().zip(points) {
                    let d2 = squared(p, q);
                    if d2 < best.1 {
                        *best = (*id, d2);
                    }
                }
            }
            Node::Split { left, right, .. } => {
                let dl = box_distance(q, &self.boxes[*left]);
                let dr = box_distance(q, &self.boxes[*right]);
                let ((near, dn), (far, df)) = if dl <= dr {
                    ((*left, dl), (*right, dr))
                } else {
                    ((*right, dr), (*left, dl))
                };
                if dn < best.1 {
                    self.nearest_in(near, q, best);
                }
                if df < best.1 {
                    self.nearest_in(far, q, best);
                }
            }
        }
    }

    /// Calls `visit` with the index of every stored point within squared distance
    /// `r2` of `q`, in an order that is a function of the tree and the query.
    pub fn within(&self, q: &[f64; K], r2: f64, visit: &mut dyn FnMut(usize)) {
        if box_distance(q, &self.boxes[0]) <= r2 {
            self.within_in(0, q, r2, visit);
        }
    }

    fn within_in(&self, n: usize, q: &[f64; K], r2: f64, visit: &mut dyn FnMut(usize)) {
        match &self.nodes[n] {
            Node::Leaf { ids, points } => {
                for (id, p) in ids.iter().zip(points) {
                    if squared(p, q) <= r2 {
                        visit(*id);
                    }
                }
            }
            Node::Split { left, right, .. } => {
                for c in [*left, *right] {
                    if box_distance(q, &self.boxes[c]) <= r2 {
                        self.within_in(c, q, r2, visit);
                    }
                }
            }
        }
    }
}

/// Extends box `b` to hold `p`.
fn grow<const K: usize>(b: &mut ([f64; K], [f64; K]), p: &[f64; K]) {
    for k in 0..K {
        b.0[k] = b.0[k].min(p[k]);
        b.1[k] = b.1[k].max(p[k]);
    }
}

/// The axis along which box `b` is widest, None if it is a point.
fn widest_axis<const K: usize>(b: &([f64; K], [f64; K])) -> Option<usize> {
    let (axis, spread) =
        (0..K)
            .map(|k| (k, b.1[k] - b.0[k]))
            .fold((0, 0.0), |a, c| if c.1 > a.1 { c } else { a });
    (spread > 0.0).then_some(axis)
}

/// The split value of `items` (not all equal on `axis`): their median coordinate on
/// `axis` if some are below it, else the least coordinate above it, so that both
/// sides (below it; at or above it) get a point.
fn split_value<const K: usize>(items: &[(usize, [f64; K])], axis: usize) -> f64 {
    let mut v: Vec<f64> = items.iter().map(|it| it.1[axis]).collect();
    let mid = v.len() / 2;
    let (below, &mut m, above) = v.select_nth_unstable_by(mid, f64::total_cmp);
    if below.iter().any(|&x| x < m) {
        return m;
    }
    above
        .iter()
        .copied()
        .filter(|&x| x > m)
        .min_by(f64::total_cmp)
        .expect("the points are not all equal on the axis")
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
        assert_eq!((t.depth(), t.leaves), (0, 1));
        // Equal points, then others: the leaf of equal points splits off the others.
        let mut mixed = vec![[0.5; 3]; 100];
        mixed.extend((0..400).map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0))));
        check(&mixed, &mut rng);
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
