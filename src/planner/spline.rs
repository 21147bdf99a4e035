//! Natural cubic splines through points of R^n: C2, piecewise cubic, second derivative
//! zero at both ends (the interpolant of least integrated squared curvature). Two knots
//! give the straight segment.
//!
//! Knows nothing of robots: values are columns.

/// A natural cubic spline y(s) through `(s_k, y_k)`.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    s: Vec<f64>,
    y: Vec<Vec<f64>>,
    /// y''(s_k) per knot.
    m: Vec<Vec<f64>>,
}

impl CubicSpline {
    /// The spline through `y[k]` at `s[k]`; `s` strictly increasing, at least two knots,
    /// every row of `y` the same length. None if the knots are not so.
    pub fn natural(s: Vec<f64>, y: Vec<Vec<f64>>) -> Option<CubicSpline> {
        let n = s.len();
        if n < 2 || y.len() != n || s.windows(2).any(|w| !(w[1] > w[0])) {
            return None;
        }
        let d = y[0].len();
        if y.iter().any(|r| r.len() != d) {
            return None;
        }
        let mut m = vec![vec![0.0; d]; n];
        if n > 2 {
            // Tridiagonal system for the interior second derivatives (Thomas algorithm):
            // h_{k-1} m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_k m_{k+1}
            //   = 6 ((y_{k+1} - y_k) / h_k - (y_k - y_{k-1}) / h_{k-1}).
            let h: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
            let k = n - 2;
            let mut c = vec![0.0; k];
            let mut r = vec![vec![0.0; d]; k];
            for i in 0..k {
                let (a, b, cc) = (h[i], 2.0 * (h[i] + h[i + 1]), h[i + 1]);
                let denom = if i == 0 { b } else { b - a * c[i - 1] };
                c[i] = cc / denom;
                for j in 0..d {
                    let rhs = 6.0
                        * ((y[i + 2][j] - y[i + 1][j]) / h[i + 1] - (y[i + 1][j] - y[i][j]) / h[i]);
                    let prev = if i == 0 { 0.0 } else { a * r[i - 1][j] };
                    r[i][j] = (rhs - prev) / denom;
                }
            }
            for i in (0..k).rev() {
                for j in 0..d {
                    let next = if i + 1 < k { c[i] * m[i + 2][j] } else { 0.0 };
                    m[i + 1][j] = r[i][j] - next;
                }
            }
        }
        Some(CubicSpline { s, y, m })
    }

    /// The knots' parameters.
    pub fn knots(&self) -> &[f64] {
        &self.s
    }

    /// The dimension of the values.
    pub fn dim(&self) -> usize {
        self.y[0].len()
    }

    /// y(s), y'(s) and y''(s) into the three slices (each `dim()` long); s outside the
    /// knots continues the end cubic.
    pub fn eval(&self, s: f64, y: &mut [f64], d1: &mut [f64], d2: &mut [f64]) {
        let n = self.s.len();
        let i = self.s.partition_point(|&v| v <= s).clamp(1, n - 1) - 1;
        let h = self.s[i + 1] - self.s[i];
        let (a, b) = ((self.s[i + 1] - s) / h, (s - self.s[i]) / h);
        let (y0, y1, m0, m1) = (&self.y[i], &self.y[i + 1], &self.m[i], &self.m[i + 1]);
        for j in 0..self.dim() {
            y[j] = a * y0[j]
                + b * y1[j]
                + ((a * a * a - a) * m0[j] + (b * b * b - b) * m1[j]) * h * h / 6.0;
            d1[j] = (y1[j] - y0[j]) / h
                + ((1.0 - 3.0 * a * a) * m0[j] + (3.0 * b * b - 1.0) * m1[j]) * h / 6.0;
            d2[j] = a * m0[j] + b * m1[j];
        }
    }
}

/// A monotone C1 cubic through scalar points (Fritsch and Carlson, SIAM J. Numer. Anal.
/// 17(2), 1980, with the harmonic-mean tangents of Fritsch and Butland): between knots it
/// stays within its knots' values, so monotone data give a monotone curve and a flat run
/// stays flat.
#[derive(Debug, Clone, PartialEq)]
pub struct MonotoneCubic {
    s: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
}

impl MonotoneCubic {
    /// The interpolant of `y[k]` at `s[k]` (`s` strictly increasing, two knots or more).
    pub fn new(s: Vec<f64>, y: Vec<f64>) -> Option<MonotoneCubic> {
        let n = s.len();
        if n < 2 || y.len() != n || s.windows(2).any(|w| !(w[1] > w[0])) {
            return None;
        }
        let h: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut m = vec![0.0; n];
        for k in 1..n - 1 {
            if d[k - 1] * d[k] > 0.0 {
                let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
                m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
            }
        }
        // Ends: the secant, or zero next to a flat or turning interval; with the harmonic
        // mean inside, every tangent is at most three times its secants (Fritsch and
        // Carlson's sufficient condition for monotonicity).
        m[0] = if n > 2 && d[0] * d[1] <= 0.0 {
            0.0
        } else {
            d[0]
        };
        m[n - 1] = if n > 2 && d[n - 2] * d[n - 3] <= 0.0 {
            0.0
        } else {
            d[n - 2]
        };
        Some(MonotoneCubic { s, y, m })
    }

