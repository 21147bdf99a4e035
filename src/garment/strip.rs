//! The garment as a strip: its dimensions along the folding direction.

use super::error::{positive, GarmentError};
use serde::{Deserialize, Serialize};

/// Default thickness (GARMENT-MODEL.md 4.1: "h = 1 mm is a fine default").
pub const DEFAULT_THICKNESS: f64 = 1e-3;

/// A rectangular garment seen along the folding direction.
///
/// `length` is the **whole garment length** along the folding direction; every fold in
/// this module folds it in the middle, so the moving part has length `L = length / 2`
/// (see [`Strip::moving_length`]). The towel of the paper is `length = 0.59` m,
/// `L = 0.295` m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Strip {
    /// Garment length along the folding direction, metres (> 0).
    pub length: f64,
    /// Width along the folding line, metres (> 0). Enters only through eta.
    pub width: f64,
    /// Thickness h, metres (>= 0, at most 1/20 of the length).
    pub thickness: f64,
}

impl Strip {
    /// Validated constructor: length and width finite and > 0, thickness finite,
    /// >= 0 and at most `length / 20` ("much smaller than the length").
    pub fn new(length: f64, width: f64, thickness: f64) -> Result<Self, GarmentError> {
        positive("length", length)?;
        positive("width", width)?;
        if !(thickness.is_finite() && thickness >= 0.0) {
            return Err(GarmentError::InvalidInput {
                name: "thickness",
                value: thickness,
                requirement: "finite and >= 0",
            });
        }
        if thickness > length / 20.0 {
            return Err(GarmentError::InvalidInput {
                name: "thickness",
                value: thickness,
                requirement: "much smaller than the length (at most length / 20)",
            });
        }
        Ok(Self {
            length,
            width,
            thickness,
        })
    }

    /// Re-check a strip built with a struct literal.
    pub fn validate(&self) -> Result<(), GarmentError> {
        Self::new(self.length, self.width, self.thickness).map(|_| ())
    }

    /// Length of the moving part, `L = length / 2` (fold in the middle).
    pub fn moving_length(&self) -> f64 {
        0.5 * self.length
    }
}

/// Check eta is finite and > 0.
pub fn check_eta(eta: f64) -> Result<f64, GarmentError> {
    positive("eta", eta)
}
