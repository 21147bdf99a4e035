//! `--svg FILE`: a picture of a planned fold. Three panels: the side view of the fold
//! plane (table, the gripper paths, the held garment drawn as the chord from the folding
//! line to the gripper at a few states); the top view in the robot's base frame (table,
//! garment, torso axis, both arms' joint chains at the start of the grasp, mid-fold and the
//! end of the fold); the joint trajectories over time. Written atomically.

use std::path::Path;

use fold_plan::fold::Plan;
use fold_plan::robot::FkData;
use fold_plan::task::{FoldTask, StepKind};
use plotters::prelude::*;

use super::files::write_output;
use super::CliError;

use super::plot::COLORS;

fn perr<E: std::fmt::Display>(e: E) -> CliError {
    CliError::Io(format!("drawing the picture: {e}"))
}

fn bounds(points: impl Iterator<Item = (f64, f64)>, pad: f64) -> (f64, f64, f64, f64) {
    let (a, b, c, d) = points.fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |a, p| {
        (a.0.min(p.0), a.1.max(p.0), a.2.min(p.1), a.3.max(p.1))
    });
    (a - pad, b + pad, c - pad, d + pad)
}

/// Draws the picture of `plan` into `file`.
pub fn draw(task: &FoldTask, plan: &Plan, file: &Path) -> Result<(), CliError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1400, 1350)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let (top, bottom) = root.split_vertically(600);
        let (left, right) = top.split_horizontally(700);
        side_view(task, plan, &left)?;
        top_view(task, plan, &right)?;
        let (middle, lowest) = bottom.split_vertically(400);
        joints(task, plan, &middle)?;
        let (vel, acc) = lowest.split_horizontally(700);
        let robot = task.robot();
        let v_max = robot.velocity_limits();
        let a_max: Vec<f64> = robot
            .acceleration_limits()
            .iter()
            .map(|a| a.unwrap_or(f64::NAN))
            .collect();
        against_limits(task, plan, &vel, "velocity", |s| &s.v, &v_max)?;
        against_limits(task, plan, &acc, "acceleration", |s| &s.a, &a_max)?;
        root.present().map_err(perr)?;
    }
    write_output("--svg", file, svg.as_bytes())
}

fn fk_all(task: &FoldTask, plan: &Plan) -> Vec<FkData> {
    let robot = task.robot();
    let nr = robot.dof();
    plan.states
        .iter()
        .map(|s| {
            let mut fk = FkData::new(robot);
            let _ = robot.forward_kinematics(&s.x[..nr], &mut fk);
            fk
        })
        .collect()
}

