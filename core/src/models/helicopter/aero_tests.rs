//! The helicopter's blade-element aerodynamics against closed forms: thrust and power of a
//! fixed-pitch rotor by hand integration, hover thrust against blade-element momentum theory,
//! flap damping against the Lock number, coning and first-harmonic flapping against advance
//! ratio, a balanced rotor's fixed-frame loads at multiples of N/rev only, and pitch limits.

use super::*;
use crate::analysis::{Frame, OperatingPoint, scenario_modes};
use crate::scenario::Scenario;
use crate::scenario::test_support::heli;
use std::f64::consts::{PI, TAU};

const RHO: f64 = 1.225;
const CHORD: f64 = 0.3;
const LENGTH: f64 = 5.0;
const SLOPE: f64 = 6.0;

/// A rotor on a fixed fuselage whose hub (1e9 kg·m², no drive) turns at constant Ω, blades of
/// span 5 m and chord 0.3 m hinged at the shaft (e = 0), no gravity, thin-airfoil aerodynamics.
/// `aero` holds more keys of `[helicopter.rotor.aero]`; `extra` is appended TOML (its own tables).
fn aero_rotor(
    blades: usize,
    omega: f64,
    flap: &str,
    pitch: f64,
    aero: &str,
    extra: &str,
) -> Scenario {
    let src = format!(
        r#"
[run]
dt = 0.001
gravity = 0.0
[helicopter.fuselage]
mount = "fixed"
[helicopter.rotor]
blade_count = {blades}
hub_inertia = 1e9
hub_mass = 10.0
hinge_offset = 0.0
collective = {pitch}
flap = {{ mode = "{flap}" }}
lag = {{ mode = "locked" }}
feather = {{ mode = "locked" }}
speed = {{ mode = "constant", omega_set = {omega}, kp = 0.0, ki = 0.0 }}
[helicopter.rotor.blade]
mass = 30.0
length = {LENGTH}
chord = {CHORD}
cg_radius = 2.5
i_feather = 0.225
i_flap = 62.5
i_lag = 62.725
[helicopter.rotor.aero]
enabled = true
airfoil = "thin"
lift_slope = {SLOPE}
root_cutout = 0.0
{aero}
{extra}
"#
    );
    Scenario::from_toml(&src).expect("valid test scenario")
}

fn channel(sim: &Simulation, name: &str) -> usize {
    sim.channel_names()
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("channel {name}"))
}

/// Midpoint sum of ∫ r^p dr over [a, b] in n strips: exact for p ≤ 3 with the midpoint rule's
/// error (h²/24)(f′(b) − f′(a)) (its next term has f⁗ = 0).
fn midpoint_power(p: i32, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let int = (b.powi(p + 1) - a.powi(p + 1)) / (p + 1) as f64;
    let df = |r: f64| p as f64 * r.powi(p - 1);
    int - h * h / 24.0 * (df(b) - df(a))
}

/// Fixed pitch, no inflow, hub at constant Ω: each strip sees U = Ωr at α = θ, so the thrust is
/// N ½ρcaθΩ² Σ r² h and the power N ½ρc C_D0 Ω³ Σ r³ h (lift does no work); with a tip-loss
/// factor B the lift stops at B·R (a strip boundary here).
#[test]
fn fixed_pitch_thrust_and_power_are_the_strip_sums() {
    let (n, omega, theta, cd) = (3, 20.0, 0.08, 0.01);
    let stations = 20;
    let s = aero_rotor(
        n,
        omega,
        "locked",
        theta,
        &format!("drag = {cd}\nstations = {stations}\ntip_loss = 0.95\ninflow = \"none\""),
        "",
    );
    let mut sim = Simulation::new(&s).expect("builds");
    let mut y = vec![0.0; sim.channel_names().len()];
    sim.sample(&mut y);
    let r = LENGTH;
    let lift_sum = midpoint_power(2, 0.0, 0.95 * r, 19);
    let thrust = n as f64 * 0.5 * RHO * CHORD * SLOPE * theta * omega * omega * lift_sum;
    let power =
        n as f64 * 0.5 * RHO * CHORD * cd * omega.powi(3) * midpoint_power(3, 0.0, r, stations);
    let t = y[channel(&sim, "rotor_thrust")];
    let p = y[channel(&sim, "rotor_power")];
    assert!(
        (t - thrust).abs() < 1e-9 * thrust,
        "thrust {t} N, strip sum {thrust} N"
    );
    assert!(
        (p - power).abs() < 1e-9 * power,
        "power {p} W, strip sum {power} W"
    );
    // The hub load is the thrust (the fixed fuselage carries it).
    let fz = y[channel(&sim, "hub_fz")];
    assert!((fz - thrust).abs() < 1e-6 * thrust, "hub_fz {fz} N");
}

