//! Multirotor checks against closed forms: the hover speed, the mixer and its inverse, the yaw
//! torque balance, free fall, conservation of momentum, resting on the ground, the
//! feedback-linearized altitude step, and missions.

use super::*;
use crate::analysis::{OperatingPoint, step_metrics};
use crate::integrate::{Rk4, System};
use crate::models::{Model, Simulation};
use crate::scenario::Scenario;
use nalgebra::{DMatrix, Vector3};
use std::f64::consts::PI;

fn hover() -> Scenario {
    Scenario::preset("quad-hover").unwrap()
}

fn params_mut(s: &mut Scenario) -> &mut QuadrotorParams {
    s.quadrotor_mut().unwrap()
}

/// Runs `s` with its own step for `seconds`; returns the model and the final state.
fn run(s: &Scenario, seconds: f64) -> (Quadrotor, Vec<f64>) {
    let mut m = Quadrotor::new(s).unwrap();
    let mut x = m.initial_state();
    let mut rk = Rk4::new(x.len());
    let dt = s.run.dt;
    let steps = (seconds / dt).round() as usize;
    for i in 0..steps {
        rk.step(&mut m, i as f64 * dt, &mut x, dt).unwrap();
        m.project(&mut x);
    }
    (m, x)
}

/// The channel `name` over a whole run of `s`, with the time.
fn history(s: &Scenario, name: &str) -> (Vec<f64>, Vec<f64>) {
    let mut sim = Simulation::new(s).unwrap();
    let col = sim.channel_names().iter().position(|c| c == name).unwrap();
    let mut buf = vec![0.0; sim.channel_names().len()];
    let steps = (s.run.duration / s.run.dt).round() as usize;
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for _ in 0..=steps {
        sim.try_sample(&mut buf).unwrap();
        t.push(sim.time());
        y.push(buf[col]);
        if t.len() <= steps {
            sim.step().unwrap();
        }
    }
    (t, y)
}

#[test]
fn hover_is_an_equilibrium_at_the_hover_speed() {
    let s = hover();
    let p = s.quadrotor().unwrap();
    let mut m = Quadrotor::new(&s).unwrap();
    let expected = (p.frame.mass * 9.81 / (4.0 * p.rotors.thrust)).sqrt();
    assert!((m.hover_speed() - expected).abs() < 1e-9 * expected);
    let x = m.initial_state();
    assert!(x[MOTORS..MOTORS + 4].iter().all(|&w| w == expected));
    let mut dx = vec![0.0; x.len()];
    m.derivative(0.0, &x, &mut dx).unwrap();
    // Thrust equals weight, the drag torques of the two clockwise and two counterclockwise
    // rotors cancel, and the controller commands the speeds it has.
    let worst = dx.iter().fold(0.0_f64, |a, d| a.max(d.abs()));
    assert!(worst < 1e-9, "|ẋ| = {worst:e} at hover: {dx:?}");
    // The shared equilibrium search finds the same speeds.
    let op = crate::analysis::operating_point(&s, OperatingPoint::Equilibrium).unwrap();
    for k in 0..4 {
        assert!((op.state[MOTORS + k] - expected).abs() < 1e-6 * expected);
    }
}

#[test]
fn newton_euler_is_the_engines_free_joint_dynamics() {
    let mut s = hover();
    let p = params_mut(&mut s);
    p.frame.inertia_xx = 1.0e-5;
    p.frame.inertia_yy = 2.0e-5;
    p.frame.inertia_zz = 2.5e-5;
    let mut m = Quadrotor::new(&s).unwrap();
    let mut x = m.initial_state();
    x[ATTITUDE..ATTITUDE + 4].copy_from_slice(&[0.8, 0.3, -0.4, 0.2]);
    m.project(&mut x);
    x[BODY_RATES..BODY_RATES + 3].copy_from_slice(&[3.0, -2.0, 5.0]);
    x[BODY_VELOCITY..BODY_VELOCITY + 3].copy_from_slice(&[1.0, 0.5, -2.0]);
    let (force, moment) = (
        Vector3::new(0.1, -0.2, 0.4),
        Vector3::new(2e-4, -1e-4, 3e-4),
    );
    let (engine, mine) = m.engine_accelerations(&x, &force, &moment);
    for k in 0..6 {
        assert!(
            (engine[k] - mine[k]).abs() < 1e-9 * engine[k].abs().max(1.0),
            "component {k}: engine {} vs {}",
            engine[k],
            mine[k]
        );
    }
}

