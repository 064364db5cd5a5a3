//! `bbfm` with no command: the bundled controller on the bundled situations.
//!
//! Checks `rules/bbfm.bbfm`, compiles it, and prints its decision for every row
//! of `examples/situations.csv`, so a fresh clone shows what bbfm does in one
//! command. Both are files: nothing of the controller is in this code.

use super::files::{format_value, load, read_source, report};
use super::{INPUT_ERRORS, OK};
use crate::engine::Engine;
use std::path::Path;

pub const DEFAULT_RULES: &str = "rules/bbfm.bbfm";
pub const DEFAULT_SITUATIONS: &str = "examples/situations.csv";

pub fn run() -> u8 {
    let (source, controller, tables) = match load(Path::new(DEFAULT_RULES)) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let rules: usize = controller.behaviours.iter().map(|b| b.rules.len()).sum();
    println!(
        "{}: ok: {} behaviours, {} rules; compiled tables {} bytes",
        source.name,
        controller.behaviours.len(),
        rules,
        tables.table_bytes()
    );
    let mut engine = Engine::new(tables);
    let situations = match read_source(Path::new(DEFAULT_SITUATIONS)) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let names: Vec<String> = controller.inputs.iter().map(|v| v.name.clone()).collect();
    let table = match super::table_input::parse(&situations, &names) {
        Ok(t) => t,
        Err(diagnostics) => {
            report(&situations, &diagnostics);
            return INPUT_ERRORS;
        }
    };
    let mut header: Vec<String> = names.clone();
    header.extend(controller.outputs.iter().map(|o| format!("{}*", o.name)));
    let mut lines = vec![header];
    for row in &table.rows {
        let Ok(decision) = engine.decide(row) else {
            return INPUT_ERRORS;
        };
        lines.push(
            row.iter()
                .chain(decision)
                .map(|v| format_value(*v))
                .collect(),
        );
    }
    let widths: Vec<usize> = (0..lines[0].len())
        .map(|c| lines.iter().map(|l| l[c].len()).max().unwrap_or(0))
        .collect();
    println!(
        "decisions on {} ({} situations):",
        situations.name,
        table.rows.len()
    );
    for line in &lines {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:>w$}"))
            .collect();
        println!("  {}", cells.join("  "));
    }
    OK
}
