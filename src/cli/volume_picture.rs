//! `sweep volume --svg`: slices of the feasible set, one row per case, one panel per yaw
//! slice (at most [`MAX_SLICES`], evenly chosen), x_f across and the near side up; each
//! finest cell coloured by the leaf that holds it (inside, boundary, outside), and the
//! planned points of the slice's lower yaw as dots (feasible or not). Written atomically.

use std::path::Path;

use fold_plan::sweep::volume::{CaseVolume, Known, LeafKind, VolumeBox};
use plotters::prelude::*;

use super::files::write_output;
use super::CliError;

/// Most yaw slices drawn per case.
pub const MAX_SLICES: usize = 7;

fn perr<E: std::fmt::Display>(e: E) -> CliError {
    CliError::Io(format!("drawing the picture: {e}"))
}

/// Draws the slices of `volumes` into `file`.
pub fn draw(
    bx: &VolumeBox,
    volumes: &[CaseVolume],
    known: &Known,
    file: &Path,
) -> Result<(), CliError> {
    let [ax, an, ay] = bx.axes;
    // The yaw cells (or the one value of a flat axis) to draw.
    let yaw_cells = ay.steps.max(1);
    let slices: Vec<usize> = if yaw_cells <= MAX_SLICES {
        (0..yaw_cells).collect()
    } else {
        (0..MAX_SLICES)
            .map(|k| k * (yaw_cells - 1) / (MAX_SLICES - 1))
            .collect()
    };
    let (pw, ph) = (230u32, 200u32);
    let width = 80 + pw * slices.len() as u32;
    let height = 60 + ph * volumes.len() as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let (title, body) = root.split_vertically(40);
        title
            .draw_text(
                "feasible set per case (rows) and yaw slice (columns): x_f (m) across, near side (m) up; green inside, orange boundary, grey outside; dots: points planned at the slice's lower yaw (green plans, red does not)",
                &("sans-serif", 14).into_text_style(&title),
                (10, 12),
            )
            .map_err(perr)?;
        let rows = body.split_evenly((volumes.len(), slices.len()));
        let deg = 180.0 / std::f64::consts::PI;
        let x_hi = ax.value(ax.steps).max(ax.value(0) + 1e-6);
        let n_hi = an.value(an.steps).max(an.value(0) + 1e-6);
        for (r, v) in volumes.iter().enumerate() {
            for (c, &k) in slices.iter().enumerate() {
                let area = &rows[r * slices.len() + c];
                let y0 = ay.value(k) * deg;
                let y1 = ay.value((k + 1).min(ay.steps)) * deg;
                let mut chart = ChartBuilder::on(area)
                    .caption(
                        format!("case {}, yaw {y0:.1}..{y1:.1} deg", v.case),
                        ("sans-serif", 12),
                    )
                    .margin(6)
                    .x_label_area_size(22)
                    .y_label_area_size(34)
                    .build_cartesian_2d(ax.value(0)..x_hi, an.value(0)..n_hi)
                    .map_err(perr)?;
                chart
                    .configure_mesh()
                    .disable_mesh()
                    .x_labels(4)
                    .y_labels(4)
                    .label_style(("sans-serif", 10))
                    .draw()
                    .map_err(perr)?;
                let mut cells = Vec::new();
                for i in 0..ax.steps.max(1) {
                    for j in 0..an.steps.max(1) {
                        let colour = match v.kind_at([i, j, k]) {
                            Some(LeafKind::Inside) => RGBColor(90, 170, 90),
                            Some(LeafKind::Boundary) => RGBColor(240, 160, 60),
                            _ => RGBColor(225, 225, 225),
                        };
                        let (xa, xb) = (
                            ax.value(i),
                            ax.value((i + 1).min(ax.steps)).max(ax.value(i) + 1e-6),
                        );
                        let (na, nb) = (
                            an.value(j),
                            an.value((j + 1).min(an.steps)).max(an.value(j) + 1e-6),
                        );
                        cells.push(Rectangle::new([(xa, na), (xb, nb)], colour.filled()));
                    }
                }
                chart.draw_series(cells).map_err(perr)?;
                let dots = known
                    .iter()
                    .filter(|((case, p), _)| *case == v.case && p[2] == k)
                    .map(|((_, p), &ok)| {
                        let colour = if ok {
                            RGBColor(20, 90, 20)
                        } else {
                            RGBColor(160, 40, 40)
                        };
                        Circle::new((ax.value(p[0]), an.value(p[1])), 2, colour.filled())
                    });
                chart.draw_series(dots).map_err(perr)?;
            }
        }
        root.present().map_err(perr)?;
    }
    write_output("--svg", file, svg.as_bytes())
}