#[test]
fn the_mixer_inverse_follows_the_closed_form_for_four_six_and_eight_rotors() {
    for n in ROTOR_COUNTS {
        let mut s = hover();
        params_mut(&mut s).rotors.count = n;
        let p = s.quadrotor().unwrap().clone();
        let m = Quadrotor::new(&s).unwrap();
        let (k_eta, k_m, l) = (p.rotors.thrust, p.rotors.torque, p.frame.arm);
        let b = mixer(m.rotors(), k_eta, k_m);
        // Equally spaced hubs: Σ x² = Σ y² = n l²/2, and the four columns are orthogonal, so
        // ω_k² = T/(n k_η) + 2 τx y_k/(n k_η l²) − 2 τy x_k/(n k_η l²) − s_k τz/(n k_m).
        let (t, tau) = (0.3, Vector3::new(2e-4, -1e-4, 5e-5));
        let mut speeds = vec![0.0; n];
        m.mix(t, &tau, &mut speeds);
        let nf = n as f64;
        for (k, r) in m.rotors().iter().enumerate() {
            let w2 = t / (nf * k_eta) + 2.0 * tau.x * r.hub.y / (nf * k_eta * l * l)
                - 2.0 * tau.y * r.hub.x / (nf * k_eta * l * l)
                - r.spin * tau.z / (nf * k_m);
            assert!(
                (speeds[k] * speeds[k] - w2).abs() < 1e-9 * w2,
                "{n} rotors, rotor {k}"
            );
        }
        // And the mixer gives back what was asked for.
        let w2 = DMatrix::from_iterator(n, 1, speeds.iter().map(|w| w * w));
        let u = &b * w2;
        let asked = [t, tau.x, tau.y, tau.z];
        for (a, b) in asked.iter().zip(u.iter()) {
            assert!((a - b).abs() < 1e-9 * a.abs().max(1e-6));
        }
        // Half the rotors turn each way.
        assert_eq!(m.rotors().iter().map(|r| r.spin).sum::<f64>(), 0.0);
    }
}

#[test]
fn a_heading_step_speeds_up_the_rotors_that_turn_against_it() {
    // Positive yaw is counterclockwise seen from above; the airframe feels each motor's
    // reaction, against its rotor's spin, so the clockwise rotors (1 and 3 here) speed up.
    let s = hover();
    let (m, x) = run(&s, 2.05);
    let w_h = m.hover_speed();
    assert_eq!(m.rotors()[0].spin, -1.0);
    assert!(x[MOTORS] > w_h + 1.0 && x[MOTORS + 2] > w_h + 1.0);
    assert!(x[MOTORS + 1] < w_h - 1.0 && x[MOTORS + 3] < w_h - 1.0);
    // The total thrust barely changes: the yaw comes from the torques alone.
    let thrust: f64 = (0..4)
        .map(|k| m.params().rotors.thrust * x[MOTORS + k].powi(2))
        .sum();
    let weight = m.params().frame.mass * 9.81;
    assert!((thrust - weight).abs() < 0.01 * weight);
    // And the airframe has begun to turn counterclockwise.
    assert!(x[BODY_RATES + 2] > 0.05);
}

#[test]
fn motors_off_it_falls_freely() {
    let mut s = hover();
    let p = params_mut(&mut s);
    p.control.mode = ControlMode::Manual;
    p.control.manual.thrust = 0.0;
    p.rotors.speed_max = 1e-9;
    p.initial.hovering = false;
    p.initial.z = 50.0;
    p.initial.vx = 1.5;
    let (_, x) = run(&s, 2.0);
    // z = z₀ − ½ g t², x = v t: no drag acts with the rotors stopped and no body drag.
    assert!((x[POSITION + 2] - (50.0 - 0.5 * 9.81 * 4.0)).abs() < 1e-9);
    assert!((x[POSITION] - 3.0).abs() < 1e-9);
}

