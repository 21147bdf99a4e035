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
        let lu = std::mem::replace(self, Band::zeros(0, 0, 0)).factor()?;
        for b in rhs.iter_mut() {
            lu.solve(b);
        }
        rhs.iter()
            .all(|b| b.iter().all(|v| v.is_finite()))
            .then_some(lu.sign)
    }

    /// LU factors with row pivoting, kept for later right-hand sides; `None` when a
    /// pivot is zero relative to the largest entry (singular to working precision).
    pub fn factor(mut self) -> Option<BandLu> {
        let n = self.n;
        let scale = self.a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(scale.is_finite()) || scale == 0.0 {
            return None;
        }
        let tiny = 1e-14 * scale;
        let mut sign = 1.0;
        let mut pivots = Vec::with_capacity(n);
        let mut lower = vec![0.0; n * self.kl];
        // The last column of each row that may hold a nonzero: the eliminations skip the
        // zeros beyond it (a row updated from the pivot row reaches as far as either).
        let mut last: Vec<usize> = (0..n)
            .map(|i| {
                let row = &self.a[i * self.w..(i + 1) * self.w];
                // Slot t of row i holds column i + t - kl.
                row.iter()
                    .rposition(|&v| v != 0.0)
                    .map_or(i, |t| (i + t).saturating_sub(self.kl).max(i))
            })
            .collect();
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
            pivots.push(p);
            if p != k {
                // Rows k and p (> k), entries k..=cmax: contiguous in each row. The
                // multipliers of earlier columns stay where they are, as in LAPACK's
                // `gbtrf`: the solve applies the interchanges in order.
                let (ka, pa) = (self.idx(k, k), self.idx(p, k));
                let (top, bottom) = self.a.split_at_mut(pa);
                top[ka..=ka + (cmax - k)].swap_with_slice(&mut bottom[..=cmax - k]);
                last.swap(k, p);
                sign = -sign;
            }
            let piv = self.a[self.idx(k, k)];
            if piv < 0.0 {
                sign = -sign;
            }
            // Row k's entries k+1..=last[k] (within cmax), contiguous in the row-major band.
            let reach = last[k].min(cmax);
            let (k1, len) = (self.idx(k, k) + 1, reach - k);
            for i in k + 1..=rmax {
                let ik = self.idx(i, k);
                let f = self.a[ik] / piv;
                self.a[ik] = 0.0;
                lower[k * self.kl + (i - k - 1)] = f;
                if f == 0.0 {
                    continue;
                }
                // Rows i > k lie after row k: split there to update row i from row k.
                let (top, bottom) = self.a.split_at_mut(ik + 1);
                let pivot_row = &top[k1..k1 + len];
                for (x, &y) in bottom[..len].iter_mut().zip(pivot_row) {
                    *x -= f * y;
                }
                last[i] = last[i].max(reach);
            }
        }
        Some(BandLu {
            m: self,
            lower,
            last,
            pivots,
            sign,
        })
    }
}

/// The LU factors of a [`Band`]: U in the band's upper part, the multipliers of L by
/// column (`kl` per column, contiguous), and the row interchanges in order, applied in
/// turn as in LAPACK's `gbtrs`.
#[derive(Debug, Clone)]
pub struct BandLu {
    m: Band,
    lower: Vec<f64>,
    /// The last column of each row of U that may hold a nonzero.
    last: Vec<usize>,
    pivots: Vec<usize>,
    sign: f64,
}

impl BandLu {
    /// Order of the matrix.
    pub fn n(&self) -> usize {
        self.m.n
    }

    /// Sign of the determinant (+1 or -1).
    pub fn sign(&self) -> f64 {
        self.sign
    }

