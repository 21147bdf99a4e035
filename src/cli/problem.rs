//! Arguments shared by every command that works on a fold problem: the robot, the problem
//! file and the overrides, turned into one checked `FoldSpec` and `FoldTask`.

use std::path::PathBuf;
use std::sync::Arc;

use fold_plan::robot::{Robot, Srdf};
use fold_plan::task::{build_path, FoldSpec, FoldTask, LaterFoldSpec, PathKind};

use super::syntax::{parse_eta, parse_fold, parse_relax, FoldLineArg};
use super::{bad, load_robot, CliError, RobotFiles};

#[derive(Debug, Clone, clap::Args)]
pub struct ProblemArgs {
    /// The robot's URDF file (required).
    #[arg(long, value_name = "URDF")]
    pub robot: Option<PathBuf>,
    #[command(flatten)]
    pub files: RobotFiles,
    /// Fold problem file (TOML; default: the towel problem, problems/towel.toml).
    #[arg(long, value_name = "FILE")]
    pub problem: Option<PathBuf>,
    /// Folding line: x_f=<m>[,offset=<m>][,yaw=<degrees>] (yaw is the one value in degrees).
    /// Repeated, a fold sequence: the k-th --fold sets fold k (the problem's k-th [[fold]]
    /// table, keys given override it) or adds it; a later fold is x_f=<m>,y_f=<m>[,yaw=<deg>],
    /// its line through the point (x_f, y_f) of the base frame (yaw default: the fold
    /// before's).
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub fold: Vec<String>,
    /// Fold path model: linear, circular or physics.
    #[arg(long, value_name = "MODEL")]
    pub path: Option<String>,
    /// Weight-to-stiffness ratio of the garment, m^-3.
    #[arg(long, value_name = "ETA", allow_hyphen_values = true)]
    pub eta: Option<String>,
    /// Relaxations: a comma list of azimuth, elevation, torso, or none.
    #[arg(long, value_name = "LIST")]
    pub relax: Option<String>,
}

impl ProblemArgs {
    /// The files this run reads, by flag ([`RobotFiles::inputs`] and the problem file).
    pub fn input_files(&self) -> Vec<(String, PathBuf)> {
        let mut out = match &self.robot {
            Some(r) => self.files.inputs(r),
            None => Vec::new(),
        };
        if let Some(p) = &self.problem {
            out.push(("--problem".to_string(), p.clone()));
        }
        out
    }

    /// The spec of the problem file (or the towel) with every override applied. The
    /// overrides are checked as they are parsed; the whole spec is checked once, when the
    /// task is built.
    pub fn spec(&self) -> Result<FoldSpec, CliError> {
        let mut spec = match &self.problem {
            Some(p) => FoldSpec::from_file(p).map_err(bad)?,
            None => FoldSpec::towel(),
        };
        for (k, text) in self.fold.iter().enumerate() {
            let f = parse_fold(text).map_err(CliError::BadInput)?;
            apply_fold(&mut spec, k, &f).map_err(|e| {
                CliError::BadInput(format!(
                    "--fold '{text}' (fold {} of the sequence): {e}",
                    k + 1
                ))
            })?;
        }
        if let Some(p) = &self.path {
            spec.fold.path = p
                .parse::<PathKind>()
                .map_err(|e| CliError::BadInput(format!("--path: {e}")))?;
        }
        if let Some(e) = &self.eta {
            spec.garment.eta = parse_eta(e).map_err(CliError::BadInput)?;
            if spec.fold.path != PathKind::Physics {
                return Err(CliError::BadInput(format!(
                    "--eta {e}: the {} path does not use eta; only the physics path does (--path physics)",
                    spec.fold.path
                )));
            }
        }
        if let Some(r) = &self.relax {
            let (a, e, t) = parse_relax(r).map_err(CliError::BadInput)?;
            spec.relax.azimuth = a;
            spec.relax.elevation = e;
            spec.relax.torso = t;
        }
        Ok(spec)
    }

