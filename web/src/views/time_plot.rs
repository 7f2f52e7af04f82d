//! Time histories of chosen channels (egui_plot), with a channel picker and an auto-scrolling
//! window: one strip per unit, stacked, with linked time axes, so that channels of different
//! units never share a y axis.

use crate::history::History;
use crate::runner::SimRunner;
use egui_plot::{Legend, Line, LineStyle, Plot};

/// Colours of a strip's lines, in order (a pinned run's line takes its channel's, dashed).
const LINE_COLOURS: [egui::Color32; 6] = [
    egui::Color32::from_rgb(235, 110, 100),
    egui::Color32::from_rgb(90, 160, 240),
    egui::Color32::from_rgb(120, 200, 110),
    egui::Color32::from_rgb(240, 190, 70),
    egui::Color32::from_rgb(190, 130, 230),
    egui::Color32::from_rgb(90, 200, 200),
];

/// An earlier run pinned for comparison: drawn dashed beside the live lines, at the same times
/// since its start.
#[derive(Clone)]
pub struct PinnedRun {
    /// What it was, in a few words (preset, changes, time reached).
    pub label: String,
    /// Its channel names (column `i` of `history` is `names[i]`).
    pub names: Vec<String>,
    /// Its recorded history.
    pub history: History,
}

impl PinnedRun {
    /// The run of `runner` as it stands now, labelled `label`.
    pub fn of(runner: &SimRunner, label: String) -> Self {
        Self {
            label,
            names: runner.channel_names().to_vec(),
            history: runner.history().clone(),
        }
    }
}

/// The time-history view.
pub struct TimePlot {
    /// Names of the plotted channels.
    pub channels: Vec<String>,
    /// Width of the auto-scroll window, s (0 shows the whole history).
    pub window: f64,
    /// Most points a line is drawn with (the lighter mode's), or every recorded row.
    pub max_points: Option<usize>,
    /// The earlier run drawn beside this one, if one is pinned.
    pub reference: Option<PinnedRun>,
    pick: String,
}

impl TimePlot {
    /// A view plotting `channels`.
    pub fn new(channels: &[&str]) -> Self {
        Self {
            channels: channels.iter().map(|c| (*c).to_owned()).collect(),
            window: 10.0,
            max_points: None,
            reference: None,
            pick: String::new(),
        }
    }

    /// Draws the view.
    pub fn ui(&mut self, ui: &mut egui::Ui, runner: &SimRunner) {
        let Self {
            channels,
            window,
            max_points,
            reference,
            pick,
        } = self;
        let max_points = *max_points;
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
        if let Some(r) = reference.as_ref() {
            ui.label(egui::RichText::new(format!("Dashed: the pinned run ({})", r.label)).small());
        }
        let history = runner.history();
        let t_now = history.last().map_or(0.0, |r| r[0]);
        let t_min = if *window > 0.0 {
            t_now - *window
        } else {
            f64::NEG_INFINITY
        };
        let units = runner.channel_units();
        let groups = unit_groups(channels, |n| runner.channel_index(n), units);
        // One strip per unit, stacked, their time axes and cursors linked: angles in rad keep
        // their own scale next to accelerations or forces.
        let n = groups.len().max(1);
        let gap = 4.0;
        let strip = ((ui.available_height() - gap * (n - 1) as f32) / n as f32).max(60.0);
        let link = ui.make_persistent_id("time_history_x");
        if groups.is_empty() {
            ui.label("Add a channel to plot it.");
        }
        for (k, (unit, members)) in groups.iter().enumerate() {
            let last = k + 1 == groups.len();
            Plot::new(("time_history", k))
                .height(strip)
                .legend(Legend::default())
                .link_axis(link, [true, false])
                .link_cursor(link, [true, false])
                .y_axis_label(if unit.is_empty() { "–" } else { unit })
                .x_axis_label(if last { "time (s)" } else { "" })
                .auto_bounds(egui::Vec2b::new(true, true))
                .show(ui, |plot_ui| {
                    for (k, (name, i)) in members.iter().enumerate() {
                        let colour = LINE_COLOURS[k % LINE_COLOURS.len()];
                        let label = format!("{name} ({unit})");
                        let points = line(history, *i, t_min, max_points);
                        plot_ui.line(Line::new(label, points).color(colour));
                        // The pinned run's line, dashed, over the same times since the start.
                        if let Some(r) = reference.as_ref()
                            && let Some(j) = r.names.iter().position(|n| n == name)
                        {
                            let pts = line(&r.history, j, t_min, max_points);
                            let pts: Vec<[f64; 2]> =
                                pts.into_iter().take_while(|p| p[0] <= t_now).collect();
                            plot_ui.line(
                                Line::new(format!("{name}, pinned run ({unit})"), pts)
                                    .style(LineStyle::dashed_loose())
                                    .color(colour.gamma_multiply(0.75)),
                            );
                        }
                    }
                });
            if !last {
                ui.add_space(gap);
            }
        }
    }
}

/// Channel `y` of `history` against time (channel 0) from `t_min`, every row or at most
/// `max_points` of them.
fn line(history: &History, y: usize, t_min: f64, max_points: Option<usize>) -> Vec<[f64; 2]> {
    match max_points {
        Some(m) => history.series_at_most(0, y, t_min, m),
        None => history.series(0, y, t_min),
    }
}

/// The plotted channels grouped by unit, in order of first appearance: (unit, [(name, index)]).
/// Channels the runner does not have are left out.
fn unit_groups<'a>(
    channels: &'a [String],
    index_of: impl Fn(&str) -> Option<usize>,
    units: &[&'a str],
) -> Vec<(&'a str, Vec<(&'a str, usize)>)> {
    let mut groups: Vec<(&str, Vec<(&str, usize)>)> = Vec::new();
    for name in channels {
        let Some(i) = index_of(name) else { continue };
        let unit = units.get(i).copied().unwrap_or("");
        match groups.iter_mut().find(|(u, _)| *u == unit) {
            Some((_, members)) => members.push((name, i)),
            None => groups.push((unit, vec![(name, i)])),
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_are_grouped_by_unit_in_order() {
        let names = ["time", "omega", "lag_1", "acc_pt_y", "lag_2"];
        let units = ["s", "rad/s", "rad", "m/s²", "rad"];
        let index = |n: &str| names.iter().position(|m| *m == n);
        let picked: Vec<String> = ["lag_1", "acc_pt_y", "lag_2", "nope", "omega"]
            .iter()
            .map(|s| (*s).to_owned())
            .collect();
        let g = unit_groups(&picked, index, &units);
        assert_eq!(
            g,
            vec![
                ("rad", vec![("lag_1", 2), ("lag_2", 4)]),
                ("m/s²", vec![("acc_pt_y", 3)]),
                ("rad/s", vec![("omega", 1)]),
            ]
        );
    }
}