    /// Solve A x = b in place (b becomes x).
    pub fn solve(&self, b: &mut [f64]) {
        let m = &self.m;
        let n = m.n;
        assert_eq!(b.len(), n, "a right-hand side of the factored order");
        for k in 0..n {
            let p = self.pivots[k];
            if p != k {
                b.swap(k, p);
            }
            let bk = b[k];
            let rows = (k + m.kl).min(n - 1) - k;
            let l = &self.lower[k * m.kl..k * m.kl + rows];
            for (x, &f) in b[k + 1..=k + rows].iter_mut().zip(l) {
                *x -= f * bk;
            }
        }
        for i in (0..n).rev() {
            let cmax = self.last[i].min((i + m.kl + m.ku).min(n - 1));
            let ii = m.idx(i, i);
            // Row i's entries i+1..=cmax, contiguous, against b's; summed in order.
            let row = &m.a[ii + 1..ii + 1 + (cmax - i)];
            let mut s = b[i];
            for (&a, &x) in row.iter().zip(&b[i + 1..=cmax]) {
                s -= a * x;
            }
            b[i] = s / m.a[ii];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every entry of `x` within `tol` of `want`'s, relative to 1 + |want|.
    fn assert_close(x: &[f64], want: &[f64], tol: f64) {
        assert_eq!(x.len(), want.len());
        for (i, (a, b)) in x.iter().zip(want).enumerate() {
            assert!((a - b).abs() < tol * (1.0 + b.abs()), "{i}: {a} vs {b}");
        }
    }

    /// Fixed pseudo-random numbers in [-0.5, 0.5) (an LCG from `seed`).
    fn lcg(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        }
    }

    /// Compare with nalgebra's dense LU on a banded system that needs pivoting.
    #[test]
    fn matches_dense_lu() {
        let n = 30;
        let (kl, ku) = (3, 2);
        let mut band = Band::zeros(n, kl, ku);
        let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
        let mut rnd = lcg(7);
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
        assert_close(&x, xd.as_slice(), 1e-9);
    }

    /// Two right-hand sides and the sign of the determinant against nalgebra's dense LU,
    /// over matrices of both signs.
    #[test]
    fn solves_many_and_signs_the_determinant() {
        let n = 21;
        let (kl, ku) = (2, 3);
        let mut rnd = lcg(11);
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
                assert_close(x, xd.as_slice(), 1e-8);
            }
        }
        // Both signs occurred, so the test can tell them apart.
        assert!(signs.0 > 5 && signs.1 > 5, "{signs:?}");
    }
    /// The factors of a block-bidiagonal matrix shaped like a multiple-shooting
    /// Jacobian (start rows, 7 x 14 continuity blocks [Phi | -I] with random Phi, end
    /// rows; rows end at different columns, so the eliminations' row reaches matter, and
    /// the pivots move rows), kept and used for several right-hand sides one at a time,
    /// against nalgebra's dense LU.
    #[test]
    fn kept_factors_of_a_shooting_jacobian_solve_like_dense_lu() {
        let mut rnd = lcg(23);
        let (nseg, ns) = (9, 4);
        let n = 7 * nseg;
        let mut band = Band::zeros(n, 13, 13);
        let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
        let mut put = |i: usize, j: usize, v: f64| {
            band.set(i, j, v);
            dense[(i, j)] = v;
        };
        for i in 0..ns {
            put(i, i + 2, 1.0);
        }
        let mut row = ns;
        for k in 0..nseg - 1 {
            for i in 0..7 {
                for j in 0..7 {
                    // Small diagonal, large off-diagonal entries: rows are interchanged.
                    let v = if i == j { 0.01 * rnd() } else { 3.0 * rnd() };
                    put(row, 7 * k + j, v);
                }
                put(row, 7 * (k + 1) + i, -1.0);
                row += 1;
            }
        }
        for j in 0..7 - ns {
            put(row, n - 7 + j, rnd());
            put(row, n - 1 - j, rnd());
            row += 1;
        }
        assert_eq!(row, n);
        let lu = band.factor().expect("regular");
        let dlu = dense.lu();
        assert_eq!(lu.sign(), dlu.determinant().signum());
        for _ in 0..3 {
            let b: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let mut x = b.clone();
            lu.solve(&mut x);
            let xd = dlu.solve(&nalgebra::DVector::from_vec(b)).unwrap();
            assert_close(&x, xd.as_slice(), 1e-9);
        }
    }
}
