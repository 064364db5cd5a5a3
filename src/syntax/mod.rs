//! Stage 1: text -> syntax tree with byte spans. The only module that names pest.
//!
//! `parse` never fails and never panics: it returns the tree of everything that
//! parsed and one diagnostic per broken piece. Broken statements and items are
//! swallowed by the grammar's `bad_*` rules and re-parsed alone for a precise
//! message, so every syntax error of a file is reported in one run.

pub mod ast;
mod build;
mod errors;
mod grammar;

use crate::diagnostic::{Diagnostic, Problem};
use crate::source::Span;
use ast::File;
use grammar::{BbfmParser, Rule};
use pest::Parser;

/// Brackets nested deeper than this are refused before parsing, so that no
/// input can exhaust the stack of the recursive-descent parser.
pub const MAX_NESTING: usize = crate::diagnostic::MAX_NESTING;

/// Parses a whole file.
pub fn parse(text: &str) -> (File, Vec<Diagnostic>) {
    if let Some(too_deep) = nesting_error(text)
        .or_else(|| not_chain_error(text))
        .or_else(|| formula_chain_error(text))
    {
        return (File::default(), vec![too_deep]);
    }
    let mut builder = build::Builder::new(text);
    let marked = mark_unclosed_braces(text);
    match BbfmParser::parse(Rule::file, marked.as_deref().unwrap_or(text)) {
        Ok(mut pairs) => {
            let file = pairs.next().map(|p| builder.file(p)).unwrap_or_default();
            (file, builder.diagnostics)
        }
        // The top rule accepts any text, so this is a grammar defect; still report it.
        Err(error) => (
            File::default(),
            vec![errors::syntax_diagnostic(&error, text, 0)],
        ),
    }
}

/// Re-parses a swallowed piece of `file` (starting at byte `offset`) with the
/// rule for its kind and reports why it failed.
fn reparse(rule: Rule, file: &str, piece: &str, offset: usize) -> Diagnostic {
    match BbfmParser::parse(rule, piece) {
        Err(error) => errors::syntax_diagnostic(&error, file, offset),
        // Valid alone but not where it stands (e.g. a row outside a table).
        Ok(_) => {
            let (found, width) = errors::found_at(file, offset);
            Problem::Syntax {
                expected: vec!["a statement that belongs in this block".into()],
                found,
            }
            .at(Span::new(offset, offset + width))
        }
    }
}

/// What the grammar reads for a `{` that no `}` closes (see `lbrace`).
const UNCLOSED_BRACE: u8 = 1;

/// `text` with every `{` that no later `}` closes replaced by
/// `UNCLOSED_BRACE` (one byte for one, so spans stay), or `None` if there
/// is none (or the text has that byte already). The grammar's recovery
/// swallows a `{ ... }` whole, trying at every `{`; for a `{` never closed
/// that try scans to the end of the file and fails, so each such line cost
/// the rest of the file. A `{` is closed exactly when a stack of braces,
/// counting every character as the atomic recovery does, pops it.
fn mark_unclosed_braces(text: &str) -> Option<String> {
    if text.as_bytes().contains(&UNCLOSED_BRACE) {
        return None;
    }
    let mut open = Vec::new();
    for (i, byte) in text.bytes().enumerate() {
        match byte {
            b'{' => open.push(i),
            b'}' => {
                open.pop();
            }
            _ => {}
        }
    }
    if open.is_empty() {
        return None;
    }
    let mut bytes = text.as_bytes().to_vec();
    for i in open {
        bytes[i] = UNCLOSED_BRACE;
    }
    // One ASCII byte for another: still UTF-8.
    String::from_utf8(bytes).ok()
}

/// The first bracket nested deeper than `MAX_NESTING`, ignoring comments. Depth starts again at every line that begins with an item
/// keyword, so unclosed brackets in many broken items do not add up.
fn nesting_error(text: &str) -> Option<Diagnostic> {
    let mut depth = 0usize;
    let mut in_comment = false;
    let mut line_start = true;
    for (i, c) in text.char_indices() {
        if line_start {
            let rest = text[i..].trim_start_matches([' ', '\t']);
            if [
                "param",
                "keep",
                "terms",
                "input",
                "output",
                "behaviour",
                "behavior",
                "fusion",
            ]
            .iter()
            .any(|k| rest.starts_with(k))
            {
                depth = 0;
            }
        }
        line_start = c == '\n';
        match c {
            '\n' => in_comment = false,
            '#' => in_comment = true,
            _ if in_comment => {}
            '(' | '[' | '{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(Problem::TooDeep { limit: MAX_NESTING }.at(Span::new(i, i + 1)));
                }
            }
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

/// The first `not` of a chain longer than `MAX_NESTING` (`not not ... x is A`
/// nests as deeply as brackets do), ignoring comments. Only another word ends
/// a chain; brackets and spaces do not.
fn not_chain_error(text: &str) -> Option<Diagnostic> {
    let mut chain = 0usize;
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        let mut word_start = None;
        for (i, c) in code.char_indices().chain([(code.len(), ' ')]) {
            if c.is_alphanumeric() || c == '_' {
                word_start.get_or_insert(i);
                continue;
            }
            let Some(start) = word_start.take() else {
                continue;
            };
            if &code[start..i] != "not" {
                chain = 0;
                continue;
            }
            chain += 1;
            if chain > MAX_NESTING {
                let at = offset + start;
                return Some(Problem::TooDeep { limit: MAX_NESTING }.at(Span::new(at, at + 3)));
            }
        }
        offset += line.len();
    }
    None
}

/// The first `-` of a run longer than `MAX_NESTING` (`- - - x` in a
/// formula nests like brackets; spaces do not end a run), or the first `^`
/// past `MAX_NESTING` of one term definition (`x ^ x ^ ...` groups to the
/// right, so each nests one level; an `=` starts the next definition),
/// ignoring comments.
fn formula_chain_error(text: &str) -> Option<Diagnostic> {
    let (mut run, mut powers) = (0usize, 0usize);
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        for (i, c) in code.char_indices() {
            if c == '=' {
                powers = 0;
            }
            let count = match c {
                '-' => &mut run,
                '^' => &mut powers,
                c if c.is_whitespace() => continue,
                _ => {
                    run = 0;
                    continue;
                }
            };
            *count += 1;
            if *count > MAX_NESTING {
                let at = offset + i;
                return Some(Problem::TooDeep { limit: MAX_NESTING }.at(Span::new(at, at + 1)));
            }
        }
        offset += line.len();
    }
    None
}

#[cfg(test)]
mod tests;
