//! Small in-place dense kernels used in the inner loops (no allocation).

use nalgebra::DMatrix;

/// Householder QR of A (n x m, column-major in `a`, n >= m), in place.
///
/// On return the Householder vectors v_j are stored in `a[j.., j]`, `beta[j]` is
/// 2 / ||v_j||^2 (0 for an identity reflector), `rdiag[j]` is R_jj and `a[j, c]`
/// for c > j is R_jc; A = H_0 H_1 ... H_{m-1} R. Returns the smallest |R_jj|.
pub(crate) fn householder_qr(
    n: usize,
    m: usize,
    a: &mut [f64],
    beta: &mut [f64],
    rdiag: &mut [f64],
) -> f64 {
    let a = &mut a[..n * m];
    let (beta, rdiag) = (&mut beta[..m], &mut rdiag[..m]);
    let mut min_pivot = f64::INFINITY;
    for j in 0..m {
        // Column j and the columns after it, as slices (no bounds checks in the loops;
        // the sums keep their order, so the factors are bit for bit the same).
        let (head, rest) = a.split_at_mut((j + 1) * n);
        let v = &mut head[j * n + j..];
        let norm = v.iter().map(|x| x * x).fold(0.0, |s, x| s + x).sqrt();
        if norm == 0.0 {
            beta[j] = 0.0;
            rdiag[j] = 0.0;
            min_pivot = 0.0;
            continue;
        }
        let alpha = if v[0] > 0.0 { -norm } else { norm };
        v[0] -= alpha;
        let v2 = v.iter().map(|x| x * x).fold(0.0, |s, x| s + x);
        let b = if v2 > 0.0 { 2.0 / v2 } else { 0.0 };
        beta[j] = b;
        rdiag[j] = alpha;
        min_pivot = min_pivot.min(alpha.abs());
        let v = &*v;
        // The reflection of the columns after j: four at a time, their dot products with
        // v side by side (each summed in its own order, as one at a time), which lets the
        // four sums share the loads of v.
        let mut groups = rest.chunks_exact_mut(4 * n);
        for g in &mut groups {
            let (c01, c23) = g.split_at_mut(2 * n);
            let (c0, c1) = c01.split_at_mut(n);
            let (c2, c3) = c23.split_at_mut(n);
            let cols = [&mut c0[j..], &mut c1[j..], &mut c2[j..], &mut c3[j..]];
            let (mut s0, mut s1, mut s2, mut s3) = (0.0, 0.0, 0.0, 0.0);
            for ((((x, a0), a1), a2), a3) in v
                .iter()
                .zip(cols[0].iter())
                .zip(cols[1].iter())
                .zip(cols[2].iter())
                .zip(cols[3].iter())
            {
                s0 += x * a0;
                s1 += x * a1;
                s2 += x * a2;
                s3 += x * a3;
            }
            for (c, s) in cols.into_iter().zip([s0, s1, s2, s3]) {
                let s = s * b;
                for (y, x) in c.iter_mut().zip(v) {
                    *y -= s * x;
                }
            }
        }
        for col in groups.into_remainder().chunks_exact_mut(n) {
            let c = &mut col[j..];
            let s = v.iter().zip(c.iter()).fold(0.0, |s, (x, y)| s + x * y) * b;
            for (y, x) in c.iter_mut().zip(v) {
                *y -= s * x;
            }
        }
    }
    min_pivot
}

