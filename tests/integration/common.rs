//! Helpers shared by the integration tests.

use bbfm::compile::Tables;
use bbfm::ir::Controller;
use bbfm::source::SourceFile;
use std::path::{Path, PathBuf};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A file of the repository as a `SourceFile` named by its relative path.
pub fn source(relative: &str) -> SourceFile {
    let text = std::fs::read_to_string(root().join(relative))
        .unwrap_or_else(|e| panic!("{relative}: {e}"));
    SourceFile::new(relative, text)
}

/// A rule file of the repository, checked and compiled; panics with the diagnostics if it has errors.
pub fn build(relative: &str) -> (Controller, Tables) {
    let file = source(relative);
    bbfm::frontend::build(&file).unwrap_or_else(|d| panic!("{}", bbfm::render::render(&file, &d)))
}

/// `path` relative to the repository root, with `/` separators.
pub fn relative(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap_or(path)
        .to_string_lossy()
        .replace('\\', "/")
}

/// Every file under `dir` (relative to the root) with the extension, sorted.
pub fn files_with_extension(dir: &str, extension: &str) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![root().join(dir)];
    while let Some(dir) = pending.pop() {
        for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.expect("directory entry").path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == extension) {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

/// A small deterministic generator (SplitMix64), so tests need no seed handling.
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi]`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Runs the `bbfm` binary from the repository root and waits for it.
pub fn bbfm(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the bbfm binary runs")
}

/// The extended controller's text with its medium-clearance speed cap
/// (`param slow_u`) set to `value`, whatever the file's own value: an edit
/// whose effect replay tests can name (guard rule 3).
pub fn extended_controller_with_slow_u(value: f64) -> String {
    let rules = std::fs::read_to_string(root().join("rules/bbfm-plus.bbfm")).expect("rules");
    let edited: String = rules
        .lines()
        .map(|line| match line.strip_prefix("param slow_u = ") {
            Some(rest) => format!(
                "param slow_u = {value} {}",
                rest.split_once(' ').map_or("", |(_, range)| range)
            ),
            None => line.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_ne!(edited, rules.trim_end(), "the edit changed nothing");
    edited
}

/// Each run of a `bbfm sim --json` document as (outcome, time, distance), the
/// numbers as written: what two ways of running the same worlds must share
/// bit for bit.
pub fn sim_outcomes(json: &[u8]) -> Vec<(String, String, String)> {
    let value = serde_json::from_slice::<serde_json::Value>(json).expect("sim --json");
    value["runs"]
        .as_array()
        .expect("runs")
        .iter()
        .map(|r| {
            (
                r["outcome"].to_string(),
                r["time_s"].to_string(),
                r["distance_m"].to_string(),
            )
        })
        .collect()
}
