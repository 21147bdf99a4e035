//! The atlas: an arena of charts addressed by index, with a nearest-chart index
//! (Jaillet and Porta 2013, section IV; OMPL `AtlasStateSpace`).
use super::chart::Chart;
use super::constraint::Constraint;
use super::error::{ChartError, ParamsError};
use super::index::PointIndex;
use super::params::AtlasParams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// An arena of [`Chart`]s plus a [`PointIndex`] over their centres.
pub struct Atlas {
    params: AtlasParams,
    tolerance: f64,
    n: usize,
    k: usize,
    rho_s: f64,
    cos_alpha: f64,
    charts: Vec<Chart>,
    index: PointIndex,
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// A standard normal variate (Box-Muller), from the seeded RNG.
pub fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Dimensions up to which [`sample_ball`] draws by rejection from the cube (accepted
/// with probability pi/4 for k = 2, pi/6 for k = 3, 0.31 for k = 4, falling to 0.16
/// for k = 5 and 0.08 for k = 6, where the normal variates take fewer draws).
const CUBE_REJECTION_MAX_K: usize = 4;

/// A point uniformly distributed in the k-ball of radius `r`, into `u`: by
/// rejection from the cube [-r, r]^k for small k, else a normal direction and a
/// radius r U^(1/k).
pub fn sample_ball(rng: &mut ChaCha8Rng, r: f64, u: &mut [f64]) {
    if u.len() <= CUBE_REJECTION_MAX_K {
        loop {
            let mut s = 0.0;
            for ui in u.iter_mut() {
                *ui = 2.0 * rng.random::<f64>() - 1.0;
                s += *ui * *ui;
            }
            if s <= 1.0 {
                u.iter_mut().for_each(|ui| *ui *= r);
                return;
            }
        }
    }
    loop {
        let mut s = 0.0;
        for ui in u.iter_mut() {
            *ui = gaussian(rng);
            s += *ui * *ui;
        }
        if s > 1e-20 {
            let scale = r * rng.random::<f64>().powf(1.0 / u.len() as f64) / s.sqrt();
            u.iter_mut().for_each(|ui| *ui *= scale);
            return;
        }
    }
}

impl Atlas {
    /// An empty atlas for a manifold of dimension `k` in R^`n`; `tolerance` is the
    /// ||F|| a chart centre must meet. Parameters are validated.
    pub fn new(
        n: usize,
        k: usize,
        params: AtlasParams,
        tolerance: f64,
    ) -> Result<Self, ParamsError> {
        params.validate()?;
        Ok(Self {
            params,
            tolerance,
            n,
            k,
            rho_s: params.sampling_radius(k),
            cos_alpha: params.alpha.cos(),
            charts: Vec::new(),
            index: PointIndex::new(n),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &AtlasParams {
        &self.params
    }

    /// Number of charts.
    pub fn len(&self) -> usize {
        self.charts.len()
    }

    /// True if there is no chart.
    pub fn is_empty(&self) -> bool {
        self.charts.is_empty()
    }

    /// Chart `i`.
    pub fn chart(&self, i: usize) -> &Chart {
        &self.charts[i]
    }

    /// Manifold dimension k.
    pub fn manifold_dim(&self) -> usize {
        self.k
    }

    /// Creates a chart centred at `x` and links it to every chart whose centre is
    /// within 2 rho (mutual half-spaces). Returns its index.
    pub fn create_chart(&mut self, c: &dyn Constraint, x: &[f64]) -> Result<usize, ChartError> {
        let mut chart = Chart::new(c, x, self.tolerance)?;
        let id = self.charts.len();
        let near = self.index.within(x, 2.0 * self.params.rho);
        for &(j, _) in &near {
            chart.add_halfspace(j, self.charts[j].centre());
            self.charts[j].add_halfspace(id, x);
        }
        self.charts.push(chart);
        self.index.insert(x);
        Ok(id)
    }

    /// The chart whose validity region contains `x`: |psi_inverse(x)| <= rho,
    /// inside its polytope, and |x - phi(u)| <= epsilon; the nearest such centre.
    /// `u` (k) and `phi` (n) are scratch.
    pub fn owning_chart(&self, x: &[f64], u: &mut [f64], phi: &mut [f64]) -> Option<usize> {
        let r = (self.params.rho.powi(2) + self.params.epsilon.powi(2)).sqrt();
        for (j, _) in self.index.within(x, r) {
            let ch = &self.charts[j];
            ch.psi_inverse(x, u);
            if norm(u) > self.params.rho || !ch.in_polytope(u) {
                continue;
            }
            ch.phi(u, phi);
            let d: f64 = phi
                .iter()
                .zip(x)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
            if d <= self.params.epsilon {
                return Some(j);
            }
        }
        None
    }

    /// True if the step from tangent coordinates `u_prev` to `u_new` (landing on
    /// the manifold at `x_new`, a step of ambient length `step`) leaves chart `i`'s
    /// validity region: |x_new - phi(u_new)| > epsilon, the step angle exceeds alpha
    /// (|u_new - u_prev| / step < cos alpha), |u_new| > rho, or u_new is outside
    /// the polytope. `phi` (n) is scratch.
    pub fn leaves_chart(
        &self,
        i: usize,
        u_prev: &[f64],
        u_new: &[f64],
        x_new: &[f64],
        step: f64,
        phi: &mut [f64],
    ) -> bool {
        let ch = &self.charts[i];
        if norm(u_new) > self.params.rho || !ch.in_polytope(u_new) {
            return true;
        }
        ch.phi(u_new, phi);
        let d: f64 = phi
            .iter()
            .zip(x_new)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        if d > self.params.epsilon {
            return true;
        }
        let du: f64 = u_prev
            .iter()
            .zip(u_new)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        step > 0.0 && du / step < self.cos_alpha
    }

    /// Samples a target: a chart uniformly at random and u uniformly in its ball of
    /// radius rho_s, both drawn again while u is outside that chart's polytope (at
    /// most 16 tries; the last draw is kept), and writes phi(u) into `out` (n). `u`
    /// (k) is scratch. Returns the chart.
    ///
    /// Drawing the chart again with each rejection (Jaillet and Porta 2013; OMPL's
    /// `AtlasStateSampler`) samples the union of the polytopes uniformly, so charts at
    /// the atlas's border, whose polytopes reach out to rho_s, receive more targets
    /// than charts hemmed in by their neighbours.
    pub fn sample(&self, rng: &mut ChaCha8Rng, out: &mut [f64], u: &mut [f64]) -> usize {
        let n = self.charts.len();
        self.sample_drawing(rng, out, u, |rng| rng.random_range(0..n))
    }

    /// [`Atlas::sample`] among the charts `among` only (indices of charts of this atlas;
    /// not empty): the target is uniform over the union of their polytopes.
    pub fn sample_among(
        &self,
        rng: &mut ChaCha8Rng,
        out: &mut [f64],
        u: &mut [f64],
        among: &[usize],
    ) -> usize {
        assert!(!among.is_empty(), "sample_among needs a chart to draw from");
        self.sample_drawing(rng, out, u, |rng| among[rng.random_range(0..among.len())])
    }

    /// The draw of [`Atlas::sample`] with the chart drawn by `chart`.
    fn sample_drawing(
        &self,
        rng: &mut ChaCha8Rng,
        out: &mut [f64],
        u: &mut [f64],
        mut chart: impl FnMut(&mut ChaCha8Rng) -> usize,
    ) -> usize {
        let mut i = 0;
        for _ in 0..16 {
            i = chart(rng);
            sample_ball(rng, self.rho_s, u);
            if self.charts[i].in_polytope(u) {
                break;
            }
        }
        self.charts[i].phi(u, out);
        i
    }

    /// Ambient dimension n.
    pub fn ambient_dim(&self) -> usize {
        self.n
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manifold::constraint::tests::Sphere;
    use crate::manifold::{ChartScratch, ProjectOptions};
    use rand::SeedableRng;

    fn unit(v: [f64; 3]) -> Vec<f64> {
        let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.iter().map(|a| a / r).collect()
    }

    /// A patch of 12 charts around the north pole of the unit sphere.
    fn polar_patch() -> Atlas {
        let mut atlas = Atlas::new(3, 2, AtlasParams::default(), 1e-6).unwrap();
        for i in 0..12 {
            let a = i as f64 * 0.9;
            let r = 0.1 + 0.03 * i as f64;
            atlas
                .create_chart(&Sphere, &unit([r * a.cos(), r * a.sin(), 1.0]))
                .unwrap();
        }
        atlas
    }

    #[test]
    fn sample_among_draws_from_the_given_charts_only() {
        let atlas = polar_patch();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (mut x, mut u) = ([0.0; 3], [0.0; 2]);
        let among = [2, 7, 11];
        let mut seen = [0usize; 12];
        for _ in 0..600 {
            let i = atlas.sample_among(&mut rng, &mut x, &mut u, &among);
            seen[i] += 1;
            // The target is phi(u) of the chart returned: its centre plus the tangent
            // step, within rho_s of the centre.
            let c = atlas.chart(i).centre();
            let d: f64 = x.iter().zip(c).map(|(a, b)| (a - b).powi(2)).sum();
            assert!((d.sqrt() - norm(&u)).abs() < 1e-12);
            assert!(norm(&u) <= atlas.rho_s + 1e-12);
        }
        for (i, &n) in seen.iter().enumerate() {
            if among.contains(&i) {
                assert!(n > 0, "chart {i} was never drawn");
            } else {
                assert_eq!(n, 0, "chart {i} is not among the given charts");
            }
        }
    }

    #[test]
    fn halfspaces_keep_samples_in_their_chart() {
        let atlas = polar_patch();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        assert!(atlas.chart(0).halfspaces().len() >= 3);
        let opts = ProjectOptions::default();
        let mut s = ChartScratch::new(3, 1);
        let (mut x, mut u, mut y, mut phi) = ([0.0; 3], [0.0; 2], [0.0; 3], [0.0; 3]);
        let mut inside = 0;
        for _ in 0..400 {
            let i = atlas.sample(&mut rng, &mut x, &mut u);
            if !atlas.chart(i).in_polytope(&u) || norm(&u) > atlas.params().rho {
                continue;
            }
            inside += 1;
            assert!(atlas
                .chart(i)
                .psi(&Sphere, &u, &mut y, &opts, &mut s)
                .converged());
            // In tangent coordinates of chart i the sample is no closer to any
            // neighbour's centre than to chart i's centre (bisector property).
            for h in atlas.chart(i).halfspaces() {
                let dn: f64 = h.normal.iter().zip(&u).map(|(a, b)| (a - b).powi(2)).sum();
                assert!(dn.sqrt() >= norm(&u) - 1e-12);
            }
            // And the owning-chart lookup finds a chart that owns it.
            let mut u2 = [0.0; 2];
            if let Some(j) = atlas.owning_chart(&y, &mut u2, &mut phi) {
                atlas.chart(j).psi_inverse(&y, &mut u2);
                assert!(atlas.chart(j).in_polytope(&u2));
            }
        }
        assert!(inside > 50);
    }

    #[test]
    fn ball_samples_are_uniform() {
        // Inside the ball, a fraction 2^-k within half the radius, zero mean and
        // E[u_i^2] = r^2 / (k + 2): both drawing methods (the cube's rejection for
        // small k, normal directions beyond).
        let r = 0.7;
        for k in 1..=7 {
            let mut rng = ChaCha8Rng::seed_from_u64(11 + k as u64);
            let n = 40_000;
            let mut u = vec![0.0; k];
            let (mut half, mut mean, mut second) = (0usize, vec![0.0; k], vec![0.0; k]);
            for _ in 0..n {
                sample_ball(&mut rng, r, &mut u);
                let d = norm(&u);
                assert!(d <= r * (1.0 + 1e-12), "k = {k}: |u| = {d} beyond {r}");
                half += usize::from(d <= 0.5 * r);
                for i in 0..k {
                    mean[i] += u[i] / n as f64;
                    second[i] += u[i] * u[i] / n as f64;
                }
            }
            let p = 0.5f64.powi(k as i32);
            let got = half as f64 / n as f64;
            let sd = (p * (1.0 - p) / n as f64).sqrt();
            assert!(
                (got - p).abs() < 5.0 * sd,
                "k = {k}: {got} within r/2, expected {p}"
            );
            let var = r * r / (k as f64 + 2.0);
            for i in 0..k {
                assert!(
                    mean[i].abs() < 5.0 * (var / n as f64).sqrt(),
                    "k = {k}: mean {mean:?}"
                );
                assert!(
                    (second[i] - var).abs() < 0.03 * var,
                    "k = {k}: E[u^2] {second:?}, expected {var}"
                );
            }
        }
    }

    #[test]
    fn samples_spread_over_the_charts_by_their_polytopes() {
        // A rejected sample draws its chart again (Jaillet and Porta; OMPL's
        // AtlasStateSampler), so the atlas is sampled uniformly over the charts'
        // polytopes within rho_s: a chart hemmed in by its neighbours receives fewer
        // samples than one at the atlas's border.
        let atlas = polar_patch();
        let nc = atlas.len();
        // Each chart's share of its sampling ball inside its polytope, estimated
        // with a stream of its own.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut u = [0.0; 2];
        let area: Vec<f64> = (0..nc)
            .map(|i| {
                let m = 20_000;
                let inside = (0..m)
                    .filter(|_| {
                        sample_ball(&mut rng, atlas.rho_s, &mut u);
                        atlas.chart(i).in_polytope(&u)
                    })
                    .count();
                inside as f64 / m as f64
            })
            .collect();
        let total: f64 = area.iter().sum();
        let (least, most) = area
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        assert!(most > 2.0 * least, "the patch's polytopes differ: {area:?}");
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let mut x = [0.0; 3];
        let mut count = vec![0usize; nc];
        let mut kept = 0;
        for _ in 0..30_000 {
            let i = atlas.sample(&mut rng, &mut x, &mut u);
            if atlas.chart(i).in_polytope(&u) {
                count[i] += 1;
                kept += 1;
            }
        }
        for i in 0..nc {
            let p = area[i] / total;
            let got = count[i] as f64 / kept as f64;
            let sd = (p * (1.0 - p) / kept as f64).sqrt();
            assert!(
                (got - p).abs() < 5.0 * sd + 0.005,
                "chart {i}: share {got}, expected {p} (polytope fraction {})",
                area[i]
            );
        }
    }

    #[test]
    fn owning_chart_of_a_centre_is_itself() {
        let mut atlas = Atlas::new(3, 2, AtlasParams::default(), 1e-6).unwrap();
        let mut ids = Vec::new();
        for i in 0..200 {
            let a = i as f64 * 0.37;
            let z = -1.0 + 2.0 * (i as f64 + 0.5) / 200.0;
            let r = (1.0 - z * z).sqrt();
            ids.push(
                atlas
                    .create_chart(&Sphere, &[r * a.cos(), r * a.sin(), z])
                    .unwrap(),
            );
        }
        let (mut u, mut phi) = ([0.0; 2], [0.0; 3]);
        for &i in &ids {
            let c = atlas.chart(i).centre().to_vec();
            assert_eq!(atlas.owning_chart(&c, &mut u, &mut phi), Some(i));
        }
    }
}
