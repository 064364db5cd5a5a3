//! One FCL rule, `IF condition THEN conclusions [WITH weight]`, into the
//! IR's antecedent, consequents and weight.
//!
//! Keywords ignore case. `AND` binds tighter than `OR`, as in fuzzylite;
//! jFuzzyLogic's grammar (`Fcl.g`: `condition : subcondition ((AND|OR)
//! subcondition)*`) reads them left to right at one precedence, so a rule
//! where the two readings differ (`a OR b AND c`) gets a warning. A
//! condition is `x IS [NOT] term`, `NOT condition` or `(condition)`;
//! fuzzylite's hedges (`very`, `somewhat`, `extremely`, `seldom`, `any`)
//! may stand before the term. Conclusions are separated by `,` (IEC) or
//! `AND` (fuzzylite).

// A rule fails at most once, so a large error costs nothing worth boxing.
#![allow(clippy::result_large_err)]

use super::lex::{Kind, Token};
use crate::diagnostic::{Diagnostic, Problem, Severity};
use crate::fuzzy::{Hedge, Vocabulary};
use crate::interchange::build;
use crate::ir::{Antecedent, Consequent, Variable};
use crate::source::Span;

/// A parsed rule, the hedges of each conclusion (in the order they apply),
/// and a warning if its `AND`/`OR` mix reads differently elsewhere.
pub struct ParsedRule {
    pub rule: build::ParsedRule,
    pub conclusion_hedges: Vec<Vec<Hedge>>,
    pub warning: Option<Diagnostic>,
}

/// Parses a rule's tokens (after `RULE name :`) against the declared variables.
pub fn parse(
    tokens: &[Token],
    end: Span,
    inputs: &[Variable],
    outputs: &[Variable],
) -> Result<ParsedRule, Diagnostic> {
    let mut parser = Parser {
        tokens,
        at: 0,
        end,
        inputs,
        outputs,
        mixed: None,
        depth: 0,
    };
    parser.expect("IF")?;
    let antecedent = parser.disjunction()?;
    parser.expect("THEN")?;
    let (mut consequents, mut conclusion_hedges) = (Vec::new(), Vec::new());
    loop {
        let (consequent, hedges) = parser.conclusion()?;
        consequents.push(consequent);
        conclusion_hedges.push(hedges);
        if !(parser.eat("AND") || parser.eat_symbol(",")) {
            break;
        }
    }
    let (mut weight, mut weight_span) = (1.0, Span::default());
    if parser.eat("WITH") {
        let token = parser.next("a weight")?;
        weight = match token.kind {
            Kind::Number => token.text.parse().ok(),
            _ => None,
        }
        .ok_or_else(|| syntax("a weight", token))?;
        weight = crate::interchange::build::finite(weight, token.span, false)?;
        weight_span = token.span;
    }
    if let Some(token) = parser.peek() {
        return Err(syntax("the end of the rule", token));
    }
    let warning = parser.mixed.map(|span| {
        let mut warning = Problem::FclMixedAndOr.at(span);
        warning.severity = Severity::Warning;
        warning
    });
    Ok(ParsedRule {
        rule: build::ParsedRule {
            antecedent,
            consequents,
            weight,
            weight_span,
        },
        conclusion_hedges,
        warning,
    })
}

fn syntax(expected: &str, token: Token) -> Diagnostic {
    Problem::FclSyntax {
        expected: expected.into(),
        found: token.found(),
    }
    .at(token.span)
}

/// `None` for `not`, the hedge otherwise; `None` outside when not a hedge.
fn hedge(token: &Token) -> Option<Option<Hedge>> {
    if token.kind != Kind::Word {
        return None;
    }
    let word = token.text.to_ascii_lowercase();
    if word == "not" {
        return Some(None);
    }
    Hedge::from_name(&word).map(Some)
}

/// Deeper brackets than this are refused rather than risking the stack.
const MAX_DEPTH: usize = crate::diagnostic::MAX_NESTING;

struct Parser<'t, 'a> {
    tokens: &'t [Token<'a>],
    at: usize,
    end: Span,
    inputs: &'t [Variable],
    outputs: &'t [Variable],
    /// Where `OR` is followed by an unbracketed `AND`, if anywhere.
    mixed: Option<Span>,
    depth: usize,
}

