//! Where a strip comes to rest after it snaps through (issue 15).
//!
//! At a limit point of the executed family ([`mod@super::displacement`]) the equilibrium
//! without contact that the gripper has been carrying stops existing: the strip falls, the
//! gripper standing still at the limit point's pose, until it lies on the lower layer.
//! Where it comes to rest is a contact equilibrium: two strings as in phase 3 of a design
//! ([`super::phases`]), string 1 from the table touchdown over the loop to a point
//! contact with the lower layer, string 2 from the contact to the gripper, the contact
//! force a jump in the shear.
//!
//! **How it is found.** The limit-point state is split at its lowest forward-heading
//! point (a "contact" at that height with no force), and that point is lowered onto the
//! lower layer by a homotopy in its height (`z_c` from the lowest point to 3h/2, the
//! force free): the state the strip falls into at the point that falls first. A second,
//! independent route reaches the same state in the tests: the unstable branch past the
//! limit point followed by arclength continuation until its gap closes, then the contact
//! family from there forward in p to the limit point (they agree to 1e-6 m in d).
//!
//! **Contact problem.** Unknowns as in [`super::bvp`]; string 1 carries its length `l1`
//! as `p` and measures x from the touchdown (`x~ = x - x_t`, so the start condition is
//! `x~ = 0`), string 2 carries its own length `l2`. Conditions: at the touchdown
//! theta = pi, M = 0, z = h/2, x~ = 0; at the contact theta = 0, z = z_c; across it M,
//! theta, z and T continuous, the shear free (the contact force `R = V(c+) - V(c-)`,
//! normalised by rho_A b g like the forces), and the link `x(c+) = x~(c-) + x_t` with
//! `x_t = x_e + l1 + l2` (a strip that does not slide on the table); at the gripper
//! theta, x and z of the pose.
//!
//! **Admissible** (checked, else the landing is refused with the reason and d stays an
//! estimate): a pushing contact (`R >= 0`), no forward-heading point of either string
//! below the layer, and M >= 0 at the contact (a negative moment there means the contact
//! spreads into a flat stretch: another contact set, not modelled). The stability of the
//! landed state is not checked.
//!
//! The displacement after a landing follows the one rule of
//! [`mod@super::displacement`]: the rest is laid down without sliding from the contact,
//! `x_land = x_c + l2`.

// Index loops over small fixed-size state arrays read like the equations.
#![allow(clippy::needless_range_loop)]

use super::bvp::{interp_shape, Cond, Coupling, Link, Problem, StringMesh, StringShape, P};
use super::continuation::{solve_at, trace, Family, Step};
use super::displacement::lowest_forward;
use super::elastica::{MOM, SHEAR, THETA, X, Z};
use super::error::GarmentError;
use super::path::FoldPath;
use serde::Serialize;
use std::f64::consts::PI;

/// Tuning defaults of the landing.
pub mod defaults {
    /// States of the lowering homotopy, at least (its steps are at most 1 / (this - 1)).
    pub const LOWERING_STATES: usize = 16;
    /// Tolerance (metres) of the no-penetration check beside the contact.
    pub const PENETRATION: f64 = 1e-6;
    /// Material points compared for the snap's jump.
    pub const JUMP_SAMPLES: usize = 400;
}

/// Where a snapped strip lands, at the limit point's progress.
#[derive(Debug, Clone, Serialize)]
pub struct Landing {
    /// Progress p at which the strip lands (the limit point).
    pub p: f64,
    /// x of the contact with the lower layer, metres.
    pub x_contact: f64,
    /// Arc length from the touchdown to the contact, metres.
    pub s_contact: f64,
    /// Free length (touchdown to gripper), metres.
    pub free_length: f64,
    /// Where the strip leaves the table, metres.
    pub touchdown: f64,
    /// Contact force, normalised by rho_A b g (metres of the strip's own weight).
    pub reaction: f64,
    /// Bending moment at the contact, normalised like the forces.
    pub contact_moment: f64,
    /// Largest distance a material point moves in the snap, metres.
    pub jump: f64,
    /// How far the touchdown moves in the snap, metres.
    pub touchdown_jump: f64,
    /// States of the lowering homotopy.
    pub states: usize,
    /// The landed strings (touchdown to contact, contact to gripper), x in the fold plane.
    #[serde(skip)]
    pub shapes: Vec<StringShape>,
}

