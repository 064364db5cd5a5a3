//! `bbfm lint FILE... [--format text|json] [--deny warnings|CODE] [--allow CODE] [--warn CODE]
//! [--max-findings N]`
//! and `bbfm explain CODE`.

use super::files::{read_source, report};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::diagnostic::{Diagnostic, Severity};
use crate::lint::{self, Level, Options};
use crate::source::SourceFile;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct LintArgs {
    /// The rule files (or .fll, .fis, .fcl engines) to lint.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// `warnings` turns every warning into an error; a lint code or name denies that lint.
    #[arg(long, value_name = "warnings|CODE")]
    deny: Vec<String>,
    /// Silence a lint (code like L005 or name like coverage-gap).
    #[arg(long, value_name = "CODE")]
    allow: Vec<String>,
    /// Report a lint as a warning.
    #[arg(long, value_name = "CODE")]
    warn: Vec<String>,
    /// Findings shown per lint and file; the rest are counted in one note.
    #[arg(long, value_name = "N", default_value_t = lint::MAX_FINDINGS)]
    max_findings: usize,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Text,
    Json,
}

/// The options from the arguments, or a message naming the unknown lint.
fn options(args: &LintArgs) -> Result<Options, String> {
    Options::with_levels(&args.allow, &args.warn, &args.deny, Some(args.max_findings))
}

pub fn run(args: &LintArgs) -> u8 {
    let options = match options(args) {
        Ok(options) => options,
        Err(message) => {
            fail!("{message}");
            return USAGE;
        }
    };
    let mut code = OK;
    let mut json = Vec::new();
    for path in &args.files {
        let source = match read_source(path) {
            Ok(source) => source,
            Err(c) => {
                code = code.max(c);
                continue;
            }
        };
        let diagnostics = crate::frontend::lint_file(&source, &options);
        if diagnostics.iter().any(|d| d.severity == Severity::Error) {
            code = code.max(INPUT_ERRORS);
        }
        match args.format {
            Format::Text => {
                report(&source, &diagnostics);
                if diagnostics.is_empty() {
                    outln!("{}: no findings", source.name);
                }
            }
            Format::Json => json.push(file_json(&source, &diagnostics)),
        }
    }
    if args.format == Format::Json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&json).unwrap_or_default()
        );
    }
    code
}

fn file_json(source: &SourceFile, diagnostics: &[Diagnostic]) -> serde_json::Value {
    let items: Vec<serde_json::Value> = diagnostics
        .iter()
        .map(|d| {
            let (line, column) = source.line_col(d.span.start);
            let (end_line, end_column) = source.line_col(d.span.end);
            serde_json::json!({
                "severity": d.severity,
                "code": d.code,
                "name": d.name,
                "message": d.message,
                "label": d.label,
                "help": d.help,
                "notes": d.notes.iter().map(|(span, text)| {
                    let (line, column) = source.line_col(span.start);
                    serde_json::json!({ "message": text, "line": line, "column": column })
                }).collect::<Vec<_>>(),
                "line": line,
                "column": column,
                "end_line": end_line,
                "end_column": end_column,
            })
        })
        .collect();
    serde_json::json!({ "format_version": 1, "file": source.name, "diagnostics": items })
}

/// `bbfm explain CODE`: a lint's or an error code's documentation.
pub fn explain(code: &str) -> u8 {
    if let Some(lint) = lint::find(code) {
        let level = match lint.default {
            Level::Allow => "allowed",
            Level::Hint => "a hint",
            Level::Warn => "a warning",
            Level::Deny => "an error",
        };
        outln!(
            "{} {}: {}\n\nBy default {level}.\n\n{}",
            lint.code,
            lint.name,
            lint.summary,
            lint.doc
        );
        return OK;
    }
    if let Some(error) = crate::diagnostic::codes::find(code) {
        outln!(
            "{} {}: {}\n\n{}",
            error.code,
            error.name,
            error.summary,
            error.doc
        );
        return OK;
    }
    fail!("`{code}` is not a lint or error code or name; the lints are:");
    for lint in lint::LINTS {
        errln!("  {} {:<26} {}", lint.code, lint.name, lint.summary);
    }
    errln!("and the error codes:");
    for error in crate::diagnostic::codes::all() {
        errln!("  {} {:<38} {}", error.code, error.name, error.summary);
    }
    USAGE
}
