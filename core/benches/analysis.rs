//! Analysis benchmarks on the full seed-spinup helicopter (free fuselage, 4 blades with flap,
//! lag and feather, 2-bladed tail rotor, holds and speed controllers): one linearization (A
//! by central differences in the tangent space) plus the eigen-decomposition with
//! eigenvectors, one eigen-decomposition alone, and a 200-point root locus over the rotor
//! speed (scenario rebuilt, linearized, decomposed, labeled and branch-tracked per point), on
//! one thread and on every core (`LocusSweep::finish`).
//! Target: the 200-point locus under 100 ms natively.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::DMatrix;
use rotorlab::analysis::{
    Frame, Linearizable, LinearizeOptions, OMEGA_KEY, OperatingPoint, Spacing, SweepSpec,
    eigen_decomposition, linearize, scenario_locus, state_jacobian,
};
use rotorlab::integrate::System;
use rotorlab::models::helicopter::Helicopter;
use rotorlab::scenario::Scenario;
use std::hint::black_box;

fn seed() -> Scenario {
    let mut s = Scenario::preset("seed-spinup").expect("seed-spinup is a built-in preset");
    s.set(OMEGA_KEY, "44.4")
        .expect("omega_set is a scenario key");
    s
}

/// A of `heli` about `x` at t = 0 into `a` (central differences, the studies' step).
fn jacobian(heli: &mut Helicopter, x: &[f64], a: &mut DMatrix<f64>) {
    state_jacobian(heli, 0.0, x, 1e-6, |h, j| h.tangent_scale(x, j), a).expect("linearizes");
}

/// 200 rotor speeds from 10 to 44.4 rad/s.
fn omega_sweep() -> SweepSpec {
    SweepSpec {
        param: OMEGA_KEY.into(),
        from: 10.0,
        to: 44.4,
        steps: 200,
        spacing: Spacing::Linear,
    }
}

fn bench(c: &mut Criterion) {
    let s = seed();
    let mut heli = Helicopter::new(&s).expect("the preset builds");
    let x0 = heli.initial_state();
    let n = heli.tangent_len();
    eprintln!("seed-spinup: state {} tangent {n}", heli.state_len());
    let mut a = DMatrix::zeros(n, n);
    c.bench_function("analysis/linearize_A_plus_eigen_seed_spinup", |b| {
        b.iter(|| {
            jacobian(&mut heli, &x0, &mut a);
            black_box(eigen_decomposition(&a).expect("decomposes"))
        })
    });
    c.bench_function("analysis/linearize_ABCD_seed_spinup", |b| {
        b.iter(|| {
            black_box(
                linearize(&mut heli, 0.0, &x0, &LinearizeOptions::default()).expect("linearizes"),
            )
        })
    });
    jacobian(&mut heli, &x0, &mut a);
    c.bench_function("analysis/eigen_decomposition_seed_spinup", |b| {
        b.iter(|| black_box(eigen_decomposition(&a).expect("decomposes")))
    });
    c.bench_function("analysis/eigenvalues_only_seed_spinup", |b| {
        b.iter(|| black_box(rotorlab::analysis::eigenvalues(&a).expect("decomposes")))
    });
    // The fully articulated variant (flap, lag and feather hinges on every main blade, the
    // tail rotor on; pitch-link stiffness 1e5 N·m/rad and lag damper 2000 N·m·s/rad are
    // benchmark guesses): close to the size of paper 000's linear model.
    let mut free = s.clone();
    for (k, v) in [
        ("rotor.flap.mode", "free"),
        ("rotor.lag.mode", "free"),
        ("rotor.feather.mode", "free"),
        ("rotor.feather.stiffness", "1e5"),
        ("rotor.lag.damping", "2000"),
        ("tail_rotor.enabled", "true"),
    ] {
        free.set(k, v).expect("hinge modes are scenario keys");
    }
    let mut hf = Helicopter::new(&free).expect("the free variant builds");
    let xf = hf.initial_state();
    let nf = hf.tangent_len();
    eprintln!("seed-spinup fully articulated: tangent {nf}");
    let mut af = DMatrix::zeros(nf, nf);
    c.bench_function("analysis/linearize_A_plus_eigen_seed_spinup_full", |b| {
        b.iter(|| {
            jacobian(&mut hf, &xf, &mut af);
            black_box(eigen_decomposition(&af).expect("decomposes"))
        })
    });
    jacobian(&mut hf, &xf, &mut af);
    c.bench_function("analysis/linearize_A_seed_spinup_full", |b| {
        b.iter(|| {
            jacobian(&mut hf, &xf, &mut af);
            black_box(&af);
        })
    });
    c.bench_function("analysis/eigen_decomposition_seed_spinup_full", |b| {
        b.iter(|| black_box(eigen_decomposition(&af).expect("decomposes")))
    });
    c.bench_function("analysis/build_and_label_seed_spinup_full", |b| {
        b.iter(|| {
            let h = Helicopter::new(&free).expect("builds");
            black_box(h.dofs())
        })
    });
    let mut g = c.benchmark_group("analysis/locus");
    g.sample_size(10);
    g.bench_function("locus_200_points_seed_spinup", |b| {
        b.iter(|| {
            let spec = omega_sweep();
            let sweep = scenario_locus(&s, spec, OperatingPoint::Initial, Frame::Rotating)
                .expect("sweep starts");
            black_box(sweep.run().expect("sweep runs"))
        })
    });
    for (name, threads) in [
        ("locus_200_points_seed_spinup_full", None),
        ("locus_200_points_seed_spinup_full_one_thread", Some(1)),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let spec = omega_sweep();
                let mut sweep =
                    scenario_locus(&free, spec, OperatingPoint::Initial, Frame::Rotating)
                        .expect("sweep starts");
                match threads {
                    Some(t) => sweep.finish_on(t),
                    None => sweep.finish(),
                }
                .expect("sweep runs");
                black_box(sweep.into_points())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
