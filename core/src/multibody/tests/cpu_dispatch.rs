//! The passes compiled for x86-64-v3 (AVX2, FMA), which the public entry points run where the CPU
//! has them, against the same passes compiled as built: the same bits, in the accelerations, the
//! velocities, the world transforms and the articulated inertias, on trees that reach every joint
//! path. (On a CPU without AVX2, or a target other than x86-64, both are the code as built and
//! the test holds trivially.)

use super::common::*;
use super::cross_check::hinge_cases_tree;
use super::held_configuration::{mixed_chain, set_loads};
use crate::multibody::dynamics::{forward_dynamics_as_built, velocity_passes_as_built};
use crate::multibody::*;

fn assert_same_state(model: &Model, dispatched: &Data, built: &Data, what: &str) {
    assert_eq!(dispatched.qdd, built.qdd, "{what}: q̈");
    for i in 1..model.n_bodies() {
        let name = model.body_name(i);
        assert_eq!(dispatched.v[i], built.v[i], "{what}: v of {name}");
        assert_eq!(dispatched.a[i], built.a[i], "{what}: a of {name}");
        assert_eq!(dispatched.ia[i], built.ia[i], "{what}: I^A of {name}");
        assert_eq!(dispatched.pa[i], built.pa[i], "{what}: p^A of {name}");
    }
}

fn check_tree(model: &Model) {
    for seed in [3, 17, 40] {
        let (q, v) = sample_state(model, seed);
        let tau: Vec<f64> = (0..model.nv()).map(|i| (i as f64 * 1.3).cos()).collect();
        let (mut dispatched, mut built) = (model.make_data(), model.make_data());
        set_loads(model, &mut dispatched, &v);
        set_loads(model, &mut built, &v);
        forward_dynamics(model, &mut dispatched, &q, &v, &tau).unwrap();
        forward_dynamics_as_built(model, &mut built, &q, &v, &tau).unwrap();
        assert_same_state(model, &dispatched, &built, "forward dynamics");
        for i in 1..model.n_bodies() {
            assert_eq!(
                dispatched.body_transform(i),
                built.body_transform(i),
                "world transform of {}",
                model.body_name(i)
            );
        }

        // The velocity passes at the held configuration, from other velocities and forces.
        let v1: Vec<f64> = v.iter().map(|x| 0.5 - 1.5 * x).collect();
        let tau1: Vec<f64> = tau.iter().map(|t| 2.0 * t - 0.25).collect();
        set_loads(model, &mut dispatched, &v1);
        set_loads(model, &mut built, &v1);
        forward_dynamics_at_held_configuration(model, &mut dispatched, &q, &v1, &tau1).unwrap();
        velocity_passes_as_built(model, &mut built, &q, &v1, &tau1).unwrap();
        assert_same_state(model, &dispatched, &built, "velocity passes");
    }
}

#[test]
fn the_dispatched_passes_compute_the_bits_of_the_passes_as_built() {
    #[cfg(target_arch = "x86_64")]
    eprintln!(
        "x86-64-v3 passes {}",
        // The dispatch's own condition (AVX2, FMA, BMI1/2, LZCNT, F16C, POPCNT, SSE4.2…).
        if pulp::x86::V3::is_available() {
            "in use: compared against the baseline build"
        } else {
            "not available on this CPU: both sides are the baseline build"
        }
    );
    check_tree(&helicopter_tree());
    check_tree(&mixed_chain());
    check_tree(&hinge_cases_tree());
}
