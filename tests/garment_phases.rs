//! The four folding phases (GARMENT-MODEL.md 4.4) and the BVP solver's stop reasons.

use fold_plan::garment::bvp::{Cond, Coupling, NewtonOptions, Problem, StopReason, StringMesh};
use fold_plan::garment::elastica::{energy, rhs, MOM, SHEAR, TENSION, THETA, X, Z};
use fold_plan::garment::{FoldPhases, Strip};
use std::f64::consts::PI;

fn towel() -> Strip {
    Strip::new(0.59, 1.0, 1e-3).unwrap()
}

fn max_diff(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    (0..6).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

/// Adjacent phases meet to 1e-6 (gripper state and the forces where the garment leaves
/// the table), the last state of phase 4 is the folded state, the end of phase 3 is the
/// independently solved folded loop, and consecutive gripper positions are close.
#[test]
fn garment_phases_meet_and_end_folded() {
    for (s, eta) in [(towel(), 5.8e4), (Strip::new(1.0, 1.0, 1e-3).unwrap(), 1e3)] {
        let spacing = 0.015;
        let ph = FoldPhases::solve(&s, eta, 0.0, spacing).unwrap();
        for k in 0..3 {
            let (a, b) = (ph.phases[k].last().unwrap(), &ph.phases[k + 1][0]);
            let d = max_diff(&a.gripper, &b.gripper);
            assert!(
                d < 1e-6,
                "eta {eta}: phases {} and {} differ by {d}",
                k + 1,
                k + 2
            );
            let (fa, fb) = (a.start_forces(), b.start_forces());
            assert!(
                (fa.0 - fb.0).abs() < 1e-6 && (fa.1 - fb.1).abs() < 1e-6,
                "forces {fa:?} {fb:?}"
            );
        }
        // Last state: string 2 empty, edge laid above the far end on the lower layer.
        let last = ph.phases[3].last().unwrap();
        let x_far = s.moving_length();
        assert!(last.string2_length() == 0.0);
        assert!(
            (last.gripper[X] - x_far).abs() < 1e-12
                && (last.gripper[Z] - 1.5 * s.thickness).abs() < 1e-12
        );
        // End of phase 3 (solved as a two-string problem) equals the folded loop.
        let end3 = ph.phases[2].last().unwrap().strings();
        let loop_shape = &ph.folded.shape;
        assert_eq!(end3[0].q.len(), loop_shape.q.len());
        for (a, b) in end3[0].q.iter().zip(&loop_shape.q) {
            assert!(
                max_diff(a, b) < 1e-6,
                "phase 3 end vs folded: {}",
                max_diff(a, b)
            );
        }
        // Continuity of the gripper positions.
        let g = ph.gripper_states();
        let worst = g
            .windows(2)
            .map(|w| ((w[1].1[X] - w[0].1[X]).powi(2) + (w[1].1[Z] - w[0].1[Z]).powi(2)).sqrt())
            .fold(0.0, f64::max);
        assert!(worst < 3.0 * spacing, "eta {eta}: gripper jump {worst}");
        assert!(g.iter().all(|(_, q)| q.iter().all(|v| v.is_finite())));
        eprintln!(
            "eta {eta}: {} states, phase-3 contact slip {:.3} mm",
            g.len(),
            1e3 * ph.rolling_slip()
        );
    }
}

/// E = eta M^2/2 + T - z is constant along every free string of every state, the ODE
/// residual of the returned shapes is small, and the boundary conditions hold.
#[test]
fn garment_phase_shapes_conserve_energy() {
    let eta = 5.8e4;
    let ph = FoldPhases::solve(&towel(), eta, 0.0, 0.02).unwrap();
    let lam = eta.powf(-1.0 / 3.0);
    let mut strings = 0;
    for phase in &ph.phases {
        for st in phase {
            let all = st.strings();
            let n_strings = all.len();
            for (j, sh) in all.into_iter().enumerate() {
                if sh.length() == 0.0 {
                    continue;
                }
                strings += 1;
                let e0 = energy(eta, &sh.q[0]);
                for q in &sh.q {
                    assert!(
                        (energy(eta, q) - e0).abs() < 1e-5 * lam,
                        "{:?}: E drift {}",
                        st.phase,
                        energy(eta, q) - e0
                    );
                }
                let hs = sh.s[1] - sh.s[0];
                for i in 2..sh.q.len() - 2 {
                    if (sh.s[i + 2] - sh.s[i - 2] - 4.0 * hs).abs() > 1e-12 {
                        continue; // stencil across a change of segment length
                    }
                    let f = rhs(eta, &sh.q[i]);
                    for k in [THETA, MOM, SHEAR, TENSION, X, Z] {
                        let fd = (-sh.q[i + 2][k] + 8.0 * sh.q[i + 1][k] - 8.0 * sh.q[i - 1][k]
                            + sh.q[i - 2][k])
                            / (12.0 * hs);
                        let scale = if k == THETA {
                            1.0 / lam
                        } else if k == MOM {
                            lam
                        } else {
                            1.0
                        };
                        assert!(
                            (fd - f[k]).abs() < 1e-3 * (scale + f[k].abs()),
                            "{:?} comp {k}: {fd} vs {}",
                            st.phase,
                            f[k]
                        );
                    }
                }
                if j + 1 == n_strings {
                    assert!(
                        sh.end()[MOM].abs() < 1e-9,
                        "{:?}: M at the gripper {}",
                        st.phase,
                        sh.end()[MOM]
                    );
                }
            }
        }
    }
    assert!(strings > 40);
}

/// The solver reports why it stopped: a NaN guess is NonFinite, repeated conditions are
/// Singular, one iteration from a poor guess is IterationLimit.
#[test]
fn garment_bvp_stop_reasons() {
    let good = table_loop(1.0, 4, 8);
    let opt = NewtonOptions::default();
    let mut nan = good.shoot_guess([PI, 0.0, -3.7, 0.0, 0.0, 0.0, 4.7]);
    nan[2][SHEAR] = f64::NAN;
    assert_eq!(good.solve(nan, &opt).unwrap_err(), StopReason::NonFinite);
    let twice = Problem {
        start: vec![
            Cond::fix(THETA, PI),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.0),
            Cond::fix(Z, 0.0),
        ],
        ..table_loop(1.0, 4, 8)
    };
    let g = twice.shoot_guess([PI, 0.0, -3.7, 0.0, 0.0, 0.0, 4.7]);
    assert_eq!(twice.solve(g, &opt).unwrap_err(), StopReason::Singular);
    let g = good.shoot_guess([PI, 0.0, -3.0, 0.0, 0.0, 0.0, 4.0]);
    let one = NewtonOptions { max_iter: 1, ..opt };
    assert_eq!(
        good.solve(g.clone(), &one).unwrap_err(),
        StopReason::IterationLimit
    );
    let sol = good.solve(g, &opt).unwrap();
    assert!(sol.residual <= opt.tol);
}

