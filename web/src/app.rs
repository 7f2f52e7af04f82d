//! The RotorLab app: one eframe [`App`](eframe::App) shared by the wasm and the native entry.
//!
//! Layout: a top bar (play / pause / step / reset, speed of time, simulated time, real-time
//! factor), a side panel (lesson, preset, lesson text, parameters, per-blade table, exports) and
//! the central area (the 3D view above the plot tabs). The simulation steps inside the frame
//! loop under a CPU budget so the UI keeps its frame rate; long analyses run a slice per frame.
//! The panels are drawn in `app_panels.rs`.

use crate::helicopter::scene::{self as helicopter_scene, HelicopterScene};
use crate::lesson::{Lesson, Tab};
use crate::mode_shape::ModeShape;
use crate::plot_export::PlotExport;
use crate::render::OrbitCamera;
use crate::runner::Speed;
use crate::session::Session;
use crate::status::{self, PageStatus};
use crate::twin_rotor::TwinRotorScene;
use crate::url_state::UrlState;
use crate::views::{
    CampbellView, ModesView, Selection, SpectrogramView, StabilityView, TimePlot, ViewContext,
    Views,
};

/// CPU budget for simulation steps per frame at 60 fps, ms (the rest of a 16.7 ms frame is for
/// the UI and drawing).
pub(crate) const SIM_BUDGET_MS: f64 = 8.0;
/// When frames come slower (software rendering), the simulation may use this fraction of the
/// frame interval, up to [`SIM_BUDGET_MAX_MS`].
const SIM_BUDGET_FRACTION: f64 = 0.4;
/// Largest CPU budget for simulation steps in one frame, ms.
const SIM_BUDGET_MAX_MS: f64 = 40.0;

/// CPU budget for simulation steps in a frame that came `frame_dt` seconds after the last, ms.
pub(crate) fn sim_budget_ms(frame_dt: f64) -> f64 {
    (SIM_BUDGET_FRACTION * frame_dt * 1000.0).clamp(SIM_BUDGET_MS, SIM_BUDGET_MAX_MS)
}
/// CPU budget for analysis slices per frame, ms.
pub(crate) const ANALYSIS_BUDGET_MS: f64 = 6.0;

/// Receives the URL fragment (without '#') whenever the shareable state changes.
pub type UrlSink = Box<dyn FnMut(&str)>;
/// Saves an exported file named `name`; returns where it went or why it failed.
pub type FileSaver = Box<dyn Fn(&str, &[u8]) -> Result<String, String>>;

/// What the entry point hands the app.
pub struct AppOptions {
    /// The URL fragment at start-up (empty natively unless given on the command line).
    pub url_fragment: String,
    /// Called with the new fragment whenever the shareable state changes (the web entry writes
    /// it to the address bar).
    pub url_sink: Option<UrlSink>,
    /// A monotonic clock in milliseconds (performance.now() on the web).
    pub clock_ms: Box<dyn Fn() -> f64>,
    /// Saves an exported file (a download on the web, a file in the working directory
    /// natively); returns where it went or why it failed.
    pub save_file: Option<FileSaver>,
}

/// The speed-of-time choices of the top bar.
pub(crate) const SPEEDS: [(&str, Speed); 8] = [
    ("0.1×", Speed::Factor(0.1)),
    ("0.25×", Speed::Factor(0.25)),
    ("0.5×", Speed::Factor(0.5)),
    ("1×", Speed::Factor(1.0)),
    ("2×", Speed::Factor(2.0)),
    ("5×", Speed::Factor(5.0)),
    ("10×", Speed::Factor(10.0)),
    ("max", Speed::AsFastAsPossible),
];

