//! Native frame-time figures of the app, per lesson: the CPU time of one frame (simulation under
//! its budget, analysis slices, UI layout; no GPU drawing) at 60 frames per second of simulated
//! wall time, with the real-time factor reached at 1×, 10× and "as fast as possible".
//! The runs are lengthened (`run.duration`) so that the measurement never reaches their end.
//! Run: `cargo bench -p rotorlab-tests --bench app_frame`.

use egui_kittest::Harness;
use rotorlab_web::lesson::Lesson;
use rotorlab_web::{AppOptions, RotorLabApp};
use std::time::Instant;

const FRAMES: usize = 240;

fn measure(lesson: Lesson, speed: &str) -> (f64, f64, f64) {
    let start = Instant::now();
    // A long run so that "as fast as possible" does not reach the end during the measurement.
    let fragment = format!("lesson={}&speed={speed}&run.duration=100000", lesson.id());
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |cc| {
            RotorLabApp::new(
                cc,
                AppOptions {
                    url_fragment: fragment,
                    url_sink: None,
                    clock_ms: Box::new(move || start.elapsed().as_secs_f64() * 1e3),
                    save_file: None,
                },
            )
        });
    h.run_steps(30);
    let t0 = h.state().sim_time();
    let mut times = Vec::with_capacity(FRAMES);
    for _ in 0..FRAMES {
        let s = Instant::now();
        h.step();
        times.push(s.elapsed().as_secs_f64() * 1e3);
    }
    let sim = h.state().sim_time() - t0;
    times.sort_by(f64::total_cmp);
    let median = times[FRAMES / 2];
    let p95 = times[(FRAMES * 95) / 100];
    (median, p95, sim / (FRAMES as f64 / 60.0))
}

fn main() {
    println!("lesson                     speed  frame CPU median   p95     real-time factor");
    for lesson in Lesson::all() {
        for speed in ["1", "10", "max"] {
            let (median, p95, rtf) = measure(lesson, speed);
            println!(
                "{:<26} {:<5} {:>10.2} ms {:>8.2} ms {:>10.1}×",
                lesson.title(),
                speed,
                median,
                p95,
                rtf
            );
        }
    }
}
