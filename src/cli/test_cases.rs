//! `bbfm test FILE... [--update] [--tolerance T]`: the golden decision cases
//! kept beside a rule file (`NAME.cases.csv`), decided again; each changed
//! case is shown with the rules that fired, and a change exits 1, as insta
//! does for the project's own tests. `--update` writes the decisions.

use super::files::{format_value, load, parse_tolerance, read_source, report};
use super::table_input::{Layout, fields, is_blank_or_comment};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::compile::Tables;
use crate::diagnostic::{Diagnostic, Problem};
use crate::engine::Engine;
use crate::inspect::cases::{self, Case};
use crate::inspect::rules;
use crate::source::{SourceFile, Span};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct TestArgs {
    /// The rule files (or .fll, .fis, .fcl files); each one's cases are NAME.cases.csv beside it.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Write the current decisions as the expected ones (a new file: one case per rule).
    #[arg(long)]
    update: bool,
    /// Decisions closer than this to the expected value pass.
    #[arg(long, value_name = "T", default_value_t = 1e-9, value_parser = parse_tolerance)]
    tolerance: f64,
}

/// `rules/bbfm.bbfm` -> `rules/bbfm.cases.csv`.
pub fn cases_path(file: &Path) -> PathBuf {
    file.with_extension("cases.csv")
}

pub fn run(args: &TestArgs) -> u8 {
    let mut worst = OK;
    for file in &args.files {
        worst = worst.max(test_one(file, args));
    }
    worst
}

fn test_one(file: &Path, args: &TestArgs) -> u8 {
    let (_, _, tables) = match load(file) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let path = cases_path(file);
    let existing = if path.exists() {
        let source = match read_source(&path) {
            Ok(source) => source,
            Err(code) => return code,
        };
        match parse(&source, &tables) {
            Ok(parsed) => Some((source, parsed)),
            Err(diagnostics) => {
                report(&source, &diagnostics);
                return INPUT_ERRORS;
            }
        }
    } else {
        None
    };
    let mut engine = Engine::new(tables.clone());
    if args.update {
        let cases = match existing {
            Some((_, (cases, _))) => cases,
            None => cases::generate(&tables),
        };
        let (decisions, changed) = cases::run(&mut engine, &cases, args.tolerance);
        let about = format!(
            "Golden decisions of {}: `bbfm test` decides each case again and reports a change;\n`bbfm test {} --update` writes the current decisions. One case per rule at first:\nthe inputs its condition names at the peaks of their terms, the others mid-universe.",
            file.display(),
            file.display()
        );
        let text = cases::write(&tables, &about, &cases, &decisions);
        if let Err(error) = std::fs::write(&path, text) {
            fail!("cannot write `{}`: {error}", path.display());
            return USAGE;
        }
        outln!(
            "wrote {}: {} cases ({} changed)",
            path.display(),
            cases.len(),
            changed.len()
        );
        return OK;
    }
    let Some((source, (cases, lines))) = existing else {
        fail!(
            "{}: no cases file `{}`; `bbfm test {} --update` writes one",
            file.display(),
            path.display(),
            file.display()
        );
        return INPUT_ERRORS;
    };
    let (_, changed) = cases::run(&mut engine, &cases, args.tolerance);
    let texts = rules::all(&tables);
    let mut out = String::new();
    for change in &changed {
        let case = &cases[change.case];
        let _ = writeln!(
            out,
            "{}:{}: case `{}` changed",
            source.name,
            lines[change.case] + 1,
            case.name
        );
        let inputs: Vec<String> = tables
            .inputs
            .iter()
            .zip(&case.inputs)
            .map(|(i, v)| format!("{} = {}", i.name, format_value(*v)))
            .collect();
        let _ = writeln!(out, "  inputs: {}", inputs.join(", "));
        for &o in &change.outputs {
            let expected = case.expected[o].unwrap_or(f64::NAN);
            let _ = writeln!(
                out,
                "  {}: expected {}, got {}",
                tables.outputs[o].name,
                shown(expected),
                shown(change.decided[o])
            );
        }
        if let Ok(trace) = engine.decide_traced(&case.inputs) {
            let fired = rules::fired(&texts, &trace, &tables.priority);
            let _ = writeln!(
                out,
                "  rules that fired:{}",
                if fired.is_empty() { " none" } else { "" }
            );
            for f in fired.iter().take(6) {
                let inactive = if f.active {
                    ""
                } else {
                    " (behaviour inactive)"
                };
                let _ = writeln!(
                    out,
                    "    {} at {}{inactive}: {}",
                    f.rule.name(),
                    format_value((f.strength * 1e4).round() / 1e4),
                    f.rule.sentence()
                );
            }
            if fired.len() > 6 {
                let _ = writeln!(out, "    and {} more", fired.len() - 6);
            }
        }
    }
    let _ = writeln!(
        out,
        "{}: {} cases, {} changed",
        file.display(),
        cases.len(),
        changed.len()
    );
    if !changed.is_empty() {
        let _ = writeln!(
            out,
            "if the new decisions are right: bbfm test {} --update",
            file.display()
        );
    }
    out!("{out}");
    if changed.is_empty() { OK } else { INPUT_ERRORS }
}

