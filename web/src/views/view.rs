//! The [`View`] trait every plot tab implements, the [`ViewContext`] it reads each frame, and
//! [`Views`]: the tabs of the page, one per [`Tab`], so that the app asks for "the open tab"
//! instead of matching on each one.

use super::{CampbellView, ModesView, SpectrogramView, StabilityView, TimePlot};
use crate::lesson::Tab;
use crate::runner::SimRunner;
use rotorlab::scenario::Scenario;

/// What a view reads in a frame: the scenario (and its revision, bumped on every change), the
/// run (absent when the scenario cannot be built), and the clock and CPU budget for analyses.
pub struct ViewContext<'a> {
    /// The open scenario.
    pub scenario: &'a Scenario,
    /// Bumped on every change of the scenario (analyses restart when it changes).
    pub revision: u64,
    /// As `revision`, but not bumped by a new main-rotor speed set-point: the sweeps over rotor
    /// speed restart on this one (they set the speed at each point themselves).
    pub speed_sweep_revision: u64,
    /// The running simulation, if the scenario builds.
    pub runner: Option<&'a SimRunner>,
    /// Milliseconds since some origin (mocked in tests).
    pub clock_ms: &'a dyn Fn() -> f64,
    /// CPU time an analysis may take in this frame, ms.
    pub budget_ms: f64,
}

/// A plot tab.
pub trait View {
    /// Work between frames: a slice of an analysis. Default: nothing.
    fn update(&mut self, _ctx: &ViewContext) {}
    /// Draws the tab.
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext);
}

/// The main rotor's speed set-point, rad/s (the Ω the fan and stability plots mark).
fn omega_set(scenario: &Scenario) -> Option<f64> {
    scenario.helicopter().map(|h| h.rotor.speed.omega_set)
}

/// Says that the run is missing, for the views that draw it.
fn no_run(ui: &mut egui::Ui) {
    ui.label("No run to show: the scenario cannot be built (see the notice above).");
}

impl View for TimePlot {
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext) {
        match ctx.runner {
            Some(r) => TimePlot::ui(self, ui, r),
            None => no_run(ui),
        }
    }
}

impl View for SpectrogramView {
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext) {
        match ctx.runner {
            Some(r) => SpectrogramView::ui(self, ui, r),
            None => no_run(ui),
        }
    }
}

impl View for ModesView {
    fn update(&mut self, ctx: &ViewContext) {
        ModesView::update(
            self,
            ctx.scenario,
            ctx.revision,
            ctx.budget_ms,
            ctx.clock_ms,
        );
    }
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext) {
        let current = ctx.scenario.get(self.param_key()).ok();
        ModesView::ui(self, ui, current);
    }
}

impl View for CampbellView {
    fn update(&mut self, ctx: &ViewContext) {
        CampbellView::update(
            self,
            ctx.scenario,
            ctx.speed_sweep_revision,
            ctx.budget_ms,
            ctx.clock_ms,
        );
    }
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext) {
        let blades = ctx.scenario.helicopter().map_or(0, |h| h.rotor.blade_count);
        CampbellView::ui(self, ui, blades, omega_set(ctx.scenario));
    }
}

impl View for StabilityView {
    fn update(&mut self, ctx: &ViewContext) {
        StabilityView::update(
            self,
            ctx.scenario,
            ctx.speed_sweep_revision,
            ctx.budget_ms,
            ctx.clock_ms,
        );
    }
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewContext) {
        StabilityView::ui(self, ui, omega_set(ctx.scenario));
    }
}

/// The page's tabs, one view per [`Tab`].
pub struct Views {
    /// Time histories.
    pub time_plot: TimePlot,
    /// The live spectrogram.
    pub spectrogram: SpectrogramView,
    /// Root locus and mode table.
    pub modes: ModesView,
    /// Fan (Campbell) diagram.
    pub campbell: CampbellView,
    /// Stability against rotor speed.
    pub stability: StabilityView,
}

impl Views {
    /// The view of `tab`.
    pub fn get_mut(&mut self, tab: Tab) -> &mut dyn View {
        match tab {
            Tab::TimeHistory => &mut self.time_plot,
            Tab::Spectrogram => &mut self.spectrogram,
            Tab::RootLocus => &mut self.modes,
            Tab::Campbell => &mut self.campbell,
            Tab::Stability => &mut self.stability,
        }
    }
}