#[test]
fn without_gravity_and_motors_momentum_and_angular_momentum_are_conserved() {
    let mut s = hover();
    s.run.gravity = 0.0;
    let p = params_mut(&mut s);
    p.control.mode = ControlMode::Manual;
    p.rotors.speed_max = 1e-9;
    p.initial.hovering = false;
    p.ground.enabled = false;
    p.frame.inertia_xx = 1.0e-5;
    p.frame.inertia_yy = 2.0e-5;
    p.frame.inertia_zz = 2.5e-5;
    p.initial.vx = 0.3;
    p.initial.vz = -0.2;
    let mut m = Quadrotor::new(&s).unwrap();
    let mut x = m.initial_state();
    // Tumbling about all three axes, near the unstable intermediate axis.
    x[BODY_RATES..BODY_RATES + 3].copy_from_slice(&[0.5, 6.0, 0.7]);
    let (l0, h0) = m.momentum(&x);
    let mut rk = Rk4::new(x.len());
    let dt = 1e-4;
    for i in 0..20_000 {
        rk.step(&mut m, i as f64 * dt, &mut x, dt).unwrap();
        m.project(&mut x);
    }
    let (l1, h1) = m.momentum(&x);
    assert!((l1 - l0).norm() < 1e-12 * l0.norm(), "{l0} → {l1}");
    assert!((h1 - h0).norm() < 1e-8 * h0.norm(), "{h0} → {h1}");
    // It did tumble: the body axes moved a long way.
    assert!(Quadrotor::attitude(&x).angle() > 0.5);
}

#[test]
fn on_the_ground_with_motors_off_it_rests_on_its_feet() {
    let mut s = hover();
    let p = params_mut(&mut s);
    p.control.mode = ControlMode::Manual;
    p.control.manual.thrust = 0.0;
    p.rotors.speed_max = 1e-9;
    p.initial.hovering = false;
    p.initial.z = p.frame.leg;
    let (k, leg, weight) = (p.ground.stiffness, p.frame.leg, p.frame.mass * 9.81);
    let (mut m, x) = run(&s, 3.0);
    // Each foot carries a quarter of the weight: it sinks mg/(4k).
    let z = leg - weight / (4.0 * k);
    assert!(
        (x[POSITION + 2] - z).abs() < 1e-6,
        "{} vs {z}",
        x[POSITION + 2]
    );
    let mut out = vec![0.0; m.channel_names().len()];
    m.sample(3.0, &x, &mut out).unwrap();
    let i = m
        .channel_names()
        .iter()
        .position(|c| c == "ground_force")
        .unwrap();
    assert!((out[i] - weight).abs() < 1e-6 * weight);
}

/// The linearized (paper 002) controller on a frame with fast motors, hovering at 1 m.
fn linearized_step() -> (Scenario, f64, f64) {
    let mut s = hover();
    s.run.dt = 2e-4;
    s.run.duration = 8.0;
    let p = params_mut(&mut s);
    p.control.mode = ControlMode::Linearized;
    p.rotors.time_constant = 1e-3;
    p.rotors.speed_max = 2e4;
    p.rotors.drag = 0.0;
    // The feedback linearization cancels gravity and tilt, not the thrust a climbing rotor loses
    // to inflow: the closed form holds without it.
    p.rotors.inflow = 0.0;
    p.control.step = Point {
        z: 0.5,
        ..Point::default()
    };
    p.control.step_time = 1.0;
    let (kp, kd) = (4.0, 2.4);
    p.control.linearized.altitude_kp = kp;
    p.control.linearized.altitude_kd = kd;
    (s, kp, kd)
}