/// The contact problem of material `eta` (thickness `h`, grasped edge on the table at
/// `x_e`) with the gripper at `pose` = (x, z, angle): see the module doc.
pub(crate) fn contact_problem(
    eta: f64,
    h: f64,
    x_e: f64,
    meshes: [StringMesh; 2],
    pose: (f64, f64, f64),
    z_contact: f64,
) -> Problem {
    let mut left = [0.0; 7];
    left[X] = -1.0;
    left[P] = -1.0;
    let mut right = [0.0; 7];
    right[X] = 1.0;
    right[P] = -1.0;
    Problem {
        eta,
        strings: meshes.to_vec(),
        start: vec![
            Cond::fix(THETA, PI),
            Cond::fix(MOM, 0.0),
            Cond::fix(Z, 0.5 * h),
            Cond::fix(X, 0.0),
        ],
        junction: vec![Cond::fix(THETA, 0.0), Cond::fix(Z, z_contact)],
        jump: [0.0; 7],
        coupling: Coupling {
            free: vec![SHEAR, X, P],
            links: vec![Link {
                left,
                right,
                value: x_e,
            }],
        },
        end: vec![
            Cond::fix(THETA, pose.2 + PI),
            Cond::fix(X, pose.0),
            Cond::fix(Z, pose.1),
        ],
    }
}

/// The two strings of a solved contact state in real x (string 1 shifted by x_t).
fn contact_shapes(prob: &Problem, nodes: &[[f64; 7]]) -> (Vec<StringShape>, ContactState) {
    let mut shapes = prob.shapes(nodes);
    let n1 = prob.strings[0].segments;
    let (l1, l2) = (nodes[0][P], nodes[n1][P]);
    // The link: x(c+) = x~(c-) + x_t.
    let x_t = nodes[n1][X] - shapes[0].end()[X];
    for q in &mut shapes[0].q {
        q[X] += x_t;
    }
    let end1 = shapes[0].end();
    let st = ContactState {
        l1,
        l2,
        x_t,
        x_c: nodes[n1][X],
        reaction: nodes[n1][SHEAR] - end1[SHEAR],
        moment: end1[MOM],
    };
    (shapes, st)
}

struct ContactState {
    l1: f64,
    l2: f64,
    x_t: f64,
    x_c: f64,
    reaction: f64,
    moment: f64,
}

/// Nodes of the contact problem (both strings meshed by `m`) from a single string `sh`
/// split at arc length `s_c`, string 1's x measured from the touchdown `x_t`.
fn split_guess(sh: &StringShape, s_c: f64, x_t: f64, m: StringMesh) -> Vec<[f64; 7]> {
    let l = sh.length();
    let n = m.segments;
    let one = (0..n).map(|k| {
        let q = interp_shape(sh, s_c * k as f64 / n as f64);
        [q[0], q[1], q[2], q[3], q[4] - x_t, q[5], s_c]
    });
    let two = (0..n).map(|k| {
        let q = interp_shape(sh, s_c + (l - s_c) * k as f64 / n as f64);
        [q[0], q[1], q[2], q[3], q[4], q[5], l - s_c]
    });
    one.chain(two).collect()
}

/// Position of the material point `sigma` from the held edge: on the free strings, or
/// flat on the table beyond the touchdown (the strip does not slide there).
fn material_point(shapes: &[StringShape], x_t: f64, h: f64, sigma: f64) -> (f64, f64) {
    let total: f64 = shapes.iter().map(|s| s.length()).sum();
    if sigma >= total {
        // On the table, heading back from the touchdown (theta = pi at the touchdown).
        return (x_t + (sigma - total), 0.5 * h);
    }
    let mut s = total - sigma;
    for sh in shapes {
        if s <= sh.length() {
            let q = interp_shape(sh, s);
            return (q[X], q[Z]);
        }
        s -= sh.length();
    }
    let q = shapes.last().expect("a shape").end();
    (q[X], q[Z])
}

