//! The IR every reader builds: an engine of rule blocks becomes one
//! behaviour per block under the aggregate fusion, judged by its own tool's
//! rules rather than bbfm's coverage lint.

use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::Hedge;
use crate::ir::{
    AggregateOutput, Antecedent, Behaviour, Consequent, Controller, Fusion, HedgedConclusion,
    IR_VERSION, Operators, Rule, Variable,
};
use crate::source::Span;

/// `value`, read at `span`, if it is a finite number (or an infinity where
/// `infinity_allowed`, binary's direction): NaN and infinities are E0201 at
/// the number, as the rule language reports them.
// Read once per number, so a large error costs nothing worth boxing.
#[allow(clippy::result_large_err)]
pub fn finite(value: f64, span: Span, infinity_allowed: bool) -> Result<f64, Diagnostic> {
    if value.is_finite() || (infinity_allowed && value.is_infinite()) {
        Ok(value)
    } else {
        Err(Problem::NotFinite.at(span))
    }
}

/// fuzzylite's `Function` term of formula `text` (written at `span`).
// Read once per term, so a large error costs nothing worth boxing.
#[allow(clippy::result_large_err)]
pub fn function_term(text: &str, span: Span) -> Result<crate::membership::Shape, Diagnostic> {
    match super::fuzzylite_formula::parse(text) {
        Ok(formula) => Ok(crate::membership::Shape::Function { formula }),
        Err(why) => Err(Problem::FormulaSyntax { why }.at(span)),
    }
}

/// An error for each name a function term's formula reads that is neither
/// `x` nor a variable of the engine (at the term's formula).
pub fn unknown_formula_names(inputs: &[Variable], outputs: &[Variable]) -> Vec<Diagnostic> {
    let known: Vec<&str> = inputs
        .iter()
        .chain(outputs)
        .map(|v| v.name.as_str())
        .collect();
    let mut diagnostics = Vec::new();
    for term in inputs.iter().chain(outputs).flat_map(|v| &v.terms) {
        if let crate::membership::Shape::Function { formula } = &term.shape {
            for name in crate::ir::formula::unknown_names(formula, &known) {
                diagnostics.push(
                    Problem::UnknownFormulaName {
                        name,
                        known: known.iter().map(|k| k.to_string()).collect(),
                    }
                    .at(term.args_span),
                );
            }
        }
    }
    diagnostics
}

/// A rule as a reader parsed it: all of the IR's rule but its label and place.
#[derive(Debug, PartialEq)]
pub struct ParsedRule {
    pub antecedent: Antecedent,
    pub consequents: Vec<Consequent>,
    pub weight: f64,
    pub weight_span: Span,
}

impl ParsedRule {
    /// The rule labelled `label`, written at `span`.
    pub fn labelled(self, label: String, span: Span) -> Rule {
        Rule {
            label,
            antecedent: self.antecedent,
            consequents: self.consequents,
            weight: self.weight,
            allow: Vec::new(),
            span,
            weight_span: self.weight_span,
        }
    }
}

/// `condition` under the hedges written before its term, left to right
/// (`None` for `not`): they apply right to left, `not very T` is `not (very T)`.
pub fn hedged(mut condition: Antecedent, hedges: Vec<Option<Hedge>>) -> Antecedent {
    for h in hedges.into_iter().rev() {
        condition = match h {
            None => Antecedent::Not(Box::new(condition)),
            Some(h) => Antecedent::Hedged(h, Box::new(condition)),
        };
    }
    condition
}

/// A rule block as a behaviour, written at `span`.
pub fn behaviour(name: String, operators: Operators, rules: Vec<Rule>, span: Span) -> Behaviour {
    Behaviour {
        name,
        threshold: 0.0,
        operators,
        rules,
        // An imported engine is judged by its own tool's rules, not bbfm's coverage lint.
        partial: true,
        allow: Vec::new(),
        span,
        threshold_span: span,
    }
}

/// The engine: every behaviour, in order, under the aggregate fusion with
/// one setting per output.
pub fn controller(
    inputs: Vec<Variable>,
    outputs: Vec<Variable>,
    behaviours: Vec<Behaviour>,
    settings: Vec<AggregateOutput>,
    hedged_conclusions: Vec<HedgedConclusion>,
) -> Controller {
    let (mut inputs, mut outputs) = (inputs, outputs);
    crate::ir::formula::resolve(&mut inputs, &mut outputs);
    Controller {
        version: IR_VERSION,
        inputs,
        outputs,
        fusion: Fusion::Aggregate {
            behaviours: (0..behaviours.len()).collect(),
            outputs: settings,
            hedged_conclusions,
        },
        behaviours,
        alternatives: Vec::new(),
        selected: None,
        tuning: Default::default(),
    }
}
