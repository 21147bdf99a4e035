//! `fold-plan sweep volume`: the volume of the feasible set over (x_f, near side, yaw) per
//! relaxation case by adaptive refinement ([`fold_plan::sweep::volume`]), its bounds, the
//! queries it spent against the full grid, the ratios and nesting between cases; the
//! planned points as a CSV from which a run resumes; slices of the set as a picture.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use fold_plan::sweep::volume::{nesting_violations, Axis, CaseVolume, Known, Point, VolumeBox};
use fold_plan::sweep::{shard_points, CellResult, SweepSetup, VolumeSetup};
use fold_plan::task::RelaxCase;
use serde::{Deserialize, Serialize};

use super::files::{write_output, Outputs};
use super::fold::CANCEL;
use super::problem::ProblemArgs;
use super::syntax::parse_cases;
use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct VolumeArgs {
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Folding-line positions, m: A:B.
    #[arg(long = "x-f", value_name = "A:B", allow_hyphen_values = true)]
    pub x_f: String,
    /// The garment's near side from the torso axis, m: A:B.
    #[arg(long = "near-side", value_name = "A:B", allow_hyphen_values = true)]
    pub near_side: String,
    /// The fold line's yaw, degrees: A:B.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    pub yaw: String,
    /// The finest cell, the resolution of the boundary: DX,DN,DYAW in m, m and degrees;
    /// each must divide its axis's span.
    #[arg(long, value_name = "DX,DN,DEG", default_value = "0.05,0.05,7.5")]
    pub tolerance: String,
    /// Refinement levels: the first cells are 2^levels finest cells on a side.
    #[arg(long, default_value_t = 2)]
    pub levels: u32,
    /// Relaxation cases (as `sweep --cases`).
    #[arg(long, default_value = "0,1,2,3")]
    pub cases: String,
    #[command(flatten)]
    pub cells: super::sweep::CellArgs,
    /// Points already planned: a volume CSV of an earlier run (or shards of one) on the
    /// same problem, planner and seed (repeatable). Points off this run's lattice are
    /// ignored; a finer run resumes from a coarser one's CSV.
    #[arg(long, value_name = "CSV")]
    pub resume: Vec<PathBuf>,
    /// Write the planned points here (every round, so an interrupted run resumes from it;
    /// it may be a --resume file, which it then extends).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Draw slices of the feasible set per case into this SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write the feasible set in 3D (inside and boundary cells per case, the planned
    /// points) into this self-contained HTML page.
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// One row of the points CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Row {
    x_f: f64,
    near_side: f64,
    yaw_rad: f64,
    case: u8,
    planner: String,
    feasible: bool,
    reason: String,
    seconds: f64,
    states: usize,
}

fn bounds(flag: &str, text: &str) -> Result<(f64, f64), CliError> {
    let bad = || {
        CliError::BadInput(format!(
            "--{flag} '{text}': expected A:B, two numbers, A <= B"
        ))
    };
    let (a, b) = text.split_once(':').ok_or_else(bad)?;
    let num = |t: &str| t.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    match (num(a), num(b)) {
        (Some(a), Some(b)) if a <= b && a.abs() < 1e6 && b.abs() < 1e6 => Ok((a, b)),
        _ => Err(bad()),
    }
}

