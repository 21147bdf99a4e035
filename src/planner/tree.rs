//! A search tree over states, with an exact nearest-neighbour index on the
//! space's metric features.
use super::space::Space;
use crate::manifold::PointIndex;

/// Parent marker of a root.
pub(crate) const ROOT: usize = usize::MAX;

pub(crate) struct Tree {
    n: usize,
    /// Start tree (edges respect monotone coordinates forwards) or goal tree.
    pub forward: bool,
    states: Vec<f64>,
    parent: Vec<usize>,
    chart: Vec<usize>,
    index: PointIndex,
    feat: Vec<f64>,
}

impl Tree {
    pub fn new(space: &Space, forward: bool) -> Self {
        let fd = space.metric().feature_dim();
        Self {
            n: space.dim(),
            forward,
            states: Vec::new(),
            parent: Vec::new(),
            chart: Vec::new(),
            index: PointIndex::new(fd),
            feat: vec![0.0; fd],
        }
    }

    pub fn len(&self) -> usize {
        self.parent.len()
    }

    pub fn state(&self, i: usize) -> &[f64] {
        &self.states[i * self.n..(i + 1) * self.n]
    }

    pub fn chart(&self, i: usize) -> usize {
        self.chart[i]
    }

    pub fn add(&mut self, space: &Space, x: &[f64], parent: usize, chart: usize) -> usize {
        let id = self.len();
        self.states.extend_from_slice(x);
        self.parent.push(parent);
        self.chart.push(chart);
        space.metric().features(x, &mut self.feat);
        self.index.insert(&self.feat);
        id
    }

    pub fn nearest(&mut self, space: &Space, q: &[f64]) -> usize {
        let metric = space.metric();
        metric.features(q, &mut self.feat);
        let qf = &self.feat;
        if metric.is_euclidean() {
            return self.index.nearest(qf).map(|(i, _)| i).unwrap_or(0);
        }
        self.index
            .nearest_by(qf, |p, bound| metric.distance_below(qf, p, bound))
            .map(|(i, _)| i)
            .unwrap_or(0)
    }

    /// States from the root to node `i`.
    pub fn branch(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        while i != ROOT {
            out.push(self.state(i).to_vec());
            i = self.parent[i];
        }
        out.reverse();
        out
    }
}
