//! Reading, writing and editing scenarios by dotted key.
//!
//! Keys are the TOML paths: `run.dt`, `fuselage.hold.yaw.kp`, `rotor.flap.stiffness`. Per-blade
//! overrides are addressed by blade number, counted from 1 as in the papers:
//! `rotor.blades.2.mass` is blade 2 (the second `[[rotor.blades]]` table). Setting a field of a
//! blade beyond the listed overrides adds empty overrides up to it.

use super::error::ScenarioError;
use super::presets::{preset_names, preset_source};
use super::schema::{ModelKind, Scenario, model_sections};
use crate::models::helicopter::params::MAX_BLADES;
use crate::models::helicopter::params::ResolvedBlade;
use toml::Value;

impl Scenario {
    /// Parses and validates a scenario from TOML text.
    pub fn from_toml(src: &str) -> Result<Scenario, ScenarioError> {
        let mut table: toml::Table =
            toml::from_str(src).map_err(|e| classify_parse_error(src, &e))?;
        if migrate_legacy(&mut table)? {
            return Scenario::from_table(table);
        }
        let scenario: Scenario = toml::from_str(src).map_err(|e| classify_parse_error(src, &e))?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// A scenario from a parsed document in the current layout, validated. (It is written out
    /// and read back so that errors can name the key at the parser's position.)
    fn from_table(table: toml::Table) -> Result<Scenario, ScenarioError> {
        let text = toml::to_string(&table).map_err(|e| ScenarioError::Syntax {
            message: e.to_string(),
        })?;
        let scenario: Scenario =
            toml::from_str(&text).map_err(|e| classify_parse_error(&text, &e))?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// The dotted key as it sits in the document: a key relative to the model section
    /// (`rotor.lag.damping`) gets the section in front (`helicopter.rotor.lag.damping`); keys of
    /// the envelope (`run.dt`, `name`) and full keys stay as they are.
    pub fn full_key(&self, key: &str) -> String {
        let first = key.split('.').next().unwrap_or("");
        let envelope = ["name", "description", "run"];
        if envelope.contains(&first) || ModelKind::ALL.iter().any(|k| k.section() == first) {
            key.to_string()
        } else {
            format!("{}.{key}", self.kind().section())
        }
    }

    /// Reads a scenario file. A file either builds on a preset, with `extends = "NAME"` at the
    /// top (its values replace the preset's, tables merged key by key, arrays replaced whole), or
    /// is complete: it gives every key of the schema, as `rotorlab show` prints. A file that is
    /// neither (an empty file, a file cut short) is refused with the missing keys named, so it
    /// never silently becomes another scenario. ([`Scenario::from_toml`] fills gaps with the
    /// defaults; it is for code that means that.)
    pub fn from_file_toml(src: &str) -> Result<Scenario, ScenarioError> {
        let mut table: toml::Table =
            toml::from_str(src).map_err(|e| classify_parse_error(src, &e))?;
        let extends = table.remove("extends");
        migrate_legacy(&mut table)?;
        match extends {
            Some(Value::String(name)) => {
                let preset = Scenario::preset(&name)?;
                let mut tree = match Value::try_from(&preset) {
                    Ok(Value::Table(t)) => t,
                    _ => unreachable!("a Scenario serializes to a TOML table"),
                };
                if let Some(other) = ModelKind::ALL
                    .iter()
                    .find(|k| **k != preset.kind() && table.contains_key(k.section()))
                {
                    return Err(ScenarioError::Inconsistent {
                        key: other.section().into(),
                        value: format!("[{}]", other.section()),
                        reason: format!(
                            "preset `{name}` is the {} ([{}]); a file that extends it changes \
                             that model's keys",
                            preset.kind().title(),
                            preset.kind().section()
                        ),
                    });
                }
                merge(&mut tree, table);
                Scenario::from_table(tree)
            }
            Some(other) => Err(ScenarioError::WrongType {
                key: "extends".into(),
                message: format!("`{other}` is not a preset name in quotes"),
            }),
            None => {
                let kind = ModelKind::ALL
                    .into_iter()
                    .find(|k| table.contains_key(k.section()))
                    .unwrap_or_default();
                let full = match Value::try_from(Scenario::default_for(kind)) {
                    Ok(Value::Table(t)) => t,
                    _ => unreachable!("a Scenario serializes to a TOML table"),
                };
                let mut missing = Vec::new();
                missing_keys(&full, &table, "", &mut missing);
                if !missing.is_empty() {
                    let count = missing.len();
                    let mut list = missing[..count.min(6)].join(", ");
                    if count > 6 {
                        list += ", …";
                    }
                    return Err(ScenarioError::Incomplete {
                        missing: list,
                        count,
                    });
                }
                Scenario::from_table(table)
            }
        }
    }

    /// The scenario as TOML (every field, defaults included), which [`Scenario::from_toml`] reads back.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a Scenario is plain tables of numbers, strings and booleans")
    }

    /// The built-in preset `name` (see [`preset_names`]).
    pub fn preset(name: &str) -> Result<Scenario, ScenarioError> {
        let src = preset_source(name).ok_or_else(|| ScenarioError::UnknownPreset {
            name: name.to_string(),
            available: preset_names().collect::<Vec<_>>().join(", "),
        })?;
        Scenario::from_toml(src)
    }

    /// Sets the parameter at the dotted `key` from its TOML text `value` (`44.4`, `true`,
    /// `"fixed"` or a bare word such as `fixed`). Checks that the key exists and that the value
    /// has the right type; ranges are checked by [`Scenario::validate`].
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), ScenarioError> {
        let new_value = parse_value(value).map_err(|message| ScenarioError::WrongType {
            key: key.to_string(),
            message,
        })?;
        let mut tree = Value::try_from(&*self).expect("a Scenario serializes to a TOML table");
        let full = self.full_key(key);
        let path: Vec<&str> = full.split('.').collect();
        if key.split('.').any(|p| p.is_empty()) {
            return Err(unknown(key, " (empty segment)"));
        }
        let mut node = &mut tree;
        for (depth, seg) in path.iter().enumerate() {
            let last = depth + 1 == path.len();
            node = match node {
                Value::Table(t) => {
                    if last {
                        t.insert((*seg).to_string(), new_value.clone());
                        break;
                    }
                    t.get_mut(*seg).ok_or_else(|| unknown(key, ""))?
                }
                Value::Array(a) => {
                    let n: usize = seg
                        .parse()
                        .map_err(|_| unknown(key, " (a blade number 1, 2, … belongs here)"))?;
                    if n == 0 || n > MAX_BLADES {
                        return Err(unknown(
                            key,
                            &format!(" (blades are numbered 1 to {MAX_BLADES})"),
                        ));
                    }
                    while a.len() < n {
                        a.push(Value::Table(toml::Table::new()));
                    }
                    if last {
                        a[n - 1] = new_value.clone();
                        break;
                    }
                    &mut a[n - 1]
                }
                _ => return Err(unknown(key, " (its parent is a value, not a table)")),
            };
        }
        let updated: Scenario = tree.try_into().map_err(|e: toml::de::Error| {
            let msg = e.message().to_string();
            if msg.contains("unknown field") {
                unknown(key, &format!(" ({msg})"))
            } else {
                ScenarioError::WrongType {
                    key: clip(key),
                    message: format!("`{}`: {msg}", clip(value)),
                }
            }
        })?;
        *self = updated;
        Ok(())
    }