#[test]
fn the_feedback_linearized_altitude_step_is_the_second_order_closed_form() {
    let (s, kp, kd) = linearized_step();
    // z̈ + k_d ż + k_p z = k_p z_ref: ω_n = √k_p, ζ = k_d/(2ω_n).
    let wn: f64 = kp.sqrt();
    let zeta = kd / (2.0 * wn);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let overshoot = 100.0 * (-PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    let peak_time = PI / wd;
    let (t, z) = history(&s, "z");
    let m = step_metrics(&t, &z, 1.0, 1.0, 1.5).unwrap();
    // The 1 ms motor lag (ω_n τ_m = 0.002) is the only departure from the closed form.
    assert!(
        (m.overshoot_percent - overshoot).abs() < 0.01 * overshoot,
        "overshoot {} % vs {overshoot} %",
        m.overshoot_percent
    );
    assert!(
        (m.peak_time - peak_time).abs() < 0.01 * peak_time,
        "peak at {} s vs {peak_time} s after the step",
        m.peak_time
    );
}

#[test]
fn the_linearized_altitude_loop_has_the_closed_form_poles() {
    let (s, kp, kd) = linearized_step();
    let report = crate::analysis::scenario_modes(
        &s,
        OperatingPoint::Equilibrium,
        crate::analysis::Frame::Auto,
    )
    .unwrap();
    let (re, im) = (-kd / 2.0, (kp - kd * kd / 4.0).sqrt());
    let nearest = report
        .modes
        .iter()
        .map(|m| ((m.eigenvalue().re - re).powi(2) + (m.eigenvalue().im.abs() - im).powi(2)).sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!(
        nearest < 0.01 * (re * re + im * im).sqrt(),
        "off by {nearest}"
    );
}

#[test]
fn a_square_mission_reaches_every_waypoint_within_its_radius() {
    let mut s = hover();
    s.run.duration = 30.0;
    let p = params_mut(&mut s);
    p.control.step = Point::default();
    p.mission.waypoints = vec![
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [0.0, 1.0, 1.5],
        [0.0, 0.0, 1.0],
    ];
    p.mission.radius = 0.1;
    p.mission.speed = 0.8;
    let waypoints = p.mission.waypoints.clone();
    let radius = p.mission.radius;
    let mut sim = Simulation::new(&s).unwrap();
    let names = sim.channel_names().to_vec();
    let col = |c: &str| names.iter().position(|n| n == c).unwrap();
    let (ix, iy, iz, inext) = (col("x"), col("y"), col("z"), col("next_waypoint"));
    let mut buf = vec![0.0; names.len()];
    let mut closest = vec![f64::INFINITY; waypoints.len()];
    let steps = (s.run.duration / s.run.dt).round() as usize;
    for _ in 0..steps {
        sim.step().unwrap();
        sim.try_sample(&mut buf).unwrap();
        for (c, w) in closest.iter_mut().zip(&waypoints) {
            let d = mission::distance(&[buf[ix], buf[iy], buf[iz]], w);
            *c = c.min(d);
        }
    }
    for (k, c) in closest.iter().enumerate() {
        assert!(*c <= radius, "waypoint {} missed by {c} m", k + 1);
    }
    // The mission is over: the guide stands on the last waypoint.
    assert_eq!(buf[inext] as usize, waypoints.len() + 1);
}

#[test]
fn bad_frames_and_missions_are_refused_by_name() {
    type Breaker = fn(&mut QuadrotorParams);
    let cases: [(&str, Breaker); 5] = [
        ("rotors.count", |p| p.rotors.count = 5),
        ("frame.inertia_zz", |p| p.frame.inertia_zz = 1.0),
        ("rotors.speed_min", |p| p.rotors.speed_min = 3000.0),
        ("initial.z", |p| p.initial.z = 0.0),
        ("mission.waypoints", |p| {
            p.mission.waypoints = vec![[0.0, 0.0, 1.0]; MAX_WAYPOINTS + 1]
        }),
    ];
    for (key, break_it) in cases {
        let mut s = hover();
        break_it(params_mut(&mut s));
        let e = Quadrotor::new(&s).unwrap_err().to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
    let e = Quadrotor::new(&{
        let mut s = hover();
        params_mut(&mut s).mission.waypoints = vec![[0.0, 0.0, -1.0]];
        s
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("mission.waypoints"), "{e}");
}

#[test]
fn every_schema_number_has_a_parameter_table_entry_and_back() {
    let tree = toml::Value::try_from(QuadrotorParams::default()).unwrap();
    let mut keys = Vec::new();
    fn walk(prefix: &str, v: &toml::Value, keys: &mut Vec<String>) {
        match v {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    let key = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&key, v, keys);
                }
            }
            toml::Value::Float(_) | toml::Value::Integer(_) => keys.push(prefix.to_string()),
            _ => {}
        }
    }
    walk("", &tree, &mut keys);
    for k in &keys {
        assert!(PARAMS.iter().any(|p| p.key == k), "{k} has no table entry");
    }
    for p in PARAMS {
        assert!(
            keys.iter().any(|k| k == p.key),
            "{} is not in the schema",
            p.key
        );
    }
}

#[test]
fn every_table_key_is_checked_against_its_range() {
    for p in PARAMS {
        let mut s = hover();
        let outside = p.max * 1.01 + 1.0;
        let text = if p.key == "rotors.count" {
            "9".to_string()
        } else if p.key == "wind.seed" {
            "4294967296".to_string()
        } else {
            outside.to_string()
        };
        s.set(p.key, &text).unwrap();
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains(p.key), "{}: {e}", p.key);
    }
}

