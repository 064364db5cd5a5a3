//! The seed corpus: the repository's own files of each kind (rules/,
//! tests/data/, scenarios/, examples/), plus FLL and FCL written by bbfm's
//! exporters from the rule files and a `.fld` table made from the CSV.

use super::targets::Target;
use crate::frontend::build;
use crate::interchange::{fcl, fll};
use crate::source::SourceFile;
use std::path::{Path, PathBuf};

/// The folders searched (recursively) for seeds of every kind.
const FOLDERS: &[&str] = &["rules", "tests/data", "scenarios", "examples"];

fn files_under(folder: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            files_under(&path, out);
        } else {
            out.push(path);
        }
    }
}

/// Every seed of `target` under `root`, at most `max_bytes` each.
pub fn seeds(root: &Path, target: Target, max_bytes: usize) -> Vec<Vec<u8>> {
    let mut paths = Vec::new();
    for folder in FOLDERS {
        files_under(&root.join(folder), &mut paths);
    }
    let read = |path: &PathBuf| std::fs::read(path).ok().filter(|b| b.len() <= max_bytes);
    let of_kind = |t: Target| -> Vec<Vec<u8>> {
        paths
            .iter()
            .filter(|p| Target::of_path(p) == Some(t))
            .filter_map(read)
            .collect()
    };
    let mut seeds = of_kind(target);
    match target {
        Target::Fll | Target::Fcl => {
            for text in of_kind(Target::Bbfm) {
                let source = SourceFile::new("seed", String::from_utf8_lossy(&text).into_owned());
                if let Ok((controller, _)) = build(&source) {
                    let written = match target {
                        Target::Fll => fll::write(&controller).ok(),
                        _ => fcl::write(&controller).ok(),
                    };
                    seeds.extend(written.map(String::into_bytes));
                }
            }
        }
        Target::Fld => {
            for csv in of_kind(Target::Csv) {
                let text = String::from_utf8_lossy(&csv).replace(',', " ");
                let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
                // fuzzylite's layout: the outputs beside the inputs.
                if let Some(header) = lines.iter_mut().find(|l| !l.starts_with('#')) {
                    header.push_str(" u omega");
                }
                let body: Vec<String> = lines
                    .into_iter()
                    .map(|l| {
                        if l.trim().is_empty() || l.starts_with('#') || l.contains('u') {
                            l
                        } else {
                            format!("{l} 0.5 nan")
                        }
                    })
                    .collect();
                seeds.push(body.join("\n").into_bytes());
            }
        }
        _ => {}
    }
    seeds
}
