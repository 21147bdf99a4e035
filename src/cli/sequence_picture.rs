//! Pictures of fold sequences: the garment flat and after each fold (top view in the
//! robot's base frame, each cell of the layer grid shaded by its layers, the loops the folds
//! left and the next folding line), used by the main job's `--svg` of a sequence (with each
//! fold's side and top views and the joints over the whole time line) and by `sweep --svg`
//! of a sequence problem.

use std::path::Path;

use fold_plan::fold::sequence::SequencePlan;
use fold_plan::fold::Plan;
use fold_plan::garment::GarmentStack;
use fold_plan::task::FoldSpec;
use plotters::prelude::*;

use super::files::write_output;
use super::picture::{against_limits, joints, side_view, top_view};
use super::CliError;

fn perr<E: std::fmt::Display>(e: E) -> CliError {
    CliError::Io(format!("drawing the sequence picture: {e}"))
}

/// Fill of a cell with `n` layers: lighter for fewer.
fn layer_color(n: u32, most: u32) -> RGBColor {
    let f = if most <= 1 {
        0.0
    } else {
        (n.saturating_sub(1)) as f64 / (most - 1) as f64
    };
    let mix = |a: f64, b: f64| (a + (b - a) * f) as u8;
    RGBColor(mix(158.0, 20.0), mix(202.0, 60.0), mix(225.0, 140.0))
}

/// One panel per garment state of `stacks` (flat, then after each fold) of the sequence
/// `spec`, side by side in `area`: the table, the layer grid's cells, the loops, and the
/// folding line of the fold that comes next (dashed).
pub fn footprints<DB: DrawingBackend>(
    spec: &FoldSpec,
    stacks: &[GarmentStack],
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let pose = spec.fold_frame();
    let world = |x: f64, y: f64| {
        let p = pose * nalgebra::Point3::new(x, y, 0.0);
        (p.x, p.y)
    };
    let most = stacks.iter().map(|s| s.max_layers()).max().unwrap_or(1);
    // One extent for every panel: the flat garment's, padded.
    let [fx, fy] = stacks[0].footprint();
    let corners = [
        world(fx[0], fy[0]),
        world(fx[1], fy[0]),
        world(fx[0], fy[1]),
        world(fx[1], fy[1]),
    ];
    let (mut x0, mut x1, mut y0, mut y1) = corners
        .iter()
        .fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |a, p| {
            (a.0.min(p.0), a.1.max(p.0), a.2.min(p.1), a.3.max(p.1))
        });
    let pad = 0.1 * (x1 - x0).max(y1 - y0);
    (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let t = &spec.table;
    let panels = area.split_evenly((1, stacks.len()));
    for (k, (panel, stack)) in panels.iter().zip(stacks).enumerate() {
        let [sx, sy] = stack.footprint();
        let caption = if k == 0 {
            format!("flat: {:.3} x {:.3} m", sx[1] - sx[0], sy[1] - sy[0])
        } else {
            format!(
                "after fold {k}: {:.3} x {:.3} m, {} layers",
                sx[1] - sx[0],
                sy[1] - sy[0],
                stack.max_layers()
            )
        };
        let mut chart = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 14))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(45)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .x_desc("base x (m)")
            .y_desc("base y (m)")
            .x_labels(4)
            .y_labels(4)
            .light_line_style(WHITE)
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [
                    (t.centre[0] - t.size[0] / 2.0, t.centre[1] - t.size[1] / 2.0),
                    (t.centre[0] + t.size[0] / 2.0, t.centre[1] + t.size[1] / 2.0),
                ],
                RGBColor(222, 206, 180).filled(),
            )))
            .map_err(perr)?;
        let [cx, cy] = &stack.cuts;
        let mut cells = Vec::new();
        for i in 0..cx.len() - 1 {
            for j in 0..cy.len() - 1 {
                let n = stack.layers[i][j];
                if n == 0 {
                    continue;
                }
                let poly = vec![
                    world(cx[i], cy[j]),
                    world(cx[i + 1], cy[j]),
                    world(cx[i + 1], cy[j + 1]),
                    world(cx[i], cy[j + 1]),
                ];
                cells.push((poly, n));
            }
        }
        chart
            .draw_series(
                cells
                    .iter()
                    .map(|(p, n)| Polygon::new(p.clone(), layer_color(*n, most).filled())),
            )
            .map_err(perr)?;
        chart
            .draw_series(cells.iter().map(|(p, _)| {
                let mut ring = p.clone();
                ring.push(p[0]);
                PathElement::new(ring, WHITE.stroke_width(1))
            }))
            .map_err(perr)?;
        chart
            .draw_series(cells.iter().map(|(p, n)| {
                let (x, y) = p
                    .iter()
                    .fold((0.0, 0.0), |a, q| (a.0 + q.0 / 4.0, a.1 + q.1 / 4.0));
                // Below the cell's centre, clear of the next line's arrow.
                Text::new(
                    n.to_string(),
                    (x, y - 0.06 * (y1 - y0)),
                    ("sans-serif", 12).into_font().color(&BLACK),
                )
            }))
            .map_err(perr)?;
        chart
            .draw_series(stack.loops.iter().map(|l| {
                let (a, b) = if l.axis == 0 {
                    (world(l.at, l.from), world(l.at, l.to))
                } else {
                    (world(l.from, l.at), world(l.to, l.at))
                };
                PathElement::new(vec![a, b], RGBColor(200, 30, 30).stroke_width(3))
            }))
            .map_err(perr)?;
        // The folding line of the next fold (y along it, x the folding direction).
        let next = if k == 0 {
            Some(spec.fold_frame())
        } else {
            spec.later_folds.get(k - 1).map(|l| {
                nalgebra::Isometry3::new(
                    nalgebra::Vector3::new(l.x_f, l.y_f, 0.0),
                    nalgebra::Vector3::z() * l.yaw,
                )
            })
        };
        if let Some(line) = next {
            let half = 0.6 * (x1 - x0).max(y1 - y0);
            let a = line * nalgebra::Point3::new(0.0, -half, 0.0);
            let b = line * nalgebra::Point3::new(0.0, half, 0.0);
            let arrow = line * nalgebra::Point3::new(0.08, 0.0, 0.0);
            let mid = line * nalgebra::Point3::origin();
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(a.x, a.y), (b.x, b.y)],
                    6,
                    4,
                    BLACK.stroke_width(1),
                ))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(mid.x, mid.y), (arrow.x, arrow.y)],
                    BLACK.stroke_width(2),
                )))
                .map_err(perr)?;
        }
    }
    Ok(())
}

