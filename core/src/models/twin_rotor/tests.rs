//! TRMS checks against closed forms: the rest angle, the pendulum frequency, the static pitch
//! against voltage, conservation of yaw momentum, and the parameter table against the schema.

use super::*;
use crate::analysis::{Frame, OperatingPoint, linearize, linearize_scenario, scenario_modes};
use crate::integrate::{Rk4, System};
use crate::models::Model;
use crate::scenario::{Scenario, number_at};
use std::f64::consts::PI;

fn trms() -> Scenario {
    Scenario::preset("trms").unwrap()
}

fn params_mut(s: &mut Scenario) -> &mut TwinRotorParams {
    s.twin_rotor_mut().unwrap()
}

fn run(s: &Scenario, seconds: f64) -> (TwinRotor, Vec<f64>) {
    let mut m = TwinRotor::new(s).unwrap();
    let mut x = m.initial_state();
    let mut rk = Rk4::new(x.len());
    let dt = s.run.dt;
    let steps = (seconds / dt).round() as usize;
    for i in 0..steps {
        rk.step(&mut m, i as f64 * dt, &mut x, dt).unwrap();
    }
    (m, x)
}

#[test]
fn beam_coefficients_follow_the_feedback_formulas() {
    let s = trms();
    let b = &s.twin_rotor().unwrap().beam;
    let k = BeamCoefficients::of(s.twin_rotor().unwrap());
    let a = (b.tail_beam_mass / 2.0 + b.tail_motor_mass + b.tail_shield_mass) * b.tail_arm;
    let bb = (b.main_beam_mass / 2.0 + b.main_motor_mass + b.main_shield_mass) * b.main_arm;
    let c = b.counterweight_rod_mass * b.counterweight_rod / 2.0
        + b.counterweight_mass * b.counterweight_arm;
    assert!((k.a - a).abs() < 1e-15 && (k.b - bb).abs() < 1e-15 && (k.c - c).abs() < 1e-15);
    // UPV numbers by hand: A = (0.0075 + 0.11 + 0.09)·0.282, B = (0.007 + 0.1255 + 0.15)·0.228.
    assert!((k.a - 0.058_515).abs() < 1e-9, "{}", k.a);
    assert!((k.b - 0.064_41).abs() < 1e-9, "{}", k.b);
    assert!((k.c - (0.022 * 0.13 + 0.068 * 0.23)).abs() < 1e-12);
    // J_h at 0 is E + F, at 90° D + F.
    assert!((k.jh(0.0) - (k.e + k.f)).abs() < 1e-15);
    assert!((k.jh(PI / 2.0) - (k.d + k.f)).abs() < 1e-15);
}

#[test]
fn beam_comes_to_rest_at_atan_a_minus_b_over_c() {
    let s = trms();
    let k = BeamCoefficients::of(s.twin_rotor().unwrap());
    let rest = ((k.a - k.b) / k.c).atan();
    assert!((k.rest_pitch() - rest).abs() < 1e-15);
    // About −17.7° for the UPV set.
    assert!(
        (rest.to_degrees() + 17.7).abs() < 0.1,
        "{}",
        rest.to_degrees()
    );
    // The pendulum is lightly damped (σ = k_v/2J ≈ 0.01/s): with more pivot friction it
    // settles in a test's time.
    let mut s = s;
    params_mut(&mut s).beam.pitch_friction = 0.05;
    let (_, x) = run(&s, 40.0);
    assert!((x[PITCH] - rest).abs() < 1e-4, "{} vs {rest}", x[PITCH]);
    // Newton finds the same equilibrium.
    let op = crate::analysis::operating_point(&s, OperatingPoint::Equilibrium).unwrap();
    assert!((op.state[PITCH] - rest).abs() < 1e-9, "{}", op.state[PITCH]);
}

#[test]
fn small_oscillation_about_rest_matches_the_pendulum_closed_form() {
    // (J_v + J_t) δα̈ = −g √((A−B)² + C²) δα − k_v δα̇: λ = −σ ± iω_d with
    // σ = k_v / 2J, ω_n² = gR/J.
    let mut s = trms();
    let p = params_mut(&mut s);
    let k = BeamCoefficients::of(p);
    p.initial.pitch = k.rest_pitch();
    let j = k.jv + p.tail.spin_inertia;
    let g = 9.81;
    let r = ((k.a - k.b).powi(2) + k.c.powi(2)).sqrt();
    let wn2 = g * r / j;
    let sigma = p.beam.pitch_friction / (2.0 * j);
    let wd = (wn2 - sigma * sigma).sqrt();
    let report = scenario_modes(&s, OperatingPoint::Equilibrium, Frame::Auto).unwrap();
    let pitch = report
        .modes
        .iter()
        .find(|m| m.label.contains("pitch"))
        .expect("a pitch mode");
    assert!(
        (pitch.freq_rad_s - wd).abs() < 1e-6 * wd,
        "{} vs {wd}",
        pitch.freq_rad_s
    );
    assert!(
        (pitch.re + sigma).abs() < 1e-6 * wd,
        "{} vs {}",
        pitch.re,
        -sigma
    );
}

