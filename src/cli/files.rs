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

/// Why a file's text could not be had.
#[derive(Debug)]
pub enum ReadFailure {
    /// Not a regular file, too large, or an I/O error: the message says which.
    Unreadable(String),
    /// Not UTF-8: a diagnostic at the first bad byte, in the file read lossily.
    NotUtf8(SourceFile, Vec<Diagnostic>),
}

/// A file's text, or why it could not be had (nothing printed; the Python
/// package reads files through this too). A UTF-8 byte order mark is dropped.
pub fn read_text(path: &Path) -> Result<SourceFile, ReadFailure> {
    let name = path.display().to_string();
    // Only regular files of sane size: /dev/zero or a FIFO must not hang the run.
    match std::fs::metadata(path) {
        Ok(meta) if !meta.is_file() => {
            return Err(ReadFailure::Unreadable(format!(
                "cannot read `{name}`: not a regular file"
            )));
        }
        Ok(meta) if meta.len() > MAX_FILE_BYTES => {
            return Err(ReadFailure::Unreadable(format!(
                "cannot read `{name}`: {} bytes, more than the {MAX_FILE_BYTES} bbfm reads",
                meta.len()
            )));
        }
        _ => {}
    }
    let mut bytes = std::fs::read(path)
        .map_err(|error| ReadFailure::Unreadable(format!("cannot read `{name}`: {error}")))?;
    if bytes.starts_with(&[0xEF, 0xBB, 0xBF]) {
        bytes.drain(..3);
    }
    match String::from_utf8(bytes) {
        Ok(text) => Ok(SourceFile::new(name, text)),
        Err(error) => {
            let at = error.utf8_error().valid_up_to();
            let lossy = String::from_utf8_lossy(error.as_bytes()).into_owned();
            let file = SourceFile::new(name, lossy);
            Err(ReadFailure::NotUtf8(
                file,
                vec![Problem::NotUtf8.at(Span::new(at, at + 1))],
            ))
        }
    }
}

