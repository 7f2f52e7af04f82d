//! Every size a user can type is bounded and checked before any work: counts are refused before
//! anything is allocated, runs and sweeps that would take hours or write gigabytes are refused
//! with the limit and a way around it, and numbers in messages are readable.

use std::process::Command;

fn rotorlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("the rotorlab binary runs")
}

/// Runs `args` (with an `--out` file for `linearize`, which needs one), expects a clean error
/// exit (code 1, no abort or panic) and returns stderr.
fn refused(args: &[&str]) -> String {
    let out = std::env::temp_dir().join("rotorlab-bounds-linearize.json");
    let mut args: Vec<&str> = args.to_vec();
    if args[0] == "linearize" {
        args.extend(["--out", out.to_str().expect("a UTF-8 temp path")]);
    }
    let o = rotorlab(&args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?} wrote to stdout");
    err
}

#[test]
fn a_huge_blade_number_is_refused_before_anything_is_allocated() {
    for cmd in ["simulate", "modes", "linearize"] {
        let err = refused(&[
            cmd,
            "seed-spinup",
            "--set",
            "rotor.blades.1000000000.mass=31",
        ]);
        assert!(
            err.contains("rotor.blades.1000000000.mass") && err.contains("1 to 12"),
            "{cmd}: {err}"
        );
    }
    let err = refused(&[
        "stability",
        "hammond-gr",
        "--set",
        "rotor.blades.13.mass=31",
        "--omega",
        "4:40:3",
    ]);
    assert!(err.contains("1 to 12"), "{err}");
}

#[test]
fn sweeps_are_bounded() {
    let err = refused(&["stability", "hammond-gr", "--omega", "4:40:1000000000"]);
    assert!(
        err.contains("number of values") && err.contains("[1, 10000]"),
        "{err}"
    );
    let err = refused(&[
        "locus",
        "hammond-gr",
        "--param",
        "rotor.lag.damping",
        "--from",
        "1",
        "--to",
        "100",
        "--steps",
        "100000000",
    ]);
    assert!(err.contains("[1, 10000]"), "{err}");
}

#[test]
fn an_operating_time_beyond_the_run_limit_is_refused() {
    for cmd in ["modes", "linearize"] {
        let err = refused(&[cmd, "hammond-gr", "--at", "1e9"]);
        // 1e8 steps of the preset's step.
        assert!(
            err.contains("at (time) = 1e9") && err.contains("1e8 steps"),
            "{cmd}: {err}"
        );
    }
}

#[test]
fn runs_too_long_or_too_large_to_write_are_refused() {
    // 1e6 s at 1 ms: 1e9 steps.
    let err = refused(&["simulate", "seed-spinup", "--duration", "1e6"]);
    assert!(
        err.contains("run.duration") && err.contains("1e9 steps"),
        "{err}"
    );
    // 1e5 s at 10 ms: 1e7 steps are allowed, 1e7 rows are not; the way out is named.
    let err = refused(&[
        "simulate",
        "seed-spinup",
        "--duration",
        "1e5",
        "--dt",
        "0.01",
    ]);
    assert!(
        err.contains("CSV rows") && err.contains("--every 5"),
        "{err}"
    );
}

#[test]
fn large_numbers_print_readably() {
    let err = refused(&["simulate", "seed-spinup", "--set", "rotor.blade.mass=1e300"]);
    assert!(
        err.contains("1e300") && !err.contains("000000000000"),
        "{err}"
    );
}

#[test]
fn negative_durations_and_odd_numbers_get_range_errors() {
    let err = refused(&["simulate", "seed-spinup", "--duration", "-1"]);
    assert!(
        err.contains("run.duration") && err.contains("outside the allowed range"),
        "{err}"
    );
    let err = refused(&["simulate", "seed-spinup", "--set", "rotor.blade.mass=1e400"]);
    assert!(
        err.contains("rotor.blade.mass") && err.contains("inf"),
        "{err}"
    );
    let err = refused(&["simulate", "seed-spinup", "--set", "rotor.blade.mass=NaN"]);
    assert!(
        err.contains("NaN is outside") && !err.contains("invalid type"),
        "{err}"
    );
    // The tail rotor's own speed law is unused (it follows the main rotor), but never holds NaN.
    for key in ["omega0", "alpha", "omega_set"] {
        let set = format!("tail_rotor.speed.{key}=NaN");
        let err = refused(&["simulate", "seed-spinup", "--set", &set]);
        assert!(err.contains(&format!("tail_rotor.speed.{key}")), "{err}");
    }
}

#[test]
fn a_comment_in_a_value_is_refused_not_dropped() {
    let err = refused(&["simulate", "seed-spinup", "--set", "rotor.blade.mass=1 # c"]);
    assert!(
        err.contains("rotor.blade.mass") && err.contains("comment"),
        "{err}"
    );
}

#[test]
fn a_huge_key_gives_a_short_error() {
    let key = format!("rotor.{}=1", "x".repeat(100_000));
    let err = refused(&["simulate", "seed-spinup", "--set", &key]);
    assert!(err.len() < 2_000, "{} bytes of error", err.len());
    assert!(err.contains("bytes)"), "{err}");
}

#[test]
fn a_spectrogram_into_a_missing_folder_fails_before_the_run() {
    let err = refused(&[
        "simulate",
        "seed-spinup",
        "--duration",
        "1e5",
        "--dt",
        "0.1",
        "--spectrogram",
        "acc_pt_y",
        "--png",
        "/nonexistent-rotorlab/s.png",
    ]);
    assert!(
        err.contains("--png") && err.contains("does not exist"),
        "{err}"
    );
}
