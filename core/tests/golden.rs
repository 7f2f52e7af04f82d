//! The golden runs natively: every preset's channels after a short run against the stored table
//! `core/tests/golden/runs.txt`, which the browser test holds the page's wasm build to as well
//! (see `rotorlab::models::golden`). After a change that moves the physics on purpose, rewrite
//! the table with `UPDATE_GOLDEN=1 cargo test -p rotorlab-core --test golden` and say why in the
//! commit.

use rotorlab::models::golden::{compare, golden_table};

const TABLE: &str = include_str!("golden/runs.txt");

#[test]
fn every_preset_reproduces_its_golden_run() {
    let got = golden_table().expect("every preset runs");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/runs.txt");
        let header = "# Every preset's channels after rotorlab::models::golden::GOLDEN_STEPS steps \
                      (PRESET CHANNEL UNIT VALUE). Rewritten by UPDATE_GOLDEN=1 cargo test -p \
                      rotorlab-core --test golden.\n";
        std::fs::write(path, format!("{header}{got}")).expect("the golden table is written");
        return;
    }
    let report = compare(TABLE, &got).expect("both tables parse");
    assert!(report.values > 500, "{} values compared", report.values);
    assert!(
        report.failures.is_empty(),
        "{} of {} values differ from the golden table:\n{}",
        report.failures.len(),
        report.values,
        report.failures.join("\n")
    );
}

/// The comparison itself: a value off by more than the tolerance, a zero off by more than the
/// noise of its own run, a missing line and an extra one are each reported; rounding noise
/// (relative, or of the largest value in the same run) is not.
#[test]
fn the_comparison_catches_a_changed_value_and_a_missing_line() {
    // z and v are zero up to the noise of x (1e-12 of 1000 in the same run); run b is small.
    let golden = "a x N 1000.0\na y N 2.0\na z N 0.0\na v rad 0.0\nb u m 1e-3\nb s m 0.0\n";
    let noisy =
        "a x N 1000.0000000001\na y N 2.0\na z N 1e-10\na v rad -1e-10\nb u m 1e-3\nb s m 1e-16\n";
    let r = compare(golden, noisy).unwrap();
    assert!(r.failures.is_empty(), "{:?}", r.failures);
    assert_eq!((r.values, r.identical), (6, 2));
    let changed = "a x N 1000.001\na z N 0.0\na v rad 1e-8\na w N 3.0\nb u m 1e-3\nb s m 1e-14\n";
    let r = compare(golden, changed).unwrap();
    assert_eq!(r.failures.len(), 5, "{:?}", r.failures);
}
