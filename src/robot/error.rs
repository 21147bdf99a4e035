use std::path::PathBuf;

/// Why a robot model could not be built or queried. Every variant names the offender
/// (file, link, joint, frame or value) and what was expected.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// A joint_limits.yaml is unreadable or wrong.
    #[error("joint limits file {file}: {detail}")]
    BadJointLimits {
        /// The file.
        file: String,
        /// What is wrong, naming the joint and key.
        detail: String,
    },
    /// The URDF file could not be read.
    #[error("cannot read URDF file {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The text is not valid URDF XML.
    #[error("URDF {origin} is not valid URDF XML: {message}")]
    Parse {
        /// The URDF file or text named.
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// A joint names a link that is not defined.
    #[error("URDF {origin}: joint '{joint}' names {role} link '{link}', which is not defined")]
    MissingLink {
        /// The URDF file or text named.
        origin: String,
        /// The joint.
        joint: String,
        /// "parent" or "child".
        role: &'static str,
        /// The link.
        link: String,
    },
    /// Two links share a name.
    #[error("URDF {origin}: link '{link}' is defined twice; link names must be unique")]
    DuplicateLink {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
    },
    /// Two joints share a name.
    #[error("URDF {origin}: joint '{joint}' is defined twice; joint names must be unique")]
    DuplicateJoint {
        /// The URDF file or text named.
        origin: String,
        /// The joint.
        joint: String,
    },
    /// A link is the child of two joints.
    #[error(
        "URDF {origin}: link '{link}' has two parents (joints '{first}' and '{second}'); a URDF must be a tree"
    )]
    TwoParents {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
        /// The first parent joint.
        first: String,
        /// The second parent joint.
        second: String,
    },
    /// The links form a cycle.
    #[error("URDF {origin}: the links form a cycle through '{link}'; a URDF must be a tree")]
    Cycle {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
    },
    /// Not exactly one root link.
    #[error(
        "URDF {origin}: {count} root links ({names}); expected exactly one link without a parent"
    )]
    Roots {
        /// The URDF file or text named.
        origin: String,
        /// How many.
        count: usize,
        /// Their names.
        names: String,
    },
    /// A joint type fold-plan does not model (planar, floating).
    #[error(
        "URDF {origin}: joint '{joint}' has type {kind}, which fold-plan does not support (expected revolute, continuous, prismatic or fixed)"
    )]
    UnsupportedJoint {
        /// The URDF file or text named.
        origin: String,
        /// The joint.
        joint: String,
        /// Its type.
        kind: String,
    },
    /// A mimic joint that cannot be followed: it mimics an unknown, fixed or mimic joint.
    #[error("URDF {origin}: joint '{joint}' mimics '{of}': {what}")]
    Mimic {
        /// The URDF file or text named.
        origin: String,
        /// The joint.
        joint: String,
        /// The joint it mimics.
        of: String,
        /// What is wrong and what was expected.
        what: String,
    },
    /// A collision mesh whose file cannot be found.
    #[error(
        "URDF {origin}: link '{link}': collision mesh '{uri}' not found; looked in: {tried} (add its package's parent folder with --package-path DIR or ROS_PACKAGE_PATH)"
    )]
    MeshNotFound {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
        /// The URI as given.
        uri: String,
        /// The places searched.
        tried: String,
    },
    /// A collision mesh that cannot be used.
    #[error("URDF {origin}: link '{link}': collision mesh '{uri}': {what}")]
    BadMesh {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
        /// The URI as given.
        uri: String,
        /// What is wrong and what was expected.
        what: String,
    },
    /// A joint value out of range (limits, axis).
    #[error("URDF {origin}: joint '{joint}': {what}")]
    BadJoint {
        /// The URDF file or text named.
        origin: String,
        /// The joint.
        joint: String,
        /// What is wrong and what was expected.
        what: String,
    },
    /// A collision element out of range (a box size, a radius).
    #[error("URDF {origin}: link '{link}': {what}")]
    BadGeometry {
        /// The URDF file or text named.
        origin: String,
        /// The link.
        link: String,
        /// What is wrong and what was expected.
        what: String,
    },
    /// A frame name that is not a link of the robot.
    #[error("unknown frame '{name}'; the robot's frames are the links: {known}")]
    UnknownFrame {
        /// The name given.
        name: String,
        /// The names there are.
        known: String,
    },
    /// A joint name that is not an active joint of the robot.
    #[error("unknown joint '{name}'")]
    UnknownJoint {
        /// The name given.
        name: String,
    },
    /// A configuration of the wrong length.
    #[error("expected {expected} joint values (one per active joint), got {got}")]
    JointCount {
        /// How many were expected.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A joint value that is not a number.
    #[error("joint '{joint}' value {value} is not a finite number")]
    NonFinite {
        /// The joint.
        joint: String,
        /// The value given.
        value: f64,
    },
    /// A joint value outside its limits.
    #[error("joint '{joint}' value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        /// The joint.
        joint: String,
        /// The value given.
        value: f64,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A Jacobian buffer of the wrong shape.
    #[error("Jacobian buffer is {rows} x {cols}; expected 6 x {expected}")]
    JacobianShape {
        /// Rows of the buffer.
        rows: usize,
        /// Columns of the buffer.
        cols: usize,
        /// How many were expected.
        expected: usize,
    },
}
