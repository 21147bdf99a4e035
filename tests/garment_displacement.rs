//! Robustness to a wrong eta (GARMENT-MODEL.md 5.2) and material design (5.3).

use fold_plan::garment::design::{design_for_range, PLIABLE_MARGIN};
use fold_plan::garment::displacement::defaults::DESIGN_STATES;
use fold_plan::garment::displacement::{
    displacement_detail, execute, log_grid, predicted_landing, Design,
};
use fold_plan::garment::{PhysicsPath, Strip};

fn metre_strip() -> Strip {
    Strip::new(1.0, 1.0, 1e-3).unwrap()
}

/// A design's own prediction of where the edge lands is off the target x_f + L by exactly
/// the sliding of its phase-3 contact (to 1e-9), and agrees with an independent
/// hard-contact model of the same equations (issue 15: +7.5, +3.6, +1.7 mm at eta = 1e3,
/// 1e4, 1e5; to 0.5 mm). Executed, the prediction is what the fold gives: on its own
/// material where the design's states stay stable to the touch (1e3: the layers touch),
/// and otherwise as the limit from a material 0.1 % stiffer than designed, since from
/// about 2.5e3 on the design itself passes a branch point of its execution before the
/// touch (`displacement::tests`), where d jumps.
#[test]
fn garment_displacement_near_the_design_material_is_its_own_error() {
    let s = metre_strip();
    for (eta, independent) in [(1e3, 7.5e-3), (1e4, 3.6e-3), (1e5, 1.7e-3), (1e6, f64::NAN)] {
        let path = PhysicsPath::solve(&s, eta, 0.0, DESIGN_STATES).unwrap();
        let target = s.moving_length();
        let own = predicted_landing(&path) - target;
        let slip = path.phases().rolling_slip();
        assert!(
            (own.abs() - slip).abs() < 1e-9,
            "eta {eta}: prediction off target {own}, slip {slip}"
        );
        if independent.is_finite() {
            assert!(
                (own - independent).abs() < 5e-4,
                "eta {eta}: predicted d = {} mm, independent {} mm",
                own * 1e3,
                independent * 1e3
            );
        }
        let eta_m = if eta == 1e3 { eta } else { eta / 1.001 };
        let ex = execute(&path, path.junctions(), target, &s, eta_m, 0.0).unwrap();
        if eta == 1e3 {
            assert!(!ex.snapped, "eta {eta}: {ex:?}");
        }
        assert!(
            (ex.d - own).abs() < 1e-3,
            "eta {eta} on {eta_m}: d = {} mm, the design's own landing {} mm off",
            ex.d * 1e3,
            own * 1e3
        );
        eprintln!(
            "eta {eta}: predicted {:.2} mm, executed on {eta_m:.4e} {:.2} mm (snapped {})",
            own * 1e3,
            ex.d * 1e3,
            ex.snapped
        );
    }
}

/// Designing for the pliable end is the safer error: |d(eta_t > eta_m)| is smaller than
/// the mirrored |d(eta_t < eta_m)| on every pair of a coarse grid (the full 24 x 24 grid
/// is the ignored test below and `fold-plan garment displacement`: 276 of 276 pairs since
/// snapped strips land, issue 15; 202 of 276 with the snap estimate before).
#[test]
fn garment_displacement_asymmetry_coarse() {
    let s = metre_strip();
    let grid = log_grid(1e3, 1e6, 4);
    check_asymmetry(&s, &grid, 1.0);
}

#[test]
#[ignore = "heavy: 12 x 12 grid, about a minute in release"]
fn garment_displacement_asymmetry_fine() {
    check_asymmetry(&metre_strip(), &log_grid(1e3, 1e6, 12), 1.0);
}

/// The published finding (GARMENT-MODEL.md 5.3): the design for the pliable end of a
/// range folds every material of it to about 10 mm on a 1 m strip, four such designs
/// covering [1e3, 1e6]. One of the four here (7.5 mm measured; every material below the
/// design's eta snaps and lands), all four in the ignored test below.
#[test]
fn garment_design_for_the_pliable_end_keeps_the_published_accuracy() {
    check_category(3.162e4, 1.778e5);
}

#[test]
#[ignore = "heavy: four categories, 20 executions"]
fn garment_four_designs_cover_the_common_fabrics() {
    // Measured 2026-12-23: 9.5, 10.7, 7.5 and 4.3 mm.
    for (lo, hi) in [
        (1e3, 5.623e3),
        (5.623e3, 3.162e4),
        (3.162e4, 1.778e5),
        (1.778e5, 1e6),
    ] {
        check_category(lo, hi);
    }
}

fn check_category(lo: f64, hi: f64) {
    let c = design_for_range(lo, hi, &metre_strip()).unwrap();
    eprintln!("[{lo:e}, {hi:e}]: {c:?}");
    assert!(c.estimated.is_empty(), "{c:?}");
    assert!(
        c.worst_displacement < 0.012,
        "[{lo:e}, {hi:e}]: worst |d| {} mm",
        c.worst_displacement * 1e3
    );
}

fn check_asymmetry(s: &Strip, grid: &[f64], fraction: f64) {
    let n = grid.len();
    let mut d = vec![vec![None; n]; n];
    for (i, &et) in grid.iter().enumerate() {
        let path = PhysicsPath::solve(s, et, 0.0, DESIGN_STATES).unwrap();
        for (j, &em) in grid.iter().enumerate() {
            d[i][j] = execute(&path, path.junctions(), s.moving_length(), s, em, 0.0)
                .ok()
                .map(|e| e.d);
            assert!(d[i][j].is_none_or(|v: f64| v.is_finite()));
        }
    }
    let (mut better, mut pairs, mut not) = (0, 0, Vec::new());
    for i in 0..n {
        for j in 0..i {
            // i > j: eta_t = grid[i] > eta_m = grid[j], mirrored (j, i).
            if let (Some(a), Some(b)) = (d[i][j], d[j][i]) {
                pairs += 1;
                if a.abs() < b.abs() {
                    better += 1;
                } else {
                    not.push((grid[i], grid[j], a, b));
                }
            }
        }
    }
    eprintln!("asymmetry: {better} of {pairs} pairs favour eta_t > eta_m; exceptions {not:?}");
    assert!(
        pairs > 0 && better as f64 >= fraction * pairs as f64,
        "{better} of {pairs}: {not:?}"
    );
}

/// Linear and circular paths run on materials and give finite displacements.
#[test]
fn garment_displacement_simple_paths() {
    let s = metre_strip();
    for design in [Design::Linear, Design::Circular] {
        let e = displacement_detail(design, 1e4, &s).unwrap();
        assert!(e.d.is_finite() && e.x_target == 0.5, "{design:?}: {e:?}");
    }
}

/// The design for a range is its pliable end made PLIABLE_MARGIN more pliable, with the
/// worst |d| over the range.
#[test]
fn garment_design_for_range() {
    let s = metre_strip();
    let c = design_for_range(2e4, 6e4, &s).unwrap();
    assert_eq!(c.eta_t, 6e4 * PLIABLE_MARGIN);
    let d_lo = displacement_detail(Design::Physics(6e4 * PLIABLE_MARGIN), 2e4, &s)
        .unwrap()
        .d
        .abs();
    assert!(c.worst_displacement >= d_lo - 1e-12 && c.worst_displacement.is_finite());
    assert!(design_for_range(5e4, 1e4, &s).is_err());
    assert!(design_for_range(f64::NAN, 1e4, &s)
        .unwrap_err()
        .to_string()
        .contains("eta_lo"));
}
