//! `fold-plan sweep merge`: the CSVs of a sharded sweep (`--shard i/n` or `--shard auto`
//! on a cluster, docs/cluster.md) joined into the CSV of the whole sweep, after checking
//! that every row is a cell of the grid named by the same `--x-f`, `--cases` and second
//! axis flags as the sweep's, that no cell comes twice and that every cell is there.

use std::collections::HashMap;
use std::path::PathBuf;

use fold_plan::sweep::{csv, grid, CellFailure, CellResult, SweepSetup};

use super::files::{write_output, Outputs};
use super::problem::ProblemArgs;
use super::sweep::{Axes, GridArgs};
use super::CliError;

#[derive(Debug, Clone, clap::Args)]
pub struct MergeArgs {
    /// The shards' CSV files (any order).
    #[arg(required = true, value_name = "CSV")]
    pub files: Vec<PathBuf>,
    /// The sweep's grid, as given to it.
    #[command(flatten)]
    pub grid: GridArgs,
    /// The robot and problem, needed only for --svg (as given to the sweep).
    #[command(flatten)]
    pub problem: ProblemArgs,
    /// Write the merged CSV here (default: print it).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Draw the sweep's picture (needs --robot).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// The fields of a CSV line, commas inside double quotes kept (the sweep writes its reason
/// quoted, with no quote inside).
fn fields(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut start, mut quoted) = (0, false);
    for (i, ch) in line.char_indices() {
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => {
                out.push(&line[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&line[start..]);
    out
}

pub fn run(args: &MergeArgs) -> Result<(), CliError> {
    let bad = CliError::BadInput;
    let Axes {
        x_f,
        cases,
        second,
        second_values,
    } = args.grid.axes()?;
    if args.svg.is_some() && args.problem.robot.is_none() {
        return Err(bad("--svg needs the sweep's --robot (and --problem)".into()));
    }
    let mut inputs: Vec<(String, PathBuf)> = args
        .files
        .iter()
        .map(|f| ("a shard CSV".to_string(), f.clone()))
        .collect();
    if args.svg.is_some() {
        inputs.extend(args.problem.input_files());
    }
    Outputs::new()
        .inputs(inputs)
        .output("--out", args.out.as_deref())
        .output("--svg", args.svg.as_deref())
        .check()?;
    let cells = grid(&x_f, second_values.as_deref(), &cases);
    // A cell's key as the sweep writes it: x_f, case and the second axis' value.
    let key =
        |x: f64, case: String, s: Option<f64>| (x.to_string(), case, s.map(|v| v.to_string()));
    let index: HashMap<_, usize> = cells
        .iter()
        .map(|c| (key(c.x_f, c.case.to_string(), c.second), c.index))
        .collect();
    let header = csv(&[], second, true);
    let header = header.trim_end();
    let width = fields(header).len();
    let mut rows: Vec<Option<(String, String)>> = vec![None; cells.len()];
    let mut planner: Option<(String, String)> = None;
    for f in &args.files {
        let name = f.display().to_string();
        let text = std::fs::read_to_string(f)
            .map_err(|e| CliError::Io(format!("{name}: cannot read the shard: {e}")))?;
        let mut lines = text.lines();
        if lines.next().map(str::trim_end) != Some(header) {
            return Err(bad(format!(
                "{name}: not a shard of this sweep: its first line is not '{header}' (the header of a sweep with these axes)"
            )));
        }
        for (n, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let at = format!("{name}, line {}", n + 2);
            let v = fields(line);
            if v.len() != width {
                return Err(bad(format!(
                    "{at}: {} fields, expected {width} ({header})",
                    v.len()
                )));
            }
            let x: f64 = v[0]
                .parse()
                .map_err(|_| bad(format!("{at}: x_f '{}' is not a number", v[0])))?;
            let s = match second {
                Some(_) => Some(v[7].parse::<f64>().map_err(|_| {
                    bad(format!(
                        "{at}: second axis value '{}' is not a number",
                        v[7]
                    ))
                })?),
                None => None,
            };
            let k = key(x, v[1].to_string(), s);
            let Some(&i) = index.get(&k) else {
                return Err(bad(format!(
                    "{at}: the cell x_f = {}, case {}{} is not in the grid --x-f {} --cases {}",
                    v[0],
                    v[1],
                    s.map_or(String::new(), |s| format!(", second axis {s}")),
                    args.grid.x_f_text(),
                    args.grid.cases
                )));
            };
            match &planner {
                Some((p, from)) if p != v[2] => {
                    return Err(bad(format!(
                        "{at}: planner '{}', but {from} has '{p}': shards of different sweeps",
                        v[2]
                    )))
                }
                None => planner = Some((v[2].to_string(), at.clone())),
                _ => {}
            }
            if let Some((_, first)) = &rows[i] {
                return Err(bad(format!(
                    "{at}: the cell x_f = {}, case {} is also in {first}",
                    v[0], v[1]
                )));
            }
            rows[i] = Some((line.to_string(), at));
        }
    }
    let missing: Vec<String> = cells
        .iter()
        .filter(|c| rows[c.index].is_none())
        .map(|c| format!("x_f = {} case {}", c.x_f, c.case))
        .collect();
    if !missing.is_empty() {
        return Err(bad(format!(
            "the shards do not cover the grid: {} of {} cells missing (first: {}); is a shard's CSV not given?",
            missing.len(),
            cells.len(),
            missing[..missing.len().min(3)].join("; ")
        )));
    }
    let mut text = format!("{header}\n");
    let mut results = Vec::with_capacity(cells.len());
    for (c, row) in cells.iter().zip(&rows) {
        let (line, _) = row.as_ref().expect("every cell is covered");
        text.push_str(line);
        text.push('\n');
        // What the summary and the picture need: feasibility, time, planner.
        let v = fields(line);
        let feasible = v[3] == "true";
        results.push(CellResult {
            cell: *c,
            planner: v[2].to_string(),
            feasible,
            failure: (!feasible).then(|| CellFailure::NoPlan(v[4].trim_matches('"').to_string())),
            azimuth: None,
            seconds: v[5].parse().unwrap_or(0.0),
            states: v[6].parse().unwrap_or(0),
        });
    }
    match &args.out {
        Some(p) => write_output("--out", p, text.as_bytes())?,
        None => out!("{text}"),
    }
    if let Some(svg) = &args.svg {
        let (robot, srdf, spec) = args.problem.load()?;
        let name = planner.as_ref().map_or("atlas", |p| p.0.as_str());
        let setup = SweepSetup::new(robot, srdf, spec, second, name).map_err(super::bad)?;
        super::sweep_picture::draw(&setup, &results, &x_f, second_values.as_deref(), svg)?;
    }
    eprintln!(
        "{} cells from {} shards ({} feasible)",
        cells.len(),
        args.files.len(),
        results.iter().filter(|r| r.feasible).count()
    );
    eprint!(
        "{}",
        super::sweep::summary(&results, &x_f, &cases, second_values.as_deref(), second)
    );
    if let Some(p) = &args.out {
        eprintln!("CSV written to {}", p.display());
    }
    Ok(())
}
