//! One FLL rule, `if A then B [with W]`, into the IR's antecedent,
//! consequents and weight. `and` binds tighter than `or`, as in fuzzylite;
//! hedges apply right to left (`not very T` is `not (very T)`). A term name
//! that a variable repeats means its last term, as in pyfuzzylite (it looks
//! terms up in a dict built in order).

// A rule fails at most once, so a large error costs nothing worth boxing.
#![allow(clippy::result_large_err)]

use crate::diagnostic::{Diagnostic, MAX_NESTING, Problem};
use crate::fuzzy::{Hedge, Vocabulary};
use crate::interchange::build;
use crate::ir::{Antecedent, Consequent, Variable};
use crate::source::Span;

/// A word of the rule with its place in the file.
#[derive(Debug, Clone, Copy)]
struct Token<'a> {
    text: &'a str,
    span: Span,
}

/// What the rule parser needs to know of the engine.
pub struct Names<'a> {
    pub inputs: &'a [Variable],
    pub outputs: &'a [Variable],
}

/// A parsed rule and the hedges of its conclusions.
pub struct ParsedRule {
    pub rule: build::ParsedRule,
    /// Per consequent, its hedges in the order they apply.
    pub conclusion_hedges: Vec<Vec<Hedge>>,
}

/// Parses the rule text `text`, which starts at byte `offset` of the file.
pub fn parse(text: &str, offset: usize, names: &Names) -> Result<ParsedRule, Diagnostic> {
    let tokens = tokenize(text, offset);
    let mut parser = Parser {
        tokens,
        at: 0,
        depth: 0,
        names,
        end: Span::new(offset + text.len(), offset + text.len()),
    };
    parser.expect("if")?;
    let antecedent = parser.disjunction()?;
    parser.expect("then")?;
    let (mut consequents, mut conclusion_hedges) = (Vec::new(), Vec::new());
    loop {
        let (consequent, hedges) = parser.conclusion()?;
        consequents.push(consequent);
        conclusion_hedges.push(hedges);
        if !parser.eat("and") {
            break;
        }
    }
    let (mut weight, mut weight_span) = (1.0, Span::default());
    if parser.eat("with") {
        let token = parser.next("a weight")?;
        weight = token.text.parse().map_err(|_| syntax("a weight", token))?;
        weight = build::finite(weight, token.span, false)?;
        weight_span = token.span;
    }
    if let Some(token) = parser.peek() {
        return Err(syntax("the end of the rule", token));
    }
    Ok(ParsedRule {
        rule: build::ParsedRule {
            antecedent,
            consequents,
            weight,
            weight_span,
        },
        conclusion_hedges,
    })
}

