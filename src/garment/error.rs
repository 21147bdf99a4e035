//! Typed errors of the garment module (GARMENT-MODEL.md section 6).

use thiserror::Error;

/// Everything the garment module can refuse or fail at. Each variant names the
/// offending quantity and its value, so a caller (or the CLI) can print it as is.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GarmentError {
    /// An input value is out of its domain ("eta must be finite and > 0, got -1").
    #[error("{name} must be {requirement}, got {value}")]
    InvalidInput {
        /// Name of the input (e.g. `eta`, `length`).
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What a valid value looks like, as a sentence fragment.
        requirement: &'static str,
    },
    /// The strip is too short to hold the fold loop of this material.
    #[error(
        "strip length {length} m is too short for eta = {eta} m^-3: the fold loop needs at least {needed} m"
    )]
    StripTooShort {
        /// Weight-to-stiffness ratio.
        eta: f64,
        /// Garment length along the folding direction, metres.
        length: f64,
        /// Minimal garment length that holds the loop, metres.
        needed: f64,
    },
    /// A boundary value problem did not converge.
    #[error("{phase}: BVP did not converge at {control_name} = {control} ({reason:?})")]
    NotConverged {
        /// Which state family failed (`folded state`, `phase 1 (lift)`, ...).
        phase: &'static str,
        /// Name of the control variable of that family.
        control_name: &'static str,
        /// Value of the control at which the solve failed.
        control: f64,
        /// Why Newton stopped.
        reason: crate::garment::bvp::StopReason,
    },
    /// A measured loop height that no admissible eta reproduces.
    #[error("no eta in [{eta_lo}, {eta_hi}] m^-3 gives h_m = {h_m} m")]
    NoEtaForHm {
        /// Requested loop height.
        h_m: f64,
        /// Lower end of the searched eta range.
        eta_lo: f64,
        /// Upper end of the searched eta range.
        eta_hi: f64,
    },
    /// The executed fold never brought the upper layer onto the lower layer.
    #[error("displacement: upper layer never touched the lower layer (eta_m = {eta_m})")]
    NoTouch {
        /// Material folded.
        eta_m: f64,
    },
    /// A strip snapped through and where it comes to rest could not be found.
    #[error("displacement: no landing after the snap (eta_m = {eta_m}): {why}")]
    NoLanding {
        /// Material folded.
        eta_m: f64,
        /// What failed, as a sentence.
        why: String,
    },
}

/// Check `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, GarmentError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(GarmentError::InvalidInput {
            name,
            value,
            requirement: "finite and > 0",
        })
    }
}
