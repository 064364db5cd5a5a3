//! What `bbfm sim` prints and writes: the summary table, JSON, per-step CSV
//! traces, plots (SVG and PNG), `summary.md` and `report.md`.

use crate::sim::plot::{self, Paths, Velocities};
use crate::sim::run::Run;
use crate::sim::scenario::Scenario;
use crate::sim::summary::{Stat, Summary};
use std::fmt::Write as _;
use std::path::Path;

/// `bbfm sim --json`'s text.
pub fn json(scenarios: &[Scenario], results: &[Vec<(u64, Run)>], summaries: &[Summary]) -> String {
    serde_json::to_string_pretty(&crate::sim::sweep::json(scenarios, results, summaries))
        .unwrap_or_default()
}

pub use crate::sim::sweep::summaries;

fn plus_minus(s: &Stat) -> String {
    format!("{:.2} +- {:.2}", s.mean, s.std)
}

/// The summary as a Markdown table, the paper's indices first.
pub fn table(summaries: &[Summary]) -> String {
    let mut out = String::from(
        "| scenario | runs | success | outcomes | distance (m) | time (s) | smoothness (deg) | target error (m) | u avg (m/s) | min clearance (m) |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for s in summaries {
        let _ = writeln!(
            out,
            "| {} | {} | {:.0}% | {} | {} | {} | {} | {} | {} | {} |",
            s.scenario,
            s.runs,
            100.0 * s.success_rate,
            s.outcomes,
            plus_minus(&s.distance_m),
            plus_minus(&s.time_s),
            plus_minus(&s.smoothness_deg),
            plus_minus(&s.target_error_m),
            plus_minus(&s.u_avg),
            plus_minus(&s.min_clearance_m)
        );
    }
    out
}

/// Several controllers' summaries of the same scenarios, one row per
/// scenario and the controllers' columns side by side: success, outcomes,
/// time and the closest the body came to an obstacle.
pub fn side_by_side(controllers: &[(&str, Vec<Summary>)]) -> String {
    let mut out = String::from("| scenario | runs |");
    let mut rule = String::from("|---|---|");
    for (name, _) in controllers {
        let _ = write!(
            out,
            " {name}: success | outcomes | time (s) | min clearance (m) |"
        );
        rule.push_str("---|---|---|---|");
    }
    let _ = writeln!(out, "\n{rule}");
    let Some((_, first)) = controllers.first() else {
        return out;
    };
    for (row, scenario) in first.iter().enumerate() {
        let _ = write!(out, "| {} | {} |", scenario.scenario, scenario.runs);
        for (_, summaries) in controllers {
            if let Some(s) = summaries.get(row) {
                let _ = write!(
                    out,
                    " {:.0}% | {} | {} | {} |",
                    100.0 * s.success_rate,
                    s.outcomes,
                    plus_minus(&s.time_s),
                    plus_minus(&s.min_clearance_m)
                );
            }
        }
        out.push('\n');
    }
    out
}

const TRACE_HEADER: &str = "t,x,y,theta,u,omega,d_l,d_f,d_r,rho,alpha,clearance,narrowed";

/// One run's steps as CSV rows; `narrowed` names the behaviours that narrowed a set.
fn trace_rows(out: &mut String, prefix: &str, run: &Run) {
    for s in &run.steps {
        let narrowed: Vec<&str> = run
            .narrowed_share
            .iter()
            .enumerate()
            .filter(|(k, _)| *k < 64 && s.narrowed & (1u64 << *k) != 0)
            .map(|(_, (name, _))| name.as_str())
            .collect();
        let _ = writeln!(
            out,
            "{prefix}{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
            s.clearance,
            narrowed.join("+")
        );
    }
}

fn trace_csv(run: &Run) -> String {
    let mut csv = format!("{TRACE_HEADER}\n");
    trace_rows(&mut csv, "", run);
    csv
}

/// Every run's steps as one CSV, with scenario and seed columns.
pub fn traces_csv(scenarios: &[Scenario], results: &[Vec<(u64, Run)>]) -> String {
    let mut csv = format!("scenario,seed,{TRACE_HEADER}\n");
    for (scenario, runs) in scenarios.iter().zip(results) {
        for (seed, run) in runs {
            trace_rows(&mut csv, &format!("{},{seed},", scenario.name), run);
        }
    }
    csv
}

/// A file-name-safe form of a scenario name.
fn stem(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_alphanumeric() { c } else { '-' })
        .collect()
}

/// Per scenario: the paths of every run and u(t), omega(t) of its first run
/// as SVG and PNG, and the CSV trace of its first run (of every run with
/// `all_traces`). Across scenarios: `summary.md` (the table) and `report.md`
/// (the table, the figures and the per-behaviour narrowing shares).
pub fn write_out(
    dir: &Path,
    scenarios: &[Scenario],
    results: &[Vec<(u64, Run)>],
    summaries: &[Summary],
    all_traces: bool,
) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut report = format!(
        "# Simulation report\n\n{}\nOutcomes: reached (the robot's encoder estimate is within the target tolerance; the target error is the true distance), collision (the body touched an obstacle), timeout, stuck (no 5 cm of progress for the scenario's stuck time).\n",
        table(summaries)
    );
    for ((scenario, runs), summary) in scenarios.iter().zip(results).zip(summaries) {
        let stem = stem(&scenario.name);
        let Some((first_seed, first)) = runs.first() else {
            continue;
        };
        for (seed, run) in runs.iter().take(if all_traces { runs.len() } else { 1 }) {
            std::fs::write(
                dir.join(format!("{stem}-seed{seed}-trace.csv")),
                trace_csv(run),
            )?;
        }
        let all: Vec<&Run> = runs.iter().map(|(_, r)| r).collect();
        let figures = [
            (
                format!("{stem}-paths"),
                plot::render(&Paths::of_runs(scenario, all.clone())),
            ),
            (
                format!("{stem}-seed{first_seed}-velocities"),
                plot::render(&Velocities {
                    name: &scenario.name,
                    run: first,
                }),
            ),
        ];
        let _ = write!(
            report,
            "\n## {}\n\n{} runs, seeds {first_seed}-{}: {}.\n\n",
            scenario.name,
            runs.len(),
            runs.last().map_or(*first_seed, |(s, _)| *s),
            summary.outcomes
        );
        for (file, figure) in figures {
            match figure {
                Ok(figure) => {
                    std::fs::write(dir.join(format!("{file}.svg")), figure.svg)?;
                    std::fs::write(dir.join(format!("{file}.png")), figure.png)?;
                    let _ = writeln!(report, "![{file}]({file}.svg)\n");
                }
                Err(error) => errln!("warning: could not draw {file}: {error}"),
            }
        }
        report.push_str(
            "Share of steps in which each behaviour narrowed a set (mean over runs):\n\n",
        );
        for (k, (name, _)) in first.narrowed_share.iter().enumerate() {
            let mean = all.iter().map(|r| r.narrowed_share[k].1).sum::<f64>() / all.len() as f64;
            let _ = writeln!(report, "- {name}: {:.1}%", 100.0 * mean);
        }
    }
    std::fs::write(
        dir.join("summary.md"),
        format!("# Simulation summary\n\n{}", table(summaries)),
    )?;
    std::fs::write(dir.join("report.md"), report)
}
