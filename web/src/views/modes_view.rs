//! Root locus of the rotor's roots against a chosen scenario parameter (rotor speed, hinge
//! spring, lag damper, offset), optionally normalized by Ω, with a hover readout, click to
//! select a root (its mode shape is animated in 3D) and the mode table of the selected point.

use super::analysis_task::{AnalysisKind, SlicedAnalysis};
use egui_plot::{Arrows, MarkerShape, Plot, Points};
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

/// The roots of one mode family on the plot: its name, colour and each root's [`Root`].
type Family = (String, egui::Color32, Vec<Root>);

/// A root shown on the locus: its locus point and branch, and its plot coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Root {
    at: Selection,
    xy: [f64; 2],
}

/// What one frame's locus plot draws: the roots shown by family (sorted by name), the locus
/// point at the parameter's value now (if the sweep reaches it) and the axis unit suffix.
struct LocusFrame<'a> {
    families: &'a [Family],
    now: Option<(usize, f64)>,
    unit_axis: &'static str,
}

/// From this width (points) the plot stands beside the legend and the mode table.
const WIDE_LAYOUT: f32 = 820.0;
/// Width of the legend and mode-table column in the wide layout, points.
const TABLE_WIDTH: f32 = 480.0;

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

    /// The roots shown (the upper half plane, through the filter), by family, sorted by name.
    fn families(&self, points: &[LocusPoint]) -> Vec<Family> {
        let mut series: std::collections::BTreeMap<&str, Vec<Root>> = Default::default();
        for (point, p) in points.iter().enumerate() {
            for (branch, m) in p.modes.iter().enumerate() {
                if m.im < 0.0 || (self.rotor_only && !self.is_shown(m)) {
                    continue;
                }
                // By family: a root keeps one series when its partner's share crosses 5 %.
                series.entry(&m.family).or_default().push(Root {
                    at: Selection { point, branch },
                    xy: self.coords(p, m),
                });
            }
        }
        series
            .into_iter()
            .map(|(name, roots)| (name.to_owned(), super::family_color(name), roots))
            .collect()
    }

    /// The root-locus plot of `width` × `height` points: the families' roots with their
    /// arrows, the rings of the current value, the selected root; with the root under the
    /// pointer, if any.
    fn locus_plot(
        &self,
        ui: &mut egui::Ui,
        (width, height): (f32, f32),
        frame: &LocusFrame,
    ) -> (egui::Response, Option<Selection>) {
        let mut hovered: Option<(f32, Selection)> = None;
        let response = Plot::new("root_locus")
            .width(width)
            .height(height)
            .x_axis_label(format!("real part{}", frame.unit_axis))
            .y_axis_label(format!("imaginary part{}", frame.unit_axis))
            .show(ui, |plot_ui| {
                for (name, color, roots) in frame.families {
                    let xy: Vec<[f64; 2]> = roots.iter().map(|r| r.xy).collect();
                    plot_ui.points(
                        Points::new(name.as_str(), xy)
                            .color(*color)
                            .radius(2.5)
                            .shape(MarkerShape::Circle),
                    );
                    // Which way the root moves as the parameter grows: an arrow along the
                    // branch near its middle.
                    if let Some((a, b)) = middle_step(roots) {
                        plot_ui.arrows(
                            Arrows::new(format!("{name} →"), vec![a], vec![b])
                                .color(*color)
                                .highlight(true)
                                .tip_length(10.0),
                        );
                    }
                }
                let all = || frame.families.iter().flat_map(|(_, _, roots)| roots);
                if let Some((i, _)) = frame.now {
                    let rings: Vec<[f64; 2]> =
                        all().filter(|r| r.at.point == i).map(|r| r.xy).collect();
                    plot_ui.points(
                        Points::new("now", rings)
                            .color(egui::Color32::WHITE)
                            .radius(6.0)
                            .filled(false)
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
                    for r in all() {
                        let s = t.position_from_point(&egui_plot::PlotPoint::new(r.xy[0], r.xy[1]));
                        let d = s.distance(screen);
                        if d < 12.0 && hovered.is_none_or(|(best, _)| d < best) {
                            hovered = Some((d, r.at));
                        }
                    }
                }
            })
            .response;
        (response, hovered.map(|(_, at)| at))
    }

    /// Draws the view; `current` is the swept parameter's value in the scenario now (its roots
    /// are ringed).
    pub fn ui(&mut self, ui: &mut egui::Ui, current: Option<f64>) {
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
        let points = self.points().to_vec();
        let families = self.families(&points);
        // The roots at the parameter's value now: the locus point nearest it, if the sweep
        // reaches it (within one step).
        let step = (self.to - self.from).abs() / (self.steps.max(2) - 1) as f64;
        let now = current.and_then(|v| {
            points
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1.param - v).abs().total_cmp(&(b.1.param - v).abs()))
                .filter(|(_, p)| (p.param - v).abs() <= step.max(1e-12))
                .map(|(i, _)| (i, v))
        });
        // (Sorted by name, as the families are.)
        let entries: Vec<(String, egui::Color32)> =
            families.iter().map(|(n, c, _)| (n.clone(), *c)).collect();
        let frame = LocusFrame {
            families: &families,
            now,
            unit_axis,
        };
        let notes = |ui: &mut egui::Ui| {
            ui.small(format!("arrows: increasing {label}"));
            if let Some((i, v)) = now {
                ui.small(format!(
                    "rings: now, {label} = {} {unit} (nearest point {})",
                    short(v),
                    short(points[i].param)
                ));
            }
        };
        // Wide: the plot beside the legend and the mode table, both at full height. Narrow (a
        // phone): legend, plot and table stacked. The legend never covers a root, the table
        // scrolls.
        let wide = ui.available_width() >= WIDE_LAYOUT;
        let plotted = if wide {
            let width = ui.available_width() - TABLE_WIDTH - 12.0;
            let height = ui.available_height().clamp(160.0, 900.0);
            ui.horizontal_top(|ui| {
                let plotted = self.locus_plot(ui, (width, height), &frame);
                ui.vertical(|ui| {
                    ui.set_width(TABLE_WIDTH);
                    super::family_legend(ui, &entries, 2);
                    notes(ui);
                    ui.separator();
                    self.mode_table(ui, key, label, unit);
                });
                plotted
            })
            .inner
        } else {
            // Stacked, the tab scrolls: the table below the plot is always reachable.
            // What shows of the tab (its rectangle can reach below the window).
            let visible = (ui.clip_rect().bottom() - ui.cursor().top()).min(ui.available_height());
            egui::ScrollArea::vertical()
                .id_salt("locus_stack")
                .show(ui, |ui| {
                    let top = ui.cursor().top();
                    let columns = if ui.available_width() > 600.0 { 3 } else { 2 };
                    super::family_legend(ui, &entries, columns);
                    notes(ui);
                    // The plot fills what the legend leaves of the visible height; the table
                    // follows below it (scroll).
                    let used = ui.cursor().top() - top;
                    let width = ui.available_width();
                    let height = (visible - used - 8.0).max(160.0);
                    let plotted = self.locus_plot(ui, (width, height), &frame);
                    self.mode_table(ui, key, label, unit);
                    plotted
                })
                .inner
        };
        let (response, hovered) = plotted;
        if let Some(sel) = hovered {
            let p = &points[sel.point];
            let m = &p.modes[sel.branch];
            response.clone().on_hover_text(format!(
                "{}\n{label} = {:.4} {unit}\nf = {:.3} Hz ({} per rev)\nσ = {:.4} 1/s, ζ = {:.4}",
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
    }

    /// The modes of the selected point (or the last one computed), as a table that scrolls.
    fn mode_table(&self, ui: &mut egui::Ui, key: &str, label: &str, unit: &str) {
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
        let speed = if self.bladed && key != "rotor.speed.omega_set" {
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
            "Modes at {label} = {} {unit}{speed}{hint}",
            short(p.param)
        ));
        egui::ScrollArea::vertical()
            .id_salt("mode_table")
            .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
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

/// A number in at most five significant figures ("44.4", "0.01", "2.000e5").
fn short(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e5 || v.abs() < 1e-3) {
        return format!("{v:.3e}");
    }
    let whole_digits = format!("{}", v.abs().trunc() as i64).len();
    let decimals = 5usize.saturating_sub(whole_digits);
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

/// The step of a branch (roots of one family, by locus point) nearest its middle between two
/// consecutive points that hold one root each: the arrow of increasing parameter.
fn middle_step(roots: &[Root]) -> Option<([f64; 2], [f64; 2])> {
    let at = |i: usize| roots.iter().filter(move |r| r.at.point == i);
    let single = |i: usize| at(i).count() == 1;
    let (first, last) = (roots.first()?.at.point, roots.last()?.at.point);
    let mid = (first + last) / 2;
    (first..last)
        .filter(|&i| single(i) && single(i + 1))
        .min_by_key(|&i| i.abs_diff(mid))
        .and_then(|i| {
            let (a, b) = (at(i).next()?.xy, at(i + 1).next()?.xy);
            (a != b).then_some((a, b))
        })
}

#[cfg(test)]
mod tests {
    use super::{Root, Selection, middle_step, short};

    #[test]
    fn the_arrow_is_the_middle_step_of_single_roots() {
        let root = |point, branch, xy| Root {
            at: Selection { point, branch },
            xy,
        };
        let pts = [
            root(0, 0, [0.0, 1.0]),
            root(1, 0, [0.0, 2.0]),
            root(1, 3, [5.0, 5.0]),
            root(2, 0, [0.0, 3.0]),
            root(3, 0, [0.0, 4.0]),
            root(4, 0, [0.0, 5.0]),
        ];
        // Middle of points 0..4 is 2: the step 2 → 3 holds one root at each end.
        assert_eq!(middle_step(&pts), Some(([0.0, 3.0], [0.0, 4.0])));
        assert_eq!(middle_step(&pts[..1]), None);
        assert_eq!(middle_step(&[]), None);
    }

    #[test]
    fn short_numbers_read_plainly() {
        assert_eq!(short(44.4), "44.4");
        assert_eq!(short(50.0), "50");
        assert_eq!(short(0.01), "0.01");
        assert_eq!(short(46772.0), "46772");
        assert_eq!(short(46770.0), "46770");
        assert_eq!(short(2e5), "2.000e5");
    }
}
