//! The aerodynamics module against formulas: section loads, airfoils over the whole circle,
//! stations and momentum inflow.

use super::*;
use nalgebra::Vector3;
use std::f64::consts::PI;

fn thin() -> Polar {
    Polar::new(&Airfoil::Thin {
        lift_slope: 2.0 * PI,
        drag: 0.01,
    })
}

/// The load is lift normal to the in-plane flow and drag along it: |F| = qc√(C_L² + C_D²),
/// F·ŵ = qc C_D, and the span-wise flow carries nothing.
#[test]
fn section_load_is_lift_normal_and_drag_along_the_flow() {
    let polar = thin();
    let (rho, chord) = (1.2, 0.4);
    let w = Vector3::new(3.0, -50.0, 4.0);
    let load = section_load(&polar, rho, chord, 0.02, 1.0, w);
    let u = w.y.hypot(w.z);
    let q = 0.5 * rho * u * u;
    let alpha = (w.z / -w.y).atan() + 0.02;
    let (cl, cd) = (2.0 * PI * alpha, 0.01);
    let f = load.force;
    assert_eq!(f.x, 0.0);
    assert!((f.norm() - q * chord * cl.hypot(cd)).abs() < 1e-12 * f.norm());
    let along = (f.y * w.y + f.z * w.z) / u;
    assert!((along - q * chord * cd).abs() < 1e-12 * f.norm());
    // Head-on flow at positive pitch lifts up.
    let head_on = section_load(&polar, rho, chord, 0.1, 1.0, Vector3::new(0.0, -50.0, 0.0));
    assert!(head_on.force.z > 0.0 && head_on.force.y < 0.0);
    // No flow, no load; a share of 0 leaves the drag only.
    assert_eq!(
        section_load(&polar, rho, chord, 0.1, 1.0, Vector3::zeros()).force,
        Vector3::zeros()
    );
    let drag_only = section_load(&polar, rho, chord, 0.1, 0.0, Vector3::new(0.0, -50.0, 0.0));
    assert!((drag_only.force.y + q_of(rho, 50.0) * chord * 0.01).abs() < 1e-12);
    assert_eq!(drag_only.force.z, 0.0);
}

fn q_of(rho: f64, u: f64) -> f64 {
    0.5 * rho * u * u
}

/// The thin airfoil is C_L = aα, mirrored every π (reverse flow), C_D constant.
#[test]
fn thin_airfoil_is_linear_and_mirrored_in_reverse_flow() {
    let polar = thin();
    for a in [-0.3, -0.01, 0.0, 0.05, 0.2] {
        let c = polar.coefficients(a);
        assert!((c.lift - 2.0 * PI * a).abs() < 1e-12);
        let r = polar.coefficients(a + PI);
        assert!((r.lift - 2.0 * PI * a).abs() < 1e-9);
        assert_eq!(c.drag, 0.01);
    }
}

