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
        self.solve_many(&mut [b]).is_some()
    }

    /// Solve A x = b for every right-hand side in `rhs` in place with one factorisation
    /// (A is destroyed). Returns the sign of det A (+1 or -1), or `None` when a pivot is
    /// zero relative to the largest entry (singular to working precision).
    pub fn solve_many(&mut self, rhs: &mut [&mut [f64]]) -> Option<f64> {
        let n = self.n;
        let scale = self.a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(scale.is_finite()) || scale == 0.0 {
            return None;
        }
        let tiny = 1e-14 * scale;
        let mut sign = 1.0;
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
                return None;
            }
            if p != k {
                // Rows k and p (> k), entries k..=cmax: contiguous in each row.
                let (ka, pa) = (self.idx(k, k), self.idx(p, k));
                let (top, bottom) = self.a.split_at_mut(pa);
                top[ka..=ka + (cmax - k)].swap_with_slice(&mut bottom[..=cmax - k]);
                for b in rhs.iter_mut() {
                    b.swap(k, p);
                }
                sign = -sign;
            }
            let piv = self.a[self.idx(k, k)];
            if piv < 0.0 {
                sign = -sign;
            }
            // Row k's entries k+1..=cmax, contiguous in the row-major band.
            let (k1, len) = (self.idx(k, k) + 1, cmax - k);
            for i in k + 1..=rmax {
                let ik = self.idx(i, k);
                let f = self.a[ik] / piv;
                if f == 0.0 {
                    continue;
                }
                self.a[ik] = 0.0;
                // Rows i > k lie after row k: split there to update row i from row k.
                let (top, bottom) = self.a.split_at_mut(ik + 1);
                let pivot_row = &top[k1..k1 + len];
                for (x, &y) in bottom[..len].iter_mut().zip(pivot_row) {
                    *x -= f * y;
                }
                for b in rhs.iter_mut() {
                    b[i] -= f * b[k];
                }
            }
        }
        for b in rhs.iter_mut() {
            for i in (0..n).rev() {
                let cmax = (i + self.kl + self.ku).min(n - 1);
                let ii = self.idx(i, i);
                // Row i's entries i+1..=cmax, contiguous, against b's; summed in order.
                let row = &self.a[ii + 1..ii + 1 + (cmax - i)];
                let mut s = b[i];
                for (&a, &x) in row.iter().zip(&b[i + 1..=cmax]) {
                    s -= a * x;
                }
                b[i] = s / self.a[ii];
            }
        }
        rhs.iter()
            .all(|b| b.iter().all(|v| v.is_finite()))
            .then_some(sign)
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

    /// Two right-hand sides and the sign of the determinant against nalgebra's dense LU,
    /// over matrices of both signs.
    #[test]
    fn solves_many_and_signs_the_determinant() {
        let n = 21;
        let (kl, ku) = (2, 3);
        let mut seed: u64 = 11;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut signs = (0, 0);
        for _ in 0..40 {
            let mut band = Band::zeros(n, kl, ku);
            let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
            for i in 0..n {
                for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                    let v = rnd();
                    band.set(i, j, v);
                    dense[(i, j)] = v;
                }
            }
            let b1: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let b2: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let (mut x1, mut x2) = (b1.clone(), b2.clone());
            let sign = band.solve_many(&mut [&mut x1, &mut x2]).expect("regular");
            let lu = dense.clone().lu();
            let det = lu.determinant();
            assert_eq!(sign, det.signum(), "det {det}");
            if sign > 0.0 {
                signs.0 += 1;
            } else {
                signs.1 += 1;
            }
            for (x, b) in [(&x1, b1), (&x2, b2)] {
                let xd = lu.solve(&nalgebra::DVector::from_vec(b)).unwrap();
                for i in 0..n {
                    assert!((x[i] - xd[i]).abs() < 1e-8 * (1.0 + xd[i].abs()));
                }
            }
        }
        // Both signs occurred, so the test can tell them apart.
        assert!(signs.0 > 5 && signs.1 > 5, "{signs:?}");
    }
}
