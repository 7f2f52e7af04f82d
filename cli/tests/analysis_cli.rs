//! End-to-end tests of the analysis commands through the built `rotorlab` binary: the JSON
//! shapes scripts build on (`modes`, `locus`, `stability`), the linear-model export, named
//! errors for bad input, and a closed pipe (`| head`) ending a command quietly.

use std::io::Read as _;
use std::process::{Command, Stdio};

fn rotorlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("the rotorlab binary runs")
}

fn json(out: &std::process::Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON on stdout")
}

fn assert_mode_shape(m: &serde_json::Value) {
    for key in ["re", "im", "freq_hz", "per_rev", "damping_ratio", "label"] {
        assert!(m.get(key).is_some(), "mode lacks {key}: {m}");
    }
}

#[test]
fn modes_json_has_the_documented_shape() {
    let v = json(&rotorlab(&["modes", "hammond-gr", "--json"]));
    assert!((v["omega"].as_f64().unwrap() - 21.0).abs() < 1e-6);
    let modes = v["modes"].as_array().unwrap();
    assert!(!modes.is_empty());
    modes.iter().for_each(assert_mode_shape);
    assert!(
        modes
            .iter()
            .any(|m| m["label"].as_str().unwrap().contains("regressive lag")),
        "the fixed-frame Hammond modes include the regressive lag mode"
    );
}

#[test]
fn blade_view_frame_gives_stable_blade_modes() {
    // The modes lesson's helicopter at 50 rad/s: every blade mode stable on the blades.
    let v = json(&rotorlab(&[
        "modes",
        "seed-spinup",
        "--set",
        "rotor.lag.mode=free",
        "--set",
        "rotor.lag.stiffness=1.4187e5",
        "--set",
        "rotor.lag.damping=349.58",
        "--set",
        "rotor.speed.omega0=50",
        "--set",
        "rotor.speed.omega_set=50",
        "--at",
        "equilibrium",
        "--frame",
        "blade-view",
        "--json",
    ]));
    assert_eq!(v["frame"], "rotating_from_multi_blade");
    let modes = v["modes"].as_array().unwrap();
    let blade: Vec<_> = modes
        .iter()
        .filter(|m| m["label"].as_str().unwrap().contains("flap"))
        .collect();
    assert!(blade.len() >= 4, "{blade:?}");
    for m in blade {
        assert!(m["re"].as_f64().unwrap() <= 1e-6, "{m}");
    }
}

#[test]
fn locus_json_is_a_list_of_param_points() {
    let v = json(&rotorlab(&[
        "locus",
        "hammond-gr",
        "--param",
        "rotor.lag.damping",
        "--from",
        "1000",
        "--to",
        "4000",
        "--steps",
        "4",
        "--json",
    ]));
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 4);
    let params: Vec<f64> = points
        .iter()
        .map(|p| p["param"].as_f64().unwrap())
        .collect();
    assert_eq!(params, vec![1000.0, 2000.0, 3000.0, 4000.0]);
    let n = points[0]["modes"].as_array().unwrap().len();
    for p in points {
        let modes = p["modes"].as_array().unwrap();
        assert_eq!(modes.len(), n, "every point carries every branch");
        modes.iter().for_each(assert_mode_shape);
    }
}

#[test]
fn locus_json_normalized_by_the_rotor_speed() {
    let args = |normalize: bool| {
        let mut a = vec![
            "locus",
            "hammond-gr",
            "--param",
            "rotor.speed.omega_set",
            "--from",
            "0",
            "--to",
            "20",
            "--steps",
            "2",
            "--json",
        ];
        if normalize {
            a.push("--normalize");
        }
        json(&rotorlab(&a))
    };
    let plain = args(false);
    for p in plain.as_array().unwrap() {
        for m in p["modes"].as_array().unwrap() {
            assert!(
                m.get("re_norm").is_none() && m.get("im_norm").is_none(),
                "{m}"
            );
        }
    }
    let v = args(true);
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 2);
    for p in points {
        let omega = p["omega"].as_f64().unwrap();
        for m in p["modes"].as_array().unwrap() {
            if omega == 0.0 {
                assert!(m["re_norm"].is_null() && m["im_norm"].is_null(), "{m}");
            } else {
                let re = m["re"].as_f64().unwrap();
                let im = m["im"].as_f64().unwrap();
                assert_eq!(m["re_norm"].as_f64().unwrap(), re / omega, "{m}");
                assert_eq!(m["im_norm"].as_f64().unwrap(), im / omega, "{m}");
            }
        }
    }
    assert_eq!(points[0]["omega"].as_f64().unwrap(), 0.0);
    assert_eq!(points[1]["omega"].as_f64().unwrap(), 20.0);
    // Apart from the two added fields, the modes are those of the plain output.
    let strip = |v: &serde_json::Value| {
        let mut v = v.clone();
        for p in v.as_array_mut().unwrap() {
            for m in p["modes"].as_array_mut().unwrap() {
                let o = m.as_object_mut().unwrap();
                o.remove("re_norm");
                o.remove("im_norm");
            }
        }
        v
    };
    assert_eq!(strip(&v), plain);
}