/// The states of fold `k` of `p` as a plan of their own (from the join before it).
fn fold_plan_of(p: &SequencePlan, k: usize) -> Plan {
    let r = &p.folds[k].states;
    let from = r.start.saturating_sub(usize::from(k > 0));
    Plan {
        coordinates: p.plan.coordinates.clone(),
        robot_joints: p.plan.robot_joints.clone(),
        states: p.plan.states[from..r.end].to_vec(),
        timing: None,
    }
}

/// The main job's `--svg` of a sequence: the garment flat and after each fold; per fold its
/// side and top views; the joints, velocities and accelerations over the whole time line.
pub fn draw(
    p: &SequencePlan,
    spec: &FoldSpec,
    stacks: &[GarmentStack],
    file: &Path,
) -> Result<(), CliError> {
    let n = p.folds.len();
    let (w, strip, per_fold, rest) = (1400u32, 360u32, 600u32, 750u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, strip + per_fold * n as u32 + rest))
            .into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let (top, below) = root.split_vertically(strip);
        footprints(spec, stacks, &top)?;
        let mut area = below;
        for (k, fold) in p.folds.iter().enumerate() {
            let (this, next) = area.split_vertically(per_fold);
            let titled = this
                .titled(
                    &format!(
                        "fold {} of {n}: x_f {:.4} m, yaw {:.1} deg, moving part {} layer(s)",
                        k + 1,
                        fold.spec.fold.x_f,
                        fold.spec.fold.yaw.to_degrees(),
                        fold.moving.layers
                    ),
                    ("sans-serif", 20),
                )
                .map_err(perr)?;
            let (left, right) = titled.split_horizontally(w / 2);
            let plan = fold_plan_of(p, k);
            side_view(&fold.task, &plan, &left)?;
            top_view(&fold.task, &plan, &right)?;
            area = next;
        }
        let task = &p.folds[0].task;
        let (middle, lowest) = area.split_vertically(400);
        joints(task, &p.plan, &middle)?;
        let (vel, acc) = lowest.split_horizontally(w / 2);
        let robot = task.robot();
        let v_max = robot.velocity_limits();
        let a_max: Vec<f64> = robot
            .acceleration_limits()
            .iter()
            .map(|a| a.unwrap_or(f64::NAN))
            .collect();
        against_limits(task, &p.plan, &vel, "velocity", |s| &s.v, &v_max)?;
        against_limits(task, &p.plan, &acc, "acceleration", |s| &s.a, &a_max)?;
        root.present().map_err(perr)?;
    }
    write_output("--svg", file, svg.as_bytes())
}
