//! The command line: clap arguments turned into checked configurations, calls into the
//! library, output and exit codes (0 success, 1 no result such as no plan found, 2 bad
//! input or an I/O error). No algorithm lives here.

pub mod bench;
pub mod bench_fold;
pub mod bench_ik;
pub mod fold;
pub mod garment;
pub mod output;
pub mod picture;
pub mod plot;
pub mod problem;
pub mod robot;
pub mod sweep;
pub mod sweep_picture;
pub mod syntax;
pub mod task;
pub mod verify;

use std::fmt;
use std::path::Path;

use fold_plan::collision::{AllowedPairs, CollisionModel, EnvObject};
use fold_plan::robot::Robot;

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

/// Loads a URDF and its allowed-pairs companion file: `allowed` if given (it must exist),
/// else `<urdf stem>.allowed.toml` beside the URDF if that exists, else none.
pub fn load_robot(urdf: &Path, allowed: Option<&Path>) -> Result<(Robot, AllowedPairs), CliError> {
    let robot = Robot::from_urdf_file(urdf).map_err(bad)?;
    let allowed = match allowed {
        Some(p) => AllowedPairs::from_file(p, &robot).map_err(bad)?,
        None => {
            let companion = AllowedPairs::companion_path(urdf);
            if companion.exists() {
                AllowedPairs::from_file(&companion, &robot).map_err(bad)?
            } else {
                AllowedPairs::none()
            }
        }
    };
    Ok((robot, allowed))
}

/// The folding table of the default towel problem (ROBOT-DATA.md): top at z = 0.777 m,
/// near edge 0.75 m in front of the torso axis (towards base -y), 2.4 m along x, 0.9 m deep.
pub fn default_table() -> EnvObject {
    EnvObject::table("table", 0.0, -1.2, 0.777, 2.4, 0.9, 0.0).expect("constant table is valid")
}

/// Builds the collision model of `robot` with the given environment.
pub fn collision_model(
    robot: &Robot,
    allowed: &AllowedPairs,
    env: Vec<EnvObject>,
) -> Result<CollisionModel, CliError> {
    CollisionModel::new(robot, allowed, env).map_err(bad)
}
