//! A run that records every step reuses each sample's model evaluation as the next RK4 step's
//! first stage (`Simulation::try_sample`, `Rk4::step_with_first_stage`). That must change
//! nothing: the states of a run sampled every step, every third step and never are the same bit
//! for bit, a guard that stops a run stops it at the same step either way, and a change of the
//! model between a sample and the step is not stepped with the stale stage.

use rotorlab::models::Simulation;
use rotorlab::scenario::Scenario;

/// The state after `steps` steps of `scenario`, sampling before every `every`-th step (0: never),
/// with the number of steps that reused a sample's evaluation; or the step at which the run
/// stopped and its error.
fn run(
    scenario: &Scenario,
    steps: usize,
    every: usize,
) -> Result<(Vec<f64>, u64), (usize, String)> {
    let mut sim = Simulation::new(scenario).expect("builds");
    let mut out = vec![0.0; sim.channel_names().len()];
    for k in 0..steps {
        if every > 0 && k % every == 0 {
            sim.sample(&mut out);
        }
        sim.step().map_err(|e| (k, e.to_string()))?;
    }
    Ok((sim.state().to_vec(), sim.reused_first_stages()))
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn sampling_every_step_leaves_the_trajectory_bit_for_bit() {
    // (preset, settings, steps, whether its samples evaluate the model: the helicopter's do;
    // a timeline (five-blade-001's script) may change an input before the step, so no reuse).
    for (preset, sets, steps, reuses) in [
        ("seed-spinup", &[][..], 400, true),
        ("hammond-gr", &[][..], 400, true),
        ("seed-in-air", &[][..], 200, true),
        ("five-blade-hover", &[("air.wind_x", "-30")][..], 200, true),
        ("trms-pid", &[][..], 400, false),
        ("quad-figure8", &[][..], 400, false),
        ("five-blade-001", &[][..], 200, false),
    ] {
        let mut s = Scenario::preset(preset).expect("preset");
        for (k, v) in sets {
            s.set(k, v).expect("valid");
        }
        let (never, none) = run(&s, steps, 0).expect("runs");
        assert_eq!(none, 0);
        for every in [1, 3] {
            let (sampled, reused) = run(&s, steps, every).expect("runs");
            assert_eq!(
                bits(&sampled),
                bits(&never),
                "{preset}, sampled every {every}"
            );
            let expected = if reuses {
                steps.div_ceil(every) as u64
            } else {
                0
            };
            assert_eq!(reused, expected, "{preset}, sampled every {every}");
        }
    }
}

#[test]
fn a_guard_stops_a_sampled_run_at_the_same_step() {
    // Ground resonance without lag dampers at 27 rad/s: the lag passes ±90° and the run stops.
    let mut s = Scenario::preset("hammond-gr").expect("preset");
    s.set("rotor.lag.damping", "0").unwrap();
    s.set("rotor.speed.omega_set", "27").unwrap();
    s.set("rotor.speed.omega0", "27").unwrap();
    let never = run(&s, 20_000, 0).expect_err("the guard stops it");
    let sampled = run(&s, 20_000, 1).expect_err("the guard stops it");
    assert_eq!(never, sampled);
}

#[test]
fn a_change_between_sample_and_step_is_not_stepped_with_the_stale_stage() {
    let s = Scenario::preset("seed-spinup").expect("preset");
    let mut out = vec![0.0; 0];
    let mut step_after = |change: bool, sample: bool| {
        let mut sim = Simulation::new(&s).expect("builds");
        out.resize(sim.channel_names().len(), 0.0);
        for _ in 0..50 {
            sim.step().unwrap();
        }
        if sample {
            sim.sample(&mut out);
        }
        if change {
            // A drive torque input, as the page's live controls set one.
            use rotorlab::models::Linearizable;
            let mut u = vec![0.0; sim.model().input_len()];
            u[0] = 500.0;
            sim.model_mut().set_inputs(&u).unwrap();
        }
        sim.step().unwrap();
        bits(sim.state())
    };
    assert_eq!(step_after(true, true), step_after(true, false));
    assert_ne!(step_after(true, false), step_after(false, false));
}
