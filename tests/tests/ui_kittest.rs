//! Drives the app's side panel and top bar natively with egui_kittest (no window, no GPU):
//! pause stops simulated time, play resumes it, step advances one time step, reset returns to
//! t = 0, keyboard shortcuts work, the lesson and preset pickers switch, an out-of-range typed
//! value is refused with a reason that names the parameter and its range, a blade-table change
//! acts, a link reproduces the scenario, a bad link falls back with a notice, a multirotor flies
//! forward on the up arrow in manual flight, and typed waypoints become its mission.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use rotorlab_web::lesson::Lesson;
use rotorlab_web::{AppOptions, RotorLabApp};

fn harness(fragment: &str) -> Harness<'static, RotorLabApp> {
    let fragment = fragment.to_owned();
    Harness::builder()
        .with_size(egui::vec2(1280.0, 860.0))
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |cc| {
            RotorLabApp::new(
                cc,
                AppOptions {
                    url_fragment: fragment,
                    url_sink: None,
                    clock_ms: Box::new(|| 0.0),
                    save_file: None,
                },
            )
        })
}

/// The app on the link `fragment`, started: a lesson opens paused at t = 0, and this presses
/// its Play.
fn playing(fragment: &str) -> Harness<'static, RotorLabApp> {
    let mut h = harness(fragment);
    h.run_steps(1);
    assert!(h.state().waiting_to_start(), "opens paused at t = 0");
    h.get_by_label("Play").click();
    h.run_steps(1);
    assert!(!h.state().paused());
    h
}

/// A lesson opens paused at t = 0 with one start (the top bar's Play, or the button over the 3D
/// view): it waits however long the student reads, starts on the click, and the next lesson
/// opens paused again.
#[test]
fn a_lesson_opens_paused_and_starts_on_one_click() {
    let mut h = harness("");
    h.run_steps(30);
    assert!(h.state().paused() && h.state().sim_time() == 0.0);
    assert!(h.state().waiting_to_start());
    h.get_by_label("Start the run").click();
    h.run_steps(10);
    assert!(!h.state().paused() && h.state().sim_time() > 0.0);
    assert!(
        h.query_by_label("Start the run").is_none(),
        "the start button goes once the run has started"
    );
    h.get_by_label("Lesson").click();
    h.run_steps(2);
    h.get_by_label(Lesson::from_id("modes").unwrap().title())
        .click();
    h.run_steps(5);
    assert!(h.state().waiting_to_start(), "the next lesson opens paused");
}

#[test]
fn pause_play_step_and_reset_drive_simulated_time() {
    let mut h = playing("");
    h.run_steps(10);
    let t_running = h.state().sim_time();
    assert!(t_running > 0.0, "time runs from the start");

    h.get_by_label("Pause").click();
    h.run_steps(2);
    assert!(h.state().paused());
    let t_paused = h.state().sim_time();
    h.run_steps(10);
    assert_eq!(h.state().sim_time(), t_paused, "paused time stands still");

    h.get_by_label("Step").click();
    h.run_steps(1);
    let dt = rotorlab::scenario::Scenario::preset(Lesson::default().preset())
        .unwrap()
        .run
        .dt;
    assert!(
        (h.state().sim_time() - (t_paused + dt)).abs() < 1e-9,
        "one step of {dt} s"
    );

    h.get_by_label("Play").click();
    h.run_steps(10);
    assert!(!h.state().paused());
    assert!(h.state().sim_time() > t_paused);

    h.get_by_label("Reset").click();
    h.run_steps(1);
    assert!(h.state().sim_time() < 0.05, "reset returns to t = 0");
}

/// Presses Tab until the widget labelled `label` has the keyboard focus.
fn tab_to(h: &mut Harness<'static, RotorLabApp>, label: &str) {
    for _ in 0..60 {
        if h.get_by_label(label).accesskit_node().is_focused() {
            return;
        }
        h.key_press(egui::Key::Tab);
        h.run_steps(1);
    }
    panic!("Tab never reached \"{label}\"");
}

