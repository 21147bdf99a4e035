//! Material categories (GARMENT-MODEL.md 5.3): given a range of eta (or a measured h_m
//! with its uncertainty), the path design to use and its predicted worst displacement.
//!
//! Decision: following the published finding, the design is the physics path for the
//! pliable end of the range (`eta_t = eta_hi`); the worst case is the largest |d| of
//! that design over `MATERIALS` log-spaced materials spanning the range (ends included).

use super::displacement::{displacement, log_grid, Design};
use super::error::GarmentError;
use super::folded::estimate_eta;
use super::strip::{check_eta, Strip};
use serde::Serialize;

/// Materials sampled over the range for the worst case.
pub const MATERIALS: usize = 5;

/// The chosen design and its predicted worst-case displacement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignChoice {
    /// Design eta of the physics path to use, m^-3.
    pub eta_t: f64,
    /// Largest |d| over the range, metres.
    pub worst_displacement: f64,
}

/// Design for a known range [eta_lo, eta_hi] (both finite, > 0, eta_lo <= eta_hi).
pub fn design_for_range(
    eta_lo: f64,
    eta_hi: f64,
    strip: &Strip,
) -> Result<DesignChoice, GarmentError> {
    check_eta(eta_lo).map_err(|_| GarmentError::InvalidInput {
        name: "eta_lo",
        value: eta_lo,
        requirement: "finite and > 0",
    })?;
    check_eta(eta_hi).map_err(|_| GarmentError::InvalidInput {
        name: "eta_hi",
        value: eta_hi,
        requirement: "finite and > 0",
    })?;
    if eta_hi < eta_lo {
        return Err(GarmentError::InvalidInput {
            name: "eta_hi",
            value: eta_hi,
            requirement: "at least eta_lo",
        });
    }
    let n = if eta_hi == eta_lo { 1 } else { MATERIALS };
    let mut worst = 0.0f64;
    for eta_m in log_grid(eta_lo, eta_hi, n) {
        let d = displacement(Design::Physics(eta_hi), eta_m, strip)?;
        worst = worst.max(d.abs());
    }
    Ok(DesignChoice {
        eta_t: eta_hi,
        worst_displacement: worst,
    })
}

/// Design from a free fold test: loop height `h_m` +- `dh` (metres) gives the eta range
/// [estimate_eta(h_m + dh), estimate_eta(h_m - dh)].
pub fn design_for_hm(h_m: f64, dh: f64, strip: &Strip) -> Result<DesignChoice, GarmentError> {
    if !(dh.is_finite() && dh >= 0.0 && dh < h_m) {
        return Err(GarmentError::InvalidInput {
            name: "dh",
            value: dh,
            requirement: "finite, >= 0 and smaller than h_m",
        });
    }
    let lo = estimate_eta(h_m + dh, strip)?;
    let hi = estimate_eta(h_m - dh, strip)?;
    design_for_range(lo, hi, strip)
}
