//! `bbfm-fuzz`: the fuzzer of every front end, on stable Rust.
//!
//! `bbfm-fuzz --seconds 60 --target all` mutates the repository's own files
//! of each kind (`corpus`) with a mutator that knows each format's tokens
//! (`mutate`), and runs every case through what the CLI runs on that kind
//! (`targets`) in a child process (`worker`) with a time limit per case
//! (1 s) and a memory limit (1 GiB, a counting allocator in the binary), so
//! that panics, stack overflows, memory blow-ups and stalls are all seen.
//! Every failing input is written to the crash folder with a note saying
//! what happened; `--replay FILE...` runs saved inputs (the regression
//! fixtures in `tests/data/crashes/`) the same way.

mod corpus;
pub mod mutate;
pub mod targets;
mod worker;

use clap::Parser;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};
use targets::Target;
use worker::{Outcome, Worker};

/// The heap a case may use.
pub const MEMORY_LIMIT: usize = 1 << 30;

/// The binary's counting allocator, read around each case.
#[derive(Clone, Copy)]
pub struct Memory {
    pub current: fn() -> usize,
    pub peak: fn() -> usize,
    pub reset_peak: fn(),
}

#[derive(Parser, Debug)]
#[command(
    name = "bbfm-fuzz",
    about = "Fuzz bbfm's front ends: rule files, FLL, FIS, FCL, scenarios, maps, CSV and .fld tables"
)]
struct Args {
    /// Total time, shared equally by the targets.
    #[arg(long, value_name = "S", conflicts_with = "cases")]
    seconds: Option<f64>,
    /// Cases per target (instead of a time).
    #[arg(long, value_name = "N")]
    cases: Option<u64>,
    /// `all`, or target names separated by commas: bbfm, fll, fis, fcl, scenario, map-yaml, map-pgm, csv, fld.
    #[arg(long, default_value = "all")]
    target: String,
    /// The mutator's seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Where failing inputs are written.
    #[arg(long, value_name = "DIR", default_value = "fuzz-crashes")]
    crashes: PathBuf,
    /// The time limit of one case.
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    case_seconds: f64,
    /// Seeds larger than this are left out of the corpus.
    #[arg(long, value_name = "BYTES", default_value_t = mutate::MAX_CASE_BYTES)]
    max_seed_bytes: usize,
    /// The repository whose files seed the corpus and give the fixtures.
    #[arg(long, value_name = "DIR", default_value = env!("CARGO_MANIFEST_DIR"))]
    root: PathBuf,
    /// Findings already reported elsewhere: lines `TARGET: MESSAGE PREFIX` (`#` comments);
    /// they are counted as known, saved, and do not fail the run.
    #[arg(long, value_name = "FILE")]
    known: Option<PathBuf>,
    /// Run these files (the kind from the extension) instead of fuzzing.
    #[arg(long, value_name = "FILE", num_args = 1..)]
    replay: Vec<PathBuf>,
    /// Internal: serve cases of this target on stdin.
    #[arg(long, hide = true)]
    worker: Option<String>,
}

/// What one target's run came to.
#[derive(Default)]
struct Tally {
    cases: u64,
    seconds: f64,
    slowest_micros: u64,
    peak_bytes: u64,
    findings: u64,
    known: u64,
}

/// `--known`: (target, message prefix) pairs.
fn known_findings(path: Option<&Path>) -> Result<Vec<(String, String)>, String> {
    let Some(path) = path else {
        return Ok(Vec::new());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    Ok(text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_once(':'))
        .map(|(t, m)| (t.trim().to_string(), m.trim().to_string()))
        .collect())
}

/// Runs the fuzzer (or, with `--worker`, one child); `memory` reads the binary's allocator.
pub fn main(memory: Memory) -> ExitCode {
    let args = match Args::try_parse() {
        Ok(args) => args,
        Err(error) => {
            let _ = error.print();
            return ExitCode::from(if error.use_stderr() {
                super::USAGE
            } else {
                super::OK
            });
        }
    };
    if let Some(name) = &args.worker {
        let Some(target) = Target::from_name(name) else {
            fail!("`{name}` is not a fuzz target");
            return ExitCode::from(super::USAGE);
        };
        return ExitCode::from(worker::serve(target, &args.root, memory));
    }
    ExitCode::from(if args.replay.is_empty() {
        campaign(&args)
    } else {
        replay(&args)
    })
}