#[test]
fn the_top_bar_works_from_the_keyboard_alone() {
    let mut h = playing("");
    h.run_steps(3);
    tab_to(&mut h, "Pause");
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert!(
        h.state().paused(),
        "Enter on the focused Pause button pauses"
    );
    // Space presses the focused button once (it does not also toggle pause through the
    // shortcut, which would undo it).
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(
        !h.state().paused(),
        "Space on the focused Play button plays"
    );
    tab_to(&mut h, "Step");
    let t = h.state().sim_time();
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert!(
        h.state().paused() && h.state().sim_time() > t,
        "Enter on Step steps"
    );
    // The `r` and `.` shortcuts still work while a button has the focus.
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(
        h.state().sim_time(),
        0.0,
        "r resets while Step has the focus"
    );
    h.key_press(egui::Key::Period);
    h.run_steps(1);
    assert!(
        h.state().sim_time() > 0.0,
        ". steps while Step has the focus"
    );
    tab_to(&mut h, "Reset");
    h.key_press(egui::Key::Enter);
    h.run_steps(1);
    assert_eq!(h.state().sim_time(), 0.0, "Enter on Reset resets");
}

#[test]
fn keyboard_space_toggles_pause_and_r_resets() {
    let mut h = playing("");
    h.run_steps(5);
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(h.state().paused());
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(h.state().sim_time(), 0.0);
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(!h.state().paused());
}

#[test]
fn lesson_picker_opens_the_lesson_and_its_preset() {
    let mut h = harness("");
    h.run_steps(2);
    assert_eq!(h.state().lesson(), Lesson::default());
    h.get_by_label("Lesson").click();
    h.run_steps(2);
    h.get_by_label(Lesson::from_id("ground-resonance").unwrap().title())
        .click();
    h.run_steps(2);
    assert_eq!(
        h.state().lesson(),
        Lesson::from_id("ground-resonance").unwrap()
    );
    assert_eq!(h.state().preset(), "hammond-gr");
}

#[test]
fn preset_picker_switches_preset() {
    let mut h = harness("");
    h.run_steps(2);
    assert_eq!(h.state().preset(), "seed-spinup");
    h.get_by_label("Preset").click();
    h.run_steps(2);
    h.get_by_label("balanced").click();
    h.run_steps(2);
    assert_eq!(h.state().preset(), "balanced");
}

#[test]
fn out_of_range_typed_entry_is_refused_with_a_reason() {
    let mut h = harness("");
    h.run_steps(2);
    let before = h.state().omega();
    // The rotor-speed entry shows the preset's 44.4 rad/s.
    let (role, label) = (egui::accesskit::Role::TextInput, "Rotor speed Ω (rad/s)");
    h.get_by_role_and_label(role, label).focus();
    h.run_steps(1);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_role_and_label(role, label).type_text("999");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert_eq!(h.state().omega(), before, "refused value not applied");
    let err = h.state().last_error().unwrap_or_default().to_owned();
    assert!(
        err.contains("Rotor speed") && err.contains("[0, 60]"),
        "{err}"
    );
    h.get_by_label_contains("outside the allowed range");
}

#[test]
fn shortcut_keys_typed_into_an_entry_stay_in_the_entry() {
    let mut h = playing("");
    h.run_steps(20);
    let (role, label) = (egui::accesskit::Role::TextInput, "Rotor speed Ω (rad/s)");
    h.get_by_role_and_label(role, label).focus();
    h.run_steps(1);
    let t = h.state().sim_time();
    for key in [egui::Key::Space, egui::Key::Period, egui::Key::R] {
        h.key_press(key);
        h.run_steps(1);
    }
    assert!(
        !h.state().paused(),
        "space or '.' in an entry does not pause"
    );
    assert!(h.state().sim_time() > t, "'r' in an entry does not reset");
}

#[test]
fn a_link_reproduces_the_scenario() {
    let mut h = harness(
        "#lesson=spinup&preset=seed-spinup&rotor.blades.1.mass=33.5&rotor.speed.omega_set=30",
    );
    h.run_steps(2);
    assert_eq!(h.state().param("rotor.blades.1.mass"), Some(33.5));
    assert_eq!(h.state().omega(), 30.0);
    assert!(h.state().notices().is_empty(), "{:?}", h.state().notices());
}

