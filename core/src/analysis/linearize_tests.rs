//! Tests of linearization, operating points, exports and modes against closed forms.

use super::test_systems::{Lti, Pendulum};
use super::*;
use nalgebra::DMatrix;

fn pendulum() -> Pendulum {
    Pendulum {
        m: 2.0,
        l: 0.8,
        g: 9.81,
        c: 0.3,
        u: 0.0,
    }
}

/// Linearized pendulum about θ₀: A = [[0, 1], [−(g/L) cos θ₀, −c/(mL²)]], B = [0, 1/(mL²)],
/// C = [[L cos θ₀, 0], [L sin θ₀, 0]], D = 0.
#[test]
fn pendulum_linearization_matches_closed_form() {
    let mut p = pendulum();
    let th0 = 0.4_f64;
    let lm = linearize(&mut p, 0.0, &[th0, 0.2], &LinearizeOptions::default()).unwrap();
    let ml2 = p.m * p.l * p.l;
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -(p.g / p.l) * th0.cos(), -p.c / ml2]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0 / ml2]);
    let c = DMatrix::from_row_slice(2, 2, &[p.l * th0.cos(), 0.0, p.l * th0.sin(), 0.0]);
    assert!((&lm.a - &a).amax() < 1e-8, "A = {}", lm.a);
    assert!((&lm.b - &b).amax() < 1e-8);
    assert!((&lm.c - &c).amax() < 1e-8);
    assert!(lm.d.amax() < 1e-8);
    assert_eq!(lm.state_names, ["theta", "theta_rate"]);
    assert_eq!(lm.output_names, ["tip x (m)", "tip z (m)"]);
}

/// Newton finds the hanging (θ = 0) and inverted (θ = π) equilibria; the inverted one has
/// λ = −c/(2mL²) ± √((c/2mL²)² + g/L), one positive.
#[test]
fn pendulum_equilibria_by_newton() {
    let mut p = pendulum();
    let eq = find_equilibrium(&mut p, 0.0, &[0.3, -0.5], &EquilibriumOptions::default()).unwrap();
    assert!(eq.state[0].abs() < 1e-9 && eq.state[1].abs() < 1e-9 && eq.residual < 1e-9);
    let eq = find_equilibrium(&mut p, 0.0, &[2.9, 0.1], &EquilibriumOptions::default()).unwrap();
    assert!((eq.state[0] - std::f64::consts::PI).abs() < 1e-9);
    let lm = linearize(&mut p, 0.0, &eq.state, &LinearizeOptions::default()).unwrap();
    let ev = eigenvalues(&lm.a).unwrap();
    let s = p.c / (2.0 * p.m * p.l * p.l);
    let root = (s * s + p.g / p.l).sqrt();
    let mut re: Vec<f64> = ev.iter().map(|l| l.re).collect();
    re.sort_by(f64::total_cmp);
    assert!(
        (re[0] - (-s - root)).abs() < 1e-6 && (re[1] - (-s + root)).abs() < 1e-6,
        "{re:?}"
    );
}

/// A system whose rate never vanishes has no equilibrium: a named error with the residual.
#[test]
fn equilibrium_failure_reports_residual() {
    let mut p = pendulum();
    p.u = 50.0; // torque above m g L = 15.7 N·m: no static balance
    let err = find_equilibrium(
        &mut p,
        0.0,
        &[0.3, 0.0],
        &EquilibriumOptions {
            max_iterations: 20,
            ..Default::default()
        },
    )
    .unwrap_err();
    match err {
        AnalysisError::EquilibriumNotFound { residual, .. } => assert!(residual > 1.0),
        e => panic!("unexpected {e}"),
    }
}

#[test]
fn non_finite_operating_point_is_named() {
    let mut p = pendulum();
    let err = linearize(
        &mut p,
        0.0,
        &[0.1, f64::INFINITY],
        &LinearizeOptions::default(),
    )
    .unwrap_err();
    assert_eq!(
        err,
        AnalysisError::NonFiniteOperatingPoint {
            component: "theta_rate".into(),
            value: f64::INFINITY
        }
    );
    assert!(err.to_string().contains("theta_rate"));
}

