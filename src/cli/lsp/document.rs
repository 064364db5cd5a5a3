//! One open document: its text, what the front end and the linter say of
//! it, its symbols, and the conversion between byte offsets and LSP
//! positions (lines and UTF-16 code units).

use super::symbols::Symbols;
use crate::diagnostic::Diagnostic;
use crate::frontend::Format;
use crate::source::{SourceFile, Span};
use lsp_types::{Position, Range};

pub struct Document {
    pub source: SourceFile,
    pub format: Format,
    /// Front-end diagnostics and lint findings, sorted.
    pub diagnostics: Vec<Diagnostic>,
    /// Definitions and references (rule-language files only).
    pub symbols: Symbols,
    /// The IR, for hover texts.
    pub controller: crate::ir::Controller,
    /// Every rule as a sentence, behaviour by behaviour (none when the
    /// file does not compile).
    pub rules: Vec<Vec<crate::inspect::rules::RuleText>>,
}

impl Document {
    pub fn new(name: &str, text: String) -> Document {
        let source = SourceFile::new(name, text);
        let format = Format::of(name);
        let diagnostics = crate::frontend::lint_file(&source, &crate::lint::Options::default());
        let analysis = crate::frontend::analyse_as(&source, format);
        let rules = crate::frontend::compile_for_lint(&analysis)
            .map(|tables| crate::inspect::rules::all(&tables))
            .unwrap_or_default();
        let controller = analysis.controller;
        let symbols = if format == Format::Bbfm {
            Symbols::of(&crate::syntax::parse(&source.text).0)
        } else {
            Symbols::default()
        };
        Document {
            source,
            format,
            diagnostics,
            symbols,
            controller,
            rules,
        }
    }

    pub fn text(&self) -> &str {
        &self.source.text
    }

    /// The LSP position of a byte offset.
    pub fn position(&self, offset: usize) -> Position {
        let offset = offset.min(self.text().len());
        let line = self.source.line_index(offset);
        let start = self.source.line_range(line).start;
        let prefix = self.text().get(start..offset).unwrap_or("");
        Position::new(line as u32, prefix.encode_utf16().count() as u32)
    }

    pub fn range(&self, span: Span) -> Range {
        Range::new(self.position(span.start), self.position(span.end))
    }

    /// The byte offset of an LSP position (clamped to the line and the text).
    pub fn offset(&self, position: Position) -> usize {
        let line = position.line as usize;
        if line >= self.source.line_count() {
            return self.text().len();
        }
        let range = self.source.line_range(line);
        let text = &self.text()[range.clone()];
        let mut units = 0;
        for (k, c) in text.char_indices() {
            if units >= position.character as usize || c == '\n' {
                return range.start + k;
            }
            units += c.len_utf16();
        }
        range.end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_utf16_units_and_round_trip() {
        let doc = Document::new("t.bbfm", "# é€𝄞\ninput a in [0, 1] uses d\n".into());
        let offset = doc.text().find("input").unwrap();
        assert_eq!(doc.position(offset), Position::new(1, 0));
        let end_of_comment = doc.text().find('\n').unwrap();
        // é and € are one unit each, 𝄞 two: "# " + 4 = 6.
        assert_eq!(doc.position(end_of_comment), Position::new(0, 6));
        assert_eq!(doc.offset(Position::new(0, 6)), end_of_comment);
        assert_eq!(doc.offset(Position::new(9, 9)), doc.text().len());
    }
}
