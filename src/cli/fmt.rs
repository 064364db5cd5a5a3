//! `bbfm fmt [--check] FILE|DIR...`: rewrites rule files in the canonical
//! layout (`crate::format`), or with `--check` says which would change.
//! A file is formatted only when it parses, and only when the IR of the
//! result (and the list of its diagnostics) equals the original's.

use super::files::{read_source, report};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::frontend::{Format, analyse};
use crate::source::SourceFile;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct FmtArgs {
    /// Rule files (.bbfm), or folders: every .bbfm file in them, recursively
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Change nothing; print a diff of each file that is not formatted and exit 1
    #[arg(long)]
    check: bool,
}

/// What happened to one file.
enum Outcome {
    Formatted,
    Changed,
    /// Has syntax errors: left as it is.
    Skipped,
}

pub fn run(args: &FmtArgs) -> u8 {
    let files = match rule_files(&args.files) {
        Ok(files) => files,
        Err(code) => return code,
    };
    let mut code = OK;
    let (mut changed, mut skipped) = (0, 0);
    for path in &files {
        let source = match read_source(path) {
            Ok(source) => source,
            Err(c) => {
                code = code.max(c);
                continue;
            }
        };
        match format_one(&source, path, args.check) {
            Ok(Outcome::Formatted) => {}
            Ok(Outcome::Changed) => changed += 1,
            Ok(Outcome::Skipped) => skipped += 1,
            Err(c) => code = code.max(c),
        }
    }
    let verb = if args.check {
        "would reformat"
    } else {
        "reformatted"
    };
    outln!(
        "{} file(s): {changed} {verb}, {skipped} left as they are (syntax errors)",
        files.len()
    );
    if args.check && changed > 0 {
        code = code.max(INPUT_ERRORS);
    }
    code
}

fn format_one(source: &SourceFile, path: &Path, check: bool) -> Result<Outcome, u8> {
    let (_, syntax) = crate::syntax::parse(&source.text);
    if crate::diagnostic::has_errors(&syntax) {
        report(source, &syntax);
        errln!(
            "{}: not formatted: fix its syntax errors first",
            source.name
        );
        return Ok(Outcome::Skipped);
    }
    let formatted = crate::format::format(&source.text);
    if formatted == source.text {
        return Ok(Outcome::Formatted);
    }
    if let Err(difference) = same_meaning(source, &formatted) {
        fail!(
            "{}: the formatted text would {difference}; the file is left as it is (a bug in `bbfm fmt`: please report it)",
            source.name
        );
        return Err(INPUT_ERRORS);
    }
    if check {
        let diff = similar::TextDiff::from_lines(source.text.as_str(), formatted.as_str());
        out!(
            "{}",
            diff.unified_diff()
                .context_radius(2)
                .header(&source.name, &format!("{} (formatted)", source.name))
        );
        return Ok(Outcome::Changed);
    }
    if let Err(error) = std::fs::write(path, &formatted) {
        fail!("cannot write {}: {error}", path.display());
        return Err(USAGE);
    }
    outln!("{}: formatted", source.name);
    Ok(Outcome::Changed)
}

/// Whether `formatted` means what the source means: the same IR and the
/// same diagnostics (by code and message; their places move).
fn same_meaning(source: &SourceFile, formatted: &str) -> Result<(), &'static str> {
    let before = analyse(source);
    let after = analyse(&SourceFile::new(source.name.clone(), formatted.to_string()));
    let ir = |a: &crate::frontend::Analysis| serde_json::to_value(&a.controller).ok();
    if ir(&before) != ir(&after) {
        return Err("change the controller (its IR differs)");
    }
    if said(&before) != said(&after) {
        return Err("change what `bbfm check` reports");
    }
    Ok(())
}

fn said(analysis: &crate::frontend::Analysis) -> Vec<(&'static str, &str)> {
    analysis
        .diagnostics
        .iter()
        .map(|d| (d.code, d.message.as_str()))
        .collect()
}

/// The files named, with folders expanded to their .bbfm files (sorted).
fn rule_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>, u8> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            if let Err(error) = collect(path, &mut files) {
                fail!("cannot read the folder {}: {error}", path.display());
                return Err(USAGE);
            }
        } else {
            files.push(path.clone());
        }
    }
    Ok(files)
}

fn collect(folder: &Path, files: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(folder)?
        .map(|entry| entry.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect(&path, files)?;
        } else if Format::of(&path.to_string_lossy()) == Format::Bbfm
            && path.extension().is_some_and(|e| e == "bbfm")
        {
            files.push(path);
        }
    }
    Ok(())
}
