//! Fold paths: derivative twins, end poses, arc-length resampling, and how the physics
//! path compares with the linear and circular paths.

use fold_plan::garment::{
    resample_by_arc_length, CircularPath, FoldPath, LinearPath, PathPose, PhysicsPath, Strip,
};
use std::f64::consts::PI;

/// Fixed-seed pseudo-random numbers in [0, 1) (64-bit LCG, seed 42).
fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn check_derivative(path: &dyn FoldPath, avoid: &[f64]) {
    let mut seed = 42;
    let h = 1e-6;
    let mut checked = 0;
    while checked < 200 {
        let p = lcg(&mut seed);
        if avoid.iter().any(|a| (p - a).abs() < 10.0 * h) || p < 2.0 * h || p > 1.0 - 2.0 * h {
            continue;
        }
        let (a, b) = (path.pose(p + h), path.pose(p - h));
        let d = path.derivative(p);
        let fd = PathPose {
            x: (a.x - b.x) / (2.0 * h),
            z: (a.z - b.z) / (2.0 * h),
            angle: (a.angle - b.angle) / (2.0 * h),
        };
        let scale = 1.0 + d.x.abs().max(d.z.abs()).max(d.angle.abs());
        for (u, v, n) in [
            (fd.x, d.x, "x"),
            (fd.z, d.z, "z"),
            (fd.angle, d.angle, "angle"),
        ] {
            assert!(
                (u - v).abs() < 1e-6 * scale,
                "p {p} {n}: fd {u} analytic {v}"
            );
        }
        checked += 1;
    }
}

#[test]
fn garment_derivatives_match_finite_differences() {
    let l = 0.295;
    check_derivative(&LinearPath::new(0.1, l).unwrap(), &[0.5]);
    check_derivative(&CircularPath::new(0.1, l).unwrap(), &[]);
    let s = Strip::new(0.59, 1.0, 1e-3).unwrap();
    let phys = PhysicsPath::solve(&s, 5.8e4, 0.1, 60).unwrap();
    let knots: Vec<f64> = phys.nodes().iter().map(|n| n.0).collect();
    check_derivative(&phys, &knots);
    // C1 at the knots: left and right limits of the derivative agree.
    for &k in &knots[1..knots.len() - 1] {
        let (a, b) = (phys.derivative(k - 1e-9), phys.derivative(k + 1e-9));
        let scale = 1.0 + a.x.abs() + a.z.abs() + a.angle.abs();
        assert!(
            (a.x - b.x).abs() + (a.z - b.z).abs() + (a.angle - b.angle).abs() < 1e-5 * scale,
            "kink at {k}"
        );
    }
}

#[test]
fn garment_end_poses_and_angle_convention() {
    let (x_f, l) = (0.3, 0.5);
    let s = Strip::new(2.0 * l, 1.0, 1e-3).unwrap();
    let phys = PhysicsPath::solve(&s, 1e4, x_f, 40).unwrap();
    let paths: [(&str, Box<dyn FoldPath>); 3] = [
        ("linear", Box::new(LinearPath::new(x_f, l).unwrap())),
        ("circular", Box::new(CircularPath::new(x_f, l).unwrap())),
        ("physics", Box::new(phys)),
    ];
    for (name, p) in &paths {
        let (a, b) = (p.pose(0.0), p.pose(1.0));
        assert!(
            (a.x - (x_f - l)).abs() < 1e-9 && a.z.abs() < 2e-3,
            "{name} start {a:?}"
        );
        assert!(
            (b.x - (x_f + l)).abs() < 1e-9 && b.z.abs() < 2e-3,
            "{name} end {b:?}"
        );
        assert_eq!(p.length_moving(), l);
        // Outside [0, 1]: finite.
        for q in [-0.5, -1e-3, 1.0 + 1e-3, 2.0] {
            let (u, v) = (p.pose(q), p.derivative(q));
            assert!(
                [u.x, u.z, u.angle, v.x, v.z, v.angle]
                    .iter()
                    .all(|x| x.is_finite()),
                "{name} at {q}"
            );
        }
    }
    // Angle convention: flat towards the fold at p = 0, pointing back at p = 1 (physics,
    // circular), hanging straight down (linear).
    let phys = &paths[2].1;
    assert!(phys.pose(0.0).angle.abs() < 1e-9 && (phys.pose(1.0).angle + PI).abs() < 1e-9);
    let circ = &paths[1].1;
    assert!(circ.pose(0.0).angle.abs() < 1e-12 && (circ.pose(0.5).angle + PI / 2.0).abs() < 1e-12);
    for i in 0..=10 {
        let p = i as f64 / 10.0;
        let q = circ.pose(p);
        assert!((((q.x - x_f).powi(2) + q.z.powi(2)).sqrt() - l).abs() < 1e-12);
        // Held edge along the radius: angle points from the gripper to the hinge.
        assert!(
            ((x_f - q.x) - l * q.angle.cos()).abs() < 1e-12
                && ((-q.z) - l * q.angle.sin()).abs() < 1e-12
        );
        assert_eq!(paths[0].1.pose(p).angle, -PI / 2.0);
    }
    // Physics: the held edge hangs near vertical at the top of the fold.
    let top = (0..=100).map(|i| phys.pose(i as f64 / 100.0)).fold(
        PathPose {
            x: 0.0,
            z: -1.0,
            angle: 0.0,
        },
        |m, q| if q.z > m.z { q } else { m },
    );
    assert!(
        (top.angle + PI / 2.0).abs() < 0.3,
        "angle at the top {}",
        top.angle
    );
}

