//! `rotorlab show PRESET`: prints a built-in preset's TOML (with its unit and source comments)
//! under an `extends = "PRESET"` line, so that the output saved to a file is a scenario file that
//! builds on the preset; `--full` prints the complete scenario instead (every key, no comments).

use rotorlab::scenario::{Scenario, preset_names, preset_source};

/// Prints preset `name`: its TOML source after an `extends` line, or with `full` every key.
pub fn run(name: &str, full: bool) -> Result<(), String> {
    let Some(src) = preset_source(name) else {
        return Err(format!(
            "unknown preset `{name}`; the presets are: {}",
            preset_names().collect::<Vec<_>>().join(", ")
        ));
    };
    if full {
        let s = Scenario::preset(name).map_err(|e| e.to_string())?;
        out_raw!("{}", s.to_toml());
    } else {
        out_raw!("{}", extending_source(name, src));
    }
    Ok(())
}

/// The preset's source under the `extends` line (and a comment saying what it is for).
pub fn extending_source(name: &str, src: &str) -> String {
    format!(
        "# Preset `{name}`, as `rotorlab show {name}` prints it. Saved to a file this is a scenario\n\
         # file built on the preset: change what you need and delete the rest.\n\
         extends = \"{name}\"\n\n{src}"
    )
}
