//! Stability against rotor speed: the real part of the least-stable mode at each Ω (by
//! multi-blade eigenvalues where the system is time-invariant, by Floquet where it is periodic,
//! e.g. with one lag damper out), with the unstable band shaded.

use super::analysis_task::{AnalysisKind, SlicedAnalysis};
use egui_plot::{HLine, Legend, Line, MarkerShape, Plot, Points};
use rotorlab::analysis::StabilityPoint;
use rotorlab::scenario::Scenario;

/// What a stability scan lets the page say. A verdict over the range is given only when every
/// point was computed; a failed or missing point is named, never passed over.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Points remain to be computed.
    Running,
    /// The scan could not start or stopped: the reason.
    Failed(String),
    /// Every point computed, and no least-stable real part is positive.
    Stable {
        /// Number of speeds scanned.
        count: usize,
        /// Lowest and highest speed scanned, rad/s.
        range: (f64, f64),
    },
    /// Bands of consecutive computed speeds with a positive least-stable real part.
    Unstable {
        /// (first, last) unstable speed of each band, rad/s.
        bands: Vec<(f64, f64)>,
        /// Speeds that could not be computed, rad/s.
        missing: Vec<f64>,
    },
    /// No computed point is unstable, but some speeds could not be computed: no verdict.
    Incomplete {
        /// Speeds computed.
        computed: usize,
        /// Speeds asked for.
        total: usize,
        /// The speeds that failed, rad/s, with the reason.
        failed: Vec<(f64, String)>,
    },
}

impl Verdict {
    /// Judges a finished or running scan of `total` speeds from its computed `points` and its
    /// `failed` speeds (both in increasing Ω); `error` is why the scan stopped, if it did.
    pub fn of(
        points: &[StabilityPoint],
        failed: &[(f64, String)],
        total: usize,
        error: Option<&str>,
    ) -> Verdict {
        if let Some(e) = error {
            return Verdict::Failed(e.to_owned());
        }
        let done = points.len() + failed.len();
        if done < total || total == 0 {
            return Verdict::Running;
        }
        // Walk the speeds in order; a failed speed ends a band (its stability is unknown).
        let mut all: Vec<(f64, Option<bool>)> = points
            .iter()
            .map(|p| (p.omega, Some(p.max_re > 0.0)))
            .chain(failed.iter().map(|(w, _)| (*w, None)))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut bands = Vec::new();
        let mut open: Option<(f64, f64)> = None;
        for &(w, unstable) in &all {
            match (unstable, open.as_mut()) {
                (Some(true), Some(band)) => band.1 = w,
                (Some(true), None) => open = Some((w, w)),
                _ => bands.extend(open.take()),
            }
        }
        bands.extend(open);
        if !bands.is_empty() {
            return Verdict::Unstable {
                bands,
                missing: failed.iter().map(|(w, _)| *w).collect(),
            };
        }
        if !failed.is_empty() {
            return Verdict::Incomplete {
                computed: points.len(),
                total,
                failed: failed.to_vec(),
            };
        }
        let lo = all.first().map_or(0.0, |p| p.0);
        let hi = all.last().map_or(0.0, |p| p.0);
        Verdict::Stable {
            count: points.len(),
            range: (lo, hi),
        }
    }

    /// The verdict in words (empty while running).
    pub fn text(&self) -> String {
        let list = |ws: &mut dyn Iterator<Item = f64>| {
            let v: Vec<String> = ws.map(|w| format!("{w:.1}")).collect();
            if v.len() > 6 {
                format!("{}, … ({} in all)", v[..5].join(", "), v.len())
            } else {
                v.join(", ")
            }
        };
        match self {
            Verdict::Running => String::new(),
            Verdict::Failed(e) => format!("No verdict: the scan stopped ({e})."),
            Verdict::Stable { count, range } => format!(
                "stable at all {count} speeds scanned, Ω = {:.1}–{:.1} rad/s",
                range.0, range.1
            ),
            Verdict::Unstable { bands, missing } => {
                let b: Vec<String> = bands
                    .iter()
                    .map(|(lo, hi)| format!("[{lo:.1}, {hi:.1}]"))
                    .collect();
                let mut t = format!("unstable for Ω in {} rad/s", b.join(" and "));
                if !missing.is_empty() {
                    t += &format!(
                        "; not computed at Ω = {} rad/s (no verdict there)",
                        list(&mut missing.iter().copied())
                    );
                }
                t
            }
            Verdict::Incomplete {
                computed,
                total,
                failed,
            } => format!(
                "No verdict: only {computed} of {total} speeds could be computed. \
                 Missing Ω = {} rad/s: {}",
                list(&mut failed.iter().map(|f| f.0)),
                failed.first().map_or("", |f| f.1.as_str())
            ),
        }
    }
}

