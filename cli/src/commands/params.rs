//! `rotorlab params`: prints a model's parameter table, the one place its keys, units and ranges
//! are spelled.

use rotorlab::scenario::ModelKind;
use serde::Serialize;

/// One row of the JSON output.
#[derive(Serialize)]
struct Row<'a> {
    key: &'a str,
    label: &'a str,
    unit: &'a str,
    min: f64,
    max: f64,
    min_open: bool,
    group: &'a str,
    applies: &'a str,
    help: &'a str,
}

/// Prints the table of the model whose section is `model` (`helicopter`, `twin_rotor`, `quadrotor`), as
/// Markdown or, with `json`, as an array of rows.
pub fn run(model: &str, json: bool) -> Result<(), String> {
    let kind = ModelKind::from_section(model).ok_or_else(|| {
        let names: Vec<&str> = ModelKind::ALL.iter().map(|k| k.section()).collect();
        format!(
            "unknown model `{model}`: give one of {} (the scenario's section name)",
            names.join(", ")
        )
    })?;
    let tables = kind.param_tables();
    if json {
        let rows: Vec<Row> = tables
            .iter()
            .flat_map(|(applies, table)| {
                table.iter().map(move |p| Row {
                    key: p.key,
                    label: p.label,
                    unit: p.unit,
                    min: p.min,
                    max: p.max,
                    min_open: p.min_open,
                    group: p.group,
                    applies,
                    help: p.help,
                })
            })
            .collect();
        out!(
            "{}",
            serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    out!(
        "# Parameters of [{}] ({}): keys relative to the section",
        kind.section(),
        kind.title()
    );
    for (applies, table) in tables {
        out!("");
        let mut groups: Vec<&str> = Vec::new();
        for p in table.iter() {
            if !groups.contains(&p.group) {
                groups.push(p.group);
            }
        }
        out!("## {} — checked {applies}", groups.join(", "));
        out!("");
        out!("| key | unit | range | what |");
        out!("|---|---|---|---|");
        for p in table.iter() {
            out!(
                "| `{}` | {} | {} | {} |",
                p.key,
                p.unit,
                p.range_text(),
                p.help
            );
        }
    }
    Ok(())
}