#[test]
fn bad_link_falls_back_to_the_default_with_a_notice() {
    let mut h = harness("#preset=no-such-preset&omega=fast");
    h.run_steps(2);
    assert_eq!(h.state().preset(), Lesson::default().preset());
    assert_eq!(h.state().notices().len(), 2, "{:?}", h.state().notices());
    h.get_by_label_contains("no-such-preset");
    let mut h = harness("#rotor.blades.1.mass=-3");
    h.run_steps(2);
    assert!(
        h.state().notices()[0].contains("rotor.blades.1.mass"),
        "{:?}",
        h.state().notices()
    );
}

/// Ground resonance with the lag dampers off: the blades would swing through full turns. The run
/// stops when a lag angle passes ±90°, pauses, and says why in words over the 3D view (right of
/// the side panel), as well as in the page's notice.
#[test]
fn a_run_past_the_physical_range_stops_with_the_reason_over_the_view() {
    let mut h = playing(
        "lesson=ground-resonance&preset=hammond-gr&speed=10&rotor.lag.damping=0&rotor.speed.omega_set=27",
    );
    // About 7 s of simulated time at 10× and 1/60 s a frame: 42 frames; allow ten times that.
    for _ in 0..420 {
        h.run_steps(1);
        if h.state().last_error().is_some() {
            break;
        }
    }
    let err = h.state().last_error().expect("the run stops").to_owned();
    assert!(
        err.contains("lag angle reached") && err.contains("ground resonance"),
        "{err}"
    );
    assert!(h.state().paused(), "a stopped run pauses");
    let t = h.state().sim_time();
    assert!(t > 1.0 && t < 60.0, "stopped at {t} s");
    h.run_steps(2);
    let over_view = h
        .query_all_by_label_contains("ground resonance")
        .filter_map(|n| n.accesskit_node().bounding_box())
        .any(|b| b.x0 > 340.0 && b.y1 < 430.0);
    assert!(over_view, "the message is drawn over the 3D view");
}

/// The end of a run is visible, and Play after the end runs it again from t = 0 (before, Play
/// did nothing once the run was complete).
#[test]
fn play_after_the_end_runs_again() {
    let mut h = playing("lesson=spinup&speed=10&run.duration=0.5");
    for _ in 0..200 {
        h.run_steps(1);
        if h.state().run_complete() {
            break;
        }
    }
    assert!(h.state().run_complete(), "the run ends");
    h.run_steps(2);
    assert!(h.state().paused(), "the end pauses");
    assert!(
        h.query_by_label_contains("Run complete").is_some(),
        "the end is shown"
    );
    h.get_by_label("Play again").click();
    h.run_steps(1);
    assert!(!h.state().paused(), "playing again");
    assert!(!h.state().run_complete());
    assert!(
        h.state().sim_time() < 0.5,
        "from t = 0: {}",
        h.state().sim_time()
    );
    h.run_steps(3);
    assert!(h.state().sim_time() > 0.0);
}

/// A bad link's notices show in a banner at the top, in plain words and readable numbers, each
/// kept until dismissed.
#[test]
fn notices_show_in_a_banner_until_dismissed() {
    let mut h = harness("#preset=no-such-preset&rotor.blade.mass=1e300&rotor.lag.damping=NaN");
    h.run_steps(2);
    let notices = h.state().notices().to_vec();
    assert_eq!(notices.len(), 3, "{notices:?}");
    assert!(notices.iter().any(|n| n.contains("1e300")), "{notices:?}");
    assert!(
        notices
            .iter()
            .all(|n| !n.contains("0000000000") && !n.contains("invalid type")),
        "{notices:?}"
    );
    let top = h
        .get_by_label_contains("no-such-preset")
        .accesskit_node()
        .bounding_box()
        .expect("drawn");
    assert!(top.y0 < 120.0, "the banner is at the top: {top:?}");
    h.get_all_by_label("×")
        .next()
        .expect("a dismiss button")
        .click();
    h.run_steps(2);
    assert_eq!(h.state().notices().len(), 2);
    h.get_by_label("dismiss all").click();
    h.run_steps(2);
    assert!(h.state().notices().is_empty());
}

