//! What the server answers: hover, definition, references, completion,
//! code actions and formatting, each from a `Document`.

use super::document::Document;
use super::symbols::Symbol;
use crate::ir::Variable;
use crate::membership::SHAPES;
use lsp_types::{
    CodeAction, CodeActionKind, CompletionItem, CompletionItemKind, Diagnostic as LspDiagnostic,
    DiagnosticSeverity, Hover, HoverContents, Location, MarkupContent, MarkupKind, NumberOrString,
    Position, TextEdit, Uri, WorkspaceEdit,
};

/// The document's diagnostics in LSP form, each code linking to its
/// `bbfm explain` text through `data`.
pub fn diagnostics(doc: &Document) -> Vec<LspDiagnostic> {
    doc.diagnostics
        .iter()
        .map(|d| {
            let mut message = d.message.clone();
            if let Some(help) = &d.help {
                message.push_str(&format!("\nhelp: {help}"));
            }
            LspDiagnostic {
                range: doc.range(d.span),
                severity: Some(if d.is_error() {
                    DiagnosticSeverity::ERROR
                } else {
                    DiagnosticSeverity::WARNING
                }),
                code: Some(NumberOrString::String(d.code.to_string())),
                source: Some("bbfm".into()),
                message,
                data: Some(serde_json::json!({ "explain": format!("bbfm explain {}", d.code) })),
                ..LspDiagnostic::default()
            }
        })
        .collect()
}

fn variable<'a>(doc: &'a Document, name: &str) -> Option<(&'a Variable, &'static str)> {
    let c = &doc.controller;
    c.inputs
        .iter()
        .map(|v| (v, "input"))
        .chain(c.outputs.iter().map(|v| (v, "output")))
        .find(|(v, _)| v.name == name)
}

fn term_line(term: &crate::ir::Term) -> String {
    let row = SHAPES.iter().find(|r| r.bbfm == term.shape.name());
    let values = term.shape.parameters();
    let parameters: Vec<String> = match row {
        Some(row) if row.parameters.len() == values.len() => row
            .parameters
            .iter()
            .zip(&values)
            .map(|(name, value)| format!("{name} {value}"))
            .collect(),
        _ => values.iter().map(f64::to_string).collect(),
    };
    format!(
        "`{} = {}({})`",
        term.name,
        term.shape.name(),
        parameters.join(", ")
    )
}