    /// The numeric parameter at the dotted `key` (booleans and names are not numbers). Blade
    /// keys give the effective value, e.g. `rotor.blades.3.mass` is the rotor-wide blade mass
    /// unless blade 3 overrides it.
    pub fn get(&self, key: &str) -> Result<f64, ScenarioError> {
        let full = self.full_key(key);
        let path: Vec<&str> = full.split('.').collect();
        if let (Some(h), true) = (
            self.helicopter(),
            path.len() == 5 && path[0] == "helicopter" && path[2] == "blades",
        ) {
            let path = &path[1..];
            let n: usize = path[2]
                .parse()
                .map_err(|_| unknown(key, " (a blade number 1, 2, … belongs here)"))?;
            let count = match path[0] {
                "rotor" => h.rotor.blade_count,
                "tail_rotor" => h.tail_rotor.blade_count,
                _ => return Err(unknown(key, "")),
            };
            if n == 0 || n > count {
                return Err(unknown(key, &format!(" (blades are numbered 1..={count})")));
            }
            let blade = if path[0] == "rotor" {
                h.rotor.resolved_blade(n - 1)
            } else {
                h.tail_rotor.resolved_blade(n - 1)
            };
            return blade_field(&blade, path[3]).ok_or_else(|| unknown(key, ""));
        }
        let tree = Value::try_from(self).expect("a Scenario serializes to a TOML table");
        let mut node = &tree;
        for seg in &path {
            node = match node {
                Value::Table(t) => t.get(*seg).ok_or_else(|| unknown(key, ""))?,
                _ => return Err(unknown(key, "")),
            };
        }
        match node {
            Value::Float(f) => Ok(*f),
            Value::Integer(i) => Ok(*i as f64),
            other => Err(ScenarioError::WrongType {
                key: key.to_string(),
                message: format!("`{other}` is not a number"),
            }),
        }
    }
}

