//! Analyses of the full multibody helicopter against closed forms: the uncoupled flap and lag
//! roots of blades on a hub turning at constant speed, and Hammond's ground-resonance rotor
//! against its reduced multi-blade (Coleman) equations.
//!
//! Reduced equations (hub masses M_x, M_y including the N blades, springs k_x, k_y, dampers
//! c_x, c_y; blade first and second moments S, I about the lag hinge at offset e, lag damper c,
//! ω₀² = Ω² e S / I; ζ_c, ζ_s the cyclic lag coordinates):
//!   M_x ẍ + c_x ẋ + k_x x − (N S / 2) ζ̈_s = 0
//!   M_y ÿ + c_y ẏ + k_y y + (N S / 2) ζ̈_c = 0
//!   I (ζ̈_c + 2Ω ζ̇_s − Ω² ζ_c) + c (ζ̇_c + Ω ζ_s) + I ω₀² ζ_c + S ÿ = 0
//!   I (ζ̈_s − 2Ω ζ̇_c − Ω² ζ_s) + c (ζ̇_s − Ω ζ_c) + I ω₀² ζ_s − S ẍ = 0
//! (the sign convention of ζ only flips S, which leaves the eigenvalues unchanged).

use super::*;
use crate::scenario::Scenario;
use crate::scenario::test_support::heli;
use nalgebra::DMatrix;

fn hammond(settings: &[(&str, &str)]) -> Scenario {
    let mut s = Scenario::preset("hammond-gr").unwrap();
    for (k, v) in settings {
        s.set(k, v).unwrap();
    }
    s
}

/// Blades on a whirl tower (support fixed) at constant Ω, no gravity: per blade the flap root is
/// λ = ±iΩν_β with ν_β² = (I_z − I_x + e S)/I_y and the lag root is λ = −c/(2I_z) ±
/// i√(ω² − (c/2I_z)²) with ω² = Ω² e S / I_z, inertias about the hinge axes (x span, y flap,
/// z lag). The cyclic and differential blade patterns do not load the hub, so they are exact.
#[test]
fn blade_flap_and_lag_roots_on_a_whirl_tower() {
    let omega = 30.0;
    let s = hammond(&[
        ("fuselage.mount", "fixed"),
        ("rotor.flap.mode", "free"),
        ("rotor.speed.omega_set", "30.0"),
    ]);
    let rep = scenario_modes(&s, OperatingPoint::Initial, Frame::Rotating).unwrap();
    assert_eq!(rep.frame, Frame::Rotating);
    let b = &heli(&s).rotor.blade;
    let (m, r, e) = (b.mass, b.cg_radius, heli(&s).rotor.hinge_offset);
    let sb = m * r;
    let (ix, iy, iz) = (b.i_feather, b.i_flap + m * r * r, b.i_lag + m * r * r);
    let nu_b = ((iz - ix + e * sb) / iy).sqrt();
    let c = heli(&s).rotor.lag.damping;
    let w2 = omega * omega * e * sb / iz;
    let sig = c / (2.0 * iz);
    let lag = C64::new(-sig, (w2 - sig * sig).sqrt());
    let flap = C64::new(0.0, omega * nu_b);
    let count = |target: C64| {
        rep.modes
            .iter()
            .filter(|md| {
                let l = md.eigenvalue();
                (l - target).norm() < 1e-6 * target.norm()
                    || (l - target.conj()).norm() < 1e-6 * target.norm()
            })
            .count()
    };
    assert!(
        count(flap) >= 8,
        "flap root {flap} found {} times",
        count(flap)
    );
    assert!(count(lag) >= 6, "lag root {lag} found {} times", count(lag));
    let flap_mode = rep
        .modes
        .iter()
        .find(|md| (md.eigenvalue() - flap).norm() < 1e-6 * flap.norm())
        .unwrap();
    assert!(
        flap_mode.label.contains("flap") || flap_mode.label.contains("coning"),
        "{}",
        flap_mode.label
    );
    assert!((flap_mode.per_rev.unwrap() - nu_b).abs() < 1e-6);
}

