//! `fold-plan garment ...`: h_m, eta (free fold test), fold paths, displacement table,
//! material design, and the documentation figures.
//!
//! `--length` is always the **whole garment length** along the folding direction; the
//! fold is in the middle, so the moving part is L = length / 2 (towel: `--length 0.59`).

use super::files::{write_output, Outputs};
use super::plot::{heat_map, lines, path_points, Series};
use super::syntax::eta_in_range;
use super::CliError;
use clap::{Args, Subcommand, ValueEnum};
use fold_plan::garment::branch_diagram::{branch_diagram, BranchDiagram, BranchSample};
use fold_plan::garment::displacement::{displacement_table, log_grid, Design};
use fold_plan::garment::{
    design_for_hm, design_for_range, estimate_eta, hm, CircularPath, FoldPath, FoldPhases,
    FoldedState, GarmentError, LinearPath, PhysicsPath, Strip,
};
use serde_json::json;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Arguments of `fold-plan garment`.
#[derive(Args, Debug, Clone)]
pub struct GarmentArgs {
    #[command(subcommand)]
    /// What to compute.
    pub cmd: GarmentCmd,
}

/// Strip dimensions shared by the subcommands.
#[derive(Args, Debug, Clone)]
pub struct StripArgs {
    /// Whole garment length along the folding direction, m (moving part L = length / 2).
    #[arg(long, default_value_t = 1.0)]
    pub length: f64,
    /// Thickness h, m.
    #[arg(long, default_value_t = 0.001)]
    pub thickness: f64,
    /// Width along the folding line, m (enters the model only through eta).
    #[arg(long, default_value_t = 1.0)]
    pub width: f64,
}

/// Fold path model.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum Model {
    /// Gravity fold, two straight segments.
    Linear,
    /// Rigid fold about the folding line.
    Circular,
    /// Physics-based (elastica) path for a given eta.
    Physics,
}

/// `fold-plan garment` subcommands.
#[derive(Subcommand, Debug, Clone)]
pub enum GarmentCmd {
    /// Loop height h_m of the folded state for a material eta.
    Hm {
        /// Weight-to-stiffness ratio, m^-3.
        #[arg(long)]
        eta: f64,
        #[command(flatten)]
        strip: StripArgs,
        /// Print one JSON object {"eta","length","thickness","h_m"}.
        #[arg(long)]
        json: bool,
    },
    /// Free fold test: eta from a measured loop height h_m.
    Eta {
        /// Measured loop height, m.
        #[arg(long)]
        hm: f64,
        #[command(flatten)]
        strip: StripArgs,
        /// Print one JSON object {"h_m","eta"}.
        #[arg(long)]
        json: bool,
    },
    /// A fold path sampled at `--states` equally spaced progress values.
    Path {
        /// Path model.
        #[arg(long, value_enum)]
        model: Model,
        /// eta (physics model only), m^-3.
        #[arg(long)]
        eta: Option<f64>,
        #[command(flatten)]
        strip: StripArgs,
        /// Number of states (physics: also about the number of solved states).
        #[arg(long, default_value_t = 60)]
        states: usize,
        /// Folding line position x_f, m.
        #[arg(long, default_value_t = 0.0)]
        x_f: f64,
        /// Write p,x,z,angle as CSV.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Draw the gripper curve as SVG.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Print one JSON object {"model","eta","states":[{"p","x","z","angle"}],"solve_seconds"}.
        #[arg(long)]
        json: bool,
    },
    /// Displacement table: physics designs, linear and circular on a grid of materials.
    Displacement {
        #[command(flatten)]
        strip: StripArgs,
        /// Number of log-spaced physics designs eta_t in [eta-lo, eta-hi].
        #[arg(long, default_value_t = 24)]
        designs: usize,
        /// Number of log-spaced materials eta_m in [eta-lo, eta-hi].
        #[arg(long, default_value_t = 24)]
        materials: usize,
        /// Lower end of the grid, m^-3.
        #[arg(long, default_value_t = 1e3)]
        eta_lo: f64,
        /// Upper end of the grid, m^-3.
        #[arg(long, default_value_t = 1e6)]
        eta_hi: f64,
        /// Write design,eta_t,eta_m,d as CSV (d empty when the execution failed).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Draw the heat map as SVG.
        #[arg(long)]
        svg: Option<PathBuf>,
    },
    /// Path design for a range of eta (or a measured h_m with uncertainty).
    Design {
        /// Range `lo:hi` of eta, m^-3.
        #[arg(long)]
        eta_range: Option<String>,
        /// Measured loop height, m (with --dh).
        #[arg(long)]
        hm: Option<f64>,
        /// Uncertainty of the measured loop height, m.
        #[arg(long, default_value_t = 0.0)]
        dh: f64,
        #[command(flatten)]
        strip: StripArgs,
        /// Print one JSON object {"eta_t","worst_displacement"}.
        #[arg(long)]
        json: bool,
    },
    /// Branch diagram of one executed fold: where the strip leaves the table and its gap to
    /// the lower layer against path progress, with the limit point where it snaps through
    Branch {
        /// Design eta of the physics path, m^-3.
        #[arg(long)]
        eta_t: f64,
        /// Material folded with it, m^-3.
        #[arg(long)]
        eta_m: f64,
        #[command(flatten)]
        strip: StripArgs,
        /// Write p,touchdown,gap,beyond,landed as CSV (beyond: past the stall, by
        /// arclength; landed: the state the strip lands in after the snap).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Draw the touchdown and the gap against p as SVG, the limit point marked.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Draw the strip at the limit point and where it lands after the snap (fold
        /// plane, mm) as SVG.
        #[arg(long)]
        shapes: Option<PathBuf>,
    },
    /// Draw the documentation figures (paths, folded shapes, h_m(eta), phase shapes).
    Figures {
        /// Output directory.
        #[arg(long, default_value = "docs")]
        out_dir: PathBuf,
    },
}

