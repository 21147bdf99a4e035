//! Unit tests of [`super`]: limit points, the det F_Y monitor, the branch point a design
//! passes.

use super::*;
use crate::garment::bvp::NewtonOptions;

/// The snap of a design 1 % stiffer than its material (eta_m = 5e4, 1 m strip) is a
/// genuine limit point: the arclength continuation turns back within 1e-3 of where the
/// natural-parameter march stalled (p = 0.584, its step below 1e-7), and Newton from
/// the located state finds no state close by beyond it. The gap there is 2 cm.
#[test]
fn a_snap_is_a_located_limit_point() {
    let strip = Strip::new(1.0, 1.0, 1e-3).unwrap();
    let (eta_m, eta_t) = (5e4, 0.99 * 5e4);
    let path = PhysicsPath::solve(&strip, eta_t, 0.0, defaults::DESIGN_STATES).unwrap();
    let ex = execute(&path, path.junctions(), 0.5, &strip, eta_m, 0.0).unwrap();
    let p_lp = ex.limit_point.expect("the strip snaps");
    assert!(ex.snapped && ex.gap > 0.01, "{ex:?}");
    assert!((0.55..0.614).contains(&p_lp), "limit point at {p_lp}");
    let nodes = ex.limit_nodes.clone().unwrap();
    let at = exec_family(&path, eta_m, 1e-3, 0.0);
    let dist = |a: &[[f64; 7]], b: &[[f64; 7]]| {
        a.iter()
            .zip(b)
            .flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| (u - v).abs()))
            .fold(0.0f64, f64::max)
    };
    let opts = NewtonOptions::default();
    // The natural-parameter march stalled just before it ...
    let stall = ex.stalled_at.expect("the march stalled");
    assert!(
        stall <= p_lp && p_lp - stall < 1e-3,
        "stalled at {stall}, limit point at {p_lp}"
    );
    // det F_Y has opposite signs on the two sides of the limit point: the monitor of
    // the march sees a fold it would have jumped.
    let branch = Branch {
        build: &at,
        c_scale: path_travel(&path),
        tol: 1e-10,
    };
    let problem = at(p_lp);
    let grip = crate::garment::continuation::end_state(&problem, &nodes);
    let lp = Step {
        c: p_lp,
        problem,
        nodes: nodes.clone(),
        grip,
        iterations: 0,
        jacobians: 0,
    };
    let pt = branch.point(lp, None).unwrap();
    let ds = 0.1 * defaults::SPACING_PER_L * 0.5;
    let (a, b) = (
        branch.step(&pt, ds).unwrap(),
        branch.step(&pt, -ds).unwrap(),
    );
    assert!(
        a.step.c < p_lp && b.step.c < p_lp,
        "both sides lie before the fold"
    );
    assert_ne!(a.det_sign, b.det_sign);
    assert_eq!(det_sign(&a.step), Some(a.det_sign));
    // ... and Newton from the limit-point state finds no state close by beyond it.
    for dp in [1e-4, 3e-4, 1e-3, 3e-3] {
        if let Ok(after) = at(p_lp + dp).solve(nodes.clone(), &opts) {
            let far = dist(&after.nodes, &nodes);
            assert!(far > 0.1, "a state {far} from the limit point at p + {dp}");
        }
    }
}

/// A design's own equilibria pass a branch point of its execution: along the design's
/// states of the bend phase (phase 2), the pose-controlled problem of the execution,
/// solved at each design pose from the design's shape, changes the sign of det F_Y
/// exactly once. Since p grows along the design, that is no fold of the design's own
/// family but a crossing with another: a material a little more pliable than the
/// design unfolds it into a limit point (an early snap, far beyond the target), a
/// little stiffer the other way (the fold goes on and lands near the prediction).
#[test]
fn a_design_passes_a_branch_point_and_d_jumps_at_the_diagonal() {
    let strip = Strip::new(1.0, 1.0, 1e-3).unwrap();
    let (h, big_l) = (1e-3, 0.5);
    for eta in [1e4, 5e4, 2e5] {
        let path = PhysicsPath::solve(&strip, eta, 0.0, defaults::DESIGN_STATES).unwrap();
        let mut signs = Vec::new();
        for st in &path.phases().phases[1] {
            let sh = st.strings().pop().unwrap();
            let l = sh.length();
            let g = st.gripper;
            let prob = exec_problem(
                eta,
                h,
                -big_l,
                defaults::LEN_MAX_PER_L * big_l,
                (g[X], g[Z], g[THETA] - PI),
            );
            let n = prob.n_segments();
            let guess = (0..n)
                .map(|j| {
                    let q = crate::garment::bvp::interp_shape(&sh, l * j as f64 / n as f64);
                    [q[0], q[1], q[2], q[3], q[4], q[5], l]
                })
                .collect();
            let s = solve_at("test", "state", 0.0, prob, guess).unwrap();
            // The execution's state is the design's (the same strip, another mesh).
            assert!((s.nodes[0][P] - l).abs() < 1e-4, "eta {eta}");
            signs.push(det_sign(&s).unwrap());
        }
        let changes = signs.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(changes, 1, "eta {eta}: det signs along phase 2 {signs:?}");
    }
    // The jump at the diagonal (eta_m = 5e4): designs 0.1 % stiffer and more pliable.
    let pred = |eta_t: f64| {
        let path = PhysicsPath::solve(&strip, eta_t, 0.0, defaults::DESIGN_STATES).unwrap();
        let ex = execute(&path, path.junctions(), 0.5, &strip, 5e4, 0.0).unwrap();
        (ex, predicted_landing(&path) - 0.5)
    };
    let (stiff, _) = pred(0.999 * 5e4);
    assert!(
        stiff.snapped && stiff.landing.is_some() && stiff.d > 0.04,
        "{stiff:?}"
    );
    let (pliable, own) = pred(1.001 * 5e4);
    assert!((pliable.d - own).abs() < 1e-3, "{} vs {own}", pliable.d);
    assert!(stiff.limit_point.unwrap() < pliable.limit_point.unwrap_or(1.0));
}
