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
use super::{SimArgs, load_controller, load_scenarios, simulate_and_print};
use crate::sim::scenario::Scenario;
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
            errln!("\n[watch] change seen, reloading (round {round})");
        }
        // Run again only when something new loaded: a broken edit changes nothing.
        let mut fresh = false;
        if changed(0) {
            match load_controller(&args.controller) {
                Ok(loaded) => (controller, fresh) = (Some(loaded), true),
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
        if let (true, Some(controller), Some(scenarios)) = (fresh, &controller, &scenarios) {
            simulate_and_print(args, scenarios, controller);
        }
        errln!(
            "[watch] watching {} and {} scenario file(s) for changes (Ctrl-C stops)",
            rules.display(),
            args.scenarios.len()
        );
    }
}
