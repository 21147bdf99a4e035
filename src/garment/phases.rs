//! The four folding phases of GARMENT-MODEL.md 4.4, solved in the order folded state,
//! phase 1, phase 4, phase 3 (backwards), phase 2, each by continuation.
//!
//! Frames and symbols: fold plane, x from the grasped edge towards the folding line, the
//! strip folded in the middle at x_f, moving length L = length / 2, grasped edge at
//! `x_e = x_f - L`, far end at `x_far = x_f + L`. String 2 always ends at the gripper with
//! M = 0 (the gripper holds the edge without applying a moment, so the pose angle is an
//! output of the equilibrium).
//!
//! | phase | strings | start conditions | junction | end | control |
//! |---|---|---|---|---|---|
//! | 1 lift | 2 | theta=pi, M=0, T=0, z=h/2, x=x_t, l=x_t-x_e | | M=0 | touchdown x_t: x_e -> x_t(folded) |
//! | 2 bend | 2 | theta=pi, M=0, V=V0, z=h/2, x=x_t, l=l_tot | | M=0 | shear V0 at the touchdown |
//! | 3 roll | 1+2 | theta=pi, M=0, z=h/2, x=x_t | theta=0, z=3h/2, V jumps by dV | M=0 | dV: dV_end -> 0 (solved backwards) |
//! | 4 lay down | 2 | theta=0, M=0, T=T_land, z=3h/2, x=x_far-l2, l=l2 | | M=0 | l2: l2_start -> 0 |
//!
//! Decision (documented in docs/garment.md): the tension at the start of string 2 in
//! phase 4 is the folded state's landing tension `T_land = +h/2` (normalised), not 0,
//! so that the end of phase 3 (tension continuous across the contact) and the start of
//! phase 4 are the same state; with h = 0 both readings coincide.

use super::bvp::{Cond, Coupling, Problem, StringMesh, StringShape, P};
use super::continuation::{solve_at, trace, Family, Step};
use super::elastica::{State, MOM, SHEAR, TENSION, THETA, X, Z};
use super::error::GarmentError;
use super::folded::{FoldedMesh, FoldedState};
use super::strip::{check_eta, Strip};
use serde::Serialize;
use std::f64::consts::PI;

/// Mesh tuning defaults of the phase solves.
pub mod defaults {
    /// Growth exponent allowed per shooting segment (segment length x rate).
    pub const SEGMENT_GROWTH: f64 = 2.5;
    /// RK4 steps per shooting segment.
    pub const STEPS: usize = 10;
    /// Minimum number of states per phase, ends included.
    pub const MIN_STATES: usize = 3;
}

/// Mesh for a string of length up to `len_max`: the rate of the linearised equations is
/// about max(eta^(1/3), sqrt(eta T)) with T at most the weight of the free string.
pub(crate) fn string_mesh(eta: f64, len_max: f64, a: f64, b: f64) -> StringMesh {
    let rate = eta.cbrt().max((eta * len_max.max(0.0)).sqrt());
    let segments = ((len_max * rate / defaults::SEGMENT_GROWTH).ceil() as usize).max(2);
    StringMesh {
        a,
        b,
        segments,
        steps: defaults::STEPS,
    }
}

/// Which phase a state belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Phase {
    /// Phase 1, lift.
    Lift,
    /// Phase 2, bend.
    Bend,
    /// Phase 3, roll.
    Roll,
    /// Phase 4, lay down.
    LayDown,
}

impl Phase {
    /// Name used in errors and output.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Lift => "phase 1 (lift)",
            Phase::Bend => "phase 2 (bend)",
            Phase::Roll => "phase 3 (roll)",
            Phase::LayDown => "phase 4 (lay down)",
        }
    }
}

