//! `bbfm` with no command: the bundled controller on every bundled scenario.
//!
//! Checks and compiles `rules/bbfm.bbfm`, runs every `scenarios/*.toml` with
//! its runs (the paper's 15), writes `report/` and prints the summary table.
//! The controller and the worlds are files: nothing of them is in this code.

use super::files::load;
use super::sim::{load_scenario, run_all, summaries, table, write_out};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::Engine;
use crate::sim::controller::FuzzyController;
use std::path::{Path, PathBuf};

pub const DEFAULT_RULES: &str = "rules/bbfm.bbfm";
pub const DEFAULT_SCENARIOS: &str = "scenarios";
pub const DEFAULT_REPORT: &str = "report";

/// Every `scenarios/*.toml`, sorted.
pub fn bundled_scenarios() -> Result<Vec<PathBuf>, u8> {
    let mut paths: Vec<PathBuf> = match std::fs::read_dir(DEFAULT_SCENARIOS) {
        Ok(entries) => entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect(),
        Err(error) => {
            errln!("error: cannot read `{DEFAULT_SCENARIOS}/`: {error}");
            return Err(USAGE);
        }
    };
    paths.sort();
    Ok(paths)
}

pub fn run() -> u8 {
    let (source, controller, tables) = match load(Path::new(DEFAULT_RULES)) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let rules: usize = controller.behaviours.iter().map(|b| b.rules.len()).sum();
    outln!(
        "{}: ok: {} behaviours, {} rules",
        source.name,
        controller.behaviours.len(),
        rules
    );
    let controller = match FuzzyController::new(Engine::new(tables)) {
        Ok(c) => c,
        Err(message) => {
            errln!("error: {}: {message}", source.name);
            return INPUT_ERRORS;
        }
    };
    let paths = match bundled_scenarios() {
        Ok(paths) => paths,
        Err(code) => return code,
    };
    let mut scenarios = Vec::new();
    for path in &paths {
        match load_scenario(path) {
            Ok(s) => scenarios.push(s),
            Err(code) => return code,
        }
    }
    let results = run_all(&scenarios, &controller, None, None, false);
    let summaries = summaries(&scenarios, &results);
    if let Err(error) = write_out(
        Path::new(DEFAULT_REPORT),
        &scenarios,
        &results,
        &summaries,
        false,
    ) {
        errln!("error: cannot write `{DEFAULT_REPORT}/`: {error}");
        return USAGE;
    }
    let total: usize = results.iter().map(Vec::len).sum();
    outln!(
        "{total} runs of {} scenarios; report written to {DEFAULT_REPORT}/ (report.md, summary.md, plots, per-step traces)\n",
        scenarios.len()
    );
    out!("{}", table(&summaries));
    OK
}