/// Simulating the undamped linear oscillator to t = T/4 from (1, 0) lands at (0, −ω).
#[test]
fn simulate_to_quarter_period() {
    let w = 2.0;
    let mut s = Lti {
        a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]),
    };
    let mut x = [1.0, 0.0];
    simulate_to(&mut s, 0.0, &mut x, std::f64::consts::FRAC_PI_2 / w, 1e-3).unwrap();
    assert!(x[0].abs() < 1e-10 && (x[1] + w).abs() < 1e-10, "{x:?}");
}

/// The MATLAB and CSV exports carry every entry and name.
#[test]
fn exports_round_trip_entries() {
    let mut p = pendulum();
    let lm = linearize(&mut p, 0.5, &[0.4, 0.2], &LinearizeOptions::default()).unwrap();
    let m = lm.to_matlab();
    assert!(m.contains("A = [") && m.contains("state_names = {'theta', 'theta_rate'};"));
    assert!(m.contains("output_names = {'tip x (m)', 'tip z (m)'};"));
    assert!(m.contains(&format!("{:e}", lm.a[(1, 0)])));
    let csv = lm.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + 4 + 2 + 4 + 2);
    let a10: f64 = lines
        .iter()
        .find(|l| l.starts_with("A,1,0,"))
        .and_then(|l| l.rsplit(',').next())
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(a10, lm.a[(1, 0)]);
}

/// Modes of the damped oscillator: frequency, damping ratio and per-rev from the formula.
#[test]
fn mode_figures_of_a_damped_oscillator() {
    let (w, z, big_omega) = (10.0_f64, 0.05_f64, 4.0);
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
    let dofs = vec![DofInfo::plain("spring", 0, Some(1), 1.0)];
    let modes = modes_of(&a, &dofs, big_omega).unwrap();
    let wd = w * (1.0 - z * z).sqrt();
    for m in &modes {
        assert!((m.freq_rad_s - wd).abs() < 1e-10);
        assert!((m.freq_hz - wd / std::f64::consts::TAU).abs() < 1e-10);
        assert!((m.per_rev.unwrap() - wd / big_omega).abs() < 1e-10);
        assert!((m.damping_ratio - z).abs() < 1e-12);
        assert!((m.natural_freq_rad_s - w).abs() < 1e-10);
        assert_eq!(m.label, "spring");
    }
}

/// 2-DOF chain wall–k–m1–k–m2 with m2 ≫ m1: the low mode is the heavy mass, the high one the
/// light mass (energy participation), frequencies from the closed-form quadratic.
#[test]
fn chain_mode_labels_follow_energy() {
    let (k, m1, m2) = (100.0, 1.0, 50.0);
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
        -2.0 * k / m1, k / m1, 0.0, 0.0,
        k / m2, -k / m2, 0.0, 0.0,
    ]);
    let dofs = vec![
        DofInfo::plain("light", 0, Some(2), m1),
        DofInfo::plain("heavy", 1, Some(3), m2),
    ];
    let modes = modes_of(&a, &dofs, 0.0).unwrap();
    // det(K − ω² M) = 0: m1 m2 ω⁴ − k(m1 + 2 m2) ω² + k² = 0.
    let (qa, qb, qc) = (m1 * m2, -k * (m1 + 2.0 * m2), k * k);
    let d = (qb * qb - 4.0 * qa * qc).sqrt();
    let (lo, hi) = (
        ((-qb - d) / (2.0 * qa)).sqrt(),
        ((-qb + d) / (2.0 * qa)).sqrt(),
    );
    assert!((modes[0].freq_rad_s - lo).abs() < 1e-9 && (modes[3].freq_rad_s - hi).abs() < 1e-9);
    assert_eq!(modes[0].label, "heavy");
    assert_eq!(modes[3].label, "light");
    assert!(modes[0].per_rev.is_none());
    // A rotor at rest to rounding (a Newton equilibrium's Ω) has no per-rev values either.
    let at_rest = modes_of(&a, &dofs, 1.7e-22).unwrap();
    assert!(at_rest.iter().all(|m| m.per_rev.is_none()));
    let spinning = modes_of(&a, &dofs, 2.0).unwrap();
    assert!((spinning[0].per_rev.unwrap() - lo / 2.0).abs() < 1e-9);
}

