//! Every run of every scenario, and what `bbfm sim --json` prints of them:
//! the one path of the CLI's `sim`, `compare` and default job and of the
//! Python package's `simulate`.

use super::controller::Controller;
use super::run::{Run, run_recording};
use super::scenario::Scenario;
use super::summary::{Summary, summarise};
use rayon::prelude::*;

/// The first runs of each scenario keep their steps for the figures and the
/// first run's trace; the others keep only their metrics, so that 100,000
/// runs do not hold 100,000 traces in memory.
pub const RECORDED_RUNS: u64 = 30;

/// Every run of every scenario, in parallel across runs: per scenario, each
/// run's seed and result. Run k of a scenario has seed `seed + k` (default
/// the scenario's `seed`); `runs` defaults to the scenario's. Each run's
/// result depends only on its scenario and seed, so the results are the same
/// whatever the number of threads. `record_all` keeps every run's steps;
/// `done` is called after each run (a progress bar).
pub fn run_all<C: Controller + Clone + Send + Sync>(
    scenarios: &[Scenario],
    controller: &C,
    runs: Option<usize>,
    seed: Option<u64>,
    record_all: bool,
    done: &(dyn Fn(&Scenario) + Sync),
) -> Vec<Vec<(u64, Run)>> {
    scenarios
        .iter()
        .map(|scenario| {
            let count = runs.unwrap_or(scenario.runs);
            let base = seed.unwrap_or(scenario.seed);
            (0..count as u64)
                .into_par_iter()
                .map_init(
                    || controller.clone(),
                    |controller, k| {
                        let seed = base.wrapping_add(k);
                        let record = record_all || k < RECORDED_RUNS;
                        let result = run_recording(scenario, controller, seed, record);
                        done(scenario);
                        (seed, result)
                    },
                )
                .collect()
        })
        .collect()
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

/// `{"runs": [...], "summary": [...]}`: every run's metrics and the
/// per-scenario summaries, as `bbfm sim --json` prints them.
pub fn json(
    scenarios: &[Scenario],
    results: &[Vec<(u64, Run)>],
    summaries: &[Summary],
) -> serde_json::Value {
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
    serde_json::json!({ "runs": runs, "summary": summaries })
}
