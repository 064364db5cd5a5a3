use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L009",
    name: "unused-variable",
    default: Level::Warn,
    summary: "an input no rule reads, or an output no rule sets",
    doc: "What it does: reports input variables that no rule's condition (nor any blend context) reads and output variables that no rule concludes on.

Why is this bad? An unused input still has to be supplied at every decision; an output that no rule sets is always decided by its tie-break alone, over its whole domain.

Example:
    input e_d in [-1, 1] { ... }   # declared, never used in a rule",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    let mut read = vec![false; c.inputs.len()];
    let mut set = vec![false; c.outputs.len()];
    for rule in c.behaviours.iter().flat_map(|b| &b.rules) {
        super::context::mark_inputs(&rule.antecedent, &mut read);
        for consequent in &rule.consequents {
            set[consequent.output] = true;
        }
    }
    for condition in super::context::context_conditions(c) {
        super::context::mark_inputs(condition, &mut read);
    }
    for (v, r) in c.inputs.iter().zip(read) {
        if !r {
            findings.push(
                Finding::new(
                    v.span,
                    format!("input `{}` is read by no rule", v.name),
                    "unused input",
                )
                .help("use it in a rule or remove it"),
            );
        }
    }
    for (v, s) in c.outputs.iter().zip(set) {
        if !s {
            findings.push(
                Finding::new(
                    v.span,
                    format!("output `{}` is set by no rule", v.name),
                    "unused output",
                )
                .help("without rules its value is always the tie-break over the whole domain"),
            );
        }
    }
}
