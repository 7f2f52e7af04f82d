//! Multi-blade coordinates and ground resonance on Coleman's rotor model (hub on isotropic
//! springs, N lagging blades), against the reduced Coleman equations.
//!
//! With hub z = x + iy and cyclic lag ξ = ζ_1c + iζ_1s the fixed-frame equations of the
//! isotropic rotor are (I = m r², ω₀² = Ω² e / r, M_t = M + N m)
//!   [M_t s² + c_h s + k] Z + i (N m r / 2) s² X = 0,
//!   −i m r s² Z + [I (s − iΩ)² + c (s − iΩ) + I ω₀²] X = 0,
//! so the coupled roots solve det(s) = P_h(s) P_b(s) − (N m² r² / 2) s⁴ = 0. Collective and
//! differential lag decouple: I s² + c s + I ω₀² = 0. Undamped, s = iω gives the real quartic
//! f(ω) = (k − M_t ω²) I (ω₀² − (ω − Ω)²) − (N m² r² / 2) ω⁴, and the rotor is unstable exactly
//! where f has complex roots (a band of Ω around the coalescence Ω (1 − ν) = ω_hub).

use super::test_systems::ColemanRotor;
use super::*;
use nalgebra::DMatrix;
use std::f64::consts::TAU;

fn state_at(sys: &ColemanRotor, psi: f64) -> Vec<f64> {
    let mut x = vec![0.0; sys.state_len()];
    x[2 * sys.ndof()] = psi;
    x
}

use crate::integrate::System;

fn mbc_matrix(sys: &mut ColemanRotor, psi: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let x = state_at(sys, psi);
    let lm = linearize(sys, 0.0, &x, &LinearizeOptions::default()).unwrap();
    let t = MbcTransform::new(&sys.dofs(), sys.tangent_len(), 0).unwrap();
    let am = t.transform_state_matrix(&lm.a, psi, sys.omega).unwrap();
    (lm.a, am)
}

/// det(s) of the reduced equations, and a scale to judge it by.
fn coleman_det(sys: &ColemanRotor, s: C64) -> (C64, f64) {
    let i = C64::new(0.0, 1.0);
    let nb = sys.n_blades as f64;
    let mt = sys.hub_mass + nb * sys.m;
    let inertia = sys.m * sys.r * sys.r;
    let w0sq = sys.omega * sys.omega * sys.e / sys.r;
    let ph = s * s * mt + s * sys.c_hub + sys.k;
    let sr = s - i * sys.omega;
    let pb = sr * sr * inertia + sr * sys.c_lag[0] + inertia * w0sq;
    let coupling = s.powi(4) * (nb * sys.m * sys.m * sys.r * sys.r / 2.0);
    (ph * pb - coupling, ph.norm() * pb.norm() + coupling.norm())
}

/// The closed-form inverse of the tangent map is L's inverse at any azimuth and speed (the
/// rates' column block −T⁻¹ Ω T′ T⁻¹ included).
#[test]
fn inverse_tangent_map_inverts_the_tangent_map() {
    let sys = ColemanRotor::hammond_like(20.0, 4000.0);
    let t = MbcTransform::new(&sys.dofs(), sys.tangent_len(), 0).unwrap();
    for (psi, omega) in [(0.0, 20.0), (0.7, 20.0), (2.9, 44.4), (-1.3, 5.0)] {
        let (l, _) = t.tangent_maps(psi, omega);
        let li = t.inverse_tangent_map(psi, omega);
        let eye = DMatrix::<f64>::identity(l.nrows(), l.ncols());
        assert!((&li * &l - &eye).amax() < 1e-13, "L⁻¹ L at ψ = {psi}");
        assert!((&l * &li - &eye).amax() < 1e-13, "L L⁻¹ at ψ = {psi}");
    }
}

/// The state matrix in multi-blade coordinates, formed group by group, is L⁻¹ (A L − L̇) of
/// the dense matrices, for any A (here every entry different) at any azimuth and speed.
#[test]
fn transform_state_matrix_is_the_dense_formula() {
    let sys = ColemanRotor::hammond_like(20.0, 4000.0);
    let n = sys.tangent_len();
    let t = MbcTransform::new(&sys.dofs(), n, 0).unwrap();
    let a = DMatrix::from_fn(n, n, |r, c| {
        ((r * 7 + c * 13) % 17) as f64 - 8.0 + 0.01 * c as f64
    });
    for (psi, omega) in [(0.0, 20.0), (0.7, 20.0), (2.9, 44.4), (-1.3, 5.0)] {
        let (l, ld) = t.tangent_maps(psi, omega);
        let li = t.inverse_tangent_map(psi, omega);
        let dense = &li * (&a * &l - ld);
        let am = t.transform_state_matrix(&a, psi, omega).unwrap();
        let err = (&am - &dense).amax();
        assert!(
            err <= 1e-12 * dense.amax(),
            "ψ = {psi}, Ω = {omega}: {err:e}"
        );
    }
}

