//! The panels of [`RotorLabApp`]: top bar, side panel (lesson, parameters, blade table,
//! exports) and the central area (3D view and plot tabs).

use crate::app::{RotorLabApp, SPEEDS};
use crate::helicopter::panel::BLADE_COLUMNS;
use crate::lesson::{Lesson, Tab};
use crate::params::{self, Group, all_params};
use crate::plot_export::ExportTarget;
use crate::render::{SceneCallback, SceneFrame};

/// Smallest height of a control on a phone, points (CSS px).
const TOUCH_TARGET: f32 = 36.0;

/// Height of a plot tab on a phone, where the tab scrolls (CSS px).
const NARROW_TAB_HEIGHT: f32 = 480.0;

const WARN: egui::Color32 = egui::Color32::from_rgb(235, 150, 60);
const BAD: egui::Color32 = egui::Color32::from_rgb(240, 100, 80);
/// The fill of the Play button while a run waits for its first start.
const START_FILL: egui::Color32 = egui::Color32::from_rgb(40, 130, 70);

impl RotorLabApp {
    /// Lays out the whole window.
    /// Below this width (CSS px: a phone) the lesson panel and the views take turns on the
    /// whole screen, switched from the top bar.
    pub(crate) const NARROW_WIDTH: f32 = 700.0;