fn blade_field(b: &ResolvedBlade, field: &str) -> Option<f64> {
    let opt = |o: Option<f64>| o.unwrap_or(f64::NAN);
    Some(match field {
        "mass" => b.mass,
        "cg_radius" => b.cg_radius,
        "i_feather" => b.i_feather,
        "i_flap" => b.i_flap,
        "i_lag" => b.i_lag,
        "flap0" => b.flap0,
        "lag0" => b.lag0,
        "pitch" => b.pitch,
        "flap_stiffness" => b.flap.stiffness,
        "flap_damping" => b.flap.damping,
        "flap_lower" => opt(b.flap.lower),
        "flap_upper" => opt(b.flap.upper),
        "lag_stiffness" => b.lag.stiffness,
        "lag_damping" => b.lag.damping,
        "lag_lower" => opt(b.lag.lower),
        "lag_upper" => opt(b.lag.upper),
        _ => return None,
    })
}

/// The helicopter's tables before model sections existed.
const LEGACY_HELICOPTER_KEYS: [&str; 4] = ["fuselage", "stand", "rotor", "tail_rotor"];

/// Moves a document in the layout before model sections (the helicopter's tables at the top,
/// `model = "helicopter"`) into `[helicopter]`, so old files and `rotorlab show` output run
/// unchanged. A document that mixes the two layouts is refused with the table to move.
/// Returns whether it moved anything.
fn migrate_legacy(table: &mut toml::Table) -> Result<bool, ScenarioError> {
    match table.remove("model") {
        None => {}
        Some(Value::String(m)) if m == "helicopter" => {}
        Some(other) => {
            return Err(ScenarioError::UnknownKey {
                key: "model".into(),
                hint: format!(
                    " (`model = {other}`: a scenario names its model by its section, {})",
                    model_sections()
                ),
            });
        }
    }
    let legacy: Vec<&str> = LEGACY_HELICOPTER_KEYS
        .into_iter()
        .filter(|k| table.contains_key(*k))
        .collect();
    if legacy.is_empty() {
        return Ok(false);
    }
    if ModelKind::ALL
        .iter()
        .any(|k| table.contains_key(k.section()))
    {
        return Err(ScenarioError::UnknownKey {
            key: legacy[0].into(),
            hint: format!(
                " (model tables belong inside the model section: write [helicopter.{}])",
                legacy[0]
            ),
        });
    }
    let mut heli = toml::Table::new();
    for k in legacy {
        if let Some(v) = table.remove(k) {
            heli.insert(k.to_string(), v);
        }
    }
    table.insert("helicopter".into(), Value::Table(heli));
    Ok(true)
}

/// `over` merged into `base`: tables key by key, every other value (arrays included) replaced.
fn merge(base: &mut toml::Table, over: toml::Table) {
    for (k, v) in over {
        match (base.get_mut(&k), v) {
            (Some(Value::Table(b)), Value::Table(o)) => merge(b, o),
            (_, v) => {
                base.insert(k, v);
            }
        }
    }
}

/// Dotted keys of `full` that `given` lacks (a missing table is named once, as `table.*`).
/// Arrays (the per-blade override lists) may be left out: absent means no overrides.
fn missing_keys(full: &toml::Table, given: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in full {
        let key = format!("{prefix}{k}");
        match (v, given.get(k)) {
            (Value::Table(f), Some(Value::Table(g))) => {
                missing_keys(f, g, &format!("{key}."), out);
            }
            (Value::Table(_), None) => out.push(format!("{key}.*")),
            (Value::Array(_), None) => {}
            (_, None) => out.push(key),
            _ => {}
        }
    }
}