/// One equilibrium state of a phase.
#[derive(Debug, Clone)]
pub struct PhaseState {
    /// Phase.
    pub phase: Phase,
    /// Control value (x_t, V0, dV or l2, see the module table).
    pub control: f64,
    /// State at the gripper end of string 2 `[theta, M, V, T, x, z]`.
    pub gripper: State,
    pub(crate) step: Step,
    /// String 1 of the folded state, for phase 4 shapes.
    pub(crate) folded_string1: Option<StringShape>,
}

impl PhaseState {
    /// Free strings of this state in order along the garment (string 1 first when it
    /// exists; string 2 ends at the gripper).
    ///
    /// Phases 1 and 2 are solved on a string split in two pieces (see
    /// [`FoldPhases::solve`]); the pieces are joined here into the one physical string 2.
    pub fn strings(&self) -> Vec<StringShape> {
        let mut v = Vec::new();
        if let Some(s1) = &self.folded_string1 {
            v.push(s1.clone());
        }
        let mut sh = self.step.problem.shapes(&self.step.nodes);
        if matches!(self.phase, Phase::Lift | Phase::Bend) && sh.len() == 2 {
            let b = sh.pop().expect("two pieces");
            let a = sh.last_mut().expect("two pieces");
            let off = a.length();
            a.s.extend(b.s.iter().skip(1).map(|x| x + off));
            a.q.extend(b.q.iter().skip(1).copied());
        }
        v.extend(sh);
        v
    }
    /// Length of string 2.
    pub fn string2_length(&self) -> f64 {
        let m = self.step.problem.strings.last().expect("has a string");
        m.length(self.step.nodes[0][P])
    }
    /// Shear and tension at the very start of the first free string.
    pub fn start_forces(&self) -> (f64, f64) {
        let y = match &self.folded_string1 {
            Some(s1) => s1.q[0],
            None => {
                let n = self.step.nodes[0];
                [n[0], n[1], n[2], n[3], n[4], n[5]]
            }
        };
        (y[SHEAR], y[TENSION])
    }
    /// For phase 3: (contact x, arc length of string 1 up to the contact).
    pub fn contact(&self) -> Option<(f64, f64)> {
        if self.phase == Phase::Roll {
            let sh = self.step.problem.shapes(&self.step.nodes);
            Some((sh[0].end()[X], sh[0].length()))
        } else {
            None
        }
    }
}

/// All phases of one fold, in time order.
#[derive(Debug, Clone)]
pub struct FoldPhases {
    /// Weight-to-stiffness ratio.
    pub eta: f64,
    /// The strip.
    pub strip: Strip,
    /// Folding line.
    pub x_f: f64,
    /// The folded state (end of phase 4).
    pub folded: FoldedState,
    /// Free length at the end of phase 1 (l_tot = x_t - x_e).
    pub l_total: f64,
    /// Phases 1..4, each in time order; the last state of one equals the first of the next.
    pub phases: [Vec<PhaseState>; 4],
}

fn trivial_state(
    phase: Phase,
    control: f64,
    grip: State,
    problem: Problem,
    nodes: Vec<[f64; 7]>,
) -> PhaseState {
    PhaseState {
        phase,
        control,
        gripper: grip,
        step: Step {
            c: control,
            problem,
            nodes,
            grip,
            iterations: 0,
            jacobians: 0,
        },
        folded_string1: None,
    }
}

/// Guess for a short free string (all strings of `prob`, total length `l`) leaving flat
/// at angle th0 (pi or 0) from (x0, z0) with tension t0: theta constant and
/// M = V0 s + g s^2 / 2 with g = -cos(th0) and M(l) = 0.
fn short_string_guess(
    prob: &Problem,
    th0: f64,
    x0: f64,
    z0: f64,
    t0: f64,
    p: f64,
) -> Vec<[f64; 7]> {
    let g = -th0.cos(); // V' = -cos(theta)
    let l: f64 = prob.strings.iter().map(|m| m.length(p)).sum();
    let v0 = -g * l / 2.0;
    let mut out = Vec::with_capacity(prob.n_segments());
    let mut s0 = 0.0;
    for m in &prob.strings {
        let len = m.length(p);
        for k in 0..m.segments {
            let s = s0 + len * k as f64 / m.segments as f64;
            out.push([
                th0,
                v0 * s + g * s * s / 2.0,
                v0 + g * s,
                t0,
                x0 + th0.cos() * s,
                z0,
                p,
            ]);
        }
        s0 += len;
    }
    out
}

