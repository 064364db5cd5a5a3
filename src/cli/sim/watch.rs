//! `bbfm sim --watch`: run, then re-read the rule file and the scenario files
//! whenever one of them changes and run again. A file with errors prints its
//! diagnostics and the last good controller (or scenario set) stays in use.
//!
//! It polls file contents instead of using inotify-style events: editors that
//! save by writing a temporary file and renaming it, network and container
//! file systems all look the same to a poll, and comparing contents (not
//! modification times) ignores saves that change nothing. A poll is a few
//! small reads every quarter second.

use super::super::controllers::{SimController, resolve};
use super::{SimArgs, load_controller, load_scenarios, simulate_and_summarise};
use crate::sim::scenario::Scenario;
use crate::sim::summary::Summary;
use std::path::{Path, PathBuf};
use std::time::Duration;

const POLL: Duration = Duration::from_millis(250);
/// After a change is seen, wait this long for the editor to finish writing.
const SETTLE: Duration = Duration::from_millis(60);

/// The contents of every watched file (`None`: unreadable just now).
fn contents(files: &[PathBuf]) -> Vec<Option<Vec<u8>>> {
    files.iter().map(|f| std::fs::read(f).ok()).collect()
}

/// Runs until interrupted; the exit code is never reached in normal use.
pub fn run(args: &SimArgs) -> u8 {
    // A named controller is watched through its rule file. What cannot be
    // found at the start is a usage error: a typo must not poll forever.
    let rules = match resolve(&args.controller) {
        Ok(resolved) => resolved.rules,
        Err(_) if Path::new(&args.controller).is_file() => Some(PathBuf::from(&args.controller)),
        Err(code) => return code,
    };
    if let Some(missing) = args.scenarios.iter().find(|p| !p.is_file()) {
        fail!("cannot watch `{}`: no such file", missing.display());
        return super::super::USAGE;
    }
    let Some(rules) = rules else {
        fail!(
            "`{}` is built in: there is no rule file to watch",
            args.controller
        );
        return super::super::USAGE;
    };
    let mut files = vec![rules.clone()];
    files.extend(args.scenarios.iter().cloned());
    let mut controller: Option<SimController> = None;
    let mut scenarios: Option<Vec<Scenario>> = None;
    let mut seen: Option<Vec<Option<Vec<u8>>>> = None;
    let mut round = 0usize;
    let mut last_good: Option<Vec<Summary>> = None;
    loop {
        let mut now = contents(&files);
        if seen.as_ref() == Some(&now) {
            std::thread::sleep(POLL);
            continue;
        }
        // Settle: read again until two reads agree, so a half-written file is not run.
        loop {
            std::thread::sleep(SETTLE);
            let again = contents(&files);
            if again == now {
                break;
            }
            now = again;
        }
        let changed = |k: usize| seen.as_ref().is_none_or(|s| s[k] != now[k]);
        round += 1;
        if round > 1 {
            let names: Vec<String> = (0..files.len())
                .filter(|&k| changed(k))
                .map(|k| files[k].display().to_string())
                .collect();
            errln!(
                "\n[watch] {}: {} changed, reloading (round {round})",
                clock(),
                names.join(", ")
            );
        }
        // Run again only when something new loaded: a broken edit changes nothing.
        let mut fresh = false;
        if changed(0) {
            match load_controller(&args.controller) {
                Ok(loaded) => {
                    (controller, fresh) = (Some(loaded), true);
                    lint_notice(&rules);
                }
                Err(_) if controller.is_some() => errln!(
                    "[watch] {} has errors: keeping the last good controller",
                    rules.display()
                ),
                Err(_) => errln!(
                    "[watch] {} has errors: waiting for a good version",
                    rules.display()
                ),
            }
        }
        if (1..files.len()).any(changed) {
            match load_scenarios(&args.scenarios) {
                Ok(loaded) => (scenarios, fresh) = (Some(loaded), true),
                Err(_) if scenarios.is_some() => {
                    errln!("[watch] a scenario has errors: keeping the last good scenarios")
                }
                Err(_) => errln!("[watch] a scenario has errors: waiting for a good version"),
            }
        }
        seen = Some(now);
        if let (true, Some(controller), Some(scenarios)) = (fresh, &controller, &scenarios)
            && let Ok(summaries) = simulate_and_summarise(args, scenarios, controller)
        {
            if let Some(before) = &last_good {
                for line in changes(before, &summaries) {
                    errln!("{line}");
                }
            }
            last_good = Some(summaries);
        }
        errln!(
            "[watch] watching {} and {} scenario file(s) for changes (Ctrl-C stops)",
            rules.display(),
            args.scenarios.len()
        );
    }
}

/// The time of day in UTC, `HH:MM:SS UTC`, for each round's heading.
fn clock() -> String {
    let seconds = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let day = seconds % 86_400;
    format!(
        "{:02}:{:02}:{:02} UTC",
        day / 3600,
        day % 3600 / 60,
        day % 60
    )
}

/// The lint findings of a rule file that loaded: a count, and the first few.
fn lint_notice(rules: &Path) {
    let Ok(text) = std::fs::read_to_string(rules) else {
        return;
    };
    let source = crate::source::SourceFile::new(rules.display().to_string(), text);
    let findings = crate::frontend::lint_file(&source, &crate::lint::Options::default());
    if findings.is_empty() {
        errln!("[watch] lint: no findings");
        return;
    }
    errln!(
        "[watch] lint: {} finding(s) (`bbfm lint {}` shows them all)",
        findings.len(),
        rules.display()
    );
    for finding in findings.iter().take(5) {
        let (line, column) = source.line_col(finding.span.start);
        errln!(
            "  {}:{line}:{column}: {} {}",
            source.name,
            finding.code,
            finding.message
        );
    }
}

/// Per scenario, what changed since the last good round: the success rate
/// and the mean time, distance and clearance.
fn changes(before: &[Summary], after: &[Summary]) -> Vec<String> {
    let mut lines = vec!["[watch] since the last good round:".to_string()];
    for now in after {
        let Some(then) = before.iter().find(|b| b.scenario == now.scenario) else {
            lines.push(format!("  {}: new", now.scenario));
            continue;
        };
        let delta = |a: f64, b: f64| {
            let d = b - a;
            if d.abs() < 1e-9 {
                "unchanged".to_string()
            } else {
                format!("{a:.2} -> {b:.2} ({d:+.2})")
            }
        };
        lines.push(format!(
            "  {}: success {:.0} % -> {:.0} %, time {}, distance {}, min clearance {}",
            now.scenario,
            100.0 * then.success_rate,
            100.0 * now.success_rate,
            delta(then.time_s.mean, now.time_s.mean),
            delta(then.distance_m.mean, now.distance_m.mean),
            delta(then.min_clearance_m.mean, now.min_clearance_m.mean)
        ));
    }
    lines
}
