//! Reading rule files into the front end, with errors rendered for the user.

use super::{INPUT_ERRORS, USAGE};
use crate::compile::Tables;
use crate::diagnostic::{Diagnostic, Problem};
use crate::interchange::profile::Profile;
use crate::ir::Controller;
use crate::render::{render, summary};
use crate::source::{SourceFile, Span};
use std::path::{Path, PathBuf};

/// The largest input file bbfm reads.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// A file's text, or the exit code after reporting why it could not be had.
/// A file that is not UTF-8 is reported as a diagnostic at its first bad byte.
pub fn read_source(path: &Path) -> Result<SourceFile, u8> {
    let name = path.display().to_string();
    // Only regular files of sane size: /dev/zero or a FIFO must not hang the run.
    match std::fs::metadata(path) {
        Ok(meta) if !meta.is_file() => {
            fail!("cannot read `{name}`: not a regular file");
            return Err(USAGE);
        }
        Ok(meta) if meta.len() > MAX_FILE_BYTES => {
            fail!(
                "cannot read `{name}`: {} bytes, more than the {MAX_FILE_BYTES} bbfm reads",
                meta.len()
            );
            return Err(USAGE);
        }
        _ => {}
    }
    let mut bytes = std::fs::read(path).map_err(|error| {
        fail!("cannot read `{name}`: {error}");
        USAGE
    })?;
    // A UTF-8 byte order mark is not part of the text.
    if bytes.starts_with(&[0xEF, 0xBB, 0xBF]) {
        bytes.drain(..3);
    }
    match String::from_utf8(bytes) {
        Ok(text) => Ok(SourceFile::new(name, text)),
        Err(error) => {
            let at = error.utf8_error().valid_up_to();
            let lossy = String::from_utf8_lossy(error.as_bytes()).into_owned();
            let file = SourceFile::new(name, lossy);
            report(&file, &[Problem::NotUtf8.at(Span::new(at, at + 1))]);
            Err(INPUT_ERRORS)
        }
    }
}

/// Prints diagnostics and their summary to stderr.
pub fn report(file: &SourceFile, diagnostics: &[Diagnostic]) {
    if diagnostics.is_empty() {
        return;
    }
    err!("{}", render(file, diagnostics));
    if let Some(line) = summary(file, diagnostics) {
        errln!("{line}");
    }
}

/// Reads, checks and compiles a rule file; reports and returns the exit code on failure.
pub fn load(path: &Path) -> Result<(SourceFile, Controller, Tables), u8> {
    load_block(path, None)
}

/// `load`, of the FCL function block `block` where one is named.
fn load_block(path: &Path, block: Option<&str>) -> Result<(SourceFile, Controller, Tables), u8> {
    let source = read_source(path)?;
    let built = match block {
        Some(block) => crate::frontend::build_fcl_block(&source, block),
        None => crate::frontend::build_as(&source, crate::frontend::Format::of(&source.name)),
    };
    match built {
        // `check` only warns; a command that runs the controller refuses it.
        Ok((controller, tables)) => match crate::check::not_a_controller(&controller) {
            Some(missing) => {
                let error = Problem::NotAController { missing }.at(Span::new(0, 0));
                report(&source, &[error]);
                Err(INPUT_ERRORS)
            }
            None => Ok((source, controller, tables)),
        },
        Err(diagnostics) => {
            report(&source, &diagnostics);
            Err(INPUT_ERRORS)
        }
    }
}

/// `--tolerance T`: a number of at least 0.
pub fn parse_tolerance(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(v) if v >= 0.0 => Ok(v),
        _ => Err(format!("`{text}` is not a number of at least 0")),
    }
}

/// `--profile NAME`: another tool's conventions for an imported engine.
pub fn parse_profile(name: &str) -> Result<Profile, String> {
    Profile::from_name(name).ok_or_else(|| {
        format!("`{name}` is not a profile (fuzzylite, pyfuzzylite, matlab or jfuzzylogic)")
    })
}

/// Applies `profile` to an imported engine; a controller without the
/// aggregate fusion has no conventions to change, which is a usage error.
pub fn apply_profile(path: &Path, controller: &mut Controller, profile: Profile) -> Result<(), u8> {
    if !matches!(controller.fusion, crate::ir::Fusion::Aggregate { .. }) {
        fail!(
            "{}: `--profile {}` sets the conventions of an imported engine (the aggregate fusion); this controller's fusion is {}",
            path.display(),
            profile.name(),
            controller.fusion.strategy()
        );
        return Err(USAGE);
    }
    // jFuzzyLogic's universes come from the file's text (what it drops).
    if profile == Profile::Jfuzzylogic
        && crate::frontend::Format::of(&path.display().to_string()) == crate::frontend::Format::Fcl
        && let Ok(text) = std::fs::read_to_string(path)
    {
        let universes = crate::interchange::fcl::jfuzzylogic_universes(&text, controller);
        crate::interchange::profile::apply_universes(controller, &universes);
    }
    crate::interchange::profile::apply(profile, controller);
    Ok(())
}

/// `load`, with another tool's conventions (`profile`) and the file's named
/// fusion `fusion` instead of its default (an unknown name is a usage error
/// that lists the known ones).
pub fn load_with(
    path: &Path,
    fusion: Option<&str>,
    profile: Option<Profile>,
) -> Result<(SourceFile, Controller, Tables), u8> {
    // An FCL file of several function blocks: `--fusion` names the block.
    let block = fusion.filter(|name| {
        crate::frontend::Format::of(&path.display().to_string()) == crate::frontend::Format::Fcl
            && std::fs::read_to_string(path).is_ok_and(|text| {
                let names = crate::interchange::fcl::block_names(&text);
                names.len() > 1 && names.iter().any(|n| n == name)
            })
    });
    let (source, mut controller, mut tables) = load_block(path, block)?;
    let fusion = if block.is_some() { None } else { fusion };
    if let Some(profile) = profile {
        apply_profile(path, &mut controller, profile)?;
        tables = crate::compile::compile(&controller);
    }
    let Some(name) = fusion else {
        return Ok((source, controller, tables));
    };
    match controller.select_fusion(name) {
        Ok(()) => {
            let tables = crate::compile::compile(&controller);
            Ok((source, controller, tables))
        }
        Err(message) => {
            fail!("{}: {message}", path.display());
            Err(USAGE)
        }
    }
}

/// A value for text output: at most 10 decimals, trailing zeros trimmed.
pub fn format_value(value: f64) -> String {
    let text = format!("{value:.10}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match text {
        "-0" => "0".to_string(),
        other => other.to_string(),
    }
}

/// Every `*.toml` file directly in `folder`, sorted: the scenarios of a world
/// folder (`scenarios/`, a generated set).
pub fn toml_files_in(folder: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(folder)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
        .collect();
    found.sort();
    Ok(found)
}
