//! `sweep --svg FILE`: the sweep as a picture. A 1D sweep is drawn in the spirit of the
//! published workspace figure: a top view of the table in the robot's base frame with the
//! torso axis at the origin, and per relaxation case a band across the table showing the
//! folding-line positions x_f at which the complete fold was planned. A 2D sweep is drawn
//! as one feasibility map per case (x_f against the second quantity). Written atomically.

use std::path::Path;

use super::plot::COLORS;
use fold_plan::sweep::{CellResult, SecondAxis, SweepSetup};
use fold_plan::task::RelaxCase;
use plotters::prelude::*;

use super::files::write_output;
use super::CliError;

fn perr<E: std::fmt::Display>(e: E) -> CliError {
    CliError::Io(format!("drawing the sweep picture: {e}"))
}

const CASE_NAMES: [&str; 4] = [
    "case 0: no relaxation",
    "case 1: elevation + azimuth",
    "case 2: elevation + torso",
    "case 3: all",
];

/// Half the spacing of a sorted grid (the width of a cell around its value).
fn half_step(values: &[f64]) -> f64 {
    if values.len() < 2 {
        0.01
    } else {
        0.5 * (values[1] - values[0]).abs()
    }
}

/// Draws `results` (grid `x_f`, optional second axis values) into `file`.
pub fn draw(
    setup: &SweepSetup,
    results: &[CellResult],
    x_f: &[f64],
    second: Option<&[f64]>,
    file: &Path,
) -> Result<(), CliError> {
    // A fold sequence: below the sweep, the garment flat and after each fold at the
    // problem's own folding line.
    let stacks = if setup.spec.later_folds.is_empty() {
        None
    } else {
        Some(
            fold_plan::fold::sequence::stacks(&setup.spec)
                .map_err(|f| CliError::BadInput(f.to_string()))?,
        )
    };
    let extra = if stacks.is_some() { 330 } else { 0 };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 800 + extra)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let (main, below) = root.split_vertically(800);
        match (second, setup.second) {
            (Some(values), Some(axis)) => maps(results, x_f, values, axis, &main)?,
            _ => bands(setup, results, x_f, &main)?,
        }
        if let Some(stacks) = &stacks {
            let titled = below
                .titled(
                    &format!(
                        "the sequence of {} folds at the problem's x_f = {} m (each cell moves the garment and every line with it)",
                        stacks.len() - 1,
                        setup.spec.fold.x_f
                    ),
                    ("sans-serif", 16),
                )
                .map_err(perr)?;
            super::sequence_picture::footprints(&setup.spec, stacks, &titled)?;
        }
        root.present().map_err(perr)?;
    }
    write_output("--svg", file, svg.as_bytes())
}

fn bands<DB: DrawingBackend>(
    setup: &SweepSetup,
    results: &[CellResult],
    x_f: &[f64],
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let t = &setup.spec.table;
    let (cx, cy) = (t.centre[0], t.centre[1]);
    let (hx, hy) = (t.size[0] / 2.0, t.size[1] / 2.0);
    let xmin = (cx - hx).min(x_f[0]) - 0.15;
    let xmax = (cx + hx).max(x_f[x_f.len() - 1]) + 0.15;
    let ymin = cy - hy - 0.1;
    let ymax = 0.45;
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!(
                "feasible folding lines per relaxation case, '{}' (top view, base frame, m; torso axis at the origin)",
                setup.spec.name
            ),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(xmin..xmax, ymin..ymax)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("x (m): folding-line position x_f")
        .y_desc("y (m)")
        .light_line_style(WHITE)
        .draw()
        .map_err(perr)?;
    // The table and the torso.
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(cx - hx, cy - hy), (cx + hx, cy + hy)],
            RGBColor(222, 206, 180).filled(),
        )))
        .map_err(perr)?;
    chart
        .draw_series(std::iter::once(Circle::new(
            (0.0, 0.0),
            12,
            BLACK.stroke_width(2),
        )))
        .map_err(perr)?
        .label("torso axis")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.stroke_width(2)));
    // One band per case across the table's depth.
    let cases: Vec<RelaxCase> = {
        let mut c: Vec<RelaxCase> = results.iter().map(|r| r.cell.case).collect();
        c.sort();
        c.dedup();
        c
    };
    let h = half_step(x_f);
    let band = (2.0 * hy - 0.1) / cases.len().max(1) as f64;
    for (k, &case) in cases.iter().enumerate() {
        // The label in the top third of the band, the feasible cells below it.
        let top = cy + hy - 0.05 - k as f64 * band;
        let y1 = top - 0.3 * band;
        let y0 = top - 0.9 * band;
        let color = COLORS[usize::from(case.number()) % COLORS.len()];
        let cells: Vec<(f64, f64)> = results
            .iter()
            .filter(|r| r.cell.case == case && r.feasible)
            .map(|r| (r.cell.x_f - h, r.cell.x_f + h))
            .collect();
        chart
            .draw_series(
                cells
                    .iter()
                    .map(|(a, b)| Rectangle::new([(*a, y0), (*b, y1)], color.filled())),
            )
            .map_err(perr)?
            .label(CASE_NAMES[usize::from(case.number())])
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], color.filled()));
        chart
            .draw_series(std::iter::once(Text::new(
                CASE_NAMES[usize::from(case.number())].to_string(),
                (cx - hx + 0.02, top - 0.03),
                ("sans-serif", 14),
            )))
            .map_err(perr)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(perr)?;
    Ok(())
}

fn maps<DB: DrawingBackend>(
    results: &[CellResult],
    x_f: &[f64],
    second: &[f64],
    axis: SecondAxis,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), CliError>
where
    DB::ErrorType: 'static,
{
    let cases: Vec<RelaxCase> = {
        let mut c: Vec<RelaxCase> = results.iter().map(|r| r.cell.case).collect();
        c.sort();
        c.dedup();
        c
    };
    let show = |v: f64| {
        if axis == SecondAxis::Yaw {
            v.to_degrees()
        } else {
            v
        }
    };
    let unit = if axis == SecondAxis::Yaw {
        "fold-line yaw (deg)"
    } else {
        "garment near side from the torso axis (m)"
    };
    let panels = area.split_evenly((cases.len().div_ceil(2).max(1), 2.min(cases.len().max(1))));
    let (hx, hs) = (half_step(x_f), {
        let v: Vec<f64> = second.iter().map(|v| show(*v)).collect();
        half_step(&v)
    });
    let (x0, x1) = (x_f[0] - hx, x_f[x_f.len() - 1] + hx);
    let (s0, s1) = (show(second[0]) - hs, show(second[second.len() - 1]) + hs);
    for (panel, &case) in panels.iter().zip(&cases) {
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{}: feasible cells", CASE_NAMES[usize::from(case.number())]),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, s0..s1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .x_desc("x_f (m)")
            .y_desc(unit)
            .light_line_style(WHITE)
            .draw()
            .map_err(perr)?;
        let color = COLORS[usize::from(case.number()) % COLORS.len()];
        chart
            .draw_series(results.iter().filter(|r| r.cell.case == case).map(|r| {
                let s = show(r.cell.second.unwrap_or(0.0));
                let style = if r.feasible {
                    color.filled()
                } else {
                    RGBColor(235, 235, 235).filled()
                };
                Rectangle::new(
                    [(r.cell.x_f - hx, s - hs), (r.cell.x_f + hx, s + hs)],
                    style,
                )
            }))
            .map_err(perr)?;
    }
    Ok(())
}
