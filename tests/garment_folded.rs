//! Folded state, h_m(eta) and the free fold test (GARMENT-MODEL.md 4.3).

use fold_plan::garment::elastica::{energy, rhs, MOM, TENSION, THETA, X, Z};
use fold_plan::garment::folded::FoldedMesh;
use fold_plan::garment::{estimate_eta, hm, FoldedState, GarmentError, Strip};

fn long_thin() -> Strip {
    Strip::new(100.0, 1.0, 0.0).unwrap()
}

/// Zero thickness, long strip: the equations are scale free, h_m = c eta^(-1/3).
/// Least-squares slope of ln h_m against ln eta over [1e3, 1e6] within 0.5 % of -1/3.
#[test]
fn garment_hm_slope_is_minus_one_third() {
    let s = long_thin();
    let etas: Vec<f64> = (0..7).map(|i| 10f64.powf(3.0 + 0.5 * i as f64)).collect();
    let pts: Vec<(f64, f64)> = etas
        .iter()
        .map(|&e| (e.ln(), hm(e, &s).unwrap().ln()))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    assert!((slope + 1.0 / 3.0).abs() < 0.005 / 3.0, "slope {slope}");
}

/// With thickness the law is broken: h_m eta^(1/3) grows with h eta^(1/3).
#[test]
fn garment_hm_thickness_raises_the_loop() {
    let thin = long_thin();
    let thick = Strip::new(100.0, 1.0, 2e-3).unwrap();
    for eta in [1e3, 1e5, 1e7] {
        let (a, b) = (hm(eta, &thin).unwrap(), hm(eta, &thick).unwrap());
        assert!(b > a, "eta {eta}: thick {b} <= thin {a}");
        assert!(
            b - a < 10.0 * 2e-3,
            "eta {eta}: thickness effect {} too large",
            b - a
        );
    }
}

/// estimate_eta inverts hm to 1e-6 relative (h = 1 mm, towel length).
#[test]
fn garment_estimate_eta_inverts_hm() {
    let s = Strip::new(0.59, 1.0, 1e-3).unwrap();
    for eta in [2e3, 5.8e4, 3e5, 2e6] {
        let h = hm(eta, &s).unwrap();
        let back = estimate_eta(h, &s).unwrap();
        assert!(((back - eta) / eta).abs() < 1e-6, "eta {eta}: got {back}");
    }
}

/// Mesh refinement: RK4 on a fixed shooting mesh converges at order 4 (the error ratio
/// of successive halvings of the step is about 16), an independent check of the solver.
#[test]
fn garment_folded_mesh_refinement_order_four() {
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    let eta = 5.8e4;
    let h = |steps: usize| {
        FoldedState::solve_with_mesh(&s, eta, 0.0, FoldedMesh { segments: 8, steps })
            .unwrap()
            .l1
    };
    let (a, b, c) = (h(3), h(6), h(12));
    let ratio = (a - b) / (b - c);
    let order = ratio.abs().log2();
    assert!(
        (3.5..4.6).contains(&order),
        "observed order {order} (ratio {ratio})"
    );
    // The default mesh is converged far below the 1e-6 inversion requirement.
    let fine = h(96);
    assert!(
        ((h(24) - fine) / fine).abs() < 1e-7,
        "default mesh error {}",
        (h(24) - fine) / fine
    );
}

