//! Draws diagnostics rustc-style with codespan-reporting: code, `file:line:col`,
//! the source line, carets, and a `help:` line. No colour, so output is stable.
//!
//! Very long lines (a 10 MB one-line file) are shown as a window around the
//! carets, so a diagnostic stays readable and rendering stays cheap.

use crate::diagnostic::{Diagnostic, Severity};
use crate::source::SourceFile;
use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label};
use codespan_reporting::files::{Error as FilesError, Files};
use codespan_reporting::term::{self, Chars, Config};
use std::ops::Range;

/// Lines longer than this many bytes are shown as a window of this size.
const WINDOW: usize = 160;

/// Renders every diagnostic, each followed by a blank line, then a summary line.
pub fn render(file: &SourceFile, diagnostics: &[Diagnostic]) -> String {
    let mut out = String::new();
    for diagnostic in diagnostics {
        out.push_str(&render_one(file, diagnostic));
    }
    out
}

/// `error: could not compile `x` due to 3 errors; 1 warning emitted`-style summary.
pub fn summary(file: &SourceFile, diagnostics: &[Diagnostic]) -> Option<String> {
    let errors = diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .count();
    let warnings = diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Warning)
        .count();
    let plural = |n: usize, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
    match (errors, warnings) {
        (0, 0) => None,
        (0, w) => Some(format!(
            "warning: {}: {} emitted",
            file.name,
            plural(w, "warning")
        )),
        (e, 0) => Some(format!("error: {}: {}", file.name, plural(e, "error"))),
        (e, w) => Some(format!(
            "error: {}: {}; {} emitted",
            file.name,
            plural(e, "error"),
            plural(w, "warning")
        )),
    }
}

fn render_one(file: &SourceFile, diagnostic: &Diagnostic) -> String {
    let view = Windowed::new(file, diagnostic);
    let severity = match diagnostic.severity {
        Severity::Error => codespan_reporting::diagnostic::Severity::Error,
        Severity::Warning => codespan_reporting::diagnostic::Severity::Warning,
        Severity::Note => codespan_reporting::diagnostic::Severity::Note,
    };
    let mut labels = vec![
        Label::primary((), view.clamp(diagnostic.span.range())).with_message(&diagnostic.label),
    ];
    for (span, text) in &diagnostic.notes {
        labels.push(Label::secondary((), view.clamp(span.range())).with_message(text));
    }
    let mut notes = Vec::new();
    if let Some(help) = &diagnostic.help {
        notes.push(format!("help: {help}"));
    }
    let cs = CsDiagnostic::new(severity)
        .with_code(diagnostic.code)
        .with_message(&diagnostic.message)
        .with_labels(labels)
        .with_notes(notes);
    let config = Config {
        chars: Chars::ascii(),
        ..Config::default()
    };
    term::emit_into_string(&config, &view, &cs)
        .map(|text| format!("{}\n\n", text.trim_end()))
        .unwrap_or_else(|_| {
            format!(
                "{}[{}]: {}\n\n",
                severity_word(diagnostic.severity),
                diagnostic.code,
                diagnostic.message
            )
        })
}

fn severity_word(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Note => "note",
    }
}

/// The file as codespan sees it: long lines narrowed to a window around the
/// diagnostic's primary span, columns still counted from the real line start.
struct Windowed<'a> {
    file: &'a SourceFile,
    focus: usize,
}

impl<'a> Windowed<'a> {
    fn new(file: &'a SourceFile, diagnostic: &Diagnostic) -> Self {
        Windowed {
            file,
            focus: diagnostic.span.start.min(file.text.len()),
        }
    }

    /// The part of a line that is shown.
    fn visible(&self, line: usize) -> Range<usize> {
        let full = self.file.line_range(line);
        if full.len() <= WINDOW {
            return full;
        }
        let text = &self.file.text;
        let anchor = if full.contains(&self.focus) {
            self.focus
        } else {
            full.start
        };
        let mut start = anchor.saturating_sub(WINDOW / 4).max(full.start);
        let mut end = (start + WINDOW).min(full.end);
        while !text.is_char_boundary(start) {
            start -= 1;
        }
        while !text.is_char_boundary(end) {
            end += 1;
        }
        start..end
    }

    /// A span cut to what is shown of its first line, never empty past the end.
    fn clamp(&self, span: Range<usize>) -> Range<usize> {
        let len = self.file.text.len();
        let start = span.start.min(len);
        let visible = self.visible(self.file.line_index(start));
        let start = start.clamp(visible.start, visible.end);
        let end = span.end.clamp(start, visible.end.max(start));
        start..end
    }
}

impl<'a> Files<'a> for Windowed<'a> {
    type FileId = ();
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, _: ()) -> Result<&'a str, FilesError> {
        Ok(&self.file.name)
    }

    fn source(&'a self, _: ()) -> Result<&'a str, FilesError> {
        Ok(&self.file.text)
    }

    fn line_index(&'a self, _: (), byte_index: usize) -> Result<usize, FilesError> {
        Ok(self.file.line_index(byte_index))
    }

    fn line_range(&'a self, _: (), line_index: usize) -> Result<Range<usize>, FilesError> {
        if line_index >= self.file.line_count() {
            return Err(FilesError::LineTooLarge {
                given: line_index,
                max: self.file.line_count().saturating_sub(1),
            });
        }
        Ok(self.visible(line_index))
    }

    fn column_number(
        &'a self,
        _: (),
        _line: usize,
        byte_index: usize,
    ) -> Result<usize, FilesError> {
        Ok(self.file.line_col(byte_index).1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Problem;
    use crate::source::Span;

    #[test]
    fn renders_code_location_line_carets_and_help() {
        let file = SourceFile::new("rules/x.bbfm", "input d in [0, 4] uses distnce\n");
        let d = Problem::UnknownTermSet {
            name: "distnce".into(),
            known: vec!["distance".into()],
        }
        .at(Span::new(23, 30));
        let text = render(&file, &[d]);
        assert!(
            text.contains("error[E0106]: unknown term set `distnce`"),
            "{text}"
        );
        assert!(text.contains("--> rules/x.bbfm:1:24"), "{text}");
        assert!(text.contains("input d in [0, 4] uses distnce"), "{text}");
        assert!(text.contains("^^^^^^^"), "{text}");
        assert!(text.contains("= help: did you mean `distance`?"), "{text}");
    }

    #[test]
    fn long_lines_are_windowed_with_true_columns() {
        let mut line = "x".repeat(100_000);
        line.push_str(" oops");
        let file = SourceFile::new("big", line);
        let d = Problem::NotFinite.at(Span::new(100_001, 100_005));
        let text = render(&file, &[d]);
        assert!(text.contains("--> big:1:100002"), "{text}");
        assert!(text.len() < 2_000, "{}", text.len());
        assert!(text.contains("oops"));
    }

    #[test]
    fn spans_past_the_end_do_not_panic() {
        let file = SourceFile::new("f", "");
        let d = Problem::MissingFusion.at(Span::new(5, 9));
        assert!(render(&file, &[d]).contains("E0114"));
    }
}
