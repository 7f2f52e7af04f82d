//! Root locus of the rotor's roots against a chosen scenario parameter (rotor speed, hinge
//! spring, lag damper, offset), optionally normalized by Ω, with a hover readout, click to
//! select a root (its mode shape is animated in 3D) and the mode table of the selected point.

use super::analysis_task::{AnalysisKind, SlicedAnalysis};
use egui_plot::{Legend, MarkerShape, Plot, Points};
use rotorlab::analysis::{DofRole, LocusPoint, Mode};
use rotorlab::scenario::Scenario;

/// Parameters a locus can sweep: key, label, unit, default range. A scenario offers those
/// of its model (the keys it has).
pub const LOCUS_PARAMS: &[(&str, &str, &str, f64, f64)] = &[
    ("rotor.speed.omega_set", "rotor speed Ω", "rad/s", 5.0, 50.0),
    ("rotor.flap.stiffness", "flap spring", "N·m/rad", 0.0, 2e5),
    ("rotor.lag.damping", "lag damper", "N·m·s/rad", 0.0, 1e4),
    ("rotor.hinge_offset", "hinge offset", "m", 0.01, 0.5),
    ("control.pitch.kp", "pitch gain k_p", "V/rad", 0.1, 3.0),
    ("control.pitch.kd", "pitch gain k_d", "V·s/rad", 0.5, 12.0),
    ("control.pitch.ki", "pitch gain k_i", "V/(rad·s)", 0.0, 2.0),
    ("control.yaw.kp", "yaw gain k_p", "V/rad", 0.5, 8.0),
    ("control.decoupling", "decoupling", "V/V", 0.0, 2.0),
    (
        "control.linearized.altitude_kp",
        "altitude k_p",
        "1/s²",
        0.5,
        20.0,
    ),
    (
        "control.linearized.altitude_kd",
        "altitude k_d",
        "1/s",
        0.5,
        8.0,
    ),
    ("control.cascade.rate_kp", "rate gain", "1/s", 2.0, 40.0),
    (
        "control.cascade.attitude_kp",
        "attitude gain",
        "1/s",
        1.0,
        15.0,
    ),
    (
        "control.cascade.velocity_kp",
        "velocity gain",
        "1/s",
        0.5,
        8.0,
    ),
];

/// The selected root: point index and branch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Selection {
    /// Index of the locus point (parameter value).
    pub point: usize,
    /// Branch (mode) index.
    pub branch: usize,
}

/// The root-locus and mode-table view.
pub struct ModesView {
    /// Index into [`LOCUS_PARAMS`].
    pub param: usize,
    /// First parameter value.
    pub from: f64,
    /// Last parameter value.
    pub to: f64,
    /// Number of values.
    pub steps: usize,
    /// Divide the eigenvalues by Ω.
    pub normalize: bool,
    /// Show only flap and lag roots.
    pub rotor_only: bool,
    analysis: SlicedAnalysis,
    /// The clicked root, if any.
    pub selected: Option<Selection>,
    /// Indices of [`LOCUS_PARAMS`] the scenario has.
    offered: Vec<usize>,
    /// Whether the scenario has a bladed rotor (Ω normalization and the flap/lag filter apply).
    bladed: bool,
}

impl Default for ModesView {
    fn default() -> Self {
        let (_, _, _, from, to) = LOCUS_PARAMS[0];
        Self {
            param: 0,
            from,
            to,
            steps: 24,
            normalize: true,
            rotor_only: true,
            analysis: SlicedAnalysis::default(),
            selected: None,
            offered: (0..4).collect(),
            bladed: true,
        }
    }
}

/// Whether `label` names `word` as a whole word ("lag" is in "regressive lag", not in "fuselage").
fn has_word(label: &str, word: &str) -> bool {
    label
        .split(|c: char| !c.is_alphanumeric())
        .any(|w| w.eq_ignore_ascii_case(word))
}

/// Whether `m` is a rotor mode: its blade hinges (or multi-blade coordinates of them) hold
/// enough of its energy (typed roles, not its label), so that a collective lag led by the shaft
/// or a regressive lag led by the fuselage roll is shown with the flap and lag roots.
pub(crate) fn is_rotor_mode(m: &Mode) -> bool {
    m.is_rotor_mode()
}

/// Whether `m` is a beam mode of the twin rotor: led by its pitch or yaw (the airframe), not by
/// a rotor speed or a controller state.
fn is_beam_mode(m: &Mode) -> bool {
    m.role == DofRole::Airframe
}

fn mode_color(m: &Mode) -> egui::Color32 {
    if m.label.starts_with("beam pitch") {
        egui::Color32::from_rgb(80, 150, 240)
    } else if m.label.starts_with("beam yaw") {
        egui::Color32::from_rgb(240, 150, 50)
    } else if has_word(&m.label, "flap") || has_word(&m.label, "coning") {
        egui::Color32::from_rgb(80, 150, 240)
    } else if has_word(&m.label, "lag") {
        egui::Color32::from_rgb(240, 150, 50)
    } else if m.label.starts_with("height") {
        egui::Color32::from_rgb(80, 150, 240)
    } else if m.label.starts_with("roll") || m.label.starts_with("pitch") {
        egui::Color32::from_rgb(240, 150, 50)
    } else if m.label.starts_with("yaw") {
        egui::Color32::from_rgb(110, 200, 120)
    } else if m.label.starts_with("x position") || m.label.starts_with("y position") {
        egui::Color32::from_rgb(200, 120, 220)
    } else {
        egui::Color32::from_gray(150)
    }
}