    /// The value at s (the end values outside the knots).
    pub fn eval(&self, s: f64) -> f64 {
        let n = self.s.len();
        if s <= self.s[0] {
            return self.y[0];
        }
        if s >= self.s[n - 1] {
            return self.y[n - 1];
        }
        let i = self.s.partition_point(|&v| v <= s).clamp(1, n - 1) - 1;
        let h = self.s[i + 1] - self.s[i];
        let u = (s - self.s[i]) / h;
        let (u2, u3) = (u * u, u * u * u);
        (2.0 * u3 - 3.0 * u2 + 1.0) * self.y[i]
            + (u3 - 2.0 * u2 + u) * self.m[i] * h
            + (-2.0 * u3 + 3.0 * u2) * self.y[i + 1]
            + (u3 - u2) * self.m[i + 1] * h
    }
}

/// The quintic on [0, h] through position, velocity and acceleration `start` at 0 and
/// `end` at h: (position, velocity, acceleration) at tau * h, tau in [0, 1].
pub fn quintic(start: [f64; 3], end: [f64; 3], h: f64, tau: f64) -> (f64, f64, f64) {
    let (t, t2) = (tau, tau * tau);
    let (t3, t4, t5) = (t2 * t, t2 * t2, t2 * t2 * t);
    let [p0, v0, a0] = start;
    let [p1, v1, a1] = end;
    // Hermite basis: value, first and second derivative in tau, per end condition.
    let basis: [[f64; 3]; 6] = [
        [
            1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5,
            -30.0 * t2 + 60.0 * t3 - 30.0 * t4,
            -60.0 * t + 180.0 * t2 - 120.0 * t3,
        ],
        [
            t - 6.0 * t3 + 8.0 * t4 - 3.0 * t5,
            1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4,
            -36.0 * t + 96.0 * t2 - 60.0 * t3,
        ],
        [
            0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5,
            t - 4.5 * t2 + 6.0 * t3 - 2.5 * t4,
            1.0 - 9.0 * t + 18.0 * t2 - 10.0 * t3,
        ],
        [
            0.5 * t3 - t4 + 0.5 * t5,
            1.5 * t2 - 4.0 * t3 + 2.5 * t4,
            3.0 * t - 12.0 * t2 + 10.0 * t3,
        ],
        [
            -4.0 * t3 + 7.0 * t4 - 3.0 * t5,
            -12.0 * t2 + 28.0 * t3 - 15.0 * t4,
            -24.0 * t + 84.0 * t2 - 60.0 * t3,
        ],
        [
            10.0 * t3 - 15.0 * t4 + 6.0 * t5,
            30.0 * t2 - 60.0 * t3 + 30.0 * t4,
            60.0 * t - 180.0 * t2 + 120.0 * t3,
        ],
    ];
    let coef = [p0, h * v0, h * h * a0, h * h * a1, h * v1, p1];
    let mut out = [0.0; 3];
    for (b, c) in basis.iter().zip(coef) {
        for d in 0..3 {
            out[d] += b[d] * c;
        }
    }
    (out[0], out[1] / h, out[2] / (h * h))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(sp: &CubicSpline, s: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let d = sp.dim();
        let (mut y, mut d1, mut d2) = (vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        sp.eval(s, &mut y, &mut d1, &mut d2);
        (y, d1, d2)
    }

    #[test]
    fn interpolates_and_is_c2_with_natural_ends() {
        let s = vec![0.0, 0.3, 1.0, 1.4, 2.5];
        let y: Vec<Vec<f64>> = s.iter().map(|&v: &f64| vec![v.sin(), v * v]).collect();
        let sp = CubicSpline::natural(s.clone(), y.clone()).unwrap();
        for (k, &sk) in s.iter().enumerate() {
            let (v, _, _) = at(&sp, sk);
            assert!((v[0] - y[k][0]).abs() < 1e-12 && (v[1] - y[k][1]).abs() < 1e-12);
            if k > 0 && k + 1 < s.len() {
                // Continuity of y' and y'' across the knot, from both sides.
                let (_, l1, l2) = at(&sp, sk - 1e-9);
                let (_, r1, r2) = at(&sp, sk + 1e-9);
                for j in 0..2 {
                    assert!((l1[j] - r1[j]).abs() < 1e-6, "y' jumps at knot {k}");
                    assert!((l2[j] - r2[j]).abs() < 1e-6, "y'' jumps at knot {k}");
                }
            }
        }
        let (_, _, e0) = at(&sp, 0.0);
        let (_, _, e1) = at(&sp, 2.5);
        assert!(e0.iter().chain(&e1).all(|v| v.abs() < 1e-12));
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let s: Vec<f64> = (0..9).map(|k| k as f64 * 0.25).collect();
        let y: Vec<Vec<f64>> = s.iter().map(|&v| vec![(2.0 * v).cos()]).collect();
        let sp = CubicSpline::natural(s, y).unwrap();
        let h = 1e-5;
        for &x in &[0.1, 0.6, 1.13, 1.9] {
            let (a, d1, d2) = at(&sp, x);
            let (p, p1, _) = at(&sp, x + h);
            let (m, m1, _) = at(&sp, x - h);
            assert!((d1[0] - (p[0] - m[0]) / (2.0 * h)).abs() < 1e-7);
            assert!((d2[0] - (p1[0] - m1[0]) / (2.0 * h)).abs() < 1e-5);
            // And, away from the natural ends (where the spline's y'' = 0 differs from
            // the function's), the interpolant is close to the function it samples.
            if (0.5..1.5).contains(&x) {
                assert!((a[0] - (2.0 * x).cos()).abs() < 2e-3, "{x}: {}", a[0]);
            }
        }
    }

    /// Monotone data with a flat run and uneven steps: the curve never goes back, stays
    /// flat on the run and interpolates; the natural spline through the same data does
    /// go back (why the progress coordinate needs this one).
    #[test]
    fn the_monotone_cubic_keeps_monotone_data_monotone() {
        let s = vec![0.0, 0.1, 0.2, 0.3, 0.35, 1.0, 1.1];
        let y = vec![0.0, 0.0, 0.0, 0.01, 0.3, 0.32, 1.0];
        let mc = MonotoneCubic::new(s.clone(), y.clone()).unwrap();
        let sp = CubicSpline::natural(s.clone(), y.iter().map(|&v| vec![v]).collect()).unwrap();
        let (mut prev, mut prev_sp, mut back) = (f64::NEG_INFINITY, f64::NEG_INFINITY, false);
        for k in 0..=1100 {
            let x = k as f64 * 1e-3;
            let v = mc.eval(x);
            assert!(v >= prev - 1e-15, "goes back at s = {x}");
            if x <= 0.2 {
                assert!(v.abs() < 1e-15, "leaves the flat run at s = {x}: {v}");
            }
            prev = v;
            let (mut a, mut b, mut c) = ([0.0], [0.0], [0.0]);
            sp.eval(x, &mut a, &mut b, &mut c);
            back |= a[0] < prev_sp - 1e-12;
            prev_sp = a[0];
        }
        assert!(
            back,
            "the natural spline stays monotone here; the test shows nothing"
        );
        for (k, &sk) in s.iter().enumerate() {
            assert!((mc.eval(sk) - y[k]).abs() < 1e-14);
        }
        assert!(MonotoneCubic::new(vec![0.0, 0.0], vec![0.0, 1.0]).is_none());
    }

    /// The quintic reproduces a quintic polynomial from its end conditions, with its
    /// derivatives.
    #[test]
    fn the_quintic_reproduces_a_quintic() {
        let c = [0.3, -1.0, 2.0, 0.5, -4.0, 1.5];
        let f = |x: f64| -> [f64; 3] {
            let mut out = [0.0; 3];
            for (k, &ck) in c.iter().enumerate() {
                let k = k as i32;
                out[0] += ck * x.powi(k);
                if k >= 1 {
                    out[1] += ck * k as f64 * x.powi(k - 1);
                }
                if k >= 2 {
                    out[2] += ck * (k * (k - 1)) as f64 * x.powi(k - 2);
                }
            }
            out
        };
        let h = 0.7;
        for &tau in &[0.0, 0.2, 0.5, 0.9, 1.0] {
            let (q, v, a) = quintic(f(0.0), f(h), h, tau);
            let want = f(tau * h);
            assert!((q - want[0]).abs() < 1e-12, "q at {tau}");
            assert!((v - want[1]).abs() < 1e-11, "v at {tau}");
            assert!((a - want[2]).abs() < 1e-10, "a at {tau}");
        }
    }

    #[test]
    fn two_knots_are_a_line_and_bad_knots_are_refused() {
        let sp = CubicSpline::natural(vec![0.0, 2.0], vec![vec![1.0], vec![3.0]]).unwrap();
        let (y, d1, d2) = at(&sp, 0.5);
        assert!((y[0] - 1.5).abs() < 1e-15 && (d1[0] - 1.0).abs() < 1e-15 && d2[0] == 0.0);
        assert!(CubicSpline::natural(vec![0.0, 0.0], vec![vec![1.0], vec![2.0]]).is_none());
        assert!(CubicSpline::natural(vec![0.0], vec![vec![1.0]]).is_none());
        assert!(CubicSpline::natural(vec![0.0, 1.0], vec![vec![1.0], vec![]]).is_none());
    }
}