impl FoldPhases {
    /// Solve the fold of `strip` (folded in the middle at `x_f`) for material `eta`, with
    /// consecutive gripper positions about `spacing` metres apart.
    pub fn solve(strip: &Strip, eta: f64, x_f: f64, spacing: f64) -> Result<Self, GarmentError> {
        strip.validate()?;
        check_eta(eta)?;
        super::error::positive("spacing", spacing)?;
        let folded = FoldedState::solve(strip, eta, x_f)?;
        let h = strip.thickness;
        let big_l = strip.moving_length();
        let (x_e, x_far) = (x_f - big_l, x_f + big_l);
        let x_t = folded.x_touchdown;
        let l_tot = x_t - x_e;
        let l2_start = x_far - folded.x_land;
        let t_land = folded.landing_tension();
        let mesh4 = string_mesh(eta, l2_start, 0.0, 1.0);
        // The short-string guess of the first lift / lay-down state is good only for a
        // string shorter than the bending length eta^(-1/3).
        let first_step = (0.5 * spacing).min(0.5 * eta.powf(-1.0 / 3.0));

        // Phase 4 traced from l2 = 0 upwards, then reversed into time order.
        let build4 = |l2: f64| Problem {
            eta,
            strings: vec![mesh4],
            start: vec![
                Cond::fix(THETA, 0.0),
                Cond::fix(MOM, 0.0),
                Cond::fix(TENSION, t_land),
                Cond::fix(Z, 1.5 * h),
                Cond::fix(X, x_far - l2),
                Cond::fix(P, l2),
            ],
            junction: vec![],
            jump: [0.0; 7],
            coupling: Coupling::default(),
            end: vec![Cond::fix(MOM, 0.0)],
        };
        let guess4 =
            |l2: f64| short_string_guess(&build4(l2), 0.0, x_far - l2, 1.5 * h, t_land, l2);
        let fam4 = Family {
            phase: Phase::LayDown.name(),
            control_name: "string 2 length",
            build: &build4,
            first_guess: &guess4,
        };
        let steps4 = trace(
            &fam4,
            0.0,
            l2_start,
            None,
            first_step,
            spacing,
            defaults::MIN_STATES,
        )?;
        let s1_folded = folded.shape.clone();
        let p40 = build4(0.0);
        let n40 = p40.shoot_guess([0.0, 0.0, 0.0, t_land, x_far, 1.5 * h, 0.0]);
        let mut phase4: Vec<PhaseState> = steps4
            .iter()
            .rev()
            .map(|s| wrap(Phase::LayDown, s.clone(), Some(s1_folded.clone())))
            .collect();
        let mut last4 = trivial_state(
            Phase::LayDown,
            0.0,
            [0.0, 0.0, 0.0, t_land, x_far, 1.5 * h],
            p40,
            n40,
        );
        last4.folded_string1 = Some(s1_folded.clone());
        phase4.push(last4);
        let start4 = steps4.last().expect("phase 4 has states").clone();

        // Phase 3, backwards from the start of phase 4: control the shear jump dV.
        let v1_land = folded.shape.end()[SHEAR];
        let dv_end = start4.nodes[0][SHEAR] - v1_land;
        let fmesh: FoldedMesh = folded.mesh;
        let build3 = |dv: f64| {
            let mut jump = [0.0; 7];
            jump[SHEAR] = dv;
            Problem {
                eta,
                strings: vec![
                    StringMesh {
                        a: 0.0,
                        b: 1.0,
                        segments: fmesh.segments,
                        steps: fmesh.steps,
                    },
                    StringMesh {
                        a: l_tot,
                        b: -1.0,
                        ..mesh4
                    },
                ],
                start: vec![
                    Cond::fix(THETA, PI),
                    Cond::fix(MOM, 0.0),
                    Cond::fix(Z, 0.5 * h),
                    Cond::fix(X, x_t),
                ],
                junction: vec![Cond::fix(THETA, 0.0), Cond::fix(Z, 1.5 * h)],
                jump,
                coupling: Coupling::default(),
                end: vec![Cond::fix(MOM, 0.0)],
            }
        };
        let l1_f = folded.l1;
        let mut composite: Vec<[f64; 7]> = folded.nodes.clone();
        composite.extend(start4.nodes.iter().map(|y| {
            let mut y = *y;
            y[P] = l1_f;
            y
        }));
        let first3 = solve_at(
            Phase::Roll.name(),
            "shear jump",
            dv_end,
            build3(dv_end),
            composite,
        )?;
        let guess3 = |_: f64| first3.nodes.clone();
        let fam3 = Family {
            phase: Phase::Roll.name(),
            control_name: "shear jump",
            build: &build3,
            first_guess: &guess3,
        };
        let steps3 = trace(
            &fam3,
            dv_end,
            0.0,
            Some(first3.clone()),
            dv_end.abs() / 8.0,
            spacing,
            defaults::MIN_STATES,
        )?;
        let phase3: Vec<PhaseState> = steps3
            .iter()
            .rev()
            .map(|s| wrap(Phase::Roll, s.clone(), None))
            .collect();
        let v3_start = phase3[0].step.nodes[0][SHEAR];

        // Phases 1 and 2 are discretised exactly like phase 3 at its start: the free string
        // is split at the fraction alpha = l1(contact) / l_tot into a piece meshed like
        // string 1 and a piece meshed like string 2, so that the end of phase 1, the start
        // of phase 2, the end of phase 2 and the start of phase 3 are the same discrete
        // state (they meet to the Newton tolerance, not just to the discretisation error).
        let l1c = phase3[0].step.nodes[0][P];
        let alpha = l1c / l_tot;
        let mesh_a = StringMesh {
            a: 0.0,
            b: alpha,
            segments: fmesh.segments,
            steps: fmesh.steps,
        };
        let mesh_b = StringMesh {
            a: 0.0,
            b: 1.0 - alpha,
            ..mesh4
        };
        // Phase 1: control the touchdown x_c from x_e to x_t.
        let build1 = |c: f64| Problem {
            eta,
            strings: vec![mesh_a, mesh_b],
            start: vec![
                Cond::fix(THETA, PI),
                Cond::fix(MOM, 0.0),
                Cond::fix(TENSION, 0.0),
                Cond::fix(Z, 0.5 * h),
                Cond::fix(X, c),
                Cond::fix(P, c - x_e),
            ],
            junction: vec![],
            jump: [0.0; 7],
            coupling: Coupling::default(),
            end: vec![Cond::fix(MOM, 0.0)],
        };
        let guess1 = |c: f64| short_string_guess(&build1(c), PI, c, 0.5 * h, 0.0, c - x_e);
        let fam1 = Family {
            phase: Phase::Lift.name(),
            control_name: "touchdown x",
            build: &build1,
            first_guess: &guess1,
        };
        let steps1 = trace(
            &fam1,
            x_e,
            x_t,
            None,
            first_step,
            spacing,
            defaults::MIN_STATES,
        )?;
        let p0 = build1(x_e);
        let n0 = p0.shoot_guess([PI, 0.0, 0.0, 0.0, x_e, 0.5 * h, 0.0]);
        let mut phase1 = vec![trivial_state(
            Phase::Lift,
            x_e,
            [PI, 0.0, 0.0, 0.0, x_e, 0.5 * h],
            p0,
            n0,
        )];
        phase1.extend(steps1.into_iter().map(|s| wrap(Phase::Lift, s, None)));

        // Phase 2: the shear at the touchdown from the end of phase 1 to the start of phase 3.
        let end1 = phase1.last().expect("phase 1 has states").step.clone();
        let v1_end = end1.nodes[0][SHEAR];
        let build2 = |v0: f64| Problem {
            eta,
            strings: vec![mesh_a, mesh_b],
            start: vec![
                Cond::fix(THETA, PI),
                Cond::fix(MOM, 0.0),
                Cond::fix(SHEAR, v0),
                Cond::fix(Z, 0.5 * h),
                Cond::fix(X, x_t),
                Cond::fix(P, l_tot),
            ],
            junction: vec![],
            jump: [0.0; 7],
            coupling: Coupling::default(),
            end: vec![Cond::fix(MOM, 0.0)],
        };
        let first2 = solve_at(
            Phase::Bend.name(),
            "touchdown shear",
            v1_end,
            build2(v1_end),
            end1.nodes.clone(),
        )?;
        let guess2 = |_: f64| first2.nodes.clone();
        let fam2 = Family {
            phase: Phase::Bend.name(),
            control_name: "touchdown shear",
            build: &build2,
            first_guess: &guess2,
        };
        let dv2 = (v3_start - v1_end).abs() / 8.0;
        let steps2 = trace(
            &fam2,
            v1_end,
            v3_start,
            Some(first2.clone()),
            dv2,
            spacing,
            defaults::MIN_STATES,
        )?;
        let phase2: Vec<PhaseState> = steps2
            .into_iter()
            .map(|s| wrap(Phase::Bend, s, None))
            .collect();

        Ok(Self {
            eta,
            strip: *strip,
            x_f,
            folded,
            l_total: l_tot,
            phases: [phase1, phase2, phase3, phase4],
        })
    }