#[test]
fn garment_resample_by_arc_length_spacing() {
    let s = Strip::new(0.59, 1.0, 1e-3).unwrap();
    let phys = PhysicsPath::solve(&s, 5.8e4, 0.0, 60).unwrap();
    let paths: [Box<dyn FoldPath>; 3] = [
        Box::new(LinearPath::new(0.0, 0.295).unwrap()),
        Box::new(CircularPath::new(0.0, 0.295).unwrap()),
        Box::new(phys),
    ];
    for p in &paths {
        let spacing = 0.004;
        let r = resample_by_arc_length(p.as_ref(), spacing);
        assert_eq!(r.first().unwrap().0, 0.0);
        assert_eq!(r.last().unwrap().0, 1.0);
        let d: Vec<f64> = r
            .windows(2)
            .map(|w| ((w[1].1.x - w[0].1.x).powi(2) + (w[1].1.z - w[0].1.z).powi(2)).sqrt())
            .collect();
        let (lo, hi) = d
            .iter()
            .fold((f64::MAX, 0.0f64), |a, &v| (a.0.min(v), a.1.max(v)));
        assert!(hi <= spacing * 1.001, "max gap {hi} (min {lo})");
        // Chords equal the arc spacing except across a corner (linear apex, physics
        // phase junctions), where the chord cuts it.
        assert!(lo >= 0.6 * hi, "uneven spacing {lo}..{hi}");
        let near_full = d.iter().filter(|&&v| v > 0.99 * hi).count();
        assert!(near_full + 8 >= d.len(), "too many short chords");
        assert!(r.windows(2).all(|w| w[1].0 > w[0].0), "p not increasing");
    }
    assert_eq!(resample_by_arc_length(paths[0].as_ref(), f64::NAN).len(), 2);
}

/// Largest distance from points of `a` to the polyline of `b` (both densely sampled).
fn distance_to(a: &dyn FoldPath, b: &dyn FoldPath) -> f64 {
    let pb: Vec<(f64, f64)> = (0..=2000)
        .map(|i| b.pose(i as f64 / 2000.0))
        .map(|q| (q.x, q.z))
        .collect();
    (0..=200)
        .map(|i| a.pose(i as f64 / 200.0))
        .map(|q| {
            pb.windows(2)
                .map(|w| seg_dist((q.x, q.z), w[0], w[1]))
                .fold(f64::MAX, f64::min)
        })
        .fold(0.0, f64::max)
}

fn seg_dist(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dz) = (b.0 - a.0, b.1 - a.1);
    let t =
        (((p.0 - a.0) * dx + (p.1 - a.1) * dz) / (dx * dx + dz * dz).max(1e-300)).clamp(0.0, 1.0);
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dz).powi(2)).sqrt()
}

/// The physics path approaches the gravity fold as eta rises; stiff material departs
/// from both simple paths. 1 m strip (L = 0.5 m).
#[test]
fn garment_physics_approaches_linear_as_eta_rises() {
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    let lin = LinearPath::new(0.0, 0.5).unwrap();
    let circ = CircularPath::new(0.0, 0.5).unwrap();
    let mut prev = f64::MAX;
    let mut report = Vec::new();
    for eta in [1e3, 1e4, 1e5, 1e6, 1e7] {
        let p = PhysicsPath::solve(&s, eta, 0.0, 40).unwrap();
        let d = distance_to(&p, &lin);
        report.push((eta, d, distance_to(&p, &circ)));
        assert!(
            d < prev,
            "distance to linear did not shrink at eta {eta}: {report:?}"
        );
        prev = d;
    }
    eprintln!("(eta, distance to linear, distance to circular): {report:?}");
    assert!(report[4].1 < 0.25 * report[0].1, "{report:?}");
    // Stiff material: far from both (several cm on a 0.5 m moving part).
    assert!(report[0].1 > 0.02 && report[0].2 > 0.02, "{report:?}");
}

#[test]
fn pose_and_derivative_together_equal_them_apart() {
    // The physics path shares one knot search between the two; the values must be the
    // ones pose and derivative give on their own, at knots, between them and outside.
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    let phys = PhysicsPath::solve(&s, 1e4, 0.3, 40).unwrap();
    let mut seed = 7;
    let mut ps: Vec<f64> = (0..300).map(|_| lcg(&mut seed)).collect();
    ps.extend([-0.5, 0.0, 1.0, 1.5]);
    ps.extend(phys.junctions().iter().copied());
    for p in ps {
        let (u, v) = phys.pose_and_derivative(p);
        assert_eq!(u, phys.pose(p), "pose at {p}");
        assert_eq!(v, phys.derivative(p), "derivative at {p}");
    }
}