/// The whole app.
pub struct RotorLabApp {
    pub(crate) session: Session,
    pub(crate) paused: bool,
    pub(crate) speed: usize,
    /// The simulated and real time of the last frames: the real-time factor the top bar shows.
    pub(crate) real_time: crate::frame_rate::RealTimeMeter,
    pub(crate) tab: Tab,
    /// The plot tabs.
    pub(crate) views: Views,
    pub(crate) scene: HelicopterScene,
    /// The twin-rotor rig's 3D scene (used when the scenario builds the TRMS).
    pub(crate) trms_scene: TwinRotorScene,
    pub(crate) quad_scene: crate::quadrotor::QuadrotorScene,
    /// The multirotor's waypoint field while it is being edited.
    pub(crate) waypoint_text: Option<String>,
    /// Whether a click on the ground plane adds a waypoint.
    pub(crate) waypoint_clicks: bool,
    pub(crate) camera: OrbitCamera,
    pub(crate) exaggeration: f64,
    /// On a narrow screen (a phone), whether the lesson panel is shown instead of the views.
    pub(crate) side_open: bool,
    pub(crate) mode_phase: f64,
    /// The animated root of the locus (or why it could not be built).
    pub(crate) mode_shape: Option<(Selection, Result<ModeShape, String>)>,
    pub(crate) mode_scene: HelicopterScene,
    pub(crate) has_3d: bool,
    pub(crate) backend: String,
    pub(crate) frames: u64,
    pub(crate) notices: Vec<String>,
    pub(crate) last_error: Option<String>,
    pub(crate) entry: Option<(String, String)>,
    pub(crate) url_sink: Option<UrlSink>,
    pub(crate) last_fragment: String,
    pub(crate) clock_ms: Box<dyn Fn() -> f64>,
    pub(crate) save_file: Option<FileSaver>,
    pub(crate) frame_cpu_ms: f64,
    pub(crate) sim_cpu_ms: f64,
    pub(crate) widgets: Vec<(String, [f32; 4])>,
    pub(crate) debug_panic: bool,
    /// The export of the open plot as PNG in progress, if any.
    pub(crate) plot_export: PlotExport,
    /// "Trim now": the main rotor's trim, run a slice per frame.
    pub(crate) trim: crate::helicopter::trim_panel::TrimPanel,
    /// Whether the plot tabs beyond the lesson's own are shown ("More views").
    pub(crate) all_tabs: bool,
    /// Whether the lesson's "Explain" step is shown (after the student has tried).
    pub(crate) explain_shown: bool,
    /// The page's frame rate, and whether it has been slow.
    pub(crate) frame_rate: crate::frame_rate::FrameRate,
    /// Lighter drawing for slow machines: a 3D image of half the resolution, plot lines of at
    /// most [`LIGHT_PLOT_POINTS`] points.
    pub(crate) light: bool,
}

/// Most points a time-history line is drawn with in the lighter mode.
pub(crate) const LIGHT_PLOT_POINTS: usize = 800;
/// The 3D view's resolution in the lighter mode, as a fraction of its size on screen.
pub(crate) const LIGHT_3D_SCALE: f32 = 0.5;