/// A(ψ) in blade coordinates is periodic; in multi-blade coordinates it is constant.
#[test]
fn mbc_of_isotropic_rotor_is_time_invariant() {
    let mut sys = ColemanRotor::hammond_like(20.0, 4000.0);
    let (a0, am0) = mbc_matrix(&mut sys, 0.0);
    let scale = am0.amax();
    for psi in [0.3, 1.1, 2.0, 4.4] {
        let (a, am) = mbc_matrix(&mut sys, psi);
        assert!(
            (&a - &a0).amax() > 1e-2 * a0.amax(),
            "A(ψ) should vary with ψ"
        );
        assert!(
            (&am - &am0).amax() < 1e-8 * scale,
            "A_M varies by {:e}",
            (&am - &am0).amax() / scale
        );
    }
}

/// With one lag damper out the rotor is anisotropic: A_M then varies with ψ (so the check
/// above can fail) and Floquet is needed.
#[test]
fn mbc_of_rotor_with_damper_out_is_periodic() {
    let mut sys = ColemanRotor::hammond_like(20.0, 4000.0);
    sys.c_lag[2] = 0.0;
    let (_, am0) = mbc_matrix(&mut sys, 0.0);
    let (_, am1) = mbc_matrix(&mut sys, 0.7);
    assert!((&am1 - &am0).amax() > 1e-3 * am0.amax());
}

/// Eigenvalues of A_M are the roots of the reduced Coleman determinant (or its conjugate), the
/// collective/differential lag roots λ = −c/(2I) ± i√(ω₀² − (c/2I)²), and the azimuth's zero;
/// the mode labels name them in the fixed frame.
#[test]
fn mbc_eigenvalues_solve_the_reduced_coleman_equations() {
    let mut sys = ColemanRotor::hammond_like(25.0, 4000.0);
    let (_, am) = mbc_matrix(&mut sys, 0.4);
    let t = MbcTransform::new(&sys.dofs(), sys.tangent_len(), 0).unwrap();
    let modes = modes_of(&am, &t.mbc_dofs(&sys.dofs()), sys.omega).unwrap();
    let inertia = sys.m * sys.r * sys.r;
    let sigma = -sys.c_lag[0] / (2.0 * inertia);
    let w0sq = sys.omega * sys.omega * sys.e / sys.r;
    let lag = C64::new(sigma, (w0sq - sigma * sigma).sqrt());
    let (mut coupled, mut uncoupled, mut zero) = (0, 0, 0);
    for m in &modes {
        let l = m.eigenvalue();
        let (d, sc) = coleman_det(&sys, l);
        let (dc, scc) = coleman_det(&sys, l.conj());
        if l.norm() < 1e-6 {
            zero += 1;
        } else if d.norm() < 1e-9 * sc || dc.norm() < 1e-9 * scc {
            coupled += 1;
        } else {
            assert!(
                (l - lag).norm() < 1e-7 * lag.norm() || (l - lag.conj()).norm() < 1e-7 * lag.norm(),
                "stray root {l}"
            );
            assert!(
                m.label == "collective lag" || m.label == "differential lag",
                "label {}",
                m.label
            );
            uncoupled += 1;
        }
    }
    assert_eq!((coupled, uncoupled, zero), (8, 4, 1));
    // ν = √(e/r); the regressive lag mode sits near Ω(1 − ν) in the fixed frame.
    let reg = modes
        .iter()
        .filter(|m| m.label.starts_with("regressive lag"))
        .map(|m| m.freq_rad_s)
        .collect::<Vec<_>>();
    let target = sys.omega * (1.0 - sys.nu_lag());
    assert!(
        reg.iter().any(|w| (w - target).abs() < 0.15 * target),
        "regressive lag at {reg:?}, Ω(1 − ν) = {target}"
    );
}

