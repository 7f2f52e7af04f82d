//! Flying the multirotor from the page: the controller picker's choices, the sticks from the
//! keyboard in manual flight, waypoints typed as text, and a click on the ground plane turned
//! into a waypoint (a ray from the camera through the pointer, cut with z = 0).

use crate::render::OrbitCamera;
use glam::{Vec2, Vec3, Vec4Swizzles};
use rotorlab::models::quadrotor::{ControlMode, MAX_WAYPOINTS, Manual};

/// The controllers a student can pick: mode, its value for `control.mode`, and its name.
pub const CONTROLLERS: [(ControlMode, &str, &str); 3] = [
    (ControlMode::Cascaded, "cascaded", "cascaded PID"),
    (
        ControlMode::Linearized,
        "linearized",
        "paper 002 (feedback-linearized)",
    ),
    (ControlMode::Manual, "manual", "manual sticks"),
];

/// Stick throw of the arrow keys (roll and pitch), rad.
pub const TILT_THROW: f64 = 0.25;
/// Throttle throw of W and S, as a fraction of the weight.
pub const THROTTLE_THROW: f64 = 0.3;
/// Yaw-rate throw of A and D, rad/s.
pub const YAW_THROW: f64 = 1.0;

/// The keys held down that move the sticks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Keys {
    /// Arrow up: pitch nose down (fly forward).
    pub forward: bool,
    /// Arrow down: pitch nose up.
    pub back: bool,
    /// Arrow left: roll left side down.
    pub left: bool,
    /// Arrow right: roll right side down.
    pub right: bool,
    /// W: more thrust.
    pub up: bool,
    /// S: less thrust.
    pub down: bool,
    /// A: yaw counterclockwise seen from above.
    pub yaw_left: bool,
    /// D: yaw clockwise.
    pub yaw_right: bool,
}

impl Keys {
    /// Whether any stick key is held.
    pub fn any(&self) -> bool {
        self.forward
            || self.back
            || self.left
            || self.right
            || self.up
            || self.down
            || self.yaw_left
            || self.yaw_right
    }
}

/// The sticks [throttle, roll, pitch, yaw rate] with `keys` held, around the scenario's `base`
/// sticks (what the panel's sliders set).
pub fn sticks(base: &Manual, keys: Keys) -> [f64; 4] {
    let axis = |plus: bool, minus: bool| f64::from(u8::from(plus)) - f64::from(u8::from(minus));
    [
        (base.thrust + THROTTLE_THROW * axis(keys.up, keys.down)).max(0.0),
        base.roll + TILT_THROW * axis(keys.right, keys.left),
        base.pitch + TILT_THROW * axis(keys.forward, keys.back),
        base.yaw_rate + YAW_THROW * axis(keys.yaw_left, keys.yaw_right),
    ]
}

/// Waypoints as the text field shows them: `x, y, z` in metres, `;` between points.
pub fn waypoints_text(points: &[[f64; 3]]) -> String {
    points
        .iter()
        .map(|p| format!("{}, {}, {}", p[0], p[1], p[2]))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Parses typed waypoints (`x, y, z; x, y, z; …`, metres) into the TOML value of
/// `mission.waypoints`, or says what is wrong with which point.
pub fn parse_waypoints(text: &str) -> Result<String, String> {
    let mut points = Vec::new();
    for (k, part) in text.split(';').map(str::trim).enumerate() {
        if part.is_empty() {
            continue;
        }
        let numbers: Result<Vec<f64>, _> =
            part.split(',').map(|c| c.trim().parse::<f64>()).collect();
        match numbers {
            Ok(v) if v.len() == 3 && v.iter().all(|c| c.is_finite()) => points.push(v),
            _ => {
                return Err(format!(
                    "waypoint {}: \"{part}\" is not three numbers x, y, z in metres",
                    k + 1
                ));
            }
        }
    }
    if points.len() > MAX_WAYPOINTS {
        return Err(format!(
            "{} waypoints: a mission has at most {MAX_WAYPOINTS}",
            points.len()
        ));
    }
    let items: Vec<String> = points
        .iter()
        .map(|v| format!("[{:?}, {:?}, {:?}]", v[0], v[1], v[2]))
        .collect();
    Ok(format!("[{}]", items.join(", ")))
}

/// Where the ray from the camera through the view point `at` (points, inside a view of `size`
/// points) meets the ground z = 0, m; None when it points at the sky.
pub fn ground_point(camera: &OrbitCamera, size: Vec2, at: Vec2) -> Option<Vec3> {
    let inverse = camera.view_proj(size.x / size.y.max(1.0)).inverse();
    let ndc = Vec2::new(2.0 * at.x / size.x - 1.0, 1.0 - 2.0 * at.y / size.y);
    let unproject = |depth: f32| {
        let p = inverse * ndc.extend(depth).extend(1.0);
        p.xyz() / p.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let d = far - near;
    if d.z >= 0.0 {
        return None;
    }
    let s = -near.z / d.z;
    (s > 0.0).then(|| near + s * d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_move_the_sticks_around_the_panels_values() {
        let base = Manual::default();
        assert_eq!(sticks(&base, Keys::default()), [1.0, 0.0, 0.0, 0.0]);
        let keys = Keys {
            forward: true,
            yaw_left: true,
            up: true,
            ..Keys::default()
        };
        assert_eq!(sticks(&base, keys), [1.3, 0.0, 0.25, 1.0]);
        let both = Keys {
            left: true,
            right: true,
            ..Keys::default()
        };
        assert_eq!(sticks(&base, both)[1], 0.0);
    }

    #[test]
    fn typed_waypoints_round_trip_and_bad_ones_are_named() {
        let v = parse_waypoints("0, 0, 1; 2, 0, 1.5;").unwrap();
        assert_eq!(v, "[[0.0, 0.0, 1.0], [2.0, 0.0, 1.5]]");
        assert_eq!(
            waypoints_text(&[[0.0, 0.0, 1.0], [2.0, 0.0, 1.5]]),
            "0, 0, 1; 2, 0, 1.5"
        );
        let e = parse_waypoints("0, 0, 1; 2, x, 1").unwrap_err();
        assert!(e.contains("waypoint 2"), "{e}");
        assert_eq!(parse_waypoints("").unwrap(), "[]");
    }

    #[test]
    fn a_click_at_the_centre_lands_on_the_point_the_camera_looks_at() {
        let mut camera = OrbitCamera::framing(3.0);
        camera.target = Vec3::new(1.0, -2.0, 0.0);
        let size = Vec2::new(800.0, 600.0);
        let p = ground_point(&camera, size, 0.5 * size).unwrap();
        assert!((p - camera.target).length() < 1e-3, "{p}");
        // The top edge of a view looking down at 0.45 rad may see the sky.
        assert!(
            ground_point(&camera, size, Vec2::new(400.0, 0.0)).is_none_or(|p| p.z.abs() < 1e-3)
        );
    }
}
