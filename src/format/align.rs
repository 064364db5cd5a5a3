//! The alignment passes: table columns, term definitions on `=`, trailing
//! comments; then the lines joined.

use super::tokens::Token;
use super::{Laid, Shape};

/// A table row: `label: cells => cells`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Row {
    label: Option<String>,
    conditions: Vec<String>,
    conclusions: Vec<String>,
}

impl Row {
    /// The row a line's tokens spell, if they spell one (words only, one `=>`).
    pub fn of(tokens: &[Token]) -> Option<Row> {
        let (label, cells) = match tokens {
            [Token::Word(label), Token::Punct(":"), rest @ ..] => (Some(label.to_string()), rest),
            _ => (None, tokens),
        };
        let arrow = cells.iter().position(|t| t.is("=>"))?;
        let words = |part: &[Token]| {
            part.iter()
                .map(|t| match t {
                    Token::Word(w) => Some(w.to_string()),
                    Token::Punct(_) => None,
                })
                .collect::<Option<Vec<_>>>()
        };
        let conditions = words(&cells[..arrow])?;
        let conclusions = words(&cells[arrow + 1..])?;
        (!conditions.is_empty() && !conclusions.is_empty()).then_some(Row {
            label,
            conditions,
            conclusions,
        })
    }
}

/// Column widths of one table.
#[derive(Debug, Default)]
struct Widths {
    label: Option<usize>,
    conditions: Vec<usize>,
    conclusions: Vec<usize>,
}

fn widen(widths: &mut Vec<usize>, cells: &[String]) {
    for (k, cell) in cells.iter().enumerate() {
        if k == widths.len() {
            widths.push(0);
        }
        widths[k] = widths[k].max(cell.chars().count());
    }
}

fn padded(cells: &[String], widths: &[usize]) -> String {
    cells
        .iter()
        .zip(widths)
        .map(|(cell, width)| format!("{cell:<width$}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn render_row(row: &Row, widths: &Widths) -> String {
    let label = match (widths.label, &row.label) {
        (Some(width), Some(label)) => format!("{label:>width$}: "),
        (Some(width), None) => " ".repeat(width + 2),
        (None, _) => String::new(),
    };
    let text = format!(
        "{label}{} => {}",
        padded(&row.conditions, &widths.conditions),
        padded(&row.conclusions, &widths.conclusions)
    );
    text.trim_end().to_string()
}

/// Every line's final text, joined with a final newline.
pub(crate) fn lay_out(lines: &[Laid]) -> String {
    let codes = aligned_codes(lines);
    let mut out: Vec<String> = Vec::with_capacity(lines.len());
    let mut k = 0;
    while k < lines.len() {
        // A run: consecutive code lines at one indentation.
        let start = k;
        let has_code = |line: &Laid| matches!(line.shape, Shape::Row(_) | Shape::Code(_));
        while k < lines.len()
            && has_code(&lines[k])
            && (k == start || lines[k].indent == lines[start].indent)
        {
            k += 1;
        }
        if k == start {
            out.push(match &lines[k].shape {
                Shape::Comment(text) => format!("{}{text}", " ".repeat(lines[k].indent)),
                _ => String::new(),
            });
            k += 1;
            continue;
        }
        let column = (start..k)
            .filter(|&j| lines[j].comment.is_some())
            .map(|j| codes[j].chars().count())
            .max()
            .unwrap_or(0)
            + 2;
        for j in start..k {
            let mut text = format!("{}{}", " ".repeat(lines[j].indent), codes[j]);
            if let Some(comment) = &lines[j].comment {
                let width = codes[j].chars().count();
                text.push_str(&" ".repeat(column - width));
                text.push_str(comment);
            }
            out.push(text);
        }
    }
    let first = out.iter().position(|l| !l.is_empty()).unwrap_or(out.len());
    let last = out
        .iter()
        .rposition(|l| !l.is_empty())
        .map_or(first, |l| l + 1);
    let body = out[first..last].join("\n");
    if body.is_empty() { body } else { body + "\n" }
}

/// The code text of every line (empty for blank and comment lines), with
/// table rows padded into columns and term definitions aligned on `=`.
fn aligned_codes(lines: &[Laid]) -> Vec<String> {
    let mut tables: Vec<(usize, Widths)> = Vec::new();
    for line in lines {
        if let (Shape::Row(row), Some(table)) = (&line.shape, line.table) {
            if !tables.iter().any(|(t, _)| *t == table) {
                tables.push((table, Widths::default()));
            }
            let Some((_, widths)) = tables.iter_mut().find(|(t, _)| *t == table) else {
                continue;
            };
            if let Some(label) = &row.label {
                let width = label.chars().count();
                widths.label = Some(widths.label.unwrap_or(0).max(width));
            }
            widen(&mut widths.conditions, &row.conditions);
            widen(&mut widths.conclusions, &row.conclusions);
        }
    }
    let mut codes: Vec<String> = lines
        .iter()
        .map(|line| match &line.shape {
            Shape::Row(row) => tables
                .iter()
                .find(|(t, _)| Some(*t) == line.table)
                .map(|(_, widths)| render_row(row, widths))
                .unwrap_or_default(),
            Shape::Code(text) => text.clone(),
            Shape::Blank | Shape::Comment(_) => String::new(),
        })
        .collect();
    align_definitions(lines, &mut codes);
    codes
}

/// Pads the names of consecutive term definitions at one depth so that
/// their `=` line up.
fn align_definitions(lines: &[Laid], codes: &mut [String]) {
    let mut k = 0;
    while k < lines.len() {
        let Some(depth) = lines[k].term_definition else {
            k += 1;
            continue;
        };
        let start = k;
        while k < lines.len() && lines[k].term_definition == Some(depth) {
            k += 1;
        }
        let name_width = |code: &str| code.find(" = ").unwrap_or(0);
        let width = (start..k).map(|j| name_width(&codes[j])).max().unwrap_or(0);
        for code in &mut codes[start..k] {
            let name = name_width(code);
            code.insert_str(name, &" ".repeat(width - name));
        }
    }
}
