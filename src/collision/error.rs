use std::path::PathBuf;

/// Why a collision model could not be built.
#[derive(Debug, thiserror::Error)]
pub enum CollisionError {
    #[error(
        "link '{link}': mesh collision geometry '{filename}' is not supported (fold-plan reads no mesh files); replace it with box, cylinder, capsule or sphere elements"
    )]
    Mesh { link: String, filename: String },
    #[error("cannot read allowed-pairs file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("allowed-pairs file {origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("allowed-pairs file {origin}: pair {index} names link '{link}', which the robot does not have")]
    UnknownLink {
        origin: String,
        index: usize,
        link: String,
    },
    #[error("allowed-pairs file {origin}: pair {index} ('{a}', '{b}') gives no reason; every allowed pair must say why")]
    NoReason {
        origin: String,
        index: usize,
        a: String,
        b: String,
    },
    #[error("environment object '{name}': {what}")]
    BadEnvironment { name: String, what: String },
    #[error("unknown link '{name}' in a collision exception")]
    UnknownLink2 { name: String },
    #[error("unknown environment object '{name}' in a collision exception")]
    UnknownObject { name: String },
}

/// Why a collision model could not be padded ([`super::CollisionModel::padded`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PaddingError {
    /// The padding is negative or not a number.
    #[error("collision padding {padding} m: expected a finite distance >= 0")]
    BadPadding {
        /// The padding given.
        padding: f64,
    },
    /// A shape kind that cannot be grown.
    #[error("'{body}': its collision shape cannot be padded (boxes, spheres, capsules and cylinders can)")]
    CannotPad {
        /// The link or environment object.
        body: String,
    },
}