/// The landing of a strip that snapped at the located limit point `lp` of the executed
/// family (the gripper at `path`'s pose there): the lowest forward point of the
/// limit-point state is lowered onto the lower layer by a homotopy in its height (module
/// doc) and the landed contact state checked. `x_e` is the grasped edge on the table.
pub(crate) fn land(
    lp: &Step,
    path: &dyn FoldPath,
    eta: f64,
    h: f64,
    x_e: f64,
    len_max: f64,
) -> Result<Landing, GarmentError> {
    let phase = "snap landing";
    let fail = |why: String| GarmentError::NoLanding { eta_m: eta, why };
    let p_lp = lp.c;

    // 1. The limit-point state split at its lowest forward point: a contact state at the
    // height of that point with no force.
    let sh = lp.problem.shapes(&lp.nodes).remove(0);
    let (z_low, s_c, _) = lowest_forward(&sh);
    let l = sh.length();
    if !(s_c > 0.0 && s_c < l) {
        return Err(fail(format!(
            "the lowest point of the limit-point state at p = {p_lp:.4} is an end of the strip"
        )));
    }
    let x_t0 = lp.nodes[0][X];
    let m = super::phases::string_mesh(eta, len_max, 0.0, 1.0);
    let meshes = [m, m];
    let guess = split_guess(&sh, s_c, x_t0, m);
    let q = path.pose(p_lp);
    let pose = (q.x, q.z, q.angle);
    let build = |lam: f64| {
        let z_c = z_low + lam * (1.5 * h - z_low);
        contact_problem(eta, h, x_e, meshes, pose, z_c)
    };
    let first = solve_at(phase, "contact height homotopy", 0.0, build(0.0), guess)?;

    // 2. Lowered onto the lower layer.
    let fam = Family {
        phase,
        control_name: "contact height homotopy",
        build: &build,
        first_guess: &|_| first.nodes.clone(),
    };
    let states = trace(
        &fam,
        0.0,
        1.0,
        Some(first.clone()),
        1.0 / defaults::LOWERING_STATES as f64,
        f64::INFINITY,
        defaults::LOWERING_STATES,
    )?;
    let landed = states.last().expect("a traced family has states");
    let (shapes, st) = contact_shapes(&landed.problem, &landed.nodes);

    // 3. Admissible?
    if st.reaction < 0.0 {
        return Err(fail(format!(
            "the contact at p = {p_lp:.4} pulls the strip down (force {:.3e} rho_A b g)",
            st.reaction
        )));
    }
    if st.moment < 0.0 {
        return Err(fail(format!(
            "the contact at p = {p_lp:.4} has a negative moment ({:.3e}): it spreads into a \
             flat stretch, which is not modelled",
            st.moment
        )));
    }
    let below = shapes[1]
        .q
        .iter()
        .skip(1)
        .map(|q| q[Z])
        .fold(f64::INFINITY, f64::min)
        .min(
            lowest_forward(&StringShape {
                s: shapes[0].s[..shapes[0].s.len() - 1].to_vec(),
                q: shapes[0].q[..shapes[0].q.len() - 1].to_vec(),
            })
            .0,
        )
        - 1.5 * h;
    if below < -defaults::PENETRATION {
        return Err(fail(format!(
            "the contact state at p = {p_lp:.4} goes {:.2} mm into the lower layer beside \
             the contact",
            -below * 1e3
        )));
    }

    // 3. The jump: every material point of the limit-point state against the landed one.
    let before = lp.problem.shapes(&lp.nodes);
    let reach = before[0].length().max(st.l1 + st.l2) + 0.01;
    let jump = (0..=defaults::JUMP_SAMPLES)
        .map(|i| {
            let sigma = reach * i as f64 / defaults::JUMP_SAMPLES as f64;
            let a = material_point(&before, x_t0, h, sigma);
            let b = material_point(&shapes, st.x_t, h, sigma);
            ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
        })
        .fold(0.0f64, f64::max);
    Ok(Landing {
        p: p_lp,
        x_contact: st.x_c,
        s_contact: st.l1,
        free_length: st.l1 + st.l2,
        touchdown: st.x_t,
        reaction: st.reaction,
        contact_moment: st.moment,
        jump,
        touchdown_jump: st.x_t - x_t0,
        states: states.len(),
        shapes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::garment::branch::{Branch, BranchPoint};
    use crate::garment::continuation::end_state;
    use crate::garment::displacement::{
        defaults as dd, exec_family, execute, path_travel, Execution,
    };
    use crate::garment::elastica::{energy, TENSION};
    use crate::garment::{PhysicsPath, Strip};

    fn gap(s: &Step, h: f64) -> f64 {
        let sh = s.problem.shapes(&s.nodes).remove(0);
        lowest_forward(&sh).0 - 1.5 * h
    }

    /// A second route to the landed state, independent of the lowering homotopy: the
    /// unstable branch past the limit point followed by arclength continuation down to the
    /// lower layer, the contact state there (no force), and the contact family traced
    /// forward in p to the limit point. Returns d and the contact force.
    fn land_by_unstable_branch(
        path: &PhysicsPath,
        strip: &Strip,
        eta_m: f64,
        ex: &Execution,
    ) -> (f64, f64) {
        let h = strip.thickness;
        let big_l = path.length_moving();
        let x_e = -big_l;
        let len_max = dd::LEN_MAX_PER_L * big_l;
        let spacing = dd::SPACING_PER_L * big_l;
        let build = exec_family(path, eta_m, h, 0.0);
        let branch = Branch {
            build: &build,
            c_scale: path_travel(path),
            tol: 1e-10,
        };
        let p_lp = ex.limit_point.unwrap();
        let problem = build(p_lp);
        let nodes = ex.limit_nodes.clone().unwrap();
        let grip = end_state(&problem, &nodes);
        let lp = Step {
            c: p_lp,
            problem,
            nodes,
            grip,
            iterations: 0,
            jacobians: 0,
        };
        let ds = 0.1 * spacing;
        // At the limit point the tangent's p component is ~0: the unstable side is the
        // one whose gap closes.
        let at = branch.point(lp, None).unwrap();
        let a = branch.step(&at, ds).unwrap();
        let b = branch.step(&at, -ds).unwrap();
        // Points keep the orientation of the tangent they were stepped from.
        let (mut pt, ds): (BranchPoint, f64) = if gap(&a.step, h) < gap(&b.step, h) {
            (a, ds)
        } else {
            (b, -ds)
        };
        let touch = loop {
            let next = branch.step(&pt, ds).expect("the unstable branch continues");
            assert!(next.step.c < p_lp, "the branch went beyond the limit point");
            if gap(&next.step, h) <= 0.0 {
                let (mut sa, mut sb) = (0.0, ds);
                let mut best = next;
                for _ in 0..50 {
                    let sm = 0.5 * (sa + sb);
                    let m = branch.step(&pt, sm).unwrap();
                    if gap(&m.step, h) > 0.0 {
                        sa = sm;
                    } else {
                        sb = sm;
                        best = m;
                    }
                }
                break best.step;
            }
            pt = next;
        };
        let sh = touch.problem.shapes(&touch.nodes).remove(0);
        let (_, s_c, _) = lowest_forward(&sh);
        let x_t = touch.nodes[0][X];
        let m = crate::garment::phases::string_mesh(eta_m, len_max, 0.0, 1.0);
        let guess = split_guess(&sh, s_c, x_t, m);
        let build_c = |p: f64| {
            let q = path.pose(p);
            contact_problem(eta_m, h, x_e, [m, m], (q.x, q.z, q.angle), 1.5 * h)
        };
        let first = solve_at("test", "p", touch.c, build_c(touch.c), guess).unwrap();
        let fam = Family {
            phase: "test",
            control_name: "p",
            build: &build_c,
            first_guess: &|_| first.nodes.clone(),
        };
        let states = trace(&fam, touch.c, p_lp, Some(first.clone()), 1e-3, spacing, 3).unwrap();
        let last = states.last().unwrap();
        let (_, st) = contact_shapes(&last.problem, &last.nodes);
        (st.x_c + st.l2 - big_l, st.reaction)
    }

    /// The landing of a snapped strip, on the stiff and the pliable side of the diagonal,
    /// is the state the unstable branch leads to: the lowering homotopy and the route
    /// through the unstable branch and the contact family (two different families of
    /// problems) end on the same contact state, to 1e-6 m in d.
    #[test]
    fn the_landing_is_where_the_unstable_branch_leads() {
        let strip = Strip::new(1.0, 1.0, 1e-3).unwrap();
        for (eta_m, factor) in [(5e4, 0.99), (2e5, 1.1)] {
            let path = PhysicsPath::solve(&strip, factor * eta_m, 0.0, dd::DESIGN_STATES).unwrap();
            let ex = execute(&path, path.junctions(), 0.5, &strip, eta_m, 0.0).unwrap();
            let landing = ex.landing.clone().expect("the strip lands");
            assert!(ex.snapped && !ex.d_estimated(), "{ex:?}");
            let (d, force) = land_by_unstable_branch(&path, &strip, eta_m, &ex);
            assert!(
                (d - ex.d).abs() < 1e-6,
                "eta_m {eta_m} x{factor}: d {} by lowering, {d} by the unstable branch",
                ex.d
            );
            assert!((force - landing.reaction).abs() < 1e-6 * force.abs().max(1e-3));
        }
    }

    /// The landed state is an equilibrium with a pushing point contact on the lower layer,
    /// checked on the dense shapes rather than the conditions the solver imposed: E =
    /// eta M^2 / 2 + T - z constant along and across both strings (M, T and z continuous
    /// at a frictionless point contact), the horizontal force T cos + V sin the same on
    /// both sides, the strip above the layer beside the contact, the gripper at the
    /// path's pose, and the touchdown where the no-slip rule puts it (the grasped edge's x
    /// plus the free length).
    #[test]
    fn the_landed_state_is_a_contact_equilibrium() {
        let strip = Strip::new(1.0, 1.0, 1e-3).unwrap();
        let h = strip.thickness;
        let eta_m = 5e4;
        let path = PhysicsPath::solve(&strip, 0.9 * eta_m, 0.0, dd::DESIGN_STATES).unwrap();
        let ex = execute(&path, path.junctions(), 0.5, &strip, eta_m, 0.0).unwrap();
        let l = ex.landing.expect("the strip lands");
        let sh = &l.shapes;
        assert_eq!(sh.len(), 2);
        let e0 = energy(eta_m, &sh[0].q[0]);
        let fx = |q: &[f64; 6]| q[TENSION] * q[THETA].cos() + q[SHEAR] * q[THETA].sin();
        let fx0 = fx(&sh[0].q[0]);
        for s in sh {
            for q in &s.q {
                assert!((energy(eta_m, q) - e0).abs() < 1e-7, "E drifts");
                assert!((fx(q) - fx0).abs() < 1e-7, "horizontal force changes");
            }
        }
        let c = sh[0].end();
        assert!(c[THETA].abs() < 1e-9 && (c[Z] - 1.5 * h).abs() < 1e-9);
        assert!(l.reaction > 0.0 && l.contact_moment > 0.0, "{l:?}");
        let lowest_beside = sh[1].q[1..]
            .iter()
            .chain(&sh[0].q[..sh[0].q.len() - 1])
            .filter(|q| q[X] > l.touchdown)
            .map(|q| q[Z])
            .fold(f64::INFINITY, f64::min);
        assert!(lowest_beside > 1.5 * h - 1e-9, "{lowest_beside}");
        let g = sh[1].end();
        let pose = path.pose(l.p);
        assert!((g[X] - pose.x).abs() < 1e-9 && (g[Z] - pose.z).abs() < 1e-9);
        assert!((g[THETA] - PI - pose.angle).abs() < 1e-9);
        assert!((sh[0].q[0][X] - l.touchdown).abs() < 1e-12);
        let free = sh[0].length() + sh[1].length();
        assert!((l.touchdown - (-0.5 + free)).abs() < 1e-9, "no slip");
        // The strip fell: the touchdown moved on and d is the landed strip's.
        assert!(l.touchdown_jump > 0.0 && l.jump > ex.gap);
        assert!((ex.d - (l.x_contact + sh[1].length() - 0.5)).abs() < 1e-12);
    }
}
