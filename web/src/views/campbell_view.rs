//! The fan (Campbell) diagram: modal frequencies against rotor speed in the rotating frame
//! (blade coordinates) and in the fixed frame (multi-blade coordinates), with the k/rev lines.

use super::analysis_task::{AnalysisKind, SlicedAnalysis};
use egui_plot::{Line, MarkerShape, Plot, PlotPoint, Points, Text};
use rotorlab::analysis::LocusPoint;
use rotorlab::scenario::Scenario;

/// The fan-diagram view.
pub struct CampbellView {
    /// Lowest rotor speed, rad/s.
    pub from: f64,
    /// Highest rotor speed, rad/s.
    pub to: f64,
    /// Number of speeds.
    pub steps: usize,
    /// Show the fixed-frame (multi-blade) frequencies instead of the rotating-frame ones.
    pub fixed_frame: bool,
    /// Show the blade modes (flap, lag, coning) only.
    pub rotor_only: bool,
    analysis: SlicedAnalysis,
    /// The rotor speed the student clicked on the plot this frame, rad/s (the app sets Ω to it).
    pub picked_speed: Option<f64>,
}

impl CampbellView {
    /// A fan over [from, to] rad/s.
    pub fn new(from: f64, to: f64, fixed_frame: bool) -> Self {
        Self {
            from,
            to,
            steps: 24,
            fixed_frame,
            // The fixed frame is for ground resonance, where the hub modes are the point.
            rotor_only: !fixed_frame,
            analysis: SlicedAnalysis::default(),
            picked_speed: None,
        }
    }

    /// Runs a slice; restarts when the range or the scenario changed.
    pub fn update(
        &mut self,
        scenario: &Scenario,
        revision: u64,
        budget_ms: f64,
        clock: &dyn Fn() -> f64,
    ) {
        let kind = AnalysisKind::Campbell {
            from: self.from,
            to: self.to,
            steps: self.steps.max(2),
        };
        self.analysis
            .update(kind, scenario, revision, budget_ms, clock);
    }

    /// Draws the view; `blades` sets the k/rev lines drawn (1 … N+1), `omega_now` (rad/s) is
    /// marked, and a click sets Ω there ([`picked_speed`](Self::picked_speed)).
    pub fn ui(&mut self, ui: &mut egui::Ui, blades: usize, omega_now: Option<f64>) {
        ui.horizontal_wrapped(|ui| {
            super::omega_sweep_ui(ui, &mut self.from, &mut self.to, &mut self.steps, 100);
            ui.checkbox(&mut self.fixed_frame, "fixed frame (multi-blade)");
            ui.checkbox(&mut self.rotor_only, "flap & lag only");
            self.analysis.progress_ui(ui);
        });
        if let Some(e) = self.analysis.error() {
            ui.colored_label(egui::Color32::from_rgb(230, 110, 60), e);
        }
        let points: &[LocusPoint] = match self.analysis.task() {
            Some(t) if self.fixed_frame => t.fixed_frame(),
            Some(t) => t.locus(),
            None => &[],
        };
        let (from, to) = (self.from.min(self.to), self.from.max(self.to));
        let mut series: std::collections::BTreeMap<String, Vec<[f64; 2]>> = Default::default();
        for p in points {
            let shown = |m: &&rotorlab::analysis::Mode| {
                m.im > 0.0 && (!self.rotor_only || super::modes_view::is_rotor_mode(m))
            };
            for m in p.modes.iter().filter(shown) {
                series
                    // By family: a root keeps one series when its partner's share crosses 5 %.
                    .entry(m.family.clone())
                    .or_default()
                    .push([p.omega, m.im]);
            }
        }
        let f_top = frequency_top(&series, blades, to);
        let entries: Vec<(String, egui::Color32)> = series
            .keys()
            .map(|n| (n.clone(), super::family_color(n)))
            .collect();
        let plot_width = (ui.available_width() - super::LEGEND_WIDTH - 12.0).max(200.0);
        let height = ui.available_height().max(160.0);
        ui.horizontal_top(|ui| {
            let plot = Plot::new("campbell")
                .width(plot_width)
                .height(height)
                .x_axis_label("rotor speed Ω (rad/s)")
                .y_axis_label("frequency (rad/s)")
                .include_y(0.0)
                .include_y(f_top)
                .include_x(from)
                .include_x(to)
                .show(ui, |plot_ui| {
                    // The k/rev lines, clipped to the frequencies shown and labelled at their end
                    // (unnamed, so the legend lists only the modes).
                    for k in 1..=blades + 1 {
                        let k = k as f64;
                        if k * from >= f_top {
                            continue;
                        }
                        let end = to.min(f_top / k);
                        plot_ui.line(
                            Line::new("", vec![[from, k * from], [end, k * end]])
                                .color(egui::Color32::from_gray(110))
                                .style(egui_plot::LineStyle::dashed_dense()),
                        );
                        plot_ui.text(
                            Text::new("", PlotPoint::new(end, k * end), format!("{k}/rev"))
                                .color(egui::Color32::from_gray(150))
                                .anchor(egui::Align2::RIGHT_BOTTOM),
                        );
                    }
                    for (name, pts) in series {
                        let colour = super::family_color(&name);
                        plot_ui.points(
                            Points::new(name, pts)
                                .color(colour)
                                .radius(2.5)
                                .shape(MarkerShape::Circle),
                        );
                    }
                    if let Some(w) = omega_now {
                        super::omega_now_line(plot_ui, w);
                    }
                });
            self.picked_speed = super::clicked_speed(&plot);
            plot.response
                .on_hover_text("Click to set the rotor speed Ω there");
            ui.vertical(|ui| {
                ui.set_width(super::LEGEND_WIDTH);
                super::family_legend(ui, &entries, 1);
                ui.add_space(6.0);
                if let Some(w) = omega_now {
                    ui.small(format!(
                        "dashed: Ω now = {w:.1} rad/s (click the plot to set it)"
                    ));
                }
            });
        });
    }
}

/// Top of the frequency axis, rad/s: 15 % above the highest modal frequency of the sweep, or
/// the highest k/rev line at the top speed before any result is in.
fn frequency_top(
    series: &std::collections::BTreeMap<String, Vec<[f64; 2]>>,
    blades: usize,
    to: f64,
) -> f64 {
    let highest = series
        .values()
        .flatten()
        .map(|p| p[1])
        .fold(0.0_f64, f64::max);
    if highest > 0.0 {
        1.15 * highest
    } else {
        (blades + 1) as f64 * to
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorlab::analysis::{OperatingPoint, campbell};

    /// The page's fan diagram and `rotorlab campbell` run the same study: on a moving hub
    /// (ground-resonance stand) both frames give the same numbers.
    #[test]
    fn the_page_and_the_cli_give_the_same_fan() {
        let s = Scenario::preset("hammond-gr").unwrap();
        let mut view = CampbellView::new(4.0, 40.0, true);
        view.steps = 5;
        view.update(&s, 1, f64::INFINITY, &|| 0.0);
        let task = view.analysis.task().expect("the fan started");
        assert!(
            task.is_done() && task.error().is_none(),
            "{:?}",
            task.error()
        );
        let omegas: Vec<f64> = (0..5).map(|k| 4.0 + 9.0 * k as f64).collect();
        let cli = campbell(&s, &omegas, OperatingPoint::Equilibrium).unwrap();
        assert_eq!(task.locus(), &cli.rotating[..]);
        assert_eq!(task.fixed_frame(), &cli.fixed[..]);
        assert!(!cli.fixed.is_empty());
    }
}
