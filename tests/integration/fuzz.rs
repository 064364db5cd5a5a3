//! `bbfm-fuzz`: the regression fixtures of every crash it found replay within
//! the limits, and a short fuzz run of every target finds nothing.

use super::common::root;
use std::process::Command;

/// Debug builds run cases ten to twenty times slower than the release build
/// the 1 s limit is meant for (the 3,000-row fixtures take 2-5 s of CPU here,
/// several times that in wall time on a busy machine); the limit here still
/// catches a stall.
const DEBUG_CASE_SECONDS: &str = "60";

/// Cases per target of the short run: enough to mutate every target's seeds
/// through each of its token kinds a few times; the campaign (`bbfm-fuzz
/// --seconds`, BENCHMARKS.md) is where millions run.
const SHORT_RUN_CASES: &str = "100";

fn fuzz(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_bbfm-fuzz"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("bbfm-fuzz runs")
}

#[test]
fn every_crash_fixture_replays_within_the_limits() {
    let folder = root().join("tests/data/crashes");
    let mut files: Vec<String> = std::fs::read_dir(&folder)
        .expect("tests/data/crashes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x != "md" && x != "txt"))
        .map(|p| p.display().to_string())
        .collect();
    files.sort();
    assert!(files.len() >= 15, "{files:?}");
    let mut args = vec!["--case-seconds", DEBUG_CASE_SECONDS, "--replay"];
    args.extend(files.iter().map(String::as_str));
    let out = fuzz(&args);
    let report = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{report}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        report.lines().filter(|l| l.contains(": ok (")).count(),
        files.len()
    );
}

#[test]
fn a_short_fuzz_run_of_every_target_finds_nothing() {
    let crashes = std::env::temp_dir().join(format!("bbfm-fuzz-test-{}", std::process::id()));
    let out = fuzz(&[
        "--cases",
        SHORT_RUN_CASES,
        "--target",
        "all",
        "--seed",
        "1",
        "--max-seed-bytes",
        "8192",
        "--case-seconds",
        DEBUG_CASE_SECONDS,
        "--known",
        "tests/data/crashes/known.txt",
        "--crashes",
        crashes.to_str().expect("utf-8 path"),
    ]);
    let table = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{table}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for target in [
        "bbfm", "fll", "fis", "fcl", "scenario", "map-yaml", "map-pgm", "csv", "fld",
    ] {
        let row = table
            .lines()
            .find(|l| l.split_whitespace().next() == Some(target))
            .unwrap_or_else(|| panic!("no row for {target}: {table}"));
        let columns: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(columns[1], SHORT_RUN_CASES, "{row}");
        assert_eq!(columns[columns.len() - 2], "0", "findings: {row}");
    }
}