#[test]
fn turbulence_is_the_same_for_the_same_seed_and_rides_on_the_steady_wind() {
    let mut s = Scenario::preset("quad-square").unwrap();
    s.run.duration = 3.0;
    let p = params_mut(&mut s);
    p.wind.x = 2.0;
    p.wind.turbulence = 1.0;
    p.wind.turbulence_time = 0.5;
    let (_, a) = history(&s, "wind_x");
    let (_, b) = history(&s, "wind_x");
    assert_eq!(a, b, "the same seed gives the same run");
    params_mut(&mut s).wind.seed = 2;
    let (_, c) = history(&s, "wind_x");
    assert_ne!(a, c, "another seed, other gusts");
    // Starts calm (the turbulence states start at 0), then wanders about the steady 2 m/s.
    assert_eq!(a[0], 2.0);
    let spread = a.iter().fold(0.0_f64, |m, w| m.max((w - 2.0).abs()));
    assert!(
        spread > 0.1 && spread < 6.0,
        "turbulence of σ = 1 m/s: spread {spread}"
    );
    // Without turbulence the wind channel is the steady wind alone.
    params_mut(&mut s).wind.turbulence = 0.0;
    let (_, d) = history(&s, "wind_x");
    assert!(d.iter().all(|&w| w == 2.0));
}

#[test]
fn the_hexarotor_hovers_and_turns_with_its_clockwise_rotors() {
    let s = Scenario::preset("hexa-hover").unwrap();
    let (m, x) = run(&s, 2.05);
    assert_eq!(m.rotors().len(), 6);
    let w_h = m.hover_speed();
    let expected = (0.75 * 9.81 / (6.0 * 5.57e-6_f64)).sqrt();
    assert!((w_h - expected).abs() < 1e-9 * expected);
    // The three clockwise rotors (1, 3, 5) share the yaw: they speed up, the others slow down.
    for (k, r) in m.rotors().iter().enumerate() {
        let dw = x[MOTORS + k] - w_h;
        if r.spin < 0.0 {
            assert!(dw > 0.0, "rotor {} (clockwise) {dw}", k + 1);
        }
    }
}

#[test]
fn in_an_updraft_it_hovers_on_less_speed_by_the_inflow_and_drag_closed_form() {
    // Hovering still in an updraft w: the hub's axial air velocity is −w, so each rotor gives
    // k_η ω² + k_z ω w, and the body drag K3 w lifts too: n (k_η ω² + k_z ω w) = m g − K3 w.
    let mut s = Scenario::preset("quad-square").unwrap();
    let w = 1.5;
    let p = params_mut(&mut s);
    p.wind.z = w;
    p.mission.waypoints.clear();
    p.initial.z = 1.5;
    p.initial.hovering = true;
    p.control.target.z = 1.5;
    let (m, g) = (p.frame.mass, 9.81);
    let (k_eta, k_z, k3, n) = (p.rotors.thrust, p.rotors.inflow, p.drag.z, 4.0);
    let c = (m * g - k3 * w) / n;
    let expected = (-k_z * w + ((k_z * w).powi(2) + 4.0 * k_eta * c).sqrt()) / (2.0 * k_eta);
    // Flown there: the climb loop's integral finds the thrust (the slowest pole is a few
    // seconds; 60 s settles it far below the tolerance).
    let (_, x) = run(&s, 60.0);
    for k in 0..4 {
        let speed = x[MOTORS + k];
        assert!(
            (speed - expected).abs() < 1e-6 * expected,
            "{speed} vs {expected}"
        );
    }
    assert!((x[POSITION + 2] - 1.5).abs() < 1e-6, "it holds its height");
    // Newton does not reach it from the still-air hover; the shared equilibrium search then
    // flies the rig to where it settles and starts again there.
    let op = crate::analysis::operating_point(&s, OperatingPoint::Equilibrium).unwrap();
    for k in 0..4 {
        let speed = op.state[MOTORS + k];
        assert!(
            (speed - expected).abs() < 1e-9 * expected,
            "{speed} vs {expected}"
        );
    }
    // Less than in still air.
    assert!(expected < Quadrotor::new(&s).unwrap().hover_speed() - 1.0);
}
