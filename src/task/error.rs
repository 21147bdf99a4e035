use std::path::PathBuf;

/// Why a fold task could not be built. Each variant names the file, key or value.
#[derive(Debug, thiserror::Error)]
pub enum TaskError {
    #[error("cannot read problem file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("problem file {origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("problem file {origin}: {what}")]
    Invalid { origin: String, what: String },
    #[error("gripper '{gripper}': {source}")]
    Frame {
        gripper: String,
        #[source]
        source: crate::robot::RobotError,
    },
    #[error("{0}")]
    Collision(#[from] crate::collision::CollisionError),
    #[error("fold path: {0}")]
    Path(String),
}