/// Minimum-norm solution of A^T z = b from the factors of [`householder_qr`]:
/// solves R^T w = b, then z = Q [w; 0]. `b` has m entries, `z` has n.
pub(crate) fn min_norm_solve(
    n: usize,
    m: usize,
    a: &[f64],
    beta: &[f64],
    rdiag: &[f64],
    b: &[f64],
    z: &mut [f64],
) {
    let (a, z) = (&a[..n * m], &mut z[..n]);
    for (i, col) in a.chunks_exact(n).enumerate() {
        // R[j][i] is stored at a[i * n + j].
        let s = col[..i]
            .iter()
            .zip(&z[..i])
            .fold(b[i], |s, (r, w)| s - r * w);
        z[i] = s / rdiag[i];
    }
    z[m..].fill(0.0);
    for (j, col) in a.chunks_exact(n).enumerate().rev() {
        if beta[j] == 0.0 {
            continue;
        }
        let (v, zj) = (&col[j..], &mut z[j..]);
        let s = v.iter().zip(zj.iter()).fold(0.0, |s, (x, y)| s + x * y) * beta[j];
        for (y, x) in zj.iter_mut().zip(v) {
            *y -= s * x;
        }
    }
}

/// Column k (m <= k < n) of the Q of [`householder_qr`]'s factors, into `z`: an
/// orthonormal basis of the null space of A^T as k runs over m..n.
pub(crate) fn q_column(n: usize, m: usize, a: &[f64], beta: &[f64], k: usize, z: &mut [f64]) {
    let (a, z) = (&a[..n * m], &mut z[..n]);
    z.fill(0.0);
    z[k] = 1.0;
    for (j, col) in a.chunks_exact(n).enumerate().rev() {
        if beta[j] == 0.0 {
            continue;
        }
        let (v, zj) = (&col[j..], &mut z[j..]);
        let s = v.iter().zip(zj.iter()).fold(0.0, |s, (x, y)| s + x * y) * beta[j];
        for (y, x) in zj.iter_mut().zip(v) {
            *y -= s * x;
        }
    }
}

