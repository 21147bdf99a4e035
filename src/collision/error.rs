use std::path::PathBuf;

/// Why a collision model could not be built.
#[derive(Debug, thiserror::Error)]
pub enum CollisionError {
    /// Mesh collision geometry (not read).
    #[error(
        "link '{link}': mesh collision geometry '{filename}' is not supported (fold-plan reads no mesh files); replace it with box, cylinder, capsule or sphere elements"
    )]
    Mesh {
        /// The link.
        link: String,
        /// The mesh file.
        filename: String,
    },
    /// The allowed-pairs file could not be read.
    #[error("cannot read allowed-pairs file {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The allowed-pairs file is not valid TOML or has an unknown key.
    #[error("allowed-pairs file {origin}: {message}")]
    Parse {
        /// The file or text named.
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// An allowed pair names a link the robot does not have.
    #[error("allowed-pairs file {origin}: pair {index} names link '{link}', which the robot does not have")]
    UnknownLink {
        /// The file or text named.
        origin: String,
        /// The pair, 0-based.
        index: usize,
        /// The link.
        link: String,
    },
    /// An allowed pair without its reason.
    #[error("allowed-pairs file {origin}: pair {index} ('{a}', '{b}') gives no reason; every allowed pair must say why")]
    NoReason {
        /// The file or text named.
        origin: String,
        /// The pair, 0-based.
        index: usize,
        /// Its first link.
        a: String,
        /// Its second link.
        b: String,
    },
    /// An environment object out of range.
    #[error("environment object '{name}': {what}")]
    BadEnvironment {
        /// The name given.
        name: String,
        /// What is wrong and what was expected.
        what: String,
    },
    /// An exception names a link the robot does not have.
    #[error("unknown link '{name}' in a collision exception")]
    UnknownLink2 {
        /// The name given.
        name: String,
    },
    /// An exception names an environment object the model does not have.
    #[error("unknown environment object '{name}' in a collision exception")]
    UnknownObject {
        /// The name given.
        name: String,
    },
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
