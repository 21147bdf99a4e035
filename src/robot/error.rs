use std::path::PathBuf;

/// Why a robot model could not be built or queried. Every variant names the offender
/// (file, link, joint, frame or value) and what was expected.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    #[error("cannot read URDF file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("URDF {origin} is not valid URDF XML: {message}")]
    Parse { origin: String, message: String },
    #[error("URDF {origin}: joint '{joint}' names {role} link '{link}', which is not defined")]
    MissingLink {
        origin: String,
        joint: String,
        role: &'static str,
        link: String,
    },
    #[error("URDF {origin}: link '{link}' is defined twice; link names must be unique")]
    DuplicateLink { origin: String, link: String },
    #[error("URDF {origin}: joint '{joint}' is defined twice; joint names must be unique")]
    DuplicateJoint { origin: String, joint: String },
    #[error(
        "URDF {origin}: link '{link}' has two parents (joints '{first}' and '{second}'); a URDF must be a tree"
    )]
    TwoParents {
        origin: String,
        link: String,
        first: String,
        second: String,
    },
    #[error("URDF {origin}: the links form a cycle through '{link}'; a URDF must be a tree")]
    Cycle { origin: String, link: String },
    #[error(
        "URDF {origin}: {count} root links ({names}); expected exactly one link without a parent"
    )]
    Roots {
        origin: String,
        count: usize,
        names: String,
    },
    #[error(
        "URDF {origin}: joint '{joint}' has type {kind}, which fold-plan does not support (expected revolute, continuous, prismatic or fixed)"
    )]
    UnsupportedJoint {
        origin: String,
        joint: String,
        kind: String,
    },
    #[error(
        "URDF {origin}: joint '{joint}' is a mimic joint of '{of}'; mimic joints are not supported"
    )]
    Mimic {
        origin: String,
        joint: String,
        of: String,
    },
    #[error("URDF {origin}: joint '{joint}': {what}")]
    BadJoint {
        origin: String,
        joint: String,
        what: String,
    },
    #[error("URDF {origin}: link '{link}': {what}")]
    BadGeometry {
        origin: String,
        link: String,
        what: String,
    },
    #[error("unknown frame '{name}'; the robot's frames are the links: {known}")]
    UnknownFrame { name: String, known: String },
    #[error("unknown joint '{name}'")]
    UnknownJoint { name: String },
    #[error("expected {expected} joint values (one per active joint), got {got}")]
    JointCount { expected: usize, got: usize },
    #[error("joint '{joint}' value {value} is not a finite number")]
    NonFinite { joint: String, value: f64 },
    #[error("joint '{joint}' value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        joint: String,
        value: f64,
        lower: f64,
        upper: f64,
    },
    #[error("Jacobian buffer is {rows} x {cols}; expected 6 x {expected}")]
    JacobianShape {
        rows: usize,
        cols: usize,
        expected: usize,
    },
}
