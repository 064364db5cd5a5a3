//! `bbfm compare [SCENARIO...] [--controllers LIST] [--runs N] [--seed S]
//! [--out DIR] [--json]`: every controller on every scenario, our numbers
//! beside the paper's (the `[paper.NAME]` tables of the scenario files).

mod report;

use super::controllers::{Resolved, known_names, resolve};
use super::sim::{MAX_RUNS, load_scenarios, run_all, summaries};
use super::{OK, USAGE};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// Scenario files (default: every scenarios/*.toml).
    pub scenarios: Vec<PathBuf>,
    /// Comma-separated controllers: rule files or names (default: every name in rules/controllers.toml).
    #[arg(long, value_delimiter = ',')]
    pub controllers: Vec<String>,
    /// Runs per scenario (default: the scenario's `runs`, the paper's 15).
    #[arg(long)]
    pub runs: Option<usize>,
    /// Base seed: run k uses seed + k (default: the scenario's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Write report.md, one figure per scenario (SVG, PNG) and summary.json here.
    #[arg(long, value_name = "DIR", default_value = "report/compare")]
    pub out: PathBuf,
    /// Print the numbers as JSON instead of the tables.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &CompareArgs) -> u8 {
    if args.runs.is_some_and(|r| r == 0 || r > MAX_RUNS) {
        fail!("--runs must be between 1 and 100,000");
        return USAGE;
    }
    let scenario_paths = if args.scenarios.is_empty() {
        match super::bundled::bundled_scenarios() {
            Ok(paths) => paths,
            Err(code) => return code,
        }
    } else {
        args.scenarios.clone()
    };
    let specs = if args.controllers.is_empty() {
        match known_names() {
            Ok(names) => names,
            Err(code) => return code,
        }
    } else {
        args.controllers.clone()
    };
    if specs.is_empty() {
        fail!("no controllers to compare: name some with --controllers");
        return USAGE;
    }
    let mut controllers: Vec<Resolved> = Vec::new();
    for spec in &specs {
        match resolve(spec) {
            Ok(resolved) => controllers.push(resolved),
            Err(code) => return code,
        }
    }
    let scenarios = match load_scenarios(&scenario_paths) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let results: Vec<_> = controllers
        .iter()
        .map(|c| run_all(&scenarios, &c.controller, args.runs, args.seed, false))
        .collect();
    let summaries: Vec<_> = results.iter().map(|r| summaries(&scenarios, r)).collect();
    let names: Vec<&str> = controllers.iter().map(|c| c.name.as_str()).collect();
    let comparison = report::Comparison {
        scenarios: &scenarios,
        names: &names,
        results: &results,
        summaries: &summaries,
    };
    if let Err(error) = comparison.write(&args.out) {
        fail!("cannot write `{}`: {error}", args.out.display());
        return USAGE;
    }
    if args.json {
        outln!("{}", comparison.json());
    } else {
        out!("{}", comparison.markdown());
        outln!("\nreport written to {}/report.md", args.out.display());
    }
    OK
}