/// The box of the flags: x_f and near side in m, yaw in radians.
fn volume_box(args: &VolumeArgs) -> Result<VolumeBox, CliError> {
    let tol: Vec<&str> = args.tolerance.split(',').collect();
    let steps: Vec<f64> = tol
        .iter()
        .filter_map(|t| t.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    if tol.len() != 3 || steps.len() != 3 {
        return Err(CliError::BadInput(format!(
            "--tolerance '{}': expected DX,DN,DEG, three positive numbers (m, m, degrees)",
            args.tolerance
        )));
    }
    let deg = std::f64::consts::PI / 180.0;
    let (x0, x1) = bounds("x-f", &args.x_f)?;
    let (n0, n1) = bounds("near-side", &args.near_side)?;
    let (y0, y1) = bounds("yaw", &args.yaw)?;
    let axis = |flag: &str, a: f64, b: f64, s: f64, scale: f64| {
        Axis::new(a * scale, b * scale, s * scale)
            .map_err(|e| CliError::BadInput(format!("--{flag} {a}:{b} at --tolerance {s}: {e}")))
    };
    let axes = [
        axis("x-f", x0, x1, steps[0], 1.0)?,
        axis("near-side", n0, n1, steps[1], 1.0)?,
        axis("yaw", y0, y1, steps[2], deg)?,
    ];
    VolumeBox::new(axes, args.levels).ok_or_else(|| {
        CliError::BadInput(format!(
            "--levels {} with this box: at most {} levels and {} points per case",
            args.levels,
            fold_plan::sweep::volume::MAX_LEVELS,
            fold_plan::sweep::volume::MAX_POINTS
        ))
    })
}

type Rows = BTreeMap<(RelaxCase, Point), Row>;

/// Reads the points of `files` that lie on the lattice of `bx` (the others are counted).
fn read_resume(
    files: &[PathBuf],
    bx: &VolumeBox,
    planner: &str,
    rows: &mut Rows,
) -> Result<usize, CliError> {
    let mut off = 0;
    for f in files {
        let name = f.display();
        let mut reader = csv::Reader::from_path(f)
            .map_err(|e| CliError::BadInput(format!("--resume {name}: {e}")))?;
        for (k, row) in reader.deserialize::<Row>().enumerate() {
            let line = k + 2;
            let row = row.map_err(|e| {
                CliError::BadInput(format!(
                    "--resume {name}: line {line}: {e} (expected the columns of a volume CSV: x_f,near_side,yaw_rad,case,planner,feasible,reason,seconds,states)"
                ))
            })?;
            let case = RelaxCase::from_number(row.case).ok_or_else(|| {
                CliError::BadInput(format!(
                    "--resume {name}: line {line}: case {}: expected 0 to 3",
                    row.case
                ))
            })?;
            if row.planner != planner {
                return Err(CliError::BadInput(format!(
                    "--resume {name}: line {line}: planner '{}', this run's is '{planner}'",
                    row.planner
                )));
            }
            let Some(p) = bx.point_at([row.x_f, row.near_side, row.yaw_rad]) else {
                off += 1;
                continue;
            };
            if let Some(old) = rows.get(&(case, p)) {
                if old.feasible != row.feasible {
                    return Err(CliError::BadInput(format!(
                        "--resume {name}: line {line}: the point x_f {}, near side {}, yaw {} rad, case {} is feasible = {} here and {} in an earlier row or file (from another problem, budget or seed?)",
                        row.x_f, row.near_side, row.yaw_rad, row.case, row.feasible, old.feasible
                    )));
                }
                continue;
            }
            rows.insert((case, p), row);
        }
    }
    Ok(off)
}

fn row_of(bx: &VolumeBox, case: RelaxCase, p: Point, r: &CellResult) -> Row {
    let [x_f, near_side, yaw_rad] = bx.coordinates(p);
    Row {
        x_f,
        near_side,
        yaw_rad,
        case: case.number(),
        planner: r.planner.clone(),
        feasible: r.feasible,
        reason: r.reason().replace(['\n', '\r'], " "),
        seconds: (r.seconds * 1e4).round() / 1e4,
        states: r.states,
    }
}

fn write_rows(file: &Path, rows: &Rows) -> Result<(), CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for row in rows.values() {
        w.serialize(row)
            .map_err(|e| CliError::Io(format!("--out: {e}")))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Io(format!("--out: {e}")))?;
    write_output("--out", file, &bytes)
}

