//! Named, validated tuning parameters of AtlasRRT (Jaillet and Porta, T-RO 2013).
use super::error::ParamsError;
use serde::{Deserialize, Serialize};

/// Default epsilon: maximum distance between a chart's tangent plane and the manifold.
pub const DEFAULT_EPSILON: f64 = 0.05;
/// Default rho: chart validity radius.
pub const DEFAULT_RHO: f64 = 0.25;
/// Default alpha: maximum angle between a chart and the manifold (pi/8).
pub const DEFAULT_ALPHA: f64 = std::f64::consts::PI / 8.0;
/// Default delta: geodesic step and collision-check resolution.
pub const DEFAULT_DELTA: f64 = 0.05;
/// Default lambda: maximum ratio of geodesic length to straight distance.
pub const DEFAULT_LAMBDA: f64 = 2.0;
/// Default exploration: fraction of samples drawn outside the charts' radius.
pub const DEFAULT_EXPLORATION: f64 = 0.75;

/// AtlasRRT parameters with the symbols of Jaillet and Porta (2013) and OMPL.
///
/// Build with [`AtlasParams::default`] and refine with [`AtlasParams::validate`]
/// (or the checked setters); every rule broken is refused with a sentence.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AtlasParams {
    /// epsilon: maximum distance from the tangent plane point phi(u) to psi(u).
    pub epsilon: f64,
    /// rho: radius of a chart's validity ball in tangent coordinates.
    pub rho: f64,
    /// alpha: maximum angle between the chart's tangent space and the manifold (rad).
    pub alpha: f64,
    /// delta: length of one geodesic step (also the default check resolution).
    pub delta: f64,
    /// lambda: a geodesic may be at most lambda times longer than the straight distance.
    pub lambda: f64,
    /// Exploration in [0, 1): samples are drawn in a ball of radius
    /// rho_s = rho / (1 - exploration)^(1/k), so this fraction lands beyond rho.
    pub exploration: f64,
}

impl Default for AtlasParams {
    fn default() -> Self {
        Self {
            epsilon: DEFAULT_EPSILON,
            rho: DEFAULT_RHO,
            alpha: DEFAULT_ALPHA,
            delta: DEFAULT_DELTA,
            lambda: DEFAULT_LAMBDA,
            exploration: DEFAULT_EXPLORATION,
        }
    }
}

fn refuse(name: &'static str, value: f64, reason: &'static str) -> ParamsError {
    ParamsError::OutOfRange {
        name,
        value,
        reason,
    }
}

impl AtlasParams {
    /// Checks every rule; returns the first one broken.
    pub fn validate(&self) -> Result<(), ParamsError> {
        let finite = |name, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(refuse(name, v, "it must be a finite number."))
            }
        };
        finite("rho", self.rho)?;
        finite("epsilon", self.epsilon)?;
        finite("alpha", self.alpha)?;
        finite("delta", self.delta)?;
        finite("lambda", self.lambda)?;
        finite("exploration", self.exploration)?;
        if self.rho <= 0.0 {
            return Err(refuse("rho", self.rho, "rho must be positive."));
        }
        if self.epsilon <= 0.0 {
            return Err(refuse("epsilon", self.epsilon, "epsilon must be positive."));
        }
        if self.epsilon >= self.rho {
            return Err(refuse(
                "epsilon",
                self.epsilon,
                "epsilon must be smaller than rho.",
            ));
        }
        if !(self.alpha > 0.0 && self.alpha < std::f64::consts::FRAC_PI_2) {
            return Err(refuse(
                "alpha",
                self.alpha,
                "alpha must lie strictly between 0 and pi/2.",
            ));
        }
        if self.delta <= 0.0 {
            return Err(refuse("delta", self.delta, "delta must be positive."));
        }
        if self.lambda <= 1.0 {
            return Err(refuse(
                "lambda",
                self.lambda,
                "lambda must be greater than 1.",
            ));
        }
        if !(0.0..1.0).contains(&self.exploration) {
            return Err(refuse(
                "exploration",
                self.exploration,
                "exploration must lie in [0, 1).",
            ));
        }
        Ok(())
    }

    /// Sampling radius rho_s = rho / (1 - exploration)^(1/k) for a k-dimensional manifold.
    pub fn sampling_radius(&self, k: usize) -> f64 {
        let k = k.max(1) as f64;
        self.rho / (1.0 - self.exploration).powf(1.0 / k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        AtlasParams::default().validate().unwrap();
    }

    #[test]
    fn bad_values_are_refused_with_a_sentence() {
        let cases: Vec<(AtlasParams, &str)> = vec![
            (
                AtlasParams {
                    rho: 0.0,
                    ..Default::default()
                },
                "rho must be positive.",
            ),
            (
                AtlasParams {
                    rho: -1.0,
                    ..Default::default()
                },
                "rho must be positive.",
            ),
            (
                AtlasParams {
                    epsilon: 0.25,
                    ..Default::default()
                },
                "epsilon must be smaller than rho.",
            ),
            (
                AtlasParams {
                    epsilon: 0.3,
                    ..Default::default()
                },
                "epsilon must be smaller than rho.",
            ),
            (
                AtlasParams {
                    alpha: 0.0,
                    ..Default::default()
                },
                "alpha must lie strictly",
            ),
            (
                AtlasParams {
                    alpha: std::f64::consts::FRAC_PI_2,
                    ..Default::default()
                },
                "alpha must lie strictly",
            ),
            (
                AtlasParams {
                    alpha: -0.1,
                    ..Default::default()
                },
                "alpha must lie strictly",
            ),
            (
                AtlasParams {
                    delta: 0.0,
                    ..Default::default()
                },
                "delta must be positive.",
            ),
            (
                AtlasParams {
                    delta: -0.05,
                    ..Default::default()
                },
                "delta must be positive.",
            ),
            (
                AtlasParams {
                    lambda: 1.0,
                    ..Default::default()
                },
                "lambda must be greater",
            ),
            (
                AtlasParams {
                    exploration: 1.0,
                    ..Default::default()
                },
                "exploration must",
            ),
            (
                AtlasParams {
                    rho: f64::NAN,
                    ..Default::default()
                },
                "finite",
            ),
        ];
        for (p, text) in cases {
            let err = p.validate().expect_err("must be refused");
            let msg = err.to_string();
            assert!(msg.contains(text), "{msg:?} should contain {text:?}");
            assert!(msg.ends_with('.'), "{msg:?} is a sentence");
        }
    }

    #[test]
    fn sampling_radius_grows_with_exploration() {
        let p = AtlasParams::default();
        assert!((p.sampling_radius(2) - 0.5).abs() < 1e-12);
        let q = AtlasParams {
            exploration: 0.0,
            ..p
        };
        assert_eq!(q.sampling_radius(3), q.rho);
    }
}