    /// Lays out the whole window.
    pub(crate) fn panels(&mut self, ui: &mut egui::Ui) {
        let narrow = ui.available_width() < Self::NARROW_WIDTH;
        if narrow {
            // A phone: touch targets of at least 36 points (Apple and Google ask for 44 px and
            // 48 dp; egui's default is 18).
            let spacing = &mut ui.style_mut().spacing;
            spacing.interact_size.y = spacing.interact_size.y.max(TOUCH_TARGET);
            spacing.button_padding = egui::vec2(10.0, 8.0);
            spacing.item_spacing = egui::vec2(10.0, 8.0);
        }
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui, narrow));
        if !self.notices.is_empty() {
            egui::Panel::top("notices").show(ui, |ui| self.notice_banner(ui));
        }
        if narrow && self.side_open {
            egui::CentralPanel::default().show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.side_panel(ui));
            });
            return;
        }
        if !narrow {
            egui::Panel::left("side_panel")
                .resizable(true)
                .default_size(340.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.side_panel(ui));
                });
        }
        egui::CentralPanel::default().show(ui, |ui| self.central(ui));
    }

    fn top_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        // Wrapped: on a small laptop (1024 px) the readouts go onto a second line rather than
        // off the edge.
        let bar = |ui: &mut egui::Ui, add: &mut dyn FnMut(&mut egui::Ui)| {
            ui.horizontal_wrapped(|ui| {
                // A readout moves to the next line whole, never split inside.
                ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
                add(ui)
            });
        };
        bar(ui, &mut |ui| {
            ui.strong("RotorLab");
            ui.separator();
            if narrow {
                let text = if self.side_open { "Views" } else { "Lesson" };
                let r = ui
                    .button(text)
                    .on_hover_text("Switches between the lesson panel and the 3D view and plots");
                if r.clicked() {
                    self.side_open = !self.side_open;
                }
                self.note_widget("side_toggle", r.rect);
            }
            let label = if !self.paused {
                "Pause"
            } else if self.run_complete() {
                "Play again"
            } else {
                "Play"
            };
            // Waiting for its first Play, the button is the page's one call to action.
            let button = if self.waiting_to_start() {
                egui::Button::new(
                    egui::RichText::new(label)
                        .strong()
                        .color(egui::Color32::WHITE),
                )
                .fill(START_FILL)
            } else {
                egui::Button::new(label)
            };
            let r = ui
                .add(button)
                .on_hover_text("Space: play / pause (after the end: run again from t = 0)");
            if r.clicked() {
                self.toggle_play();
            }
            self.note_widget("play_pause", r.rect);
            let r = ui
                .button("Step")
                .on_hover_text(". : advance one time step (pauses)");
            if r.clicked() {
                self.step_once();
            }
            self.note_widget("step", r.rect);
            let r = ui
                .button("Reset")
                .on_hover_text("R: back to t = 0, parameters kept");
            if r.clicked() {
                self.restart();
            }
            self.note_widget("reset", r.rect);
            if !narrow {
                ui.separator();
            }
            let r = egui::ComboBox::from_label("Speed")
                .selected_text(SPEEDS[self.speed].0)
                .show_index(ui, &mut self.speed, SPEEDS.len(), |i| SPEEDS[i].0);
            self.note_widget("speed", r.rect);
            ui.separator();
            let (t, duration, omega) = self.session.runner().map_or((0.0, 0.0, 0.0), |r| {
                (r.time(), r.duration(), r.rotor_speed())
            });
            if narrow {
                // A phone: the time only (the 3D view and the plots show the rest).
                ui.monospace(format!("t = {t:.1} / {duration:.0} s"));
                if let Ok(r) = self.session.runner() {
                    if r.stopped().is_some() {
                        ui.colored_label(BAD, "stopped");
                    } else if r.finished() {
                        ui.label("run complete");
                    }
                }
                self.frame_rate_readout(ui);
                return;
            }
            ui.monospace(format!("t = {t:7.3} s / {duration:.1} s"));
            ui.separator();
            ui.monospace(format!("{:5.1}× real time", self.real_time.factor()));
            ui.separator();
            self.frame_rate_readout(ui);
            ui.separator();
            // The helicopter's rotor speed Ω; the twin rotor's main rotor speed ω_m; the
            // multirotor's rotor 1.
            let scenario = self.session.scenario();
            let symbol = if scenario.helicopter().is_some() {
                "Ω"
            } else if scenario.quadrotor().is_some() {
                "rotor 1 ω"
            } else {
                "main rotor ω"
            };
            ui.monospace(format!(
                "{symbol} = {omega:6.2} rad/s ({:4.0} rpm)",
                omega * 60.0 / std::f64::consts::TAU
            ));
            if let Ok(r) = self.session.runner() {
                if let Some(msg) = r.stopped() {
                    ui.separator();
                    ui.colored_label(BAD, "stopped").on_hover_text(msg);
                } else if r.finished() {
                    ui.separator();
                    ui.label("run complete");
                }
            }
        });
    }

    /// Frames per second, and the lighter drawing mode: offered (highlighted) once the page has
    /// drawn slowly for a few seconds, always available.
    fn frame_rate_readout(&mut self, ui: &mut egui::Ui) {
        let fps = self.frame_rate.fps();
        let slow = self.frame_rate.is_slow();
        let text = format!("{fps:4.0} fps");
        if slow {
            ui.colored_label(WARN, text)
                .on_hover_text("The page draws slowly on this machine: try \"Lighter\"");
        } else {
            ui.monospace(text);
        }
        let mut light = self.light;
        let label = if slow && !light {
            egui::RichText::new("Lighter").color(WARN).strong()
        } else {
            egui::RichText::new("Lighter")
        };
        let r = ui.checkbox(&mut light, label).on_hover_text(
            "Lighter drawing for slow machines: the 3D view at half resolution, plot lines with fewer points",
        );
        self.note_widget("light", r.rect);
        self.light = light;
    }

    fn side_panel(&mut self, ui: &mut egui::Ui) {
        let mut lesson = self.session.lesson;
        let r = egui::ComboBox::from_label("Lesson")
            .selected_text(lesson.title())
            .width(230.0)
            .show_ui(ui, |ui| {
                for l in Lesson::all() {
                    ui.selectable_value(&mut lesson, l, l.title());
                }
            })
            .response;
        self.note_widget("lesson", r.rect);
        if lesson != self.session.lesson {
            self.open_lesson(lesson);
        }
        let mut preset = self.session.preset.clone();
        let r = egui::ComboBox::from_label("Preset")
            .selected_text(preset.clone())
            .width(230.0)
            .show_ui(ui, |ui| {
                // The presets of the lesson's model (a lesson's views are one model's).
                for name in rotorlab::scenario::preset_names()
                    .filter(|n| crate::lesson::preset_kind(n) == Some(lesson.model()))
                {
                    ui.selectable_value(&mut preset, name.to_owned(), name);
                }
            })
            .response;
        self.note_widget("preset", r.rect);
        if preset != self.session.preset {
            self.open_preset(&preset);
        }
        ui.add_space(4.0);
        // Predict and Try first; the explanation waits until the student has tried.
        let lesson = self.session.lesson;
        for (k, head) in ["Predict", "Try"].into_iter().enumerate() {
            ui.label(egui::RichText::new(head).strong());
            ui.label(lesson.step_body(k));
        }
        if self.explain_shown {
            ui.label(egui::RichText::new("Explain").strong());
            ui.label(lesson.step_body(2));
        } else {
            let r = ui
                .button("Explain: show the explanation")
                .on_hover_text("After you have made your prediction and tried it");
            self.note_widget("explain", r.rect);
            if r.clicked() {
                self.explain_shown = true;
            }
        }
        ui.add_space(6.0);
        ui.horizontal(|ui| {
            let r = ui.button("Reset to preset");
            if r.clicked() {
                self.session.reset_to_preset();
                self.views.spectrogram.reset();
                self.scene.reset();
                self.trms_scene.reset();
                self.quad_scene.reset();
                self.entry = None;
            }
            self.note_widget("reset_preset", r.rect);
            if !self.session.overrides().is_empty() {
                ui.label(format!("{} change(s)", self.session.overrides().len()));
            }
        });
        // Compare: pin this run, change something (or pick another preset), run again, and the
        // time history and spectrogram show both.
        ui.horizontal_wrapped(|ui| {
            let pinned = self.pinned_run().map(str::to_owned);
            let r = ui
                .button(if pinned.is_some() {
                    "Pin this run instead"
                } else {
                    "Pin this run"
                })
                .on_hover_text(
                    "Keeps this run to compare with: after a change, the time history draws it \
                     dashed and the spectrogram draws it below, on the same colours",
                );
            self.note_widget("pin", r.rect);
            if r.clicked() {
                self.pin_run();
            }
            if let Some(label) = pinned {
                let r = ui.small_button("Unpin");
                self.note_widget("unpin", r.rect);
                if r.clicked() {
                    self.unpin_run();
                }
                ui.label(
                    egui::RichText::new(format!("comparing with {label}"))
                        .small()
                        .weak(),
                );
            }
        });
        ui.separator();
        if self.session.scenario().quadrotor().is_some() {
            egui::CollapsingHeader::new("Controller and mission")
                .default_open(true)
                .show(ui, |ui| self.quad_controls(ui));
            ui.separator();
        }
        let key_params: Vec<_> = self
            .session
            .lesson
            .key_params()
            .iter()
            .filter_map(|k| all_params().find(|p| p.key == *k))
            .filter(|p| {
                self.session.scenario().get(p.key).is_ok()
                    && params::acts(self.session.scenario(), p.key)
            })
            .collect();
        if !key_params.is_empty() {
            ui.label(egui::RichText::new("This lesson's controls").strong());
            for spec in key_params {
                self.param_row(ui, spec);
            }
            ui.separator();
        }
        if self
            .session
            .scenario()
            .helicopter()
            .is_some_and(|h| h.rotor.aero.enabled)
        {
            // Open where the lesson is about it (flapping in forward flight), a click away elsewhere.
            egui::CollapsingHeader::new("Trim")
                .default_open(self.session.lesson.id() == "forward-flapping")
                .show(ui, |ui| self.trim_section(ui));
            self.inflow_picker(ui);
        }
        if self.session.scenario().helicopter().is_some() {
            egui::CollapsingHeader::new("Blades")
                .default_open(true)
                .show(ui, |ui| self.blade_table(ui));
        }
        for group in Group::ALL {
            let specs: Vec<_> = all_params()
                .filter(|p| {
                    p.group == group
                        && !self.session.lesson.key_params().contains(&p.key)
                        && self.session.scenario().get(p.key).is_ok()
                        && params::acts(self.session.scenario(), p.key)
                })
                .collect();
            if specs.is_empty() {
                continue;
            }
            egui::CollapsingHeader::new(group.title())
                .default_open(false)
                .show(ui, |ui| {
                    for spec in specs {
                        self.param_row(ui, spec);
                    }
                });
        }
        egui::CollapsingHeader::new("Export")
            .default_open(false)
            .show(ui, |ui| self.exports(ui));
        let r = egui::CollapsingHeader::new("For teachers")
            .default_open(false)
            .show(ui, |ui| self.teacher_panel(ui));
        self.note_widget("for-teachers", r.header_response.rect);
    }

    /// The lesson's goals, questions to ask with their expected answers, and its printable
    /// worksheets (the student's, and the teacher's with the answers).
    fn teacher_panel(&mut self, ui: &mut egui::Ui) {
        use crate::worksheet::{self, Copy};
        let lesson = self.session.lesson;
        let notes = &lesson.spec().teacher;
        ui.label(egui::RichText::new("Goals").strong());
        ui.label(notes.goals);
        ui.label(egui::RichText::new("Questions to ask").strong());
        for (i, (q, a)) in notes.questions.iter().enumerate() {
            ui.label(format!("{}. {q}", i + 1));
            ui.label(
                egui::RichText::new(format!("Answer: {a}"))
                    .italics()
                    .color(egui::Color32::from_gray(185)),
            );
        }
        ui.add_space(4.0);
        ui.horizontal_wrapped(|ui| {
            for (copy, text, name) in [
                (Copy::Student, "Worksheet", "worksheet"),
                (Copy::Teacher, "Worksheet with answers", "worksheet-answers"),
            ] {
                let r = ui
                    .button(text)
                    .on_hover_text("Saves a one-page HTML worksheet: open it and print it");
                self.note_widget(name, r.rect);
                if r.clicked() {
                    let link = format!("#lesson={}", lesson.id());
                    let page = worksheet::html(lesson, copy, &link);
                    let result = self.save(&worksheet::file_name(lesson, copy), page.as_bytes());
                    self.show_saved(result);
                }
            }
        });
    }

    /// The main rotor's inflow model: none, uniform momentum, or Pitt–Peters' three states.
    /// Another model has its own states, so the run starts again from t = 0.
    fn inflow_picker(&mut self, ui: &mut egui::Ui) {
        use crate::helicopter::panel::INFLOW_MODELS;
        let Some(h) = self.session.scenario().helicopter() else {
            return;
        };
        let mode = h.rotor.aero.inflow;
        let (pick, r) = mode_picker(
            ui,
            "Inflow",
            &INFLOW_MODELS,
            mode,
            "How the rotor's downwash is found. Uniform: one induced velocity over the disc \
             (momentum theory). Pitt–Peters: that mean and its fore–aft and lateral gradients, \
             which in forward flight tilt the disc sideways. Another model starts the run again \
             from t = 0: each has its own states.",
        );
        self.note_widget("inflow", r.rect);
        if let Some(value) = pick {
            self.set_param("rotor.aero.inflow", value);
        }
    }

    /// "Trim now": the target thrust (the rotor's mean thrust over the last half second until
    /// the student sets one), the button, the progress and the outcome.
    fn trim_section(&mut self, ui: &mut egui::Ui) {
        let thrust_now = self.session.runner().ok().and_then(|r| {
            let (it, ix) = (r.channel_index("rotor_thrust")?, r.channel_index("time")?);
            let h = r.history();
            let t_end = h.last()?.get(ix).copied()?;
            let (mut sum, mut n) = (0.0, 0usize);
            for row in (0..h.len()).rev().filter_map(|i| h.row(i)) {
                if row[ix] < t_end - 0.5 {
                    break;
                }
                sum += row[it];
                n += 1;
            }
            Some(sum / n.max(1) as f64).filter(|t| t.is_finite() && *t > 0.0)
        });
        let (pressed, rect) = self.trim.ui(ui, thrust_now, BAD);
        if let Some(r) = rect {
            self.note_widget("trim_now", r);
        }
        if pressed {
            let revision = self.session.revision();
            self.trim
                .start(self.session.scenario(), revision, thrust_now);
        }
    }

    /// The notices (a bad link, a refused value, a saved file) in a banner under the top bar,
    /// where they are seen: every one kept until it is dismissed.
    fn notice_banner(&mut self, ui: &mut egui::Ui) {
        let mut dismiss = None;
        let mut dismiss_all = false;
        for (i, n) in self.notices.iter().enumerate() {
            ui.horizontal(|ui| {
                if ui
                    .small_button("×")
                    .on_hover_text("Dismiss this notice")
                    .clicked()
                {
                    dismiss = Some(i);
                }
                ui.add(egui::Label::new(egui::RichText::new(n).color(WARN)).wrap());
            });
        }
        if self.notices.len() > 1 && ui.small_button("dismiss all").clicked() {
            dismiss_all = true;
        }
        if dismiss_all {
            self.notices.clear();
        } else if let Some(i) = dismiss {
            self.notices.remove(i);
        }
    }

    fn param_row(&mut self, ui: &mut egui::Ui, spec: &'static params::ParamSpec) {
        let Ok(value) = self.session.scenario().get(spec.key) else {
            return;
        };
        let label = ui.label(format!("{} ({})", spec.label(), spec.unit()));
        ui.horizontal(|ui| {
            let mut v = value;
            let slider = egui::Slider::new(&mut v, spec.min..=spec.max)
                .logarithmic(spec.log)
                .show_value(false);
            let r = ui.add(slider).labelled_by(label.id).on_hover_text(spec.key);
            self.note_widget(spec.key, r.rect);
            if r.changed() && v != value {
                self.set_param(spec.key, &format!("{v}"));
            }
            let id = ui.scope_id().with(("entry", spec.key));
            let mut text = ui
                .data_mut(|d| d.get_temp::<String>(id))
                .unwrap_or_else(|| format_value(value));
            let te = ui
                .add(egui::TextEdit::singleline(&mut text).desired_width(90.0))
                .labelled_by(label.id)
                .on_hover_text("Type a value and press Enter");
            self.note_widget(&format!("entry:{}", spec.key), te.rect);
            if te.has_focus() {
                ui.data_mut(|d| d.insert_temp(id, text.clone()));
            } else {
                ui.data_mut(|d| d.remove::<String>(id));
            }
            if te.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                ui.data_mut(|d| d.remove::<String>(id));
                match params::parse_entry(&text, spec.label(), spec.unit(), spec.min, spec.max) {
                    Ok(v) => self.set_param(spec.key, &format!("{v}")),
                    Err(e) => {
                        self.last_error = Some(e.clone());
                        self.entry = Some((spec.key.to_owned(), e));
                    }
                }
            }
            ui.label(spec.unit());
        });
        if let Some((key, reason)) = &self.entry
            && key == spec.key
        {
            ui.colored_label(BAD, reason);
        }
    }

    /// The multirotor's controller picker, its keyboard hint in manual flight, and the mission's
    /// waypoints: typed, or added by clicking the ground in the 3D view.
    fn quad_controls(&mut self, ui: &mut egui::Ui) {
        use crate::quadrotor::flight::{CONTROLLERS, parse_waypoints, waypoints_text};
        use rotorlab::models::quadrotor::ControlMode;
        let Some(q) = self.session.scenario().quadrotor() else {
            return;
        };
        let mode = q.control.mode;
        let points = q.mission.waypoints.clone();
        let (pick, _) = mode_picker(
            ui,
            "Controller",
            &CONTROLLERS,
            mode,
            "Another controller starts the run again from t = 0: each has its own states.",
        );
        if let Some(value) = pick {
            // Each controller has its own states, so the run starts again from t = 0.
            self.set_param("control.mode", value);
        }
        if mode == ControlMode::Manual {
            ui.label("Keyboard (click the 3D view first): arrows roll and pitch, W/S throttle, A/D yaw. The sliders set the sticks' rest.");
            if !points.is_empty() {
                ui.label("Manual flight ignores the mission.");
            }
        }
        let caption = ui.label("Waypoints x, y, z (m), ';' between points:");
        let shown = waypoints_text(&points);
        let mut text = self.waypoint_text.take().unwrap_or_else(|| shown.clone());
        let edit = ui
            .add(
                egui::TextEdit::singleline(&mut text)
                    .hint_text("none: the controller holds its target")
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(caption.id);
        self.note_widget("waypoints", edit.rect);
        let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        let mut apply = enter;
        ui.horizontal(|ui| {
            apply |= ui.button("Apply").clicked();
            if ui.button("Clear").clicked() {
                text.clear();
                apply = true;
            }
            let r = ui.checkbox(&mut self.waypoint_clicks, "click the ground to add");
            self.note_widget("waypoint_clicks", r.rect);
        });
        if apply {
            match parse_waypoints(&text) {
                Ok(value) => {
                    self.set_param("mission.waypoints", &value);
                    self.waypoint_text = None;
                }
                Err(e) => {
                    self.report(vec![e]);
                    self.waypoint_text = Some(text);
                }
            }
        } else if edit.has_focus() || text != shown {
            self.waypoint_text = Some(text);
        }
    }

    /// Adds a waypoint where a click in the 3D view meets the ground, at the height of the last
    /// waypoint (or of the target).
    fn waypoint_click(&mut self, rect: egui::Rect, at: egui::Pos2) {
        use crate::quadrotor::flight::{ground_point, parse_waypoints, waypoints_text};
        let Some(q) = self.session.scenario().quadrotor() else {
            return;
        };
        let size = glam::Vec2::new(rect.width(), rect.height());
        let local = glam::Vec2::new(at.x - rect.left(), at.y - rect.top());
        let Some(g) = ground_point(&self.camera, size, local) else {
            return;
        };
        let mut points = q.mission.waypoints.clone();
        let height = points.last().map_or(q.control.target.z, |w| w[2]);
        points.push([
            (g.x as f64 * 100.0).round() / 100.0,
            (g.y as f64 * 100.0).round() / 100.0,
            height,
        ]);
        match parse_waypoints(&waypoints_text(&points)) {
            Ok(value) => self.set_param("mission.waypoints", &value),
            Err(e) => self.report(vec![e]),
        }
    }

    fn blade_table(&mut self, ui: &mut egui::Ui) {
        let n = self
            .session
            .scenario()
            .helicopter()
            .map_or(0, |h| h.rotor.blade_count);
        let mut change: Option<(String, f64)> = None;
        egui::Grid::new("blade_table").striped(true).show(ui, |ui| {
            ui.strong("blade");
            for c in BLADE_COLUMNS {
                ui.strong(c.label).on_hover_text(c.unit);
            }
            ui.end_row();
            for i in 1..=n {
                ui.colored_label(
                    blade_color32(i - 1),
                    egui::RichText::new(format!("{i}")).strong(),
                );
                for c in BLADE_COLUMNS {
                    let key = format!("rotor.blades.{i}.{}", c.field);
                    match self.session.scenario().get(&key) {
                        Ok(value) => {
                            let mut v = value;
                            let name = format!("blade {i} {} ({})", c.label, c.unit);
                            let r = ui
                                .add(
                                    egui::DragValue::new(&mut v)
                                        .range(c.min..=c.max)
                                        .speed(c.speed)
                                        .max_decimals(4),
                                )
                                .on_hover_text(&name);
                            r.widget_info(|| {
                                egui::WidgetInfo::labeled(egui::Role::SpinButton, true, &name)
                            });
                            self.note_widget(&key, r.rect);
                            if r.changed() && v != value {
                                change = Some((key, v));
                            }
                        }
                        Err(_) => {
                            ui.label("–");
                        }
                    }
                }
                ui.end_row();
            }
        });
        if let Some((key, v)) = change {
            self.set_param(&key, &format!("{v}"));
        }
        if let Some((key, reason)) = &self.entry
            && key.starts_with("rotor.blades.")
        {
            ui.colored_label(BAD, reason);
        }
        ui.label("Changes act at once; flap₀ acts from the next reset.");
    }

    fn exports(&mut self, ui: &mut egui::Ui) {
        let mut result: Option<Result<String, String>> = None;
        if ui.button("Run as CSV").clicked()
            && let Ok(r) = self.session.runner()
        {
            result = Some(self.save("rotorlab-run.csv", r.history_csv().as_bytes()));
        }
        ui.horizontal(|ui| {
            let m = ui.button("Linear model (.m)").clicked();
            let j = ui.button("Linear model (.json)").clicked();
            if m || j {
                let lm = rotorlab::analysis::linearize_scenario(
                    self.session.scenario(),
                    rotorlab::analysis::OperatingPoint::Equilibrium,
                );
                result = Some(match lm {
                    Ok(lm) if m => self.save("rotorlab_linear_model.m", lm.to_matlab().as_bytes()),
                    Ok(lm) => serde_json::to_string_pretty(&lm)
                        .map_err(|e| e.to_string())
                        .and_then(|s| self.save("rotorlab-linear-model.json", s.as_bytes())),
                    Err(e) => Err(format!("linearization failed: {e}")),
                });
            }
        });
        ui.label("The link in the address bar reproduces this scenario.");
        if let Some(result) = result {
            self.show_saved(result);
        }
    }

    fn central(&mut self, ui: &mut egui::Ui) {
        // A phone gives the plot more of its height, and wraps the tab row.
        let narrow = ui.available_width() < Self::NARROW_WIDTH;
        // A short window (a small laptop) gives the plot more of its height too.
        let short = ui.available_height() < 560.0;
        let share = if narrow || short { 0.34 } else { 0.48 };
        let height = (ui.available_height() * share).max(160.0);
        let width = ui.available_width();
        ui.allocate_ui(egui::vec2(width, height), |ui| self.view_3d(ui));
        let bladed = self.session.scenario().helicopter().is_some();
        let shown = self.shown_tabs();
        let others = Tab::offered(bladed).count() > self.session.lesson.tabs().len();
        let mut tabs_and_save = |ui: &mut egui::Ui| -> bool {
            // The lesson's own views; the others one click away ("one idea per screen").
            for &tab in &shown {
                let r = ui.selectable_label(self.tab == tab, tab.title());
                if r.clicked() {
                    self.tab = tab;
                }
                self.note_widget(&format!("tab:{}", tab.title()), r.rect);
            }
            if others {
                let text = if self.all_tabs {
                    "Fewer views"
                } else {
                    "More views…"
                };
                let r = ui
                    .small_button(text)
                    .on_hover_text("The views beyond this lesson's own");
                if r.clicked() {
                    self.all_tabs = !self.all_tabs;
                }
                self.note_widget("more-views", r.rect);
            }
            let mut save = |ui: &mut egui::Ui| {
                let busy = self.plot_export.busy();
                let r = ui
                    .add_enabled(!busy, egui::Button::new("Save plot as PNG"))
                    .on_hover_text(
                        "Saves the plot below as a PNG image (with this scenario's link inside)",
                    );
                self.note_widget("save-png", r.rect);
                r.clicked()
            };
            if narrow {
                save(ui)
            } else {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), save)
                    .inner
            }
        };
        let save_png = if narrow {
            ui.horizontal_wrapped(|ui| tabs_and_save(ui)).inner
        } else {
            ui.horizontal(|ui| tabs_and_save(ui)).inner
        };
        ui.separator();
        let rect = ui.available_rect_before_wrap();
        self.note_widget("plot", rect);
        if save_png {
            let name = format!(
                "rotorlab-{}-{}.png",
                self.session.lesson.id(),
                self.tab.slug()
            );
            let source = format!("#{}", self.url_state().to_fragment());
            self.plot_export
                .request(ui.ctx(), ExportTarget::Plot, name, rect, source);
        }
        if let Err(msg) = self.session.runner() {
            ui.colored_label(BAD, format!("This scenario cannot run: {msg}"));
            return;
        }
        let ctx = crate::views::ViewContext {
            scenario: self.session.scenario(),
            revision: self.session.revision(),
            speed_sweep_revision: self.session.speed_sweep_revision(),
            runner: self.session.runner().ok(),
            clock_ms: self.clock_ms.as_ref(),
            budget_ms: crate::app::ANALYSIS_BUDGET_MS,
        };
        let view = self.views.get_mut(self.tab);
        if narrow {
            // A phone: the tab's controls wrap onto several lines, so the tab scrolls and keeps
            // a plot of a usable height below them.
            egui::ScrollArea::vertical()
                .id_salt("tab_scroll")
                .show(ui, |ui| {
                    ui.set_min_height(NARROW_TAB_HEIGHT);
                    let size = egui::vec2(ui.available_width(), NARROW_TAB_HEIGHT);
                    ui.allocate_ui(size, |ui| view.ui(ui, &ctx));
                });
        } else {
            view.ui(ui, &ctx);
        }
        // A click on the fan or stability plot sets the rotor speed there.
        let picked = self.views.stability.picked_speed.take();
        let picked = picked.or(self.views.campbell.picked_speed.take());
        if let Some(omega) = picked
            && self.session.scenario().helicopter().is_some()
        {
            self.set_param("rotor.speed.omega_set", &format!("{omega}"));
        }
    }

    fn view_3d(&mut self, ui: &mut egui::Ui) {
        let (rect, response) =
            ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
        self.note_widget("view3d", rect);
        if response.dragged_by(egui::PointerButton::Primary) {
            let d = response.drag_delta();
            self.camera.drag(d.x, d.y);
        }
        if self.waypoint_clicks
            && response.clicked()
            && let Some(at) = response.interact_pointer_pos()
        {
            self.waypoint_click(rect, at);
        }
        if response.dragged_by(egui::PointerButton::Secondary) {
            let d = response.drag_delta();
            self.camera.pan(d.x, d.y);
        }
        if response.hovered() || response.dragged() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.camera.zoom(scroll);
            }
            // Two fingers pinching on a touch screen (or Ctrl + wheel) zoom too.
            let pinch = ui.input(|i| i.zoom_delta());
            if pinch != 1.0 {
                self.camera.zoom_by(pinch);
            }
        }
        let painter = ui.painter_at(rect);
        if self.has_3d {
            let mut instances = Vec::new();
            let exaggeration = self.exaggeration;
            let t = self.mode_phase;
            let mut caption = None;
            if let Some((_, Ok(shape))) = self
                .mode_shape
                .as_mut()
                .filter(|_| self.tab == Tab::RootLocus)
            {
                caption = Some(shape.caption.clone());
                let poses = shape.poses(t);
                self.mode_scene.instances(poses, &[], 1.0, &mut instances);
            } else if let Some(r) = self.session.runner_mut() {
                let tip_path = r.tip_path();
                let sim = r.simulation_mut();
                if let Some(trms) = sim.twin_rotor() {
                    self.trms_scene
                        .instances(trms, sim.time(), sim.state(), &mut instances);
                } else if let Some(quad) = sim.quadrotor() {
                    if crate::quadrotor::scene::follows(quad) {
                        let x = sim.state();
                        let at = glam::Vec3::new(x[0] as f32, x[1] as f32, x[2] as f32);
                        self.camera.target = at;
                    }
                    self.quad_scene
                        .instances(quad, sim.time(), sim.state(), &mut instances);
                } else {
                    let poses = sim.body_poses();
                    self.scene
                        .instances(poses, &tip_path, exaggeration, &mut instances);
                }
            }
            // The lighter mode renders fewer pixels and lets the copy into the page scale them.
            let scale = if self.light {
                crate::app::LIGHT_3D_SCALE
            } else {
                1.0
            };
            let ppp = ui.ctx().pixels_per_point() * scale;
            let size_px = [
                (rect.width() * ppp).round().max(1.0) as u32,
                (rect.height() * ppp).round().max(1.0) as u32,
            ];
            painter.add(egui_wgpu::Callback::new_paint_callback(
                rect,
                SceneCallback {
                    frame: SceneFrame {
                        camera: self.camera,
                        instances,
                        background: [0.11, 0.12, 0.14],
                    },
                    size_px,
                },
            ));
            if let Some(caption) = caption {
                painter.text(
                    rect.center_top() + egui::vec2(0.0, 40.0),
                    egui::Align2::CENTER_TOP,
                    caption,
                    egui::FontId::proportional(14.0),
                    egui::Color32::from_rgb(240, 220, 120),
                );
            }
        } else {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "3D view needs WebGPU or WebGL2",
                egui::FontId::proportional(16.0),
                ui.visuals().text_color(),
            );
        }
        if self.plot_export.capturing(ExportTarget::View) {
            // The frame being saved: the picture with its exaggeration, without the controls.
            painter.text(
                rect.left_top() + egui::vec2(8.0, 8.0),
                egui::Align2::LEFT_TOP,
                format!("motion ×{:.0}", self.exaggeration),
                egui::FontId::proportional(14.0),
                egui::Color32::from_gray(200),
            );
            return;
        }
        // Overlay: motion exaggeration (the helicopter's support shakes by millimetres; the twin
        // rotor's beam moves by itself), saving the view, and a hint.
        let overlay =
            egui::Rect::from_min_size(rect.min + egui::vec2(8.0, 8.0), egui::vec2(300.0, 24.0));
        let mut child = ui.new_child(egui::UiBuilder::new().max_rect(overlay));
        let shakes = self.session.scenario().helicopter().is_some();
        child.horizontal(|ui| {
            if !shakes {
                return;
            }
            let label = ui.label("motion ×");
            let r = ui
                .add(
                    egui::Slider::new(&mut self.exaggeration, 1.0..=500.0)
                        .logarithmic(true)
                        .max_decimals(0),
                )
                .labelled_by(label.id)
                .on_hover_text("Exaggerates the fuselage (or stand) motion in the 3D view");
            self.note_widget("exaggeration", r.rect);
        });
        // A narrow view: a phone's.
        let small = rect.width() < 480.0;
        // Top right; on a phone bottom right, clear of the motion slider.
        let corner = if small {
            rect.right_bottom() + egui::vec2(-158.0, -30.0)
        } else {
            rect.right_top() + egui::vec2(-158.0, 8.0)
        };
        let button = egui::Rect::from_min_size(corner, egui::vec2(150.0, 22.0));
        let r = ui
            .put(button, egui::Button::new("Save view as PNG").small())
            .on_hover_text("Saves the 3D view as a PNG image (with this scenario's link inside)");
        self.note_widget("save-view-png", r.rect);
        if r.clicked() && !self.plot_export.busy() {
            let name = format!("rotorlab-{}-3d.png", self.session.lesson.id());
            let source = format!("#{}", self.url_state().to_fragment());
            self.plot_export
                .request_next_frame(ExportTarget::View, name, rect, source);
        }
        let hint = if small {
            "drag: rotate · pinch: zoom"
        } else {
            "drag: rotate · right-drag: pan · wheel: zoom"
        };
        painter.text(
            rect.left_bottom() + egui::vec2(8.0, -8.0),
            egui::Align2::LEFT_BOTTOM,
            hint,
            egui::FontId::proportional(12.0),
            egui::Color32::from_gray(160),
        );
        // A run that stopped (a blow-up, or a hinge past its physical range) says why over the
        // view it froze, not only in the top bar.
        let stopped = self
            .session
            .runner()
            .ok()
            .and_then(|r| r.stopped().map(str::to_owned));
        // A lesson opens paused: one clear start where the student looks.
        if self.waiting_to_start() {
            let r = ui.put(
                egui::Rect::from_center_size(rect.center(), egui::vec2(200.0, 44.0)),
                egui::Button::new(
                    egui::RichText::new("Start the run")
                        .size(18.0)
                        .strong()
                        .color(egui::Color32::WHITE),
                )
                .fill(START_FILL),
            );
            let r = r.on_hover_text("Or press Play in the top bar, or Space");
            self.note_widget("start", r.rect);
            if r.clicked() {
                self.toggle_play();
            }
        }
        // The end of a run is visible where the student looks, with what to do next.
        if stopped.is_none() && self.run_complete() {
            let text = format!(
                "Run complete: t = {:.1} s. Press Play again (or Space) to run it from t = 0.",
                self.sim_time()
            );
            let r = ui.put(
                egui::Rect::from_center_size(
                    rect.center_top() + egui::vec2(0.0, 52.0),
                    egui::vec2((rect.width() - 32.0).clamp(120.0, 520.0), 28.0),
                ),
                egui::Label::new(
                    egui::RichText::new(text)
                        .color(egui::Color32::from_rgb(230, 235, 240))
                        .background_color(egui::Color32::from_rgba_unmultiplied(30, 60, 90, 230))
                        .size(14.0),
                ),
            );
            self.note_widget("run-complete", r.rect);
        }
        if let Some(msg) = stopped {
            let width = (rect.width() - 32.0).clamp(120.0, 640.0);
            let area = egui::Rect::from_min_size(
                rect.center_top() + egui::vec2(-0.5 * width, 40.0),
                egui::vec2(width, (rect.height() - 80.0).max(40.0)),
            );
            let mut child = ui.new_child(egui::UiBuilder::new().max_rect(area));
            let r = egui::Frame::popup(child.style())
                .fill(egui::Color32::from_rgba_unmultiplied(60, 20, 16, 235))
                .show(&mut child, |ui| {
                    ui.set_max_width(width - 16.0);
                    ui.label(
                        egui::RichText::new(msg)
                            .color(egui::Color32::from_rgb(255, 225, 210))
                            .size(14.0),
                    );
                });
            self.note_widget("stopped-message", r.response.rect);
        }
    }
}

