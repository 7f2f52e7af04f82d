//! Benchmark: the cost of blade-element aerodynamics. Times the seed helicopter (`seed-spinup`,
//! 4 blades) at its full speed in vacuum and with the aerodynamics on every blade (15 stations,
//! uniform inflow, NACA 23012), interleaved, and the five-blade rotor of paper 001
//! (`five-blade-hover`) in vacuum and in air. Short samples of 0.5 s alternate between the two,
//! 31 of each; prints the fastest sample of each side and their ratio (on a shared machine the
//! fastest is the one least disturbed), and the medians. Target (issue: rotor aerodynamics): the seed helicopter in air at most 2× its vacuum
//! step. A bench binary (harness = false): `cargo bench -p rotorlab-core --bench aero`.

use rotorlab::models::Simulation;
use rotorlab::scenario::Scenario;
use std::hint::black_box;
use std::time::Instant;

const SECONDS: f64 = 0.5;
/// Samples of each side.
const SAMPLES: usize = 31;

/// Wall time per step, µs, of one run of `s` for [`SECONDS`].
fn per_step(s: &Scenario) -> f64 {
    let steps = (SECONDS / s.run.dt).round() as usize;
    let mut sim = Simulation::new(s).expect("the scenario builds");
    let start = Instant::now();
    for _ in 0..steps {
        sim.step().expect("the scenario runs");
    }
    black_box(sim.state());
    start.elapsed().as_secs_f64() * 1e6 / steps as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn fastest(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Interleaved samples (µs per step) of `vacuum` and `air`: fastest and median of each.
fn compare(name: &str, vacuum: &Scenario, air: &Scenario) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..SAMPLES {
        a.push(per_step(vacuum));
        b.push(per_step(air));
    }
    let (fa, fb) = (fastest(&a), fastest(&b));
    let (ma, mb) = (median(a), median(b));
    println!(
        "{name}: vacuum {fa:.2} µs per RK4 step, in air {fb:.2} µs: {:.2}× (fastest of {SAMPLES}); \
         medians {ma:.2} and {mb:.2} µs ({:.2}×); {:.0}× real time at 1 ms",
        fb / fa,
        mb / ma,
        1e3 / mb
    );
}

fn main() {
    let mut vacuum = Scenario::preset("seed-spinup").expect("preset");
    for (k, v) in [
        ("rotor.speed.mode", "constant"),
        ("rotor.speed.omega_set", "44.4"),
    ] {
        vacuum.set(k, v).expect("valid");
    }
    let mut air = vacuum.clone();
    for (k, v) in [
        ("rotor.aero.enabled", "true"),
        ("rotor.aero.airfoil", "naca23012"),
        ("rotor.aero.stations", "15"),
        ("rotor.aero.inflow", "uniform"),
        ("rotor.collective", "0.1"),
    ] {
        air.set(k, v).expect("valid");
    }
    compare("seed-spinup at 44.4 rad/s (4 blades, flap)", &vacuum, &air);
    let air5 = Scenario::preset("five-blade-hover").expect("preset");
    let mut vacuum5 = air5.clone();
    vacuum5.set("rotor.aero.enabled", "false").expect("valid");
    compare("five-blade-hover (5 blades, flap and lag)", &vacuum5, &air5);
}
