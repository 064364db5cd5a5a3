//! The layout of a FIS file: `[Section]` headers, `key=value` lines, quoted
//! names, numbers and `[a b c]` vectors, each piece with its byte span so
//! every error points at the text it is about. Knows nothing of fuzzy logic.

use crate::diagnostic::{Diagnostic, Problem};
use crate::source::Span;

/// A piece of the file's text and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece<'a> {
    pub text: &'a str,
    pub span: Span,
}

impl<'a> Piece<'a> {
    pub fn new(text: &'a str, start: usize) -> Self {
        Piece {
            text,
            span: Span::new(start, start + text.len()),
        }
    }

    /// The bytes `range` of this piece, as a piece.
    pub fn slice(self, range: std::ops::Range<usize>) -> Piece<'a> {
        Piece::new(&self.text[range.clone()], self.span.start + range.start)
    }

    pub fn trim(self) -> Piece<'a> {
        let start = self.text.len() - self.text.trim_start().len();
        let end = self.text.trim_end().len();
        if start >= end {
            return self.slice(start..start);
        }
        self.slice(start..end)
    }

    /// The two sides of the first `separator`, each trimmed.
    pub fn split_once(self, separator: char) -> Option<(Piece<'a>, Piece<'a>)> {
        let at = self.text.find(separator)?;
        let after = at + separator.len_utf8();
        Some((
            self.slice(0..at).trim(),
            self.slice(after..self.text.len()).trim(),
        ))
    }

    /// The parts between whitespace or commas.
    pub fn words(self) -> Vec<Piece<'a>> {
        let mut words = Vec::new();
        let mut start = None;
        for (i, c) in self.text.char_indices() {
            let separator = c.is_whitespace() || c == ',';
            match (separator, start) {
                (true, Some(s)) => {
                    words.push(self.slice(s..i));
                    start = None;
                }
                (false, None) => start = Some(i),
                _ => {}
            }
        }
        if let Some(s) = start {
            words.push(self.slice(s..self.text.len()));
        }
        words
    }

    /// The end of this piece as an empty piece (for "expected X, found the end").
    pub fn end(self) -> Piece<'a> {
        self.slice(self.text.len()..self.text.len())
    }

    /// A syntax error at this piece.
    pub fn expected(self, expected: &str) -> Diagnostic {
        let found = if self.text.is_empty() {
            "nothing".to_string()
        } else {
            self.text.to_string()
        };
        Problem::FisSyntax {
            expected: expected.into(),
            found,
        }
        .at(self.span)
    }
}

/// Which section a header opens.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Header {
    System,
    /// `[InputN]`, with its one-based number.
    Input(usize),
    Output(usize),
    Rules,
}

/// One `[Header]` and the lines under it.
#[derive(Debug)]
pub struct Section<'a> {
    pub header: Header,
    /// The header as written, `[Input1]`.
    pub title: Piece<'a>,
    pub lines: Vec<Piece<'a>>,
}

/// The file's sections; a line outside a known section is an error (the
/// lines of an unknown section are skipped with it, not reported one by one).
pub fn sections(text: &str) -> (Vec<Section<'_>>, Vec<Diagnostic>) {
    let mut sections: Vec<Section> = Vec::new();
    let mut diagnostics = Vec::new();
    // Inside a header that was not understood: its lines are skipped.
    let mut skipping = false;
    let mut offset = 0;
    for raw in text.split_inclusive('\n') {
        let line = Piece::new(raw, offset).trim();
        offset += raw.len();
        // `%` starts a comment line in MATLAB's files, `#` in fuzzylite's.
        if line.text.is_empty() || line.text.starts_with(['%', '#']) {
            continue;
        }
        if line.text.starts_with('[') && !line.text.contains('=') {
            match header(line.text) {
                Some(header) => {
                    skipping = false;
                    sections.push(Section {
                        header,
                        title: line,
                        lines: Vec::new(),
                    });
                }
                None => {
                    skipping = true;
                    diagnostics.push(
                        line.expected("a section `[System]`, `[Input1]`, `[Output1]` or `[Rules]`"),
                    );
                }
            }
            continue;
        }
        match sections.last_mut() {
            _ if skipping => {}
            Some(section) => section.lines.push(line),
            None => {
                skipping = true;
                diagnostics.push(line.expected("the section `[System]`"));
            }
        }
    }
    (sections, diagnostics)
}

fn header(title: &str) -> Option<Header> {
    let inner = title.strip_prefix('[')?.strip_suffix(']')?.trim();
    let numbered = |prefix: &str| -> Option<usize> {
        let digits = inner.strip_prefix(prefix)?.trim();
        let all_digits = !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit());
        all_digits.then(|| digits.parse().ok()).flatten()
    };
    match inner {
        "System" => Some(Header::System),
        "Rules" => Some(Header::Rules),
        _ => numbered("Input")
            .map(Header::Input)
            .or_else(|| numbered("Output").map(Header::Output)),
    }
}

/// A `key=value` line, split at its first `=`.
pub fn key_value(line: Piece) -> Result<(Piece, Piece), Diagnostic> {
    line.split_once('=')
        .filter(|(key, _)| !key.text.is_empty())
        .ok_or_else(|| line.expected("`key=value`"))
}