/// Where neighbouring terms of a variable cross, sampled on 2001 points.
fn crossings(variable: &Variable, term: usize) -> Vec<String> {
    let mut out = Vec::new();
    let terms = &variable.terms;
    for other in [term.wrapping_sub(1), term + 1] {
        let Some(other_term) = terms.get(other) else {
            continue;
        };
        let n = 2000;
        let x_at = |k: usize| variable.min + (variable.max - variable.min) * k as f64 / n as f64;
        let diff = |x: f64| terms[term].shape.membership(x) - other_term.shape.membership(x);
        for k in 0..n {
            let (a, b) = (x_at(k), x_at(k + 1));
            if diff(a).signum() != diff(b).signum() && diff(a) != 0.0 {
                // Bisection to the crossing itself.
                let (mut lo, mut hi) = (a, b);
                for _ in 0..60 {
                    let mid = (lo + hi) / 2.0;
                    if diff(mid).signum() == diff(lo).signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let x = (lo + hi) / 2.0;
                out.push(format!(
                    "crosses `{}` at {x:.3} (degree {:.2})",
                    other_term.name,
                    terms[term].shape.membership(x)
                ));
                break;
            }
        }
    }
    out
}

fn describe(doc: &Document, symbol: &Symbol) -> Option<String> {
    match symbol {
        Symbol::Variable(name) => {
            let (v, role) = variable(doc, name)?;
            let step = v.step.map(|s| format!(" step {s}")).unwrap_or_default();
            let set = v
                .term_set
                .as_ref()
                .map(|s| format!(" (term set `{s}`)"))
                .unwrap_or_default();
            let terms: Vec<String> = v.terms.iter().map(term_line).collect();
            Some(format!(
                "**{role} `{name}`** in [{}, {}]{step}{set}\n\n{}",
                v.min,
                v.max,
                terms.join("  \n")
            ))
        }
        Symbol::Term { owner, name } => {
            let c = &doc.controller;
            let v = c
                .inputs
                .iter()
                .chain(&c.outputs)
                .find(|v| v.name == *owner || v.term_set.as_deref() == Some(owner.as_str()))?;
            let k = v.terms.iter().position(|t| t.name == *name)?;
            let mut text = format!("**term `{name}`** of `{owner}`: {}", term_line(&v.terms[k]));
            for line in crossings(v, k) {
                text.push_str(&format!("  \n{line}"));
            }
            Some(text)
        }
        Symbol::TermSet(name) => {
            let users: Vec<&str> = doc
                .controller
                .inputs
                .iter()
                .chain(&doc.controller.outputs)
                .filter(|v| v.term_set.as_deref() == Some(name.as_str()))
                .map(|v| v.name.as_str())
                .collect();
            Some(format!(
                "**term set `{name}`**, used by {}",
                users.join(", ")
            ))
        }
        Symbol::Behaviour(name) => {
            let b = doc.controller.behaviours.iter().find(|b| b.name == *name)?;
            Some(format!(
                "**behaviour `{name}`**: {} rules, threshold {}{}",
                b.rules.len(),
                b.threshold,
                if b.partial { ", partial" } else { "" }
            ))
        }
        Symbol::Parameter(name) => Some(format!("**parameter `{name}`** (tunable by `bbfm tune`)")),
        Symbol::Rule { behaviour, label } => {
            let rule = doc
                .rules
                .iter()
                .flatten()
                .find(|r| r.behaviour == *behaviour && r.label == *label)?;
            Some(format!(
                "**rule `{label}` of `{behaviour}`**: {}",
                rule.sentence()
            ))
        }
    }
}

/// What a code means, for a hover over a diagnostic's range.
fn explanation(code: &str) -> Option<String> {
    if let Some(lint) = crate::lint::find(code) {
        return Some(format!(
            "**{} {}**: {}\n\n{}",
            lint.code, lint.name, lint.summary, lint.doc
        ));
    }
    crate::diagnostic::codes::find(code)
        .map(|e| format!("**{} {}**: {}\n\n{}", e.code, e.name, e.summary, e.doc))
}

pub fn hover(doc: &Document, position: Position) -> Option<Hover> {
    let offset = doc.offset(position);
    let mut parts = Vec::new();
    if let Some(occurrence) = doc.symbols.at(offset) {
        parts.extend(describe(doc, &occurrence.symbol));
    }
    for d in &doc.diagnostics {
        if d.span.start <= offset && offset <= d.span.end {
            parts.extend(explanation(d.code));
        }
    }
    (!parts.is_empty()).then(|| Hover {
        contents: HoverContents::Markup(MarkupContent {
            kind: MarkupKind::Markdown,
            value: parts.join("\n\n---\n\n"),
        }),
        range: None,
    })
}

pub fn definition(doc: &Document, uri: &Uri, position: Position) -> Option<Location> {
    let occurrence = doc.symbols.at(doc.offset(position))?;
    let definition = doc.symbols.definition(&occurrence.symbol)?;
    Some(Location::new(uri.clone(), doc.range(definition.span)))
}

pub fn references(
    doc: &Document,
    uri: &Uri,
    position: Position,
    declaration: bool,
) -> Vec<Location> {
    let Some(occurrence) = doc.symbols.at(doc.offset(position)) else {
        return Vec::new();
    };
    doc.symbols
        .references(&occurrence.symbol)
        .filter(|o| declaration || !o.definition)
        .map(|o| Location::new(uri.clone(), doc.range(o.span)))
        .collect()
}

/// Words the completion offers besides `diagnostic::KEYWORDS` (which
/// begin items and statements): the ones that join a statement's parts.
const JOINERS: &[&str] = &["coverage", "in", "if", "and", "or", "not", "is"];

fn item(label: &str, kind: CompletionItemKind, detail: Option<String>) -> CompletionItem {
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail,
        ..CompletionItem::default()
    }
}

fn terms(doc: &Document, variable: &str) -> Vec<CompletionItem> {
    doc.symbols
        .terms_of(variable)
        .into_iter()
        .map(|t| {
            item(
                t,
                CompletionItemKind::ENUM_MEMBER,
                Some(format!("term of `{variable}`")),
            )
        })
        .collect()
}

/// The table (its columns) a byte offset is inside, from the text: the
/// nearest `table (...) => (...) {` above with no `}` closing it between.
fn table_columns(text: &str, offset: usize) -> Option<(Vec<String>, Vec<String>)> {
    let before = &text[..offset];
    let start = before.rfind("table")?;
    let header_end = start + text[start..].find('{')?;
    if header_end >= offset || before[header_end..].contains('}') {
        return None;
    }
    let (inputs, outputs) = text[start + 5..header_end].split_once("=>")?;
    let names = |part: &str| {
        part.trim()
            .trim_start_matches('(')
            .trim_end_matches(')')
            .split(',')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect::<Vec<_>>()
    };
    Some((names(inputs), names(outputs)))
}