/// No NaN ever leaves the module: extreme eta gives a valid fold or a clear error that
/// names what failed.
#[test]
fn garment_phases_extreme_eta() {
    let s = Strip::new(1.0, 1.0, 1e-3).unwrap();
    for eta in [1e1, 1e8] {
        match FoldPhases::solve(&s, eta, 0.0, 0.05) {
            Ok(ph) => assert!(ph
                .gripper_states()
                .iter()
                .all(|(_, q)| q.iter().all(|v| v.is_finite()))),
            Err(e) => {
                let t = e.to_string();
                assert!(t.contains("eta") || t.contains("phase"), "{t}");
            }
        }
    }
}

/// A loop from the table curling back to it (theta from pi to 0, M = 0 and z = 0 at both
/// ends) at a weight-to-stiffness ratio `eta`, on `segments` shooting segments of
/// `steps` RK4 steps.
fn table_loop(eta: f64, segments: usize, steps: usize) -> Problem {
    Problem {
        eta,
        strings: vec![StringMesh {
            a: 0.0,
            b: 1.0,
            segments,
            steps,
        }],
        start: vec![
            Cond::fix(THETA, PI),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.0),
            Cond::fix(X, 0.0),
        ],
        junction: vec![],
        jump: [0.0; 7],
        coupling: Coupling::default(),
        end: vec![
            Cond::fix(THETA, 0.0),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.0),
        ],
    }
}