/// The seed rotor turning at a constant 44.4 rad/s with paper 000 §5.2's lag hinge (its damper
/// 349.58 N·m·s/rad and the lag spring `seed-lag-cg` derives from §5.2), the nominal blade on
/// every blade (no per-blade mass or flap-angle differences), then `settings`.
fn seed_rotor_with_paper_lag(settings: &[(&str, &str)]) -> Scenario {
    let lag_spring = heli(&Scenario::preset("seed-lag-cg").unwrap())
        .rotor
        .lag
        .stiffness;
    let mut s = Scenario::preset("seed-spinup").unwrap();
    for (k, v) in [
        ("rotor.speed.mode", "constant"),
        ("rotor.speed.omega_set", "44.4"),
        ("rotor.lag.mode", "free"),
        ("rotor.lag.damping", "349.58"),
    ]
    .iter()
    .chain(settings)
    {
        s.set(k, v).unwrap();
    }
    s.set("rotor.lag.stiffness", &lag_spring.to_string())
        .unwrap();
    s.helicopter_mut().unwrap().rotor.blades.clear();
    s
}

/// Paper 000 §5.2, computed the way the paper states it: one blade of the seed rotor on a fixed
/// support ("the main and tail rotors are given in the form of a constraint") at Ω = 44.4 rad/s,
/// flap-hinge offset 0, no gravity; flap spring 46772 N·m/rad without damper, lag damper
/// 349.58 N·m·s/rad with the lag spring of `seed-lag-cg`. The paper finds flap 0 ± 48.8564i and
/// lag −1.5448 ± 35.376i. On the fixed support the blades do not load one another except through
/// the shaft, so every flap root and the three non-collective lag roots of the four blades are
/// the single blade's (the collective lag root moves with the shaft and its speed loop).
#[test]
fn seed_blade_reproduces_the_paper_000_section_5_2_roots() {
    let s = seed_rotor_with_paper_lag(&[("fuselage.mount", "fixed"), ("rotor.hinge_offset", "0")]);
    let rep = scenario_modes(&s, OperatingPoint::Initial, Frame::Rotating).unwrap();
    let near = |target: C64| {
        rep.modes
            .iter()
            .filter(|m| m.im > 0.0 && (m.eigenvalue() - target).norm() < 5e-3 * target.norm())
            .count()
    };
    let flap = C64::new(0.0, 48.8564);
    let lag = C64::new(-1.5448, 35.376);
    assert_eq!(near(flap), 4, "flap {flap}: {:?}", rep.modes);
    assert!(near(lag) >= 3, "lag {lag}: {:?}", rep.modes);
    // And closely: the blade was derived from these two roots.
    for m in rep.modes.iter().filter(|m| m.im > 0.0) {
        if (m.eigenvalue() - flap).norm() < 5e-3 * flap.norm() {
            assert!(
                (m.im - 48.8564).abs() < 2e-4 * 48.8564 && m.re.abs() < 1e-6,
                "{m:?}"
            );
        }
    }
}

/// The collective lag root couples with the shaft. Lag ζ positive back, hub angle perturbation φ:
/// each blade obeys I_ζ ζ̈ + c ζ̇ + (K + eSΩ²) ζ = (I_ζ + eS) φ̈ and the shaft
/// I_R φ̈ − N (I_ζ + eS) ζ̈₀ = Q, with I_R = I_h + N (I_ζ + 2eS + m e²). With the speed loop off
/// (Q = 0) the collective lag ζ₀ moves with the effective inertia I_ζ − N (I_ζ + eS)²/I_R: for the
/// seed rotor's light hub that is a tenth of I_ζ, and the root sits near 2.5/rev instead of
/// the blade's 0.8/rev.
#[test]
fn collective_lag_on_a_free_shaft_follows_the_coupled_formula() {
    let omega = 44.4;
    let s = seed_rotor_with_paper_lag(&[
        ("fuselage.mount", "fixed"),
        ("rotor.speed.kp", "0"),
        ("rotor.speed.ki", "0"),
        ("rotor.speed.kd", "0"),
    ]);
    let r = &heli(&s).rotor;
    let (b, e, n) = (&r.blade, r.hinge_offset, r.blade_count as f64);
    let sb = b.mass * b.cg_radius;
    let i_zeta = b.i_lag + b.mass * b.cg_radius.powi(2);
    let i_r = r.hub_inertia + n * (i_zeta + 2.0 * e * sb + b.mass * e * e);
    let i_eff = i_zeta - n * (i_zeta + e * sb).powi(2) / i_r;
    let k_eff = r.lag.stiffness + e * sb * omega * omega;
    let c = r.lag.damping;
    let sigma = c / (2.0 * i_eff);
    let expect = C64::new(-sigma, (k_eff / i_eff - sigma * sigma).sqrt());
    let rep = scenario_modes(&s, OperatingPoint::Initial, Frame::Rotating).unwrap();
    let found = rep
        .modes
        .iter()
        .filter(|m| m.im > 0.0)
        .min_by(|a, b| {
            (a.eigenvalue() - expect)
                .norm()
                .total_cmp(&(b.eigenvalue() - expect).norm())
        })
        .unwrap();
    assert!(
        (found.eigenvalue() - expect).norm() < 1e-4 * expect.norm(),
        "collective lag {} vs the coupled formula {expect}",
        found.eigenvalue()
    );
    // Far from the blade's own lag root: the coupling is not a small correction here.
    assert!(expect.im > 3.0 * 35.376, "{expect}");
}