/// The NACA 23012 table: the attached line C_L = 6.0447 (α + 1.2°), C_D and C_M continuous over
/// the whole circle (no step larger than the steepest slope allows between samples 0.01° apart),
/// equal at ±180°, stall below 2 in C_L, drag positive and at most about 2.1 (a flat plate
/// normal to the flow).
#[test]
fn naca23012_is_continuous_over_the_whole_circle() {
    let polar = Polar::new(&Airfoil::Naca23012);
    for deg in [-8.0_f64, -2.0, 0.0, 4.0, 10.0] {
        let c = polar.coefficients(deg.to_radians());
        let want = 6.0447 * (deg + 1.2).to_radians();
        assert!(
            (c.lift - want).abs() < 1e-9,
            "{deg}°: C_L {} against {want}",
            c.lift
        );
    }
    let a = polar.coefficients(-PI);
    let b = polar.coefficients(PI - 1e-12);
    assert!((a.lift - b.lift).abs() < 1e-9 && (a.drag - b.drag).abs() < 1e-9);
    let mut prev = polar.coefficients(-PI);
    let (mut cl_max, mut cd_max) = (0.0_f64, 0.0_f64);
    for k in 1..=36000 {
        let alpha = (-180.0 + 0.01 * k as f64).to_radians();
        let c = polar.coefficients(alpha);
        // Steepest knot-to-knot slopes: 0.225 per degree in C_L (the stall break), 0.08 in C_D
        // (stall) and 0.045 in C_M (reverse flow, 175°…180°).
        assert!((c.lift - prev.lift).abs() <= 0.00226, "C_L step at {alpha}");
        assert!((c.drag - prev.drag).abs() <= 0.0008, "C_D step at {alpha}");
        assert!(
            (c.moment - prev.moment).abs() <= 0.0005,
            "C_M step at {alpha}"
        );
        assert!(c.drag > 0.0);
        cl_max = cl_max.max(c.lift.abs());
        cd_max = cd_max.max(c.drag);
        prev = c;
    }
    assert!(
        cl_max <= 1.7 + 1e-12 && cd_max < 2.1,
        "C_L max {cl_max}, C_D max {cd_max}"
    );
}

/// Strips cover the span, and the lift share stops at the tip-loss radius.
#[test]
fn stations_cover_the_span_and_stop_lift_at_b_r() {
    let st = stations(1.0, 5.0, 8, 0.95);
    let total: f64 = st.iter().map(|s| s.width).sum();
    assert!((total - 4.0).abs() < 1e-12);
    assert!((st[0].radius - 1.25).abs() < 1e-12);
    let lifting: f64 = st.iter().map(|s| s.width * s.lift_share).sum();
    assert!((lifting - (0.95 * 5.0 - 1.0)).abs() < 1e-12);
}

/// Momentum inflow: in hover v_i = √(T/(2ρA)); in fast forward flight v_i → T/(2ρAV); and the
/// rate of the uniform-inflow state vanishes there.
#[test]
fn momentum_inflow_hover_and_forward_flight() {
    let (t, rho, r) = (20000.0, 1.225, 5.0);
    let area = PI * r * r;
    let hover = momentum_inflow(t, rho, area, DiscFlow::default());
    assert!((hover - (t / (2.0 * rho * area)).sqrt()).abs() < 1e-12 * hover);
    assert!(uniform_inflow_rate(hover, t, rho, r, DiscFlow::default()).abs() < 1e-9);
    let fast = DiscFlow {
        inplane: 60.0,
        axial: 0.0,
    };
    let v = momentum_inflow(t, rho, area, fast);
    assert!((v * fast.total(v) - t / (2.0 * rho * area)).abs() < 1e-9);
    assert!((v - t / (2.0 * rho * area * 60.0)).abs() < 0.01 * v);
    assert!(uniform_inflow_rate(v, t, rho, r, fast).abs() < 1e-9);
    // Climb lowers the induced velocity: v_i = −V_c/2 + √((V_c/2)² + v_h²).
    let climb = DiscFlow {
        inplane: 0.0,
        axial: 5.0,
    };
    let vc = momentum_inflow(t, rho, area, climb);
    let want = -2.5 + (2.5f64 * 2.5 + hover * hover).sqrt();
    assert!((vc - want).abs() < 1e-9 * want);
}

/// Momentum theory in hover reduces to C_T = (σa/2)(θ/3 − λ/2), λ = √(C_T/2), and C_P to
/// C_T λ + σC_D0/8; in forward flight it satisfies Glauert's equation.
#[test]
fn momentum_theory_closed_forms() {
    let (sigma, a, theta, cd0) = (0.08, 6.0, 0.12, 0.008);
    let h = momentum_theory(sigma, a, theta, cd0, 1.0, 0.0, 0.0);
    assert!((h.inflow - (h.thrust / 2.0).sqrt()).abs() < 1e-12);
    assert!((h.thrust - 0.5 * sigma * a * (theta / 3.0 - h.inflow / 2.0)).abs() < 1e-14);
    assert!((h.power - (h.thrust * h.inflow + sigma * cd0 / 8.0)).abs() < 1e-14);
    let f = momentum_theory(sigma, a, theta, cd0, 0.97, 0.3, 0.01);
    let glauert = 0.01 + f.thrust / (2.0 * 0.3f64.hypot(f.inflow));
    assert!((f.inflow - glauert).abs() < 1e-12);
}