    /// Robot, its SRDF and the spec of a single fold: a problem with a fold sequence is
    /// bad input here (the main job, sweep, sweep volume and bench fold take sequences; they use
    /// [`ProblemArgs::load_any`]).
    pub fn load(&self) -> Result<(Arc<Robot>, Srdf, FoldSpec), CliError> {
        let loaded = self.load_any()?;
        if !loaded.2.later_folds.is_empty() {
            return Err(CliError::BadInput(format!(
                "problem '{}' holds a fold sequence of {} [[fold]] tables; this command takes a single fold (the main job, sweep, sweep volume and bench fold take sequences)",
                loaded.2.name,
                1 + loaded.2.later_folds.len()
            )));
        }
        Ok(loaded)
    }

    /// Robot, its SRDF and the spec, a fold sequence included.
    pub fn load_any(&self) -> Result<(Arc<Robot>, Srdf, FoldSpec), CliError> {
        let spec = self.spec()?;
        let urdf = self.robot.as_ref().ok_or_else(|| {
            CliError::BadInput(
                "--robot <URDF> is required (e.g. --robot robots/clopema.urdf)".into(),
            )
        })?;
        let (robot, srdf) = load_robot(urdf, &self.files)?;
        Ok((Arc::new(robot), srdf, spec))
    }

    /// The fold task of these arguments.
    pub fn task(&self) -> Result<FoldTask, CliError> {
        let (robot, srdf, spec) = self.load()?;
        build_task(robot, &srdf, spec)
    }
}

/// Applies the `k`-th (0-based) `--fold` to `spec`: the first fold's line, or fold k + 1
/// of the sequence, overridden where the problem has it, added after its last otherwise.
fn apply_fold(spec: &mut FoldSpec, k: usize, f: &FoldLineArg) -> Result<(), String> {
    if k == 0 {
        if f.y_f.is_some() {
            return Err("y_f is a later fold's key; the first fold's line is placed by x_f and offset (along the line)".into());
        }
        if let Some(v) = f.x_f {
            spec.fold.x_f = v;
        }
        if let Some(v) = f.offset {
            spec.fold.offset = v;
        }
        if let Some(v) = f.yaw {
            spec.fold.yaw = v;
        }
        return Ok(());
    }
    if f.offset.is_some() {
        return Err(
            "offset is the first fold's key; a later fold's line is placed by the point x_f, y_f"
                .into(),
        );
    }
    let have = spec.later_folds.len();
    if k - 1 < have {
        let l = &mut spec.later_folds[k - 1];
        l.x_f = f.x_f.unwrap_or(l.x_f);
        l.y_f = f.y_f.unwrap_or(l.y_f);
        l.yaw = f.yaw.unwrap_or(l.yaw);
        return Ok(());
    }
    if k - 1 > have {
        return Err(format!(
            "the problem and the --fold before it give {} folds; folds are added in order",
            have + 1
        ));
    }
    let (Some(x_f), Some(y_f)) = (f.x_f, f.y_f) else {
        return Err(format!(
            "a new fold needs x_f and y_f (a point of its line in the base frame, m); the problem has {} fold(s)",
            have + 1
        ));
    };
    let yaw = f
        .yaw
        .unwrap_or_else(|| spec.later_folds.last().map_or(spec.fold.yaw, |l| l.yaw));
    spec.later_folds.push(LaterFoldSpec {
        x_f,
        y_f,
        yaw,
        path: None,
        states: None,
        corners: None,
    });
    Ok(())
}

/// Builds the task of a spec (solving the physics path if asked for).
pub fn build_task(robot: Arc<Robot>, srdf: &Srdf, spec: FoldSpec) -> Result<FoldTask, CliError> {
    let path = build_path(&spec).map_err(bad)?;
    FoldTask::new(robot, srdf, spec, path).map_err(bad)
}