fn tokenize(text: &str, offset: usize) -> Vec<Token<'_>> {
    let mut tokens = Vec::new();
    let mut start = None;
    for (i, c) in text
        .char_indices()
        .chain(std::iter::once((text.len(), ' ')))
    {
        let parenthesis = c == '(' || c == ')';
        if c.is_whitespace() || parenthesis {
            if let Some(s) = start.take() {
                tokens.push(Token {
                    text: &text[s..i],
                    span: Span::new(offset + s, offset + i),
                });
            }
            if parenthesis {
                tokens.push(Token {
                    text: &text[i..i + 1],
                    span: Span::new(offset + i, offset + i + 1),
                });
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    tokens
}

fn syntax(expected: &str, token: Token) -> Diagnostic {
    Problem::FllSyntax {
        expected: expected.into(),
        found: token.text.into(),
    }
    .at(token.span)
}

fn hedge(word: &str) -> Option<Option<Hedge>> {
    if word == "not" {
        return Some(None);
    }
    Hedge::from_name(word).map(Some)
}

/// The variable a proposition of a condition names.
#[derive(Clone, Copy)]
enum Place {
    Input(usize),
    Output(usize),
}

struct Parser<'a, 'n> {
    tokens: Vec<Token<'a>>,
    at: usize,
    /// Brackets open around the token at `at`.
    depth: usize,
    names: &'n Names<'n>,
    end: Span,
}

impl<'a> Parser<'a, '_> {
    fn peek(&self) -> Option<Token<'a>> {
        self.tokens.get(self.at).copied()
    }

    fn next(&mut self, expected: &str) -> Result<Token<'a>, Diagnostic> {
        let token = self.peek().ok_or_else(|| {
            Problem::FllSyntax {
                expected: expected.into(),
                found: "the end of the line".into(),
            }
            .at(self.end)
        })?;
        self.at += 1;
        Ok(token)
    }

    fn eat(&mut self, word: &str) -> bool {
        let found = self.peek().is_some_and(|t| t.text == word);
        self.at += usize::from(found);
        found
    }

    fn expect(&mut self, word: &str) -> Result<(), Diagnostic> {
        let token = self.next(&format!("`{word}`"))?;
        if token.text == word {
            Ok(())
        } else {
            Err(syntax(&format!("`{word}`"), token))
        }
    }

    fn disjunction(&mut self) -> Result<Antecedent, Diagnostic> {
        self.chain("or", Self::conjunction, Antecedent::Or)
    }

    fn conjunction(&mut self) -> Result<Antecedent, Diagnostic> {
        self.chain("and", Self::primary, Antecedent::And)
    }

    /// `part (word part)*`: one part as it is, several joined by `join`.
    fn chain(
        &mut self,
        word: &str,
        part: fn(&mut Self) -> Result<Antecedent, Diagnostic>,
        join: fn(Vec<Antecedent>) -> Antecedent,
    ) -> Result<Antecedent, Diagnostic> {
        let mut parts = vec![part(self)?];
        while self.eat(word) {
            parts.push(part(self)?);
        }
        Ok(if parts.len() == 1 {
            parts.remove(0)
        } else {
            join(parts)
        })
    }

    fn primary(&mut self) -> Result<Antecedent, Diagnostic> {
        if let Some(open) = self.peek().filter(|t| t.text == "(") {
            // As the rule language and FCL: no input exhausts the stack.
            if self.depth == MAX_NESTING {
                return Err(Problem::TooDeep { limit: MAX_NESTING }.at(open.span));
            }
            self.at += 1;
            self.depth += 1;
            let inner = self.disjunction();
            self.depth -= 1;
            let inner = inner?;
            self.expect(")")?;
            return Ok(inner);
        }
        let variable = self.next("a variable")?;
        // An output in a condition reads the degree its term has so far.
        let place = if let Some(input) = self
            .names
            .inputs
            .iter()
            .position(|v| v.name == variable.text)
        {
            Place::Input(input)
        } else if let Some(output) = self
            .names
            .outputs
            .iter()
            .position(|v| v.name == variable.text)
        {
            Place::Output(output)
        } else {
            return Err(Problem::FllUnknownName {
                what: "input variable",
                name: variable.text.into(),
            }
            .at(variable.span));
        };
        self.expect("is")?;
        let mut hedges = Vec::new();
        loop {
            let token = self.next("a term")?;
            if let Some(h) = hedge(token.text) {
                if hedges.len() == MAX_NESTING {
                    let limit = MAX_NESTING;
                    return Err(Problem::TooManyHedges { limit }.at(token.span));
                }
                hedges.push(h);
                continue;
            }
            let condition = if token.text == "any" {
                // fuzzylite's `any` is 1 whatever the input: an empty conjunction.
                Antecedent::And(Vec::new())
            } else {
                let terms = match place {
                    Place::Input(input) => &self.names.inputs[input].terms,
                    Place::Output(output) => &self.names.outputs[output].terms,
                };
                let term = term_index(terms, &variable, &token)?;
                match place {
                    Place::Input(input) => Antecedent::Is { input, term },
                    Place::Output(output) => Antecedent::OutputIs { output, term },
                }
            };
            return Ok(build::hedged(condition, hedges));
        }
    }

    /// `OUTPUT is [HEDGE...] TERM`, with its hedges in the order they apply.
    fn conclusion(&mut self) -> Result<(Consequent, Vec<Hedge>), Diagnostic> {
        let variable = self.next("an output variable")?;
        let output = self
            .names
            .outputs
            .iter()
            .position(|v| v.name == variable.text)
            .ok_or_else(|| {
                Problem::FllUnknownName {
                    what: "output variable",
                    name: variable.text.into(),
                }
                .at(variable.span)
            })?;
        self.expect("is")?;
        let mut hedges = Vec::new();
        let mut token = self.next("a term")?;
        while let Some(h) = hedge(token.text) {
            let Some(h) = h else {
                return Err(Problem::FllUnsupported {
                    construct: "the hedge `not` in a conclusion".into(),
                }
                .at(token.span));
            };
            if hedges.len() == MAX_NESTING {
                let limit = MAX_NESTING;
                return Err(Problem::TooManyHedges { limit }.at(token.span));
            }
            hedges.push(h);
            token = self.next("a term")?;
        }
        if token.text == "any" {
            return Err(Problem::FllUnsupported {
                construct: "the hedge `any` in a conclusion".into(),
            }
            .at(token.span));
        }
        // Written left to right, applied right to left.
        hedges.reverse();
        let terms = &self.names.outputs[output].terms;
        let term = term_index(terms, &variable, &token)?;
        Ok((Consequent { output, term }, hedges))
    }
}

/// The term `token` names among `terms`; fuzzylite means the last of a
/// repeated name.
fn term_index(
    terms: &[crate::ir::Term],
    variable: &Token,
    term: &Token,
) -> Result<usize, Diagnostic> {
    terms
        .iter()
        .rposition(|t| t.name == term.text)
        .ok_or_else(|| {
            Problem::FllUnknownName {
                what: "term",
                name: format!("{}.{}", variable.text, term.text),
            }
            .at(term.span)
        })
}