fn unknown(key: &str, hint: &str) -> ScenarioError {
    ScenarioError::UnknownKey {
        key: clip(key),
        hint: clip_to(hint, 600),
    }
}

/// TOML text of one value; a number TOML cannot hold (`1e400`, `NaN`) is read as the f64 it
/// names, so the range check reports it; a bare word that is not TOML is taken as a string. A `#`
/// outside a quoted string is refused: in TOML it would start a comment and drop the rest.
fn parse_value(text: &str) -> Result<Value, String> {
    let trimmed = text.trim();
    if trimmed.contains('#') && !(trimmed.starts_with('"') || trimmed.starts_with('\'')) {
        return Err(format!(
            "`{}`: `#` would start a comment and drop the rest of the value; give the value alone",
            clip(trimmed)
        ));
    }
    if let Some(v) = toml::from_str::<toml::Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
    {
        return Ok(v);
    }
    if let Ok(x) = trimmed.parse::<f64>() {
        return Ok(Value::Float(x));
    }
    Ok(Value::String(text.to_string()))
}

/// At most 80 characters of a key or value, for messages (a 10 MB key gives a short error).
pub fn clip(text: &str) -> String {
    clip_to(text, 80)
}

/// At most `n` characters of `text`, with its length when cut.
pub fn clip_to(text: &str, n: usize) -> String {
    match text.char_indices().nth(n) {
        Some((i, _)) => format!("{}… ({} bytes)", &text[..i], text.len()),
        None => text.to_string(),
    }
}

/// Turns a TOML deserialization error into an error naming the dotted key it happened at.
/// A document key without its model section (`helicopter.rotor.mass` → `rotor.mass`): errors
/// name keys as `--set` takes them.
fn model_relative(key: String) -> String {
    for k in ModelKind::ALL {
        if let Some(rest) = key
            .strip_prefix(k.section())
            .and_then(|r| r.strip_prefix('.'))
        {
            return rest.to_string();
        }
    }
    key
}

fn classify_parse_error(src: &str, e: &toml::de::Error) -> ScenarioError {
    let msg = e.message().to_string();
    let Some(span) = e.span() else {
        return ScenarioError::Syntax { message: msg };
    };
    let key = model_relative(key_at(src, span.start));
    if let Some(field) = msg
        .strip_prefix("unknown field `")
        .and_then(|r| r.split('`').next())
    {
        let full = match key.rsplit_once('.') {
            Some((table, _)) if !key.ends_with(field) => format!("{table}.{field}"),
            _ if key.ends_with(field) => key.clone(),
            _ => field.to_string(),
        };
        return ScenarioError::UnknownKey {
            key: model_relative(full),
            hint: format!(" ({msg})"),
        };
    }
    if msg.starts_with("invalid type")
        || msg.starts_with("unknown variant")
        || msg.starts_with("invalid value")
    {
        return ScenarioError::WrongType { key, message: msg };
    }
    ScenarioError::Syntax {
        message: format!("{} (at `{key}`)", e.to_string().trim()),
    }
}

/// Dotted key of the line holding byte offset `pos`: the last `[table]` header above it plus
/// the key before `=` (an `[[array]]` header adds its 1-based entry number).
fn key_at(src: &str, pos: usize) -> String {
    let pos = pos.min(src.len());
    let line_start = src[..pos].rfind('\n').map_or(0, |i| i + 1);
    let raw_line = src[line_start..].lines().next().unwrap_or("");
    let line = raw_line.trim();
    let (header, own_key, header_end) = if line.starts_with('[') {
        (Some(line), None, line_start + raw_line.len())
    } else {
        let header = src[..line_start]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('['));
        let key = line
            .split('=')
            .next()
            .map(|k| k.trim().trim_matches('"').to_string());
        (header, key, line_start)
    };
    let mut table = String::new();
    if let Some(h) = header {
        let name: String = h.trim_matches(|c| c == '[' || c == ']').trim().to_string();
        table = name.clone();
        if h.starts_with("[[") {
            let n = src[..header_end]
                .lines()
                .filter(|l| {
                    let t = l.trim();
                    t.starts_with("[[") && t.trim_matches(|c| c == '[' || c == ']').trim() == name
                })
                .count();
            table = format!("{name}.{n}");
        }
    }
    match own_key {
        None => table,
        Some(k) if table.is_empty() => k,
        Some(k) => format!("{table}.{k}"),
    }
}
