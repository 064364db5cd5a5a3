//! `bbfm fmt`: one canonical layout for rule files. Two spaces per brace
//! level, one space around `=`, `=>` and `>` and after `,` and `:`, table
//! rows aligned in columns with their labels right-aligned (the paper's
//! tables read as tables), term definitions aligned on `=`, trailing
//! comments aligned within a run of lines, blank lines and every comment
//! kept, numbers as written, line breaks never moved (the language reads
//! some statements' words from one line).
//!
//! This module is text to text and knows nothing of the grammar; the caller
//! (`cli::fmt`) formats only files that parse, and checks that the IR of the
//! result equals the original's.

mod align;
mod tokens;

use tokens::{Line, Token};

/// Spaces per brace level.
const INDENT: usize = 2;
/// Extra indentation of a statement's continuation lines.
const CONTINUATION: usize = 4;

/// What a formatted line is, for the alignment passes.
#[derive(Debug, Clone)]
pub(crate) enum Shape {
    Blank,
    /// A comment alone on its line.
    Comment(String),
    /// A table row: label, conditions, conclusions.
    Row(align::Row),
    /// Any other code: its canonical text.
    Code(String),
}

/// One output line before alignment.
#[derive(Debug, Clone)]
pub(crate) struct Laid {
    pub indent: usize,
    pub shape: Shape,
    pub comment: Option<String>,
    /// The enclosing table block (rows of one table align together).
    pub table: Option<usize>,
    /// A term definition's brace depth: consecutive ones align on `=`.
    pub term_definition: Option<usize>,
}

/// The canonical layout of `text` (any text: never panics; meant for files
/// that parse).
pub fn format(text: &str) -> String {
    let mut laid = Vec::new();
    // The kinds of the open blocks: whether each `{` opened a table.
    let mut blocks: Vec<Option<usize>> = Vec::new();
    let mut tables = 0;
    let mut parens: usize = 0;
    let mut open_end = false;
    for raw in text.lines() {
        let line = tokens::split(raw);
        if line.is_blank() {
            laid.push(Laid {
                indent: 0,
                shape: Shape::Blank,
                comment: None,
                table: None,
                term_definition: None,
            });
            continue;
        }
        let closes_first = line.tokens.first().is_some_and(|t| t.is("}"));
        let depth = blocks.len().saturating_sub(usize::from(closes_first));
        let continuation = !line.tokens.is_empty() && (parens > 0 || open_end);
        let indent = depth * INDENT + if continuation { CONTINUATION } else { 0 };
        let table = blocks.last().copied().flatten().filter(|_| !closes_first);
        let shape = if line.tokens.is_empty() {
            Shape::Comment(line.comment.unwrap_or_default().to_string())
        } else if let Some(row) = table.and_then(|_| align::Row::of(&line.tokens)) {
            Shape::Row(row)
        } else {
            Shape::Code(tokens::render(&line.tokens, &line.spaced))
        };
        let term_definition = is_term_definition(&line).then_some(depth);
        laid.push(Laid {
            indent,
            shape,
            comment: (!line.tokens.is_empty())
                .then(|| line.comment.map(str::to_string))
                .flatten(),
            table,
            term_definition,
        });
        track_blocks(&line, &mut blocks, &mut tables);
        parens = track_parens(&line.tokens, parens);
        if let Some(last) = line.tokens.last() {
            open_end = leaves_statement_open(*last);
        }
    }
    align::lay_out(&laid)
}

/// Opens and closes the blocks of one line; a `{` on a line that starts
/// with `table` opens a table.
fn track_blocks(line: &Line, blocks: &mut Vec<Option<usize>>, tables: &mut usize) {
    let starts_table = line
        .tokens
        .iter()
        .find(|t| !t.is("@") && !matches!(t, Token::Punct(_)))
        .is_some_and(|t| t.is_word("table"));
    for token in &line.tokens {
        if token.is("{") {
            let table = starts_table.then(|| {
                *tables += 1;
                *tables
            });
            blocks.push(table);
        } else if token.is("}") {
            blocks.pop();
        }
    }
}

fn track_parens(tokens: &[Token], open: usize) -> usize {
    tokens.iter().fold(open, |open, t| {
        if t.is("(") || t.is("[") {
            open + 1
        } else if t.is(")") || t.is("]") {
            open.saturating_sub(1)
        } else {
            open
        }
    })
}

/// A line ending in one of these continues on the next.
fn leaves_statement_open(last: Token) -> bool {
    matches!(
        last,
        Token::Word("and" | "or" | "not" | "if" | "then" | "is" | "with")
            | Token::Punct("," | "=" | "=>" | ">")
    )
}

/// `NAME = shape(...)`: a term definition, aligned on `=` with its neighbours.
fn is_term_definition(line: &Line) -> bool {
    matches!(
        line.tokens.as_slice(),
        [Token::Word(name), Token::Punct("="), Token::Word(_), Token::Punct("("), ..]
            if *name != "param"
    )
}

#[cfg(test)]
mod tests;
