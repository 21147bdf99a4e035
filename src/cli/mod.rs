//! The command line: clap arguments turned into checked configurations, calls into the
//! library, output and exit codes (0 success, 1 no result such as no plan found, 2 bad
//! input or an I/O error). No algorithm lives here.

/// `println!` to standard output that does not panic ([`out`]).
macro_rules! outln {
    () => {
        $crate::cli::out(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::out(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `print!` to standard output that does not panic ([`out`]).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::out(format_args!($($arg)*))
    };
}

pub mod bench;
pub mod bench_fold;
pub mod bench_ik;
pub mod files;
pub mod fold;
pub mod garment;
pub mod init;
pub mod output;
pub mod picture;
pub mod plot;
pub mod problem;
pub mod robot;
pub mod sequence;
pub mod sequence_picture;
pub mod sweep;
pub mod sweep_merge;
pub mod sweep_picture;
pub mod sweep_volume;
pub mod syntax;
pub mod task;
pub mod verify;
pub mod viewer;
pub mod volume_picture;

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once standard output could not be written.
static STDOUT_GONE: AtomicBool = AtomicBool::new(false);

/// Set if standard output failed other than by a closed pipe.
static STDOUT_FAILED: AtomicBool = AtomicBool::new(false);

/// True if standard output failed other than by a closed pipe (a full disk, say): the
/// command's output is incomplete, an I/O error (exit 2).
pub fn stdout_failed() -> bool {
    STDOUT_FAILED.load(Ordering::Relaxed)
}

/// Writes to standard output, as `print!` does, but without its panic: once standard
/// output is closed (the reader of a pipe, such as `head`, is done) or cannot be written,
/// the rest of the output is dropped, with one line on standard error for a failure other
/// than a closed pipe, and the command goes on (its files are still written). A closed
/// pipe leaves the exit code as it is; another failure makes it 2 ([`stdout_failed`]).
pub fn out(args: fmt::Arguments<'_>) {
    use std::io::Write;
    if STDOUT_GONE.load(Ordering::Relaxed) {
        return;
    }
    if let Err(e) = std::io::stdout().lock().write_fmt(args) {
        STDOUT_GONE.store(true, Ordering::Relaxed);
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            STDOUT_FAILED.store(true, Ordering::Relaxed);
            eprintln!("fold-plan: cannot write to standard output ({e}); the rest of the output is dropped.");
        }
    }
}

use fold_plan::collision::{AllowedPairs, CollisionModel, EnvObject};
use fold_plan::robot::{Robot, RobotFileSet, Srdf};

/// Why a command failed; decides the exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input (arguments, files): exit 2.
    BadInput(String),
    /// The command ran but found no result (no plan, infeasible): exit 1.
    NoResult(String),
    /// Reading or writing a file failed: exit 2.
    Io(String),
    /// Stopped by SIGINT: exit 130.
    Interrupted(String),
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::NoResult(_) => 1,
            CliError::Interrupted(_) => 130,
            CliError::BadInput(_) | CliError::Io(_) => 2,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::BadInput(m)
            | CliError::NoResult(m)
            | CliError::Io(m)
            | CliError::Interrupted(m) => f.write_str(m),
        }
    }
}

/// Bad input with the library error's own sentence.
pub fn bad(e: impl fmt::Display) -> CliError {
    CliError::BadInput(e.to_string())
}

/// The robot's files besides its URDF: the MoveIt SRDF and where meshes are found.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct RobotFiles {
    /// The robot's MoveIt SRDF (default: the URDF's path with .srdf, if that file exists;
    /// without one, only adjacent links may touch and grippers are named by frame).
    #[arg(long, value_name = "FILE")]
    pub srdf: Option<PathBuf>,
    /// A folder in which package://NAME/... mesh URIs find NAME (repeatable; searched
    /// first, then ROS_PACKAGE_PATH, then the URDF's ancestors).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_path: Vec<PathBuf>,
    /// The robot's MoveIt joint_limits.yaml: velocity limits that tighten the URDF's, and
    /// acceleration and jerk limits (default: the URDF's path with .joint_limits.yaml, if
    /// that file exists; without one, the URDF's velocity limits and no others).
    #[arg(long = "joint-limits", value_name = "FILE")]
    pub joint_limits: Option<PathBuf>,
}

impl RobotFiles {
    /// The files a run with this URDF reads, by the flag that names them: the URDF, the
    /// SRDF and the joint_limits.yaml (given, or the companions beside the URDF that
    /// [`load_robot`] reads), for the check that no output replaces one of them.
    pub fn inputs(&self, urdf: &Path) -> Vec<(String, PathBuf)> {
        let mut out = vec![("--robot".to_string(), urdf.to_path_buf())];
        let pick = |given: &Option<PathBuf>, flag: &str, ext: &str| match given {
            Some(p) => (flag.to_string(), p.clone()),
            None => (format!("{flag} (default)"), urdf.with_extension(ext)),
        };
        out.push(pick(&self.srdf, "--srdf", "srdf"));
        out.push(pick(
            &self.joint_limits,
            "--joint-limits",
            "joint_limits.yaml",
        ));
        out
    }
}

/// Loads a URDF (meshes resolved through `files.package_path`) with its joint limits
/// (`files.joint_limits` if given, which must exist, else `<urdf stem>.joint_limits.yaml`
/// beside the URDF if that exists) and its SRDF: `files.srdf` if given (it must exist),
/// else `<urdf stem>.srdf` beside the URDF if that exists, else an empty description.
pub fn load_robot(urdf: &Path, files: &RobotFiles) -> Result<(Robot, Srdf), CliError> {
    for dir in &files.package_path {
        if !dir.is_dir() {
            return Err(CliError::BadInput(format!(
                "--package-path {}: not a folder",
                dir.display()
            )));
        }
    }
    let f = RobotFileSet {
        urdf: urdf.to_path_buf(),
        srdf: files.srdf.clone(),
        joint_limits: files.joint_limits.clone(),
        package_paths: files.package_path.clone(),
    };
    f.load().map_err(bad)
}

/// Builds the collision model of `robot` with the given environment.
pub fn collision_model(
    robot: &Robot,
    allowed: &AllowedPairs,
    env: Vec<EnvObject>,
) -> Result<CollisionModel, CliError> {
    CollisionModel::new(robot, allowed, env).map_err(bad)
}
