//! Banded LU with partial pivoting (in the manner of LAPACK `gbsv`), for the block
//! bidiagonal Jacobians of multiple shooting.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

/// A square n x n band matrix with `kl` sub- and `ku` super-diagonals, plus room for
/// the `kl` extra super-diagonals that row pivoting fills in.
#[derive(Debug, Clone)]
pub struct Band {
    n: usize,
    kl: usize,
    ku: usize,
    w: usize,
    a: Vec<f64>,
}

impl Band {
    /// Zero band matrix.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        let w = 2 * kl + ku + 1;
        Self {
            n,
            kl,
            ku,
            w,
            a: vec![0.0; n * w],
        }
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(
            j + self.kl >= i && j <= i + self.kl + self.ku,
            "({i},{j}) outside band"
        );
        i * self.w + j + self.kl - i
    }

    /// Set entry (i, j); it must lie within the declared band.
    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.idx(i, j);
        self.a[k] = v;
    }

    /// Solve A x = b in place (b becomes x); A is destroyed. Returns `false` when a
    /// pivot is zero relative to the largest entry (singular to working precision).
    pub fn solve(&mut self, b: &mut [f64]) -> bool {
        let n = self.n;
        let scale = self.a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(scale.is_finite()) || scale == 0.0 {
            return false;
        }
        let tiny = 1e-14 * scale;
        for k in 0..n {
            let rmax = (k + self.kl).min(n - 1);
            let cmax = (k + self.kl + self.ku).min(n - 1);
            let mut p = k;
            let mut best = self.a[self.idx(k, k)].abs();
            for i in k + 1..=rmax {
                let v = self.a[self.idx(i, k)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            if best <= tiny {
                return false;
            }
            if p != k {
                for j in k..=cmax {
                    let (ia, ib) = (self.idx(k, j), self.idx(p, j));
                    self.a.swap(ia, ib);
                }
                b.swap(k, p);
            }
            let piv = self.a[self.idx(k, k)];
            for i in k + 1..=rmax {
                let ik = self.idx(i, k);
                let f = self.a[ik] / piv;
                if f == 0.0 {
                    continue;
                }
                self.a[ik] = 0.0;
                for j in k + 1..=cmax {
                    let (ij, kj) = (self.idx(i, j), self.idx(k, j));
                    self.a[ij] -= f * self.a[kj];
                }
                b[i] -= f * b[k];
            }
        }
        for i in (0..n).rev() {
            let cmax = (i + self.kl + self.ku).min(n - 1);
            let mut s = b[i];
            for j in i + 1..=cmax {
                s -= self.a[self.idx(i, j)] * b[j];
            }
            b[i] = s / self.a[self.idx(i, i)];
        }
        b.iter().all(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Compare with nalgebra's dense LU on a banded system that needs pivoting.
    #[test]
    fn matches_dense_lu() {
        let n = 30;
        let (kl, ku) = (3, 2);
        let mut band = Band::zeros(n, kl, ku);
        let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
        // Fixed pseudo-random entries (LCG, seed 7).
        let mut seed: u64 = 7;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                let v = if i == j { 0.01 * rnd() } else { rnd() };
                band.set(i, j, v);
                dense[(i, j)] = v;
            }
        }
        let b: Vec<f64> = (0..n).map(|_| rnd()).collect();
        let mut x = b.clone();
        assert!(band.solve(&mut x));
        let xd = dense.lu().solve(&nalgebra::DVector::from_vec(b)).unwrap();
        for i in 0..n {
            assert!(
                (x[i] - xd[i]).abs() < 1e-9 * (1.0 + xd[i].abs()),
                "{i}: {} vs {}",
                x[i],
                xd[i]
            );
        }
    }
}