pub(super) fn side_view<DB: DrawingBackend>(
    task: &FoldTask,
    plan: &Plan,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let fks = fk_all(task, plan);
    let fold_from_world = task.geometry().pose_world_fold.inverse();
    let frames = task.gripper_frames();
    // From the start of the grasp on (the approach is a free-space motion from home).
    let from = plan
        .step_states(StepKind::Grasp)
        .next()
        .map(|(i, _)| i)
        .unwrap_or(0);
    let tcp: Vec<Vec<(f64, f64)>> = frames
        .iter()
        .map(|(_, f)| {
            fks.iter()
                .skip(from)
                .map(|fk| {
                    let p =
                        fold_from_world * nalgebra::Point3::from(fk.pose(*f).translation.vector);
                    (p.x, p.z)
                })
                .collect()
        })
        .collect();
    let g = &task.spec().garment;
    let l = task.spec().moving_length();
    let (x0, x1, _, z1) = bounds(
        tcp.iter()
            .flatten()
            .copied()
            .chain([(-l - 0.1, 0.0), (l + 0.1, 0.0)]),
        0.05,
    );
    let mut chart = ChartBuilder::on(area)
        .caption("side view of the fold plane (m): gripper paths from the grasp on, held garment as chords", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d(x0..x1, -0.08..z1.max(0.1))
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("x along the folding direction, from the folding line")
        .y_desc("z above the table")
        .draw()
        .map_err(perr)?;
    // Table top and the garment's fixed half.
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(x0, -0.08), (x1, 0.0)],
            RGBColor(222, 206, 180).filled(),
        )))
        .map_err(perr)?;
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, 0.0), (g.length - l, 0.0)],
            RGBColor(60, 60, 160).stroke_width(4),
        ))
        .map_err(perr)?
        .label("garment, fixed part")
        .legend(|(x, y)| {
            PathElement::new(
                vec![(x, y), (x + 20, y)],
                RGBColor(60, 60, 160).stroke_width(4),
            )
        });
    // The held part as the chord folding line -> gripper at a few fold states.
    let fold_idx: Vec<usize> = plan.step_states(StepKind::Fold).map(|(i, _)| i).collect();
    for (k, &i) in fold_idx
        .iter()
        .enumerate()
        .step_by((fold_idx.len() / 6).max(1))
    {
        let (x, z) = tcp[0][i - from];
        let shade = 120 + (100 * k / fold_idx.len().max(1)) as u8;
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, 0.0), (x, z)],
                RGBColor(shade, shade, 230).stroke_width(2),
            ))
            .map_err(perr)?;
    }
    for (k, (name, _)) in frames.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        chart
            .draw_series(LineSeries::new(tcp[k].clone(), c.stroke_width(2)))
            .map_err(perr)?
            .label(format!("{name} tool centre point"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .draw_series(std::iter::once(Circle::new((0.0, 0.0), 4, BLACK.filled())))
        .map_err(perr)?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(perr)?;
    Ok(())
}

pub(super) fn top_view<DB: DrawingBackend>(
    task: &FoldTask,
    plan: &Plan,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let fks = fk_all(task, plan);
    let robot = task.robot();
    let t = &task.spec().table;
    let g = &task.spec().garment;
    let (x0, x1, y0, y1) = (
        t.centre[0] - t.size[0] / 2.0,
        t.centre[0] + t.size[0] / 2.0,
        t.centre[1] - t.size[1] / 2.0,
        t.centre[1] + t.size[1] / 2.0,
    );
    let (bx0, bx1, by0, by1) = bounds([(x0, y0), (x1, y1), (-0.6, 0.6)].into_iter(), 0.1);
    let mut chart = ChartBuilder::on(area)
        .caption(
            "top view in base_link (m): arms at grasp start, mid-fold, fold end",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d(bx0..bx1, by0..by1)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("x")
        .y_desc("y")
        .draw()
        .map_err(perr)?;
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(x0, y0), (x1, y1)],
            RGBColor(222, 206, 180).filled(),
        )))
        .map_err(perr)?;
    // Garment footprint on the table (unfolded), in the fold frame.
    let w = task.geometry().pose_world_fold;
    let l = task.spec().moving_length();
    let corners: Vec<(f64, f64)> = [
        (-l, -g.width / 2.0),
        (g.length - l, -g.width / 2.0),
        (g.length - l, g.width / 2.0),
        (-l, g.width / 2.0),
        (-l, -g.width / 2.0),
    ]
    .iter()
    .map(|(x, y)| {
        let p = w * nalgebra::Point3::new(*x, *y, 0.0);
        (p.x, p.y)
    })
    .collect();
    chart
        .draw_series(LineSeries::new(
            corners,
            RGBColor(60, 60, 160).stroke_width(2),
        ))
        .map_err(perr)?
        .label("garment (unfolded)")
        .legend(|(x, y)| {
            PathElement::new(
                vec![(x, y), (x + 20, y)],
                RGBColor(60, 60, 160).stroke_width(2),
            )
        });
    let fl0 = w * nalgebra::Point3::new(0.0, -g.width, 0.0);
    let fl1 = w * nalgebra::Point3::new(0.0, g.width, 0.0);
    chart
        .draw_series(LineSeries::new(
            vec![(fl0.x, fl0.y), (fl1.x, fl1.y)],
            BLACK.stroke_width(1),
        ))
        .map_err(perr)?;
    chart
        .draw_series(std::iter::once(Circle::new((0.0, 0.0), 6, BLACK.filled())))
        .map_err(perr)?;
    let first = |k: StepKind| plan.step_states(k).next().map(|(i, _)| i);
    let fold_idx: Vec<usize> = plan.step_states(StepKind::Fold).map(|(i, _)| i).collect();
    let keys = [
        ("grasp start", first(StepKind::Grasp)),
        ("mid-fold", fold_idx.get(fold_idx.len() / 2).copied()),
        ("fold end", fold_idx.last().copied()),
    ];
    for (n, (label, idx)) in keys.iter().enumerate() {
        let Some(i) = idx else { continue };
        let c = COLORS[(n + 2) % COLORS.len()];
        for (gi, (_, frame)) in task.gripper_frames().iter().enumerate() {
            // The chain of link origins from the root to the tool frame.
            let mut chain = vec![frame.0];
            let mut l = frame.0;
            while let Some(p) = robot.parent_link(l) {
                chain.push(p);
                l = p;
            }
            let pts: Vec<(f64, f64)> = chain
                .iter()
                .rev()
                .map(|&l| {
                    let v = fks[*i].poses[l].translation.vector;
                    (v.x, v.y)
                })
                .collect();
            let s = chart
                .draw_series(LineSeries::new(pts, c.stroke_width(3)))
                .map_err(perr)?;
            if gi == 0 {
                s.label(label.to_string()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(perr)?;
    Ok(())
}

pub(super) fn joints<DB: DrawingBackend>(
    task: &FoldTask,
    plan: &Plan,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let nr = task.robot().dof();
    let tmax = plan.duration().max(1e-3);
    let (lo, hi) = plan
        .states
        .iter()
        .flat_map(|s| s.x[..nr].iter().copied())
        .fold((f64::MAX, f64::MIN), |a, v| (a.0.min(v), a.1.max(v)));
    let mut chart = ChartBuilder::on(area)
        .caption(
            "joint trajectories (rad) over time (s); steps shaded",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .right_y_label_area_size(10)
        .build_cartesian_2d(0.0..tmax, (lo - 0.1)..(hi + 0.1))
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("joint (rad)")
        .draw()
        .map_err(perr)?;
    for (k, kind) in [
        StepKind::Approach,
        StepKind::Grasp,
        StepKind::Fold,
        StepKind::Release,
    ]
    .iter()
    .enumerate()
    {
        let ts: Vec<f64> = plan.step_states(*kind).map(|(_, s)| s.t).collect();
        if let (Some(a), Some(b)) = (ts.first(), ts.last()) {
            let shade = if k % 2 == 0 {
                RGBColor(245, 245, 245)
            } else {
                RGBColor(230, 236, 245)
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*a, lo - 0.1), (*b, hi + 0.1)],
                    shade.filled(),
                )))
                .map_err(perr)?;
        }
    }
    let names = task.robot().joint_names();
    for (j, name) in names.iter().enumerate() {
        let c = if j == 0 { BLACK } else { COLORS[(j - 1) % 7] };
        let style = if j >= 7 {
            c.stroke_width(1)
        } else {
            c.stroke_width(2)
        };
        let pts: Vec<(f64, f64)> = plan.states.iter().map(|s| (s.t, s.x[j])).collect();
        chart
            .draw_series(LineSeries::new(pts, style))
            .map_err(perr)?
            .label(name.to_string())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(perr)?;
    Ok(())
}

/// Every joint's stated velocity or acceleration over time as a fraction of its limit, with
/// the limits at +-1 (joints without a limit are left out).
pub(super) fn against_limits<DB: DrawingBackend>(
    task: &FoldTask,
    plan: &Plan,
    area: &DrawingArea<DB, plotters::coord::Shift>,
    what: &str,
    values: impl Fn(&fold_plan::fold::PlanState) -> &Vec<f64>,
    limits: &[f64],
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let tmax = plan.duration().max(1e-3);
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("joint {what} / its limit over time (s)"),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..tmax, -1.15..1.15)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(format!("{what} / limit"))
        .draw()
        .map_err(perr)?;
    for bound in [-1.0, 1.0] {
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, bound), (tmax, bound)],
                RED.stroke_width(2),
            ))
            .map_err(perr)?;
    }
    for (j, &limit) in limits.iter().enumerate().take(task.robot().dof()) {
        if !(limit.is_finite() && limit > 0.0) {
            continue;
        }
        let c = if j == 0 { BLACK } else { COLORS[(j - 1) % 7] };
        let pts: Vec<(f64, f64)> = plan
            .states
            .iter()
            .filter_map(|s| values(s).get(j).map(|v| (s.t, v / limit)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(1)))
            .map_err(perr)?;
    }
    Ok(())
}
