//! Time histories of chosen channels (egui_plot), with a channel picker and an auto-scrolling
//! window.

use crate::runner::SimRunner;
use egui_plot::{Legend, Line, Plot};

/// The time-history view.
pub struct TimePlot {
    /// Names of the plotted channels.
    pub channels: Vec<String>,
    /// Width of the auto-scroll window, s (0 shows the whole history).
    pub window: f64,
    pick: String,
}

impl TimePlot {
    /// A view plotting `channels`.
    pub fn new(channels: &[&str]) -> Self {
        Self {
            channels: channels.iter().map(|c| (*c).to_owned()).collect(),
            window: 10.0,
            pick: String::new(),
        }
    }

    /// Draws the view.
    pub fn ui(&mut self, ui: &mut egui::Ui, runner: &SimRunner) {
        let Self {
            channels,
            window,
            pick,
        } = self;
        ui.horizontal_wrapped(|ui| {
            ui.label("Channels:");
            let mut remove = None;
            for (i, c) in channels.iter().enumerate() {
                if ui
                    .small_button(format!("{c} ×"))
                    .on_hover_text("Remove from the plot")
                    .clicked()
                {
                    remove = Some(i);
                }
            }
            if let Some(i) = remove {
                channels.remove(i);
            }
            egui::ComboBox::from_label("add channel")
                .selected_text("add…")
                .show_ui(ui, |ui| {
                    for name in runner.channel_names().iter().skip(1) {
                        ui.selectable_value(pick, name.clone(), name);
                    }
                });
            if !pick.is_empty() {
                if !channels.contains(pick) {
                    channels.push(pick.clone());
                }
                pick.clear();
            }
            ui.separator();
            super::labelled(
                ui,
                "window",
                egui::DragValue::new(window)
                    .range(0.0..=60.0)
                    .speed(0.1)
                    .suffix(" s"),
            )
            .on_hover_text("Width of the scrolling time window; 0 shows everything recorded");
        });
        let history = runner.history();
        let t_now = history.last().map_or(0.0, |r| r[0]);
        let t_min = if *window > 0.0 {
            t_now - *window
        } else {
            f64::NEG_INFINITY
        };
        let units = runner.channel_units();
        Plot::new("time_history")
            .legend(Legend::default())
            .x_axis_label("time (s)")
            .auto_bounds(egui::Vec2b::new(true, true))
            .show(ui, |plot_ui| {
                for name in channels.iter() {
                    if let Some(i) = runner.channel_index(name) {
                        let label = format!("{name} ({})", units[i]);
                        plot_ui.line(Line::new(label, history.series(0, i, t_min)));
                    }
                }
            });
    }
}
