//! Scenarios: the serde schema of a RotorLab run, its validation, dotted-key editing and the
//! embedded presets.
//!
//! A scenario is one TOML document (`deny_unknown_fields` everywhere): `name`, `description`,
//! `[run]` and exactly one model section, `[helicopter]` (schema in
//! [`crate::models::helicopter::params`]; the tables below: `fuselage`, `stand`,
//! `rotor`, `tail_rotor`) or `[twin_rotor]` (its keys are in
//! [`crate::models::twin_rotor`]'s parameter table). Keys are written relative to the model
//! section (`rotor.lag.damping`); the full form (`helicopter.rotor.lag.damping`) works too. A
//! document in the layout before model sections (the helicopter's tables at the top, with
//! `model = "helicopter"`) is read as the helicopter. Every section has a
//! default (the balanced paper-000 helicopter with the tail rotor off), so a file states what it
//! changes; [`Scenario::to_toml`] writes every field. [`Scenario::set`] edits any parameter by
//! dotted key (`rotor.speed.omega_set`, `rotor.blades.2.mass`: blades are numbered from 1),
//! [`Scenario::validate`] checks every number against the range below and names the key, the
//! value and the range on failure (NaN fails every range).
//!
//! # Conventions
//! World: z up, gravity `run.gravity` along −z. Fuselage axes: origin at the CG, x forward,
//! y left, z up. Main rotor: shaft along fuselage +z at `rotor.hub_height` above the CG,
//! turning counterclockwise seen from above. Tail rotor: shaft along fuselage +y at
//! (`x`, `y`, `z`). Blade axes: x along the span from the feather hinge, y toward the leading
//! edge, z up. Flap β positive up, lag ζ positive back (against the rotation), feather θ
//! positive nose up. A hinge with `mode = "locked"` is a fixed joint at its initial angle
//! (flap0 / lag0 / pitch): "lag off" in the papers.
//!
//! # Parameters
//! Each model's numeric keys, with unit, range and meaning, are in its parameter table, the one
//! place they are spelled ([`crate::models::helicopter::param_table`],
//! [`crate::models::twin_rotor::PARAMS`]; `rotorlab params helicopter` prints one), and
//! validation checks them there. The envelope and the keys that are not numbers:
//!
//! | key | unit | range | meaning |
//! |---|---|---|---|
//! | `run.duration` | s | (0, 1e6] | simulated time |
//! | `run.dt` | s | [1e-6, 0.1] | RK4 step / output interval |
//! | `run.integrator` | – | `rk4`, `dopri5` | integrator |
//! | `run.rtol`, `run.atol` | –, state units | [1e-14, 0.1], [1e-16, 1] | Dormand–Prince tolerances |
//! | `run.gravity` | m/s² | [0, 100] | gravity along −z |
//! | `fuselage.mount` | – | `free`, `fixed`, `gear`, `stand` | attachment to the inertial frame |
//! | `fuselage.hold.AXIS.enabled` | – | bool | PID hold on that axis |
//! | `rotor.{flap,lag,feather}.mode` | – | `free`, `locked` | hinge DOF or fixed |
//! | `rotor.speed.mode` | – | `ramp`, `constant` | Ω_ref = min(Ω0 + αt, Ωset) or Ωset |
//! | `tail_rotor.enabled` | – | bool | build the tail rotor |
//! | `tail_rotor.{flap,feather}.mode`, `tail_rotor.speed.mode` | – | as the main rotor's | |
//!
//! The rules between keys are in the models' `validate`: principal inertias obey the triangle
//! inequality, stops lie in order and act (a stop stiffness > 0), the stand's masses exceed the
//! hub's, a free feather hinge has a pitch link, δ3 needs free flap and feather hinges, a blade's
//! CG lies inside its length, a stand carries no tail rotor.

mod error;
mod keys;
pub use keys::{clip, clip_to};
mod param_table;
mod presets;
mod schema;
mod validate;

pub use error::{ScenarioError, readable};
pub use param_table::ParamInfo;
pub use param_table::number_at;
pub(crate) use param_table::{check_given, check_table, param_info};
pub use presets::{preset_names, preset_source};
// The helicopter's section lives with its model; its types are re-exported here, where they
// have always been found.
pub use crate::models::helicopter::params::{
    Blade, BladeOverride, Fuselage, Gear, GearAxis, HelicopterParams, Hinge, HingeMode, Hold,
    HoldAxis, MAX_BLADES, Mount, ResolvedBlade, Rotor, Speed, SpeedMode, Stand, TailRotor,
};
pub use schema::{
    IntegratorKind, ModelKind, ModelParams, Run, Scenario, ScenarioFile, TimelineEntry,
};
pub(crate) use validate::inconsistent;
pub use validate::{MAX_RUN_STEPS, MAX_TIMELINE};

#[cfg(test)]
mod tests;

/// Shorthands for the tests, which know their scenario is a helicopter.
#[cfg(test)]
pub(crate) mod test_support {
    use super::{HelicopterParams, Scenario};

    /// The helicopter section of a helicopter scenario.
    pub(crate) fn heli(s: &Scenario) -> &HelicopterParams {
        s.helicopter().expect("a helicopter scenario")
    }

    /// The helicopter section, mutably.
    pub(crate) fn heli_mut(s: &mut Scenario) -> &mut HelicopterParams {
        s.helicopter_mut().expect("a helicopter scenario")
    }
}