/// Hover, untwisted blades, uniform inflow, no tip loss and no profile drag: blade-element
/// momentum theory gives C_T = (σa/2)(θ/3 − λ/2) with λ = √(C_T/2), and the shaft power is the
/// induced power T v_i. The formulas take small inflow angles φ = λR/r; the simulation does not,
/// and the difference is of relative order λ² (the strip lift is ½ρcaU_T²(θ − φ)/cos φ against
/// ½ρcaU_T²(θ − tan φ)), so the tolerance is 2λ².
#[test]
fn hover_thrust_matches_blade_element_momentum_theory() {
    let (n, omega) = (4, 30.0);
    for theta in [0.04, 0.08] {
        let stations = 60;
        let s = aero_rotor(
            n,
            omega,
            "locked",
            theta,
            &format!("drag = 0.0\nstations = {stations}\ninflow = \"uniform\""),
            "",
        );
        let mut sim = Simulation::new(&s).expect("builds");
        for _ in 0..4000 {
            sim.step().expect("steps");
        }
        let mut y = vec![0.0; sim.channel_names().len()];
        sim.sample(&mut y);
        let r = LENGTH;
        let area = PI * r * r;
        let tip = omega * r;
        let ct = y[channel(&sim, "rotor_thrust")] / (RHO * area * tip * tip);
        let sigma = n as f64 * CHORD / (PI * r);
        // 2λ² + (k/2)λ − kθ/3 = 0 with k = σa/2, and the strip sum's midpoint factor on ∫r².
        let k = 0.5 * sigma * SLOPE;
        let lambda = (-k / 2.0 + (k * k / 4.0 + 8.0 * k * theta / 3.0).sqrt()) / 4.0;
        let ct_bemt = k * (theta / 3.0 - lambda / 2.0);
        let tol = 2.0 * lambda * lambda;
        assert!(
            (ct - ct_bemt).abs() < tol * ct_bemt,
            "θ = {theta}: C_T {ct:.6e}, BEMT {ct_bemt:.6e} (λ = {lambda:.4}), relative {:.2e}",
            (ct - ct_bemt) / ct_bemt
        );
        let v_i = y[channel(&sim, "rotor_inflow")];
        let t = y[channel(&sim, "rotor_thrust")];
        assert!(
            (v_i - (t / (2.0 * RHO * area)).sqrt()).abs() < 1e-6 * v_i,
            "the inflow state settles on momentum theory"
        );
        let p = y[channel(&sim, "rotor_power")];
        assert!(
            (p - t * v_i).abs() < tol * t * v_i,
            "θ = {theta}: power {p} W, induced power T v_i = {} W",
            t * v_i
        );
    }
}

/// A flapping blade hinged at the shaft in still air (no inflow, θ = 0): each strip's lift
/// change −½ρcaΩ r s β̇ (s = r − e from the hinge) gives the flap damping c_β = ½ρacΩ Σ r s² h,
/// here ρacΩR⁴/8 (1 − 1/(2n²)) with the midpoint sum, i.e. Lock's γ/8 per rev: the root's real
/// part is −c_β/(2 I_β).
#[test]
fn flap_damping_matches_the_lock_number() {
    let omega = 30.0;
    let stations = 50;
    let s = aero_rotor(
        1,
        omega,
        "free",
        0.0,
        &format!("drag = 0.0\nstations = {stations}\ninflow = \"none\""),
        "",
    );
    let rep = scenario_modes(&s, OperatingPoint::Initial, Frame::Rotating).expect("modes");
    let i_beta = 62.5 + 30.0 * 2.5 * 2.5;
    let r = LENGTH;
    let c_beta = 0.5 * RHO * SLOPE * CHORD * omega * r.powi(4) / 4.0
        * (1.0 - 1.0 / (2.0 * (stations * stations) as f64));
    let gamma = RHO * SLOPE * CHORD * r.powi(4) / i_beta;
    let expected = -c_beta / (2.0 * i_beta);
    assert!((expected + gamma * omega / 16.0).abs() < 1e-3 * expected.abs());
    let flap = rep
        .modes
        .iter()
        .find(|m| m.label.contains("flap") && m.eigenvalue().im > 0.0)
        .expect("a flap mode");
    let re = flap.eigenvalue().re;
    assert!(
        (re - expected).abs() < 1e-6 * expected.abs(),
        "flap root real part {re}, −c_β/(2I_β) = {expected} (γ = {gamma:.3})"
    );
}

