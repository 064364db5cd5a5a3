use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L014",
    name: "constant-behaviour",
    default: Level::Warn,
    summary: "a behaviour that asks for the same output term whatever its inputs",
    doc: "What it does: reports a behaviour whose rules, for some output, all conclude the same term (with at least two rules, or one rule that does not depend on the inputs).

Why is this bad? Its output set is that one term clipped at varying heights: the value it asks for never changes, only how firmly, so its rule table is doing no work for that output. Often a column was filled in by copy and paste.

Example:
    table (rho) => (u) {
      N => M
      M => M
      F => M
    }   # u is always M",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    for (b, behaviour) in c.behaviours.iter().enumerate() {
        for (o, output) in c.outputs.iter().enumerate() {
            let terms: Vec<usize> = behaviour
                .rules
                .iter()
                .flat_map(|r| {
                    r.consequents
                        .iter()
                        .filter(|k| k.output == o)
                        .map(|k| k.term)
                })
                .collect();
            let Some(&first) = terms.first() else {
                continue;
            };
            let unconditional = behaviour.rules.len() == 1
                && context
                    .cells(&behaviour.rules[0])
                    .is_some_and(|cells| cells.iter().all(Option::is_none));
            if terms.iter().all(|&t| t == first) && (terms.len() > 1 || unconditional) {
                findings.push(
                    Finding::new(
                        behaviour.span,
                        format!(
                            "every rule of `{}` concludes `{}` is {}",
                            behaviour.name, output.name, output.terms[first].name
                        ),
                        "constant output",
                    )
                    .help(format!(
                        "vary the `{}` column, or drop it from this behaviour",
                        output.name
                    ))
                    .about(b, None),
                );
            }
        }
    }
}
