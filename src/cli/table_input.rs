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
    /// Row-major: `width` values per row, in the controller's input order.
    pub values: Vec<f64>,
    /// The controller's input count.
    pub width: usize,
    /// How many rows the file has.
    pub rows: usize,
    /// Each row's line in the file (without its line break).
    pub lines: Vec<std::ops::Range<usize>>,
    /// Per column of the file, whether it is an input (not a skipped `.fld` output).
    pub echoed: Vec<bool>,
    /// A CSV table none of whose fields has spaces around it: a row's input
    /// fields, joined by commas, are its line as the file writes it.
    pub verbatim: bool,
}

impl InputTable {
    /// Each row in the controller's input order.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        (0..self.rows).map(|r| &self.values[r * self.width..][..self.width])
    }

    /// Row `row`'s input fields, joined by `layout`'s separator, onto `out`
    /// (a verbatim table's line itself).
    pub fn echo(&self, file: &SourceFile, layout: Layout, row: usize, out: &mut Vec<u8>) {
        if self.verbatim {
            out.extend_from_slice(&file.text.as_bytes()[self.lines[row].clone()]);
            return;
        }
        for (k, field) in self.input_fields(file, layout, row).enumerate() {
            if k > 0 {
                out.extend_from_slice(layout.separator().as_bytes());
            }
            out.extend_from_slice(field.as_bytes());
        }
    }

    /// Row `row`'s input fields as the file writes them (each the text its
    /// value was read from, so exact), in the file's column order.
    pub fn input_fields<'a>(
        &'a self,
        file: &'a SourceFile,
        layout: Layout,
        row: usize,
    ) -> impl Iterator<Item = &'a str> {
        let text = &file.text[self.lines[row].clone()];
        let pieces: Box<dyn Iterator<Item = &str>> = match layout {
            Layout::Csv => Box::new(split_commas(text).map(trim)),
            Layout::Fld => Box::new(text.split_whitespace()),
        };
        pieces
            .zip(&self.echoed)
            .filter(|(_, echoed)| **echoed)
            .map(|(piece, _)| piece)
    }
}

/// The comma-separated pieces of a line, as `str::split(',')` gives them.
fn split_commas(text: &str) -> impl Iterator<Item = &str> {
    let bytes = text.as_bytes();
    let mut start = 0;
    let mut done = false;
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        let end = next_comma(bytes, start);
        // A comma is one byte, so both ends are character boundaries.
        let piece = &text[start..end];
        done = end == bytes.len();
        start = end + 1;
        Some(piece)
    })
}

/// The index of the first comma of `bytes` from `start` on, or the length:
/// eight bytes at a time (a byte equal to `,` is a zero byte of `word ^ COMMAS`,
/// and the lowest flagged byte is always a true one).
fn next_comma(bytes: &[u8], mut start: usize) -> usize {
    const COMMAS: u64 = u64::from_ne_bytes([b','; 8]);
    const LOW: u64 = u64::from_ne_bytes([0x01; 8]);
    const HIGH: u64 = u64::from_ne_bytes([0x80; 8]);
    while let Some(chunk) = bytes.get(start..start + 8) {
        let word = u64::from_le_bytes(chunk.try_into().unwrap_or([0; 8])) ^ COMMAS;
        let zero = word.wrapping_sub(LOW) & !word & HIGH;
        if zero != 0 {
            return start + (zero.trailing_zeros() / 8) as usize;
        }
        start += 8;
    }
    bytes[start..]
        .iter()
        .position(|&b| b == b',')
        .map_or(bytes.len(), |at| start + at)
}

/// `str::trim`, without its character decoding when the ends are ASCII
/// non-space bytes (every field of a plain CSV file).
fn trim(piece: &str) -> &str {
    match (piece.as_bytes().first(), piece.as_bytes().last()) {
        (Some(&first), Some(&last)) if first.is_ascii_graphic() && last.is_ascii_graphic() => piece,
        _ => piece.trim(),
    }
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
    let text = trim(&file.text[file.line_range(line)]);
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
    // Per column of the file, the input it fills (None: skipped or unknown).
    let mut targets = Vec::with_capacity(header.len());
    for (name, span) in &header {
        let position = inputs.iter().position(|i| i == name);
        targets.push(position.filter(|index| !columns.contains(index)));
        match position {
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
    let width = inputs.len();
    let mut values = Vec::new();
    let mut rows = 0;
    let mut row_lines = Vec::new();
    let base = file.text.as_ptr() as usize;
    // A field's span from where its text sits in the file (fields are slices of it).
    let span_of = |text: &str| {
        let at = text.as_ptr() as usize - base;
        Span::new(at, at + text.len())
    };
    // Each field of the row being read, reused from row to row.
    let mut pieces: Vec<&str> = Vec::with_capacity(header.len() + 1);
    // Whether every row can be echoed as the file writes it (see `verbatim`).
    let mut verbatim = layout == Layout::Csv;
    for line in lines {
        let range = file.line_range(line);
        let text = &file.text[range.clone()];
        pieces.clear();
        match layout {
            Layout::Csv => {
                for piece in split_commas(text) {
                    let trimmed = trim(piece);
                    verbatim &= trimmed.len() == piece.len();
                    pieces.push(trimmed);
                }
            }
            Layout::Fld => pieces.extend(text.split_whitespace()),
        }
        if pieces.len() != header.len() {
            diagnostics.push(
                Problem::RowWidth {
                    expected: header.len(),
                    found: pieces.len(),
                }
                .at(Span::new(range.start, range.end)),
            );
            continue;
        }
        let row_start = values.len();
        values.resize(row_start + width, f64::NAN);
        let row = &mut values[row_start..];
        for (k, &text) in pieces.iter().enumerate() {
            if skipped(header[k].0) {
                continue;
            }
            match text.parse::<f64>().ok().filter(|v| !v.is_nan()) {
                Some(v) => {
                    if let Some(index) = targets[k] {
                        row[index] = v;
                    }
                }
                None => diagnostics.push(
                    Problem::BadValue {
                        column: header[k].0.to_string(),
                        text: text.to_string(),
                    }
                    .at(span_of(text)),
                ),
            }
        }
        rows += 1;
        row_lines.push(range);
    }
    if diagnostics.is_empty() {
        let echoed = header.iter().map(|(name, _)| !skipped(name)).collect();
        Ok(InputTable {
            columns,
            values,
            width,
            rows,
            lines: row_lines,
            echoed,
            verbatim,
        })
    } else {
        Err(diagnostics)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commas_and_trimming_are_those_of_split_and_trim() {
        let lines = [
            "",
            ",",
            "1.5,2,,-3e-4",
            " 0.25 ,\t7,\u{a0}8\u{a0},9 ",
            "0.1234567890123456,1.0,2.0,3.0,4.0,5.0,6.0,7.0,8.0,9.0",
            "a,b,c,d,e,f,g,h,i,j,k,l,m,n,o,p,q,r,s,t,u,v,w,x,y,z",
            ",,,,,,,,,,,,,,,,,",
            "é,ü,,,€,,ok",
        ];
        for line in lines {
            let ours: Vec<&str> = split_commas(line).collect();
            let std: Vec<&str> = line.split(',').collect();
            assert_eq!(ours, std, "{line:?}");
            for piece in ours {
                assert_eq!(trim(piece), piece.trim(), "{piece:?}");
            }
        }
    }
}
