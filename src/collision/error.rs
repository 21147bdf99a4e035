/// Why a collision model could not be built.
#[derive(Debug, thiserror::Error)]
pub enum CollisionError {
    /// A mesh hull parry could not build (its vertices span no volume).
    #[error("link '{link}': the convex hull of collision mesh '{filename}' has no volume")]
    Mesh {
        /// The link.
        link: String,
        /// The mesh file.
        filename: String,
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