/// The modes lesson's progressive lag sits well above the differential lag because the lag whirl
/// moves the hub in plane (docs/model.md §4). With the hub at the fuselage CG the whirl
/// frequencies follow ω = [Ω ± √(εΩ² + (1 − ε)ω_ζ²)]/(1 − ε), ε = N S²/(2 M I) with M the whole
/// free mass; with the fuselage made immovable (1e6 kg, 1e9 kg·m²) the blade's Ω ± ω_ζ returns.
#[test]
fn progressive_lag_rises_with_the_hub_in_plane_motion() {
    let omega = 44.4;
    let base = seed_rotor_with_paper_lag;
    // The fixed-frame cyclic lag roots (the two whirls), by frequency.
    let whirls = |s: &Scenario| -> (f64, f64) {
        let rep = scenario_modes(s, OperatingPoint::Equilibrium, Frame::MultiBlade).unwrap();
        let lag: Vec<f64> = rep
            .modes
            .iter()
            .filter(|m| m.im > 0.0 && m.role == DofRole::Blade)
            .filter(|m| m.participation.iter().any(|(d, _)| d.starts_with("lag 1")))
            .map(|m| m.im)
            .collect();
        let lo = lag.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = lag.iter().copied().fold(0.0, f64::max);
        (lo, hi)
    };
    let s = base(&[("rotor.hub_height", "0")]);
    let h = heli(&s);
    let (b, e, n) = (
        &h.rotor.blade,
        h.rotor.hinge_offset,
        h.rotor.blade_count as f64,
    );
    let sb = b.mass * b.cg_radius;
    let i = b.i_lag + b.mass * b.cg_radius.powi(2);
    let k = h.rotor.lag.stiffness + e * sb * omega * omega;
    let w_zeta = (k / i).sqrt();
    let mass = h.fuselage.mass + h.rotor.hub_mass + n * b.mass;
    let eps = n * sb * sb / (2.0 * mass * i);
    let root = (eps * omega * omega + (1.0 - eps) * w_zeta * w_zeta).sqrt();
    let (pro, reg) = ((omega + root) / (1.0 - eps), (omega - root) / (1.0 - eps));
    let (lo, hi) = whirls(&s);
    // The lag damper (σ ≈ 1.5/s) and the soft holds shift the undamped formula by ≈ 1e-3.
    assert!((hi - pro).abs() < 3e-3 * pro, "progressive {hi} vs {pro}");
    assert!((lo - reg).abs() < 3e-3 * pro, "regressive {lo} vs {reg}");
    assert!(
        hi > 1.02 * (omega + w_zeta),
        "{hi}: the coupling is not small"
    );
    // An immovable fuselage: the hub stays put and the blade's own frequency returns.
    let s = base(&[
        ("fuselage.mass", "1e6"),
        ("fuselage.ixx", "1e9"),
        ("fuselage.iyy", "1e9"),
        ("fuselage.izz", "1e9"),
    ]);
    let (lo, hi) = whirls(&s);
    assert!(
        (hi - (omega + w_zeta)).abs() < 1e-3 * hi,
        "{hi} vs {}",
        omega + w_zeta
    );
    assert!(
        (lo - (omega - w_zeta)).abs() < 1e-3 * hi,
        "{lo} vs {}",
        omega - w_zeta
    );
}

