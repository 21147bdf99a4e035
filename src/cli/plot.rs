//! SVG pictures of the garment model (plotters, SVG backend only).

use fold_plan::garment::displacement::DisplacementRow;
use fold_plan::garment::{FoldPath, PathPose};
use plotters::prelude::*;
use std::path::Path;

/// A plotting failure, as text (plotters' error types are backend generic).
pub type PlotError = String;

fn err<E: std::fmt::Display>(e: E) -> PlotError {
    e.to_string()
}

/// The palette of every fold-plan picture.
pub const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// A named polyline for [`lines`].
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points.
    pub points: Vec<(f64, f64)>,
}

/// Writes the SVG that `draw` renders into `file` ([`super::files::write_output`]).
fn to_file(
    file: &Path,
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<SVGBackend, plotters::coord::Shift>) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    let mut svg = String::new();
    draw(SVGBackend::with_string(&mut svg, size).into_drawing_area())?;
    super::files::write_output("--svg", file, svg.as_bytes()).map_err(err)
}

/// Generic x-y line plot with equal-ish bounds taken from the data.
pub fn lines(
    file: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
    log: bool,
) -> Result<(), PlotError> {
    to_file(file, (900, 600), |root| {
        root.fill(&WHITE).map_err(err)?;
        let all: Vec<(f64, f64)> = series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = all
            .iter()
            .fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |a, p| {
                (a.0.min(p.0), a.1.max(p.0), a.2.min(p.1), a.3.max(p.1))
            });
        if log {
            let f = |v: f64| v.log10();
            (x0, x1, y0, y1) = (f(x0), f(x1), f(y0), f(y1));
        }
        let padx = 0.05 * (x1 - x0).max(1e-9);
        let pady = 0.05 * (y1 - y0).max(1e-9);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((x0 - padx)..(x1 + padx), (y0 - pady)..(y1 + pady))
            .map_err(err)?;
        let (xl, yl) = if log {
            (format!("log10 {xlabel}"), format!("log10 {ylabel}"))
        } else {
            (xlabel.to_string(), ylabel.to_string())
        };
        chart
            .configure_mesh()
            .x_desc(xl)
            .y_desc(yl)
            .draw()
            .map_err(err)?;
        for (i, s) in series.iter().enumerate() {
            let c = COLORS[i % COLORS.len()];
            let pts: Vec<(f64, f64)> = if log {
                s.points
                    .iter()
                    .map(|p| (p.0.log10(), p.1.log10()))
                    .collect()
            } else {
                s.points.clone()
            };
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(err)?
                .label(s.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)
    })
}

/// Gripper curve of a path as (x, z) polyline with `n` samples.
pub fn path_points(path: &dyn FoldPath, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|i| {
            let q: PathPose = path.pose(i as f64 / n as f64);
            (q.x, q.z)
        })
        .collect()
}

/// Heat map of the displacement table: rows are designs (physics by eta_t, then linear,
/// circular), columns materials; red for d > 0, blue for d < 0, saturating at `dmax`
/// metres.
pub fn heat_map(file: &Path, rows: &[DisplacementRow], dmax: f64) -> Result<(), PlotError> {
    to_file(file, (900, 700), |root| draw_heat_map(root, rows, dmax))
}

fn draw_heat_map(
    root: DrawingArea<SVGBackend, plotters::coord::Shift>,
    rows: &[DisplacementRow],
    dmax: f64,
) -> Result<(), PlotError> {
    let mut designs: Vec<(String, f64)> = Vec::new();
    let mut mats: Vec<f64> = Vec::new();
    for r in rows {
        let key = (r.design.to_string(), r.eta_t);
        if !designs.contains(&key) {
            designs.push(key);
        }
        if !mats.contains(&r.eta_m) {
            mats.push(r.eta_m);
        }
    }
    root.fill(&WHITE).map_err(err)?;
    let (nd, nm) = (designs.len(), mats.len());
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "|d| (red > 0, blue < 0, full at {:.0} mm, grey = failed, / = snapped and landed, x = snapped, no landing); rows: designs",
                dmax * 1e3
            ),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(90)
        .build_cartesian_2d(0..nm, 0..nd)
        .map_err(err)?;
    let mat_labels = mats.clone();
    let design_labels = designs.clone();
    chart
        .configure_mesh()
        .x_desc("material eta_m")
        .y_desc("design")
        .x_label_formatter(&|i| {
            mat_labels
                .get(*i)
                .map(|v| format!("{v:.0e}"))
                .unwrap_or_default()
        })
        .y_label_formatter(&|i| {
            design_labels
                .get(*i)
                .map(|(n, e)| {
                    if n == "physics" {
                        format!("{e:.0e}")
                    } else {
                        n.clone()
                    }
                })
                .unwrap_or_default()
        })
        .disable_mesh()
        .draw()
        .map_err(err)?;
    for r in rows {
        let i = designs
            .iter()
            .position(|d| d.0 == r.design && d.1 == r.eta_t)
            .unwrap_or(0);
        let j = mats.iter().position(|&m| m == r.eta_m).unwrap_or(0);
        let color = match r.d {
            Some(d) => {
                let t = (d.abs() / dmax).min(1.0);
                let v = (255.0 * (1.0 - t)) as u8;
                if d >= 0.0 {
                    RGBColor(255, v, v)
                } else {
                    RGBColor(v, v, 255)
                }
            }
            None => RGBColor(160, 160, 160),
        };
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(j, i), (j + 1, i + 1)],
                color.filled(),
            )))
            .map_err(err)?;
        if r.snapped {
            // A snapped cell (the strip passed a limit point): one diagonal where d is the
            // landed strip's, a cross where the landing was not found (d an estimate).
            let mut marks = vec![[(j, i), (j + 1, i + 1)]];
            if !r.landed {
                marks.push([(j, i + 1), (j + 1, i)]);
            }
            chart
                .draw_series(
                    marks
                        .into_iter()
                        .map(|l| PathElement::new(l.to_vec(), BLACK.stroke_width(1))),
                )
                .map_err(err)?;
        }
    }
    root.present().map_err(err)
}