/// Solves the square system A x = b in place by LU with partial pivoting.
/// `a` is n x n row-major (destroyed), `b` becomes x. Returns false if singular.
pub(crate) fn lu_solve(n: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    for k in 0..n {
        let mut p = k;
        let mut best = a[k * n + k].abs();
        for r in (k + 1)..n {
            let v = a[r * n + k].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
        if !(best > 1e-300) || !best.is_finite() {
            return false;
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            b.swap(k, p);
        }
        let piv = a[k * n + k];
        for r in (k + 1)..n {
            let f = a[r * n + k] / piv;
            if f == 0.0 {
                continue;
            }
            a[r * n + k] = 0.0;
            for c in (k + 1)..n {
                a[r * n + c] -= f * a[k * n + c];
            }
            b[r] -= f * b[k];
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for c in (k + 1)..n {
            s -= a[k * n + c] * b[c];
        }
        b[k] = s / a[k * n + k];
    }
    true
}

/// Above this many rows and columns nalgebra multiplies dynamic matrices with
/// matrixmultiply's kernels; at or below it, column by column (nalgebra's `SMALL_DIM`).
const NALGEBRA_SMALL_DIM: usize = 5;

/// J J^T into `out` (made m x m), J the m x n column-major matrix in `a[..m * n]`: bit for
/// bit what nalgebra's `&j * j.transpose()` gives, without its transposed copy, its result
/// allocation or matrixmultiply's packing. Where nalgebra hands the product to
/// matrixmultiply's FMA kernel (m and n above 5, a CPU with FMA and AVX2), each entry is
/// the same chain of fused multiply-adds over the columns of J in order, four rows of a
/// column of J J^T side by side (for m up to 19); everywhere else nalgebra computes it.
pub fn gram(m: usize, n: usize, a: &[f64], out: &mut DMatrix<f64>) {
    let a = &a[..m * n];
    if out.shape() != (m, m) {
        *out = DMatrix::zeros(m, m);
    }
    #[cfg(target_arch = "x86_64")]
    if m > NALGEBRA_SMALL_DIM
        && n > NALGEBRA_SMALL_DIM
        && std::arch::is_x86_feature_detected!("fma")
        && std::arch::is_x86_feature_detected!("avx2")
    {
        let out = out.as_mut_slice();
        // SAFETY: the CPU has the features the functions are compiled for; `a` holds m x n
        // values and `out` m x m.
        match m / 4 {
            1 => return unsafe { gram_fma::<1>(m, n, a, out) },
            2 => return unsafe { gram_fma::<2>(m, n, a, out) },
            3 => return unsafe { gram_fma::<3>(m, n, a, out) },
            4 => return unsafe { gram_fma::<4>(m, n, a, out) },
            _ => {}
        }
    }
    // J J^T with J^T as a strided view of the same values: nalgebra's product of J and
    // an explicit transpose, without allocating the transpose or the result.
    let j = nalgebra::DMatrixView::from_slice(a, m, n);
    let jt = nalgebra::DMatrixView::from_slice_with_strides(a, n, m, m, 1);
    j.mul_to(&jt, out);
}

/// [`gram`] with FMA for m = 4 B + t rows (t < 4): column c of J J^T as B vectors of four
/// rows and t single rows, each entry fma(J[r, p], J[c, p], s) over p in order from
/// s = +0, the order of matrixmultiply's kernel.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,avx2")]
unsafe fn gram_fma<const B: usize>(m: usize, n: usize, a: &[f64], out: &mut [f64]) {
    use std::arch::x86_64::{_mm256_fmadd_pd, _mm256_loadu_pd, _mm256_set1_pd};
    use std::arch::x86_64::{_mm256_setzero_pd, _mm256_storeu_pd};
    debug_assert!(m / 4 == B && a.len() == m * n && out.len() == m * m);
    let t = m - 4 * B;
    let pa = a.as_ptr();
    for c in 0..m {
        let mut acc = [_mm256_setzero_pd(); B];
        let mut tail = [0.0f64; 3];
        for p in 0..n {
            // SAFETY: p < n and c, 4 B + 3 < m index inside column p of the m x n `a`.
            unsafe {
                let col = pa.add(p * m);
                let b = *col.add(c);
                let bv = _mm256_set1_pd(b);
                for (k, v) in acc.iter_mut().enumerate() {
                    *v = _mm256_fmadd_pd(_mm256_loadu_pd(col.add(4 * k)), bv, *v);
                }
                for (i, s) in tail.iter_mut().enumerate().take(t) {
                    *s = (*col.add(4 * B + i)).mul_add(b, *s);
                }
            }
        }
        let oc = &mut out[c * m..(c + 1) * m];
        for (k, v) in acc.iter().enumerate() {
            // SAFETY: 4 k + 3 < 4 B <= m, inside column c of `out`.
            unsafe { _mm256_storeu_pd(oc.as_mut_ptr().add(4 * k), *v) };
        }
        oc[4 * B..].copy_from_slice(&tail[..t]);
    }
}

/// y = J^T w for the m x n column-major J in `a`, bit for bit nalgebra's
/// `j.transpose() * w` (its sum over the rows of J in order, products rounded apart).
pub fn mul_transpose(m: usize, n: usize, a: &[f64], w: &[f64], y: &mut [f64]) {
    if m == 0 {
        y[..n].fill(0.0);
        return;
    }
    for (yi, col) in y[..n].iter_mut().zip(a[..m * n].chunks_exact(m)) {
        let mut s = col[0] * w[0];
        for (x, wk) in col[1..].iter().zip(&w[1..m]) {
            s += x * wk;
        }
        *yi = s;
    }
}

/// y = J g for the m x n column-major J in `a`, bit for bit nalgebra's `&j * &g` (its
/// sum over the columns of J in order, products rounded apart).
pub fn mul(m: usize, n: usize, a: &[f64], g: &[f64], y: &mut [f64]) {
    let (y, a) = (&mut y[..m], &a[..m * n]);
    if n == 0 {
        y.fill(0.0);
        return;
    }
    for (yi, x) in y.iter_mut().zip(&a[..m]) {
        *yi = x * g[0];
    }
    for (col, gp) in a.chunks_exact(m).zip(&g[..n]).skip(1) {
        for (yi, x) in y.iter_mut().zip(col) {
            *yi += x * gp;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_norm_solution_of_wide_system() {
        // J = [[1, 2, 0, 1], [0, 1, 1, -1]] (2 x 4); A = J^T column-major (4 x 2).
        let j = [[1.0, 2.0, 0.0, 1.0], [0.0, 1.0, 1.0, -1.0]];
        let (n, m) = (4, 2);
        let mut a = vec![0.0; n * m];
        for c in 0..m {
            for r in 0..n {
                a[c * n + r] = j[c][r];
            }
        }
        let mut beta = vec![0.0; m];
        let mut rd = vec![0.0; m];
        assert!(householder_qr(n, m, &mut a, &mut beta, &mut rd) > 1e-6);
        let b = [1.0, 2.0];
        let mut z = vec![0.0; n];
        min_norm_solve(n, m, &a, &beta, &rd, &b, &mut z);
        for c in 0..m {
            let s: f64 = (0..n).map(|r| j[c][r] * z[r]).sum();
            assert!((s - b[c]).abs() < 1e-12);
        }
        // Minimum norm: z lies in the row space of J, i.e. z = J^T y.
        // Check orthogonality to a null vector of J: v = (2, -1, 1, 0)... J v = (0, 0).
        let v = [-2.0, 1.0, -1.0, 0.0];
        let jv: Vec<f64> = (0..m)
            .map(|c| (0..n).map(|r| j[c][r] * v[r]).sum())
            .collect();
        assert!(jv.iter().all(|x: &f64| x.abs() < 1e-12));
        let dot: f64 = (0..n).map(|r| z[r] * v[r]).sum();
        assert!(dot.abs() < 1e-12);
    }

    /// The factors one column at a time, the way `householder_qr` computed them before
    /// it reflected four columns side by side.
    fn column_by_column(n: usize, m: usize, a: &mut [f64], beta: &mut [f64], rdiag: &mut [f64]) {
        for j in 0..m {
            let (head, rest) = a.split_at_mut((j + 1) * n);
            let v = &mut head[j * n + j..];
            let norm = v.iter().map(|x| x * x).fold(0.0, |s, x| s + x).sqrt();
            let alpha = if v[0] > 0.0 { -norm } else { norm };
            v[0] -= alpha;
            let v2 = v.iter().map(|x| x * x).fold(0.0, |s, x| s + x);
            beta[j] = if v2 > 0.0 { 2.0 / v2 } else { 0.0 };
            rdiag[j] = alpha;
            for col in rest.chunks_exact_mut(n) {
                let c = &mut col[j..];
                let s = v.iter().zip(c.iter()).fold(0.0, |s, (x, y)| s + x * y) * beta[j];
                for (y, x) in c.iter_mut().zip(v.iter()) {
                    *y -= s * x;
                }
            }
        }
    }

    #[test]
    fn qr_is_bit_for_bit_the_column_by_column_one_and_reproduces_its_matrix() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        // Every count of trailing columns modulo four, on tall and square shapes.
        for (n, m) in [
            (3, 1),
            (5, 2),
            (7, 3),
            (9, 4),
            (12, 5),
            (19, 6),
            (20, 9),
            (13, 13),
        ] {
            let a0: Vec<f64> = (0..n * m).map(|_| rng.random_range(-1.0..1.0)).collect();
            let (mut a, mut beta, mut rdiag) = (a0.clone(), vec![0.0; m], vec![0.0; m]);
            householder_qr(n, m, &mut a, &mut beta, &mut rdiag);
            let (mut b, mut beta_b, mut rdiag_b) = (a0.clone(), vec![0.0; m], vec![0.0; m]);
            column_by_column(n, m, &mut b, &mut beta_b, &mut rdiag_b);
            assert!(a == b && beta == beta_b && rdiag == rdiag_b, "{n} x {m}");
            // Independently: Q R is the matrix, column by column (R's column c holds
            // R[r][c] above the diagonal at a[c * n + r] and rdiag[c] on it).
            for c in 0..m {
                let mut z = vec![0.0; n];
                for r in 0..c {
                    z[r] = a[c * n + r];
                }
                z[c] = rdiag[c];
                for j in (0..m).rev() {
                    let v = &a[j * n + j..(j + 1) * n];
                    let s = v.iter().zip(&z[j..]).map(|(x, y)| x * y).sum::<f64>() * beta[j];
                    for (y, x) in z[j..].iter_mut().zip(v) {
                        *y -= s * x;
                    }
                }
                for r in 0..n {
                    assert!(
                        (z[r] - a0[c * n + r]).abs() < 1e-12,
                        "{n} x {m}: ({r}, {c})"
                    );
                }
            }
        }
    }

    #[test]
    fn lu_solves_square_system() {
        let mut a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let a0 = a.clone();
        let mut b = vec![3.0, 2.0, 4.0];
        let b0 = b.clone();
        assert!(lu_solve(3, &mut a, &mut b));
        for r in 0..3 {
            let s: f64 = (0..3).map(|c| a0[r * 3 + c] * b[c]).sum();
            assert!((s - b0[r]).abs() < 1e-12);
        }
        let mut s = vec![1.0, 2.0, 2.0, 4.0];
        let mut rhs = vec![1.0, 1.0];
        assert!(!lu_solve(2, &mut s, &mut rhs));
    }

    /// Matrices of mixed magnitudes, so that the rounding of each sum depends on its order.
    fn mixed(rng: &mut rand_chacha::ChaCha8Rng, m: usize, n: usize) -> DMatrix<f64> {
        use rand::RngExt;
        DMatrix::from_fn(m, n, |_, _| {
            rng.random_range(-1.0..1.0) * 10f64.powf(rng.random_range(-3.0..3.0))
        })
    }

    #[test]
    fn products_are_bit_for_bit_nalgebras() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        // Both sides of nalgebra's switch to matrixmultiply (above 5 rows and columns),
        // the fold task's shapes (12 x 13, 12 x 19) among them.
        for (m, n) in [
            (1, 3),
            (3, 5),
            (5, 9),
            (6, 6),
            (7, 5),
            (9, 7),
            (12, 13),
            (12, 19),
            (13, 19),
            (16, 27),
            (19, 21),
            (20, 8),
        ] {
            for _ in 0..50 {
                let j = mixed(&mut rng, m, n);
                let mut out = DMatrix::zeros(0, 0);
                gram(m, n, j.as_slice(), &mut out);
                let want = &j * j.transpose();
                assert_eq!(
                    bits(out.as_slice()),
                    bits(want.as_slice()),
                    "J J^T, {m} x {n}"
                );
                // Into a buffer of the right shape holding anything: the same.
                out.fill(f64::NAN);
                gram(m, n, j.as_slice(), &mut out);
                assert_eq!(
                    bits(out.as_slice()),
                    bits(want.as_slice()),
                    "reused, {m} x {n}"
                );
                // And it is J J^T (against sums in f64 taken independently).
                for r in 0..m {
                    for c in 0..m {
                        let s: f64 = (0..n).map(|p| j[(r, p)] * j[(c, p)]).sum();
                        assert!((out[(r, c)] - s).abs() <= 1e-12 * (1.0 + s.abs()));
                    }
                }
                let w = mixed(&mut rng, m, 1);
                let mut y = vec![f64::NAN; n];
                mul_transpose(m, n, j.as_slice(), w.as_slice(), &mut y);
                assert_eq!(bits(&y), bits((j.transpose() * &w).as_slice()), "J^T w");
                let g = mixed(&mut rng, n, 1);
                let mut z = vec![f64::NAN; m];
                mul(m, n, j.as_slice(), g.as_slice(), &mut z);
                assert_eq!(bits(&z), bits((&j * &g).as_slice()), "J g");
            }
        }
    }
}