#[test]
fn stability_json_and_the_damper_effect() {
    let nominal = json(&rotorlab(&[
        "stability",
        "hammond-gr",
        "--omega",
        "10:30:5",
        "--json",
    ]));
    let reduced = json(&rotorlab(&[
        "stability",
        "hammond-gr",
        "--set",
        "rotor.lag.damping=800",
        "--omega",
        "10:30:5",
        "--json",
    ]));
    for v in [&nominal, &reduced] {
        let pts = v.as_array().unwrap();
        assert_eq!(pts.len(), 5);
        for p in pts {
            for key in ["omega", "max_re", "label"] {
                assert!(p.get(key).is_some(), "point lacks {key}: {p}");
            }
        }
    }
    let max = |v: &serde_json::Value| {
        v.as_array()
            .unwrap()
            .iter()
            .map(|p| p["max_re"].as_f64().unwrap())
            .fold(f64::NEG_INFINITY, f64::max)
    };
    assert!(
        max(&nominal) < 0.0,
        "Hammond's dampers keep 10–30 rad/s stable"
    );
    assert!(
        max(&reduced) > 0.0,
        "a fifth of the lag damping opens a band"
    );
}

#[test]
fn linearize_writes_a_matlab_model() {
    let dir = std::env::temp_dir().join(format!("rotorlab-lin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.m");
    let out = rotorlab(&[
        "linearize",
        "hammond-gr",
        "--at",
        "equilibrium",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&path).unwrap();
    for name in [
        "A = [",
        "B = [",
        "C = [",
        "D = [",
        "state_names",
        "input_names",
        "output_names",
    ] {
        assert!(text.contains(name), "the .m file defines {name}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_gives_named_errors() {
    let cases: [(&[&str], &str); 3] = [
        (
            &[
                "locus",
                "hammond-gr",
                "--param",
                "rotor.lag.damping",
                "--from",
                "0",
                "--to",
                "1",
                "--steps",
                "0",
            ],
            "step",
        ),
        (
            &[
                "locus",
                "hammond-gr",
                "--param",
                "rotor.no_such_key",
                "--from",
                "0",
                "--to",
                "1",
                "--steps",
                "3",
            ],
            "rotor.no_such_key",
        ),
        (&["modes", "hammond-gr", "--at", "NaN"], "at"),
    ];
    for (args, needle) in cases {
        let out = rotorlab(args);
        assert!(!out.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(["modes", "hammond-gr"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn step_reports_the_metrics_of_the_trms_pitch_loop_and_writes_its_csv() {
    let dir = std::env::temp_dir().join(format!("rotorlab-step-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("step.csv");
    let o = rotorlab(&[
        "step",
        "trms-pid",
        "--out",
        csv.to_str().expect("utf-8 path"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON metrics");
    assert_eq!(v["axis"], "pitch");
    assert_eq!(v["target"], 0.2);
    assert_eq!(v["step_time"], 2.0);
    assert_eq!(v["settled"], true);
    assert!(v["steady_state_error"].as_f64().expect("number").abs() < 2e-3);
    let text = std::fs::read_to_string(&csv).expect("CSV written");
    assert!(
        text.starts_with("time_s,pitch_ref,pitch\n"),
        "{}",
        &text[..40]
    );
    // An open loop and a model without set-points are refused with what to do.
    let o = rotorlab(&["step", "trms"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("control.pitch.enabled=true"));
    let o = rotorlab(&["step", "hammond-gr"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("no set-point"));
}

#[test]
fn every_analysis_command_runs_on_a_trms_preset_or_says_why_not() {
    let lin = std::env::temp_dir().join(format!("rotorlab-trms-lin-{}.json", std::process::id()));
    let lin = lin.to_str().expect("utf-8 path");
    for args in [
        &["modes", "trms", "--at", "equilibrium"][..],
        &["linearize", "trms", "--at", "equilibrium", "--out", lin],
        &[
            "locus",
            "trms-pid",
            "--param",
            "control.pitch.kp",
            "--from",
            "0.5",
            "--to",
            "2",
            "--steps",
            "4",
        ],
        &["simulate", "trms", "--duration", "1", "--every", "100"],
        &["channels", "trms"],
    ] {
        let o = rotorlab(args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    for args in [
        &["stability", "trms", "--omega", "1:2:2"][..],
        &["campbell", "trms", "--omega", "1:2:2"],
        &["floquet", "trms"],
    ] {
        let o = rotorlab(args);
        assert!(!o.status.success(), "{args:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(
            e.contains("twin-rotor MIMO system has none"),
            "{args:?}: {e}"
        );
    }
}

/// `rotorlab trim` levels the five-blade rotor's disc at 50 m/s for a 45.2 kN thrust (the
/// medium helicopter's weight) with forward longitudinal cyclic, and refuses a rotor in vacuum
/// with the key that turns its air on.
#[test]
fn trim_prints_the_controls_as_json_and_refuses_a_rotor_in_vacuum() {
    let o = rotorlab(&[
        "trim",
        "five-blade-hover",
        "--thrust",
        "45200",
        "--airspeed",
        "50",
        "--set",
        "run.dt=0.002",
    ]);
    let v = json(&o);
    assert_eq!(v["converged"], true);
    let t = v["thrust_n"].as_f64().unwrap();
    assert!((t / 45200.0 - 1.0).abs() < 1e-4, "{t}");
    assert!(v["a1_rad"].as_f64().unwrap().abs() < 1e-4);
    assert!(v["b1_rad"].as_f64().unwrap().abs() < 1e-4);
    assert!(v["cyclic_s_rad"].as_f64().unwrap() < 0.0);
    assert_eq!(v["wind_x_m_s"].as_f64().unwrap(), -50.0);
    let o = rotorlab(&["trim", "seed-spinup", "--thrust", "1000"]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("rotor.aero.enabled=true"), "{e}");
    let o = rotorlab(&["trim", "five-blade-hover", "--thrust", "-3"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("thrust"));
}
