//! The error type shared by every analysis in this module.

use crate::integrate::{IntegrationError, SystemError};

/// Why an analysis could not produce a result. Every variant names the offending quantity.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// A component of the operating point (state or input) is NaN or infinite.
    #[error("operating point component {component} = {value} is not finite")]
    NonFiniteOperatingPoint {
        /// Name of the state or input component.
        component: String,
        /// The value found.
        value: f64,
    },
    /// A finite-difference derivative came out NaN or infinite.
    #[error("the derivative with respect to {column} is not finite (row {row})")]
    NonFiniteJacobian {
        /// Name of the perturbed state or input.
        column: String,
        /// Name of the output or state-rate component that went non-finite.
        row: String,
    },
    /// A matrix handed to an analysis contains NaN or infinite entries.
    #[error("matrix {name} has a non-finite entry at ({row}, {col})")]
    NonFiniteMatrix {
        /// Which matrix (A, monodromy, …).
        name: &'static str,
        /// Row index.
        row: usize,
        /// Column index.
        col: usize,
    },
    /// The model's derivative failed.
    #[error("the system failed: {0}")]
    System(#[from] SystemError),
    /// Integration of the model failed (Floquet, simulation to an operating point).
    #[error("integration failed: {0}")]
    Integration(#[from] IntegrationError),
    /// The real Schur iteration did not converge.
    #[error("the eigenvalue iteration did not converge for a {dim}x{dim} matrix")]
    EigenNotConverged {
        /// Matrix dimension.
        dim: usize,
    },
    /// A numeric parameter of the analysis is outside its allowed range.
    #[error("{name} = {} is outside the allowed range {range}", crate::scenario::readable(*value))]
    OutOfRange {
        /// Parameter name, e.g. "steps" or "from".
        name: String,
        /// The value given.
        value: f64,
        /// The allowed range, written out.
        range: String,
    },
    /// A sweep was asked for with no steps.
    #[error("the sweep over {param} has no steps (steps must be at least 1)")]
    EmptySweep {
        /// The swept parameter.
        param: String,
    },
    /// The Newton solve for an equilibrium did not reach its tolerance.
    #[error(
        "the equilibrium Newton solve did not converge: residual {residual:e} after {iterations} iterations (tolerance {tolerance:e})"
    )]
    EquilibriumNotFound {
        /// Norm of the tangent state rate at the last iterate, SI units of the state rate.
        residual: f64,
        /// Iterations done.
        iterations: usize,
        /// The requested tolerance.
        tolerance: f64,
    },
    /// Sizes of vectors or matrices do not agree.
    #[error("{what}: expected length {expected}, got {got}")]
    DimensionMismatch {
        /// What was being sized.
        what: String,
        /// Expected length.
        expected: usize,
        /// Length found.
        got: usize,
    },
    /// The model cannot be analyzed the way asked (e.g. MBC with fewer than 3 blades).
    #[error("{0}")]
    Unsupported(String),
    /// Building the model from a scenario failed (unknown key, invalid value, …).
    #[error("scenario: {0}")]
    Scenario(String),
}