fn chosen_targets(spec: &str) -> Result<Vec<Target>, String> {
    if spec == "all" {
        return Ok(Target::ALL.to_vec());
    }
    spec.split(',')
        .map(|name| {
            Target::from_name(name.trim()).ok_or_else(|| {
                let names: Vec<&str> = Target::ALL.iter().map(|t| t.name()).collect();
                format!(
                    "`{name}` is not a fuzz target; the targets are all, {}",
                    names.join(", ")
                )
            })
        })
        .collect()
}

/// A short hash for a crash file's name (FNV-1a).
fn hash(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// What is wrong, if anything: a failure, a stall, a death, or a case over the limits.
fn finding(outcome: &Outcome, limit: Duration) -> Option<String> {
    match outcome {
        Outcome::Passed { micros, peak } => {
            if Duration::from_micros(*micros) > limit {
                Some(format!("slow: {} ms", micros / 1000))
            } else if *peak as usize > MEMORY_LIMIT {
                Some(format!("memory: {} MiB", peak >> 20))
            } else {
                None
            }
        }
        Outcome::Failed { message, .. } => Some(message.clone()),
        Outcome::Timeout => Some(format!("timeout: no answer in {} s", limit.as_secs_f64())),
        Outcome::Died(why) => Some(why.clone()),
    }
}

/// Writes a failing case and what happened to it; the same failure is saved
/// at most a few times (its first words name it).
fn save(
    dir: &Path,
    target: Target,
    case: &[u8],
    what: &str,
    seen: &mut BTreeMap<String, u32>,
) -> Option<PathBuf> {
    let kind: String = what
        .split(|c: char| c.is_ascii_digit())
        .next()
        .unwrap_or(what)
        .chars()
        .take(120)
        .collect();
    let count = seen.entry(format!("{}:{kind}", target.name())).or_insert(0);
    *count += 1;
    if *count > 3 {
        return None;
    }
    if let Err(error) = std::fs::create_dir_all(dir) {
        fail!("cannot create `{}`: {error}", dir.display());
        return None;
    }
    let path = dir.join(format!(
        "{}-{:016x}.{}",
        target.name(),
        hash(case),
        target.extension()
    ));
    let written = std::fs::write(&path, case)
        .and_then(|()| std::fs::write(path.with_extension("txt"), format!("{what}\n")));
    match written {
        Ok(()) => Some(path),
        Err(error) => {
            fail!("cannot write `{}`: {error}", path.display());
            None
        }
    }
}

fn campaign(args: &Args) -> u8 {
    let targets = match chosen_targets(&args.target) {
        Ok(t) => t,
        Err(message) => {
            fail!("{message}");
            return super::USAGE;
        }
    };
    if args.seconds.is_none() && args.cases.is_none() {
        fail!("give --seconds S or --cases N");
        return super::USAGE;
    }
    let limit = Duration::from_secs_f64(args.case_seconds.max(0.001));
    let share = args.seconds.map(|s| s / targets.len() as f64);
    let mut tallies: Vec<(Target, Tally)> = Vec::new();
    let mut seen = BTreeMap::new();
    let known = match known_findings(args.known.as_deref()) {
        Ok(k) => k,
        Err(message) => {
            fail!("{message}");
            return super::USAGE;
        }
    };
    for (index, &target) in targets.iter().enumerate() {
        let seeds = corpus::seeds(&args.root, target, args.max_seed_bytes);
        if seeds.is_empty() {
            fail!("no seed files for target {}", target.name());
            return super::USAGE;
        }
        let mut mutator = mutate::Mutator::new(args.seed ^ ((index as u64 + 1) << 32));
        let mut worker = Worker::new(target, &args.root);
        let mut tally = Tally::default();
        let mut recent: Vec<Vec<u8>> = Vec::new();
        let start = Instant::now();
        loop {
            let done = match (share, args.cases) {
                (Some(s), _) => start.elapsed().as_secs_f64() >= s,
                (None, Some(n)) => tally.cases >= n,
                (None, None) => true,
            };
            if done {
                break;
            }
            // Every seed as it is first, then mutants of seeds and of recent mutants.
            let case = if (tally.cases as usize) < seeds.len() {
                seeds[tally.cases as usize].clone()
            } else {
                let other = &seeds[mutator.below(seeds.len())];
                let base = if !recent.is_empty() && mutator.below(4) == 0 {
                    recent[mutator.below(recent.len())].clone()
                } else {
                    seeds[mutator.below(seeds.len())].clone()
                };
                mutator.mutate(target, &base, other)
            };
            let outcome = match worker.run(&case, limit) {
                Ok(outcome) => outcome,
                Err(error) => {
                    fail!("cannot run a fuzz worker: {error}");
                    return super::USAGE;
                }
            };
            tally.cases += 1;
            if let Outcome::Passed { micros, peak } | Outcome::Failed { micros, peak, .. } =
                &outcome
            {
                tally.slowest_micros = tally.slowest_micros.max(*micros);
                tally.peak_bytes = tally.peak_bytes.max(*peak);
            }
            if let Some(what) = finding(&outcome, limit) {
                let is_known = known
                    .iter()
                    .any(|(t, m)| t == target.name() && what.starts_with(m.as_str()));
                if is_known {
                    tally.known += 1;
                } else {
                    tally.findings += 1;
                }
                if let Some(path) = save(&args.crashes, target, &case, &what, &mut seen) {
                    errln!("{}: {what}\n  saved as {}", target.name(), path.display());
                }
            } else if recent.len() < 256 {
                if mutator.below(8) == 0 {
                    recent.push(case);
                }
            } else if mutator.below(8) == 0 {
                let slot = mutator.below(recent.len());
                recent[slot] = case;
            }
        }
        tally.seconds = start.elapsed().as_secs_f64();
        tallies.push((target, tally));
    }
    print_table(&tallies);
    if tallies.iter().any(|(_, t)| t.findings > 0) {
        super::INPUT_ERRORS
    } else {
        super::OK
    }
}

fn print_table(tallies: &[(Target, Tally)]) {
    outln!(
        "{:<10} {:>10} {:>9} {:>9} {:>11} {:>9} {:>9} {:>6}",
        "target",
        "cases",
        "seconds",
        "cases/s",
        "slowest ms",
        "peak MiB",
        "findings",
        "known"
    );
    let (mut cases, mut seconds, mut findings, mut known) = (0, 0.0, 0, 0);
    for (target, t) in tallies {
        outln!(
            "{:<10} {:>10} {:>9.1} {:>9.0} {:>11.1} {:>9.1} {:>9} {:>6}",
            target.name(),
            t.cases,
            t.seconds,
            t.cases as f64 / t.seconds.max(1e-9),
            t.slowest_micros as f64 / 1000.0,
            t.peak_bytes as f64 / f64::from(1 << 20),
            t.findings,
            t.known
        );
        known += t.known;
        cases += t.cases;
        seconds += t.seconds;
        findings += t.findings;
    }
    outln!(
        "{:<10} {:>10} {:>9.1} {:>9.0} {:>11} {:>9} {:>9} {:>6}",
        "all",
        cases,
        seconds,
        cases as f64 / seconds.max(1e-9),
        "",
        "",
        findings,
        known
    );
}

/// `--replay FILE...`: each file through its target's pipeline, with the limits.
fn replay(args: &Args) -> u8 {
    let limit = Duration::from_secs_f64(args.case_seconds.max(0.001));
    let mut code = super::OK;
    for path in &args.replay {
        let Some(target) = Target::of_path(path) else {
            fail!("{}: the extension names no fuzz target", path.display());
            code = super::USAGE;
            continue;
        };
        let case = match std::fs::read(path) {
            Ok(bytes) => bytes,
            Err(error) => {
                fail!("cannot read `{}`: {error}", path.display());
                code = super::USAGE;
                continue;
            }
        };
        let outcome = Worker::new(target, &args.root).run(&case, limit);
        match outcome.as_ref().map(|o| (finding(o, limit), o)) {
            Ok((None, Outcome::Passed { micros, peak })) => outln!(
                "{}: ok ({} ms, {:.1} MiB)",
                path.display(),
                micros / 1000,
                *peak as f64 / f64::from(1 << 20)
            ),
            Ok((Some(what), _)) => {
                outln!("{}: {what}", path.display());
                code = code.max(super::INPUT_ERRORS);
            }
            Ok((None, _)) => {}
            Err(error) => {
                fail!("cannot run a fuzz worker: {error}");
                code = super::USAGE;
            }
        }
    }
    code
}