impl RotorLabApp {
    /// Builds the app; registers the 3D renderer when eframe runs on wgpu.
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let (has_3d, backend) = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                let renderer = crate::render::SceneRenderer::new(&rs.device, rs.target_format);
                rs.renderer.write().callback_resources.insert(renderer);
                (true, backend_name(rs.adapter.get_info().backend))
            }
            None => (false, "none".to_owned()),
        };
        let mut app = Self::headless(options);
        app.has_3d = has_3d;
        app.backend = backend;
        app
    }

    /// The app without a GPU renderer (used by `new`, and by UI tests without wgpu).
    pub fn headless(options: AppOptions) -> Self {
        let (mut url, mut notices) = UrlState::parse(&options.url_fragment, |p| {
            rotorlab::scenario::preset_source(p).is_some()
        });
        // A lesson shows one model: a preset of another model opens that model's first lesson.
        if let Some(kind) = crate::lesson::preset_kind(&url.preset)
            && kind != url.lesson.model()
        {
            let lesson = Lesson::first_of(kind);
            notices.push(format!(
                "The preset \"{}\" is the {}: opening its lesson \"{}\".",
                url.preset,
                kind.title(),
                lesson.title()
            ));
            url.lesson = lesson;
        }
        let (session, problems) = Session::open(url.lesson, &url.preset, &url.overrides);
        notices.extend(problems);
        let mut app = Self {
            session,
            // A lesson opens paused at t = 0: the student reads the prediction, then starts.
            paused: true,
            speed: speed_index(url.speed),
            real_time: Default::default(),
            tab: url.lesson.tabs()[0],
            views: Views {
                time_plot: TimePlot::new(url.lesson.plotted_channels()),
                spectrogram: SpectrogramView::new(4, 0.0),
                modes: ModesView::default(),
                campbell: CampbellView::new(5.0, 50.0, false),
                stability: StabilityView::default(),
            },
            scene: HelicopterScene::default(),
            trms_scene: TwinRotorScene::default(),
            quad_scene: Default::default(),
            waypoint_text: None,
            waypoint_clicks: false,
            camera: OrbitCamera::framing(5.0),
            exaggeration: 1.0,
            side_open: false,
            mode_phase: 0.0,
            mode_shape: None,
            mode_scene: HelicopterScene::default(),
            has_3d: false,
            backend: "none".to_owned(),
            frames: 0,
            last_error: notices.last().cloned(),
            notices,
            entry: None,
            url_sink: options.url_sink,
            last_fragment: String::new(),
            clock_ms: options.clock_ms,
            save_file: options.save_file,
            frame_cpu_ms: 0.0,
            sim_cpu_ms: 0.0,
            widgets: Vec::new(),
            debug_panic: url.debug_panic,
            plot_export: PlotExport::default(),
            trim: Default::default(),
            all_tabs: false,
            explain_shown: false,
            frame_rate: Default::default(),
            light: false,
        };
        app.lesson_views();
        if !app.notices.is_empty() {
            // Keep the student's link in the address bar as they typed it, next to the notice
            // that says what was wrong with it, until they change something: only then is it
            // rewritten to the link of what the page shows.
            app.last_fragment = app.url_state().to_fragment();
        }
        app
    }

    /// Sets the views up for the open lesson (tabs, channels, camera, sweep ranges).
    pub(crate) fn lesson_views(&mut self) {
        let lesson = self.session.lesson;
        self.tab = lesson.tabs()[0];
        self.all_tabs = false;
        self.explain_shown = false;
        self.views.time_plot = TimePlot::new(lesson.plotted_channels());
        let blades = self
            .session
            .scenario()
            .helicopter()
            .map_or(0, |h| h.rotor.blade_count);
        self.views.spectrogram = SpectrogramView::new(blades, self.top_rotor_speed());
        self.scene.reset();
        self.trms_scene.reset();
        self.quad_scene.reset();
        let quad_frame = self.session.runner().ok().and_then(|r| {
            r.simulation()
                .quadrotor()
                .map(crate::quadrotor::scene::framing)
        });
        let radius = if self.session.scenario().twin_rotor().is_some() {
            crate::twin_rotor::SCENE_RADIUS
        } else if let Some((_, radius)) = quad_frame {
            radius
        } else {
            self.session.runner_mut().map_or(5.0, |r| {
                helicopter_scene::scene_radius(r.simulation_mut().body_poses())
            }) as f32
        };
        self.camera = OrbitCamera::framing(radius);
        if let Some((center, _)) = quad_frame {
            self.camera.target = center;
        }
        self.exaggeration = lesson.spec().exaggeration;
        let (from, to, fixed_frame) = lesson.spec().fan;
        self.views.campbell = CampbellView::new(from, to, fixed_frame);
        self.views.modes = ModesView::for_scenario(self.session.scenario());
        self.mode_shape = None;
        self.views.stability = StabilityView::default();
    }

    /// Opens `lesson` on its own preset.
    pub(crate) fn open_lesson(&mut self, lesson: Lesson) {
        let (session, problems) = Session::open(lesson, lesson.preset(), &[]);
        self.session = session;
        self.paused = true;
        self.report(problems);
        self.lesson_views();
    }

    /// Opens `preset` within the current lesson.
    pub(crate) fn open_preset(&mut self, preset: &str) {
        let (session, problems) = Session::open(self.session.lesson, preset, &[]);
        self.session = session;
        self.paused = true;
        self.report(problems);
        // Another preset of the same lesson is a comparison: the views stay as the student set
        // them (the open tab, the spectrogram's colour scale).
        let (tab, all_tabs, explain_shown) = (self.tab, self.all_tabs, self.explain_shown);
        // and a pinned run stays pinned: comparing presets is what it is for.
        let spectrogram =
            std::mem::replace(&mut self.views.spectrogram, SpectrogramView::new(0, 0.0));
        let reference = self.views.time_plot.reference.take();
        self.lesson_views();
        (self.tab, self.all_tabs, self.explain_shown) = (tab, all_tabs, explain_shown);
        self.views.spectrogram.keep_from(spectrogram);
        self.views.time_plot.reference = reference;
    }

    pub(crate) fn report(&mut self, problems: Vec<String>) {
        if let Some(last) = problems.last() {
            self.last_error = Some(last.clone());
        }
        self.notices.extend(problems);
    }

    /// Applies a parameter change, or shows why it was refused.
    pub(crate) fn set_param(&mut self, key: &str, value: &str) {
        match self.session.set(key, value) {
            Ok(()) => self.entry = None,
            Err(e) => {
                self.last_error = Some(e.clone());
                self.entry = Some((key.to_owned(), e));
            }
        }
    }

    /// Back to t = 0 (parameters kept).
    /// The highest main-rotor speed the scenario asks for (start or set speed), rad/s.
    fn top_rotor_speed(&self) -> f64 {
        self.session.scenario().helicopter().map_or(0.0, |h| {
            let speed = &h.rotor.speed;
            speed.omega0.abs().max(speed.omega_set.abs())
        })
    }

    /// Play / pause. Play after the run has reached its end starts it again from t = 0.
    pub(crate) fn toggle_play(&mut self) {
        if self.paused && self.run_complete() {
            self.restart();
            self.paused = false;
        } else {
            self.paused = !self.paused;
        }
    }

    /// Whether the run waits at t = 0 for its first Play (a lesson opens so).
    pub fn waiting_to_start(&self) -> bool {
        self.paused
            && self
                .session
                .runner()
                .is_ok_and(|r| r.time() == 0.0 && r.stopped().is_none())
    }

    /// The plot tabs offered: the lesson's own (in its order), then, with "More views", the
    /// others that suit the model; the open tab always.
    pub(crate) fn shown_tabs(&self) -> Vec<Tab> {
        let bladed = self.session.scenario().helicopter().is_some();
        let mut tabs: Vec<Tab> = self.session.lesson.tabs().to_vec();
        for tab in Tab::offered(bladed) {
            if !tabs.contains(&tab) && (self.all_tabs || tab == self.tab) {
                tabs.push(tab);
            }
        }
        tabs
    }

    /// Pins the run shown now for comparison (its time history and spectrogram), labelled by
    /// its preset, its changes and the time it reached.
    pub(crate) fn pin_run(&mut self) {
        let label = self.run_label();
        if let Ok(r) = self.session.runner() {
            self.views.time_plot.reference = Some(crate::views::PinnedRun::of(r, label.clone()));
        }
        self.views.spectrogram.pin(label);
    }

    /// Forgets the pinned run.
    pub(crate) fn unpin_run(&mut self) {
        self.views.time_plot.reference = None;
        self.views.spectrogram.unpin();
    }

    /// The pinned run's label, if one is pinned.
    pub fn pinned_run(&self) -> Option<&str> {
        self.views
            .time_plot
            .reference
            .as_ref()
            .map(|r| r.label.as_str())
    }

    /// The run in a few words: its preset, its changes and the time it reached.
    fn run_label(&self) -> String {
        let changes: Vec<String> = self
            .session
            .overrides()
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        let changes = if changes.is_empty() {
            String::new()
        } else {
            let all = changes.join(", ");
            let short: String = all.chars().take(60).collect();
            if short.len() < all.len() {
                format!(", {short}…")
            } else {
                format!(", {all}")
            }
        };
        format!(
            "{}{changes}, t = {:.1} s",
            self.session.preset,
            self.sim_time()
        )
    }

    /// Whether the lighter drawing mode is on.
    pub fn light(&self) -> bool {
        self.light
    }

    /// Whether the run reached its duration (and did not stop on an error).
    pub fn run_complete(&self) -> bool {
        self.session
            .runner()
            .is_ok_and(|r| r.finished() && r.stopped().is_none())
    }

    pub(crate) fn restart(&mut self) {
        if let Some(r) = self.session.runner_mut() {
            r.reset();
        }
        self.views.spectrogram.reset();
        self.scene.reset();
        self.trms_scene.reset();
        self.quad_scene.reset();
    }

    /// Simulated time, s.
    pub fn sim_time(&self) -> f64 {
        self.session.runner().map_or(0.0, |r| r.time())
    }

    /// Whether the simulation is paused.
    pub fn paused(&self) -> bool {
        self.paused
    }

    /// The open preset.
    pub fn preset(&self) -> &str {
        &self.session.preset
    }

    /// The shareable link's fragment (without '#') as of the last frame.
    pub fn url_fragment(&self) -> &str {
        &self.last_fragment
    }

    /// The open lesson.
    pub fn lesson(&self) -> Lesson {
        self.session.lesson
    }

    /// Main rotor speed set point, rad/s.
    pub fn omega(&self) -> f64 {
        self.session
            .scenario()
            .helicopter()
            .map_or(0.0, |h| h.rotor.speed.omega_set)
    }

    /// The scenario value at `key`, if it is a number.
    pub fn param(&self, key: &str) -> Option<f64> {
        self.session.scenario().get(key).ok()
    }

    /// The latest sample of channel `name` of the running simulation, if it has one.
    pub fn channel(&self, name: &str) -> Option<f64> {
        let r = self.session.runner().ok()?;
        r.channel_index(name).map(|i| r.sample()[i])
    }

    /// The multirotor's mission waypoints in the current scenario (empty without one).
    pub fn waypoints(&self) -> Vec<[f64; 3]> {
        self.session
            .scenario()
            .quadrotor()
            .map_or_else(Vec::new, |q| q.mission.waypoints.clone())
    }

    /// Notices shown to the user (bad links, refused changes and the like).
    pub fn notices(&self) -> &[String] {
        &self.notices
    }

    /// The last error shown, if any.
    pub fn last_error(&self) -> Option<&str> {
        self.last_error.as_deref()
    }

    /// The open plot tab.
    pub fn tab(&self) -> Tab {
        self.tab
    }

    pub(crate) fn url_state(&self) -> UrlState {
        UrlState {
            lesson: self.session.lesson,
            preset: self.session.preset.clone(),
            overrides: self.session.overrides().to_vec(),
            speed: match SPEEDS[self.speed].1 {
                Speed::Factor(f) => Some(f),
                Speed::AsFastAsPossible => None,
            },
            debug_panic: false,
        }
    }

    pub(crate) fn note_widget(&mut self, name: &str, rect: egui::Rect) {
        self.widgets.push((
            name.to_owned(),
            [rect.min.x, rect.min.y, rect.width(), rect.height()],
        ));
    }

    fn advance(&mut self, dt: f64) {
        if self.paused {
            self.real_time.clear();
            if let Some(r) = self.session.runner_mut() {
                r.paused_frame();
                if let Some(msg) = r.stopped() {
                    self.last_error = Some(msg.to_owned());
                }
            }
            return;
        }
        let speed = SPEEDS[self.speed].1;
        let clock = &self.clock_ms;
        let start = clock();
        let Some(runner) = self.session.runner_mut() else {
            return;
        };
        let report = runner.advance(dt, speed, sim_budget_ms(dt), clock.as_ref());
        self.sim_cpu_ms = clock() - start;
        if runner.stopped().is_some() || runner.finished() {
            self.paused = true;
            if let Some(msg) = runner.stopped() {
                self.last_error = Some(msg.to_owned());
            }
        }
        // Against the real time that passed (a frame slower than the cap shows as < 1×).
        self.real_time.frame(report.sim_seconds, dt);
    }

    fn run_analyses(&mut self) {
        let ctx = ViewContext {
            scenario: self.session.scenario(),
            revision: self.session.revision(),
            speed_sweep_revision: self.session.speed_sweep_revision(),
            runner: self.session.runner().ok(),
            clock_ms: self.clock_ms.as_ref(),
            budget_ms: ANALYSIS_BUDGET_MS,
        };
        self.views.get_mut(self.tab).update(&ctx);
    }

    /// A slice of the trim in progress; its controls go into the scenario when it converges.
    fn run_trim(&mut self) {
        let changes = self.trim.run_for(
            self.session.revision(),
            ANALYSIS_BUDGET_MS,
            self.clock_ms.as_ref(),
        );
        for (key, value) in changes {
            self.set_param(key, &format!("{value}"));
        }
    }

    /// Builds the mode shape of the clicked root when the selection changes.
    fn update_mode_shape(&mut self) {
        let selected = self.views.modes.selected;
        if selected == self.mode_shape.as_ref().map(|(s, _)| *s) {
            return;
        }
        self.mode_scene.reset();
        self.mode_shape = match (selected, self.views.modes.selected_mode()) {
            (Some(s), Some((point, mode))) => {
                let shape = ModeShape::new(
                    self.session.scenario(),
                    self.views.modes.param_key(),
                    point.param,
                    mode,
                );
                if let Err(e) = &shape {
                    self.last_error = Some(format!("The mode shape could not be built: {e}"));
                }
                Some((s, shape))
            }
            _ => None,
        };
    }

    fn keyboard(&mut self, ctx: &egui::Context) {
        // Typing goes to the field being edited.
        if ctx.text_edit_focused() {
            return;
        }
        // A widget with the focus (reached with Tab, or clicked) takes Space itself, as a
        // pressed button; `.` and `r` still work there.
        let widget_focused = ctx.memory(|m| m.focused().is_some());
        let (space, step, reset) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::Space),
                i.key_pressed(egui::Key::Period),
                i.key_pressed(egui::Key::R),
            )
        });
        if space && !widget_focused {
            self.toggle_play();
        }
        if step {
            self.step_once();
        }
        if reset {
            self.restart();
        }
        self.manual_sticks(ctx, widget_focused);
    }

    /// Manual flight of a multirotor: the held keys move the sticks around the panel's values
    /// (arrows roll and pitch, W/S throttle, A/D yaw), as live inputs of the running model.
    fn manual_sticks(&mut self, ctx: &egui::Context, widget_focused: bool) {
        use crate::quadrotor::flight::{Keys, sticks};
        use rotorlab::models::quadrotor::ControlMode;
        let Some(q) = self.session.scenario().quadrotor() else {
            return;
        };
        if q.control.mode != ControlMode::Manual {
            return;
        }
        let base = q.control.manual.clone();
        let keys = if widget_focused {
            Keys::default()
        } else {
            ctx.input(|i| Keys {
                forward: i.key_down(egui::Key::ArrowUp),
                back: i.key_down(egui::Key::ArrowDown),
                left: i.key_down(egui::Key::ArrowLeft),
                right: i.key_down(egui::Key::ArrowRight),
                up: i.key_down(egui::Key::W),
                down: i.key_down(egui::Key::S),
                yaw_left: i.key_down(egui::Key::A),
                yaw_right: i.key_down(egui::Key::D),
            })
        };
        if let Some(r) = self.session.runner_mut() {
            // The manual model's inputs are the sticks; they are always in range.
            r.set_model_inputs(&sticks(&base, keys));
        }
    }

    pub(crate) fn step_once(&mut self) {
        self.paused = true;
        if let Some(r) = self.session.runner_mut() {
            r.step_once();
        }
    }

    /// Saves the plot PNG once its screenshot has arrived.
    fn finish_plot_export(&mut self) {
        let result = match self.plot_export.poll() {
            None => return,
            Some(Ok((name, bytes))) => self.save(&name, &bytes),
            Some(Err(e)) => Err(e),
        };
        self.show_saved(result);
    }

    /// Shows where an export went, or why it failed.
    pub(crate) fn show_saved(&mut self, result: Result<String, String>) {
        match result {
            Ok(place) => self.notices.push(format!("Saved {place}")),
            Err(e) => {
                self.last_error = Some(e.clone());
                self.notices.push(e);
            }
        }
    }

    /// Saves an exported file through the entry point's saver.
    pub(crate) fn save(&self, name: &str, bytes: &[u8]) -> Result<String, String> {
        match &self.save_file {
            Some(save) => save(name, bytes),
            None => Err("saving files is not available here".to_owned()),
        }
    }

    fn publish_status(&mut self) {
        let fragment = self.url_state().to_fragment();
        if fragment != self.last_fragment {
            if let Some(sink) = self.url_sink.as_mut() {
                sink(&fragment);
            }
            self.last_fragment.clone_from(&fragment);
        }
        let band = self.views.stability.unstable_speeds();
        let (done, total) = match self.tab {
            Tab::RootLocus => self.views.modes.progress(),
            _ => (0, 0),
        };
        let plotted = self.session.runner().map_or_else(
            |_| Vec::new(),
            |r| {
                let last = r.history().last();
                self.session
                    .lesson
                    .plotted_channels()
                    .iter()
                    .filter_map(|c| {
                        let v = last?.get(r.channel_index(c)?)?;
                        Some(((*c).to_owned(), *v))
                    })
                    .collect()
            },
        );
        status::publish(PageStatus {
            ready: self.frames > 0,
            plotted,
            trim: self.trim.state_word().to_owned(),
            backend: self.backend.clone(),
            frames: self.frames,
            sim_time: self.sim_time(),
            paused: self.paused,
            lesson: self.session.lesson.id().to_owned(),
            preset: self.session.preset.clone(),
            tab: self.tab.title().to_owned(),
            omega: self.session.runner().map_or(0.0, |r| r.rotor_speed()),
            real_time_factor: self.real_time.factor(),
            one_per_rev: self.views.spectrogram.one_per_rev,
            one_per_rev_max: self.views.spectrogram.one_per_rev_max,
            unstable_from: band.first().copied(),
            unstable_to: band.last().copied(),
            stability_done: self.views.stability.is_done()
                && self
                    .views
                    .stability
                    .is_current(self.session.speed_sweep_revision()),
            stability_missing: self.views.stability.missing(),
            stability_verdict: self.views.stability.verdict().text(),
            locus_progress: [done, total],
            last_error: self.last_error.clone(),
            frame_cpu_ms: self.frame_cpu_ms,
            sim_cpu_ms: self.sim_cpu_ms,
            fps: self.frame_rate.fps(),
            light: self.light,
            sim_worker: self.session.runner().is_ok_and(|r| r.linked()),
            slow_offer: self.frame_rate.is_slow() && !self.light,
            waiting_to_start: self.waiting_to_start(),
            pinned_run: self.pinned_run().map(str::to_owned),
            explain_shown: self.explain_shown,
            tabs: self
                .shown_tabs()
                .iter()
                .map(|t| t.title().to_owned())
                .collect(),
            url_fragment: fragment,
            widgets: std::mem::take(&mut self.widgets),
        });
    }
}

