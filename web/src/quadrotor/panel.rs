//! The multirotor parameters of the side panel: keys of the core's table
//! (`rotorlab::models::quadrotor::PARAMS`, where each key's label, unit and allowed range live)
//! with teaching slider ranges inside those ranges, and which of them act in a scenario (the
//! gains of the controller that is not flying, or a mission's keys without a mission, are
//! hidden).

use crate::params::{Group, ParamSpec, p};
use rotorlab::models::quadrotor::ControlMode;
use rotorlab::scenario::Scenario;

/// The multirotor parameters of the panel, by group.
pub const PARAMS: &[ParamSpec] = &[
    p("control.target.x", -3.0, 3.0, false, Group::Flight),
    p("control.target.y", -3.0, 3.0, false, Group::Flight),
    p("control.target.z", 0.2, 3.0, false, Group::Flight),
    p("control.target.yaw", -3.0, 3.0, false, Group::Flight),
    p("control.step.x", -2.0, 2.0, false, Group::Flight),
    p("control.step.z", -1.0, 1.5, false, Group::Flight),
    p("control.step.yaw", -1.5, 1.5, false, Group::Flight),
    p("control.manual.thrust", 0.0, 2.0, false, Group::Flight),
    p("control.manual.roll", -0.5, 0.5, false, Group::Flight),
    p("control.manual.pitch", -0.5, 0.5, false, Group::Flight),
    p("control.manual.yaw_rate", -3.0, 3.0, false, Group::Flight),
    p(
        "control.cascade.position_kp",
        0.2,
        4.0,
        false,
        Group::Flight,
    ),
    p(
        "control.cascade.velocity_kp",
        0.5,
        8.0,
        false,
        Group::Flight,
    ),
    p(
        "control.cascade.velocity_ki",
        0.0,
        4.0,
        false,
        Group::Flight,
    ),
    p(
        "control.cascade.attitude_kp",
        1.0,
        20.0,
        false,
        Group::Flight,
    ),
    p("control.cascade.rate_kp", 2.0, 60.0, false, Group::Flight),
    p(
        "control.cascade.yaw_rate_kp",
        1.0,
        40.0,
        false,
        Group::Flight,
    ),
    p(
        "control.linearized.altitude_kp",
        0.5,
        30.0,
        false,
        Group::Flight,
    ),
    p(
        "control.linearized.altitude_kd",
        0.2,
        10.0,
        false,
        Group::Flight,
    ),
    p(
        "control.linearized.attitude_kp",
        5.0,
        200.0,
        true,
        Group::Flight,
    ),
    p(
        "control.linearized.attitude_kd",
        1.0,
        30.0,
        false,
        Group::Flight,
    ),
    p("frame.mass", 0.01, 5.0, true, Group::Vehicle),
    p("frame.arm", 0.02, 0.5, true, Group::Vehicle),
    p("rotors.time_constant", 0.002, 0.3, true, Group::Vehicle),
    p("rotors.torque", 1e-11, 1e-5, true, Group::Vehicle),
    p("wind.x", -8.0, 8.0, false, Group::Wind),
    p("wind.y", -8.0, 8.0, false, Group::Wind),
    p("wind.gust_x", -8.0, 8.0, false, Group::Wind),
    p("wind.gust_y", -8.0, 8.0, false, Group::Wind),
    p("wind.gust_start", 0.0, 30.0, false, Group::Wind),
    p("wind.gust_duration", 0.2, 10.0, false, Group::Wind),
    p("wind.turbulence", 0.0, 3.0, false, Group::Wind),
    p("wind.turbulence_time", 0.1, 10.0, true, Group::Wind),
    p("mission.speed", 0.2, 4.0, false, Group::Mission),
    p("mission.radius", 0.05, 1.0, false, Group::Mission),
];

/// Whether `key` acts in scenario `s`: the gains of the controller that flies, the set-point
/// only when no mission replaces it, the mission's keys only on a mission.
pub fn acts(s: &Scenario, key: &str) -> bool {
    let Some(q) = s.quadrotor() else {
        return true;
    };
    let mode = q.control.mode;
    let mission = !q.mission.waypoints.is_empty() && mode != ControlMode::Manual;
    if key.starts_with("control.cascade.") {
        mode != ControlMode::Linearized
    } else if key.starts_with("control.linearized.") {
        mode == ControlMode::Linearized
    } else if key.starts_with("control.manual.") {
        mode == ControlMode::Manual
    } else if key.starts_with("control.target.") || key.starts_with("control.step") {
        mode != ControlMode::Manual && !mission
    } else if key.starts_with("mission.") {
        mission
    } else {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_flying_controllers_keys_act() {
        let hover = Scenario::preset("quad-hover").unwrap();
        assert!(acts(&hover, "control.cascade.rate_kp"));
        assert!(!acts(&hover, "control.linearized.altitude_kp"));
        assert!(acts(&hover, "control.target.z"));
        assert!(!acts(&hover, "mission.speed"));
        let altitude = Scenario::preset("quad-altitude").unwrap();
        assert!(acts(&altitude, "control.linearized.altitude_kp"));
        assert!(!acts(&altitude, "control.cascade.rate_kp"));
        let square = Scenario::preset("quad-square").unwrap();
        assert!(acts(&square, "mission.speed"));
        assert!(!acts(&square, "control.target.x"));
    }
}