/// The modes lesson's labels name what a rotor mode moves besides the blades, and the page's
/// "flap & lag only" filter keeps the coupled modes: the progressive lag whirl moves the hub (and
/// with it the fuselage), and the collective lag turns the shaft against the speed loop, so that
/// the shaft leads it. Removing each coupling (an immovable fuselage; a shaft of 1e9 kg·m²) brings
/// back the plain blade mode at the blade's own root −c/(2I) ± i√(k/I − σ²).
#[test]
fn modes_lesson_labels_name_the_coupled_partners() {
    let omega = 44.4;
    let blade_view = |s: &Scenario| {
        scenario_modes(
            s,
            OperatingPoint::Equilibrium,
            Frame::RotatingFromMultiBlade,
        )
        .unwrap()
        .modes
    };
    let find = |modes: &[crate::analysis::Mode], name: &str| {
        modes
            .iter()
            .find(|m| m.im > 0.0 && m.label.starts_with(name))
            .cloned()
            .unwrap_or_else(|| {
                panic!(
                    "no {name} in {:?}",
                    modes.iter().map(|m| &m.label).collect::<Vec<_>>()
                )
            })
    };
    let s = seed_rotor_with_paper_lag(&[]);
    let modes = blade_view(&s);
    let pro = find(&modes, "progressive lag");
    assert_eq!(pro.label, "progressive lag + airframe");
    assert_eq!(
        pro.family, "progressive lag",
        "plots group it with the plain root"
    );
    assert!(
        1.0 - pro.blade_share >= crate::analysis::modes::PARTNER_SHARE,
        "{}",
        pro.blade_share
    );
    assert!(pro.is_rotor_mode());
    let col = find(&modes, "collective lag");
    assert_eq!(col.label, "collective lag + shaft");
    assert_eq!(col.family, "collective lag");
    assert_eq!(col.role, DofRole::Drive, "the shaft leads it");
    assert!(col.is_rotor_mode(), "shown with the flap and lag roots");

    // The blade's own lag root, from its hinge numbers.
    let h = heli(&s);
    let b = &h.rotor.blade;
    let i = b.i_lag + b.mass * b.cg_radius.powi(2);
    let k = h.rotor.lag.stiffness + h.rotor.hinge_offset * b.mass * b.cg_radius * omega * omega;
    let sigma = h.rotor.lag.damping / (2.0 * i);
    let own = C64::new(-sigma, (k / i - sigma * sigma).sqrt());

    let fixed = seed_rotor_with_paper_lag(&[
        ("fuselage.mass", "1e6"),
        ("fuselage.ixx", "1e9"),
        ("fuselage.iyy", "1e9"),
        ("fuselage.izz", "1e9"),
    ]);
    let pro = find(&blade_view(&fixed), "progressive lag");
    assert_eq!(pro.label, "progressive lag");
    assert!(
        (pro.eigenvalue() - own).norm() < 1e-3 * own.norm(),
        "{} vs {own}",
        pro.eigenvalue()
    );

    let stiff_shaft = seed_rotor_with_paper_lag(&[("rotor.hub_inertia", "1e9")]);
    let col = find(&blade_view(&stiff_shaft), "collective lag");
    assert_eq!(col.label, "collective lag");
    assert_eq!(col.role, DofRole::Blade);
    assert!(
        (col.eigenvalue() - own).norm() < 1e-3 * own.norm(),
        "{} vs {own}",
        col.eigenvalue()
    );
}

/// The reduced Coleman state matrix [x, y, ζ_c, ζ_s, rates] of the module documentation.
fn reduced_coleman(s: &Scenario, omega: f64) -> DMatrix<f64> {
    let n = heli(s).rotor.blade_count as f64;
    let b = &heli(s).rotor.blade;
    let st = &heli(s).stand;
    let sb = b.mass * b.cg_radius;
    let ib = b.i_lag + b.mass * b.cg_radius * b.cg_radius;
    let c = heli(s).rotor.lag.damping;
    let e = heli(s).rotor.hinge_offset;
    let w0sq = omega * omega * e * sb / ib;
    let (mx, my) = (st.mass_x + n * b.mass, st.mass_y + n * b.mass);
    let h = n * sb / 2.0;
    // M q̈ + C q̇ + K q = 0, q = [x, y, ζc, ζs].
    #[rustfmt::skip]
    let mm = DMatrix::from_row_slice(4, 4, &[
        mx, 0.0, 0.0, -h,
        0.0, my, h, 0.0,
        0.0, sb, ib, 0.0,
        -sb, 0.0, 0.0, ib,
    ]);
    #[rustfmt::skip]
    let cc = DMatrix::from_row_slice(4, 4, &[
        st.damping_x, 0.0, 0.0, 0.0,
        0.0, st.damping_y, 0.0, 0.0,
        0.0, 0.0, c, 2.0 * ib * omega,
        0.0, 0.0, -2.0 * ib * omega, c,
    ]);
    let kz = ib * (w0sq - omega * omega);
    #[rustfmt::skip]
    let kk = DMatrix::from_row_slice(4, 4, &[
        st.stiffness_x, 0.0, 0.0, 0.0,
        0.0, st.stiffness_y, 0.0, 0.0,
        0.0, 0.0, kz, c * omega,
        0.0, 0.0, -c * omega, kz,
    ]);
    let mi = mm.try_inverse().unwrap();
    let mut a = DMatrix::zeros(8, 8);
    a.view_mut((0, 4), (4, 4))
        .copy_from(&DMatrix::identity(4, 4));
    a.view_mut((4, 0), (4, 4)).copy_from(&(-&mi * kk));
    a.view_mut((4, 4), (4, 4)).copy_from(&(-&mi * cc));
    a
}

