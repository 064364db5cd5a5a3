//! The front end as one call: text -> syntax -> IR -> check -> tables.
//!
//! Every stage runs even when an earlier one found errors, so that all the
//! diagnostics of a file come out in one run; tables are only built from an
//! IR without errors.

use crate::check::check;
use crate::compile::{Tables, compile};
use crate::diagnostic::{self, Diagnostic, Problem, Severity};
use crate::ir::{Controller, lower};
use crate::source::{SourceFile, Span};
use crate::syntax::parse;

pub mod import;

/// What the front end made of a file.
#[derive(Debug)]
pub struct Analysis {
    pub controller: Controller,
    /// Sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl Analysis {
    pub fn has_errors(&self) -> bool {
        diagnostic::has_errors(&self.diagnostics)
    }
}

/// At most this many diagnostics are reported per file.
pub const MAX_DIAGNOSTICS: usize = 500;

/// The languages a controller file can be written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Bbfm,
    /// fuzzylite's FLL, read by `interchange::fll`.
    Fll,
    /// MATLAB's Fuzzy Logic Toolbox `.fis`, read by `interchange::fis`.
    Fis,
    /// IEC 61131-7 FCL (and fuzzylite's and jFuzzyLogic's), read by `interchange::fcl`.
    Fcl,
}

impl Format {
    pub const ALL: [Format; 4] = [Format::Bbfm, Format::Fll, Format::Fis, Format::Fcl];

    /// The format a file name's extension says (`.fll`, `.fis`, `.fcl`); bbfm otherwise.
    pub fn of(name: &str) -> Format {
        let lower = name.to_ascii_lowercase();
        Format::ALL
            .into_iter()
            .skip(1)
            .find(|f| lower.ends_with(&format!(".{}", f.name())))
            .unwrap_or(Format::Bbfm)
    }

    /// The name `--from` takes.
    pub fn name(self) -> &'static str {
        match self {
            Format::Bbfm => "bbfm",
            Format::Fll => "fll",
            Format::Fis => "fis",
            Format::Fcl => "fcl",
        }
    }

    pub fn from_name(name: &str) -> Option<Format> {
        Format::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// Parses, lowers and checks a file, collecting every diagnostic.
pub fn analyse(source: &SourceFile) -> Analysis {
    analyse_as(source, Format::Bbfm)
}

/// `analyse` for a file in `format`.
pub fn analyse_as(source: &SourceFile, format: Format) -> Analysis {
    let (controller, mut diagnostics) = match format {
        Format::Bbfm => {
            let (file, mut diagnostics) = parse(&source.text);
            let (controller, names) = lower(&file);
            diagnostics.extend(names);
            (controller, diagnostics)
        }
        Format::Fll => crate::interchange::fll::import(&source.text),
        Format::Fis => crate::interchange::fis::import(&source.text),
        Format::Fcl => crate::interchange::fcl::import(&source.text),
    };
    diagnostics.extend(check(&controller));
    // A file that is fine but decides nothing: a warning here (after errors,
    // which explain it, nothing), an error where a controller is run.
    if !diagnostic::has_errors(&diagnostics)
        && let Some(missing) = crate::check::not_a_controller(&controller)
    {
        let mut warning = Problem::NotAController { missing }.at(Span::new(0, 0));
        warning.severity = Severity::Warning;
        diagnostics.push(warning);
    }
    diagnostic::sort(&mut diagnostics);
    // A file of 100,000 broken lines needs no 100,000 messages.
    if diagnostics.len() > MAX_DIAGNOSTICS {
        let hidden = diagnostics.len() - MAX_DIAGNOSTICS;
        diagnostics.truncate(MAX_DIAGNOSTICS);
        if let Some(last) = diagnostics.last_mut() {
            last.message
                .push_str(&format!(" (and {hidden} more errors not shown)"));
        }
    }
    Analysis {
        controller,
        diagnostics,
    }
}

/// Whether the IR is whole enough to compile for the linter despite errors:
/// syntax and name errors drop the broken pieces and leave a consistent IR,
/// but bad numbers or a missing output step do not.
pub fn lintable(analysis: &Analysis) -> bool {
    analysis
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .all(|d| !d.code.starts_with("E02") && d.code != "E0119")
}

/// Tables for the linter: built when `lintable` holds.
pub fn compile_for_lint(analysis: &Analysis) -> Option<Tables> {
    lintable(analysis).then(|| compile(&analysis.controller))
}

/// The checked IR and its tables, or every diagnostic if there is an error.
pub fn build(source: &SourceFile) -> Result<(Controller, Tables), Vec<Diagnostic>> {
    build_as(source, Format::Bbfm)
}

/// `build` for a file in `format`.
/// `build_as` of the FCL function block named `block` among a file's several.
pub fn build_fcl_block(
    source: &SourceFile,
    block: &str,
) -> Result<(Controller, Tables), Vec<Diagnostic>> {
    let (controller, mut diagnostics) =
        crate::interchange::fcl::import_block(&source.text, Some(block));
    diagnostics.extend(check(&controller));
    if diagnostics.iter().any(Diagnostic::is_error) {
        return Err(diagnostics);
    }
    let tables = compile(&controller);
    Ok((controller, tables))
}

pub fn build_as(
    source: &SourceFile,
    format: Format,
) -> Result<(Controller, Tables), Vec<Diagnostic>> {
    let analysis = analyse_as(source, format);
    if analysis.has_errors() {
        return Err(analysis.diagnostics);
    }
    let tables = compile(&analysis.controller);
    Ok((analysis.controller, tables))
}

/// Front-end diagnostics and lint findings of one file.
pub fn lint_file(source: &SourceFile, options: &crate::lint::Options) -> Vec<Diagnostic> {
    let analysis = analyse_as(source, Format::of(&source.name));
    // Errors first: they explain many warnings, which are left out (`lint::without_explained`).
    let (mut diagnostics, front_end_warnings): (Vec<Diagnostic>, Vec<Diagnostic>) = analysis
        .diagnostics
        .iter()
        .cloned()
        .partition(Diagnostic::is_error);
    let mut findings = front_end_warnings;
    if let Some(tables) = compile_for_lint(&analysis) {
        let found = crate::lint::lint(&analysis.controller, &tables, options);
        findings.extend(crate::lint::without_explained(
            &analysis.controller,
            &diagnostics,
            found,
        ));
    }
    diagnostic::sort(&mut diagnostics);
    diagnostic::sort(&mut findings);
    diagnostics.extend(findings);
    diagnostics
}
