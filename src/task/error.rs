use std::path::PathBuf;

/// Why a fold task could not be built. Each variant names the file, key or value.
#[derive(Debug, thiserror::Error)]
pub enum TaskError {
    /// The problem file could not be read.
    #[error("cannot read problem file {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The problem is not valid TOML or has an unknown key (with line and column).
    #[error("problem file {origin}: {message}")]
    Parse {
        /// The file or text named.
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// A value of the problem is out of range.
    #[error("problem file {origin}: {what}")]
    Invalid {
        /// The file or problem named.
        origin: String,
        /// The key, its value and what was expected.
        what: String,
    },
    /// A gripper names a frame the robot does not have.
    #[error("problem {origin}: {what}")]
    Robot {
        /// The problem named.
        origin: String,
        /// What does not fit the robot (a joint or state it lacks, a colliding home), and
        /// what was expected.
        what: String,
    },
    /// A gripper's frame is not a link of the robot.
    #[error("gripper '{gripper}': {source}")]
    Frame {
        /// The gripper.
        gripper: String,
        /// The robot's error (boxed: it is large and rare).
        #[source]
        source: Box<crate::robot::RobotError>,
    },
    /// The collision model could not be built.
    #[error("{0}")]
    Collision(#[from] crate::collision::CollisionError),
    /// The fold path could not be made.
    #[error("fold path: {0}")]
    Path(String),
    /// The fold path given is not the one the problem describes.
    #[error("problem {origin}: the fold path given is not the problem's: {what}")]
    PathMismatch {
        /// The problem.
        origin: String,
        /// What differs.
        what: String,
    },
}
