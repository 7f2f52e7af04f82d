//! Linear analysis of RotorLab models: linearization in control notation, modes with labels,
//! root loci, multi-blade (Coleman) coordinates and Floquet analysis of periodic systems.
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | x, δx | state, tangent deviation | SI (m, rad, m/s, rad/s) |
//! | u, y | inputs, outputs | N·m, N, rad; sensor units |
//! | A, B, C, D | ẋ = A x + B u, y = C x + D u | mixed |
//! | λ = σ + iω | eigenvalue / Floquet exponent | 1/s, rad/s |
//! | ζ | damping ratio −σ/\|λ\| | – |
//! | Ω | rotor speed | rad/s |
//! | ψ | blade-0 azimuth | rad |
//! | μ | Floquet multiplier | – |

mod assignment;
mod eigen;
mod error;
mod floquet;
mod linear_model;
mod linearize;
mod locus;
mod mbc;
mod modes;
mod parallel;
mod step_limit;
mod step_response;
mod studies;
mod trim;

pub use crate::models::helicopter::{blade_count, hub_azimuth_tangent};
pub use crate::models::{BladeDof, DofInfo, DofRole, MbcDof, MbcKind};
pub use assignment::min_cost_assignment;
pub use eigen::{C64, EigenDecomposition, eigen_decomposition, eigenvalues};
pub use error::AnalysisError;
pub use floquet::{FloquetMode, FloquetOptions, FloquetResult, Verdict, floquet, floquet_magnus};
pub use linear_model::LinearModel;
pub use linearize::{
    Equilibrium, EquilibriumOptions, Linearizable, LinearizeOptions, check_state, find_equilibrium,
    linearize, simulate_to, state_jacobian,
};
pub use locus::{LocusModel, LocusPoint, LocusSweep, MAX_SWEEP_POINTS, Spacing, SweepSpec};
pub use mbc::{MbcTransform, mbc_label};
pub use modes::{
    Mode, ModeNames, least_stable, mode_names, modes_from_eigen, modes_from_eigen_in, modes_of,
    participation, pattern_name,
};
pub use step_limit::{
    RK4_STABLE_STEP_TIMES_RATE, StepLimit, explain_stop, step_limit, step_size_cause, stop_message,
};
pub use step_response::{SETTLING_BAND, StepError, StepMetrics, step_metrics};
pub use studies::{
    CampbellData, Frame, LocusSweepBox, ModesReport, OMEGA_KEY, Operating, OperatingPoint,
    SliceableSweep, StabilityPoint, apply_settings, campbell, campbell_sweeps, linearize_scenario,
    operating_point, scenario_floquet, scenario_locus, scenario_modes, stability,
};
pub use trim::{TRIM_CONTROLS, TrimJob, TrimOptions, TrimResult, trim_rotor};

#[cfg(test)]
mod floquet_tests;
#[cfg(test)]
mod helicopter_tests;
#[cfg(test)]
mod linearize_tests;
#[cfg(test)]
mod mbc_tests;
#[cfg(test)]
mod test_systems;
