//! Parameter tables: for each numeric key of a model's section, its unit, allowed range, panel
//! group and help text. A model's table is the one place its keys are spelled: validation, the
//! page's parameter panel and the documentation all read it.

use super::error::ScenarioError;
use super::validate::{Range, check};
use toml::Value;

/// One numeric parameter of a model section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// Dotted key relative to the model section, e.g. `beam.main_arm`.
    pub key: &'static str,
    /// Short label for the panel, e.g. "Main arm l_m".
    pub label: &'static str,
    /// SI unit (radians for angles).
    pub unit: &'static str,
    /// Lower end of the allowed range.
    pub min: f64,
    /// Upper end of the allowed range.
    pub max: f64,
    /// Whether `min` itself is excluded (a positive quantity).
    pub min_open: bool,
    /// Panel group (a heading).
    pub group: &'static str,
    /// One sentence: what it is and where its value comes from.
    pub help: &'static str,
}

/// A [`ParamInfo`] from its range as (lower, upper, lower end excluded): the `const`
/// constructor the models' tables are written with.
pub(crate) const fn param_info(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    range: (f64, f64, bool),
    group: &'static str,
    help: &'static str,
) -> ParamInfo {
    ParamInfo {
        key,
        label,
        unit,
        min: range.0,
        max: range.1,
        min_open: range.2,
        group,
        help,
    }
}

impl ParamInfo {
    /// The allowed range as validation states it in its errors, e.g. "(0, 1e6]".
    pub fn range_text(&self) -> String {
        self.range().text()
    }

    /// The allowed range as validation checks it.
    pub(crate) fn range(&self) -> Range {
        Range {
            lo: self.min,
            hi: self.max,
            lo_open: self.min_open,
            unit: self.unit,
        }
    }
}

/// The number at `key` (dotted) in `tree`, if it is there and a number.
pub fn number_at(tree: &Value, key: &str) -> Option<f64> {
    let mut node = tree;
    for seg in key.split('.') {
        node = node.as_table()?.get(seg)?;
    }
    match node {
        Value::Float(f) => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Checks every parameter of `table` in the serialized section `tree`; errors name the key
/// with the section's short form (as users type it with `--set`).
pub(crate) fn check_table(tree: &Value, table: &[ParamInfo]) -> Result<(), ScenarioError> {
    for p in table {
        let value = number_at(tree, p.key).unwrap_or(f64::NAN);
        check(p.key, value, &p.range())?;
    }
    Ok(())
}

/// As [`check_table`] for optional keys (hinge stops, per-blade overrides): a key absent from
/// `tree` is skipped; errors name the key as `prefix` followed by the table's key.
pub(crate) fn check_given(
    tree: &Value,
    prefix: &str,
    table: &[ParamInfo],
) -> Result<(), ScenarioError> {
    for p in table {
        if let Some(value) = number_at(tree, p.key) {
            check(&format!("{prefix}{}", p.key), value, &p.range())?;
        }
    }
    Ok(())
}