/// The stability view.
pub struct StabilityView {
    /// Lowest rotor speed, rad/s.
    pub from: f64,
    /// Highest rotor speed, rad/s.
    pub to: f64,
    /// Number of speeds.
    pub steps: usize,
    analysis: SlicedAnalysis,
    /// The rotor speed the student clicked on the plot this frame, rad/s (the app sets Ω to it).
    pub picked_speed: Option<f64>,
}

impl Default for StabilityView {
    fn default() -> Self {
        Self {
            from: 4.0,
            to: 40.0,
            steps: 37,
            analysis: SlicedAnalysis::default(),
            picked_speed: None,
        }
    }
}

impl StabilityView {
    /// Runs a slice; restarts when the range or the scenario changed.
    pub fn update(
        &mut self,
        scenario: &Scenario,
        revision: u64,
        budget_ms: f64,
        clock: &dyn Fn() -> f64,
    ) {
        let kind = AnalysisKind::Stability {
            from: self.from,
            to: self.to,
            steps: self.steps.max(2),
        };
        self.analysis
            .update(kind, scenario, revision, budget_ms, clock);
    }

    /// The verdict the scan allows so far.
    pub fn verdict(&self) -> Verdict {
        match self.analysis.task() {
            None => Verdict::Failed(
                self.analysis
                    .error()
                    .unwrap_or("the scan did not start")
                    .to_owned(),
            ),
            Some(t) => Verdict::of(t.stability(), t.stability_failures(), t.total(), t.error()),
        }
    }

    /// Number of speeds whose point could not be computed.
    pub fn missing(&self) -> usize {
        self.analysis
            .task()
            .map_or(0, |t| t.stability_failures().len())
    }

    /// Rotor speeds (rad/s) of the computed points whose least-stable real part is positive.
    pub fn unstable_speeds(&self) -> Vec<f64> {
        self.analysis.task().map_or_else(Vec::new, |t| {
            t.stability()
                .iter()
                .filter(|p| p.max_re > 0.0)
                .map(|p| p.omega)
                .collect()
        })
    }

    /// Whether every point is computed.
    pub fn is_done(&self) -> bool {
        self.analysis.task().is_some_and(|t| t.is_done())
    }

    /// Whether the scan belongs to scenario revision `revision` (it restarts on the next update
    /// after a change).
    pub fn is_current(&self, revision: u64) -> bool {
        self.analysis.is_current(revision)
    }