fn shown(value: f64) -> String {
    if value.is_nan() {
        "NaN (nothing fired)".into()
    } else {
        format_value(value)
    }
}

/// The cases of a cases file and each one's line (0-based); every error of
/// the file at once. Columns: `case` (optional), every input, any outputs
/// (an output without a column is not checked).
fn parse(file: &SourceFile, tables: &Tables) -> Result<(Vec<Case>, Vec<usize>), Vec<Diagnostic>> {
    let inputs: Vec<String> = tables.inputs.iter().map(|i| i.name.clone()).collect();
    let outputs: Vec<String> = tables.outputs.iter().map(|o| o.name.clone()).collect();
    let mut diagnostics = Vec::new();
    let mut lines = (0..file.line_count()).filter(|&l| !is_blank_or_comment(file, l));
    let Some(header_line) = lines.next() else {
        return Err(vec![
            Problem::MissingColumns { names: inputs }.at(Span::new(0, 0)),
        ]);
    };
    #[derive(Clone, Copy, PartialEq)]
    enum Column {
        Name,
        Input(usize),
        Output(usize),
    }
    let header = fields(file, header_line, Layout::Csv);
    let mut columns: Vec<Option<Column>> = Vec::new();
    for (name, span) in &header {
        let column = if *name == "case" {
            Some(Column::Name)
        } else if let Some(i) = inputs.iter().position(|n| n == name) {
            Some(Column::Input(i))
        } else {
            outputs.iter().position(|n| n == name).map(Column::Output)
        };
        match column {
            Some(c) if columns.contains(&Some(c)) => {
                diagnostics.push(
                    Problem::Duplicate {
                        what: "column",
                        name: name.to_string(),
                    }
                    .at(*span),
                );
                columns.push(None);
            }
            Some(c) => columns.push(Some(c)),
            None => {
                let known = std::iter::once("case".to_string())
                    .chain(inputs.iter().cloned())
                    .chain(outputs.iter().cloned())
                    .collect();
                diagnostics.push(
                    Problem::UnknownColumn {
                        name: name.to_string(),
                        known,
                    }
                    .at(*span),
                );
                columns.push(None);
            }
        }
    }
    let missing: Vec<String> = (0..inputs.len())
        .filter(|&i| !columns.contains(&Some(Column::Input(i))))
        .map(|i| inputs[i].clone())
        .collect();
    if !missing.is_empty() {
        let range = file.line_range(header_line);
        diagnostics
            .push(Problem::MissingColumns { names: missing }.at(Span::new(range.start, range.end)));
    }
    let mut cases = Vec::new();
    let mut case_lines = Vec::new();
    for line in lines {
        let cells = fields(file, line, Layout::Csv);
        if cells.len() != header.len() {
            let range = file.line_range(line);
            diagnostics.push(
                Problem::RowWidth {
                    expected: header.len(),
                    found: cells.len(),
                }
                .at(Span::new(range.start, range.end)),
            );
            continue;
        }
        let mut case = Case {
            name: format!("line {}", line + 1),
            inputs: vec![f64::NAN; inputs.len()],
            expected: vec![None; outputs.len()],
        };
        for ((text, span), column) in cells.iter().zip(&columns) {
            let number = || text.parse::<f64>().ok();
            match column {
                Some(Column::Name) => case.name = text.to_string(),
                Some(Column::Input(i)) => match number().filter(|v| !v.is_nan()) {
                    Some(v) => case.inputs[*i] = v,
                    None => diagnostics.push(bad_value(&inputs[*i], text, *span)),
                },
                // An output may be NaN: nothing fired there.
                Some(Column::Output(o)) => match number() {
                    Some(v) => case.expected[*o] = Some(v),
                    None => diagnostics.push(bad_value(&outputs[*o], text, *span)),
                },
                None => {}
            }
        }
        cases.push(case);
        case_lines.push(line);
    }
    if diagnostics.is_empty() {
        Ok((cases, case_lines))
    } else {
        Err(diagnostics)
    }
}

fn bad_value(column: &str, text: &str, span: Span) -> Diagnostic {
    Problem::BadValue {
        column: column.to_string(),
        text: text.to_string(),
    }
    .at(span)
}
