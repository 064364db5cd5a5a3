//! `bbfm` with no command: the bundled controllers on every bundled scenario.
//!
//! Checks and compiles the paper's controller (`rules/bbfm.bbfm`) and the
//! extended one (`rules/bbfm-plus.bbfm`), runs each on every
//! `scenarios/*.toml` with its runs (the paper's 15), writes one report per
//! controller under `report/` and prints their summaries side by side. The
//! controllers and the worlds are files: nothing of them is in this code.

use super::bundled::{DEFAULT_CONTROLLERS, DEFAULT_REPORT, bundled_scenarios};
use super::files::load;
use super::sim::{load_scenarios, run_all, side_by_side, summaries, write_out};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::Engine;
use crate::sim::controller::FuzzyController;
use std::path::Path;

/// A bundled rule file, checked and compiled, as the simulator's controller.
fn controller(rules: &str) -> Result<FuzzyController, u8> {
    let (source, controller, tables) = load(Path::new(rules))?;
    let count: usize = controller.behaviours.iter().map(|b| b.rules.len()).sum();
    outln!(
        "{}: ok: {} behaviours, {} rules",
        source.name,
        controller.behaviours.len(),
        count
    );
    FuzzyController::new(Engine::new(tables)).map_err(|message| {
        fail!("{}: {message}", source.name);
        INPUT_ERRORS
    })
}

pub fn run() -> u8 {
    let mut controllers = Vec::new();
    for (name, rules) in DEFAULT_CONTROLLERS {
        match controller(rules) {
            Ok(c) => controllers.push((name, c)),
            Err(code) => return code,
        }
    }
    let paths = match bundled_scenarios() {
        Ok(paths) => paths,
        Err(code) => return code,
    };
    // Every broken scenario is reported, not only the first.
    let scenarios = match load_scenarios(&paths) {
        Ok(scenarios) => scenarios,
        Err(code) => return code,
    };
    let mut all_summaries = Vec::new();
    let mut total = 0;
    for (name, controller) in &controllers {
        let results = run_all(&scenarios, controller, None, None, false);
        let summaries = summaries(&scenarios, &results);
        let dir = Path::new(DEFAULT_REPORT).join(name);
        if let Err(error) = write_out(&dir, &scenarios, &results, &summaries, false) {
            fail!("cannot write `{}/`: {error}", dir.display());
            return USAGE;
        }
        total += results.iter().map(Vec::len).sum::<usize>();
        all_summaries.push((*name, summaries));
    }
    let table = side_by_side(&all_summaries);
    let summary = Path::new(DEFAULT_REPORT).join("summary.md");
    if let Err(error) = std::fs::write(
        &summary,
        format!("# The bundled controllers on the bundled worlds\n\n{table}"),
    ) {
        fail!("cannot write `{}`: {error}", summary.display());
        return USAGE;
    }
    let folders: Vec<String> = controllers
        .iter()
        .map(|(name, _)| format!("{DEFAULT_REPORT}/{name}/"))
        .collect();
    outln!(
        "{total} runs of {} scenarios by {} controllers; reports written to {} (report.md, summary.md, plots, per-step traces), the table below to {}\n",
        scenarios.len(),
        controllers.len(),
        folders.join(" and "),
        summary.display()
    );
    out!("{table}");
    OK
}
