use super::{Context, Finding, Findings, Level, Lint};
use crate::ir::Antecedent;

pub const LINT: Lint = Lint {
    code: "L008",
    name: "unused-term",
    default: Level::Warn,
    summary: "a linguistic term that no rule uses",
    doc: "What it does: reports input terms that appear in no rule's condition (nor in any blend context) and output terms that appear in no rule's conclusion. A term of a shared term set is judged per variable.

Why is this bad? An unused term is either dead weight or a sign that a rule was meant to use it (and uses a neighbour instead); it also shifts what the other terms mean to a reader.

Example:
    output u in [0, 1.3] step 0.01 { S = ...  M = ...  L = ...  VL = ... }   # no rule says `VL`",
    check,
};

fn mark(antecedent: &Antecedent, used: &mut [Vec<bool>]) {
    match antecedent {
        Antecedent::Is { input, term } => used[*input][*term] = true,
        Antecedent::OutputIs { .. } => {}
        Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => mark(inner, used),
        Antecedent::And(parts) | Antecedent::Or(parts) => parts.iter().for_each(|p| mark(p, used)),
    }
}

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    let mut inputs: Vec<Vec<bool>> = c
        .inputs
        .iter()
        .map(|v| vec![false; v.terms.len()])
        .collect();
    let mut outputs: Vec<Vec<bool>> = c
        .outputs
        .iter()
        .map(|v| vec![false; v.terms.len()])
        .collect();
    let mut input_read = vec![false; c.inputs.len()];
    for rule in c.behaviours.iter().flat_map(|b| &b.rules) {
        mark(&rule.antecedent, &mut inputs);
        super::context::mark_inputs(&rule.antecedent, &mut input_read);
        for consequent in &rule.consequents {
            outputs[consequent.output][consequent.term] = true;
        }
    }
    for condition in super::context::context_conditions(c) {
        mark(condition, &mut inputs);
        super::context::mark_inputs(condition, &mut input_read);
    }
    let output_set: Vec<bool> = outputs.iter().map(|o| o.iter().any(|u| *u)).collect();
    // A variable no rule reads at all is reported once, by `unused-variable`.
    for (variables, used, any) in [
        (&c.inputs, &inputs, &input_read),
        (&c.outputs, &outputs, &output_set),
    ] {
        for ((variable, used), any) in variables.iter().zip(used).zip(any.iter()) {
            if !any {
                continue;
            }
            for (term, used) in variable.terms.iter().zip(used) {
                if !used {
                    findings.push(
                        Finding::new(
                            term.span,
                            format!(
                                "term `{}` of `{}` is used by no rule",
                                term.name, variable.name
                            ),
                            "unused",
                        )
                        .help("use it in a rule or remove it"),
                    );
                }
            }
        }
    }
}