    /// Draws the view; `omega_now` (rad/s) is marked, and a click on the plot sets Ω there
    /// ([`picked_speed`](Self::picked_speed)).
    pub fn ui(&mut self, ui: &mut egui::Ui, omega_now: Option<f64>) {
        ui.horizontal_wrapped(|ui| {
            super::omega_sweep_ui(ui, &mut self.from, &mut self.to, &mut self.steps, 200);
            self.analysis.progress_ui(ui);
        });
        let verdict = self.verdict();
        let colour = match verdict {
            Verdict::Stable { .. } => egui::Color32::from_rgb(90, 200, 110),
            Verdict::Unstable { .. } => egui::Color32::from_rgb(240, 90, 70),
            _ => egui::Color32::from_rgb(230, 110, 60),
        };
        let text = verdict.text();
        if !text.is_empty() {
            ui.add(egui::Label::new(egui::RichText::new(text).color(colour)).wrap());
        }
        let points = self.analysis.task().map_or(&[][..], |t| t.stability());
        let failed = self
            .analysis
            .task()
            .map_or(&[][..], |t| t.stability_failures());
        let plot = Plot::new("stability")
            .legend(Legend::default())
            .x_axis_label("rotor speed Ω (rad/s)")
            .y_axis_label("max real part (1/s)")
            .show(ui, |plot_ui| {
                plot_ui.hline(
                    HLine::new("stability boundary", 0.0).color(egui::Color32::from_gray(140)),
                );
                let line: Vec<[f64; 2]> = points.iter().map(|p| [p.omega, p.max_re]).collect();
                plot_ui.line(
                    Line::new("least-stable mode", line)
                        .color(egui::Color32::from_rgb(90, 160, 240)),
                );
                let unstable: Vec<[f64; 2]> = points
                    .iter()
                    .filter(|p| p.max_re > 0.0)
                    .map(|p| [p.omega, p.max_re])
                    .collect();
                plot_ui.points(
                    Points::new("unstable", unstable)
                        .color(egui::Color32::from_rgb(240, 90, 70))
                        .radius(4.0)
                        .shape(MarkerShape::Circle),
                );
                if !failed.is_empty() {
                    let missing: Vec<[f64; 2]> = failed.iter().map(|(w, _)| [*w, 0.0]).collect();
                    plot_ui.points(
                        Points::new("not computed", missing)
                            .color(egui::Color32::from_gray(170))
                            .radius(5.0)
                            .shape(MarkerShape::Cross),
                    );
                }
                if let Some(w) = omega_now {
                    super::omega_now_line(plot_ui, w);
                }
            });
        self.picked_speed = super::clicked_speed(&plot);
        plot.response.on_hover_text(
            "Click to set the rotor speed Ω there (the run goes on at the new speed)",
        );
        if let Some(p) = points.last() {
            ui.label(format!(
                "last point: Ω = {:.2} rad/s, max Re = {:.4} 1/s ({}, {})",
                p.omega, p.max_re, p.label, p.method
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(omega: f64, max_re: f64) -> StabilityPoint {
        StabilityPoint {
            omega,
            max_re,
            label: "lag".into(),
            freq_rad_s: 1.0,
            method: "eigen".into(),
        }
    }

    #[test]
    fn a_scan_with_failed_points_gives_no_stable_verdict() {
        let pts = [point(4.0, -0.1), point(6.0, -0.2)];
        let failed = [(5.0, "the eigenvalue iteration did not converge".to_owned())];
        let v = Verdict::of(&pts, &failed, 3, None);
        assert!(matches!(
            v,
            Verdict::Incomplete {
                computed: 2,
                total: 3,
                ..
            }
        ));
        assert!(v.text().starts_with("No verdict"));
        assert!(v.text().contains("5.0"));
        assert!(!v.text().contains("stable at"));
    }

    #[test]
    fn an_empty_or_stopped_scan_gives_no_verdict() {
        assert_eq!(Verdict::of(&[], &[], 37, None), Verdict::Running);
        assert!(matches!(
            Verdict::of(&[], &[], 37, Some("bad")),
            Verdict::Failed(_)
        ));
        assert_eq!(Verdict::of(&[], &[], 0, None), Verdict::Running);
    }

    #[test]
    fn bands_split_at_stable_and_at_failed_points() {
        let pts = [
            point(1.0, 0.1),
            point(2.0, 0.2),
            point(3.0, -0.1),
            point(4.0, 0.3),
            point(6.0, 0.1),
        ];
        let failed = [(5.0, "x".to_owned())];
        let v = Verdict::of(&pts, &failed, 6, None);
        assert_eq!(
            v,
            Verdict::Unstable {
                bands: vec![(1.0, 2.0), (4.0, 4.0), (6.0, 6.0)],
                missing: vec![5.0],
            }
        );
        assert!(v.text().contains("not computed at Ω = 5.0"));
    }

    #[test]
    fn a_complete_stable_scan_says_how_many_speeds() {
        let pts = [point(4.0, -0.1), point(40.0, -0.2)];
        let v = Verdict::of(&pts, &[], 2, None);
        assert_eq!(
            v,
            Verdict::Stable {
                count: 2,
                range: (4.0, 40.0)
            }
        );
        assert_eq!(
            v.text(),
            "stable at all 2 speeds scanned, Ω = 4.0–40.0 rad/s"
        );
    }
}