/// The multirotor in manual flight from the keyboard: picking "manual sticks" in the controller
/// picker, then holding the up arrow pitches the nose down and the vehicle flies forward (+x).
#[test]
fn a_quadrotor_flies_forward_on_the_up_arrow_in_manual_flight() {
    let mut h = playing("#lesson=quad-mixing");
    h.run_steps(2);
    h.get_by_label("Controller").click();
    h.run_steps(2);
    h.get_by_label("manual sticks").click();
    h.run_steps(2);
    assert_eq!(
        h.state().param("control.manual.thrust"),
        Some(1.0),
        "manual flight starts at hover thrust"
    );
    assert!(h.state().notices().is_empty(), "{:?}", h.state().notices());
    let x0 = h.state().channel("x").unwrap();
    // Hold the up arrow for a second of frames.
    h.event(egui::Event::Key {
        key: egui::Key::ArrowUp,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(60);
    let pitch = h.state().channel("pitch").unwrap();
    assert!(pitch > 0.1, "nose down under the stick: pitch {pitch} rad");
    h.event(egui::Event::Key {
        key: egui::Key::ArrowUp,
        physical_key: None,
        pressed: false,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(30);
    let x1 = h.state().channel("x").unwrap();
    assert!(x1 > x0 + 0.01, "it flew forward: x {x0} → {x1} m");
}

/// Waypoints typed into the mission field become the scenario's mission; a bad one is refused
/// with the point named.
#[test]
fn typed_waypoints_become_the_mission() {
    let mut h = playing("#lesson=quad-mixing");
    h.run_steps(2);
    let (role, label) = (egui::accesskit::Role::TextInput, WAYPOINTS);
    let type_in = |h: &mut Harness<'static, RotorLabApp>, text: &str| {
        h.get_by_role_and_label(role, label).focus();
        h.run_steps(1);
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        h.get_by_role_and_label(role, label).type_text(text);
        h.run_steps(1);
        h.get_by_label("Apply").click();
        h.run_steps(2);
    };
    type_in(&mut h, "0, 0, 1; 1, 0, 1");
    assert_eq!(
        h.state().waypoints(),
        vec![[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]
    );
    // The first waypoint is where the vehicle starts, so the guide heads for the second.
    assert_eq!(
        h.state().channel("next_waypoint"),
        Some(2.0),
        "the mission flies"
    );
    type_in(&mut h, "0, 0, 1; 1, zero, 1");
    assert_eq!(
        h.state().waypoints().len(),
        2,
        "the bad list is not applied"
    );
    let err = h.state().last_error().unwrap_or_default().to_owned();
    assert!(err.contains("waypoint 2"), "{err}");
}

/// The label of the mission's waypoint field.
const WAYPOINTS: &str = "Waypoints x, y, z (m), ';' between points:";

/// The inflow picker of a rotor in air switches the model: Pitt–Peters brings its gradient
/// states (and their channels), the scenario and the link carry the choice, and the run starts
/// again from t = 0.
#[test]
fn inflow_picker_switches_the_rotor_to_pitt_peters() {
    let mut h = playing("lesson=forward-flapping&speed=max");
    h.run_steps(20);
    assert!(h.state().sim_time() > 0.1);
    assert!(h.state().channel("rotor_inflow").is_some());
    assert!(h.state().channel("rotor_inflow_lat").is_none());
    h.get_by_label("Inflow").click();
    h.run_steps(2);
    h.get_by_label("Pitt–Peters dynamic inflow").click();
    h.run_steps(1);
    assert!(h.state().sim_time() < 0.1, "the run started again");
    h.run_steps(5);
    assert!(h.state().channel("rotor_inflow_lat").is_some());
    assert!(h.state().channel("rotor_inflow_long").is_some());
    assert!(
        h.state()
            .url_fragment()
            .contains("rotor.aero.inflow=pitt_peters"),
        "{}",
        h.state().url_fragment()
    );
}

/// "One idea per screen": a lesson shows its own plot tabs; "More views…" adds the others (and
/// takes them away again), and the next lesson starts with its own again.
#[test]
fn a_lesson_shows_its_own_tabs_and_more_on_request() {
    let mut h = harness("lesson=spinup");
    h.run_steps(2);
    assert!(h.query_by_label("Spectrogram").is_some());
    assert!(h.query_by_label("Time history").is_some());
    assert!(h.query_by_label("Stability").is_none(), "not this lesson's");
    h.get_by_label("More views…").click();
    h.run_steps(2);
    h.get_by_label("Stability").click();
    h.run_steps(2);
    assert_eq!(h.state().tab().title(), "Stability");
    h.get_by_label("Fewer views").click();
    h.run_steps(2);
    // The open tab stays offered; the other extra ones go.
    assert!(h.query_by_label("Stability").is_some());
    assert!(h.query_by_label("Fan diagram").is_none());
}

/// The lesson's explanation waits for the student: the side panel shows Predict and Try, and
/// Explain after a click; the next lesson hides it again.
#[test]
fn the_explanation_comes_after_the_try() {
    let mut h = harness("lesson=spinup");
    h.run_steps(2);
    let explain = Lesson::from_id("spinup").unwrap().step_body(2);
    let words = prefix(&explain, 40);
    assert!(
        h.query_by_label_contains(&words).is_none(),
        "hidden at first"
    );
    h.get_by_label("Explain: show the explanation").click();
    h.run_steps(2);
    h.get_by_label_contains(&words);
    h.get_by_label("Lesson").click();
    h.run_steps(2);
    h.get_by_label(Lesson::from_id("offset").unwrap().title())
        .click();
    h.run_steps(2);
    assert!(h.query_by_label("Explain: show the explanation").is_some());
}

/// The top bar shows the frame rate; "Lighter" turns the lighter drawing on and off.
#[test]
fn the_frame_rate_shows_and_the_lighter_mode_toggles() {
    let mut h = harness("lesson=spinup");
    h.run_steps(30);
    // The harness steps at 60 frames per second.
    h.get_by_label_contains("60 fps");
    assert!(!h.state().light());
    h.get_by_label("Lighter").click();
    h.run_steps(2);
    assert!(h.state().light());
    h.get_by_label("Lighter").click();
    h.run_steps(2);
    assert!(!h.state().light());
}

/// "For teachers" shows the lesson's goals and questions with their answers, and saves the
/// printable worksheet (the student's without the answers, the teacher's with them).
#[test]
fn the_teacher_panel_saves_the_worksheets() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let saved: Rc<RefCell<Vec<(String, String)>>> = Rc::default();
    let sink = saved.clone();
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 2400.0))
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |cc| {
            let sink = sink.clone();
            RotorLabApp::new(
                cc,
                AppOptions {
                    url_fragment: "lesson=ground-resonance".to_owned(),
                    url_sink: None,
                    clock_ms: Box::new(|| 0.0),
                    save_file: Some(Box::new(move |name, bytes| {
                        let text = String::from_utf8(bytes.to_vec()).map_err(|e| e.to_string())?;
                        sink.borrow_mut().push((name.to_owned(), text));
                        Ok(name.to_owned())
                    })),
                },
            )
        });
    h.run_steps(2);
    h.get_by_label("For teachers").click();
    h.run_steps(2);
    let notes = &Lesson::from_id("ground-resonance").unwrap().spec().teacher;
    let (question, answer) = notes.questions[0];
    h.get_by_label_contains(&prefix(question, 30));
    h.get_by_label("Worksheet").click();
    h.run_steps(2);
    h.get_by_label("Worksheet with answers").click();
    h.run_steps(2);
    let saved = saved.borrow();
    assert_eq!(
        saved.len(),
        2,
        "{:?}",
        saved.iter().map(|s| &s.0).collect::<Vec<_>>()
    );
    let (name, student) = &saved[0];
    assert_eq!(name, "rotorlab-worksheet-ground-resonance.html");
    assert!(student.starts_with("<!DOCTYPE html>") && student.contains("#lesson=ground-resonance"));
    assert!(
        !student.contains(&prefix(answer, 30)),
        "no answers on the student's sheet"
    );
    let (name, teacher) = &saved[1];
    assert_eq!(name, "rotorlab-worksheet-ground-resonance-answers.html");
    assert!(teacher.contains("Expected answers"));
}