impl ModesView {
    /// The view for `scenario`: the sweep parameters of its model, the first selected; Ω
    /// normalization and the flap/lag filter only for a bladed rotor.
    pub fn for_scenario(scenario: &Scenario) -> Self {
        let offered: Vec<usize> = (0..LOCUS_PARAMS.len())
            .filter(|&i| {
                let key = LOCUS_PARAMS[i].0;
                scenario.get(key).is_ok() && crate::params::acts(scenario, key)
            })
            .collect();
        let param = offered.first().copied().unwrap_or(0);
        let bladed = scenario.helicopter().is_some();
        let (_, _, _, from, to) = LOCUS_PARAMS[param];
        Self {
            param,
            from,
            to,
            normalize: bladed,
            rotor_only: true,
            offered,
            bladed,
            ..Self::default()
        }
    }

    /// Whether the filter ("flap & lag only", "airframe modes only") keeps mode `m`.
    fn is_shown(&self, m: &Mode) -> bool {
        if self.bladed {
            is_rotor_mode(m)
        } else {
            is_beam_mode(m)
        }
    }

    fn kind(&self) -> AnalysisKind {
        AnalysisKind::Locus {
            param: LOCUS_PARAMS[self.param].0.to_owned(),
            from: self.from,
            to: self.to,
            steps: self.steps.max(1),
        }
    }

    /// Runs a slice of the sweep; (re)starts it when its range or the scenario (`revision`) changed.
    pub fn update(
        &mut self,
        scenario: &Scenario,
        revision: u64,
        budget_ms: f64,
        clock: &dyn Fn() -> f64,
    ) {
        if self
            .analysis
            .update(self.kind(), scenario, revision, budget_ms, clock)
        {
            self.selected = None;
        }
    }