#[test]
fn static_pitch_against_main_voltage_follows_the_moment_balance() {
    // At rest with voltage u: ω = k_ω u, F = k_f ω², and l_m F + g[(A−B) cos α − C sin α] = 0,
    // i.e. sin(α0 − α) = −l_m F / (gR) with tan α0 = (A − B)/C.
    for u in [0.5, 1.0, 1.5, 2.0] {
        // No rotor drag: no reaction torque, so the beam does not turn in yaw and no
        // gyroscopic or centrifugal moment shifts the balance.
        let mut s = trms();
        let p = params_mut(&mut s);
        p.main.drag_forward = 0.0;
        p.control.main_voltage = u;
        let k = BeamCoefficients::of(p);
        let w = p.main.speed_per_volt * u;
        let f = p.main.thrust_forward * w * w;
        let g = 9.81;
        let r = ((k.a - k.b).powi(2) + k.c.powi(2)).sqrt();
        let alpha = k.rest_pitch() + (p.beam.main_arm * f / (g * r)).asin();
        let op = crate::analysis::operating_point(&s, OperatingPoint::Equilibrium).unwrap();
        assert!(
            (op.state[PITCH] - alpha).abs() < 1e-8,
            "u = {u}: {} vs {alpha}",
            op.state[PITCH]
        );
        assert!((op.state[MAIN_SPEED] - w).abs() < 1e-6 * w);
    }
}

#[test]
fn yaw_momentum_is_conserved_with_thrust_drag_and_friction_off() {
    // Only internal torques act about the vertical: the main motor spinning up turns the beam
    // the other way, and S_h = J_h α̇h + J_m (ω_m + α̇h cos αv) cos αv stays at its start.
    let mut s = trms();
    let p = params_mut(&mut s);
    for m in [&mut p.main, &mut p.tail] {
        m.thrust_forward = 0.0;
        m.thrust_reverse = 0.0;
        m.drag_forward = 0.0;
        m.drag_reverse = 0.0;
    }
    p.beam.yaw_friction = 0.0;
    p.beam.pitch_friction = 0.0;
    p.initial.pitch = 0.3;
    p.initial.yaw_rate = 0.2;
    p.control.main_voltage = 2.0;
    p.control.tail_voltage = -1.0;
    let m0 = TwinRotor::new(&s).unwrap();
    let s0 = m0.yaw_momentum(&m0.initial_state());
    let (m, x) = run(&s, 3.0);
    let s1 = m.yaw_momentum(&x);
    assert!((s1 - s0).abs() < 1e-10 * s0.abs().max(1e-6), "{s0} → {s1}");
    // …and the beam did turn against the main rotor's spin-up.
    assert!(x[MAIN_SPEED] > 100.0);
    assert!(x[YAW_RATE] < 0.2 - 1e-3, "{}", x[YAW_RATE]);
}

#[test]
fn rotor_speed_follows_the_first_order_motor() {
    // ω(t) = k_ω u (1 − e^{−t/T}).
    let mut s = trms();
    let p = params_mut(&mut s);
    p.control.main_voltage = 1.0;
    let (kw, tm) = (p.main.speed_per_volt, p.main.time_constant);
    let (_, x) = run(&s, 1.0);
    let expect = kw * (1.0 - (-1.0 / tm).exp());
    assert!(
        (x[MAIN_SPEED] - expect).abs() < 1e-9 * expect,
        "{} vs {expect}",
        x[MAIN_SPEED]
    );
}

#[test]
fn thrust_is_quadratic_with_its_own_coefficient_each_way() {
    assert_eq!(signed_square(2.0, 3.0, 4.0), 32.0);
    assert_eq!(signed_square(2.0, 3.0, -4.0), -48.0);
}

