//! Simple and compound pendulums against their closed-form periods.
//!
//! A pendulum of mass m whose center of mass is d from the pivot, with moment of inertia I about
//! the pivot, obeys I θ̈ = −m g d sin θ. Released from rest at θ0 its period is
//! T = 4 √(I / (m g d)) K(k), k = sin(θ0/2), K the complete elliptic integral of the first kind,
//! K(k) = π / (2 AGM(1, √(1 − k²))); for small θ0, T → 2π √(I / (m g d)) with relative error
//! ≈ θ0²/16. For a point mass I = m L², d = L, so T0 = 2π √(L/g).

use super::common::*;
use crate::integrate::{Rk4, System};
use crate::multibody::*;
use crate::spatial::{RigidInertia, Transform};
use nalgebra::Vector3;

/// Arithmetic–geometric mean, iterated to machine precision.
fn agm(mut a: f64, mut b: f64) -> f64 {
    while (a - b).abs() > 1e-15 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    a
}

/// Complete elliptic integral of the first kind K(k) (modulus k).
fn elliptic_k(k: f64) -> f64 {
    core::f64::consts::PI / (2.0 * agm(1.0, (1.0 - k * k).sqrt()))
}

/// A pendulum about the world y axis with gravity −z; the inertia hangs along −z at q = 0.
fn pendulum(inertia: RigidInertia) -> MultibodySystem {
    let mut b = ModelBuilder::new(Vector3::new(0.0, 0.0, -G));
    b.add_body(spec(
        "bob",
        WORLD,
        JointType::Revolute { axis: Vector3::y() },
        Transform::identity(),
        inertia,
    ))
    .unwrap();
    MultibodySystem::new(b.build().unwrap())
}

/// Period measured from the first two downward zero crossings of θ (released at θ0 > 0 from
/// rest: crossings at T/4 and 3T/4 alternate in direction, so use crossings 1 and 3 → T).
/// θ̈ = 0 at θ = 0, so linear interpolation of the crossing is accurate to O(h³).
fn measure_period(sys: &mut MultibodySystem, theta0: f64, h: f64, t_max: f64) -> f64 {
    let mut x = vec![theta0, 0.0];
    let mut rk = Rk4::new(sys.state_len());
    let mut t = 0.0;
    let mut crossings = Vec::new();
    while t < t_max && crossings.len() < 3 {
        let prev = x[0];
        rk.step(sys, t, &mut x, h).unwrap();
        if prev.signum() != x[0].signum() && x[0] != 0.0 {
            crossings.push(t + h * prev / (prev - x[0]));
        }
        t += h;
    }
    assert_eq!(crossings.len(), 3, "pendulum did not swing");
    crossings[2] - crossings[0]
}

#[test]
fn point_mass_small_amplitude_period_is_2pi_sqrt_l_over_g() {
    let l = 0.8;
    let mut sys = pendulum(RigidInertia::point_mass(1.3, Vector3::new(0.0, 0.0, -l)));
    let theta0 = 1e-3; // amplitude correction θ0²/16 ≈ 6e-8
    let t = measure_period(&mut sys, theta0, 1e-3, 10.0);
    let expect = 2.0 * core::f64::consts::PI * (l / G).sqrt();
    assert!(
        ((t - expect) / expect).abs() < 1e-6,
        "T = {t}, 2π√(L/g) = {expect}"
    );
}

#[test]
fn compound_rod_small_amplitude_period_is_2pi_sqrt_i_over_mgd() {
    // Uniform rod of length L hanging from one end: I = m L²/3, d = L/2.
    let (m, l) = (2.0, 1.2);
    let mut sys = pendulum(RigidInertia::slender_rod(
        m,
        Vector3::zeros(),
        Vector3::new(0.0, 0.0, -l),
    ));
    let t = measure_period(&mut sys, 1e-3, 1e-3, 10.0);
    let expect = 2.0 * core::f64::consts::PI * ((m * l * l / 3.0) / (m * G * l / 2.0)).sqrt();
    assert!(
        ((t - expect) / expect).abs() < 1e-6,
        "T = {t}, 2π√(I/(mgd)) = {expect}"
    );
}