    /// The swept scenario key.
    pub fn param_key(&self) -> &'static str {
        LOCUS_PARAMS[self.param].0
    }

    /// Locus points computed so far.
    pub fn points(&self) -> &[LocusPoint] {
        self.analysis.task().map_or(&[], |t| t.locus())
    }

    /// (done, total) values of the sweep.
    pub fn progress(&self) -> (usize, usize) {
        self.analysis.progress()
    }

    /// The selected mode with its locus point.
    pub fn selected_mode(&self) -> Option<(&LocusPoint, &Mode)> {
        let s = self.selected?;
        let p = self.points().get(s.point)?;
        Some((p, p.modes.get(s.branch)?))
    }

    fn coords(&self, p: &LocusPoint, m: &Mode) -> [f64; 2] {
        if self.normalize && p.omega.abs() > 0.0 {
            [m.re / p.omega.abs(), m.im / p.omega.abs()]
        } else {
            [m.re, m.im]
        }
    }

    /// Draws the view.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let (key, label, unit, d_from, d_to) = LOCUS_PARAMS[self.param];
        ui.horizontal_wrapped(|ui| {
            let before = self.param;
            egui::ComboBox::from_label("Sweep")
                .selected_text(label)
                .show_ui(ui, |ui| {
                    for &i in &self.offered {
                        ui.selectable_value(&mut self.param, i, LOCUS_PARAMS[i].1);
                    }
                });
            if self.param != before {
                let (_, _, _, f, t) = LOCUS_PARAMS[self.param];
                self.from = f;
                self.to = t;
            }
            let speed = ((d_to - d_from).abs() / 200.0).max(1e-4);
            super::labelled(
                ui,
                "from",
                egui::DragValue::new(&mut self.from)
                    .speed(speed)
                    .suffix(format!(" {unit}")),
            );
            super::labelled(
                ui,
                "to",
                egui::DragValue::new(&mut self.to)
                    .speed(speed)
                    .suffix(format!(" {unit}")),
            );
            super::labelled(
                ui,
                "points",
                egui::DragValue::new(&mut self.steps).range(2..=200),
            );
            if self.bladed {
                ui.checkbox(&mut self.normalize, "divide by Ω");
                ui.checkbox(&mut self.rotor_only, "flap & lag only");
            } else {
                ui.checkbox(&mut self.rotor_only, "airframe modes only");
            }
            self.analysis.progress_ui(ui);
        });
        if let Some(e) = self.analysis.error() {
            ui.colored_label(
                egui::Color32::from_rgb(230, 110, 60),
                format!("The sweep stopped: {e}"),
            );
        }
        let unit_axis = if self.normalize {
            " / Ω"
        } else {
            " (1/s, rad/s)"
        };
        let height = (ui.available_height() * 0.62).max(160.0);
        let points = self.points().to_vec();
        let mut hovered: Option<(f64, Selection)> = None;
        let response = Plot::new("root_locus")
            .legend(Legend::default().position(egui_plot::Corner::LeftTop))
            .height(height)
            .x_axis_label(format!("real part{unit_axis}"))
            .y_axis_label(format!("imaginary part{unit_axis}"))
            .show(ui, |plot_ui| {
                let mut series: std::collections::BTreeMap<String, (egui::Color32, Vec<[f64; 2]>)> =
                    Default::default();
                for p in &points {
                    for m in p.modes.iter().filter(|m| m.im >= 0.0) {
                        if self.rotor_only && !self.is_shown(m) {
                            continue;
                        }
                        let e = series
                            // By family: a root keeps one series when its partner's share crosses 5 %.
                            .entry(m.family.clone())
                            .or_insert((mode_color(m), Vec::new()));
                        e.1.push(self.coords(p, m));
                    }
                }
                for (name, (color, pts)) in series {
                    plot_ui.points(
                        Points::new(name, pts)
                            .color(color)
                            .radius(2.5)
                            .shape(MarkerShape::Circle),
                    );
                }
                if let Some((p, m)) = self.selected_mode() {
                    plot_ui.points(
                        Points::new("selected", vec![self.coords(p, m)])
                            .color(egui::Color32::WHITE)
                            .radius(6.0)
                            .shape(MarkerShape::Diamond),
                    );
                }
                if let Some(pointer) = plot_ui.pointer_coordinate() {
                    let t = plot_ui.transform();
                    let screen = t.position_from_point(&pointer);
                    for (pi, p) in points.iter().enumerate() {
                        for (bi, m) in p.modes.iter().enumerate() {
                            if m.im < 0.0 || (self.rotor_only && !self.is_shown(m)) {
                                continue;
                            }
                            let c = self.coords(p, m);
                            let s = t.position_from_point(&egui_plot::PlotPoint::new(c[0], c[1]));
                            let d = s.distance(screen) as f64;
                            if d < 12.0 && hovered.is_none_or(|(best, _)| d < best) {
                                hovered = Some((
                                    d,
                                    Selection {
                                        point: pi,
                                        branch: bi,
                                    },
                                ));
                            }
                        }
                    }
                }
            })
            .response;
        if let Some((_, sel)) = hovered {
            let p = &points[sel.point];
            let m = &p.modes[sel.branch];
            response.clone().on_hover_text(format!(
                "{}\n{key} = {:.4} {unit}\nf = {:.3} Hz ({} per rev)\nσ = {:.4} 1/s, ζ = {:.4}",
                m.label,
                p.param,
                m.freq_hz,
                m.per_rev.map_or("–".into(), |r| format!("{r:.3}")),
                m.re,
                m.damping_ratio
            ));
            if response.clicked() {
                self.selected = Some(sel);
            }
        }
        self.mode_table(ui, key, unit);
    }

    fn mode_table(&self, ui: &mut egui::Ui, key: &str, unit: &str) {
        let points = self.points();
        let Some(index) = self
            .selected
            .map(|s| s.point)
            .or(points.len().checked_sub(1))
        else {
            ui.label("Computing the first point…");
            return;
        };
        let p = &points[index];
        let speed = if self.bladed {
            format!(" (Ω = {:.2} rad/s)", p.omega)
        } else {
            String::new()
        };
        let hint = if self.selected.is_none() && self.bladed {
            " — click a root to pick a point and animate its mode"
        } else if self.selected.is_none() {
            " — click a root to pick its point"
        } else {
            ""
        };
        ui.label(format!(
            "Modes at {key} = {:.4} {unit}{speed}{hint}",
            p.param
        ));
        egui::ScrollArea::vertical()
            .id_salt("mode_table")
            .show(ui, |ui| {
                egui::Grid::new("mode_table_grid")
                    .striped(true)
                    .show(ui, |ui| {
                        for h in ["mode", "σ (1/s)", "ω (rad/s)", "f (Hz)", "per rev", "ζ"] {
                            ui.strong(h);
                        }
                        ui.end_row();
                        let mut modes: Vec<&Mode> = p
                            .modes
                            .iter()
                            .filter(|m| m.im >= 0.0 && (!self.rotor_only || self.is_shown(m)))
                            .collect();
                        modes.sort_by(|a, b| a.freq_rad_s.total_cmp(&b.freq_rad_s));
                        for m in modes {
                            ui.label(&m.label);
                            ui.label(format!("{:.4}", m.re));
                            ui.label(format!("{:.3}", m.im));
                            ui.label(format!("{:.3}", m.freq_hz));
                            ui.label(m.per_rev.map_or("–".into(), |r| format!("{r:.3}")));
                            ui.label(format!("{:.4}", m.damping_ratio));
                            ui.end_row();
                        }
                    });
            });
    }
}

#[cfg(test)]
mod tests {
    use super::has_word;

    #[test]
    fn lag_is_a_word_not_a_substring() {
        assert!(has_word("regressive lag", "lag"));
        assert!(has_word("blade 2 lag", "lag"));
        assert!(!has_word("fuselage pitch", "lag"));
        assert!(has_word("coning (collective flap)", "flap"));
    }
}
