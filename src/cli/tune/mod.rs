//! `bbfm tune RULES --worlds DIR... --budget N --seed S -o TUNED.bbfm
//! [--validate DIR...] [--report DIR] [--population P] [--runs N]`.
//!
//! Reads the rule file and every `*.toml` of the world folders, runs the
//! tuner (`crate::tune`) generation by generation with a progress bar on
//! stderr, writes the best file so far after every generation (so that an
//! interrupted run leaves a useful result), then the report.

mod report;

use super::files::load;
use super::sim::load_scenarios;
use super::{INPUT_ERRORS, OK, USAGE};
use crate::sim::scenario::Scenario;
use crate::tune::{Training, TuneError, Tuner};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// The most candidates per generation and evaluations per run.
pub const MAX_POPULATION: usize = 1000;
pub const MAX_BUDGET: usize = 1_000_000;

#[derive(clap::Args, Debug)]
pub struct TuneArgs {
    /// The rule file whose `param`s are tuned.
    pub rules: PathBuf,
    /// Folders of training worlds: every `*.toml` in each.
    #[arg(long, required = true, num_args = 1.., value_name = "DIR")]
    pub worlds: Vec<PathBuf>,
    /// Candidate evaluations (each simulated in every world): budget / population generations.
    #[arg(long)]
    pub budget: usize,
    /// Seed of the search (the worlds keep their own noise seeds).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Where the tuned rule file is written (after every generation).
    #[arg(short = 'o', long = "output", value_name = "TUNED.bbfm")]
    pub output: PathBuf,
    /// Folders of validation worlds, run before and after tuning for the report.
    #[arg(long, num_args = 1.., value_name = "DIR")]
    pub validate: Vec<PathBuf>,
    /// The report folder (default: TUNED-report next to the output).
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Candidates per generation.
    #[arg(long, default_value_t = 16)]
    pub population: usize,
    /// Runs per world (default: each world's `runs`).
    #[arg(long)]
    pub runs: Option<usize>,
}

pub fn run(args: &TuneArgs) -> u8 {
    if let Err(message) = usage(args) {
        fail!("{message}");
        return USAGE;
    }
    let (source, controller, _) = match load(&args.rules) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let worlds = match load_folders(&args.worlds) {
        Ok(w) => w,
        Err(code) => return code,
    };
    let validation = match load_folders(&args.validate) {
        Ok(w) => w,
        Err(code) => return code,
    };
    let training = Training {
        worlds: &worlds,
        runs: args.runs,
    };
    let generations = (args.budget / args.population).max(1);
    let pairs = worlds.len() as u64 * (1 + generations * args.population) as u64;
    let progress = ProgressBar::new(pairs).with_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} (candidate, world) pairs, {elapsed} ({msg})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    progress.set_message("the original");
    let tick = || progress.inc(1);
    let mut tuner = match Tuner::new(
        &source,
        &controller,
        training,
        args.population,
        args.seed,
        &tick,
    ) {
        Ok(t) => t,
        Err(error @ (TuneError::NoParameters | TuneError::Unsimulable(_))) => {
            progress.finish_and_clear();
            fail!("`{}`: {error}", source.name);
            return INPUT_ERRORS;
        }
    };
    let say = |line: String| progress.suspend(|| errln!("{line}"));
    say(format!(
        "original: score {:.4} over {} runs in {} worlds",
        tuner.original.score,
        training.runs_per_candidate(),
        worlds.len()
    ));
    for g in 0..generations {
        progress.set_message(format!("generation {}/{generations}", g + 1));
        let generation = tuner.generation(&tick);
        say(format!(
            "generation {}/{generations}: best {:.4}, median {:.4}, best so far {:.4} ({}/{} feasible, {} redrawn{})",
            generation.index,
            generation.best,
            generation.median,
            generation.best_so_far,
            generation.feasible,
            generation.candidates,
            generation.redrawn,
            generation
                .infeasible_because
                .map(|why| format!("; infeasible, e.g.: {why}"))
                .unwrap_or_default()
        ));
        if let Err(error) = write_atomically(&args.output, &tuner.best.text) {
            progress.finish_and_clear();
            fail!("cannot write `{}`: {error}", args.output.display());
            return USAGE;
        }
    }
    progress.set_message("validation");
    let report_dir = args
        .report
        .clone()
        .unwrap_or_else(|| default_report(&args.output));
    let result = report::write(
        &report_dir,
        &tuner,
        &controller,
        &worlds,
        &validation,
        args.runs,
    );
    progress.finish_and_clear();
    match result {
        Ok(()) => {
            errln!(
                "wrote `{}` (score {:.4}, was {:.4}) and `{}`",
                args.output.display(),
                tuner.best.score,
                tuner.original.score,
                report_dir.join("report.md").display()
            );
            OK
        }
        Err(error) => {
            fail!(
                "cannot write the report to `{}`: {error}",
                report_dir.display()
            );
            USAGE
        }
    }
}

/// Argument errors no parser type catches.
fn usage(args: &TuneArgs) -> Result<(), String> {
    if args.population < 2 || args.population > MAX_POPULATION {
        return Err(format!(
            "--population must be between 2 and {MAX_POPULATION}"
        ));
    }
    if args.budget < args.population || args.budget > MAX_BUDGET {
        return Err(format!(
            "--budget counts candidate evaluations: give at least one generation (the population, {}) and at most {MAX_BUDGET}",
            args.population
        ));
    }
    if args
        .runs
        .is_some_and(|r| r == 0 || r > super::sim::MAX_RUNS)
    {
        return Err("--runs must be between 1 and 100,000".into());
    }
    if args.output == args.rules {
        return Err(
            "-o would overwrite the rule file being tuned; write the tuned file elsewhere".into(),
        );
    }
    Ok(())
}

/// Every `*.toml` of the folders, in name order per folder.
fn load_folders(folders: &[PathBuf]) -> Result<Vec<Scenario>, u8> {
    let mut paths = Vec::new();
    for folder in folders {
        let found = super::files::toml_files_in(folder).map_err(|error| {
            fail!(
                "cannot read the world folder `{}`: {error}",
                folder.display()
            );
            USAGE
        })?;
        if found.is_empty() {
            fail!(
                "the world folder `{}` has no `*.toml` scenario",
                folder.display()
            );
            return Err(USAGE);
        }
        paths.extend(found);
    }
    // A broken world is reported with its diagnostics, as `bbfm sim` does.
    load_scenarios(&paths)
}

/// `out/tuned.bbfm` -> `out/tuned-report/`.
fn default_report(output: &Path) -> PathBuf {
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "tuned".into());
    output.with_file_name(format!("{stem}-report"))
}

/// Writes through a temporary file, so an interrupted write never leaves half a file.
fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = PathBuf::from(temporary);
    std::fs::write(&temporary, text)?;
    std::fs::rename(&temporary, path)
}