/// The fan (Campbell) diagram of three such blades hinged at the shaft in still air: at every
/// rotor speed each flap root carries the aerodynamic damping σ = −c_β(Ω)/(2I_β), growing in
/// proportion to Ω (Lock's −γΩ/16 with the midpoint sum's factor), at the damped frequency
/// ω_d = √(Ω² − σ²) of a blade whose centrifugal stiffness is I_βΩ² (hinge on the shaft); in the
/// fixed frame the collective root stays at ω_d and the two cyclic ones move to ω_d ± Ω with the
/// same damping (the hovering rotor is isotropic, so multi-blade coordinates decouple it exactly).
#[test]
fn campbell_in_air_carries_the_lock_damping_at_every_speed() {
    let stations = 50;
    let s = aero_rotor(
        3,
        20.0,
        "free",
        0.0,
        &format!("drag = 0.0\nstations = {stations}\ninflow = \"none\""),
        "",
    );
    let omegas = [20.0, 30.0, 40.0];
    let data = crate::analysis::campbell(&s, &omegas, OperatingPoint::Initial).expect("campbell");
    assert_eq!(data.rotating.len(), omegas.len());
    assert_eq!(data.fixed.len(), omegas.len());
    let i_beta = 62.5 + 30.0 * 2.5 * 2.5;
    let midpoint = 1.0 - 1.0 / (2.0 * (stations * stations) as f64);
    for (rot, fixed) in data.rotating.iter().zip(&data.fixed) {
        let omega = rot.omega;
        let sigma =
            -0.5 * RHO * SLOPE * CHORD * omega * LENGTH.powi(4) / 4.0 * midpoint / (2.0 * i_beta);
        let wd = (omega * omega - sigma * sigma).sqrt();
        let flap = |p: &crate::analysis::LocusPoint| -> Vec<(f64, f64)> {
            let mut v: Vec<(f64, f64)> = p
                .modes
                .iter()
                .filter(|m| m.label.contains("flap") && m.im > 0.0)
                .map(|m| (m.re, m.im))
                .collect();
            v.sort_by(|a, b| a.1.total_cmp(&b.1));
            v
        };
        let close = |got: f64, want: f64| (got - want).abs() < 1e-6 * want.abs();
        let r = flap(rot);
        assert_eq!(
            r.len(),
            3,
            "three flap roots in the rotating frame at Ω = {omega}: {r:?}"
        );
        for (re, im) in &r {
            assert!(
                close(*re, sigma) && close(*im, wd),
                "Ω = {omega}: rotating flap root {re} ± {im}i, closed form {sigma} ± {wd}i"
            );
        }
        let f = flap(fixed);
        let want = [wd - omega, wd, wd + omega];
        assert_eq!(
            f.len(),
            3,
            "three flap roots in the fixed frame at Ω = {omega}: {f:?}"
        );
        for ((re, im), w) in f.iter().zip(want) {
            assert!(
                close(*re, sigma) && (im - w.abs()).abs() < 1e-6 * omega,
                "Ω = {omega}: fixed-frame flap root {re} ± {im}i, closed form {sigma} ± {}i",
                w.abs()
            );
        }
    }
}

/// Lock number γ = ρacR⁴/I_β of [`aero_rotor`]'s blade hinged at the shaft.
fn lock_number() -> f64 {
    let i_beta = 62.5 + 30.0 * 2.5 * 2.5;
    RHO * SLOPE * CHORD * LENGTH.powi(4) / i_beta
}

/// [`aero_rotor`] with three free-flapping blades at collective `theta` in forward flight: a
/// free stream of advance ratio `mu` and inflow ratio `lambda` down through the disc, no induced
/// velocity, no drag, 60 stations.
fn forward_flight_rotor(omega: f64, theta: f64, mu: f64, lambda: f64) -> Scenario {
    let tip = omega * LENGTH;
    aero_rotor(
        3,
        omega,
        "free",
        theta,
        "drag = 0.0\nstations = 60\ninflow = \"none\"",
        &format!(
            "[helicopter.air]\nwind_x = {}\nwind_z = {}",
            -mu * tip,
            -lambda * tip
        ),
    )
}

