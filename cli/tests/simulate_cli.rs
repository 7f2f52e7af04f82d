//! `rotorlab presets`, `show`, `simulate` and `channels` end to end, through the built binary.

use std::process::Command;

fn rotorlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("the rotorlab binary runs")
}

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn presets_lists_every_preset() {
    let o = rotorlab(&["presets"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let names: Vec<String> = stdout(&o).lines().map(str::to_string).collect();
    assert_eq!(
        names,
        [
            "seed-spinup",
            "balanced",
            "seed-offset-large",
            "seed-lag-cg",
            "hammond-gr",
            "five-blade-001",
            "five-blade-hover",
            "seed-in-air",
            "trms",
            "trms-pid",
            "trms-rotondo",
            "quad-hover",
            "quad-altitude",
            "quad-square",
            "quad-figure8",
            "hexa-hover"
        ]
    );
}

#[test]
fn show_prints_the_preset_toml() {
    let o = rotorlab(&["show", "hammond-gr"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("mass_x = 8026.6"), "{text}");
    let src = rotorlab::scenario::preset_source("hammond-gr").expect("preset");
    assert!(
        text.contains("\nextends = \"hammond-gr\"\n") && text.ends_with(src),
        "{text}"
    );
    let o = rotorlab(&["show", "no-such-preset"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("unknown preset"), "{}", stderr(&o));
}

#[test]
fn simulate_writes_the_documented_csv() {
    let dir = std::env::temp_dir().join(format!("rotorlab-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out = dir.join("run.csv");
    let o = rotorlab(&[
        "simulate",
        "seed-spinup",
        "--duration",
        "0.2",
        "--set",
        "rotor.blades.2.mass=32.0",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).expect("CSV written");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    for name in [
        "time",
        "omega",
        "omega_ref",
        "torque",
        "blade1_flap",
        "blade4_flap_rate",
        "blade2_lag",
        "blade3_feather",
        "fus_x",
        "fus_roll",
        "fus_yaw",
        "fus_vx",
        "fus_p",
        "acc_cg_x",
        "acc_pt_z",
        "hub_fx",
        "hub_mz",
    ] {
        assert!(header.contains(&name), "{name} missing from {header:?}");
    }
    let rows: Vec<&str> = lines.collect();
    // t = 0, 0.001, …, 0.2: 201 rows.
    assert_eq!(rows.len(), 201);
    let last: Vec<f64> = rows[200]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert_eq!(last.len(), header.len());
    assert!((last[0] - 0.2).abs() < 1e-9);
    // Channels listed by `rotorlab channels` are the CSV header.
    let o = rotorlab(&["channels", "seed-spinup"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let listed: Vec<String> = stdout(&o)
        .lines()
        .map(|l| l.split(',').next().unwrap_or("").to_string())
        .collect();
    assert_eq!(listed, header);
}

#[test]
fn simulate_help_documents_the_channels() {
    let o = rotorlab(&["simulate", "--help"]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(
        text.contains("acc_cg_x") && text.contains("hub_fx") && text.contains("bladeN_flap"),
        "{text}"
    );
}

#[test]
fn bad_set_exits_with_an_error_naming_the_key() {
    let o = rotorlab(&[
        "simulate",
        "seed-spinup",
        "--duration",
        "0.01",
        "--set",
        "rotor.blade.colour=3",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("rotor.blade.colour") && err.contains("unknown key"),
        "{err}"
    );
    let o = rotorlab(&[
        "simulate",
        "seed-spinup",
        "--duration",
        "0.01",
        "--set",
        "rotor.blade.mass=-1",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("rotor.blade.mass") && err.contains("(0, 10000] kg"),
        "{err}"
    );
    let o = rotorlab(&["simulate", "no-such-file-or-preset"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("neither a scenario file nor a preset"));
}

#[test]
fn singular_run_stops_with_an_error_exit() {
    let o = rotorlab(&[
        "simulate",
        "balanced",
        "--duration",
        "20",
        "--set",
        "rotor.lag.mode=free",
        "--set",
        "rotor.feather.mode=free",
        "--set",
        "rotor.feather.stiffness=5000",
        "--set",
        "rotor.speed.alpha=5",
        "--set",
        "fuselage.mount=fixed",
        "--every",
        "1000",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("blade") && err.contains("lag") && err.contains("stopped at t ="),
        "{err}"
    );
}

#[test]
fn simulate_renders_a_spectrogram_png() {
    let dir = std::env::temp_dir().join(format!("rotorlab-cli-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let png = dir.join("spec.png");
    let o = rotorlab(&[
        "simulate",
        "balanced",
        "--duration",
        "4",
        "--dt",
        "0.004",
        "--every",
        "1",
        "--out",
        dir.join("run.csv").to_str().expect("utf-8"),
        "--spectrogram",
        "acc_cg_x",
        "--png",
        png.to_str().expect("utf-8"),
        "--window-length",
        "256",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(&png).expect("PNG written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
}

/// Ground resonance without lag dampers: the blades would swing through full turns about their
/// lag hinges (about 1,960 by 600 s). The run stops when a lag angle passes ±90° and says why in
/// words, instead of reporting success.
#[test]
fn a_run_that_leaves_the_physical_range_stops_and_says_why() {
    let o = rotorlab(&[
        "simulate",
        "hammond-gr",
        "--set",
        "rotor.lag.damping=0",
        "--set",
        "rotor.speed.omega_set=27",
        "--duration",
        "600",
        "--every",
        "100",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("lag angle reached") && err.contains("ground resonance"),
        "{err}"
    );
    // It stops within the first minute (the growth takes seconds), and the CSV's last row is
    // the last state inside the range.
    let t: f64 = err
        .split("stopped at t = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no stop time in: {err}"));
    assert!(t > 0.0 && t < 60.0, "stopped at {t} s");
}

/// A step far too large for a stiff flap spring: the run stops, and the CSV holds only whole,
/// finite rows (no NaN cells, no half row), time included.
#[test]
fn a_blown_up_run_leaves_only_finite_whole_rows() {
    let dir = std::env::temp_dir().join("rotorlab-blowup-csv");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("n.csv");
    let o = rotorlab(&[
        "simulate",
        "balanced",
        "--set",
        "rotor.flap.stiffness=1e8",
        "--dt",
        "0.1",
        "--duration",
        "5",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let width = lines.next().unwrap().split(',').count();
    for (i, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), width, "row {i} is whole");
        for c in cells {
            let v: f64 = c.parse().unwrap_or_else(|_| panic!("row {i}: `{c}`"));
            assert!(v.is_finite(), "row {i}: {c}");
        }
    }
}

/// `rotorlab simulate … | head -1` ends quietly with success, as the other commands do.
#[test]
fn a_closed_pipe_ends_a_simulation_quietly() {
    use std::io::Read as _;
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(["simulate", "seed-spinup", "--duration", "20"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 64];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        !err.contains("Broken pipe") && !err.contains("panicked"),
        "{err}"
    );
}

#[test]
fn csv_values_read_back_bit_for_bit() {
    // The CSV's shortest round-trip decimals parse back to exactly the numbers the core
    // computed: the same run in-process gives the same bits, row by row.
    let o = rotorlab(&["simulate", "seed-spinup", "--duration", "0.05"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut sim = rotorlab::models::Simulation::new(
        &rotorlab::scenario::Scenario::preset("seed-spinup").expect("preset"),
    )
    .expect("builds");
    let mut buf = vec![0.0; sim.channel_names().len()];
    for (k, line) in text.lines().skip(1).enumerate() {
        if k > 0 {
            sim.step().expect("steps");
        }
        sim.sample(&mut buf);
        let row: Vec<f64> = line
            .split(',')
            .map(|v| v.parse().expect("a number"))
            .collect();
        assert_eq!(row.len(), buf.len());
        for (a, b) in row.iter().zip(&buf) {
            assert_eq!(a.to_bits(), b.to_bits(), "row {k}: {a} vs {b}");
        }
    }
    assert_eq!(text.lines().count(), 52);
}

/// Reads an .npy file written by `--format npy`: its field names, its row count and its values.
fn read_npy(bytes: &[u8]) -> (Vec<String>, usize, Vec<f64>) {
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    assert_eq!((10 + len) % 64, 0, "data aligned to 64 bytes");
    let header = std::str::from_utf8(&bytes[10..10 + len]).expect("an ASCII header");
    let names: Vec<String> = header
        .split("('")
        .skip(1)
        .filter_map(|f| f.split('\'').next().map(str::to_string))
        .collect();
    assert!(header.contains("'fortran_order': False"), "{header}");
    let shape = header.split("'shape': (").nth(1).expect("a shape");
    let rows: usize = shape
        .split(',')
        .next()
        .and_then(|n| n.trim().parse().ok())
        .expect("a row count");
    let values: Vec<f64> = bytes[10 + len..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    (names, rows, values)
}

/// `--format npy` writes the same run as the CSV, value for value, as a NumPy structured array;
/// a run that stops early leaves a file whose header counts the rows it holds.
#[test]
fn npy_output_holds_the_csv_values_exactly() {
    let dir = std::env::temp_dir().join(format!("rotorlab-npy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, npy) = (dir.join("run.csv"), dir.join("run.npy"));
    let base = [
        "simulate",
        "quad-hover",
        "--duration",
        "0.5",
        "--every",
        "10",
    ];
    let o = rotorlab(&[&base[..], &["--out", csv.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let o = rotorlab(
        &[
            &base[..],
            &["--format", "npy", "--out", npy.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let csv_values: Vec<f64> = lines
        .flat_map(|l| {
            l.split(',')
                .map(|c| c.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
        .collect();
    let (names, rows, values) = read_npy(&std::fs::read(&npy).unwrap());
    assert_eq!(names, header);
    assert_eq!(rows, 51);
    assert_eq!(values.len(), rows * names.len());
    assert_eq!(values, csv_values, "shortest round-trip decimals are exact");

    // Without --out there is nowhere to put binary output.
    let o = rotorlab(&[&base[..], &["--format", "npy"]].concat());
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--out"), "{}", stderr(&o));

    // A run that blows up: the header's count matches the rows written.
    let o = rotorlab(&[
        "simulate",
        "balanced",
        "--set",
        "rotor.flap.stiffness=1e8",
        "--dt",
        "0.1",
        "--duration",
        "5",
        "--format",
        "npy",
        "--out",
        npy.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let (names, rows, values) = read_npy(&std::fs::read(&npy).unwrap());
    assert!(rows < 51, "stopped early: {rows} rows");
    assert_eq!(values.len(), rows * names.len());
    assert!(values.iter().all(|v| v.is_finite()));
}

/// Ctrl-C during `simulate --out` stops after a whole row: the command says where it stopped and
/// exits with 130, and every row of the CSV is whole (the header's column count, every cell a
/// finite number, the file ending on a newline).
#[cfg(unix)]
#[test]
fn ctrl_c_during_a_run_leaves_only_whole_rows() {
    use std::time::{Duration, Instant};
    let dir = std::env::temp_dir().join(format!("rotorlab-sigint-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("run.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(["simulate", "seed-spinup", "--duration", "1000", "--out"])
        .arg(&csv)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the rotorlab binary runs");
    // Wait until the run has written well past one buffer of rows.
    let start = Instant::now();
    while std::fs::metadata(&csv).map_or(0, |m| m.len()) < 200_000 {
        assert!(start.elapsed() < Duration::from_secs(120), "no output");
        assert!(
            child.try_wait().expect("the run's status").is_none(),
            "the run ended before it was interrupted"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(kill.success());
    let out = child.wait_with_output().expect("the run ends");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted by Ctrl-C at t = "), "{err}");
    let text = std::fs::read_to_string(&csv).expect("the CSV");
    assert!(text.ends_with('\n'), "the CSV ends on a whole row");
    let mut lines = text.lines();
    let columns = lines.next().expect("a header").split(',').count();
    let mut rows = 0;
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), columns, "row {rows}: {line}");
        assert!(
            cells
                .iter()
                .all(|c| c.parse::<f64>().is_ok_and(f64::is_finite)),
            "row {rows}: {line}"
        );
        rows += 1;
    }
    assert!(rows > 100, "{rows} rows");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The CSV's rows are the channels the run itself gives at each output state (its own
/// `Simulation` stepped and sampled in order), value for value, though the writer thread
/// evaluates them on a copy of the run: through a timeline entry (a collective ramp whose live
/// value the copy must take at each row's time), in air, with rows every third step.
#[test]
fn simulate_rows_are_the_runs_own_samples() {
    use rotorlab::models::helicopter::Simulation;
    use rotorlab::scenario::Scenario;
    let dir = std::env::temp_dir().join(format!("rotorlab-cli-samples-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("ramp.toml");
    let scenario_text = "extends = \"seed-in-air\"\n\
        [run]\nduration = 0.12\n\
        [[run.timeline]]\nat = 0.03\nkey = \"rotor.collective\"\nto = 0.3\nramp = 0.05\n";
    std::fs::write(&file, scenario_text).expect("scenario written");
    let out = dir.join("rows.csv");
    let o = rotorlab(&[
        "simulate",
        file.to_str().expect("utf-8 path"),
        "--every",
        "3",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).expect("CSV written");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();

    let scenario = Scenario::from_file_toml(scenario_text).expect("the same scenario");
    let mut sim = Simulation::new(&scenario).expect("builds");
    let steps = (scenario.run.duration / scenario.run.dt).round() as usize;
    let mut want = Vec::new();
    let mut row = vec![0.0; sim.channel_names().len()];
    sim.try_sample(&mut row).expect("t = 0 evaluates");
    want.push(row.clone());
    for k in 1..=steps {
        sim.step().expect("steps");
        if k % 3 == 0 {
            sim.try_sample(&mut row).expect("evaluates");
            want.push(row.clone());
        }
    }
    assert_eq!(rows.len(), want.len());
    let pitch = sim
        .channel_names()
        .iter()
        .position(|n| n == "blade1_feather")
        .expect("a pitch channel");
    let (first, last) = (rows[0][pitch], rows[rows.len() - 1][pitch]);
    assert!(
        last - first > 0.1,
        "the ramp raises the pitch: {first} → {last}"
    );
    for (k, (got, want)) in rows.iter().zip(&want).enumerate() {
        assert_eq!(got, want, "row {k}");
    }
}