pub fn run(args: &VolumeArgs) -> Result<(), CliError> {
    let bx = volume_box(args)?;
    let cases = parse_cases(&args.cases).map_err(CliError::BadInput)?;
    let jobs = args.cells.check()?;
    let shard = args.cells.shard()?;
    // The resumed files are inputs, but --out may name one: it is read first and written
    // back with every row it had.
    let mut inputs = args.problem.input_files();
    let out_is_resume = args.out.as_ref().is_some_and(|o| {
        args.resume
            .iter()
            .any(|r| std::fs::canonicalize(r).ok() == std::fs::canonicalize(o).ok())
    });
    if !out_is_resume {
        inputs.extend(
            args.resume
                .iter()
                .map(|r| ("--resume".to_string(), r.clone())),
        );
    }
    Outputs::new()
        .inputs(inputs)
        .output("--out", args.out.as_deref())
        .output("--svg", args.svg.as_deref())
        .output("--html", args.html.as_deref())
        .check()?;
    let (robot, srdf, spec) = args.problem.load_any()?;
    super::sweep::check_sequence(&spec, &args.cells.planner)?;
    let name = spec.name.clone();
    let planner = args.cells.planner(spec.planner.seed)?;
    let base = SweepSetup::new(robot, srdf, spec, None, &args.cells.planner).map_err(super::bad)?;
    let setup = VolumeSetup::new(&base, bx, cases.clone());
    let mut rows = Rows::new();
    let off = read_resume(&args.resume, &bx, setup.planner(), &mut rows)?;
    if off > 0 && !args.quiet {
        eprintln!("{off} resumed rows are not points of this run's lattice and were left out");
    }
    let resumed = rows.len();
    let mut known: Known = rows.iter().map(|(k, r)| (*k, r.feasible)).collect();
    let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::SeqCst));
    let clock = std::time::Instant::now();
    let mut planned = 0usize;
    let mut round = 0;
    loop {
        let needed = setup.needed(&known);
        if needed.is_empty() {
            break;
        }
        round += 1;
        let todo = match shard {
            Some((i, n)) => shard_points(&needed, i, n),
            None => needed.clone(),
        };
        let bar = if args.quiet {
            indicatif::ProgressBar::hidden()
        } else {
            let b = indicatif::ProgressBar::new(todo.len() as u64);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} points of round {msg}, {elapsed} elapsed, eta {eta}",
            ) {
                b.set_style(style);
            }
            b.set_message(round.to_string());
            b
        };
        let results = setup
            .plan_points(&todo, jobs, &planner, &|_| bar.inc(1), Some(&CANCEL))
            .map_err(|e| {
                CliError::BadInput(format!("--jobs {jobs}: cannot start the threads: {e}"))
            })?;
        bar.finish_and_clear();
        for (&(case, p), r) in todo.iter().zip(&results) {
            if let Some(r) = r {
                known.insert((case, p), r.feasible);
                rows.insert((case, p), row_of(&bx, case, p, r));
                planned += 1;
            }
        }
        if let Some(out) = &args.out {
            write_rows(out, &rows)?;
        }
        if CANCEL.load(Ordering::SeqCst) {
            let saved = match &args.out {
                Some(o) => format!(
                    "the {} points so far are in {}; resume with --resume {}",
                    rows.len(),
                    o.display(),
                    o.display()
                ),
                None => "nothing written (no --out)".into(),
            };
            return Err(CliError::Interrupted(format!(
                "interrupted in round {round}: {saved}"
            )));
        }
        if let Some((i, n)) = shard {
            outln!(
                "shard {i}/{n}: planned {} of the {} points round {round} needs ({} known before, {:.1} s); give every shard's CSV to --resume and run again",
                todo.len(),
                needed.len(),
                resumed,
                clock.elapsed().as_secs_f64()
            );
            return Ok(());
        }
    }
    let wall = clock.elapsed().as_secs_f64();
    if let Some(out) = &args.out {
        write_rows(out, &rows)?;
    }
    let volumes = setup.volumes(&known).expect("no point is needed");
    let text = summary(&bx, &volumes, &known, &rows, &cases);
    out!("{text}");
    outln!(
        "{planned} points planned in {round} rounds on {jobs} threads in {wall:.1} s ({resumed} resumed)"
    );
    if let Some(svg) = &args.svg {
        super::volume_picture::draw(&bx, &volumes, &known, svg)?;
        outln!("picture written to {}", svg.display());
    }
    if let Some(html) = &args.html {
        let title = format!("fold-plan sweep volume: '{name}' on {}", setup.robot_name());
        let first = text.lines().next().unwrap_or_default();
        super::volume_picture::html(&bx, &volumes, &known, &title, first, html)?;
        outln!("3D view written to {}", html.display());
    }
    if let Some(p) = &args.out {
        outln!("points written to {}", p.display());
    }
    Ok(())
}

