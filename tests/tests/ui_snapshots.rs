//! Snapshot tests of every lesson's window natively (egui_kittest with wgpu on the adapter found:
//! Mesa lavapipe without a GPU), so a change to any panel, the 3D view or a plot shows up as an
//! image difference. The clock is mocked (always 0 ms), so analyses complete in their first frame
//! and the simulation advances exactly one frame's time per step: the images are deterministic.
//! Update the images with `UPDATE_SNAPSHOTS=1 cargo test --workspace --test ui_snapshots` (with
//! the workspace's features, as the test command builds it: `-p rotorlab-tests` alone unifies
//! features differently and a few pixels of the ground-resonance rotor move)
//! and look at them (tests/tests/snapshots/*.png) before committing.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rotorlab_web::lesson::Lesson;
use rotorlab_web::{AppOptions, RotorLabApp};

fn harness(fragment: &str) -> Harness<'static, RotorLabApp> {
    harness_saving(fragment, None)
}

/// The app on the link `fragment` at 1280×800, saving exports through `save_file`.
fn harness_saving(
    fragment: &str,
    save_file: Option<rotorlab_web::FileSaver>,
) -> Harness<'static, RotorLabApp> {
    let fragment = fragment.to_owned();
    Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            RotorLabApp::new(
                cc,
                AppOptions {
                    url_fragment: fragment,
                    url_sink: None,
                    clock_ms: Box::new(|| 0.0),
                    save_file,
                },
            )
        })
}

/// Presses Play on a lesson that waits at t = 0 (lessons open paused).
fn start(h: &mut Harness<'static, RotorLabApp>) {
    h.run_steps(1);
    assert!(h.state().waiting_to_start());
    h.get_by_label("Play").click();
    h.run_steps(1);
}

/// A lesson as it opens: paused at t = 0, the start button over the 3D view, the explanation
/// hidden behind its button, the lesson's own tabs.
#[test]
fn a_lesson_as_it_opens_matches_its_snapshot() {
    let mut h = harness("lesson=spinup");
    h.run_steps(20);
    h.snapshot("opening-spinup");
}