impl<'a> Parser<'_, 'a> {
    fn peek(&self) -> Option<Token<'a>> {
        self.tokens.get(self.at).copied()
    }

    fn next(&mut self, expected: &str) -> Result<Token<'a>, Diagnostic> {
        let token = self.peek().ok_or_else(|| {
            Problem::FclSyntax {
                expected: expected.into(),
                found: "the end of the rule".into(),
            }
            .at(self.end)
        })?;
        self.at += 1;
        Ok(token)
    }

    fn eat(&mut self, word: &str) -> bool {
        let found = self.peek().is_some_and(|t| t.is(word));
        self.at += usize::from(found);
        found
    }

    fn eat_symbol(&mut self, symbol: &str) -> bool {
        let found = self.peek().is_some_and(|t| t.is_symbol(symbol));
        self.at += usize::from(found);
        found
    }

    fn expect(&mut self, word: &str) -> Result<(), Diagnostic> {
        let token = self.next(&format!("`{word}`"))?;
        if token.is(word) {
            Ok(())
        } else {
            Err(syntax(&format!("`{word}`"), token))
        }
    }

    fn disjunction(&mut self) -> Result<Antecedent, Diagnostic> {
        let start = self.peek().map(|t| t.span.start).unwrap_or(self.end.start);
        let mut parts = vec![self.conjunction()?];
        while self.eat("OR") {
            let (part, chained) = self.chained_conjunction()?;
            if chained && self.mixed.is_none() {
                let end = self.tokens[self.at - 1].span.end;
                self.mixed = Some(Span::new(start, end));
            }
            parts.push(part);
        }
        Ok(if parts.len() == 1 {
            parts.remove(0)
        } else {
            Antecedent::Or(parts)
        })
    }

    fn conjunction(&mut self) -> Result<Antecedent, Diagnostic> {
        Ok(self.chained_conjunction()?.0)
    }

    /// A conjunction, and whether it chained parts with `AND`.
    fn chained_conjunction(&mut self) -> Result<(Antecedent, bool), Diagnostic> {
        let mut parts = vec![self.unary()?];
        while self.peek().is_some_and(|t| t.is("AND")) {
            self.at += 1;
            parts.push(self.unary()?);
        }
        Ok(if parts.len() == 1 {
            (parts.remove(0), false)
        } else {
            (Antecedent::And(parts), true)
        })
    }

    fn unary(&mut self) -> Result<Antecedent, Diagnostic> {
        self.depth += 1;
        let result = self.unary_inner();
        self.depth -= 1;
        result
    }

    fn unary_inner(&mut self) -> Result<Antecedent, Diagnostic> {
        if self.depth > MAX_DEPTH {
            let token = self.next("a condition")?;
            return Err(Problem::TooDeep { limit: MAX_DEPTH }.at(token.span));
        }
        if self.eat("NOT") {
            return Ok(Antecedent::Not(Box::new(self.unary()?)));
        }
        if self.eat_symbol("(") {
            let inner = self.disjunction()?;
            let close = self.next("`)`")?;
            if !close.is_symbol(")") {
                return Err(syntax("`)`", close));
            }
            return Ok(inner);
        }
        let variable = self.next("a variable")?;
        if variable.kind != Kind::Word {
            return Err(syntax("a variable", variable));
        }
        // An output in a condition is the degree its term has from the
        // rules fired before (fuzzylite's chained engines, as in FLL).
        let input = self.inputs.iter().position(|v| v.name == variable.text);
        let output = self.outputs.iter().position(|v| v.name == variable.text);
        if input.is_none() && output.is_none() {
            return Err(Problem::FclUnknownName {
                what: "variable",
                name: variable.text.into(),
            }
            .at(variable.span));
        }
        self.expect("IS")?;
        let mut hedges = Vec::new();
        let term = loop {
            let token = self.next("a term")?;
            match hedge(&token) {
                Some(_) if hedges.len() == MAX_DEPTH => {
                    let limit = MAX_DEPTH;
                    return Err(Problem::TooManyHedges { limit }.at(token.span));
                }
                Some(h) => hedges.push(h),
                None => break token,
            }
        };
        let condition = if term.is("any") {
            // fuzzylite's `any` is 1 whatever the input: an empty conjunction.
            Antecedent::And(Vec::new())
        } else if let Some(input) = input {
            let index = last_named(&self.inputs[input].terms, term.text)
                .ok_or_else(|| unknown_term(variable, term))?;
            Antecedent::Is { input, term: index }
        } else {
            let output = output.expect("a variable is an input or an output");
            let index = last_named(&self.outputs[output].terms, term.text)
                .ok_or_else(|| unknown_term(variable, term))?;
            Antecedent::OutputIs {
                output,
                term: index,
            }
        };
        Ok(build::hedged(condition, hedges))
    }

    /// `z IS [HEDGE...] c`, or in brackets, with its hedges in the order they apply.
    fn conclusion(&mut self) -> Result<(Consequent, Vec<Hedge>), Diagnostic> {
        let bracketed = self.eat_symbol("(");
        let variable = self.next("an output variable")?;
        let output = self
            .outputs
            .iter()
            .position(|v| v.name == variable.text)
            .ok_or_else(|| {
                Problem::FclUnknownName {
                    what: "output variable",
                    name: variable.text.into(),
                }
                .at(variable.span)
            })?;
        self.expect("IS")?;
        let mut hedges = Vec::new();
        let term = loop {
            let token = self.next("a term")?;
            match hedge(&token) {
                None if token.is("any") => {
                    return Err(Problem::FclUnsupported {
                        construct: "the hedge `any` in a conclusion".into(),
                    }
                    .at(token.span));
                }
                None => break token,
                Some(None) => {
                    return Err(Problem::FclUnsupported {
                        construct: "`not` in a conclusion".into(),
                    }
                    .at(token.span));
                }
                Some(_) if hedges.len() == MAX_DEPTH => {
                    let limit = MAX_DEPTH;
                    return Err(Problem::TooManyHedges { limit }.at(token.span));
                }
                Some(Some(h)) => hedges.push(h),
            }
        };
        // Written left to right, they apply right to left.
        hedges.reverse();
        let index = last_named(&self.outputs[output].terms, term.text)
            .ok_or_else(|| unknown_term(variable, term))?;
        if bracketed {
            let close = self.next("`)`")?;
            if !close.is_symbol(")") {
                return Err(syntax("`)`", close));
            }
        }
        Ok((
            Consequent {
                output,
                term: index,
            },
            hedges,
        ))
    }
}

/// The last term named `name`: a repeated name means the last term, as
/// pyfuzzylite reads FLL and as jFuzzyLogic's map of terms by name keeps it.
fn last_named(terms: &[crate::ir::Term], name: &str) -> Option<usize> {
    terms.iter().rposition(|t| t.name == name)
}

fn unknown_term(variable: Token, term: Token) -> Diagnostic {
    Problem::FclUnknownName {
        what: "term",
        name: format!("{}.{}", variable.text, term.text),
    }
    .at(term.span)
}