#[test]
fn large_amplitude_period_follows_the_elliptic_integral() {
    let l = 1.0;
    for theta0 in [1.0, 2.5, 3.0] {
        let mut sys = pendulum(RigidInertia::point_mass(0.7, Vector3::new(0.0, 0.0, -l)));
        let t = measure_period(&mut sys, theta0, 5e-4, 30.0);
        let expect = 4.0 * (l / G).sqrt() * elliptic_k((theta0 / 2.0).sin());
        assert!(
            ((t - expect) / expect).abs() < 1e-6,
            "θ0 = {theta0}: T = {t}, 4√(L/g)K = {expect}"
        );
    }
    // Compound: a box swinging about an off-center pivot, T = 4 √(I/(m g d)) K.
    let inertia = RigidInertia::solid_box(
        3.0,
        Vector3::new(0.2, 0.1, 0.6),
        Vector3::new(0.0, 0.0, -0.5),
    );
    let i_pivot = inertia.inertia_origin()[(1, 1)];
    let mut sys = pendulum(inertia);
    let theta0 = 2.0;
    let t = measure_period(&mut sys, theta0, 5e-4, 30.0);
    let expect = 4.0 * (i_pivot / (3.0 * G * 0.5)).sqrt() * elliptic_k((theta0 / 2.0).sin());
    assert!(
        ((t - expect) / expect).abs() < 1e-6,
        "compound: T = {t}, expected {expect}"
    );
}

#[test]
fn agm_elliptic_integral_reference_values() {
    // K(0) = π/2; K(1/√2) = Γ(1/4)² / (4 √π) = 1.854074677301372 (Abramowitz & Stegun 17.3).
    assert!((elliptic_k(0.0) - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((elliptic_k(core::f64::consts::FRAC_1_SQRT_2) - 1.854_074_677_301_372).abs() < 1e-14);
}

#[test]
fn energy_is_conserved_and_bob_acceleration_matches_circular_motion() {
    let l = 0.9;
    let m = 1.1;
    let mut sys = pendulum(RigidInertia::point_mass(m, Vector3::new(0.0, 0.0, -l)));
    let theta = 1.2_f64;
    let omega = 0.7_f64;
    let tau = [0.0];
    forward_dynamics(&sys.model, &mut sys.data, &[theta], &[omega], &tau).unwrap();
    // A rotation by θ about +y takes (0, 0, −l) to (−l sin θ, 0, −l cos θ).
    let p = sys.data.point_position(1, Vector3::new(0.0, 0.0, -l));
    assert!((p - Vector3::new(-l * theta.sin(), 0.0, -l * theta.cos())).norm() < 1e-14);
    // θ̈ = −(g/l) sin θ; acceleration = tangential l θ̈ ê_θ + centripetal l ω² toward the pivot.
    let thdd = -(G / l) * theta.sin();
    assert!((sys.data.qdd[0] - thdd).abs() < 1e-12);
    let e_theta = Vector3::new(-theta.cos(), 0.0, theta.sin());
    let acc = e_theta * (l * thdd) - p / l * (l * omega * omega);
    assert!((sys.data.point_acceleration(1, Vector3::new(0.0, 0.0, -l)) - acc).norm() < 1e-12);
    assert!(
        (sys.data.point_velocity(1, Vector3::new(0.0, 0.0, -l)) - e_theta * (l * omega)).norm()
            < 1e-14
    );
    assert!((sys.data.body_angular_velocity(1) - Vector3::y() * omega).norm() < 1e-15);
    // Energy along a large swing: RK4 with h = 1e-3 s, (ω h)⁴ ≈ 1e-11 per step; 5000 steps ⇒ < 1e-8 relative.
    let energy = |s: &MultibodySystem, x: &[f64]| {
        kinetic_energy(&s.model, &s.data) + potential_energy(&s.model, &s.data, &x[..1])
    };
    let mut x = vec![2.0, 0.0];
    // The integrator's derivatives leave the world transforms alone: the kinematics first.
    forward_kinematics(&sys.model, &mut sys.data, &x[..1], &x[1..]);
    let e0 = energy(&sys, &x);
    assert!((e0 - (-m * G * l * 2.0_f64.cos())).abs() < 1e-12);
    let mut rk = Rk4::new(2);
    for k in 0..5000 {
        rk.step(&mut sys, k as f64 * 1e-3, &mut x, 1e-3).unwrap();
    }
    forward_kinematics(&sys.model, &mut sys.data, &x[..1], &x[1..]);
    assert!(((energy(&sys, &x) - e0) / e0).abs() < 1e-8);
}
