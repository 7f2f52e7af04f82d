//! The twin-rotor parameters of the side panel: keys of the core's table
//! (`rotorlab::models::twin_rotor::PARAMS`, where each key's label, unit and allowed range live)
//! with teaching slider ranges inside those ranges; the panel shows the label and unit from there
//! (a test in `params.rs` checks that every key is in the table and every slider in its range).

use crate::params::{Group, ParamSpec, p};
use rotorlab::models::twin_rotor::Form;
use rotorlab::scenario::Scenario;

/// The TRMS parameters of the panel, by group.
pub const PARAMS: &[ParamSpec] = &[
    p("control.main_voltage", -2.5, 2.5, false, Group::Loops),
    p("control.tail_voltage", -2.5, 2.5, false, Group::Loops),
    p("control.pitch.kp", 0.0, 5.0, false, Group::Loops),
    p("control.pitch.ki", 0.0, 3.0, false, Group::Loops),
    p("control.pitch.kd", 0.0, 12.0, false, Group::Loops),
    p("control.pitch.step", -0.6, 0.6, false, Group::Loops),
    p("control.yaw.kp", 0.0, 10.0, false, Group::Loops),
    p("control.yaw.ki", 0.0, 3.0, false, Group::Loops),
    p("control.yaw.kd", 0.0, 10.0, false, Group::Loops),
    p("control.yaw.step", -1.0, 1.0, false, Group::Loops),
    p("control.decoupling", 0.0, 2.0, false, Group::Loops),
    p("beam.counterweight_mass", 0.01, 0.3, false, Group::Beam),
    p("beam.counterweight_arm", 0.05, 0.4, false, Group::Beam),
    p("beam.pitch_friction", 1e-5, 0.1, true, Group::Beam),
    p("beam.yaw_friction", 1e-5, 0.1, true, Group::Beam),
    p("main.time_constant", 0.05, 3.0, false, Group::Motors),
    p("tail.time_constant", 0.05, 3.0, false, Group::Motors),
    p("main.speed_per_volt", 50.0, 600.0, false, Group::Motors),
    p("tail.speed_per_volt", 50.0, 600.0, false, Group::Motors),
];

/// Whether `key` acts in scenario `s`: the identified form has its own motors and friction
/// (`identified.*`), so the physical form's rotor, motor and pivot-friction keys do nothing there.
pub fn acts(s: &Scenario, key: &str) -> bool {
    let Some(t) = s.twin_rotor() else {
        return true;
    };
    let physical_only = key.starts_with("main.")
        || key.starts_with("tail.")
        || matches!(
            key,
            "beam.pitch_friction" | "beam.yaw_friction" | "beam.yaw_cable"
        );
    !(t.form == Form::Identified && physical_only)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_physical_forms_motor_keys_do_not_act_in_the_identified_form() {
        let physical = Scenario::preset("trms-pid").unwrap();
        let identified = Scenario::preset("trms-rotondo").unwrap();
        assert!(acts(&physical, "main.time_constant"));
        assert!(!acts(&identified, "main.time_constant"));
        assert!(!acts(&identified, "beam.pitch_friction"));
        assert!(acts(&identified, "control.pitch.kp"));
        assert!(acts(&identified, "beam.counterweight_mass"));
    }
}
