//! One line of `[Rules]`: `1 -2 0, 3 (0.5) : 1` is "if input 1 is its
//! first MF and input 2 is not its second (input 3 does not matter), then
//! output 1 is its third MF, with weight 0.5", `: 1` joining the conditions
//! with `and` and `: 2` with `or`. A don't care (0) drops out: MATLAB gives
//! it membership 1 under `and` and 0 under `or`, the neutral of each.
//!
//! fuzzylite's FIS files add hedges as fractions of an index (`1.2` is
//! `very` MF 1), in conditions and conclusions; MATLAB writes none, and
//! they are read as fuzzylite does.

use super::text::{Piece, number};
use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::Hedge;
use crate::interchange::build::ParsedRule;
use crate::ir::{Antecedent, Consequent, Variable};

/// What a rule's indices refer to: each variable and how many MFs it has.
pub struct Variables<'a> {
    pub inputs: &'a [Variable],
    pub outputs: &'a [Variable],
}

const SHAPE: &str = "a rule `inputs, outputs (weight) : connective`";

/// A rule line read: the rule, and per consequent the hedges fuzzylite
/// wrote on its conclusion (`1.2` is `very` MF 1), in the order they apply.
pub struct FisRule {
    pub rule: ParsedRule,
    pub conclusion_hedges: Vec<Vec<Hedge>>,
}

/// Parses one rule line; every error of the line, if any.
pub fn parse(line: Piece, variables: &Variables) -> Result<FisRule, Vec<Diagnostic>> {
    let (inputs, rest) = line
        .split_once(',')
        .ok_or_else(|| vec![line.expected(SHAPE)])?;
    let (outputs_weight, connective) = rest
        .split_once(':')
        .ok_or_else(|| vec![rest.expected(SHAPE)])?;
    let open = outputs_weight.text.find('(');
    let close = outputs_weight.text.rfind(')');
    let (outputs, weight_text) = match (open, close) {
        (Some(open), Some(close)) if open < close && close + 1 == outputs_weight.text.len() => (
            outputs_weight.slice(0..open).trim(),
            outputs_weight.slice(open + 1..close).trim(),
        ),
        _ => {
            return Err(vec![
                outputs_weight
                    .end()
                    .expected("a weight in parentheses, `(1)`"),
            ]);
        }
    };
    let mut errors = Vec::new();
    let and = match number(connective) {
        Ok(1.0) => true,
        Ok(2.0) => false,
        _ => {
            errors.push(connective.expected("`1` (and) or `2` (or)"));
            true
        }
    };
    let weight = number(weight_text).unwrap_or_else(|e| {
        errors.push(e);
        1.0
    });
    let mut parts = Vec::new();
    for (input, code) in codes(inputs, variables.inputs, "input", &mut errors) {
        if let Some(part) = condition(input, code, variables.inputs, &mut errors) {
            parts.push(part);
        }
    }
    let (mut consequents, mut conclusion_hedges) = (Vec::new(), Vec::new());
    for (output, code) in codes(outputs, variables.outputs, "output", &mut errors) {
        if let Some((term, hedges)) = conclusion(output, code, variables.outputs, &mut errors) {
            consequents.push(Consequent { output, term });
            conclusion_hedges.push(hedges);
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let antecedent = match (parts.len(), and) {
        (1, _) => parts.remove(0),
        // MATLAB's OR counts each don't care as 0, so a rule of don't cares
        // never fires: "not any", which every writer can say (an empty `or`
        // is no condition the rule language can write).
        (0, false) => Antecedent::Not(Box::new(Antecedent::And(Vec::new()))),
        (_, true) => Antecedent::And(parts),
        (_, false) => Antecedent::Or(parts),
    };
    Ok(FisRule {
        rule: ParsedRule {
            antecedent,
            consequents,
            weight,
            weight_span: weight_text.span,
        },
        conclusion_hedges,
    })
}

/// A rule index as written: its value and place.
struct Code<'a> {
    value: f64,
    piece: Piece<'a>,
}

/// The non-zero indices of one side, one per variable, with the variable's position.
fn codes<'a>(
    side: Piece<'a>,
    variables: &[Variable],
    role: &str,
    errors: &mut Vec<Diagnostic>,
) -> Vec<(usize, Code<'a>)> {
    let words = side.words();
    if words.len() != variables.len() {
        let at = words
            .get(variables.len())
            .map_or(side.end().span, |w| w.span);
        errors.push(
            Problem::FisCount {
                what: format!("{role} indices in this rule"),
                expected: variables.len(),
                found: words.len(),
            }
            .at(at),
        );
        return Vec::new();
    }
    let mut codes = Vec::new();
    for (variable, piece) in words.into_iter().enumerate() {
        match number(piece) {
            Ok(value) if value != 0.0 => codes.push((variable, Code { value, piece })),
            Ok(_) => {}
            Err(e) => errors.push(e),
        }
    }
    codes
}