/// The first `n` characters of `text`.
fn prefix(text: &str, n: usize) -> String {
    text.chars().take(n).collect()
}

/// Every lesson's side panel draws with everything a student or teacher can open (the
/// explanation, the teacher's notes): every character of every text has a glyph (a missing
/// glyph is a panic in egui, a dead page in the browser).
#[test]
fn every_lesson_panel_draws_with_everything_open() {
    for lesson in Lesson::all() {
        let mut h = Harness::builder()
            .with_size(egui::vec2(1280.0, 3000.0))
            .with_step_dt(1.0 / 60.0)
            .build_eframe(move |cc| {
                RotorLabApp::new(
                    cc,
                    AppOptions {
                        url_fragment: format!("lesson={}", lesson.id()),
                        url_sink: None,
                        clock_ms: Box::new(|| 0.0),
                        save_file: None,
                    },
                )
            });
        h.run_steps(2);
        h.get_by_label("Explain: show the explanation").click();
        h.run_steps(2);
        h.get_by_label("For teachers").click();
        h.run_steps(3);
        let notes = &lesson.spec().teacher;
        h.get_by_label_contains(&prefix(notes.goals, 30));
        for (q, _) in notes.questions {
            h.get_by_label_contains(&prefix(q, 30));
        }
        // Every tab the lesson offers draws too (with "More views…", where there are more).
        if let Some(more) = h.query_by_label("More views…") {
            more.click();
            h.run_steps(2);
        }
        for tab in rotorlab_web::lesson::Tab::ALL {
            if let Some(node) = h.query_by_label(tab.title()) {
                node.click();
                h.run_steps(2);
            }
        }
    }
}

