//! `[InputN]` and `[OutputN]` sections: name, range and membership functions.

use super::shapes::{self, MfError};
use super::text::{self, Piece, Section};
use super::{Declared, Importer, duplicate, unsupported};
use crate::diagnostic::{Diagnostic, Problem, Severity};
use crate::ir::{Term, Variable};
use crate::membership::{Shape, fis_row, infinity_allowed};
use crate::source::Span;

impl<'a> Importer<'a> {
    pub(super) fn variable(&mut self, section: Section<'a>, output: bool, number: usize) {
        let role = if output { "Output" } else { "Input" };
        let list = if output { &self.outputs } else { &self.inputs };
        let expected = list.len() + 1;
        if number != expected {
            self.diagnostics
                .push(section.title.expected(&format!("`[{role}{expected}]`")));
        }
        let mut declared = Declared {
            variable: Variable {
                name: format!("{}{expected}", role.to_lowercase()),
                min: 0.0,
                max: 1.0,
                step: None,
                term_set: None,
                midpoints: None,
                left_ends: None,
                terms: Vec::new(),
                span: section.title.span,
                universe_span: section.title.span,
                step_span: section.title.span,
            },
            title: section.title,
            named: false,
            ranged: false,
            num_mfs: None,
            kinds: Vec::new(),
        };
        for line in section.lines {
            match text::key_value(line) {
                Ok((key, value)) => self.variable_line(&mut declared, key, value),
                Err(e) => self.diagnostics.push(e),
            }
        }
        if output {
            self.outputs.push(declared);
        } else {
            self.inputs.push(declared);
        }
    }

    fn variable_line(&mut self, declared: &mut Declared<'a>, key: Piece<'a>, value: Piece<'a>) {
        let variable = &mut declared.variable;
        let repeated =
            |seen: bool| seen.then(|| duplicate(format!("the key `{}`", key.text), key.span));
        match key.text {
            "Name" => {
                self.diagnostics.extend(repeated(declared.named));
                declared.named = true;
                match text::name(value) {
                    Ok(name) => {
                        variable.name = name.text.to_string();
                        variable.span = name.span;
                    }
                    Err(e) => self.diagnostics.push(e),
                }
            }
            "Range" => {
                self.diagnostics.extend(repeated(declared.ranged));
                declared.ranged = true;
                match text::vector(value).as_deref() {
                    Ok([(min, _), (max, _)]) => {
                        variable.min = *min;
                        variable.max = *max;
                        variable.universe_span = value.span;
                        variable.step_span = value.span;
                    }
                    Ok(_) => self.diagnostics.push(value.expected("a range `[min max]`")),
                    Err(errors) => self.diagnostics.extend(errors.iter().cloned()),
                }
            }
            // fuzzylite's reader takes `Enabled=` (1 or 0) on a variable.
            "Enabled" => match text::number(value) {
                Ok(1.0) => {}
                Ok(_) => {
                    let construct = format!("a disabled variable (`Enabled={}`)", value.text);
                    self.diagnostics.push(unsupported(construct, value.span));
                }
                Err(e) => self.diagnostics.push(e),
            },
            "NumMFs" => {
                self.diagnostics
                    .extend(repeated(declared.num_mfs.is_some()));
                declared.num_mfs = Some(value);
            }
            _ if key.text.starts_with("MF") => {
                let expected = format!("MF{}", variable.terms.len() + 1);
                if key.text != expected {
                    self.diagnostics
                        .push(key.expected(&format!("`{expected}`, the next membership function")));
                }
                let (term, kind) = self.term(value);
                declared.kinds.push(kind);
                if name_clash(&term, &variable.terms) {
                    self.diagnostics.push(repeated_name(
                        &term,
                        &variable.name,
                        variable.terms.len() + 1,
                    ));
                }
                variable.terms.push(term);
            }
            other => {
                let construct = format!("the key `{other}` in `{}`", declared.title.text);
                self.diagnostics.push(unsupported(construct, key.span));
            }
        }
    }