/// The zero-based MF index of `code` in `variable`, or an error.
fn term_index(code: &Code, variable: &Variable, errors: &mut Vec<Diagnostic>) -> Option<usize> {
    let index = code.value.abs().trunc();
    let count = variable.terms.len();
    if index < 1.0 || index > count as f64 {
        errors.push(
            Problem::FisIndex {
                variable: format!("`{}`", variable.name),
                index: index as usize,
                count,
            }
            .at(code.piece.span),
        );
        return None;
    }
    Some(index as usize - 1)
}

/// fuzzylite's hedge codes: the fraction of an index.
fn hedge(fraction: f64) -> Option<Vec<Hedge>> {
    let near = |target: f64| (fraction - target).abs() < 1e-9;
    Some(if near(0.0) {
        vec![]
    } else if near(0.01) {
        vec![Hedge::Seldom]
    } else if near(0.05) {
        vec![Hedge::Somewhat]
    } else if near(0.2) {
        vec![Hedge::Very]
    } else if near(0.3) {
        vec![Hedge::Extremely]
    } else if near(0.4) {
        vec![Hedge::Very, Hedge::Very]
    } else {
        return None;
    })
}

fn condition(
    input: usize,
    code: Code,
    inputs: &[Variable],
    errors: &mut Vec<Diagnostic>,
) -> Option<Antecedent> {
    let magnitude = code.value.abs();
    let fraction = magnitude - magnitude.trunc();
    // fuzzylite's `any`: true whatever the input.
    let any = (fraction - 0.99).abs() < 1e-9;
    let mut condition = if any {
        if magnitude.trunc() != 0.0 {
            term_index(&code, &inputs[input], errors)?;
        }
        Antecedent::And(Vec::new())
    } else {
        let Some(hedges) = hedge(fraction) else {
            errors.push(
                Problem::FisUnsupported {
                    construct: format!(
                        "the rule index `{}` (a fraction that is no hedge code)",
                        code.piece.text
                    ),
                }
                .at(code.piece.span),
            );
            return None;
        };
        let term = term_index(&code, &inputs[input], errors)?;
        let mut condition = Antecedent::Is { input, term };
        for hedge in hedges {
            condition = Antecedent::Hedged(hedge, Box::new(condition));
        }
        condition
    };
    if code.value < 0.0 {
        condition = Antecedent::Not(Box::new(condition));
    }
    Some(condition)
}

