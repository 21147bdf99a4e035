//! Typed errors of the manifold module.
use thiserror::Error;

/// A planner parameter was refused; the message says which and why.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamsError {
    /// A parameter is outside its admissible range.
    #[error("{name} = {value} is refused: {reason}")]
    OutOfRange {
        /// Parameter name with its paper symbol, e.g. "rho".
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The rule it breaks, as a sentence.
        reason: &'static str,
    },
}

/// Why a chart could not be created at a point.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ChartError {
    /// The Jacobian at the centre does not have full row rank.
    #[error("the Jacobian at the chart centre is rank deficient (smallest pivot {pivot:e})")]
    Singular {
        /// Smallest |R_ii| of the QR factorisation of J^T.
        pivot: f64,
    },
    /// The centre is not on the manifold.
    #[error("the chart centre is off the manifold (||F|| = {residual:e})")]
    OffManifold {
        /// ||F(centre)||.
        residual: f64,
    },
    /// The constraint has no free directions (codim >= ambient dimension).
    #[error("the manifold has dimension 0 (ambient {ambient}, codim {codim})")]
    NoTangentSpace {
        /// Ambient dimension n.
        ambient: usize,
        /// Number of equations.
        codim: usize,
    },
}