#[test]
fn the_stops_hold_the_beam() {
    // Thrown up at 5 rad/s the beam reaches the upper stop with ½ J ω² − ΔV ≈ 0.37 J; the
    // stop spring takes it in ½ k δ² (δ ≈ 0.12 rad at k = 50 N·m/rad) and throws it back.
    let mut s = trms();
    let p = params_mut(&mut s);
    p.initial.pitch_rate = 5.0;
    let upper = p.limits.pitch_upper;
    let mut m = TwinRotor::new(&s).unwrap();
    let mut x = m.initial_state();
    let mut rk = Rk4::new(x.len());
    let mut highest = f64::MIN;
    for i in 0..3000 {
        rk.step(&mut m, i as f64 * 1e-3, &mut x, 1e-3).unwrap();
        highest = highest.max(x[PITCH]);
    }
    assert!(highest > upper && highest < upper + 0.15, "{highest}");
    assert!(x[PITCH] < upper);
}

#[test]
fn closed_pitch_loop_tracks_its_step_and_saturates_within_the_limit() {
    // The slowest closed-loop pole of the preset has σ ≈ 0.09/s: 60 s leave e^−5 of the error.
    let mut s = Scenario::preset("trms-pid").unwrap();
    s.run.duration = 60.0;
    let target = {
        let c = &s.twin_rotor().unwrap().control.pitch;
        c.target + c.step
    };
    let (mut m, x) = run(&s, 60.0);
    assert!((x[PITCH] - target).abs() < 2e-3, "{} vs {target}", x[PITCH]);
    assert!(x[YAW].abs() < 2e-3, "{}", x[YAW]);
    let mut y = vec![0.0; Model::channel_names(&m).len()];
    Model::sample(&mut m, 60.0, &x, &mut y).unwrap();
    assert!(y[7].abs() <= 2.5 && y[8].abs() <= 2.5);
}

#[test]
fn linearization_inputs_are_the_two_voltages() {
    let s = trms();
    let lm = linearize_scenario(&s, OperatingPoint::Equilibrium).unwrap();
    assert_eq!(lm.b.ncols(), 2);
    assert_eq!(lm.a.nrows(), PLANT_LEN);
    // ∂ω̇_m/∂u_m = k_ω / T_m.
    let p = s.twin_rotor().unwrap();
    let expect = p.main.speed_per_volt / p.main.time_constant;
    assert!((lm.b[(MAIN_SPEED, 0)] - expect).abs() < 1e-6 * expect);
    let mut m = TwinRotor::new(&s).unwrap();
    let x = m.initial_state();
    let direct = linearize(&mut m, 0.0, &x, &Default::default()).unwrap();
    assert_eq!(direct.a.nrows(), m.tangent_len());
}

#[test]
fn every_schema_number_has_a_parameter_table_entry_and_back() {
    let tree = toml::Value::try_from(TwinRotorParams::default()).unwrap();
    let mut leaves = Vec::new();
    fn walk(v: &toml::Value, prefix: &str, out: &mut Vec<String>) {
        if let toml::Value::Table(t) = v {
            for (k, v) in t {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                walk(v, &key, out);
            }
        } else if v.is_float() || v.is_integer() {
            out.push(prefix.to_string());
        }
    }
    walk(&tree, "", &mut leaves);
    for key in &leaves {
        assert!(
            PARAMS.iter().any(|p| p.key == key),
            "{key} has no table entry"
        );
    }
    for p in PARAMS {
        assert!(
            number_at(&tree, p.key).is_some(),
            "{} is not in the schema",
            p.key
        );
    }
    assert_eq!(leaves.len(), PARAMS.len());
}

#[test]
fn out_of_range_keys_are_named_with_their_range() {
    let mut s = trms();
    s.set("beam.main_arm", "-1").unwrap();
    let e = s.validate().unwrap_err().to_string();
    assert!(
        e.contains("`beam.main_arm` = -1") && e.contains("(0, 2]"),
        "{e}"
    );
    let mut s = trms();
    s.set("beam.main_arm", "0.3").unwrap();
    assert_eq!(s.get("beam.main_arm").unwrap(), 0.3);
    assert_eq!(s.get("twin_rotor.beam.main_arm").unwrap(), 0.3);
    let e = s.set("rotor.lag.damping", "1").unwrap_err().to_string();
    assert!(e.contains("rotor.lag.damping"), "{e}");
    s.set("control.main_voltage", "3").unwrap();
    let e = s.validate().unwrap_err().to_string();
    assert!(
        e.contains("control.main_voltage") && e.contains("[-2.5, 2.5]"),
        "{e}"
    );
}