/// The summary: bounds, queries and saving per case, ratios, nesting.
fn summary(
    bx: &VolumeBox,
    volumes: &[CaseVolume],
    known: &Known,
    rows: &Rows,
    cases: &[RelaxCase],
) -> String {
    use std::fmt::Write as _;
    let deg = 180.0 / std::f64::consts::PI;
    let [ax, an, ay] = bx.axes;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "box: x_f {}..{} m, near side {}..{} m, yaw {:.1}..{:.1} deg ({:.4} m^2 rad); finest cell {} m x {} m x {:.2} deg, first cells {} finest cells on a side",
        ax.value(0), ax.value(ax.steps), an.value(0), an.value(an.steps),
        ay.value(0) * deg, ay.value(ay.steps) * deg, bx.volume(), ax.step, an.step, ay.step * deg,
        1usize << bx.levels
    );
    let _ = writeln!(s, "| case | lower (m^2 rad) | upper (m^2 rad) | lower % of box | upper % of box | boundary cells | queries | full grid | saving |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    let full = bx.full_grid();
    let frac = |v: f64| {
        if bx.volume() > 0.0 {
            100.0 * v / bx.volume()
        } else {
            0.0
        }
    };
    for v in volumes {
        let boundary = v
            .leaves
            .iter()
            .filter(|l| l.kind == fold_plan::sweep::volume::LeafKind::Boundary)
            .count();
        let _ = writeln!(
            s,
            "| {} | {:.5} | {:.5} | {:.1} | {:.1} | {boundary} | {} | {full} | {:.1}x |",
            v.case,
            v.lower,
            v.upper,
            frac(v.lower),
            frac(v.upper),
            v.queries,
            full as f64 / v.queries.max(1) as f64
        );
    }
    if let Some(all) = volumes.iter().find(|v| v.case == RelaxCase::All) {
        let _ = writeln!(s, "what the relaxations buy: each case's volume as a fraction of case 3's, upper bound to upper bound (and the range the bounds allow, lower/upper .. upper/lower)");
        for v in volumes.iter().filter(|v| v.case != RelaxCase::All) {
            let ratio = |a: f64, b: f64| {
                if b > 0.0 {
                    format!("{:.3}", a / b)
                } else {
                    "-".into()
                }
            };
            let _ = writeln!(
                s,
                "  case {}: {} ({} .. {})",
                v.case,
                ratio(v.upper, all.upper),
                ratio(v.lower, all.upper),
                ratio(v.upper, all.lower)
            );
        }
    }
    let errors = rows
        .values()
        .filter(|r| r.reason.starts_with("error:"))
        .count();
    if errors > 0 {
        let _ = writeln!(s, "{errors} planned points are not placements the task accepts (a set-up error, such as the garment off the table: the CSV gives each) and count as points that do not plan");
    }
    let bad = nesting_violations(known, cases);
    if bad.is_empty() {
        let _ = writeln!(s, "nesting: every point that plans in a case plans in the cases that contain it (0 in 1, 2, 3; 1 and 2 in 3)");
    } else {
        let _ = writeln!(s, "nesting: {} points plan in a case and not in a case containing it (the model nests the cases, so each is a planning failure of the larger case within its budget; its reason for the first):", bad.len());
        for (p, small, large) in bad.iter().take(5) {
            let [x, n, y] = bx.coordinates(*p);
            let why = rows
                .get(&(*large, *p))
                .map(|r| r.reason.as_str())
                .unwrap_or("");
            let _ = writeln!(s, "  x_f {x} m, near side {n} m, yaw {:.1} deg: case {small} plans, case {large} does not: {why}", y * deg);
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_parse_and_refuse() {
        assert_eq!(bounds("x-f", "-0.5:0.5").unwrap(), (-0.5, 0.5));
        for bad in ["0.5", "1:0", "a:1", "nan:1", "0:1:2"] {
            let e = bounds("x-f", bad).unwrap_err().to_string();
            assert!(e.contains("--x-f") && e.contains(bad), "{e}");
        }
    }
}