/// Coning and first-harmonic flapping of blades hinged at the shaft in forward flight, with a
/// prescribed uniform inflow λ (the free stream through the disc, no induced velocity), against
/// Gessow & Myers' closed forms (β = β0 − a1 cos ψ − b1 sin ψ, ψ from the tail):
/// β0 = (γ/8)[θ(1 + μ²) − 4λ/3], a1 = 2μ(4θ/3 − λ)/(1 − μ²/2), b1 = (4/3)μβ0/(1 + μ²/2).
/// They truncate the flapping at its first harmonic (dropping terms of order μ²β0 in the
/// harmonics) and take small inflow angles (λR/r is not small near the root): the tolerance is
/// 2 % of β0 (the differences found are 0.1–0.7 %).
#[test]
fn flapping_in_forward_flight_matches_the_classical_closed_form() {
    let omega = 30.0;
    let (theta, lambda) = (0.06, 0.02);
    let gamma = lock_number();
    for mu in [0.1, 0.2] {
        let mut s = forward_flight_rotor(omega, theta, mu, lambda);
        // A revolution of exactly 200 steps, so that sums over it are whole-period averages.
        s.run.dt = TAU / omega / 200.0;
        let ([b0, a1, b1], tpp_mean) =
            flapping_harmonics(&s, 10, &["tpp_coning", "tpp_a1", "tpp_b1"]);
        // The tip-path-plane channels (the multi-blade transform of the three blades) average
        // over a revolution to blade 1's own harmonics.
        for (got, want) in tpp_mean.iter().zip([b0, a1, b1]) {
            assert!(
                (got - want).abs() < 1e-6 * want.abs(),
                "tip-path plane {got} against {want}"
            );
        }
        let beta0 = gamma / 8.0 * (theta * (1.0 + mu * mu) - 4.0 * lambda / 3.0);
        let a1_cf = 2.0 * mu * (4.0 * theta / 3.0 - lambda) / (1.0 - mu * mu / 2.0);
        let b1_cf = 4.0 / 3.0 * mu * beta0 / (1.0 + mu * mu / 2.0);
        let tol = 0.02 * beta0;
        for (name, got, want) in [("β0", b0, beta0), ("a1", a1, a1_cf), ("b1", b1, b1_cf)] {
            assert!(
                (got - want).abs() < tol,
                "μ = {mu}: {name} = {got:.5} rad, closed form {want:.5} rad"
            );
        }
    }
}

/// A balanced five-blade rotor on a fixed base in steady forward flight passes only multiples of
/// 5/rev to the base: every other fixed-frame harmonic of the hub loads is below 1e-6 of the
/// 5/rev line once the start transient has died (the step divides the revolution into a whole
/// number of steps, a multiple of 5, so every blade sees the same discrete motion, and the drive
/// holds the speed).
#[test]
fn balanced_rotor_in_forward_flight_passes_only_multiples_of_n_per_rev() {
    let (n, omega) = (5, 30.0);
    let steps_per_rev = 1500;
    let dt = TAU / omega / steps_per_rev as f64;
    let tip = omega * LENGTH;
    let mut s = aero_rotor(
        n,
        omega,
        "free",
        0.08,
        "drag = 0.01\nstations = 15\ninflow = \"uniform\"",
        &format!("[helicopter.air]\nwind_x = {}", -0.2 * tip),
    );
    s.run.dt = dt;
    // The drive holds Ω exactly (the aerodynamic torque would slow even this hub by 1e-6 in 25
    // revolutions, and a window a little off one period leaks the mean loads into 1/rev).
    s.set("rotor.speed.kp", "1e10").expect("in range");
    s.set("rotor.speed.ki", "1e10").expect("in range");
    let mut sim = Simulation::new(&s).expect("builds");
    for _ in 0..25 * steps_per_rev {
        sim.step().expect("steps");
    }
    let names = ["hub_fx", "hub_fy", "hub_fz", "hub_mx", "hub_my"];
    let idx: Vec<usize> = names.iter().map(|c| channel(&sim, c)).collect();
    let ia = channel(&sim, "azimuth");
    let mut y = vec![0.0; sim.channel_names().len()];
    let mut rows = Vec::with_capacity(steps_per_rev);
    for _ in 0..steps_per_rev {
        sim.step().expect("steps");
        sim.sample(&mut y);
        rows.push((y[ia], idx.iter().map(|&i| y[i]).collect::<Vec<_>>()));
    }
    for (c, name) in names.iter().enumerate() {
        let harmonic = |k: usize| {
            let (mut re, mut im) = (0.0, 0.0);
            for (psi, v) in &rows {
                re += v[c] * (k as f64 * psi).cos();
                im += v[c] * (k as f64 * psi).sin();
            }
            re.hypot(im) * 2.0 / steps_per_rev as f64
        };
        let line = harmonic(n);
        assert!(line > 0.1, "{name}: the 5/rev line is {line}");
        for k in 1..=12 {
            if k % n != 0 {
                let h = harmonic(k);
                assert!(
                    h < 1e-6 * line,
                    "{name}: {k}/rev = {h:.3e} against 5/rev {line:.3e}"
                );
            }
        }
    }
}