pub fn completion(doc: &Document, position: Position) -> Vec<CompletionItem> {
    let offset = doc.offset(position);
    let text = doc.text();
    let line_start = text[..offset].rfind('\n').map_or(0, |k| k + 1);
    let typed = &text[line_start..offset];
    let words: Vec<&str> = typed.split_whitespace().collect();
    let partial = !typed.ends_with(char::is_whitespace) && !typed.is_empty();
    let done = if partial {
        &words[..words.len().saturating_sub(1)]
    } else {
        &words[..]
    };
    // `VARIABLE is [hedges] _`: that variable's terms.
    if let Some(k) = done.iter().rposition(|w| *w == "is")
        && k >= 1
        && done[k + 1..]
            .iter()
            .all(|w| ["not", "very", "somewhat", "extremely", "seldom", "any"].contains(w))
    {
        let variable = done[k - 1].trim_start_matches('(');
        return terms(doc, variable);
    }
    if done.last() == Some(&"uses") {
        return doc
            .symbols
            .occurrences
            .iter()
            .filter_map(|o| match &o.symbol {
                Symbol::TermSet(name) if o.definition => {
                    Some(item(name, CompletionItemKind::MODULE, None))
                }
                _ => None,
            })
            .collect();
    }
    // A table cell: the column's variable's terms.
    if let Some((inputs, outputs)) = table_columns(text, offset) {
        let cells: Vec<&str> = done.iter().copied().filter(|w| !w.ends_with(':')).collect();
        let column = match cells.iter().position(|w| *w == "=>") {
            Some(arrow) => outputs.get(cells.len() - arrow - 1),
            None => inputs.get(cells.len()),
        };
        if let Some(variable) = column {
            return terms(doc, variable);
        }
    }
    let mut items: Vec<CompletionItem> = crate::diagnostic::KEYWORDS
        .iter()
        .chain(JOINERS)
        .map(|k| item(k, CompletionItemKind::KEYWORD, None))
        .collect();
    let c = &doc.controller;
    for v in c.inputs.iter().chain(&c.outputs) {
        items.push(item(
            &v.name,
            CompletionItemKind::VARIABLE,
            Some(format!("[{}, {}]", v.min, v.max)),
        ));
    }
    for shape in SHAPES {
        let signature = format!("{}({})", shape.bbfm, shape.parameters.join(", "));
        items.push(CompletionItem {
            insert_text: Some(format!("{}(", shape.bbfm)),
            ..item(shape.bbfm, CompletionItemKind::FUNCTION, Some(signature))
        });
    }
    items
}

/// Quick fixes: every did-you-mean replaces the name it is about.
pub fn code_actions(doc: &Document, uri: &Uri, range: lsp_types::Range) -> Vec<CodeAction> {
    let (from, to) = (doc.offset(range.start), doc.offset(range.end));
    let mut actions = Vec::new();
    for d in &doc.diagnostics {
        if d.span.end < from || d.span.start > to {
            continue;
        }
        let Some(help) = &d.help else { continue };
        let Some(suggestion) = help
            .split("did you mean `")
            .nth(1)
            .and_then(|rest| rest.split('`').next())
        else {
            continue;
        };
        let edit = TextEdit::new(doc.range(d.span), suggestion.to_string());
        let changes = lsp_types::DocumentChanges::Edits(vec![lsp_types::TextDocumentEdit {
            text_document: lsp_types::OptionalVersionedTextDocumentIdentifier {
                uri: uri.clone(),
                version: None,
            },
            edits: vec![lsp_types::OneOf::Left(edit)],
        }]);
        actions.push(CodeAction {
            title: format!("replace with `{suggestion}`"),
            kind: Some(CodeActionKind::QUICKFIX),
            diagnostics: Some(
                diagnostics(doc)
                    .into_iter()
                    .filter(|l| l.range == doc.range(d.span))
                    .collect(),
            ),
            edit: Some(WorkspaceEdit {
                document_changes: Some(changes),
                ..WorkspaceEdit::default()
            }),
            is_preferred: Some(true),
            ..CodeAction::default()
        });
    }
    actions
}

/// `bbfm fmt` as one edit of the whole text; none for a file that does not parse.
pub fn formatting(doc: &Document) -> Option<Vec<TextEdit>> {
    if doc.format != crate::frontend::Format::Bbfm
        || crate::diagnostic::has_errors(&crate::syntax::parse(doc.text()).1)
    {
        return None;
    }
    let formatted = crate::format::format(doc.text());
    if formatted == doc.text() {
        return Some(Vec::new());
    }
    let end = doc.position(doc.text().len());
    Some(vec![TextEdit::new(
        lsp_types::Range::new(Position::new(0, 0), end),
        formatted,
    )])
}