fn strip_of(a: &StripArgs) -> Result<Strip, CliError> {
    Strip::new(a.length, a.width, a.thickness).map_err(lib_err)
}

fn lib_err(e: GarmentError) -> CliError {
    match e {
        GarmentError::InvalidInput { .. } | GarmentError::StripTooShort { .. } => {
            CliError::BadInput(e.to_string())
        }
        _ => CliError::NoResult(e.to_string()),
    }
}

fn io_err<E: std::fmt::Display>(what: &Path) -> impl Fn(E) -> CliError + '_ {
    move |e| CliError::Io(format!("{}: {e}", what.display()))
}

fn print_json(v: serde_json::Value) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    writeln!(out, "{v}").map_err(|e| CliError::Io(format!("stdout: {e}")))
}

/// Run `fold-plan garment ...`.
pub fn run(args: &GarmentArgs) -> Result<(), CliError> {
    match &args.cmd {
        GarmentCmd::Hm { eta, strip, json } => {
            eta_in_range("--eta", *eta).map_err(CliError::BadInput)?;
            let s = strip_of(strip)?;
            let h = hm(*eta, &s).map_err(lib_err)?;
            if *json {
                print_json(
                    json!({"eta": eta, "length": s.length, "thickness": s.thickness, "h_m": h}),
                )
            } else {
                outln!(
                    "h_m = {h:.6} m  (eta = {eta:e} m^-3, length = {} m, thickness = {} m)",
                    s.length,
                    s.thickness
                );
                Ok(())
            }
        }
        GarmentCmd::Eta { hm: h, strip, json } => {
            let s = strip_of(strip)?;
            let e = estimate_eta(*h, &s).map_err(lib_err)?;
            if *json {
                print_json(json!({"h_m": h, "eta": e}))
            } else {
                outln!("eta = {e:.6e} m^-3  (h_m = {h} m)");
                Ok(())
            }
        }
        GarmentCmd::Path {
            model,
            eta,
            strip,
            states,
            x_f,
            csv,
            svg,
            json,
        } => {
            let s = strip_of(strip)?;
            Outputs::new()
                .output("--csv", csv.as_deref())
                .output("--svg", svg.as_deref())
                .check()?;
            if *states < 2 {
                return Err(CliError::BadInput(format!(
                    "--states must be at least 2, got {states}"
                )));
            }
            let l = s.moving_length();
            let t0 = std::time::Instant::now();
            let path: Box<dyn FoldPath> = match model {
                Model::Linear => Box::new(LinearPath::new(*x_f, l).map_err(lib_err)?),
                Model::Circular => Box::new(CircularPath::new(*x_f, l).map_err(lib_err)?),
                Model::Physics => {
                    let e = eta
                        .ok_or_else(|| CliError::BadInput("--model physics needs --eta".into()))?;
                    eta_in_range("--eta", e).map_err(CliError::BadInput)?;
                    Box::new(PhysicsPath::solve(&s, e, *x_f, (*states).max(4)).map_err(lib_err)?)
                }
            };
            let secs = t0.elapsed().as_secs_f64();
            let samples: Vec<(f64, f64, f64, f64)> = (0..*states)
                .map(|i| {
                    let p = i as f64 / (*states - 1) as f64;
                    let q = path.pose(p);
                    (p, q.x, q.z, q.angle)
                })
                .collect();
            if let Some(f) = csv {
                let mut text = String::from("p,x,z,angle\n");
                for (p, x, z, a) in &samples {
                    text.push_str(&format!("{p},{x},{z},{a}\n"));
                }
                write_output("--csv", f, text.as_bytes())?;
            }
            if let Some(f) = svg {
                let name = format!("{model:?}").to_lowercase();
                lines(
                    f,
                    &format!("{name} fold path, length {} m", s.length),
                    "x [m]",
                    "z [m]",
                    &[Series {
                        label: name,
                        points: path_points(path.as_ref(), 400),
                    }],
                    false,
                )
                .map_err(|e| CliError::Io(format!("{}: {e}", f.display())))?;
            }
            let name = format!("{model:?}").to_lowercase();
            if *json {
                let st: Vec<_> = samples
                    .iter()
                    .map(|(p, x, z, a)| json!({"p": p, "x": x, "z": z, "angle": a}))
                    .collect();
                let eta_v = if *model == Model::Physics {
                    json!(eta)
                } else {
                    serde_json::Value::Null
                };
                print_json(
                    json!({"model": name, "eta": eta_v, "states": st, "solve_seconds": secs}),
                )
            } else {
                outln!("p,x,z,angle");
                for (p, x, z, a) in &samples {
                    outln!("{p:.6},{x:.6},{z:.6},{a:.6}");
                }
                eprintln!("{name} path solved in {secs:.4} s");
                Ok(())
            }
        }
        GarmentCmd::Displacement {
            strip,
            designs,
            materials,
            eta_lo,
            eta_hi,
            csv,
            svg,
        } => {
            let s = strip_of(strip)?;
            Outputs::new()
                .output("--csv", csv.as_deref())
                .output("--svg", svg.as_deref())
                .check()?;
            for (n, v) in [("--eta-lo", eta_lo), ("--eta-hi", eta_hi)] {
                eta_in_range(n, *v).map_err(CliError::BadInput)?;
                if !(v.is_finite() && *v > 0.0) {
                    return Err(CliError::BadInput(format!(
                        "{n} must be finite and > 0, got {v}"
                    )));
                }
            }
            if *designs < 1 || *materials < 1 {
                return Err(CliError::BadInput(
                    "--designs and --materials must be at least 1".into(),
                ));
            }
            let rows = displacement_table(
                &log_grid(*eta_lo, *eta_hi, *designs),
                &log_grid(*eta_lo, *eta_hi, *materials),
                &s,
            )
            .map_err(lib_err)?;
            let mut text = String::from("design,eta_t,eta_m,d,snapped,limit_p,landed,jump\n");
            for r in &rows {
                let d = r.d.map(|v| v.to_string()).unwrap_or_default();
                let lp = r.limit_point.map(|v| v.to_string()).unwrap_or_default();
                let jump = r.jump.map(|v| v.to_string()).unwrap_or_default();
                text.push_str(&format!(
                    "{},{},{},{},{},{},{},{}\n",
                    r.design, r.eta_t, r.eta_m, d, r.snapped, lp, r.landed, jump
                ));
            }
            match csv {
                Some(f) => write_output("--csv", f, text.as_bytes())?,
                None => out!("{text}"),
            }
            if let Some(f) = svg {
                heat_map(f, &rows, 0.05)
                    .map_err(|e| CliError::Io(format!("{}: {e}", f.display())))?;
            }
            Ok(())
        }
        GarmentCmd::Design {
            eta_range,
            hm: h,
            dh,
            strip,
            json,
        } => {
            let s = strip_of(strip)?;
            let choice = match (eta_range, h) {
                (Some(r), None) => {
                    let (a, b) = r.split_once(':').ok_or_else(|| {
                        CliError::BadInput(format!("--eta-range must be lo:hi, got {r}"))
                    })?;
                    let lo: f64 = a.trim().parse().map_err(|_| {
                        CliError::BadInput(format!("--eta-range lower end {a:?} is not a number"))
                    })?;
                    let hi: f64 = b.trim().parse().map_err(|_| {
                        CliError::BadInput(format!("--eta-range upper end {b:?} is not a number"))
                    })?;
                    design_for_range(lo, hi, &s).map_err(lib_err)?
                }
                (None, Some(h)) => design_for_hm(*h, *dh, &s).map_err(lib_err)?,
                _ => {
                    return Err(CliError::BadInput(
                        "give exactly one of --eta-range lo:hi or --hm H [--dh D]".into(),
                    ))
                }
            };
            if *json {
                print_json(json!({
                    "eta_t": choice.eta_t,
                    "worst_displacement": choice.worst_displacement,
                    "worst_material": choice.worst_material,
                    "snapped": choice.snapped,
                    "estimated": choice.estimated,
                }))
            } else {
                outln!(
                    "use the physics path for eta_t = {:.4e} m^-3; predicted worst |d| = {:.2} mm (on eta_m = {:.3e})",
                    choice.eta_t,
                    choice.worst_displacement * 1e3,
                    choice.worst_material
                );
                let list = |v: &[f64]| -> String {
                    v.iter()
                        .map(|e| format!("{e:.3e}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                if !choice.snapped.is_empty() {
                    outln!(
                        "the fold snaps through (a limit point before the layers touch; d is where the strip lands) on eta_m = {}",
                        list(&choice.snapped)
                    );
                }
                if !choice.estimated.is_empty() {
                    outln!(
                        "no landing was found after the snap on eta_m = {}: d there is an estimate",
                        list(&choice.estimated)
                    );
                }
                Ok(())
            }
        }
        GarmentCmd::Branch {
            eta_t,
            eta_m,
            strip,
            csv,
            svg,
            shapes,
        } => branch_cmd(
            *eta_t,
            *eta_m,
            strip,
            [csv.as_deref(), svg.as_deref(), shapes.as_deref()],
        ),
        GarmentCmd::Figures { out_dir } => figures(out_dir),
    }
}

/// `fold-plan garment branch`.
fn branch_cmd(
    eta_t: f64,
    eta_m: f64,
    strip: &StripArgs,
    [csv, svg, shapes]: [Option<&Path>; 3],
) -> Result<(), CliError> {
    let s = strip_of(strip)?;
    Outputs::new()
        .output("--csv", csv)
        .output("--svg", svg)
        .output("--shapes", shapes)
        .check()?;
    for (n, v) in [("--eta-t", eta_t), ("--eta-m", eta_m)] {
        eta_in_range(n, v).map_err(CliError::BadInput)?;
    }
    let d = branch_diagram(Design::Physics(eta_t), eta_m, &s).map_err(lib_err)?;
    let e = &d.execution;
    let march = d.samples.iter().filter(|x| !x.beyond && !x.landed).count();
    outln!(
        "design eta_t = {eta_t:.4e} m^-3 on material eta_m = {eta_m:.4e} m^-3 ({march} march states)"
    );
    match e.limit_point {
        Some(p) => {
            let back = d
                .samples
                .iter()
                .filter(|x| x.beyond)
                .map(|x| x.p)
                .fold(f64::INFINITY, f64::min);
            outln!(
                "the strip snaps through: limit point at p = {p:.4} (the march stalled at p = {:.4}), gap {:.1} mm above the lower layer; past it the branch turns back to p = {back:.4}",
                e.stalled_at.unwrap_or(p),
                e.gap * 1e3
            );
            match (&e.landing, &e.landing_error) {
                (Some(l), _) => outln!(
                    "it lands on the lower layer at x = {:.1} mm (the touchdown moves {:+.1} mm, a material point up to {:.1} mm, contact force {:.3e} rho_A b g); d = {:+.1} mm",
                    l.x_contact * 1e3,
                    l.touchdown_jump * 1e3,
                    l.jump * 1e3,
                    l.reaction,
                    e.d * 1e3
                ),
                (None, why) => outln!(
                    "no landing found ({}); d = {:+.1} mm, an estimate (laid down from the lowest point of the limit-point state)",
                    why.as_deref().unwrap_or("no reason given"),
                    e.d * 1e3
                ),
            }
        }
        None if e.snapped => outln!(
            "the march stalled at p = {:.4} and no limit point was located; d = {:+.1} mm, an estimate",
            e.p_touch,
            e.d * 1e3
        ),
        None => outln!(
            "the layers touch at p = {:.4}; d = {:+.1} mm",
            e.p_touch,
            e.d * 1e3
        ),
    }
    // First: a pair that does not snap has no snap to draw, and nothing is written then.
    if let Some(f) = shapes {
        draw_snap(
            f,
            &d,
            &format!("eta_t = {eta_t:.3e} on eta_m = {eta_m:.3e}: the snap"),
        )?;
    }
    if let Some(f) = csv {
        let mut text = String::from("p,touchdown,gap,beyond,landed\n");
        for x in &d.samples {
            text.push_str(&format!(
                "{},{},{},{},{}\n",
                x.p, x.touchdown, x.gap, x.beyond, x.landed
            ));
        }
        write_output("--csv", f, text.as_bytes())?;
    }
    if let Some(f) = svg {
        // The last 0.03 of progress before the touch or the limit point, where it happens.
        let from = e.limit_point.unwrap_or(e.p_touch) - 0.03;
        let shown: Vec<&BranchSample> = d.samples.iter().filter(|x| x.p >= from).collect();
        let pts = |beyond: bool, y: &dyn Fn(&BranchSample) -> f64| -> Vec<(f64, f64)> {
            shown
                .iter()
                .filter(|x| x.beyond == beyond && !x.landed)
                .map(|x| (x.p, y(x) * 1e3))
                .collect()
        };
        let mut series = vec![
            Series {
                label: "touchdown x, mm (march)".into(),
                points: pts(false, &|x| x.touchdown),
            },
            Series {
                label: "gap to the lower layer, mm (march)".into(),
                points: pts(false, &|x| x.gap),
            },
        ];
        if let Some(p) = e.limit_point {
            series.push(Series {
                label: "touchdown x, mm (past the limit point)".into(),
                points: pts(true, &|x| x.touchdown),
            });
            series.push(Series {
                label: "gap, mm (past the limit point)".into(),
                points: pts(true, &|x| x.gap),
            });
            let (lo, hi) = shown
                .iter()
                .flat_map(|x| [x.touchdown * 1e3, x.gap * 1e3])
                .fold((f64::MAX, f64::MIN), |a, v| (a.0.min(v), a.1.max(v)));
            series.push(Series {
                label: format!("limit point, p = {p:.4}"),
                points: vec![(p, lo), (p, hi)],
            });
            if let Some(l) = &e.landing {
                let x_lp = shown
                    .iter()
                    .filter(|x| !x.landed)
                    .min_by(|a, b| (a.p - p).abs().total_cmp(&(b.p - p).abs()))
                    .map_or(l.touchdown, |x| x.touchdown);
                series.push(Series {
                    label: "the snap: touchdown x, mm, to the landed state".into(),
                    points: vec![(p, x_lp * 1e3), (p, l.touchdown * 1e3)],
                });
            }
        }
        lines(
            f,
            &format!("eta_t = {eta_t:.3e} on eta_m = {eta_m:.3e}: the last 0.03 of p"),
            "path progress p",
            "mm",
            &series,
            false,
        )
        .map_err(plot_err(f))?;
    }
    Ok(())
}

/// The strip at the limit point and where it lands (`garment branch --shapes`).
fn draw_snap(f: &Path, d: &BranchDiagram, title: &str) -> Result<(), CliError> {
    let mm = |v: &Vec<(f64, f64)>| v.iter().map(|(x, z)| (x * 1e3, z * 1e3)).collect();
    let mut series = Vec::new();
    match &d.limit_shape {
        Some(v) => series.push(Series {
            label: "at the limit point".into(),
            points: mm(v),
        }),
        None => {
            return Err(CliError::NoResult(
                "--shapes: the strip does not snap for this pair: nothing to draw".into(),
            ))
        }
    }
    if let Some(v) = &d.landed_shape {
        series.push(Series {
            label: "where it lands".into(),
            points: mm(v),
        });
    }
    lines(f, title, "x, mm", "z, mm", &series, false).map_err(plot_err(f))
}

fn plot_err(f: &Path) -> impl Fn(String) -> CliError + '_ {
    move |e| CliError::Io(format!("{}: {e}", f.display()))
}

/// The documentation figures for a 1 m strip, h = 1 mm.
fn figures(dir: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    let s = Strip::new(1.0, 1.0, 1e-3).map_err(lib_err)?;
    let l = s.moving_length();
    // Paths of the three models for several eta.
    let mut series = vec![
        Series {
            label: "linear".into(),
            points: path_points(&LinearPath::new(0.0, l).map_err(lib_err)?, 200),
        },
        Series {
            label: "circular".into(),
            points: path_points(&CircularPath::new(0.0, l).map_err(lib_err)?, 200),
        },
    ];
    for eta in [1e3, 1e4, 1e5, 1e6, 1e7] {
        let p = PhysicsPath::solve(&s, eta, 0.0, 60).map_err(lib_err)?;
        series.push(Series {
            label: format!("physics eta = {eta:.0e}"),
            points: path_points(&p, 600),
        });
    }
    let f = dir.join("garment-paths.svg");
    lines(
        &f,
        "Gripper paths, 1 m strip folded in the middle (x_f = 0)",
        "x [m]",
        "z [m]",
        &series,
        false,
    )
    .map_err(plot_err(&f))?;
    // Folded shapes.
    let mut series = Vec::new();
    for eta in [1e3, 1e4, 1e5, 1e6] {
        let fs = FoldedState::solve(&s, eta, 0.0).map_err(lib_err)?;
        series.push(Series {
            label: format!("eta = {eta:.0e}, h_m = {:.1} mm", fs.h_m * 1e3),
            points: fs.shape.q.iter().map(|q| (q[4], q[5])).collect(),
        });
    }
    let f = dir.join("garment-folded.svg");
    lines(
        &f,
        "Folded-state loops (string 1), h = 1 mm",
        "x [m]",
        "z [m]",
        &series,
        false,
    )
    .map_err(plot_err(&f))?;
    // h_m against eta.
    let etas = log_grid(1e2, 1e8, 61);
    let mut series = Vec::new();
    for (label, h) in [("h = 0", 0.0), ("h = 1 mm", 1e-3), ("h = 3 mm", 3e-3)] {
        let st = Strip::new(10.0, 1.0, h).map_err(lib_err)?;
        let pts: Vec<(f64, f64)> = etas
            .iter()
            .filter_map(|&e| hm(e, &st).ok().map(|v| (e, v)))
            .collect();
        series.push(Series {
            label: label.into(),
            points: pts,
        });
    }
    let c = hm(1.0, &Strip::new(1e3, 1.0, 0.0).map_err(lib_err)?).map_err(lib_err)?;
    series.push(Series {
        label: format!("{c:.4} eta^(-1/3)"),
        points: etas.iter().map(|&e| (e, c * e.powf(-1.0 / 3.0))).collect(),
    });
    let f = dir.join("garment-hm.svg");
    lines(
        &f,
        "Loop height h_m against eta",
        "eta [m^-3]",
        "h_m [m]",
        &series,
        true,
    )
    .map_err(plot_err(&f))?;
    // Garment shapes along the physics fold of the towel.
    let towel = Strip::new(0.59, 1.0, 1e-3).map_err(lib_err)?;
    let ph = FoldPhases::solve(&towel, 5.8e4, 0.0, 0.014).map_err(lib_err)?;
    let mut series = Vec::new();
    for (k, name) in ["lift", "bend", "roll", "lay down"].iter().enumerate() {
        let n = ph.phases[k].len();
        for (tag, i) in [("start", 0), ("end", n - 1)] {
            if k > 0 && tag == "start" {
                continue;
            }
            series.push(Series {
                label: format!("{name} {tag}"),
                points: ph.garment_polyline(k, i),
            });
        }
        if n > 2 {
            series.push(Series {
                label: format!("{name} middle"),
                points: ph.garment_polyline(k, n / 2),
            });
        }
    }
    let f = dir.join("garment-phases.svg");
    lines(
        &f,
        "Towel (0.59 m, eta 5.8e4): garment at states of the four phases",
        "x [m]",
        "z [m]",
        &series,
        false,
    )
    .map_err(plot_err(&f))?;
    Ok(())
}