/// The swashplate never commands a pitch outside its limits, whatever the cyclic: with
/// θ0 = 8° and 0.4 rad of cyclic the command is clamped to paper 001's 1.0°…14.5°, reaching both.
#[test]
fn pitch_limits_hold_under_any_cyclic() {
    let (lo, hi) = (1.0_f64.to_radians(), 14.5_f64.to_radians());
    let s = aero_rotor(
        3,
        30.0,
        "free",
        8.0_f64.to_radians(),
        "drag = 0.01\nstations = 10\ninflow = \"uniform\"",
        &format!(
            "[helicopter.rotor.swashplate]\ncyclic_c = 0.3\ncyclic_s = -0.25\nphase = 0.2\npitch_min = {lo}\npitch_max = {hi}"
        ),
    );
    let mut sim = Simulation::new(&s).expect("builds");
    let idx: Vec<usize> = (1..=3)
        .map(|k| channel(&sim, &format!("blade{k}_feather")))
        .collect();
    let mut y = vec![0.0; sim.channel_names().len()];
    let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
    for _ in 0..300 {
        sim.step().expect("steps");
        sim.sample(&mut y);
        for &i in &idx {
            min = min.min(y[i]);
            max = max.max(y[i]);
        }
    }
    assert!(
        min >= lo - 1e-12 && max <= hi + 1e-12,
        "pitch {min}…{max} rad"
    );
    assert!(
        (min - lo).abs() < 1e-12 && (max - hi).abs() < 1e-12,
        "both limits reached"
    );
}

/// The timeline ramps a live parameter linearly from its value before to its target, then holds
/// it; reset restores the scenario's value. Here the collective (seen on a locked feather's
/// channel): 0.02 rad until 0.1 s, then to 0.1 rad over 0.2 s.
#[test]
fn the_timeline_ramps_a_live_parameter_and_reset_restores_it() {
    let mut s = aero_rotor(2, 30.0, "locked", 0.02, "stations = 5", "");
    s.run.timeline.push(crate::scenario::TimelineEntry {
        at: 0.1,
        key: "rotor.collective".into(),
        to: 0.1,
        ramp: 0.2,
    });
    s.validate().expect("valid timeline");
    let mut sim = Simulation::new(&s).expect("builds");
    let i = channel(&sim, "blade1_feather");
    let mut y = vec![0.0; sim.channel_names().len()];
    let mut at = |sim: &mut Simulation, steps: usize| {
        for _ in 0..steps {
            sim.step().expect("steps");
        }
        sim.sample(&mut y);
        y[i]
    };
    // The value applies from the step that starts at t, and a sample at t shows it (the value
    // the next step holds): at 0.2 s, the ramp's value at 0.2 s.
    assert!((at(&mut sim, 100) - 0.02).abs() < 1e-15);
    let mid = at(&mut sim, 100);
    assert!((mid - (0.02 + 0.08 * 0.1 / 0.2)).abs() < 1e-12, "{mid}");
    assert!((at(&mut sim, 200) - 0.1).abs() < 1e-15);
    sim.reset();
    sim.sample(&mut y);
    assert!((y[i] - 0.02).abs() < 1e-15, "reset restores the collective");
}

/// Setting the state back to a time before a timeline entry started undoes the entry (the live
/// parameters are the timeline's at that time), so the run from there repeats bit for bit: a
/// step of the collective (no ramp) at 0.1 s, the state set back to 0.05 s from 0.2 s.
#[test]
fn set_state_gives_the_live_parameters_of_the_timeline_at_its_time() {
    let mut s = aero_rotor(2, 30.0, "locked", 0.02, "stations = 5", "");
    s.run.timeline.push(crate::scenario::TimelineEntry {
        at: 0.1,
        key: "rotor.collective".into(),
        to: 0.1,
        ramp: 0.0,
    });
    s.validate().expect("valid timeline");
    let mut sim = Simulation::new(&s).expect("builds");
    let i = channel(&sim, "blade1_feather");
    let mut y = vec![0.0; sim.channel_names().len()];
    for _ in 0..50 {
        sim.step().expect("steps");
    }
    let (t_back, x_back) = (sim.time(), sim.state().to_vec());
    for _ in 0..50 {
        sim.step().expect("steps");
    }
    let first = sim.state().to_vec();
    for _ in 0..100 {
        sim.step().expect("steps");
    }
    sim.sample(&mut y);
    assert!((y[i] - 0.1).abs() < 1e-15, "the step has acted: {}", y[i]);
    sim.set_state(t_back, &x_back).expect("same shape");
    sim.sample(&mut y);
    assert!(
        (y[i] - 0.02).abs() < 1e-15,
        "back before the step: {}",
        y[i]
    );
    for _ in 0..50 {
        sim.step().expect("steps");
    }
    assert_eq!(sim.state(), &first[..], "the run repeats from there");
}

/// The timeline takes only live keys, at valid times, and never a value out of range.
#[test]
fn the_timeline_refuses_what_a_run_cannot_change() {
    let base = aero_rotor(2, 30.0, "locked", 0.02, "stations = 5", "");
    let entry = |key: &str, to: f64, at: f64| crate::scenario::TimelineEntry {
        at,
        key: key.into(),
        to,
        ramp: 0.0,
    };
    for (e, key) in [
        (entry("rotor.blade.mass", 40.0, 1.0), "run.timeline.1.key"),
        (entry("rotor.collective", 5.0, 1.0), "run.timeline.1.to"),
        (entry("rotor.collective", 0.1, -1.0), "run.timeline.1.at"),
    ] {
        let mut s = base.clone();
        s.run.timeline.push(e);
        let err = s.validate().expect_err(key).to_string();
        assert!(err.contains(key), "{key}: {err}");
    }
}