fn conclusion(
    output: usize,
    code: Code,
    outputs: &[Variable],
    errors: &mut Vec<Diagnostic>,
) -> Option<(usize, Vec<Hedge>)> {
    let unsupported = |construct: String| Problem::FisUnsupported { construct }.at(code.piece.span);
    if code.value < 0.0 {
        errors.push(unsupported(format!(
            "a negated conclusion (`{}`: output is not MF {})",
            code.piece.text,
            code.value.abs()
        )));
        return None;
    }
    let fraction = code.value.fract();
    let Some(hedges) = hedge(fraction).filter(|_| (fraction - 0.99).abs() >= 1e-9) else {
        errors.push(unsupported(format!(
            "the conclusion `{}` (a fraction that is no hedge code)",
            code.piece.text
        )));
        return None;
    };
    Some((term_index(&code, &outputs[output], errors)?, hedges))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::Term;
    use crate::membership::Shape;
    use crate::source::Span;

    fn variable(name: &str, terms: usize) -> Variable {
        Variable {
            name: name.into(),
            min: 0.0,
            max: 1.0,
            step: None,
            term_set: None,
            midpoints: None,
            left_ends: None,
            terms: (0..terms)
                .map(|t| Term {
                    name: format!("t{t}"),
                    shape: Shape::Constant { value: 1.0 },
                    span: Span::default(),
                    args_span: Span::default(),
                    param_spans: Vec::new(),
                })
                .collect(),
            span: Span::default(),
            universe_span: Span::default(),
            step_span: Span::default(),
        }
    }

    fn rule(text: &str) -> Result<ParsedRule, Vec<Diagnostic>> {
        fis_rule(text).map(|r| r.rule)
    }

    fn fis_rule(text: &str) -> Result<FisRule, Vec<Diagnostic>> {
        let inputs = [variable("a", 3), variable("b", 2)];
        let outputs = [variable("u", 3), variable("v", 2)];
        parse(
            Piece::new(text, 0),
            &Variables {
                inputs: &inputs,
                outputs: &outputs,
            },
        )
    }

    fn messages(text: &str) -> Vec<String> {
        rule(text)
            .expect_err("errors")
            .into_iter()
            .map(|d| d.message)
            .collect()
    }

    #[test]
    fn indices_become_conditions_and_conclusions() {
        let parsed = rule("1 -2, 3 0 (0.5) : 1").expect("a rule");
        assert_eq!(
            parsed.antecedent,
            Antecedent::And(vec![
                Antecedent::Is { input: 0, term: 0 },
                Antecedent::Not(Box::new(Antecedent::Is { input: 1, term: 1 })),
            ])
        );
        assert_eq!(parsed.consequents, vec![Consequent { output: 0, term: 2 }]);
        assert_eq!(parsed.weight, 0.5);
        assert_eq!(parsed.weight_span, Span::new(11, 14));
        // One condition stands alone; don't cares drop out of an `or`.
        let single = rule("0 2, 1 1 (1) : 2").expect("a rule");
        assert_eq!(single.antecedent, Antecedent::Is { input: 1, term: 1 });
        assert_eq!(single.consequents.len(), 2);
        let all = rule("0 0, 1 0 (1) : 2").expect("a rule");
        assert_eq!(
            all.antecedent,
            Antecedent::Not(Box::new(Antecedent::And(vec![])))
        );
        let always = rule("0 0, 1 0 (1) : 1").expect("a rule");
        assert_eq!(always.antecedent, Antecedent::And(vec![]));
        let matlab_style = rule("1.000 2.000 , 1.000 0.000 (1.000) : 1").expect("a rule");
        assert!(matches!(matlab_style.antecedent, Antecedent::And(_)));
    }

    #[test]
    fn fuzzylite_hedge_codes_are_read() {
        let parsed = rule("1.2 -2.05, 1 0 (1) : 1").expect("a rule");
        assert_eq!(
            parsed.antecedent,
            Antecedent::And(vec![
                Antecedent::Hedged(Hedge::Very, Box::new(Antecedent::Is { input: 0, term: 0 })),
                Antecedent::Not(Box::new(Antecedent::Hedged(
                    Hedge::Somewhat,
                    Box::new(Antecedent::Is { input: 1, term: 1 })
                ))),
            ])
        );
        assert!(rule("1.7 0, 1 0 (1) : 1").is_err());
    }

    #[test]
    fn fuzzylite_hedge_codes_on_conclusions_are_read() {
        let parsed = fis_rule("1 0, 1.3 2.4 (1) : 1").expect("a rule");
        assert_eq!(
            parsed.rule.consequents,
            vec![
                Consequent { output: 0, term: 0 },
                Consequent { output: 1, term: 1 }
            ]
        );
        assert_eq!(
            parsed.conclusion_hedges,
            vec![vec![Hedge::Extremely], vec![Hedge::Very, Hedge::Very]]
        );
    }

    #[test]
    fn every_error_of_a_line_is_reported() {
        assert_eq!(
            messages("4 x, -1 1.7 (w) : 3"),
            vec![
                "expected `1` (and) or `2` (or), found `3`",
                "expected a number, found `w`",
                "expected a number, found `x`",
                "membership function 4 of `a` does not exist: it has 3",
                "bbfm cannot import a negated conclusion (`-1`: output is not MF 1) yet",
                "bbfm cannot import the conclusion `1.7` (a fraction that is no hedge code) yet",
            ]
        );
        assert_eq!(
            messages("1 1 1, 1 1 (1) : 1"),
            vec!["expected 2 input indices in this rule, found 3"]
        );
        assert_eq!(
            messages("1 1 1 1 (1) : 1"),
            vec![
                "expected a rule `inputs, outputs (weight) : connective`, found `1 1 1 1 (1) : 1`"
            ]
        );
        assert_eq!(
            messages("1 1, 1 1 : 1"),
            vec!["expected a weight in parentheses, `(1)`, found `nothing`"]
        );
    }
}