/// Newton with the Jacobian kept from state to state (a continuation in eta, 1 -> 3 in
/// 20 states): every state meets the tolerance by an independent residual evaluation,
/// agrees with plain Newton's solution from the same guess, and the whole family takes
/// fewer Jacobians than Newton's iterations.
#[test]
fn kept_jacobians_give_newtons_solutions_with_fewer_jacobians() {
    let opt = NewtonOptions::default();
    let mut nodes = table_loop(1.0, 6, 10).shoot_guess([PI, 0.0, -3.7, 0.0, 0.0, 0.0, 4.7]);
    nodes = table_loop(1.0, 6, 10).solve(nodes, &opt).unwrap().nodes;
    let mut factors = None;
    let (mut kept, mut newton) = (0, 0);
    for k in 1..=20 {
        let prob = table_loop(1.0 + 0.1 * k as f64, 6, 10);
        let a = prob
            .solve_reusing(nodes.clone(), &opt, &mut factors)
            .unwrap();
        let b = prob.solve(nodes.clone(), &opt).unwrap();
        assert!(factors.is_some(), "state {k}: the factors are kept");
        assert!(prob.residual_norm(&a.nodes) <= opt.tol, "state {k}");
        let d = a
            .nodes
            .iter()
            .zip(&b.nodes)
            .flat_map(|(p, q)| p.iter().zip(q).map(|(u, v)| (u - v).abs()))
            .fold(0.0, f64::max);
        assert!(d < 1e-8, "state {k}: {d}");
        kept += a.jacobians;
        newton += b.jacobians;
        nodes = a.nodes;
    }
    // 8 against 68 when written.
    assert!(
        2 * kept < newton,
        "{kept} Jacobians kept against Newton's {newton}"
    );
}

/// Factors of a far-away problem or of another size, or a coarse Jacobian that is poor
/// (two RK4 steps per long segment, integrated with one), do not stop the solve: it
/// meets the tolerance at Newton's solution.
#[test]
fn kept_jacobians_recover_from_poor_factors() {
    let opt = NewtonOptions::default();
    // The solved loop at eta = 1 on a mesh like p's.
    let start = |p: &Problem| {
        let one = table_loop(1.0, p.n_segments(), p.strings[0].steps);
        let g = one.shoot_guess([PI, 0.0, -3.7, 0.0, 0.0, 0.0, 4.7]);
        one.solve(g, &opt).unwrap().nodes
    };
    // Factors of eta = 1 for eta = 2; factors of 5 segments for a 6-segment problem.
    let far = table_loop(2.0, 6, 10);
    let mut factors = None;
    let p1 = table_loop(1.0, 6, 10);
    p1.solve_reusing(start(&p1), &opt, &mut factors).unwrap();
    let mut other = None;
    let p5 = table_loop(1.0, 5, 10);
    p5.solve_reusing(start(&p5), &opt, &mut other).unwrap();
    for (name, mut f) in [("far", factors), ("other size", other), ("none", None)] {
        let a = far.solve_reusing(start(&far), &opt, &mut f).unwrap();
        let b = far.solve(start(&far), &opt).unwrap();
        assert!(far.residual_norm(&a.nodes) <= opt.tol, "{name}");
        assert!(a.jacobians >= 1, "{name}");
        let d = (a.nodes[3][SHEAR] - b.nodes[3][SHEAR]).abs();
        assert!(d < 1e-8, "{name}: {d}");
    }
    // Two RK4 steps on each of 3 segments of a loop 4.7 long: the coarse Jacobian (one
    // step of 1.6) is poor, and the solve goes on with exact ones.
    let coarse = table_loop(1.0, 3, 2);
    let g = coarse.shoot_guess([PI, 0.0, -3.7, 0.0, 0.0, 0.0, 4.7]);
    let a = coarse.solve_reusing(g.clone(), &opt, &mut None).unwrap();
    let b = coarse.solve(g, &opt).unwrap();
    assert!(coarse.residual_norm(&a.nodes) <= opt.tol);
    let d = (a.nodes[1][SHEAR] - b.nodes[1][SHEAR]).abs();
    assert!(d < 1e-8, "coarse: {d}");
}