/// Droop stops hold a blade at rest on its stop under its weight, at the angle where the stop's
/// spring carries the weight's moment m g r_cg (small angles), and let go above their speed.
#[test]
fn droop_stops_carry_the_blade_weight_at_rest_only() {
    let (k, angle): (f64, f64) = (1.0e6, -0.03);
    let droop = format!(
        "[helicopter.rotor.droop]\nangle = {angle}\nomega = 10.0\nstiffness = {k}\ndamping = 2e4"
    );
    let mut s = aero_rotor(
        1,
        0.0,
        "free",
        0.0,
        "stations = 5\ninflow = \"none\"",
        &droop,
    );
    s.run.gravity = 9.81;
    let mut sim = Simulation::new(&s).expect("builds");
    let i = channel(&sim, "blade1_flap");
    let mut y = vec![0.0; sim.channel_names().len()];
    for _ in 0..3000 {
        sim.step().expect("steps");
    }
    sim.sample(&mut y);
    let weight_moment = 30.0 * 9.81 * 2.5;
    let want = angle - weight_moment * angle.cos() / k;
    assert!(
        (y[i] - want).abs() < 1e-6,
        "rests at {} rad, want {want}",
        y[i]
    );
    // Spinning above the stops' speed, the blade cones up off them.
    let mut spun = aero_rotor(
        1,
        30.0,
        "free",
        0.1,
        "stations = 5\ninflow = \"none\"",
        &droop,
    );
    spun.run.gravity = 9.81;
    let mut sim = Simulation::new(&spun).expect("builds");
    for _ in 0..2000 {
        sim.step().expect("steps");
    }
    sim.sample(&mut y);
    assert!(y[i] > 0.0, "coned up to {} rad", y[i]);
}

/// `seed-in-air` is hover-trimmed: after the inflow and the holds settle, the main rotor's thrust
/// carries the weight and the tail rotor's moment the drive torque, so the fuselage holds' integrals
/// (the load they carry in steady state) are small against what the rotors carry: under 1 % of
/// the weight on z and of the drive torque on yaw. (The tail rotor's side force and rolling
/// moment stay on the lateral and roll holds: the preset does not trim them.)
#[test]
fn seed_in_air_hovers_with_the_holds_idle() {
    let s = Scenario::preset("seed-in-air").unwrap();
    let mut sim = Simulation::new(&s).expect("builds");
    for _ in 0..6000 {
        sim.step().expect("steps");
    }
    let h = sim.helicopter().expect("a helicopter");
    let names = h.channel_names().to_vec();
    let mut y = vec![0.0; names.len()];
    sim.sample(&mut y);
    let col = |c: &str| y[names.iter().position(|n| n == c).unwrap()];
    let p = heli(&s);
    let mass = p.fuselage.mass
        + p.rotor.hub_mass
        + 4.0 * p.rotor.blade.mass
        + p.tail_rotor.hub_mass
        + 2.0 * p.tail_rotor.blade.mass;
    let weight = mass * 9.81;
    let q = col("torque");
    let h = sim.helicopter().expect("a helicopter");
    let hc = h.layout.hold_ctrl.expect("holds");
    let nq = h.model().nq();
    let nv = h.model().nv();
    let c = &sim.state()[nq + nv..];
    let hold = &p.fuselage.hold;
    let z_load = hold.z.ki * c[hc + 2];
    let yaw_load = hold.yaw.ki * c[hc + 5];
    assert!(
        z_load.abs() < 0.01 * weight,
        "z hold carries {z_load} N of {weight} N"
    );
    assert!(
        yaw_load.abs() < 0.01 * q.abs(),
        "yaw hold carries {yaw_load} N·m of Q = {q} N·m"
    );
    let t = col("rotor_thrust");
    assert!(
        (t / weight - 1.0).abs() < 0.02,
        "thrust {t} N, weight {weight} N"
    );
}