#[test]
fn speed_studies_refuse_the_trms_with_a_reason() {
    let s = trms();
    let e = crate::analysis::stability(&s, &[1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("twin-rotor") && e.contains("locus"), "{e}");
}

#[test]
fn decoupling_at_the_drag_balance_halves_the_yaw_kick_of_a_pitch_step() {
    // The yaw disturbance is the main rotor's drag torque k_qm ω_m²; the tail cancels it in
    // steady state when l_t k_ft ω_t² = k_qm ω_m², i.e. a decoupling of
    // √(k_qm / (l_t k_ft)) · k_ω,m / k_ω,t volts of tail per volt of main rotor speed.
    let max_yaw_after_step = |s: &Scenario| {
        let mut m = TwinRotor::new(s).unwrap();
        let mut x = m.initial_state();
        let mut rk = Rk4::new(x.len());
        let mut worst: f64 = 0.0;
        for i in 0..20_000 {
            let t = i as f64 * 1e-3;
            rk.step(&mut m, t, &mut x, 1e-3).unwrap();
            if t >= 2.0 {
                worst = worst.max(x[YAW].abs());
            }
        }
        worst
    };
    let s = Scenario::preset("trms-pid").unwrap();
    let without = max_yaw_after_step(&s);
    let mut with = s.clone();
    let p = params_mut(&mut with);
    let d = (p.main.drag_forward / (p.beam.tail_arm * p.tail.thrust_forward)).sqrt()
        * p.main.speed_per_volt
        / p.tail.speed_per_volt;
    assert!((d - 1.108).abs() < 1e-3, "{d}");
    p.control.decoupling = d;
    p.control.tail_voltage = 0.0;
    let decoupled = max_yaw_after_step(&with);
    assert!(decoupled < 0.5 * without, "{decoupled} vs {without}");
}

#[test]
fn locus_against_the_pitch_gain_matches_the_characteristic_polynomial() {
    // A simple loop: P control of pitch (k_i = k_d = 0), rotors without spin inertia or drag (no
    // gyroscopic or reaction coupling to yaw). About the equilibrium α*, ω*:
    //   J δα̈ + k_v δα̇ + g[(A−B) sin α* + C cos α*] δα = l_m F'(ω*) δω,  F' = 2 k_f ω*
    //   T δω̇ + δω = −k_ω k_p δα
    // so (J s² + k_v s + gR')(T s + 1) + l_m F' k_ω k_p = 0. Its three roots must be among the
    // eigenvalues of the model's root locus at each gain.
    use crate::analysis::{Spacing, SweepSpec, eigenvalues, scenario_locus};
    use nalgebra::DMatrix;
    let mut s = Scenario::preset("trms-pid").unwrap();
    for (k, v) in [
        ("control.pitch.ki", "0"),
        ("control.pitch.kd", "0"),
        ("control.yaw.enabled", "false"),
        ("control.tail_voltage", "0"),
        ("initial.tail_speed", "0"),
        ("main.spin_inertia", "0"),
        ("tail.spin_inertia", "0"),
        ("main.drag_forward", "0"),
        ("main.drag_reverse", "0"),
    ] {
        s.set(k, v).unwrap();
    }
    s.validate().unwrap();
    let spec = SweepSpec {
        param: "control.pitch.kp".into(),
        from: 0.5,
        to: 3.0,
        steps: 6,
        spacing: Spacing::Linear,
    };
    let mut sweep = scenario_locus(&s, spec, OperatingPoint::Equilibrium, Frame::Auto).unwrap();
    while sweep.step().unwrap().is_some() {}
    assert_eq!(sweep.points().len(), 6);
    for point in sweep.points() {
        let kp = point.param;
        let mut sk = s.clone();
        sk.set("control.pitch.kp", &kp.to_string()).unwrap();
        let op = crate::analysis::operating_point(&sk, OperatingPoint::Equilibrium).unwrap();
        let (alpha, w) = (op.state[PITCH], op.state[MAIN_SPEED]);
        let p = sk.twin_rotor().unwrap();
        let k = BeamCoefficients::of(p);
        let g = 9.81;
        let grp = g * ((k.a - k.b) * alpha.sin() + k.c * alpha.cos());
        let fp = 2.0 * p.main.thrust_forward * w;
        let (j, kv, t) = (k.jv, p.beam.pitch_friction, p.main.time_constant);
        // J T s³ + (J + k_v T) s² + (k_v + gR' T) s + gR' + l_m F' k_ω k_p.
        let c = [
            j * t,
            j + kv * t,
            kv + grp * t,
            grp + p.beam.main_arm * fp * p.main.speed_per_volt * kp,
        ];
        #[rustfmt::skip]
        let companion = DMatrix::from_row_slice(3, 3, &[
            -c[1] / c[0], -c[2] / c[0], -c[3] / c[0],
            1.0, 0.0, 0.0,
            0.0, 1.0, 0.0,
        ]);
        for root in eigenvalues(&companion).unwrap() {
            let nearest = point
                .modes
                .iter()
                .map(|m| (m.eigenvalue() - root).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-5 * root.norm().max(1.0),
                "k_p = {kp}: root {root} is {nearest} from the locus"
            );
        }
    }
}

/// The identified form with its loops open and the given voltages.
fn rotondo_open(main: f64, tail: f64) -> Scenario {
    let mut s = Scenario::preset("trms-rotondo").unwrap();
    let p = params_mut(&mut s);
    p.control.pitch.enabled = false;
    p.control.yaw.enabled = false;
    p.control.main_voltage = main;
    p.control.tail_voltage = tail;
    s
}

#[test]
fn identified_form_rests_at_the_sources_own_alpha_v0() {
    let mut s = rotondo_open(0.0, 0.0);
    s.run.duration = 120.0;
    let p = params_mut(&mut s);
    p.initial.main_speed = 0.0;
    p.initial.tail_speed = 0.0;
    let k = IdentifiedCoefficients::of(s.twin_rotor().unwrap());
    // Rotondo et al. measure the pitch-dependent yaw torque from αv0 = −0.619426178368110 rad,
    // the rest angle atan((K_A − K_B)/K_C) of their masses.
    assert!((k.rest_pitch() - (-0.619426178368110)).abs() < 1e-12);
    let (_, x) = run(&s, 120.0);
    assert!(
        (x[PITCH] - k.rest_pitch()).abs() < 1e-6,
        "pitch {}",
        x[PITCH]
    );
}

#[test]
fn identified_balance_from_the_closed_forms_holds_the_beam_level() {
    let s = Scenario::preset("trms-rotondo").unwrap();
    let p = s.twin_rotor().unwrap();
    let (id, b) = (&p.identified, &p.beam);
    let k = IdentifiedCoefficients::of(p);
    let g = s.run.gravity;
    // Level: l_m k_fvp ω_m² = −g(K_A − K_B); the yaw torque f6(0) = k_cvp αv0² is held by the
    // tail running backward, l_t k_fhn ω_t² = f6(0); each motor at its steady speed,
    // (k_a k/R_a) u = (B + k_a²/R_a) ω + f_drag(ω).
    let wm = (-g * (k.beam.a - k.beam.b) / (b.main_arm * id.main_thrust_forward)).sqrt();
    let f6 = id.yaw_torque_above * id.yaw_torque_pitch.powi(2);
    let wt = -(f6 / (b.tail_arm * id.tail_thrust_reverse)).sqrt();
    let (ka, ra) = (id.torque_constant, id.resistance);
    let um = ((id.main_friction + ka * ka / ra) * wm + id.main_drag_forward * wm * wm)
        / (ka * id.main_gain / ra);
    let ut = ((id.tail_friction + ka * ka / ra) * wt - id.tail_drag_reverse * wt * wt)
        / (ka * id.tail_gain / ra);
    // The preset's rounded values.
    assert!((p.control.main_voltage - um).abs() < 1e-5 && (p.initial.main_speed - wm).abs() < 1e-5);
    assert!((p.control.tail_voltage - ut).abs() < 1e-5 && (p.initial.tail_speed - wt).abs() < 1e-5);
    let mut s = rotondo_open(um, ut);
    let q = params_mut(&mut s);
    q.initial.main_speed = wm;
    q.initial.tail_speed = wt;
    let mut m = TwinRotor::new(&s).unwrap();
    let x = m.initial_state();
    let mut dx = vec![0.0; x.len()];
    m.derivative(0.0, &x, &mut dx).unwrap();
    assert!(dx.iter().all(|d| d.abs() < 1e-12), "ẋ = {dx:?}");
}

#[test]
fn identified_open_loop_balance_is_unstable_and_the_preset_loops_hold_it() {
    let open = rotondo_open(1.43767, -0.81646);
    let report = scenario_modes(&open, OperatingPoint::Equilibrium, Frame::Auto).unwrap();
    let worst = report
        .modes
        .iter()
        .map(|m| m.eigenvalue().re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(worst > 0.05, "open loop: largest real part {worst}");
    let closed = Scenario::preset("trms-rotondo").unwrap();
    let report = scenario_modes(&closed, OperatingPoint::Equilibrium, Frame::Auto).unwrap();
    let worst = report
        .modes
        .iter()
        .map(|m| m.eigenvalue().re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(worst < 0.0, "closed loop: largest real part {worst}");
    // And the channels say the speeds are in the identification's unit.
    let m = TwinRotor::new(&closed).unwrap();
    let i = m
        .channel_names()
        .iter()
        .position(|c| c == "main_speed")
        .unwrap();
    assert_eq!(m.channel_units()[i], "u");
}