/// Pitt–Peters in steady flow with no moments: the mean is Glauert's momentum inflow, the
/// lateral gradient vanishes and the fore–aft gradient is the wake-skew factor
/// v_c/v₀ = (15π/32) tan(χ/2), χ = atan(V_p/(V_c + v₀)) (Pitt & Peters 1981), reached by
/// integrating the states from rest.
#[test]
fn pitt_peters_settles_on_glauert_and_the_wake_skew_factor() {
    let (t, rho, r) = (20000.0, 1.225, 5.0);
    let area = PI * r * r;
    let loads = DiscLoads {
        thrust: t,
        lateral: 0.0,
        longitudinal: 0.0,
    };
    for (inplane, axial) in [(0.0, 0.0), (10.0, 1.0), (30.0, -2.0), (60.0, 0.0)] {
        let flow = DiscFlow { inplane, axial };
        let mut v = PittPetersInflow::default();
        let dt = 1e-3;
        for _ in 0..200_000 {
            // RK2 (midpoint) is plenty for a first-order system with time constants ≥ 0.05 s.
            let k1 = pitt_peters_rate(v, loads, rho, r, flow);
            let mid = PittPetersInflow {
                mean: v.mean + 0.5 * dt * k1.mean,
                lateral: v.lateral + 0.5 * dt * k1.lateral,
                longitudinal: v.longitudinal + 0.5 * dt * k1.longitudinal,
            };
            let k2 = pitt_peters_rate(mid, loads, rho, r, flow);
            v.mean += dt * k2.mean;
            v.lateral += dt * k2.lateral;
            v.longitudinal += dt * k2.longitudinal;
        }
        let glauert = momentum_inflow(t, rho, area, flow);
        assert!(
            (v.mean - glauert).abs() < 1e-9 * glauert,
            "V_p {inplane}: v0 {} against Glauert {glauert}",
            v.mean
        );
        assert!(v.lateral.abs() < 1e-12);
        let chi = inplane.atan2(axial + glauert);
        let kappa = 15.0 * PI / 32.0 * (chi / 2.0).tan();
        assert!(
            (v.longitudinal - kappa * glauert).abs() < 1e-9 * glauert,
            "V_p {inplane}: v_c/v0 {} against (15π/32) tan(χ/2) = {kappa}",
            v.longitudinal / v.mean
        );
    }
}

/// In hover and in axial flow the Pitt–Peters mean is the uniform model exactly (same apparent
/// mass 8/(3π), no skew), and a gradient with no moment to hold it decays with the time
/// constant M_g R/(V_m L̃⁻¹) = 16R/(45π v₀) of hover (V_m = 2v₀, L̃ = 2).
#[test]
fn pitt_peters_in_axial_flow_is_uniform_inflow_with_gradient_time_constant() {
    let (t, rho, r) = (20000.0, 1.225, 5.0);
    let area = PI * r * r;
    let hover = (t / (2.0 * rho * area)).sqrt();
    let loads = DiscLoads {
        thrust: t,
        lateral: 0.0,
        longitudinal: 0.0,
    };
    for (mean, axial) in [(0.5 * hover, 0.0), (hover, 0.0), (2.0, 4.0)] {
        let flow = DiscFlow {
            inplane: 0.0,
            axial,
        };
        let v = PittPetersInflow {
            mean,
            lateral: 0.0,
            longitudinal: 0.0,
        };
        let pp = pitt_peters_rate(v, loads, rho, r, flow).mean;
        let uniform = uniform_inflow_rate(mean, t, rho, r, flow);
        assert!((pp - uniform).abs() < 1e-12 * uniform.abs().max(1.0));
    }
    let delta = 0.1;
    for v in [
        PittPetersInflow {
            mean: hover,
            lateral: delta,
            longitudinal: 0.0,
        },
        PittPetersInflow {
            mean: hover,
            lateral: 0.0,
            longitudinal: delta,
        },
    ] {
        let rate = pitt_peters_rate(v, loads, rho, r, DiscFlow::default());
        let decay = -delta * 45.0 * PI * hover / (16.0 * r);
        let got = rate.lateral + rate.longitudinal;
        assert!(
            (got - decay).abs() < 1e-12 * decay.abs(),
            "{got} against {decay}"
        );
    }
}