/// The multi-blade modes of the full multibody Hammond rotor contain the eight roots of the
/// reduced Coleman equations, and the regressive lag mode is labeled as such.
#[test]
fn hammond_mbc_modes_contain_reduced_coleman_roots() {
    let s = hammond(&[]);
    let omega = heli(&s).rotor.speed.omega_set;
    let rep = scenario_modes(&s, OperatingPoint::Equilibrium, Frame::Auto).unwrap();
    assert_eq!(rep.frame, Frame::MultiBlade);
    assert!(rep.equilibrium_residual.unwrap() < 1e-8);
    let reduced = eigenvalues(&reduced_coleman(&s, omega)).unwrap();
    for r in &reduced {
        let best = rep
            .modes
            .iter()
            .map(|m| (m.eigenvalue() - r).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 1e-5 * r.norm(),
            "reduced root {r} missing (nearest {best:e})"
        );
    }
    let nu =
        (heli(&s).rotor.hinge_offset * heli(&s).rotor.blade.mass * heli(&s).rotor.blade.cg_radius
            / (heli(&s).rotor.blade.i_lag
                + heli(&s).rotor.blade.mass * heli(&s).rotor.blade.cg_radius.powi(2)))
        .sqrt();
    let reg: Vec<&Mode> = rep
        .modes
        .iter()
        .filter(|m| m.label.starts_with("regressive lag"))
        .collect();
    assert!(
        !reg.is_empty(),
        "labels: {:?}",
        rep.modes.iter().map(|m| &m.label).collect::<Vec<_>>()
    );
    assert!(
        reg.iter()
            .all(|m| (m.freq_rad_s - omega * (1.0 - nu)).abs() < 0.25 * omega * (1.0 - nu))
    );
}

/// Floquet of the full fixed-frame multibody model over one revolution agrees with the
/// eigenvalues of its time-invariant multi-blade matrix (isotropic rotor).
#[test]
fn hammond_floquet_agrees_with_mbc() {
    let s = hammond(&[]);
    let rep = scenario_modes(&s, OperatingPoint::Equilibrium, Frame::MultiBlade).unwrap();
    let fl = scenario_floquet(&s).unwrap();
    assert_eq!(fl.frame, "fixed (multi-blade coordinates)");
    for m in fl
        .modes
        .iter()
        .filter(|m| m.mode.natural_freq_rad_s > 1e-3 && m.mode.re > -50.0)
    {
        let l = m.mode.eigenvalue();
        let best = rep
            .modes
            .iter()
            .map(|e| (e.eigenvalue() - l).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 1e-4 * l.norm().max(1.0),
            "Floquet {l} ({}) has no MBC match ({best:e})",
            m.mode.label
        );
    }
}

