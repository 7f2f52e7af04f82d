//! Benchmark: the multirotor through the generic `Simulation` (the page's and the CLI's path),
//! RK4 at dt = 1 ms. Prints the time per step of the hovering Crazyflie (`quad-hover`, the cascade)
//! and the wall time of a 60 s figure-eight mission in wind (`quad-figure8` run for 60 s), medians
//! of five runs. Targets (issue: the quad-rotor): a step under 2 µs, a 60 s mission in well under
//! a second. A bench binary (harness = false): `cargo bench -p rotorlab-core --bench quad`.

use rotorlab::models::Simulation;
use rotorlab::scenario::Scenario;
use std::hint::black_box;
use std::time::Instant;

/// Runs `scenario` for `seconds` five times; returns the median wall time, s, and the last
/// final position.
fn median_wall(scenario: &Scenario, seconds: f64) -> (f64, [f64; 3]) {
    let steps = (seconds / scenario.run.dt).round() as usize;
    let mut walls = Vec::new();
    let mut last = [0.0; 3];
    for _ in 0..5 {
        let mut sim = Simulation::new(scenario).expect("the preset builds");
        let start = Instant::now();
        for _ in 0..steps {
            sim.step().expect("the preset runs");
        }
        walls.push(start.elapsed().as_secs_f64());
        let x = black_box(sim.state());
        last = [x[0], x[1], x[2]];
    }
    walls.sort_by(f64::total_cmp);
    (walls[2], last)
}

fn main() {
    let hover = Scenario::preset("quad-hover").expect("the quad-hover preset is valid");
    let (wall, _) = median_wall(&hover, 8.0);
    println!(
        "quad-hover median: {:.3} µs per RK4 step (target < 2 µs)",
        wall * 1e6 / 8000.0
    );
    let mut mission = Scenario::preset("quad-figure8").expect("the quad-figure8 preset is valid");
    mission.run.duration = 60.0;
    let (wall, at) = median_wall(&mission, 60.0);
    println!(
        "quad-figure8, 60 s mission at 1 ms: {:.3} s wall median ({:.0}× real time; target well \
         under 1 s); ends at ({:.3}, {:.3}, {:.3}) m",
        wall,
        60.0 / wall,
        at[0],
        at[1],
        at[2]
    );
}