impl eframe::App for RotorLabApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        assert!(
            !self.debug_panic,
            "debug_panic=1 in the link: a deliberate panic to test the page's panic message"
        );
        let start = (self.clock_ms)();
        let ctx = ui.ctx().clone();
        // The lighter mode also draws edges without anti-aliasing feathers (about half the
        // triangles of every line and shape).
        if ctx.tessellation_options(|o| o.feathering) == self.light {
            ctx.tessellation_options_mut(|o| o.feathering = !self.light);
        }
        let dt = f64::from(ctx.input(|i| i.stable_dt));
        self.frame_rate
            .frame(f64::from(ctx.input(|i| i.unstable_dt)));
        self.plot_export.begin_frame(&ctx);
        self.keyboard(&ctx);
        self.advance(dt);
        self.mode_phase += dt;
        self.run_analyses();
        self.run_trim();
        self.update_mode_shape();
        self.views.spectrogram.set_top_speed(self.top_rotor_speed());
        self.views.time_plot.max_points = self.light.then_some(LIGHT_PLOT_POINTS);
        if let Ok(r) = self.session.runner() {
            self.views.spectrogram.update(&ctx, r);
        }
        self.panels(ui);
        self.finish_plot_export();
        self.frames += 1;
        self.frame_cpu_ms = (self.clock_ms)() - start;
        self.publish_status();
        ctx.request_repaint();
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

/// The index in [`SPEEDS`] of `speed` (nearest factor; `None` is as fast as possible).
fn speed_index(speed: Option<f64>) -> usize {
    let found = SPEEDS.iter().position(|(_, s)| match (s, speed) {
        (Speed::AsFastAsPossible, None) => true,
        (Speed::Factor(a), Some(b)) => (a - b).abs() < 1e-9,
        _ => false,
    });
    found.unwrap_or_else(|| {
        let b = speed.unwrap_or(1.0);
        SPEEDS
            .iter()
            .enumerate()
            .filter_map(|(i, (_, s))| match s {
                Speed::Factor(a) => Some((i, (a.ln() - b.ln()).abs())),
                Speed::AsFastAsPossible => None,
            })
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map_or(3, |(i, _)| i)
    })
}

fn backend_name(backend: wgpu::Backend) -> String {
    match backend {
        wgpu::Backend::BrowserWebGpu => "WebGPU".to_owned(),
        wgpu::Backend::Gl => "WebGL2/GL".to_owned(),
        other => format!("{other:?}"),
    }
}
