#![allow(dead_code)]
//! Shared helpers of the integration tests.

use fold_plan::robot::Robot;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/clopema.urdf");
pub const ALLOWED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/clopema.allowed.toml");

pub fn clopema() -> Robot {
    Robot::from_urdf_file(URDF).expect("robots/clopema.urdf loads")
}

/// Seeded random configurations inside the joint limits.
pub fn random_configs(robot: &Robot, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (lo, hi) = (robot.lower_limits(), robot.upper_limits());
    (0..n)
        .map(|_| {
            lo.iter()
                .zip(&hi)
                .map(|(a, b)| rng.random_range(*a..*b))
                .collect()
        })
        .collect()
}