    /// `'name':'kind',[params]` as a term and where its kind is written; a
    /// broken one becomes a stand-in so that the rules' indices still count
    /// the file's MFs.
    fn term(&mut self, value: Piece<'a>) -> (Term, Piece<'a>) {
        let stand_in = |name: &str, span: Span| Term {
            name: name.to_string(),
            shape: Shape::Constant { value: 0.0 },
            span,
            args_span: span,
            param_spans: Vec::new(),
        };
        let (name, kind, parameters, list) = match membership_function(value) {
            Ok(parts) => parts,
            Err(e) => {
                self.diagnostics.extend(e);
                return (stand_in("", value.span), value);
            }
        };
        if kind.text == "function" {
            // fuzzylite's FIS exporter writes `'function',[FORMULA]`.
            let inner = list.trim();
            let formula = inner
                .text
                .strip_prefix('[')
                .and_then(|t| t.strip_suffix(']'))
                .map(|t| inner.slice(1..1 + t.len()));
            let Some(formula) = formula else {
                self.diagnostics
                    .push(list.expected("a formula in brackets `[...]`"));
                return (stand_in(name.text, name.span), kind);
            };
            return match crate::interchange::build::function_term(formula.text, formula.span) {
                Ok(shape) => (
                    Term {
                        name: name.text.to_string(),
                        shape,
                        span: name.span,
                        args_span: list.span,
                        param_spans: Vec::new(),
                    },
                    kind,
                ),
                Err(diagnostic) => {
                    self.diagnostics.push(diagnostic);
                    (stand_in(name.text, name.span), kind)
                }
            };
        }
        let mut parameters = parameters;
        if let Some(arity) = shapes::arity(kind.text).filter(|&n| parameters.len() > n) {
            let dropped: Vec<(f64, Span)> = parameters
                .split_off(arity)
                .iter()
                .map(|p| (p.0, p.1.span))
                .collect();
            self.diagnostics
                .extend(padding_warning(kind.text, arity, &dropped));
        }
        let values: Vec<f64> = parameters.iter().map(|p| p.0).collect();
        if let Some(errors) = misplaced_infinities(kind.text, &parameters) {
            self.diagnostics.extend(errors);
            return (stand_in(name.text, name.span), kind);
        }
        let construct = match shapes::shape(kind.text, &values) {
            Ok(shape) => {
                let written = shapes::written_position(kind.text, values.len());
                let term = Term {
                    name: name.text.to_string(),
                    shape,
                    span: name.span,
                    args_span: list.span,
                    param_spans: written.iter().map(|&i| parameters[i].1.span).collect(),
                };
                return (term, kind);
            }
            Err(MfError::Arity(arity)) => {
                self.diagnostics.push(
                    Problem::FisCount {
                        what: format!("parameters for `{}`", kind.text),
                        expected: arity,
                        found: values.len(),
                    }
                    .at(list.span),
                );
                return (stand_in(name.text, name.span), kind);
            }
            Err(MfError::Unknown) => format!(
                "the membership function `{}` (neither one of MATLAB's built-in functions nor one of fuzzylite's)",
                kind.text
            ),
            Err(MfError::Pairs) => {
                let expected = "points `x1 y1 x2 y2 ...`, an even number of values";
                self.diagnostics.push(list.expected(expected));
                return (stand_in(name.text, name.span), kind);
            }
            Err(MfError::EmptyLinear) => {
                let expected = "one coefficient per input, then the constant";
                self.diagnostics.push(list.expected(expected));
                return (stand_in(name.text, name.span), kind);
            }
            Err(MfError::Unsupported(condition)) => {
                format!("`{}` with {condition}", kind.text)
            }
        };
        self.diagnostics.push(unsupported(construct, kind.span));
        (stand_in(name.text, name.span), kind)
    }
}

/// An infinite value anywhere but where the shape allows one (binary's
/// direction): each as an error.
fn misplaced_infinities(kind: &str, parameters: &[(f64, Piece)]) -> Option<Vec<Diagnostic>> {
    let shape = fis_row(kind).map(|(row, _)| row.bbfm);
    let positions = shapes::written_position(kind, parameters.len());
    let errors: Vec<Diagnostic> = positions
        .iter()
        .enumerate()
        .filter_map(|(index, &written)| {
            let (value, piece) = parameters.get(written)?;
            let allowed = shape.is_some_and(|s| infinity_allowed(s, index));
            (value.is_infinite() && !allowed).then(|| Problem::NotFinite.at(piece.span))
        })
        .collect();
    (!errors.is_empty()).then_some(errors)
}