#[test]
fn every_lesson_window_matches_its_snapshot() {
    let mut failures = Vec::new();
    for lesson in Lesson::all() {
        let mut h = harness(&format!("lesson={}", lesson.id()));
        start(&mut h);
        h.run_steps(20);
        if let Err(e) = h.try_snapshot(format!("lesson-{}", lesson.id())) {
            failures.push(format!("{lesson:?}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Opens the link `fragment`, lets it run `steps` frames and clicks the tab titled `tab`.
fn link_on_tab(fragment: &str, steps: usize, tab: &str) -> Harness<'static, RotorLabApp> {
    let mut h = harness(fragment);
    start(&mut h);
    h.run_steps(steps);
    h.get_by_label(tab).click();
    h.run_steps(10);
    h
}

#[test]
fn the_other_tabs_match_their_snapshots() {
    let cases = [
        (
            "lesson=spinup",
            20,
            "Time history",
            "tab-spinup-time-history",
        ),
        ("lesson=modes", 20, "Fan diagram", "tab-modes-fan-diagram"),
        // 60 frames at 10×: 10 s of the twin rotor, past its pitch step at 2 s.
        (
            "lesson=trms-pid&speed=10",
            60,
            "Time history",
            "tab-trms-pid-time-history",
        ),
        (
            "lesson=trms-pid",
            20,
            "Root locus & modes",
            "tab-trms-pid-root-locus",
        ),
        (
            "lesson=ground-resonance",
            20,
            "Fan diagram",
            "tab-ground-resonance-fan-diagram",
        ),
        // 60 frames at 10×: 10 s of spin-up, so the spectrogram has columns and lines.
        (
            "lesson=spinup&speed=10",
            60,
            "Spectrogram",
            "tab-spinup-spectrogram-10s",
        ),
    ];
    let mut failures = Vec::new();
    for (fragment, steps, tab, name) in cases {
        let mut h = link_on_tab(fragment, steps, tab);
        assert_eq!(h.state().tab().title(), tab);
        if let Err(e) = h.try_snapshot(name) {
            failures.push(format!("{name}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The balanced rotor against the pinned spin-up run (unequal blades), as lesson 1 suggests:
/// the live spectrogram above, the pinned one below on the same absolute colours.
#[test]
fn a_comparison_with_a_pinned_run_matches_its_snapshot() {
    let mut h = harness("lesson=spinup&speed=10");
    start(&mut h);
    h.run_steps(60);
    h.get_by_label("Pin this run").click();
    h.run_steps(1);
    h.get_by_label("Preset").click();
    h.run_steps(2);
    h.get_by_label("balanced").click();
    h.run_steps(2);
    start(&mut h);
    h.run_steps(60);
    h.snapshot("compare-spinup-spectrogram");
}

/// The modes lesson on a small laptop (1024×600): panel, 3D view, locus and mode table fit.
#[test]
fn a_small_laptop_window_matches_its_snapshot() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1024.0, 600.0))
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(|cc| {
            RotorLabApp::new(
                cc,
                AppOptions {
                    url_fragment: "lesson=modes".to_owned(),
                    url_sink: None,
                    clock_ms: Box::new(|| 0.0),
                    save_file: None,
                },
            )
        });
    start(&mut h);
    h.run_steps(20);
    h.snapshot("laptop-1024x600-modes");
}

/// A run past the physical range (ground resonance, lag dampers off): stopped, with the reason
/// over the 3D view.
#[test]
fn a_stopped_run_matches_its_snapshot() {
    let mut h = harness(
        "lesson=ground-resonance&preset=hammond-gr&speed=10&rotor.lag.damping=0&rotor.speed.omega_set=27",
    );
    start(&mut h);
    h.run_steps(120);
    assert!(h.state().last_error().is_some(), "the run stopped");
    h.snapshot("stopped-ground-resonance");
}

/// Files saved through the app's file saver.
type Saved = std::sync::Arc<std::sync::Mutex<Vec<(String, Vec<u8>)>>>;

/// A saved PNG, decoded.
struct SavedPng {
    name: String,
    size: (u32, u32),
    source: String,
    rgba: Vec<u8>,
}

impl SavedPng {
    /// Distinct colours in the image.
    fn colours(&self) -> usize {
        let mut c: Vec<&[u8]> = self.rgba.chunks_exact(4).collect();
        c.sort_unstable();
        c.dedup();
        c.len()
    }
}

/// Opens the spin-up lesson, lets it run, clicks `button` and returns the one file it saved.
fn save_with(button: &str) -> SavedPng {
    let saved: Saved = Saved::default();
    let sink = saved.clone();
    let saver: rotorlab_web::FileSaver = Box::new(move |name: &str, bytes: &[u8]| {
        sink.lock()
            .expect("saver lock")
            .push((name.to_owned(), bytes.to_vec()));
        Ok(name.to_owned())
    });
    let mut h = harness_saving("lesson=spinup", Some(saver));
    start(&mut h);
    h.run_steps(20);
    h.get_by_label(button).click();
    h.run_steps(1);
    // The pointer leaves the button before the frame is captured (kittest draws it).
    h.hover_at(egui::pos2(1.0, 790.0));
    h.run_steps(5);
    let saved = saved.lock().expect("saver lock");
    assert_eq!(saved.len(), 1, "one file saved: {:?}", h.state().notices());
    let (name, bytes) = &saved[0];
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes.as_slice()));
    let mut reader = decoder.read_info().expect("a PNG header");
    let info = reader.info();
    let size = (info.width, info.height);
    let source = info
        .uncompressed_latin1_text
        .iter()
        .find(|t| t.keyword == "Source")
        .map(|t| t.text.clone())
        .expect("the scenario link inside");
    let mut rgba = vec![0; reader.output_buffer_size().expect("buffer size")];
    reader.next_frame(&mut rgba).expect("pixels");
    SavedPng {
        name: name.clone(),
        size,
        source,
        rgba,
    }
}

#[test]
fn save_plot_as_png_writes_the_plot_as_seen() {
    let png = save_with("Save plot as PNG");
    assert_eq!(png.name, "rotorlab-spinup-spectrogram.png");
    assert!(png.source.starts_with("#lesson=spinup"), "{}", png.source);
    // The plot area fills the width right of the side panel and the lower half of the window.
    let (w, h) = png.size;
    assert!(
        (300..1280).contains(&w) && (200..800).contains(&h),
        "{w}×{h}"
    );
    // A drawn spectrogram: many distinct colours, not a blank panel.
    assert!(png.colours() > 50, "{} colours", png.colours());
}

#[test]
fn save_view_as_png_writes_the_3d_view_without_its_controls() {
    let png = save_with("Save view as PNG");
    assert_eq!(png.name, "rotorlab-spinup-3d.png");
    assert!(png.source.starts_with("#lesson=spinup"), "{}", png.source);
    // The 3D view: right of the side panel, the upper half of the window.
    let (w, h) = png.size;
    assert!(
        (300..1280).contains(&w) && (150..800).contains(&h),
        "{w}×{h}"
    );
    // The blades' colours are in it (strongly saturated pixels: only the blades are).
    let saturated = png
        .rgba
        .chunks_exact(4)
        .filter(|c| {
            let (max, min) = (c[0].max(c[1]).max(c[2]), c[0].min(c[1]).min(c[2]));
            max > 90 && max - min > 70
        })
        .count();
    assert!(saturated > 200, "{saturated} blade pixels");
    // Without the controls: the button's own label is not drawn, so the top-right corner,
    // where it sits, holds only the scene's background.
    let corner: Vec<&[u8]> = (8..28)
        .flat_map(|y| {
            let row = (y * w) as usize;
            ((w - 150) as usize..(w - 10) as usize).map(move |x| (row + x) * 4)
        })
        .map(|k| &png.rgba[k..k + 4])
        .collect();
    let first = corner[0];
    assert!(
        corner.iter().all(|c| *c == first),
        "the corner is one colour"
    );
}