/// The state Jacobian (and `linearize`'s A and B) reuses a held configuration's multibody work
/// for its velocity, controller and input columns ([`System::tangent_derivative_reusing`]); it
/// is the central difference of fresh evaluations to the rounding of the two derivatives over the step: per column
/// |ΔA| ≤ 64 ε max‖f(x ± h e_j)‖∞ / h. The fully articulated seed helicopter in vacuum and the
/// five-blade rotor of paper 001 in air (blade-element loads from the body velocities).
#[test]
fn the_state_jacobian_with_reuse_is_the_fresh_central_difference() {
    use crate::integrate::System;
    use crate::models::helicopter::Helicopter;
    use crate::scenario::Scenario;
    let mut full = Scenario::preset("seed-spinup").unwrap();
    for (k, v) in [
        ("rotor.speed.omega_set", "44.4"),
        ("rotor.flap.mode", "free"),
        ("rotor.lag.mode", "free"),
        ("rotor.feather.mode", "free"),
        ("rotor.feather.stiffness", "1e5"),
        ("rotor.lag.damping", "2000"),
        ("tail_rotor.enabled", "true"),
    ] {
        full.set(k, v).unwrap();
    }
    let in_air = Scenario::preset("five-blade-001").unwrap();
    for s in [full, in_air] {
        let mut h = Helicopter::new(&s).unwrap();
        let x0 = h.initial_state();
        let n = h.tangent_len();
        let rel = LinearizeOptions::default().rel_step;
        let mut a = DMatrix::zeros(n, n);
        state_jacobian(
            &mut h,
            0.0,
            &x0,
            rel,
            |h, j| h.tangent_scale(&x0, j),
            &mut a,
        )
        .unwrap();
        let lm = linearize(&mut h, 0.0, &x0, &LinearizeOptions::default()).unwrap();
        let (mut xp, mut xm) = (x0.clone(), x0.clone());
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        let mut reused = 0;
        for j in 0..n {
            let step = rel * h.tangent_scale(&x0, j).max(1.0);
            let mut dx = vec![0.0; n];
            dx[j] = step;
            h.retract(&x0, &dx, &mut xp);
            dx[j] = -step;
            h.retract(&x0, &dx, &mut xm);
            h.tangent_derivative(0.0, &xp, &mut fp).unwrap();
            h.tangent_derivative(0.0, &xm, &mut fm).unwrap();
            let f_max = fp.iter().chain(&fm).fold(0.0f64, |m, v| m.max(v.abs()));
            let tol = 64.0 * f64::EPSILON * f_max / step;
            let mut differs = false;
            for r in 0..n {
                let fresh = (fp[r] - fm[r]) / (2.0 * step);
                let d = (a[(r, j)] - fresh).abs();
                assert!(
                    d <= tol,
                    "{}: A[{r}, {j}] {} against {fresh} fresh (tolerance {tol:e})",
                    s.name,
                    a[(r, j)]
                );
                assert!(
                    (lm.a[(r, j)] - fresh).abs() <= tol,
                    "{}: linearize's A",
                    s.name
                );
                differs |= d > 0.0;
            }
            reused += usize::from(differs);
        }
        // B of `linearize` (the inputs moved at x₀) the same way.
        let m = Linearizable::input_len(&h);
        let mut u0 = vec![0.0f64; m];
        Linearizable::inputs(&h, &mut u0);
        for i in 0..m {
            let step = rel * u0[i].abs().max(1.0);
            let mut u = u0.clone();
            u[i] = u0[i] + step;
            Linearizable::set_inputs(&mut h, &u).unwrap();
            h.tangent_derivative(0.0, &x0, &mut fp).unwrap();
            u[i] = u0[i] - step;
            Linearizable::set_inputs(&mut h, &u).unwrap();
            h.tangent_derivative(0.0, &x0, &mut fm).unwrap();
            let f_max = fp.iter().chain(&fm).fold(0.0f64, |m, v| m.max(v.abs()));
            let tol = 64.0 * f64::EPSILON * f_max / step;
            for r in 0..n {
                let fresh = (fp[r] - fm[r]) / (2.0 * step);
                assert!(
                    (lm.b[(r, i)] - fresh).abs() <= tol,
                    "{}: B[{r}, {i}] {} against {fresh} fresh",
                    s.name,
                    lm.b[(r, i)]
                );
            }
        }
        Linearizable::set_inputs(&mut h, &u0).unwrap();
        // The reuse took place (a column from reused work differs in its last bits somewhere).
        assert!(
            reused > 0,
            "{}: no column differs from the fresh one",
            s.name
        );
    }
}
