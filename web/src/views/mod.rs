//! The plot tabs of the central area: one struct per view, each a [`View`] (its `update` and
//! `ui`), held together in [`Views`].

mod analysis_task;
mod campbell_view;
mod colormap;
mod modes_view;
mod spectrogram_view;
mod stability_view;
mod time_plot;
mod view;

pub use campbell_view::CampbellView;
pub use modes_view::{ModesView, Selection};
pub use spectrogram_view::SpectrogramView;
pub use stability_view::StabilityView;
pub use time_plot::{PinnedRun, TimePlot};
pub use view::{ViewContext, Views};

/// Adds `widget` after a text `label` that names it for screen readers and UI tests.
pub(crate) fn labelled(
    ui: &mut egui::Ui,
    label: &str,
    widget: impl egui::Widget,
) -> egui::Response {
    let l = ui.label(label);
    ui.add(widget).labelled_by(l.id)
}

/// The rotor-speed sweep controls shared by the fan and stability views: first and last Ω
/// (rad/s) and the number of speeds, at most `max_steps`.
pub(crate) fn omega_sweep_ui(
    ui: &mut egui::Ui,
    from: &mut f64,
    to: &mut f64,
    steps: &mut usize,
    max_steps: usize,
) {
    labelled(
        ui,
        "Ω from",
        egui::DragValue::new(from)
            .range(0.5..=200.0)
            .speed(0.2)
            .suffix(" rad/s"),
    );
    labelled(
        ui,
        "to",
        egui::DragValue::new(to)
            .range(1.0..=200.0)
            .speed(0.2)
            .suffix(" rad/s"),
    );
    labelled(
        ui,
        "points",
        egui::DragValue::new(steps).range(2..=max_steps),
    );
}

/// The colour of a mode family on the root locus and the fan diagram: flap families in blues
/// and violets, lag families in oranges, reds and yellows (each of coning/collective,
/// differential, progressive, regressive its own), the twin rotor's and the multirotor's
/// airframe families their own, anything else from a fixed set by its name (the same name always
/// gets the same colour).
pub(crate) fn family_color(family: &str) -> egui::Color32 {
    use egui::Color32 as C;
    let has = |w: &str| {
        family
            .split(|c: char| !c.is_alphanumeric())
            .any(|x| x.eq_ignore_ascii_case(w))
    };
    let flap = has("flap") || has("coning");
    let lag = has("lag");
    let kind = [
        "collective",
        "coning",
        "differential",
        "progressive",
        "regressive",
    ]
    .iter()
    .position(|k| has(k));
    match (flap, lag, kind) {
        (true, _, Some(0 | 1)) => C::from_rgb(80, 150, 240),
        (true, _, Some(2)) => C::from_rgb(140, 210, 255),
        (true, _, Some(3)) => C::from_rgb(60, 200, 185),
        (true, _, Some(4)) => C::from_rgb(165, 130, 245),
        (true, _, _) => C::from_rgb(100, 170, 230),
        (_, true, Some(0 | 1)) => C::from_rgb(245, 150, 50),
        (_, true, Some(2)) => C::from_rgb(250, 215, 80),
        (_, true, Some(3)) => C::from_rgb(240, 90, 70),
        (_, true, Some(4)) => C::from_rgb(235, 125, 185),
        (_, true, _) => C::from_rgb(240, 170, 90),
        // The support (hub stand, fuselage, shaft): a colour per direction.
        _ if has("hub") || has("fuselage") || has("stand") || has("shaft") => {
            if has("x") || has("roll") {
                C::from_rgb(175, 175, 175)
            } else if has("y") || has("pitch") {
                C::from_rgb(110, 200, 120)
            } else {
                C::from_rgb(195, 150, 115)
            }
        }
        _ if family.starts_with("beam pitch") || family.starts_with("height") => {
            C::from_rgb(80, 150, 240)
        }
        _ if family.starts_with("beam yaw")
            || family.starts_with("roll")
            || family.starts_with("pitch") =>
        {
            C::from_rgb(245, 150, 50)
        }
        _ if family.starts_with("yaw") => C::from_rgb(110, 200, 120),
        _ if family.starts_with("x position") || family.starts_with("y position") => {
            C::from_rgb(200, 120, 220)
        }
        _ => {
            const OTHERS: [C; 5] = [
                C::from_rgb(120, 200, 120),
                C::from_rgb(170, 170, 170),
                C::from_rgb(200, 200, 110),
                C::from_rgb(120, 190, 190),
                C::from_rgb(190, 150, 120),
            ];
            let h = family
                .bytes()
                .fold(0u32, |h, b| h.wrapping_mul(31).wrapping_add(u32::from(b)));
            OTHERS[h as usize % OTHERS.len()]
        }
    }
}

