//! Rotor aerodynamics that knows nothing of any model: airfoil coefficients over the whole
//! circle, blade-element loads of one section, station layouts along a span, and momentum inflow.
//!
//! A model turns its blade motion into the relative air velocity at each station (section axes),
//! calls [`section_load`] and applies the result to its bodies; it integrates the induced velocity
//! with [`uniform_inflow_rate`] or the three Pitt–Peters states with [`pitt_peters_rate`].
//!
//! # Section axes
//! x along the span (outward), y toward the leading edge, z normal to both (up for a blade at zero
//! pitch on a rotor turning counterclockwise about +z). The angle of attack is
//! α = atan2(w_z, −w_y) + δθ for a relative air velocity w (air minus section) and an extra
//! nose-up pitch δθ of the chord about x. Lift is normal to the in-plane flow (w_y, w_z), drag along
//! it, and the pitching moment acts about x at the quarter chord (on the span axis), positive nose up.
//! The span-wise component w_x carries no load (independence of sweep).
//!
//! # Notation
//! | symbol | meaning | unit |
//! |---|---|---|
//! | ρ | air density | kg/m³ |
//! | c | chord | m |
//! | U | in-plane speed √(w_y² + w_z²) | m/s |
//! | C_L, C_D, C_M | lift, drag, quarter-chord moment coefficients | – |
//! | a | lift-curve slope of the thin airfoil | 1/rad |
//! | v_i | induced velocity through the disc, along −shaft | m/s |
//! | R, A = πR² | rotor radius, disc area | m, m² |

mod airfoil;
pub(crate) mod angle;
mod element;
mod inflow;
mod momentum;
pub mod naca23012;
mod pitt_peters;

pub use airfoil::{Airfoil, Coefficients, Polar};
pub use element::{
    BladeLoad, BladeStation, SectionLoad, Station, blade_load, section_load, stations,
};
pub use inflow::{DiscFlow, UNIFORM_APPARENT_MASS, momentum_inflow, uniform_inflow_rate};
pub use momentum::{MomentumTheory, momentum_theory};
pub use pitt_peters::{
    DiscLoads, GRADIENT_APPARENT_MASS, PittPetersInflow, WakeSkew, pitt_peters_rate,
};

#[cfg(test)]
mod tests;
