//! Material categories (GARMENT-MODEL.md 5.3): given a range of eta (or a measured h_m
//! with its uncertainty), the path design to use and its predicted worst displacement.
//!
//! Decision: following the published finding, the design is the physics path for the
//! pliable end of the range, made [`PLIABLE_MARGIN`] more pliable still (`eta_t =
//! PLIABLE_MARGIN eta_hi`); the worst case is the largest |d| of that design over
//! `MATERIALS` log-spaced materials spanning the range (ends included).
//!
//! Why the margin (issue 15, docs/garment.md): a design passes a branch point of its own
//! execution in the bend phase, so d jumps at eta_m = eta_t: a material the slightest bit
//! more pliable than the design snaps early and lands centimetres beyond the target, one
//! stiffer lands near the design's prediction. Designed exactly for the pliable end, the
//! range's pliable end is that bifurcation; with the margin every material of the range is
//! stiffer than the design.

use super::displacement::{displacement_detail, log_grid, Design};
use super::error::GarmentError;
use super::folded::estimate_eta;
use super::strip::{check_eta, Strip};
use serde::Serialize;

/// Materials sampled over the range for the worst case.
pub const MATERIALS: usize = 5;

/// How much more pliable than the range's pliable end the design is (a factor on eta).
pub const PLIABLE_MARGIN: f64 = 1.05;

/// The chosen design and its predicted worst-case displacement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignChoice {
    /// Design eta of the physics path to use, m^-3.
    pub eta_t: f64,
    /// Largest |d| over the range, metres.
    pub worst_displacement: f64,
    /// The material of the largest |d|.
    pub worst_material: f64,
    /// The materials of the range on which the design's fold snaps through (passes a
    /// limit point before the layers touch; their d is that of the landed strip, see
    /// [`mod@super::landing`]).
    pub snapped: Vec<f64>,
    /// The snapped materials whose landing was not found: their d is an estimate (see
    /// [`mod@super::displacement`]).
    pub estimated: Vec<f64>,
}

/// Design for a known range [eta_lo, eta_hi] (both finite, > 0, eta_lo <= eta_hi): the
/// physics path for `PLIABLE_MARGIN eta_hi` and its worst |d| over the range.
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
    let eta_t = PLIABLE_MARGIN * eta_hi;
    let mut choice = DesignChoice {
        eta_t,
        worst_displacement: 0.0,
        worst_material: eta_hi,
        snapped: Vec::new(),
        estimated: Vec::new(),
    };
    for eta_m in log_grid(eta_lo, eta_hi, n) {
        let e = displacement_detail(Design::Physics(eta_t), eta_m, strip)?;
        if e.d.abs() > choice.worst_displacement {
            choice.worst_displacement = e.d.abs();
            choice.worst_material = eta_m;
        }
        if e.snapped {
            choice.snapped.push(eta_m);
        }
        if e.d_estimated() {
            choice.estimated.push(eta_m);
        }
    }
    Ok(choice)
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
