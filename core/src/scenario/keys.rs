//! Reading, writing and editing scenarios by dotted key.
//!
//! Keys are the TOML paths: `run.dt`, `fuselage.hold.yaw.kp`, `rotor.flap.stiffness`. Per-blade
//! overrides are addressed by blade number, counted from 1 as in the papers:
//! `rotor.blades.2.mass` is blade 2 (the second `[[rotor.blades]]` table). Setting a field of a
//! blade beyond the listed overrides adds empty overrides up to it.

use super::error::ScenarioError;
use super::presets::{preset_names, preset_source};
use super::schema::{ResolvedBlade, Scenario};
use super::validate::MAX_BLADES;
use toml::Value;

impl Scenario {
    /// Parses and validates a scenario from TOML text.
    pub fn from_toml(src: &str) -> Result<Scenario, ScenarioError> {
        let scenario: Scenario = toml::from_str(src).map_err(|e| classify_parse_error(src, &e))?;
        scenario.validate()?;
        Ok(scenario)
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
        let new_value = parse_value(value);
        let mut tree = Value::try_from(&*self).expect("a Scenario serializes to a TOML table");
        let path: Vec<&str> = key.split('.').collect();
        if path.iter().any(|p| p.is_empty()) {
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
                    key: key.to_string(),
                    message: format!("`{value}`: {msg}"),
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
        let path: Vec<&str> = key.split('.').collect();
        if path.len() == 4 && path[1] == "blades" {
            let n: usize = path[2]
                .parse()
                .map_err(|_| unknown(key, " (a blade number 1, 2, … belongs here)"))?;
            let count = match path[0] {
                "rotor" => self.rotor.blade_count,
                "tail_rotor" => self.tail_rotor.blade_count,
                _ => return Err(unknown(key, "")),
            };
            if n == 0 || n > count {
                return Err(unknown(key, &format!(" (blades are numbered 1..={count})")));
            }
            let blade = if path[0] == "rotor" {
                self.rotor.resolved_blade(n - 1)
            } else {
                self.tail_rotor.resolved_blade(n - 1)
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

fn unknown(key: &str, hint: &str) -> ScenarioError {
    ScenarioError::UnknownKey {
        key: key.to_string(),
        hint: hint.to_string(),
    }
}

/// TOML text of one value; a bare word that is not TOML is taken as a string.
fn parse_value(text: &str) -> Value {
    toml::from_str::<toml::Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(text.to_string()))
}

/// Turns a TOML deserialization error into an error naming the dotted key it happened at.
fn classify_parse_error(src: &str, e: &toml::de::Error) -> ScenarioError {
    let msg = e.message().to_string();
    let Some(span) = e.span() else {
        return ScenarioError::Syntax { message: msg };
    };
    let key = key_at(src, span.start);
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
            key: full,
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