/// The harmonic pitch adds A cos(kψ + φ) at each blade's own azimuth (ψ from the tail), and the
/// actuator lag makes a collective step rise as 1 − e^(−t/T).
#[test]
fn harmonic_pitch_and_actuator_lag_shape_the_pitch_command() {
    let (a, k, phi) = (0.02, 4, 0.3);
    let sw = format!(
        "[helicopter.rotor.swashplate]\nhhc_amplitude = {a}\nhhc_harmonic = {k}\nhhc_phase = {phi}"
    );
    let s = aero_rotor(3, 30.0, "locked", 0.1, "stations = 5", &sw);
    let mut sim = Simulation::new(&s).expect("builds");
    let (ib, ia) = (channel(&sim, "blade2_feather"), channel(&sim, "azimuth"));
    let mut y = vec![0.0; sim.channel_names().len()];
    for _ in 0..50 {
        sim.step().expect("steps");
        sim.sample(&mut y);
        let psi = y[ia] + TAU / 3.0 - PI;
        let want = 0.1 + a * (k as f64 * psi + phi).cos();
        assert!((y[ib] - want).abs() < 1e-12, "{} against {want}", y[ib]);
    }

    let t_lag = 0.2;
    let mut s = aero_rotor(
        2,
        30.0,
        "locked",
        0.02,
        "stations = 5",
        &format!("[helicopter.rotor.swashplate]\nactuator_lag = {t_lag}"),
    );
    s.run.timeline.push(crate::scenario::TimelineEntry {
        at: 0.0,
        key: "rotor.collective".into(),
        to: 0.12,
        ramp: 0.0,
    });
    let mut sim = Simulation::new(&s).expect("builds");
    let i = channel(&sim, "blade1_feather");
    let steps = (t_lag / sim.dt()).round() as usize;
    for _ in 0..steps {
        sim.step().expect("steps");
    }
    sim.sample(&mut y);
    let want = 0.02 + 0.1 * (1.0 - (-1.0_f64).exp());
    assert!(
        (y[i] - want).abs() < 1e-9,
        "after T: {} against {want}",
        y[i]
    );
}

/// Blade 1's flapping over one revolution after `revs` of settling: (β0, a1, b1) with
/// β = β0 − a1 cos ψ − b1 sin ψ, ψ from the tail, and the mean of the named channels.
fn flapping_harmonics(s: &Scenario, revs: usize, names: &[&str]) -> ([f64; 3], Vec<f64>) {
    let mut sim = Simulation::new(s).expect("builds");
    let omega = s.helicopter().expect("a helicopter").rotor.speed.omega_set;
    let per_rev = (TAU / omega / sim.dt()).round() as usize;
    for _ in 0..revs * per_rev {
        sim.step().expect("steps");
    }
    let (ib, ia) = (channel(&sim, "blade1_flap"), channel(&sim, "azimuth"));
    let idx: Vec<usize> = names.iter().map(|n| channel(&sim, n)).collect();
    let mut y = vec![0.0; sim.channel_names().len()];
    let (mut b0, mut bc, mut bs) = (0.0, 0.0, 0.0);
    let mut means = vec![0.0; names.len()];
    for _ in 0..per_rev {
        sim.step().expect("steps");
        sim.sample(&mut y);
        let psi = y[ia] - PI;
        b0 += y[ib];
        bc += y[ib] * psi.cos();
        bs += y[ib] * psi.sin();
        for (m, &i) in means.iter_mut().zip(&idx) {
            *m += y[i] / per_rev as f64;
        }
    }
    let m = per_rev as f64;
    ([b0 / m, -2.0 * bc / m, -2.0 * bs / m], means)
}

/// Pitt–Peters inflow on the rotor: in hover it settles where uniform inflow does (no moments,
/// no skew) with no gradient; in forward flight its fore–aft gradient λ_c = v_c/(ΩR) tilts the
/// disc sideways. For a blade hinged at the shaft the 1/rev flap equation gains the forcing
/// −(γ/8) λ_c cos ψ, whose response at resonance is Δb1 = λ_c/(1 + μ²/2) beside the coning term
/// (4/3) μ Δβ0/(1 + μ²/2) of the closed form. The tolerance, 2 % of λ_c, covers the μ² terms
/// the first-harmonic truncation drops (as in the flapping test; the difference found is 0.1 %).
#[test]
fn pitt_peters_inflow_matches_uniform_in_hover_and_tilts_the_disc_in_forward_flight() {
    let omega = 30.0;
    let tip = omega * LENGTH;
    let rotor = |inflow: &str, mu: f64| {
        let mut s = aero_rotor(
            3,
            omega,
            "free",
            0.1,
            &format!("drag = 0.0\nstations = 30\ninflow = \"{inflow}\""),
            &format!("[helicopter.air]\nwind_x = {}", -mu * tip),
        );
        s.run.dt = TAU / omega / 200.0;
        s
    };
    let chans = ["rotor_thrust", "rotor_inflow"];
    let (hu, mu_hover) = flapping_harmonics(&rotor("uniform", 0.0), 30, &chans);
    let pp_chans = [
        "rotor_thrust",
        "rotor_inflow",
        "rotor_inflow_lat",
        "rotor_inflow_long",
    ];
    let (hp, pp_hover) = flapping_harmonics(&rotor("pitt_peters", 0.0), 30, &pp_chans);
    assert!(
        (pp_hover[0] - mu_hover[0]).abs() < 1e-6 * mu_hover[0],
        "hover thrust {} against uniform {}",
        pp_hover[0],
        mu_hover[0]
    );
    assert!((pp_hover[1] - mu_hover[1]).abs() < 1e-6 * mu_hover[1]);
    assert!(pp_hover[2].abs() < 1e-6 * pp_hover[1] && pp_hover[3].abs() < 1e-6 * pp_hover[1]);
    assert!((hp[0] - hu[0]).abs() < 1e-6 * hu[0]);

    let mu = 0.15;
    let (fu, _) = flapping_harmonics(&rotor("uniform", mu), 30, &chans);
    let (fp, pp) = flapping_harmonics(&rotor("pitt_peters", mu), 30, &pp_chans);
    let lambda_c = pp[3] / tip;
    assert!(
        lambda_c > 0.0,
        "more downwash at the back of the disc: λ_c = {lambda_c}"
    );
    let d = 1.0 + mu * mu / 2.0;
    let want = lambda_c / d + 4.0 / 3.0 * mu * (fp[0] - fu[0]) / d;
    let got = fp[2] - fu[2];
    assert!(
        (got - want).abs() < 0.02 * lambda_c,
        "Δb1 = {got:.5} rad, closed form {want:.5} rad (λ_c = {lambda_c:.5})"
    );
}