/// A first moment of thrust drives its own gradient: more thrust on one side, more downwash
/// there (steady v_s = L̃₂₂ S_s/(ρA V_m), L̃₂₂ = 4/(1 + cos χ)), and the rates stay finite in
/// descent through the own wake.
#[test]
fn pitt_peters_moments_drive_their_gradients() {
    let (rho, r) = (1.225, 5.0);
    let area = PI * r * r;
    let flow = DiscFlow {
        inplane: 20.0,
        axial: 0.5,
    };
    let mean = 4.0;
    let loads = DiscLoads {
        thrust: 0.0,
        lateral: 3000.0,
        longitudinal: 0.0,
    };
    let vt = flow.total(mean);
    let through = flow.axial + mean;
    let vm = (flow.inplane.powi(2) + through * (flow.axial + 2.0 * mean)) / vt;
    let cos_chi = through / vt;
    let want = 4.0 / (1.0 + cos_chi) * 3000.0 / (rho * area * vm);
    let v = PittPetersInflow {
        mean,
        lateral: want,
        longitudinal: 0.0,
    };
    assert!(pitt_peters_rate(v, loads, rho, r, flow).lateral.abs() < 1e-9);
    for axial in [-3.0, -8.0, -50.0] {
        let f = DiscFlow {
            inplane: 0.0,
            axial,
        };
        let rate = pitt_peters_rate(v, loads, rho, r, f);
        assert!(rate.mean.is_finite() && rate.lateral.is_finite() && rate.longitudinal.is_finite());
    }
}

/// The branch-free arc tangent of the strip loop agrees with the standard library's to a few
/// units in the last place over every octant, at the reduction's boundaries, on the axes and
/// signed zeros, and for tiny and huge ratios.
#[test]
fn strip_arc_tangent_matches_the_standard_library() {
    let mut values = vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-300,
        -1e-300,
        1e300,
        -1e300,
        5e-324,
        -5e-324,
        f64::MAX,
        -f64::MAX,
    ];
    for t in [
        0.198_912_367_379_658,
        0.414_213_562_373_095,
        0.668_178_637_919_299,
    ] {
        for d in [-1e-15, 0.0, 1e-15] {
            values.push(t + d);
            values.push(1.0 / (t + d));
        }
    }
    // A deterministic spread over 16 decades and both signs.
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..20_000 {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        let unit = (seed >> 11) as f64 / (1u64 << 53) as f64;
        let sign = if seed & 1 == 0 { 1.0 } else { -1.0 };
        values.push(sign * 10f64.powf(16.0 * unit - 8.0));
    }
    let mut worst: f64 = 0.0;
    for (k, &y) in values.iter().enumerate() {
        for &x in values.iter().skip(k % 97).step_by(97) {
            let (got, want) = (angle::atan2(y, x), y.atan2(x));
            assert_eq!(
                got.is_sign_negative(),
                want.is_sign_negative(),
                "sign at ({y}, {x})"
            );
            let err = (got - want).abs() / want.abs().max(f64::MIN_POSITIVE);
            worst = worst.max(err);
        }
    }
    assert!(worst < 4.0 * f64::EPSILON, "worst relative error {worst:e}");
}