/// Floquet analysis of the blade-coordinate (periodic) model gives the same exponents as the
/// eigenvalues of the constant MBC matrix, frequencies resolved in the fixed frame.
#[test]
fn floquet_and_mbc_agree_for_isotropic_rotor() {
    let mut sys = ColemanRotor::hammond_like(25.0, 4000.0);
    let (_, am) = mbc_matrix(&mut sys, 0.0);
    let ev = eigenvalues(&am).unwrap();
    let x0 = state_at(&sys, 0.0);
    let fl = floquet(
        &mut sys,
        0.0,
        &x0,
        &FloquetOptions {
            steps: 1024,
            ..FloquetOptions::new(TAU / 25.0)
        },
    )
    .unwrap();
    assert_eq!(fl.frame, "fixed (multi-blade coordinates)");
    for m in &fl.modes {
        let l = m.mode.eigenvalue();
        let best = ev
            .iter()
            .map(|e| (e - l).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 1e-4 * (1.0 + l.norm()),
            "Floquet {l} (share {}) has no MBC match ({best:e})",
            m.harmonic_share
        );
    }
}

/// Number of real roots of the undamped quartic f(ω), by its companion matrix.
fn coleman_quartic_roots(sys: &ColemanRotor) -> Vec<C64> {
    let nb = sys.n_blades as f64;
    let mt = sys.hub_mass + nb * sys.m;
    let inertia = sys.m * sys.r * sys.r;
    let w = sys.omega;
    let w0sq = w * w * sys.e / sys.r;
    // (k − M_t ω²) I (ω₀² − Ω² + 2Ωω − ω²) − (N m² r²/2) ω⁴, coefficients of ω⁴ … ω⁰.
    let g = [-inertia, 2.0 * inertia * w, inertia * (w0sq - w * w)];
    let c4 = -mt * g[0] - nb * sys.m * sys.m * sys.r * sys.r / 2.0;
    let c3 = -mt * g[1];
    let c2 = sys.k * g[0] - mt * g[2];
    let c1 = sys.k * g[1];
    let c0 = sys.k * g[2];
    let comp = DMatrix::from_row_slice(
        4,
        4,
        &[
            -c3 / c4,
            -c2 / c4,
            -c1 / c4,
            -c0 / c4,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
        ],
    );
    eigenvalues(&comp).unwrap()
}

fn undamped_unstable(omega: f64) -> bool {
    let sys = ColemanRotor::hammond_like(omega, 0.0);
    coleman_quartic_roots(&sys)
        .iter()
        .any(|r| r.im.abs() > 1e-9 * r.norm())
}

fn band_edge(mut stable: f64, mut unstable: f64) -> f64 {
    for _ in 0..50 {
        let mid = 0.5 * (stable + unstable);
        if undamped_unstable(mid) {
            unstable = mid
        } else {
            stable = mid
        }
    }
    0.5 * (stable + unstable)
}

/// The undamped rotor is unstable in a band of Ω around ω_hub/(1 − ν) and neutrally stable
/// outside it; inside, the growth rate is the largest \|Im ω\| of the quartic's roots.
#[test]
fn undamped_rotor_unstable_in_band() {
    let probe = ColemanRotor::hammond_like(1.0, 0.0);
    let center = probe.hub_frequency() / (1.0 - probe.nu_lag());
    assert!(undamped_unstable(center) && !undamped_unstable(4.0) && !undamped_unstable(40.0));
    let lo = band_edge(4.0, center);
    let hi = band_edge(40.0, center);
    assert!(lo < center && center < hi && hi - lo > 0.5);
    let run = |omega: f64| {
        let mut sys = ColemanRotor::hammond_like(omega, 0.0);
        let x0 = state_at(&sys, 0.0);
        floquet(
            &mut sys,
            0.0,
            &x0,
            &FloquetOptions {
                steps: 1024,
                ..FloquetOptions::new(TAU / omega)
            },
        )
        .unwrap()
    };
    let mid = 0.5 * (lo + hi);
    let fl = run(mid);
    let growth = coleman_quartic_roots(&ColemanRotor::hammond_like(mid, 0.0))
        .iter()
        .map(|r| r.im.abs())
        .fold(0.0, f64::max);
    assert_eq!(fl.verdict, Verdict::Unstable);
    assert!(
        (fl.max_re - growth).abs() < 1e-4 * growth,
        "Floquet growth {} vs {growth}",
        fl.max_re
    );
    for omega in [lo - 0.5, hi + 0.5, 8.0, 35.0] {
        let fl = run(omega);
        assert!(fl.max_re < 1e-6, "Ω = {omega}: max re {}", fl.max_re);
    }
}