/// "Heavier blade against balanced" in one look: pin the spin-up run, open the balanced preset
/// and run it; the spectrogram draws the pinned run below on the same (now absolute) colours,
/// the time history draws it dashed; Unpin forgets it; another lesson starts without it.
#[test]
fn a_pinned_run_is_drawn_beside_the_next_one() {
    let mut h = playing("lesson=spinup&speed=10");
    h.run_steps(60);
    h.get_by_label("Pin this run").click();
    h.run_steps(2);
    let label = h.state().pinned_run().expect("pinned").to_owned();
    assert!(
        label.starts_with("seed-spinup") && label.contains("t = "),
        "{label}"
    );
    h.get_by_label("Preset").click();
    h.run_steps(2);
    h.get_by_label("balanced").click();
    h.run_steps(2);
    assert_eq!(h.state().preset(), "balanced");
    assert_eq!(
        h.state().pinned_run(),
        Some(label.as_str()),
        "kept across presets"
    );
    h.get_by_label("Play").click();
    h.run_steps(30);
    h.get_by_label_contains("Pinned run: seed-spinup");
    // Pinning made the colour scale absolute (its top level shows).
    h.get_by_label("top");
    h.get_by_label("Time history").click();
    h.run_steps(2);
    h.get_by_label_contains("Dashed: the pinned run");
    h.get_by_label("Unpin").click();
    h.run_steps(2);
    assert!(h.state().pinned_run().is_none());
    h.get_by_label("Pin this run").click();
    h.run_steps(1);
    h.get_by_label("Lesson").click();
    h.run_steps(2);
    h.get_by_label(Lesson::from_id("offset").unwrap().title())
        .click();
    h.run_steps(2);
    assert!(
        h.state().pinned_run().is_none(),
        "a new lesson starts afresh"
    );
}

/// A click on the stability plot sets the rotor speed there: the ground-resonance lesson opens on
/// it (Ω = 21 rad/s); a click left of the middle of its 4–40 rad/s axis sets a lower Ω.
#[test]
fn a_click_on_the_stability_plot_sets_the_rotor_speed() {
    let mut h = harness("lesson=ground-resonance");
    h.run_steps(3);
    assert_eq!(h.state().tab().title(), "Stability");
    assert_eq!(h.state().omega(), 21.0);
    let status: serde_json::Value =
        serde_json::from_str(&rotorlab_web::status::status_json()).expect("status JSON");
    let plot = status["widgets"]
        .as_array()
        .expect("widgets")
        .iter()
        .find(|w| w[0] == "plot")
        .expect("the plot's rectangle")[1]
        .as_array()
        .expect("rect")
        .iter()
        .map(|v| v.as_f64().expect("number") as f32)
        .collect::<Vec<_>>();
    // A third of the way across the plot area, halfway down.
    let at = egui::pos2(plot[0] + 0.35 * plot[2], plot[1] + 0.5 * plot[3]);
    h.hover_at(at);
    h.run_steps(1);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    h.run_steps(2);
    let omega = h.state().omega();
    assert!(
        omega > 4.0 && omega < 21.0,
        "the click set Ω = {omega} rad/s"
    );
    assert_eq!(omega, (omega * 10.0).round() / 10.0, "to 0.1 rad/s");
    assert!(
        h.state().url_fragment().contains("rotor.speed.omega_set="),
        "{}",
        h.state().url_fragment()
    );
}