/// The rotor speed (plot x, rad/s) where a plot against Ω was clicked, if it was, to 0.1 rad/s
/// (finer than a click can aim): the fan and stability plots set the scenario's Ω there.
pub(crate) fn clicked_speed<R>(plot: &egui_plot::PlotResponse<R>) -> Option<f64> {
    if !plot.response.clicked() {
        return None;
    }
    let at = plot.response.interact_pointer_pos()?;
    let omega = plot.transform.value_from_position(at).x;
    (omega.is_finite() && omega > 0.0).then_some((omega * 10.0).round() / 10.0)
}

/// The dashed line at the rotor speed Ω now (rad/s) on a plot against Ω.
pub(crate) fn omega_now_line(plot_ui: &mut egui_plot::PlotUi, omega: f64) {
    plot_ui.vline(
        egui_plot::VLine::new(format!("Ω now ({omega:.1} rad/s)"), omega)
            .color(egui::Color32::from_rgb(240, 220, 120))
            .style(egui_plot::LineStyle::dashed_loose()),
    );
}

/// Width of the legend column beside the locus and fan plots, points.
pub(crate) const LEGEND_WIDTH: f32 = 190.0;

/// The legend of a plot's mode families, beside the plot (never over its roots): a colour
/// swatch and the name of each, in `columns` columns.
pub(crate) fn family_legend(
    ui: &mut egui::Ui,
    families: &[(String, egui::Color32)],
    columns: usize,
) {
    ui.small("mode families");
    egui::Grid::new(ui.next_auto_id())
        .num_columns(columns.max(1))
        .spacing(egui::vec2(10.0, 2.0))
        .show(ui, |ui| {
            for (k, (name, colour)) in families.iter().enumerate() {
                ui.horizontal(|ui| {
                    let (rect, _) =
                        ui.allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
                    ui.painter().circle_filled(rect.center(), 4.5, *colour);
                    ui.label(egui::RichText::new(name).small());
                });
                if (k + 1) % columns.max(1) == 0 {
                    ui.end_row();
                }
            }
        });
}

#[cfg(test)]
mod family_tests {
    use super::family_color;

    /// The eight multi-blade families of a four-bladed rotor have eight colours; flap and lag
    /// families differ; a name always gets the same colour.
    #[test]
    fn every_multi_blade_family_has_its_own_colour() {
        let names = [
            "coning (collective flap)",
            "differential flap",
            "progressive flap",
            "regressive flap",
            "collective lag",
            "differential lag",
            "progressive lag",
            "regressive lag",
        ];
        let mut colours: Vec<_> = names.iter().map(|n| family_color(n)).collect();
        colours.sort_by_key(|c| c.to_array());
        colours.dedup();
        assert_eq!(colours.len(), names.len());
        assert_eq!(family_color("fuselage roll"), family_color("fuselage roll"));
        assert_ne!(family_color("blade 1 flap"), family_color("blade 1 lag"));
        // "lag" is a word, not a part of "fuselage".
        assert_ne!(
            family_color("fuselage pitch"),
            family_color("collective lag")
        );
        assert_ne!(family_color("fuselage pitch"), family_color("blade 2 lag"));
        // The ground-resonance stand's three: each its own, none a lag colour.
        let hub = ["hub x", "hub y", "hub rotation"].map(family_color);
        assert!(hub[0] != hub[1] && hub[1] != hub[2] && hub[0] != hub[2]);
        assert!(hub.iter().all(|c| *c != family_color("differential lag")));
    }
}