fn format_value(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e5 || v.abs() < 1e-3) {
        format!("{v:.4e}")
    } else {
        format!("{}", (v * 1e6).round() / 1e6)
    }
}

fn blade_color32(k: usize) -> egui::Color32 {
    let c =
        crate::helicopter::scene::BLADE_COLORS[k % crate::helicopter::scene::BLADE_COLORS.len()];
    egui::Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}

/// A combo box labelled `label` over `modes` (mode, scenario value, label a student reads) with
/// `current` selected: the value of the mode picked this frame, if another, and the response.
fn mode_picker<M: PartialEq + Copy>(
    ui: &mut egui::Ui,
    label: &str,
    modes: &[(M, &'static str, &'static str)],
    current: M,
    hover: &str,
) -> (Option<&'static str>, egui::Response) {
    let mut pick = None;
    let name = modes.iter().find(|m| m.0 == current).map_or("", |m| m.2);
    let response = ui
        .horizontal(|ui| {
            egui::ComboBox::from_label(label)
                .selected_text(name)
                .show_ui(ui, |ui| {
                    for &(m, value, text) in modes {
                        if ui.selectable_label(m == current, text).clicked() && m != current {
                            pick = Some(value);
                        }
                    }
                })
                .response
                .on_hover_text(hover)
        })
        .inner;
    (pick, response)
}