fn reduced_max_re(s: &Scenario, omega: f64) -> f64 {
    eigenvalues(&reduced_coleman(s, omega))
        .unwrap()
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Undamped (no lag or stand dampers) the rotor is unstable in bands of Ω around
/// ω_hub/(1 − ν_ζ), with edges found from the reduced equations, and neutrally stable outside.
#[test]
fn undamped_hammond_unstable_in_a_band() {
    let s = hammond(&[
        ("rotor.lag.damping", "0"),
        ("stand.damping_x", "0"),
        ("stand.damping_y", "0"),
    ]);
    let unstable = |w: f64| reduced_max_re(&s, w) > 1e-9;
    let n = heli(&s).rotor.blade_count as f64;
    let b = &heli(&s).rotor.blade;
    let wx = (heli(&s).stand.stiffness_x / (heli(&s).stand.mass_x + n * b.mass)).sqrt();
    let ib = b.i_lag + b.mass * b.cg_radius.powi(2);
    let nu = (heli(&s).rotor.hinge_offset * b.mass * b.cg_radius / ib).sqrt();
    let center = wx / (1.0 - nu);
    assert!(
        unstable(center),
        "reduced model stable at ω_x/(1 − ν) = {center}"
    );
    let edge = |mut stable: f64, mut unst: f64| {
        for _ in 0..40 {
            let mid = 0.5 * (stable + unst);
            if unstable(mid) {
                unst = mid
            } else {
                stable = mid
            }
        }
        0.5 * (stable + unst)
    };
    let lo = edge(4.0, center);
    let below = lo - 0.5;
    assert!(!unstable(below));
    let probe = [below, center, 4.5];
    let pts = stability(&s, &probe).unwrap();
    assert!(pts.iter().all(|p| p.method == "eigen"));
    assert!(pts[0].max_re < 1e-5, "Ω = {below}: {}", pts[0].max_re);
    let expected = reduced_max_re(&s, center);
    assert!(
        (pts[1].max_re - expected).abs() < 1e-3 * expected,
        "growth {} vs reduced {expected}",
        pts[1].max_re
    );
    assert!(pts[2].max_re < 1e-5);
}

/// With one lag damper out the multi-blade system stays periodic: stability() switches to
/// Floquet, and the nominal rotor is analyzed by eigenvalues.
#[test]
fn damper_out_uses_floquet() {
    let s = hammond(&[("rotor.blades.2.lag_damping", "0")]);
    let pts = stability(&s, &[21.0]).unwrap();
    assert_eq!(pts[0].method, "floquet");
    assert!(pts[0].max_re.is_finite());
    let nominal = stability(&hammond(&[]), &[21.0]).unwrap();
    assert_eq!(nominal[0].method, "eigen");
    // Losing a damper can only remove damping from the least stable mode here.
    assert!(pts[0].max_re > nominal[0].max_re - 1e-6);
}

#[test]
fn bad_inputs_are_named_errors() {
    let s = hammond(&[]);
    let spec = SweepSpec {
        param: "rotor.no_such_key".into(),
        from: 1.0,
        to: 2.0,
        steps: 3,
        spacing: Spacing::Linear,
    };
    let e = scenario_locus(&s, spec, OperatingPoint::Initial, Frame::Auto)
        .err()
        .unwrap();
    assert!(e.to_string().contains("rotor.no_such_key"), "{e}");
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from: 1.0,
        to: 2.0,
        steps: 0,
        spacing: Spacing::Linear,
    };
    let e = scenario_locus(&s, spec, OperatingPoint::Initial, Frame::Auto)
        .err()
        .unwrap();
    assert_eq!(
        e,
        AnalysisError::EmptySweep {
            param: OMEGA_KEY.into()
        }
    );
    let e = operating_point(&s, OperatingPoint::Time(f64::NAN))
        .err()
        .unwrap();
    assert!(e.to_string().contains("at (time)"));
}

/// A locus finished on several threads is the stepped one, bit for bit: each value's model and
/// eigen-decomposition do not depend on the others, and the tracking runs in order, also after
/// values stepped one at a time.
#[test]
fn a_locus_finished_on_threads_is_the_stepped_locus() {
    let s = hammond(&[]);
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from: 10.0,
        to: 30.0,
        steps: 21,
        spacing: Spacing::Linear,
    };
    let sweep = || {
        scenario_locus(
            &s,
            spec.clone(),
            OperatingPoint::Equilibrium,
            Frame::MultiBlade,
        )
        .unwrap()
    };
    let mut stepped = sweep();
    while stepped.step().unwrap().is_some() {}
    for threads in [2, 3] {
        let mut threaded = sweep();
        threaded.step().unwrap();
        threaded.step().unwrap();
        threaded.finish_on(threads).unwrap();
        assert!(threaded.is_done());
        assert_eq!(threaded.points(), stepped.points(), "{threads} threads");
    }
}

/// A value that fails stops a threaded sweep with the error a stepped one gives, keeping the
/// points before it.
#[test]
fn a_threaded_locus_stops_at_the_first_failing_value() {
    let s = hammond(&[]);
    let spec = SweepSpec {
        param: "rotor.lag.damping".into(),
        from: 4000.0,
        to: -4000.0,
        steps: 9,
        spacing: Spacing::Linear,
    };
    let sweep =
        || scenario_locus(&s, spec.clone(), OperatingPoint::Initial, Frame::MultiBlade).unwrap();
    let mut stepped = sweep();
    let stepped_error = loop {
        match stepped.step() {
            Ok(Some(_)) => {}
            Ok(None) => panic!("a negative lag damping is refused"),
            Err(e) => break e,
        }
    };
    assert_eq!(
        stepped.points().len(),
        5,
        "4000 down to 0 N·m·s/rad are accepted"
    );
    let mut threaded = sweep();
    assert_eq!(threaded.finish_on(3).err(), Some(stepped_error));
    assert_eq!(threaded.points(), stepped.points());
}