/// The hub load in the rotating frame: a blade heavier by Δm pulls the hub outward along its own
/// arm with Δm r_g Ω², steady in the hub's axes (blade 1 along +x), where the fixed frame sees it
/// at 1/rev. Zero pitch on a thin airfoil with no drag and no gravity: the air carries nothing and
/// the blades run flat, so the formula is exact.
#[test]
fn rotating_frame_hub_load_holds_a_heavier_blade_steady_along_its_arm() {
    let omega = 30.0;
    let mut s = aero_rotor(
        3,
        omega,
        "free",
        0.0,
        "drag = 0.0\nstations = 5\ninflow = \"none\"",
        "",
    );
    s.run.dt = TAU / omega / 200.0;
    let dm = 0.5;
    s.set("rotor.blades.1.mass", &(30.0 + dm).to_string())
        .expect("in range");
    let mut sim = Simulation::new(&s).expect("builds");
    for _ in 0..400 {
        sim.step().expect("steps");
    }
    let (fx, fy) = (channel(&sim, "hub_rot_fx"), channel(&sim, "hub_rot_fy"));
    let mut y = vec![0.0; sim.channel_names().len()];
    let want = dm * 2.5 * omega * omega;
    for _ in 0..200 {
        sim.step().expect("steps");
        sim.sample(&mut y);
        assert!(
            (y[fx] - want).abs() < 1e-6 * want,
            "hub_rot_fx {} against Δm r_g Ω² {want}",
            y[fx]
        );
        assert!(y[fy].abs() < 1e-6 * want, "hub_rot_fy {}", y[fy]);
    }
}

/// Floquet analysis in forward flight runs along the settled periodic orbit. For blades hinged
/// at the shaft the flap equation β″ + (γ/8)(1 + (4/3)μ sin ψ)β′ + … = … has a periodic damping
/// whose mean is γ/8 at every μ, so by Liouville's formula the two exponents of each flap mode sum
/// to −γΩ/8: each flap exponent has real part −γΩ/16 (the small-angle linear theory; 2 %, found
/// 0.14 %). The
/// orbit's own phase shows as one multiplier 1, named as such and left out of the verdict.
#[test]
fn floquet_in_forward_flight_keeps_the_mean_flap_damping() {
    let omega = 30.0;
    let (theta, lambda, mu) = (0.06, 0.02, 0.2);
    let gamma = lock_number();
    let mut s = forward_flight_rotor(omega, theta, mu, lambda);
    // A drive holds the speed (a free hub's speed is a second neutral mode beside the phase).
    s.set("rotor.speed.kp", "1e10").expect("in range");
    s.set("rotor.speed.ki", "1e10").expect("in range");
    let fl = crate::analysis::scenario_floquet(&s).expect("a periodic orbit");
    let orbit: Vec<_> = fl.modes.iter().filter(|m| m.along_orbit).collect();
    assert_eq!(orbit.len(), 1, "one phase mode");
    assert!((orbit[0].multiplier_abs - 1.0).abs() < 1e-6);
    let want = -gamma * omega / 16.0;
    let flaps: Vec<_> = fl
        .modes
        .iter()
        .filter(|m| m.mode.label.contains("flap"))
        .collect();
    assert!(
        flaps.len() >= 3,
        "{:?}",
        fl.modes.iter().map(|m| &m.mode.label).collect::<Vec<_>>()
    );
    for m in flaps {
        assert!(
            (m.mode.re - want).abs() < 0.02 * want.abs(),
            "{}: re {:.4} 1/s against −γΩ/16 = {want:.4} 1/s",
            m.mode.label,
            m.mode.re
        );
    }
}