/// A name, quoted as MATLAB writes it (`'service'`) or bare.
pub fn name(value: Piece) -> Result<Piece, Diagnostic> {
    let text = value.text;
    if let Some(rest) = text.strip_prefix('\'') {
        return match rest.strip_suffix('\'') {
            Some(inner) if !inner.contains('\'') => Ok(value.slice(1..1 + inner.len())),
            _ => Err(value.expected("a name in quotes, `'name'`")),
        };
    }
    if text.is_empty() || text.contains('\'') {
        return Err(value.expected("a name in quotes, `'name'`"));
    }
    Ok(value)
}

/// A finite number as MATLAB writes it (`inf`, `nan` and `1e999` are not).
pub fn number(piece: Piece) -> Result<f64, Diagnostic> {
    let looks_numeric = piece
        .text
        .bytes()
        .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'-' | b'+' | b'e' | b'E'));
    match piece.text.parse::<f64>() {
        Ok(value) if looks_numeric && value.is_finite() => Ok(value),
        Ok(_) if looks_numeric => Err(Problem::NotFinite.at(piece.span)),
        _ => Err(piece.expected("a number")),
    }
}

/// `[a b c]`: the numbers and each one's place.
pub fn vector<'a>(value: Piece<'a>) -> Result<Vec<(f64, Piece<'a>)>, Vec<Diagnostic>> {
    let numbers = vector_with_infinities(value)?;
    let errors: Vec<Diagnostic> = numbers
        .iter()
        .filter(|n| n.0.is_infinite())
        .map(|n| Problem::NotFinite.at(n.1.span))
        .collect();
    if errors.is_empty() {
        Ok(numbers)
    } else {
        Err(errors)
    }
}

/// `[a b c]` where a value may be `inf` or `-inf` (fuzzylite writes a
/// binary term's direction so); which may be is for the caller to say.
pub fn vector_with_infinities<'a>(
    value: Piece<'a>,
) -> Result<Vec<(f64, Piece<'a>)>, Vec<Diagnostic>> {
    let inner = value
        .text
        .strip_prefix('[')
        .and_then(|rest| rest.strip_suffix(']'))
        .ok_or_else(|| vec![value.expected("numbers in brackets, `[a b]`")])?;
    let inner = value.slice(1..1 + inner.len());
    let mut numbers = Vec::new();
    let mut errors = Vec::new();
    for word in inner.words() {
        let infinity = match word.text.to_ascii_lowercase().as_str() {
            "inf" | "+inf" => Some(f64::INFINITY),
            "-inf" => Some(f64::NEG_INFINITY),
            _ => None,
        };
        if let Some(infinity) = infinity {
            numbers.push((infinity, word));
            continue;
        }
        match number(word) {
            Ok(n) => numbers.push((n, word)),
            Err(e) => errors.push(e),
        }
    }
    if errors.is_empty() {
        Ok(numbers)
    } else {
        Err(errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_collect_their_lines_with_spans() {
        let text = "% a comment\n# fuzzylite\n[System]\nName='x'\n\n[Input 1]\nRange=[0 1]\n[Rules]\n1, 1 (1) : 1\n";
        let (sections, diagnostics) = sections(text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let headers: Vec<Header> = sections.iter().map(|s| s.header).collect();
        assert_eq!(
            headers,
            vec![Header::System, Header::Input(1), Header::Rules]
        );
        let range = sections[1].lines[0];
        assert_eq!(&text[range.span.range()], "Range=[0 1]");
    }

    #[test]
    fn unknown_headers_and_stray_lines_are_errors_once() {
        let (sections, diagnostics) = sections("Name='x'\n[Sistem]\nA=1\nB=2\n[Rules]\n");
        assert_eq!(sections.len(), 1);
        assert_eq!(diagnostics.len(), 2, "{diagnostics:?}");
    }

    #[test]
    fn values_parse_with_their_places() {
        let line = Piece::new("MF1 = 'poor'", 10);
        let (key, value) = key_value(line).expect("a key and a value");
        assert_eq!(key.text, "MF1");
        let quoted = name(value).expect("a quoted name");
        assert_eq!((quoted.text, quoted.span), ("poor", Span::new(17, 21)));
        let numbers = vector(Piece::new("[1.5 -2e1,3]", 0)).expect("numbers");
        let values: Vec<f64> = numbers.iter().map(|n| n.0).collect();
        assert_eq!(values, vec![1.5, -20.0, 3.0]);
        assert_eq!(numbers[2].1.span, Span::new(10, 11));
        assert!(vector(Piece::new("[1 x]", 0)).is_err());
        assert!(vector(Piece::new("1 2", 0)).is_err());
        assert!(number(Piece::new("inf", 0)).is_err());
        assert!(vector(Piece::new("[1 -inf]", 0)).is_err());
        let binary = vector_with_infinities(Piece::new("[1 -inf]", 0)).expect("numbers");
        assert_eq!(binary[1].0, f64::NEG_INFINITY);
        assert!(name(Piece::new("'open", 0)).is_err());
    }
}