const VOLUME_TEMPLATE: &str = include_str!("../../assets/volume.html");

#[derive(serde::Serialize)]
struct PageAxis {
    name: &'static str,
    start: f64,
    step: f64,
    steps: usize,
}

#[derive(serde::Serialize)]
struct PageCase {
    label: String,
    inside: Vec<usize>,
    boundary: Vec<usize>,
    points: Vec<usize>,
}

#[derive(serde::Serialize)]
struct PageScene {
    kind: &'static str,
    title: String,
    summary: String,
    axes: Vec<PageAxis>,
    cases: Vec<PageCase>,
}

/// Writes the feasible set of `volumes` as a 3D page (the plan viewer's bundle in its
/// volume mode): per case the inside and boundary leaves as boxes in the cube of the box,
/// and the planned points.
pub fn html(
    bx: &VolumeBox,
    volumes: &[CaseVolume],
    known: &Known,
    title: &str,
    summary: &str,
    file: &Path,
) -> Result<(), CliError> {
    let [ax, an, ay] = bx.axes;
    let deg = 180.0 / std::f64::consts::PI;
    let axes = vec![
        PageAxis {
            name: "x_f (m)",
            start: ax.start,
            step: ax.step,
            steps: ax.steps,
        },
        PageAxis {
            name: "near side (m)",
            start: an.start,
            step: an.step,
            steps: an.steps,
        },
        PageAxis {
            name: "yaw (deg)",
            start: ay.start * deg,
            step: ay.step * deg,
            steps: ay.steps,
        },
    ];
    let flat = |kind: LeafKind, v: &CaseVolume| -> Vec<usize> {
        v.leaves
            .iter()
            .filter(|l| l.kind == kind)
            .flat_map(|l| l.cell.lo.into_iter().chain(l.cell.hi))
            .collect()
    };
    let cases = volumes
        .iter()
        .map(|v| {
            let mut pts: Vec<(&fold_plan::sweep::volume::Point, bool)> = known
                .iter()
                .filter(|((c, _), _)| *c == v.case)
                .map(|((_, p), &ok)| (p, ok))
                .collect();
            pts.sort();
            PageCase {
                label: format!(
                    "case {}: {:.4}..{:.4} m^2 rad ({:.1}..{:.1} % of the box)",
                    v.case,
                    v.lower,
                    v.upper,
                    100.0 * v.lower / bx.volume().max(f64::MIN_POSITIVE),
                    100.0 * v.upper / bx.volume().max(f64::MIN_POSITIVE)
                ),
                inside: flat(LeafKind::Inside, v),
                boundary: flat(LeafKind::Boundary, v),
                points: pts
                    .into_iter()
                    .flat_map(|(p, ok)| [p[0], p[1], p[2], usize::from(ok)])
                    .collect(),
            }
        })
        .collect();
    let scene = PageScene {
        kind: "volume",
        title: title.to_string(),
        summary: summary.to_string(),
        axes,
        cases,
    };
    let axes_text = format!(
        "axes: x_f {}..{} m across, near side {}..{} m deep, yaw {:.1}..{:.1} deg up",
        ax.value(0),
        ax.value(ax.steps),
        an.value(0),
        an.value(an.steps),
        ay.value(0) * deg,
        ay.value(ay.steps) * deg
    );
    let page = super::viewer::fill(
        VOLUME_TEMPLATE,
        &[
            ("TITLE", &super::viewer::escape(title)),
            ("AXES", &super::viewer::escape(&axes_text)),
            ("SCENE", &super::viewer::script_json(&scene)),
            ("BUNDLE", super::viewer::BUNDLE),
            ("LICENSE", super::viewer::THREE_LICENSE),
        ],
    );
    write_output("--html", file, page.as_bytes())
}
