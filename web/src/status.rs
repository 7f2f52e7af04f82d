//! What the app tells the page about itself (for the loading screen and the browser tests):
//! ready, graphics back-end, frame count, simulated time, paused, last error, the app's CPU time
//! per frame and the screen rectangles of named widgets (egui draws into one canvas, so there is
//! no DOM to query; a test clicks at these rectangles).

use serde::Serialize;
use std::cell::RefCell;

/// The app's status as the page sees it.
#[derive(Clone, Debug, Default, Serialize)]
pub struct PageStatus {
    /// The first frame has been drawn.
    pub ready: bool,
    /// Graphics back-end in use ("WebGPU", "WebGL2", "Vulkan", …).
    pub backend: String,
    /// Frames drawn so far.
    pub frames: u64,
    /// Simulated time, s.
    pub sim_time: f64,
    /// The simulation is paused.
    pub paused: bool,
    /// Identifier of the open lesson.
    pub lesson: String,
    /// Name of the open preset.
    pub preset: String,
    /// Title of the open plot tab.
    pub tab: String,
    /// Main rotor speed, rad/s.
    pub omega: f64,
    /// Simulated seconds per real second over the last frames.
    pub real_time_factor: f64,
    /// 1/rev amplitude in the newest spectrogram column (units of the analysed channel).
    pub one_per_rev: f64,
    /// Largest 1/rev amplitude of this run.
    pub one_per_rev_max: f64,
    /// Lowest computed rotor speed with a positive least-stable real part, rad/s.
    pub unstable_from: Option<f64>,
    /// Highest such rotor speed, rad/s.
    pub unstable_to: Option<f64>,
    /// The stability scan is complete.
    pub stability_done: bool,
    /// Speeds of the stability scan that could not be computed.
    pub stability_missing: usize,
    /// The stability tab's verdict in words (empty while the scan runs).
    pub stability_verdict: String,
    /// Root-locus sweep progress: [done, total].
    pub locus_progress: [usize; 2],
    /// The main rotor's trim: "", "running", "trimmed" or "failed".
    pub trim: String,
    /// Last error shown to the user, if any.
    pub last_error: Option<String>,
    /// The app's own CPU time for the last frame (simulation + UI layout), ms.
    pub frame_cpu_ms: f64,
    /// Of which stepping the simulation, ms.
    pub sim_cpu_ms: f64,
    /// Smoothed frames per second, as the top bar shows it.
    pub fps: f64,
    /// The lighter drawing mode is on.
    pub light: bool,
    /// The live run steps beside the drawing (in the page's Web Worker).
    pub sim_worker: bool,
    /// The page has drawn slowly for a while and offers the lighter mode.
    pub slow_offer: bool,
    /// The run waits at t = 0 for its first Play.
    pub waiting_to_start: bool,
    /// The label of the run pinned for comparison, if any.
    pub pinned_run: Option<String>,
    /// The lesson's "Explain" step is shown.
    pub explain_shown: bool,
    /// Titles of the plot tabs offered, in order.
    pub tabs: Vec<String>,
    /// The URL fragment that reproduces the current state.
    pub url_fragment: String,
    /// The newest recorded value of each channel the lesson plots first: [name, value].
    pub plotted: Vec<(String, f64)>,
    /// Screen rectangles of named widgets, CSS px: [x, y, width, height].
    pub widgets: Vec<(String, [f32; 4])>,
}

thread_local! {
    static STATUS: RefCell<PageStatus> = RefCell::new(PageStatus::default());
}

/// Replaces the published status.
pub fn publish(status: PageStatus) {
    STATUS.with(|s| *s.borrow_mut() = status);
}

/// The published status as JSON.
pub fn status_json() -> String {
    STATUS.with(|s| {
        serde_json::to_string(&*s.borrow())
            .unwrap_or_else(|e| format!("{{\"serialize_error\":\"{e}\"}}"))
    })
}
