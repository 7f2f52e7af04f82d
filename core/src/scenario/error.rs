//! The scenario error: every variant names the key, the value and (for ranges) the allowed range.

/// Why a scenario could not be read, changed or built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The TOML did not parse (syntax).
    #[error("scenario TOML does not parse: {message}")]
    Syntax {
        /// The parser's message, with line and column.
        message: String,
    },
    /// A key that the schema does not have.
    #[error("unknown key `{key}`{hint}")]
    UnknownKey {
        /// The dotted key, e.g. `rotor.blade.mas`.
        key: String,
        /// Extra help (the keys allowed there), may be empty.
        hint: String,
    },
    /// A value of the wrong type (a string where a number belongs, …).
    #[error("`{key}` has the wrong type: {message}")]
    WrongType {
        /// The dotted key.
        key: String,
        /// What was found and what was expected.
        message: String,
    },
    /// A number outside its documented range (NaN included).
    #[error("`{key}` = {} is outside the allowed range {range} {unit}", readable(*value))]
    OutOfRange {
        /// The dotted key.
        key: String,
        /// The value given.
        value: f64,
        /// The allowed range, e.g. `(0, 1e4]`.
        range: String,
        /// Unit of the key.
        unit: &'static str,
    },
    /// A value that is in range by itself but inconsistent with others.
    #[error("`{key}` = {value}: {reason}")]
    Inconsistent {
        /// The dotted key.
        key: String,
        /// The value given, as text.
        value: String,
        /// What is wrong and how to fix it.
        reason: String,
    },
    /// A scenario file that neither builds on a preset nor gives every key.
    #[error(
        "the scenario file leaves out {count} key(s) ({missing}) and does not say what it builds on: \
         start it with `extends = \"PRESET\"` to change a preset (see `rotorlab presets`), or give \
         every key (`rotorlab show --full PRESET` prints a complete scenario)"
    )]
    Incomplete {
        /// The first missing keys, comma-separated.
        missing: String,
        /// How many keys are missing.
        count: usize,
    },
    /// A preset name that does not exist.
    #[error("unknown preset `{name}`; the presets are: {available}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// The preset names, comma-separated.
        available: String,
    },
}

/// A number as a person reads it: shortest round-trip decimal between 1e-4 and 1e6 in
/// magnitude, scientific notation outside (so 1e300 prints as `1e300`, not 301 digits).
pub fn readable(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
