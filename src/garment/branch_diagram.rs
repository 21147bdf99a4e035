//! The branch diagram of one executed fold (issue 15): the equilibria of material eta_m
//! along the path of a design, as the touchdown position and the gap to the lower layer
//! against path progress p, with the limit point where the strip snaps through.
//!
//! The states of the natural-parameter march ([`super::displacement::execute_observed`])
//! up to its touch or stall; after a stall, the family followed on from the last march
//! state by arclength continuation ([`super::branch`]) past the limit point, where p
//! turns back (the part of the branch a quasi-static fold cannot follow: the strip
//! snaps from the limit point to another equilibrium); last, the state it lands in.

use super::branch::Branch;
use super::bvp::StringShape;
use super::continuation::Step;
use super::displacement::{
    defaults, design_path, exec_family, execute_observed, lowest_forward, path_travel, Design,
    Execution,
};
use super::elastica::{X, Z};
use super::error::GarmentError;
use super::strip::Strip;
use serde::Serialize;

/// Arclength steps past the stall, at most.
pub const BEYOND_STEPS: usize = 300;

/// Arclength step past the stall, as a fraction of the march's gripper spacing.
pub const BEYOND_STEP: f64 = 0.1;

/// One equilibrium of the diagram.
#[derive(Debug, Clone, Serialize)]
pub struct BranchSample {
    /// Path progress.
    pub p: f64,
    /// Where the strip leaves the table, metres.
    pub touchdown: f64,
    /// Gap between the lowest forward-heading point and the lower layer, metres.
    pub gap: f64,
    /// True for states of the arclength continuation past the stall.
    pub beyond: bool,
    /// True for the state the strip lands in after the snap (in contact with the lower
    /// layer, [`super::landing`]; its gap is 0).
    pub landed: bool,
}

/// The diagram of one (design, material) pair.
#[derive(Debug, Clone, Serialize)]
pub struct BranchDiagram {
    /// The execution (d, the touch or the limit point).
    pub execution: Execution,
    /// The equilibria in the order they were found.
    pub samples: Vec<BranchSample>,
    /// The strip at the limit point, (x, z) from the touchdown to the gripper, when it
    /// snapped.
    pub limit_shape: Option<Vec<(f64, f64)>>,
    /// The strip where it lands after the snap, (x, z) likewise.
    pub landed_shape: Option<Vec<(f64, f64)>>,
}

fn polyline(shapes: &[StringShape]) -> Vec<(f64, f64)> {
    shapes
        .iter()
        .flat_map(|s| s.q.iter().map(|q| (q[X], q[Z])))
        .collect()
}

fn sample(s: &Step, h: f64, beyond: bool) -> BranchSample {
    let sh = s.problem.shapes(&s.nodes).remove(0);
    BranchSample {
        p: s.c,
        touchdown: s.nodes[0][X],
        gap: lowest_forward(&sh).0 - 1.5 * h,
        beyond,
        landed: false,
    }
}

/// The branch diagram of folding material `eta_m` with `design` (the strip folded in the
/// middle at x_f = 0, as in [`super::displacement::displacement_detail`]).
pub fn branch_diagram(
    design: Design,
    eta_m: f64,
    strip: &Strip,
) -> Result<BranchDiagram, GarmentError> {
    let (path, breaks) = design_path(design, strip)?;
    let h = strip.thickness;
    let mut samples = Vec::new();
    let mut last: Option<Step> = None;
    let execution = execute_observed(
        path.as_ref(),
        &breaks,
        strip.moving_length(),
        strip,
        eta_m,
        0.0,
        &mut |s| {
            samples.push(sample(s, h, false));
            last = Some(s.clone());
        },
    )?;
    if let (true, Some(from)) = (execution.snapped, last) {
        let big_l = path.length_moving();
        let build = exec_family(path.as_ref(), eta_m, h, 0.0);
        let branch = Branch {
            build: &build,
            c_scale: path_travel(path.as_ref()),
            tol: 1e-10,
        };
        let ds = BEYOND_STEP * defaults::SPACING_PER_L * big_l;
        if let Some(mut pt) = branch.point(from, None) {
            let mut p_max = pt.step.c;
            for _ in 0..BEYOND_STEPS {
                let Some(next) = branch.step(&pt, ds) else {
                    break;
                };
                let at = sample(&next.step, h, true);
                let (p, gap) = (at.p, at.gap);
                samples.push(at);
                p_max = p_max.max(p);
                // Far enough back to show the turn, or down on the lower layer.
                if p < p_max - 0.02 || gap <= defaults::TOUCH_TOL_Z {
                    break;
                }
                pt = next;
            }
        }
    }
    let limit_shape = execution.limit_nodes.as_ref().map(|nodes| {
        let p = execution.limit_point.unwrap_or(execution.p_touch);
        let prob = exec_family(path.as_ref(), eta_m, h, 0.0)(p);
        polyline(&prob.shapes(nodes))
    });
    let landed_shape = execution.landing.as_ref().map(|l| polyline(&l.shapes));
    if let Some(l) = &execution.landing {
        samples.push(BranchSample {
            p: l.p,
            touchdown: l.touchdown,
            gap: 0.0,
            beyond: false,
            landed: true,
        });
    }
    Ok(BranchDiagram {
        execution,
        samples,
        limit_shape,
        landed_shape,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A snapping pair: the march's p grows, the continuation past the stall turns back
    /// at the located limit point; a matching pair: no limit point, the gap falls to the
    /// touch.
    #[test]
    fn the_branch_turns_back_at_the_limit_point() {
        let strip = Strip::new(1.0, 1.0, 1e-3).unwrap();
        let d = branch_diagram(Design::Physics(0.99 * 5e4), 5e4, &strip).unwrap();
        let p_lp = d.execution.limit_point.expect("a limit point");
        let march: Vec<&BranchSample> = d
            .samples
            .iter()
            .filter(|s| !s.beyond && !s.landed)
            .collect();
        let beyond: Vec<&BranchSample> = d.samples.iter().filter(|s| s.beyond).collect();
        assert!(march.windows(2).all(|w| w[1].p > w[0].p));
        assert!(march.last().unwrap().p <= p_lp);
        let p_max = beyond.iter().map(|s| s.p).fold(f64::MIN, f64::max);
        assert!(
            (p_max - p_lp).abs() < 1e-3,
            "turn at {p_max}, limit point {p_lp}"
        );
        assert!(
            beyond.last().unwrap().p < p_lp - 0.005,
            "{:?}",
            beyond.last()
        );
        // The strip snaps before it touches: the gap at the turn is open; it lands at the
        // limit point's p, its touchdown further on than any state of the march.
        assert!(d.execution.gap > 0.01, "{:?}", d.execution);
        let landed = d.samples.last().unwrap();
        assert!(landed.landed && landed.p == p_lp && landed.gap == 0.0);
        let x_march = march.last().unwrap().touchdown;
        assert!(
            landed.touchdown > x_march + 0.01,
            "{landed:?} after {x_march}"
        );

        // A design on its own material below the branch point's range (module doc of
        // displacement): the layers touch.
        let d = branch_diagram(Design::Physics(1e3), 1e3, &strip).unwrap();
        assert!(d.execution.limit_point.is_none() && !d.execution.snapped);
        assert!(d.samples.iter().all(|s| !s.beyond));
        assert!(d.samples.last().unwrap().gap > defaults::TOUCH_TOL_Z);
        assert!(d.execution.gap <= defaults::TOUCH_TOL_Z + 1e-9);
    }
}