/// A file's text, or the exit code after reporting why it could not be had.
/// A file that is not UTF-8 is reported as a diagnostic at its first bad byte.
pub fn read_source(path: &Path) -> Result<SourceFile, u8> {
    read_text(path).map_err(|failure| match failure {
        ReadFailure::Unreadable(message) => {
            fail!("{message}");
            USAGE
        }
        ReadFailure::NotUtf8(file, diagnostics) => {
            report(&file, &diagnostics);
            INPUT_ERRORS
        }
    })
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

/// Why a controller could not be loaded.
#[derive(Debug)]
pub enum LoadFailure {
    /// Not a regular file, too large, or an I/O error: the message says which.
    Unreadable(String),
    /// A fusion or profile that does not apply: the message says why.
    Usage(String),
    /// The file's diagnostics (errors among them).
    Diagnostics(SourceFile, Vec<Diagnostic>),
}

impl From<ReadFailure> for LoadFailure {
    fn from(failure: ReadFailure) -> Self {
        match failure {
            ReadFailure::Unreadable(message) => LoadFailure::Unreadable(message),
            ReadFailure::NotUtf8(file, diagnostics) => LoadFailure::Diagnostics(file, diagnostics),
        }
    }
}

impl LoadFailure {
    /// Reports the failure and gives the exit code.
    fn report(self) -> u8 {
        match self {
            LoadFailure::Unreadable(message) | LoadFailure::Usage(message) => {
                fail!("{message}");
                USAGE
            }
            LoadFailure::Diagnostics(file, diagnostics) => {
                report(&file, &diagnostics);
                INPUT_ERRORS
            }
        }
    }
}

/// Reads, checks and compiles a rule file (any format `frontend` reads),
/// with another tool's conventions (`profile`) and the file's named fusion
/// `fusion` instead of its default; prints nothing.
pub fn load_controller(
    path: &Path,
    fusion: Option<&str>,
    profile: Option<Profile>,
) -> Result<(SourceFile, Controller, Tables), LoadFailure> {
    load_text(read_text(path)?, path, fusion, profile)
}

/// `load_controller` on a file's text already read (`path` names it in messages).
pub fn load_text(
    source: SourceFile,
    path: &Path,
    fusion: Option<&str>,
    profile: Option<Profile>,
) -> Result<(SourceFile, Controller, Tables), LoadFailure> {
    let format = crate::frontend::Format::of(&source.name);
    // An FCL file of several function blocks: `--fusion` names the block.
    let block = fusion.filter(|name| {
        format == crate::frontend::Format::Fcl && {
            let names = crate::interchange::fcl::block_names(&source.text);
            names.len() > 1 && names.iter().any(|n| n == name)
        }
    });
    let built = match block {
        Some(block) => crate::frontend::build_fcl_block(&source, block),
        None => crate::frontend::build_as(&source, format),
    };
    let fusion = if block.is_some() { None } else { fusion };
    let (mut controller, mut tables) = match built {
        Ok(built) => built,
        Err(diagnostics) => return Err(LoadFailure::Diagnostics(source, diagnostics)),
    };
    // `check` only warns; a command that runs the controller refuses it.
    if let Some(missing) = crate::check::not_a_controller(&controller) {
        let error = Problem::NotAController { missing }.at(Span::new(0, 0));
        return Err(LoadFailure::Diagnostics(source, vec![error]));
    }
    if let Some(profile) = profile {
        profile_applies(path, &controller, profile).map_err(LoadFailure::Usage)?;
        crate::interchange::profile::apply(profile, &mut controller);
        tables = crate::compile::compile(&controller);
    }
    if let Some(name) = fusion {
        controller
            .select_fusion(name)
            .map_err(|message| LoadFailure::Usage(format!("{}: {message}", path.display())))?;
        tables = crate::compile::compile(&controller);
    }
    Ok((source, controller, tables))
}

/// Reads, checks and compiles a rule file; reports and returns the exit code on failure.
pub fn load(path: &Path) -> Result<(SourceFile, Controller, Tables), u8> {
    load_controller(path, None, None).map_err(LoadFailure::report)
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
    if let Err(message) = profile_applies(path, controller, profile) {
        fail!("{message}");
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

/// Whether `profile` has conventions to change in `controller` (an imported
/// engine's aggregate fusion), or the message saying why not.
pub fn profile_applies(
    path: &Path,
    controller: &Controller,
    profile: Profile,
) -> Result<(), String> {
    if matches!(controller.fusion, crate::ir::Fusion::Aggregate { .. }) {
        return Ok(());
    }
    Err(format!(
        "{}: `--profile {}` sets the conventions of an imported engine (the aggregate fusion); this controller's fusion is {}",
        path.display(),
        profile.name(),
        controller.fusion.strategy()
    ))
}

/// `load`, with another tool's conventions (`profile`) and the file's named
/// fusion `fusion` instead of its default (an unknown name is a usage error
/// that lists the known ones).
pub fn load_with(
    path: &Path,
    fusion: Option<&str>,
    profile: Option<Profile>,
) -> Result<(SourceFile, Controller, Tables), u8> {
    load_controller(path, fusion, profile).map_err(LoadFailure::report)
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

/// Writes numbers as the shortest text that reads back to the same bits
/// (`bbfm eval --csv`: its output must equal a batch decided elsewhere bit
/// for bit): `0.1`, `4` (not `4.0`), `1e-7`, `NaN`, `inf`.
pub struct ExactWriter {
    buffer: zmij::Buffer,
}

impl ExactWriter {
    pub fn new() -> ExactWriter {
        ExactWriter {
            buffer: zmij::Buffer::new(),
        }
    }

    pub fn write(&mut self, out: &mut Vec<u8>, value: f64) {
        if !value.is_finite() {
            let text = if value.is_nan() {
                "NaN"
            } else if value > 0.0 {
                "inf"
            } else {
                "-inf"
            };
            out.extend_from_slice(text.as_bytes());
            return;
        }
        let text = self.buffer.format_finite(value);
        out.extend_from_slice(text.strip_suffix(".0").unwrap_or(text).as_bytes());
    }
}

impl Default for ExactWriter {
    fn default() -> Self {
        ExactWriter::new()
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

#[cfg(test)]
mod tests {
    use super::ExactWriter;

    #[test]
    fn exact_numbers_read_back_to_the_same_bits() {
        let mut writer = ExactWriter::new();
        let mut noise = crate::rng::Noise::new(3);
        let mut values = vec![0.0, -0.0, 4.0, 0.1, 1e-7, -2.5e300, f64::MIN_POSITIVE, 1e21];
        values.extend((0..1000).map(|_| (noise.uniform() - 0.5) * 10f64.powi(7)));
        for value in values {
            let mut out = Vec::new();
            writer.write(&mut out, value);
            let text = String::from_utf8(out).expect("ascii");
            let back: f64 = text.parse().expect("a number");
            assert_eq!(back.to_bits(), value.to_bits(), "{value} written as {text}");
            assert!(!text.ends_with(".0"), "{text}");
        }
        let mut out = Vec::new();
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 4.0, 1e-7] {
            writer.write(&mut out, value);
            out.push(b' ');
        }
        assert_eq!(
            String::from_utf8(out).expect("ascii"),
            "NaN inf -inf 4 1e-7 "
        );
    }
}