/// A root locus over rotor speed keeps each branch continuous: consecutive points of one
/// branch are closer than any jump to another branch would be.
#[test]
fn locus_over_rotor_speed_is_tracked() {
    let s = hammond(&[]);
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from: 10.0,
        to: 30.0,
        steps: 21,
        spacing: Spacing::Linear,
    };
    let mut sweep =
        scenario_locus(&s, spec, OperatingPoint::Equilibrium, Frame::MultiBlade).unwrap();
    let mut n = 0;
    while sweep.step().unwrap().is_some() {
        n += 1;
    }
    assert_eq!(n, 21);
    let pts = sweep.into_points();
    for w in pts.windows(2) {
        for (b, m) in w[1].modes.iter().enumerate() {
            let here = (m.eigenvalue() - w[0].modes[b].eigenvalue()).norm();
            assert!(
                here < 3.0,
                "branch {b} jumps by {here} between Ω = {} and {}",
                w[0].param,
                w[1].param
            );
        }
        assert!((w[1].param - w[0].param - 1.0).abs() < 1e-12);
    }
}

/// The modes lesson's helicopter (seed-spinup with lag hinges free, fuselage on its holds) at
/// Ω = 50 rad/s, seen on the blades through the multi-blade system.
/// - Every blade mode is stable: flap undamped, lag damped, nothing in the model feeds energy
///   in. (Freezing the periodic blade-coordinate system at one azimuth instead gives the
///   progressive flap σ ≈ +0.04 1/s.)
/// - The progressive flap mode is at (ν_β + 1)Ω ≈ 102 rad/s in the fixed frame, far from every
///   fuselage mode (≤ 8 rad/s), so on the blades it is within 1.5 % of the differential flap,
///   which loads the hub not at all: each blade flaps at ν_β Ω.
/// - Its blade frequency is its fixed-frame frequency less Ω.
#[test]
fn rotating_view_of_the_multiblade_modes_is_stable_and_blade_consistent() {
    let mut s = Scenario::preset("seed-spinup").unwrap();
    for (k, v) in [
        ("rotor.lag.mode", "free"),
        ("rotor.lag.stiffness", "1.4187e5"),
        ("rotor.lag.damping", "349.58"),
        ("rotor.speed.mode", "constant"),
        ("rotor.speed.omega0", "50"),
        ("rotor.speed.omega_set", "50"),
    ] {
        s.set(k, v).unwrap();
    }
    let at = OperatingPoint::Equilibrium;
    let blades = scenario_modes(&s, at, Frame::RotatingFromMultiBlade).unwrap();
    let fixed = scenario_modes(&s, at, Frame::MultiBlade).unwrap();
    assert_eq!(blades.frame, Frame::RotatingFromMultiBlade);
    let freq = |rep: &ModesReport, label: &str| {
        rep.modes
            .iter()
            .find(|m| m.im > 0.0 && m.label == label)
            .unwrap_or_else(|| panic!("no {label} mode"))
            .im
    };
    let blade_modes = blades.modes.iter().filter(|m| {
        ["flap", "lag", "coning"]
            .iter()
            .any(|w| m.label.contains(w))
    });
    for m in blade_modes {
        assert!(m.re <= 1e-6, "{} has σ = {}", m.label, m.re);
    }
    let omega = blades.omega;
    assert!((omega - 50.0).abs() < 1e-6);
    let progressive = freq(&blades, "progressive flap");
    let differential = freq(&blades, "differential flap");
    assert!(
        (progressive / differential - 1.0).abs() < 0.015,
        "progressive flap {progressive} rad/s on the blades, differential {differential}"
    );
    let in_fixed = freq(&fixed, "progressive flap");
    assert!((progressive - (in_fixed - omega)).abs() < 1e-9);
}

/// Every DOF has a typed role (no study matches labels): blade hinges are `Blade`, hub rotations
/// `Drive`, the speed-loop and hold states `Controller`, the fuselage and stand `Airframe`; and
/// each mode carries the role of its leading DOF.
#[test]
fn dofs_and_modes_carry_typed_roles() {
    let mut s = Scenario::preset("seed-spinup").unwrap();
    s.set("rotor.speed.mode", "constant").unwrap();
    let op = operating_point(&s, OperatingPoint::Equilibrium).unwrap();
    let dofs = op.model.dofs();
    for d in &dofs {
        let want = if d.label.contains("blade") {
            DofRole::Blade
        } else if d.label.contains("hub rotation") {
            DofRole::Drive
        } else if d.label.contains("integral") || d.label.contains("filter") {
            DofRole::Controller
        } else {
            DofRole::Airframe
        };
        assert_eq!(d.role, want, "{}", d.label);
    }
    for role in [
        DofRole::Blade,
        DofRole::Drive,
        DofRole::Controller,
        DofRole::Airframe,
    ] {
        assert!(dofs.iter().any(|d| d.role == role), "no {role:?} DOF");
    }
    let report = scenario_modes(&s, OperatingPoint::Equilibrium, Frame::Rotating).unwrap();
    for m in &report.modes {
        let lead = &m.participation[0].0;
        let d = dofs.iter().find(|d| &d.label == lead).unwrap();
        assert_eq!(m.role, d.role, "{}: led by {lead}", m.label);
    }
}