/// Older MATLAB versions pad every parameter vector with zeros to the
/// longest of the file (`'trimf',[a b c 0]`); readfis takes the first
/// `arity` values, and so does bbfm. The warning for the `dropped` values
/// (each with its place), if one is not zero: then the file meant something else.
pub(super) fn padding_warning(
    kind: &str,
    arity: usize,
    dropped: &[(f64, Span)],
) -> Option<Diagnostic> {
    let nonzero: Vec<&(f64, Span)> = dropped.iter().filter(|p| p.0 != 0.0).collect();
    let (first, last) = (nonzero.first()?, nonzero.last()?);
    let values: Vec<String> = nonzero.iter().map(|p| p.0.to_string()).collect();
    let mut warning = Problem::FisIrregular {
        construct: format!(
            "`{kind}` takes {arity} parameters, and the value{} {} past them {} not zero",
            if values.len() == 1 { "" } else { "s" },
            values.join(" "),
            if values.len() == 1 { "is" } else { "are" },
        ),
        tool: "MATLAB's readfis does".into(),
        reading: format!(
            "readfis takes the first {arity} values and drops the rest (older MATLAB versions pad every vector with zeros); write only the {arity} values `{kind}` takes"
        ),
    }
    .at(Span::new(first.1.start, last.1.end));
    warning.severity = Severity::Warning;
    Some(warning)
}

/// `'name':'kind',[params]`: the name, the kind, each parameter and the list.
type Parts<'a> = (Piece<'a>, Piece<'a>, Vec<(f64, Piece<'a>)>, Piece<'a>);

fn membership_function(value: Piece<'_>) -> Result<Parts<'_>, Vec<Diagnostic>> {
    let (name, rest) = up_to(value, ':').map_err(|e| vec![e])?;
    let (kind, list) = up_to(rest, ',').map_err(|e| vec![e])?;
    if kind.text == "function" {
        // Its "parameters" are a formula, not numbers: read by `term`.
        return Ok((name, kind, Vec::new(), list));
    }
    let parameters = text::vector_with_infinities(list)?;
    Ok((name, kind, parameters, list))
}

/// A name (quoted or bare) and what follows `separator` after it.
fn up_to(piece: Piece, separator: char) -> Result<(Piece, Piece), Diagnostic> {
    let shape = "a membership function `'name':'type',[parameters]`";
    // fuzzylite 6 writes `'binarymf,[...]` without the closing quote, and
    // its reader drops every quote: read the name as bare after the open one.
    let unclosed = piece.text.starts_with('\'')
        && piece.text[1..]
            .find('\'')
            .is_none_or(|close| piece.text[1..1 + close].contains(separator));
    if unclosed {
        return up_to(piece.slice(1..piece.text.len()), separator);
    }
    let (name, rest) = if piece.text.starts_with('\'') {
        let close = piece.text[1..]
            .find('\'')
            .ok_or_else(|| piece.expected(shape))?;
        (
            piece.slice(1..1 + close),
            piece.slice(close + 2..piece.text.len()).trim(),
        )
    } else {
        let at = piece
            .text
            .find(separator)
            .ok_or_else(|| piece.expected(shape))?;
        (piece.slice(0..at).trim(), piece.slice(at..piece.text.len()))
    };
    match rest.text.strip_prefix(separator) {
        Some(after) if !name.text.is_empty() => Ok((
            name,
            rest.slice(rest.text.len() - after.len()..rest.text.len())
                .trim(),
        )),
        _ => Err(piece.expected(shape)),
    }
}

/// MATLAB and fuzzylite accept a membership function name twice: a rule
/// names MFs by number, so each rule means the one it numbers (bbfm's rule
/// text cannot say which, so `bbfm import` refuses such a file by name).
fn repeated_name(term: &Term, variable: &str, number: usize) -> Diagnostic {
    let mut warning = Problem::FisIrregular {
        construct: format!(
            "the membership function name `{}` of `{variable}` is given twice",
            term.name
        ),
        tool: "MATLAB and fuzzylite do".into(),
        reading: format!(
            "FIS rules name membership functions by number: a rule's `{number}` means this one (MF{number}) whatever its name; rename one to write the engine as a rule file"
        ),
    }
    .at(term.span);
    warning.severity = Severity::Warning;
    warning
}

/// Whether a term of `terms` has `term`'s name.
fn name_clash(term: &Term, terms: &[Term]) -> bool {
    !term.name.is_empty() && terms.iter().any(|t| t.name == term.name)
}
