//! Takagi-Sugeno and Tsukamoto checks: a `linear` term's value comes from
//! the inputs (and a `function` term's that reads variables from them), a
//! function term divides by no known zero, so only a weighted defuzzifier of the aggregate fusion may
//! evaluate it; a weighted defuzzifier needs the aggregate fusion; its type
//! must be inferable, and a Tsukamoto output's terms monotonic.

use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::{Strategy, Vocabulary, WeightedType};
use crate::ir::{Controller, Fusion, Variable};
use crate::membership::Shape;

pub fn check(controller: &Controller, diagnostics: &mut Vec<Diagnostic>) {
    for input in &controller.inputs {
        for term in input.terms.iter().filter(|t| t.shape.depends_on_inputs()) {
            diagnostics.push(
                Problem::LinearOnInput {
                    term: name(input, &term.name),
                    shape: term.shape.name(),
                }
                .at(term.span),
            );
        }
    }
    for variable in controller.inputs.iter().chain(&controller.outputs) {
        for term in &variable.terms {
            if let Shape::Function { formula } = &term.shape {
                for _ in formula.zero_divisors() {
                    diagnostics.push(
                        Problem::FormulaDivisionByZero {
                            term: name(variable, &term.name),
                        }
                        .at(term.args_span),
                    );
                }
            }
        }
    }
    for output in &controller.outputs {
        for term in &output.terms {
            if let Shape::Linear { coefficients, .. } = &term.shape
                && coefficients.len() != controller.inputs.len()
            {
                diagnostics.push(
                    Problem::LinearArity {
                        term: name(output, &term.name),
                        inputs: controller.inputs.len(),
                        found: coefficients.len(),
                    }
                    .at(term.args_span),
                );
            }
        }
    }
    let fusions = std::iter::once(&controller.fusion)
        .chain(controller.alternatives.iter().map(|a| &a.fusion));
    for fusion in fusions {
        match fusion {
            Fusion::Aggregate { outputs, .. } => {
                for (o, setting) in outputs.iter().enumerate() {
                    let Some(output) = controller.outputs.get(o) else {
                        continue;
                    };
                    if !setting.defuzzifier.is_weighted() {
                        let why = format!(
                            "the output is defuzzified by `{}`, which samples a set",
                            setting.defuzzifier.name()
                        );
                        linear_not_weighted(output, &why, diagnostics);
                        continue;
                    }
                    weighted_output(controller, o, setting.weighted, diagnostics);
                }
            }
            Fusion::Blend { defuzzifiers, .. } => {
                for (output, method) in controller.outputs.iter().zip(defuzzifiers) {
                    if method.is_weighted() {
                        diagnostics.push(
                            Problem::WeightedOutsideAggregate {
                                output: output.name.clone(),
                                defuzzifier: method.name(),
                                fusion: Strategy::Blend,
                            }
                            .at(output.span),
                        );
                    }
                }
                for output in &controller.outputs {
                    linear_not_weighted(output, "the blend fusion samples it", diagnostics);
                }
            }
            Fusion::Lexicographic { .. } => {
                for output in &controller.outputs {
                    linear_not_weighted(output, "the lexicographic fusion samples it", diagnostics);
                }
            }
        }
    }
}

fn name(variable: &Variable, term: &str) -> String {
    format!("{}.{term}", variable.name)
}

fn linear_not_weighted(output: &Variable, why: &str, diagnostics: &mut Vec<Diagnostic>) {
    for term in output.terms.iter().filter(|t| t.shape.depends_on_inputs()) {
        diagnostics.push(
            Problem::LinearNotWeighted {
                term: name(output, &term.name),
                why: why.into(),
                shape: term.shape.name(),
            }
            .at(term.span),
        );
    }
}

/// The type of weighted output `o` must be known, and a Tsukamoto output's
/// concluded terms monotonic (pyfuzzylite raises otherwise).
fn weighted_output(
    controller: &Controller,
    o: usize,
    given: WeightedType,
    diagnostics: &mut Vec<Diagnostic>,
) {
    let output = &controller.outputs[o];
    let concluded = controller.concluded_terms(o);
    let weighted = match given {
        WeightedType::Automatic => {
            match WeightedType::infer(concluded.iter().map(|&t| &output.terms[t].shape)) {
                Ok(kind) => kind,
                Err((first, second)) => {
                    let kind = |k: WeightedType| match k {
                        WeightedType::TakagiSugeno => "Takagi-Sugeno (constant, linear)",
                        WeightedType::Tsukamoto => "Tsukamoto (monotonic)",
                        WeightedType::Automatic => "other",
                    };
                    diagnostics.push(
                        Problem::MixedWeightedTerms {
                            output: output.name.clone(),
                            first: kind(first).into(),
                            second: kind(second).into(),
                        }
                        .at(output.span),
                    );
                    return;
                }
            }
        }
        given => given,
    };
    if weighted != WeightedType::Tsukamoto {
        return;
    }
    for &t in &concluded {
        let term = &output.terms[t];
        if !term.shape.is_monotonic() {
            diagnostics.push(
                Problem::TsukamotoNotMonotonic {
                    term: name(output, &term.name),
                    shape: term.shape.name(),
                }
                .at(term.span),
            );
        }
    }
}