/// The returned shape satisfies the ODEs (central differences of the samples), conserves
/// E, meets its boundary conditions, and has the end tensions that horizontal force
/// balance predicts independently of the solver: T(0) = -h/2, T(l1) = +h/2.
#[test]
fn garment_folded_shape_checks() {
    for (eta, h) in [(1e3, 1e-3), (5.8e4, 1e-3), (1e6, 0.0)] {
        let s = Strip::new(1.0, 1.0, h).unwrap();
        let f = FoldedState::solve(&s, eta, 0.2).unwrap();
        let sh = &f.shape;
        let lam = eta.powf(-1.0 / 3.0);
        let e0 = energy(eta, &sh.q[0]);
        for q in &sh.q {
            assert!(
                (energy(eta, q) - e0).abs() < 1e-6 * lam,
                "E drift {}",
                energy(eta, q) - e0
            );
        }
        // Residual of the ODEs by fourth-order central differences of the (uniform)
        // samples, normalised by the scale lam of each component.
        let scale = [1.0 / lam, lam, 1.0, 1.0, 1.0, 1.0];
        let hs = sh.s[1] - sh.s[0];
        for i in 2..sh.q.len() - 2 {
            assert!((sh.s[i + 1] - sh.s[i] - hs).abs() < 1e-12);
            let f = rhs(eta, &sh.q[i]);
            for k in 0..6 {
                let fd = (-sh.q[i + 2][k] + 8.0 * sh.q[i + 1][k] - 8.0 * sh.q[i - 1][k]
                    + sh.q[i - 2][k])
                    / (12.0 * hs);
                assert!(
                    (fd - f[k]).abs() < 2e-5 * (scale[k] + f[k].abs()),
                    "eta {eta} comp {k} at {i}: fd {fd} rhs {}",
                    f[k]
                );
            }
        }
        let (a, b) = (sh.q[0], sh.end());
        assert!(
            (a[THETA] - std::f64::consts::PI).abs() < 1e-9
                && a[MOM].abs() < 1e-9
                && (a[Z] - h / 2.0).abs() < 1e-9
        );
        assert!(b[THETA].abs() < 1e-9 && b[MOM].abs() < 1e-9 && (b[Z] - 1.5 * h).abs() < 1e-9);
        assert!(
            (a[TENSION] + h / 2.0).abs() < 1e-6 * lam,
            "T(0) = {}",
            a[TENSION]
        );
        assert!(
            (b[TENSION] - h / 2.0).abs() < 1e-6 * lam,
            "T(l1) = {}",
            b[TENSION]
        );
        // Conservation of length with the edge above the far end.
        let big_l = 0.5;
        let total = (0.2 + big_l - f.x_touchdown) + f.l1 + (0.2 + big_l - f.x_land);
        assert!((total - 1.0).abs() < 1e-9, "length {total}");
        assert!((a[X] - f.x_touchdown).abs() < 1e-12);
        assert!(f.h_m > sh.q.iter().map(|q| q[Z]).fold(0.0, f64::max) - 1e-9);
    }
}

/// GARMENT-MODEL.md 6: bad input is refused with an error naming the value.
#[test]
fn garment_bad_input_is_refused() {
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    for eta in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = hm(eta, &s).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("eta") && text.contains(&format!("{eta}")),
            "{text}"
        );
    }
    for (l, w, h, name) in [
        (0.0, 1.0, 0.0, "length"),
        (-1.0, 1.0, 0.0, "length"),
        (f64::NAN, 1.0, 0.0, "length"),
        (1.0, 0.0, 0.0, "width"),
        (1.0, f64::INFINITY, 0.0, "width"),
        (1.0, 1.0, -1e-3, "thickness"),
        (1.0, 1.0, 0.2, "thickness"),
    ] {
        let e = Strip::new(l, w, h).unwrap_err();
        match &e {
            GarmentError::InvalidInput { name: n, .. } => assert_eq!(*n, name, "{e}"),
            other => panic!("unexpected {other}"),
        }
    }
    let bad = Strip {
        length: -2.0,
        width: 1.0,
        thickness: 0.0,
    };
    assert!(hm(1e4, &bad).unwrap_err().to_string().contains("-2"));
    for v in [0.0, -0.01, f64::NAN, 1e-4] {
        assert!(estimate_eta(v, &s).is_err(), "h_m {v} accepted");
    }
}

/// Extreme eta: a valid result or a clear error, never NaN.
#[test]
fn garment_extreme_eta_no_nan() {
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    for eta in [1e1, 1e8] {
        match FoldedState::solve(&s, eta, 0.0) {
            Ok(f) => {
                assert!(f.h_m.is_finite() && f.l1.is_finite() && f.x_touchdown.is_finite());
                assert!(f.shape.q.iter().all(|q| q.iter().all(|v| v.is_finite())));
            }
            Err(e) => assert!(e.to_string().contains("eta"), "{e}"),
        }
    }
    // eta = 10 on a 1 m strip: the loop (about 4.7 eta^(-1/3) = 2.2 m long) cannot fit.
    assert!(matches!(
        hm(1e1, &s),
        Err(GarmentError::StripTooShort { .. })
    ));
    assert!(hm(1e8, &s).unwrap().is_finite());
}

/// A solve that does not converge names the phase and the control value: the loop with
/// h = 3 mm at eta = 1e8 (scaled thickness h eta^(1/3) = 1.4) is out of reach.
#[test]
fn garment_non_convergence_names_phase_and_control() {
    let s = Strip::new(1.0, 1.0, 3e-3).unwrap();
    match hm(1e8, &s) {
        Err(e @ GarmentError::NotConverged { .. }) => {
            let t = e.to_string();
            assert!(t.contains("folded state") && t.contains("0.003"), "{t}");
        }
        Ok(h) => assert!(
            h.is_finite() && h > 4.5e-3,
            "a valid loop must rise above both layers: {h}"
        ),
        Err(other) => panic!("unexpected error {other}"),
    }
}