/// The seed helicopter in air turns a two-bladed tail rotor at 5.25 = 21/4 times the main rotor's
/// speed, so the whole system repeats only after 4 main-rotor revolutions: the Floquet analysis
/// runs over that common period, and the two rotors' azimuths (one along the orbit, one of a
/// rotor against the other: speed loops hold no phase) are the only neutral multipliers, left
/// out of the verdict.
#[test]
fn seed_in_air_floquet_runs_over_the_common_period_of_both_rotors() {
    let s = Scenario::preset("seed-in-air").unwrap();
    let h = s.helicopter().unwrap();
    assert_eq!(h.tail_rotor.gearing, 5.25);
    let omega = h.rotor.speed.omega_set;
    let fl = scenario_floquet(&s).unwrap();
    assert_eq!(fl.revolutions, 4);
    assert!((fl.period - 4.0 * std::f64::consts::TAU / omega).abs() < 1e-9 * fl.period);
    let neutral: Vec<_> = fl
        .modes
        .iter()
        .filter(|m| m.along_orbit || m.rotor_phase)
        .collect();
    assert_eq!(neutral.len(), 2, "the two rotors' azimuths");
    for m in &neutral {
        assert!((m.multiplier_abs - 1.0).abs() < 1e-3, "{}", m.mode.label);
    }
    assert_eq!(fl.verdict, Verdict::Stable);
    assert!(fl.max_multiplier < 1.0 - 1e-3);
}

/// The common period of rotors at whole and at fractional speed ratios, and none for an
/// irrational ratio.
#[test]
fn rotors_share_a_period_after_the_denominator_of_their_speed_ratio() {
    let omega = 40.0;
    for (ratios, want) in [
        (vec![], 1),
        (vec![2.0], 1),
        (vec![5.25], 4),
        (vec![7.0 / 3.0], 3),
        (vec![1.5, 5.25], 4),
        (vec![-0.5], 2),
    ] {
        let got =
            super::studies::common_revolutions(omega, ratios.iter().map(|r| r * omega)).unwrap();
        assert_eq!(got, want, "speed ratios {ratios:?}");
    }
    let err = super::studies::common_revolutions(omega, [std::f64::consts::PI * omega].into_iter())
        .unwrap_err();
    assert!(err.to_string().contains("3.141593"), "{err}");
}

/// The two frames of a fan diagram share their equilibria (each found once): their points are
/// those of each frame's sweep run alone, bit for bit, whichever sweep reaches a speed first
/// (run to the end one after the other, or a value at a time in turn as the page does).
#[test]
fn a_fan_diagrams_frames_share_their_operating_points_bit_for_bit() {
    let s = hammond(&[]);
    let spec = SweepSpec {
        param: OMEGA_KEY.into(),
        from: 10.0,
        to: 30.0,
        steps: 5,
        spacing: Spacing::Linear,
    };
    let mut alone = s.clone();
    alone.set("rotor.speed.mode", "constant").unwrap();
    let at = OperatingPoint::Equilibrium;
    let rotating_alone = scenario_locus(&alone, spec.clone(), at, Frame::RotatingFromMultiBlade)
        .unwrap()
        .run()
        .unwrap();
    let fixed_alone = scenario_locus(&alone, spec.clone(), at, Frame::MultiBlade)
        .unwrap()
        .run()
        .unwrap();
    // One after the other.
    let (mut rotating, fixed) = campbell_sweeps(&s, spec.clone(), at).unwrap();
    let mut fixed = fixed.expect("hammond-gr has four blades");
    rotating.finish().unwrap();
    fixed.finish().unwrap();
    assert_eq!(rotating.points(), &rotating_alone[..]);
    assert_eq!(fixed.points(), &fixed_alone[..]);
    // In turn, a value at a time.
    let (mut rotating, fixed) = campbell_sweeps(&s, spec, at).unwrap();
    let mut fixed = fixed.unwrap();
    while !(rotating.is_done() && fixed.is_done()) {
        if !fixed.is_done() {
            fixed.step().unwrap();
        }
        if !rotating.is_done() {
            rotating.step().unwrap();
        }
    }
    assert_eq!(rotating.points(), &rotating_alone[..]);
    assert_eq!(fixed.points(), &fixed_alone[..]);
}
