//! Reading input vectors from a CSV file: a header of input names, then one
//! row of numbers per decision; or from fuzzylite's `.fld` layout: fields
//! separated by spaces, and output columns beside the inputs (their values,
//! a reference's outputs, are skipped). Every error of the file is reported
//! with its line and column, all in one run.

use crate::diagnostic::{Diagnostic, Problem};
use crate::source::{SourceFile, Span};

/// The rows of a CSV file as input vectors in the controller's input order.
pub struct InputTable {
    /// Column order of the file, as indices of the controller's inputs.
    pub columns: Vec<usize>,
    /// Each row in the controller's input order.
    pub rows: Vec<Vec<f64>>,
}

/// How the table is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Comma-separated; every column is an input.
    Csv,
    /// fuzzylite's `.fld`: whitespace-separated; output columns are skipped.
    Fld,
}

impl Layout {
    /// `.fld` files are read and written in fuzzylite's layout, anything else as CSV.
    pub fn of(path: &std::path::Path) -> Layout {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("fld") => Layout::Fld,
            _ => Layout::Csv,
        }
    }

    /// The separator of written rows.
    pub fn separator(self) -> &'static str {
        match self {
            Layout::Csv => ",",
            Layout::Fld => " ",
        }
    }
}

/// A field of a line and where it is.
pub(super) fn fields(file: &SourceFile, line: usize, layout: Layout) -> Vec<(&str, Span)> {
    let range = file.line_range(line);
    let text = &file.text[range.clone()];
    let mut out = Vec::new();
    match layout {
        Layout::Csv => {
            let mut start = 0;
            for piece in text.split(',') {
                let trimmed = piece.trim();
                let lead = piece.len() - piece.trim_start().len();
                let at = range.start + start + lead;
                out.push((trimmed, Span::new(at, at + trimmed.len())));
                start += piece.len() + 1;
            }
        }
        Layout::Fld => {
            let mut at = 0;
            for piece in text.split_whitespace() {
                let offset = text[at..].find(piece).map_or(at, |o| at + o);
                let start = range.start + offset;
                out.push((piece, Span::new(start, start + piece.len())));
                at = offset + piece.len();
            }
        }
    }
    out
}

pub(super) fn is_blank_or_comment(file: &SourceFile, line: usize) -> bool {
    let text = file.text[file.line_range(line)].trim();
    text.is_empty() || text.starts_with('#')
}

/// Parses the table against the controller's input names; in the `.fld`
/// layout, columns named after `outputs` are skipped.
pub fn parse(
    file: &SourceFile,
    inputs: &[String],
    outputs: &[String],
    layout: Layout,
) -> Result<InputTable, Vec<Diagnostic>> {
    let mut diagnostics = Vec::new();
    let mut lines = (0..file.line_count()).filter(|&l| !is_blank_or_comment(file, l));
    let Some(header_line) = lines.next() else {
        let names = inputs.to_vec();
        return Err(vec![Problem::MissingColumns { names }.at(Span::new(0, 0))]);
    };
    let header = fields(file, header_line, layout);
    let skipped = |name: &str| layout == Layout::Fld && outputs.iter().any(|o| o == name);
    let mut columns = Vec::new();
    for (name, span) in &header {
        match inputs.iter().position(|i| i == name) {
            None if skipped(name) => {}
            Some(index) if !columns.contains(&index) => columns.push(index),
            Some(_) => diagnostics.push(
                Problem::Duplicate {
                    what: "column",
                    name: name.to_string(),
                }
                .at(*span),
            ),
            None => diagnostics.push(
                Problem::UnknownColumn {
                    name: name.to_string(),
                    known: inputs.to_vec(),
                }
                .at(*span),
            ),
        }
    }
    let missing: Vec<String> = (0..inputs.len())
        .filter(|i| !columns.contains(i))
        .map(|i| inputs[i].clone())
        .collect();
    let header_range = file.line_range(header_line);
    if !missing.is_empty() {
        diagnostics.push(
            Problem::MissingColumns { names: missing }
                .at(Span::new(header_range.start, header_range.end)),
        );
    }
    let mut rows = Vec::new();
    for line in lines {
        let cells = fields(file, line, layout);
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
        let mut row = vec![f64::NAN; inputs.len()];
        for (k, (text, span)) in cells.iter().enumerate() {
            if skipped(header[k].0) {
                continue;
            }
            let value: Option<f64> = text.parse().ok().filter(|v: &f64| !v.is_nan());
            match (
                value,
                header
                    .get(k)
                    .and_then(|(name, _)| inputs.iter().position(|i| i == name)),
            ) {
                (Some(v), Some(index)) => row[index] = v,
                (None, _) => diagnostics.push(
                    Problem::BadValue {
                        column: header[k].0.to_string(),
                        text: text.to_string(),
                    }
                    .at(*span),
                ),
                (Some(_), None) => {}
            }
        }
        rows.push(row);
    }
    if diagnostics.is_empty() {
        Ok(InputTable { columns, rows })
    } else {
        Err(diagnostics)
    }
}
