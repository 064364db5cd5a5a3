//! `bbfm sim SCENARIO... --controller RULES [--runs N] [--seed S] [--json] [--out DIR]`.

use super::files::{load, read_source, report};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::Engine;
use crate::sim::run::{Binding, Run, run};
use crate::sim::scenario::{self, Scenario};
use crate::sim::summary::{Summary, summarise};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct SimArgs {
    /// Scenario files (TOML).
    #[arg(required = true)]
    pub scenarios: Vec<PathBuf>,
    /// The rule file that drives the robot.
    #[arg(long, default_value = super::default_job::DEFAULT_RULES)]
    pub controller: PathBuf,
    /// Runs per scenario (default: the scenario's `runs`).
    #[arg(long)]
    pub runs: Option<usize>,
    /// Base seed: run k uses seed + k (default: the scenario's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Print every run and the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write per-scenario traces (CSV) and summary.md here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Reads a scenario file and the maps it names.
pub fn load_scenario(path: &Path) -> Result<Scenario, u8> {
    let source = read_source(path)?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
    scenario::load(&source, folder, &read).map_err(|failure| {
        report(&failure.file, &failure.diagnostics);
        INPUT_ERRORS
    })
}

/// Every run of every scenario, in parallel; each run's result depends only on its seed.
pub fn run_all(
    scenarios: &[Scenario],
    engine: &Engine,
    binding: &Binding,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Vec<Vec<(u64, Run)>> {
    scenarios
        .iter()
        .map(|scenario| {
            let count = runs.unwrap_or(scenario.runs);
            let base = seed.unwrap_or(scenario.seed);
            (0..count as u64)
                .into_par_iter()
                .map_init(
                    || engine.clone(),
                    |engine, k| (base + k, run(scenario, engine, binding, base + k)),
                )
                .collect()
        })
        .collect()
}

pub fn run_cli(args: &SimArgs) -> u8 {
    let (_, _, tables) = match load(&args.controller) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let engine = Engine::new(tables);
    let binding = match Binding::new(&engine) {
        Ok(b) => b,
        Err(message) => {
            errln!("error: {}: {message}", args.controller.display());
            return INPUT_ERRORS;
        }
    };
    let mut scenarios = Vec::new();
    let mut code = OK;
    for path in &args.scenarios {
        match load_scenario(path) {
            Ok(s) => scenarios.push(s),
            Err(c) => code = code.max(c),
        }
    }
    if code != OK {
        return code;
    }
    if args.runs.is_some_and(|r| r == 0 || r > 100_000) {
        errln!("error: --runs must be between 1 and 100,000");
        return USAGE;
    }
    let results = run_all(&scenarios, &engine, &binding, args.runs, args.seed);
    let summaries = summaries(&scenarios, &results);
    if let Some(dir) = &args.out
        && let Err(error) = write_out(dir, &scenarios, &results, &summaries)
    {
        errln!("error: cannot write `{}`: {error}", dir.display());
        return USAGE;
    }
    if args.json {
        outln!("{}", json(&scenarios, &results, &summaries));
    } else {
        out!("{}", table(&summaries));
    }
    OK
}

fn json(scenarios: &[Scenario], results: &[Vec<(u64, Run)>], summaries: &[Summary]) -> String {
    let runs: Vec<serde_json::Value> = scenarios
        .iter()
        .zip(results)
        .flat_map(|(s, runs)| {
            runs.iter().map(move |(seed, r)| {
                serde_json::json!({
                    "scenario": s.name,
                    "seed": seed,
                    "outcome": r.outcome,
                    "distance_m": r.distance_m,
                    "time_s": r.time_s,
                    "smoothness_deg": r.smoothness_deg,
                    "target_error_m": r.target_error_m,
                    "u_avg": r.u_avg,
                    "min_clearance_m": r.min_clearance_m,
                    "narrowed_share": r.narrowed_share.iter().map(|(b, v)| (b.clone(), serde_json::json!(v))).collect::<serde_json::Map<_, _>>(),
                })
            })
        })
        .collect();
    serde_json::to_string_pretty(&serde_json::json!({ "runs": runs, "summary": summaries }))
        .unwrap_or_default()
}

/// One summary per scenario.
pub fn summaries(scenarios: &[Scenario], results: &[Vec<(u64, Run)>]) -> Vec<Summary> {
    scenarios
        .iter()
        .zip(results)
        .map(|(s, runs)| {
            summarise(
                &s.name,
                &runs.iter().map(|(_, r)| r.clone()).collect::<Vec<_>>(),
            )
        })
        .collect()
}

/// The summary as a Markdown table, the paper's indices first.
pub fn table(summaries: &[Summary]) -> String {
    let mut out = String::from(
        "| scenario | runs | success | outcomes | distance (m) | time (s) | smoothness (deg) | target error (m) | u avg (m/s) | min clearance (m) |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let pm = |s: &crate::sim::summary::Stat| format!("{:.2} +- {:.2}", s.mean, s.std);
    for s in summaries {
        let _ = writeln!(
            out,
            "| {} | {} | {:.0}% | {} | {} | {} | {} | {} | {} | {} |",
            s.scenario,
            s.runs,
            100.0 * s.success_rate,
            s.outcomes,
            pm(&s.distance_m),
            pm(&s.time_s),
            pm(&s.smoothness_deg),
            pm(&s.target_error_m),
            pm(&s.u_avg),
            pm(&s.min_clearance_m)
        );
    }
    out
}

/// Per scenario: an SVG of every run's path, an SVG of u(t) and omega(t) and a
/// CSV trace of its first run; and summary.md across scenarios.
pub fn write_out(
    dir: &Path,
    scenarios: &[Scenario],
    results: &[Vec<(u64, Run)>],
    summaries: &[Summary],
) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for (scenario, runs) in scenarios.iter().zip(results) {
        let stem: String = scenario
            .name
            .chars()
            .map(|c| if c.is_alphanumeric() { c } else { '-' })
            .collect();
        let Some((seed, first)) = runs.first() else {
            continue;
        };
        let mut csv = String::from("t,x,y,theta,u,omega,d_l,d_f,d_r,rho,alpha,clearance\n");
        for s in &first.steps {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{}",
                s.t,
                s.x,
                s.y,
                s.theta,
                s.u,
                s.omega,
                s.d_l,
                s.d_f,
                s.d_r,
                s.rho,
                s.alpha,
                s.clearance
            );
        }
        std::fs::write(dir.join(format!("{stem}-seed{seed}-trace.csv")), csv)?;
        let all: Vec<&Run> = runs.iter().map(|(_, r)| r).collect();
        let plots = [
            (
                format!("{stem}-paths.svg"),
                crate::sim::plot::paths_svg(scenario, &all),
            ),
            (
                format!("{stem}-seed{seed}-velocities.svg"),
                crate::sim::plot::velocities_svg(&scenario.name, first),
            ),
        ];
        for (file, svg) in plots {
            match svg {
                Ok(svg) => std::fs::write(dir.join(file), svg)?,
                Err(error) => errln!("warning: could not draw {file}: {error}"),
            }
        }
    }
    std::fs::write(
        dir.join("summary.md"),
        format!("# Simulation summary\n\n{}", table(summaries)),
    )
}