    /// The whole garment (flat parts and free strings) of state `index` of phase `phase`
    /// (0-based) as a polyline in the fold plane, from the far end along the lower layer,
    /// round the fold, to the gripper.
    pub fn garment_polyline(&self, phase: usize, index: usize) -> Vec<(f64, f64)> {
        let st = &self.phases[phase][index];
        let h = self.strip.thickness;
        let x_far = self.x_f + self.strip.moving_length();
        let strings = st.strings();
        let mut pts = vec![(x_far, 0.5 * h)];
        for (k, s) in strings.iter().enumerate() {
            if k == 1 && phase == 3 {
                // Upper flat part between string 1's landing and string 2's departure.
                pts.push((s.q[0][4], s.q[0][5]));
            }
            pts.extend(s.q.iter().map(|q| (q[4], q[5])));
        }
        pts
    }

    /// Gripper states in time order, the duplicated junction states dropped.
    pub fn gripper_states(&self) -> Vec<(Phase, State)> {
        let mut out: Vec<(Phase, State)> = Vec::new();
        for (k, ph) in self.phases.iter().enumerate() {
            for (i, s) in ph.iter().enumerate() {
                if k > 0 && i == 0 {
                    continue;
                }
                out.push((s.phase, s.gripper));
            }
        }
        out
    }

    /// Sliding of the phase-3 contact: max over phase 3 of |(x_c - s_c) - (x_c - s_c)_end|,
    /// metres (zero for rolling without sliding).
    pub fn rolling_slip(&self) -> f64 {
        let v: Vec<f64> = self.phases[2]
            .iter()
            .filter_map(|s| s.contact())
            .map(|(x, s)| x - s)
            .collect();
        let end = *v.last().unwrap_or(&0.0);
        v.iter().fold(0.0f64, |m, a| m.max((a - end).abs()))
    }
}

fn wrap(phase: Phase, step: Step, folded_string1: Option<StringShape>) -> PhaseState {
    PhaseState {
        phase,
        control: step.c,
        gripper: step.grip,
        step,
        folded_string1,
    }
}
