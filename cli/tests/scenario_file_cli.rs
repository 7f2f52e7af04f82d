//! A scenario file says what it builds on: `extends = "PRESET"` (its values replace the preset's;
//! `rotorlab show PRESET` prints such a file) or every key of the schema (as `rotorlab show --full`
//! prints). An empty or cut file is refused with
//! the missing keys named, instead of silently running another scenario.

use std::path::{Path, PathBuf};
use std::process::Command;

fn rotorlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("the rotorlab binary runs")
}

fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorlab-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("the scenario file is written");
    p
}

fn show(preset: &str, full: bool) -> String {
    let o = if full {
        rotorlab(&["show", "--full", preset])
    } else {
        rotorlab(&["show", preset])
    };
    assert!(o.status.success());
    String::from_utf8(o.stdout).expect("UTF-8 TOML")
}

fn simulate(path: &Path) -> std::process::Output {
    rotorlab(&[
        "simulate",
        path.to_str().expect("a UTF-8 temp path"),
        "--duration",
        "0.01",
        "--every",
        "10",
    ])
}

#[test]
fn an_empty_or_cut_file_is_refused_with_the_missing_keys() {
    let o = simulate(&file("empty.toml", ""));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("leaves out") && err.contains("extends"),
        "{err}"
    );
    // The first 25 lines of a complete scenario: before, this ran with Ω = 0.
    let head: String = show("hammond-gr", true)
        .lines()
        .take(25)
        .map(|l| format!("{l}\n"))
        .collect();
    let o = simulate(&file("head.toml", &head));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("leaves out"), "{err}");
}

#[test]
fn a_complete_file_and_a_file_extending_a_preset_run() {
    let o = simulate(&file("full.toml", &show("hammond-gr", true)));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // `show` without --full prints the preset under an `extends` line: saved, it runs as is.
    let o = simulate(&file("shown.toml", &show("seed-spinup", false)));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let p = file(
        "extends.toml",
        "extends = \"hammond-gr\"\n[rotor.lag]\ndamping = 800.0\n",
    );
    let o2 = simulate(&p);
    assert!(
        o2.status.success(),
        "{}",
        String::from_utf8_lossy(&o2.stderr)
    );
    let o = rotorlab(&[
        "stability",
        p.to_str().unwrap(),
        "--omega",
        "20:20:1",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = simulate(&file("bad-extends.toml", "extends = \"no-such\"\n"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown preset `no-such`"), "{err}");
}

/// `rotorlab params MODEL` prints the model's parameter table, the ranges validation checks: a
/// key at its table's upper end is accepted and just above it refused.
#[test]
fn params_prints_each_models_table_with_the_ranges_validation_checks() {
    let o = rotorlab(&["params", "helicopter", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON rows");
    let rows = rows.as_array().expect("an array");
    let damper = rows
        .iter()
        .find(|r| r["key"] == "rotor.lag.damping")
        .expect("the lag damper is in the table");
    assert_eq!(damper["unit"], "N·m·s/rad");
    let max = damper["max"].as_f64().unwrap();
    let at = |v: f64| {
        rotorlab(&[
            "modes",
            "seed-spinup",
            "--set",
            &format!("rotor.lag.damping={v}"),
        ])
    };
    assert!(at(max).status.success());
    let refused = at(max * 1.01);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("rotor.lag.damping"));

    let o = rotorlab(&["params", "twin_rotor"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("| `beam.main_arm` | m | (0, 2] |"), "{text}");

    let o = rotorlab(&["params", "quadrotor"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("| `rotors.thrust` | N·s²/rad² |"), "{text}");

    let o = rotorlab(&["params", "submarine"]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("helicopter") && e.contains("twin_rotor") && e.contains("quadrotor"),
        "{e}"
    );
}
