//! Link pairs allowed to touch beyond the adjacent links (which are always allowed): the
//! collision matrix of the robot's MoveIt SRDF, each pair with the SRDF's reason.

use crate::robot::{Robot, Srdf};

/// Link pairs (by link index) that never count as colliding, with the reason for each.
#[derive(Debug, Clone, Default)]
pub struct AllowedPairs {
    /// Each allowed pair: (link index, link index, the reason it may touch).
    pub pairs: Vec<(usize, usize, String)>,
}

impl AllowedPairs {
    /// No extra allowed pairs.
    pub fn none() -> AllowedPairs {
        AllowedPairs::default()
    }

    /// The SRDF's collision matrix under MoveIt's rules: `disable_collisions` pairs, and
    /// every pair of a `disable_default_collisions` link that `enable_collisions` does not
    /// name.
    pub fn from_srdf(srdf: &Srdf, robot: &Robot) -> AllowedPairs {
        AllowedPairs {
            pairs: srdf.allowed_link_pairs(robot),
        }
    }
}
