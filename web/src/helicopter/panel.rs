//! The helicopter's parameters in the side panel: keys of the core's table
//! (`rotorlab::models::helicopter::param_table`, where each key's label, unit and allowed range
//! live) with teaching slider ranges inside those ranges; the panel shows the label and unit from
//! there (a test in `params.rs` checks that every key is in the table and every slider in its
//! range). And the per-blade table used to teach unbalance.

use crate::params::{Group, ParamSpec, p};
use rotorlab::models::helicopter::params::InflowMode;
use rotorlab::scenario::{HingeMode, Scenario};

/// The main rotor's inflow models in the panel's picker: the mode, its value of
/// `rotor.aero.inflow`, and the label a student reads.
pub const INFLOW_MODELS: [(InflowMode, &str, &str); 3] = [
    (InflowMode::None, "none", "none (free stream only)"),
    (InflowMode::Uniform, "uniform", "uniform momentum (Glauert)"),
    (
        InflowMode::PittPeters,
        "pitt_peters",
        "Pitt–Peters dynamic inflow",
    ),
];

/// Whether panel key `key` acts on the helicopter of `s`: the air only on rotors with their
/// aerodynamics on, the cyclic only where it moves something (a free feather hinge or a rotor in
/// air). Other models' keys are not the helicopter's to judge.
pub fn acts(s: &Scenario, key: &str) -> bool {
    let Some(h) = s.helicopter() else {
        return true;
    };
    let in_air = h.rotor.aero.enabled || (h.tail_rotor.enabled && h.tail_rotor.aero.enabled);
    if key.starts_with("air.") {
        in_air
    } else if key.starts_with("rotor.swashplate.") {
        h.rotor.aero.enabled || h.rotor.feather.mode == HingeMode::Free
    } else {
        true
    }
}

/// The helicopter's scalar parameters, by group. A preset that lacks a key (a stand has no
/// fuselage mass) simply does not show it.
pub const PARAMS: &[ParamSpec] = &[
    p("rotor.speed.omega_set", 0.0, 60.0, false, Group::Rotor),
    p("rotor.speed.alpha", 0.0, 10.0, false, Group::Rotor),
    p("rotor.hinge_offset", 0.0, 1.0, false, Group::Rotor),
    p("rotor.collective", -0.2, 0.3, false, Group::Rotor),
    p(
        "rotor.swashplate.cyclic_c",
        -0.15,
        0.15,
        false,
        Group::Rotor,
    ),
    p(
        "rotor.swashplate.cyclic_s",
        -0.15,
        0.15,
        false,
        Group::Rotor,
    ),
    p(
        "rotor.swashplate.hhc_amplitude",
        0.0,
        0.05,
        false,
        Group::Rotor,
    ),
    p(
        "rotor.swashplate.hhc_phase",
        -std::f64::consts::PI,
        std::f64::consts::PI,
        false,
        Group::Rotor,
    ),
    p("air.wind_x", -70.0, 20.0, false, Group::Air),
    p("air.wind_y", -30.0, 30.0, false, Group::Air),
    p("air.wind_z", -15.0, 15.0, false, Group::Air),
    p("air.density", 0.5, 1.4, false, Group::Air),
    p("rotor.flap.stiffness", 0.0, 1e6, false, Group::Hinges),
    p("rotor.flap.damping", 0.0, 1e4, false, Group::Hinges),
    p("rotor.lag.stiffness", 0.0, 1e6, false, Group::Hinges),
    p("rotor.lag.damping", 0.0, 2e4, false, Group::Hinges),
    p("fuselage.mass", 100.0, 10_000.0, false, Group::Fuselage),
    p("stand.stiffness_x", 1e4, 1e7, true, Group::Fuselage),
    p("stand.stiffness_y", 1e4, 1e7, true, Group::Fuselage),
    p("stand.damping_x", 0.0, 2e5, false, Group::Fuselage),
    p("stand.damping_y", 0.0, 2e5, false, Group::Fuselage),
    p("rotor.speed.kp", 0.0, 1e7, false, Group::Control),
    p("rotor.speed.ki", 0.0, 1e8, false, Group::Control),
];

/// A column of the per-blade table: the field of `rotor.blades.N.<field>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeColumn {
    /// Field name after `rotor.blades.N.`.
    pub field: &'static str,
    /// Column heading.
    pub label: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Smallest accepted value (the scenario validation has the last word).
    pub min: f64,
    /// Largest accepted value.
    pub max: f64,
    /// Drag speed per pixel.
    pub speed: f64,
}

/// Columns of the blade table.
pub const BLADE_COLUMNS: &[BladeColumn] = &[
    BladeColumn {
        field: "mass",
        label: "mass",
        unit: "kg",
        min: 0.1,
        max: 1000.0,
        speed: 0.05,
    },
    BladeColumn {
        field: "cg_radius",
        label: "CG radius",
        unit: "m",
        min: 0.0,
        max: 20.0,
        speed: 0.005,
    },
    BladeColumn {
        field: "flap0",
        label: "flap₀",
        unit: "rad",
        min: -0.5,
        max: 0.5,
        speed: 0.001,
    },
    BladeColumn {
        field: "lag_damping",
        label: "lag damper",
        unit: "N·m·s/rad",
        min: 0.0,
        max: 1e5,
        speed: 10.0,
    },
];
