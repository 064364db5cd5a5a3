use super::{Context, Finding, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L002",
    name: "conflicting-rules",
    default: Level::Warn,
    summary: "two rules of a behaviour have the same conditions but different conclusions",
    doc: "What it does: finds pairs of table rows (or plain conjunction rules) in one behaviour whose condition cells are identical, don't cares included, but which conclude different terms for the same output.

Why is this bad? Both rules fire with the same strength everywhere, so the behaviour's output set is the union of two different requests: the lexicographic fusion sees a plateau spanning both, and which one the robot follows depends on lower priorities and the tie-break, not on the rule base. In the paper's Table 1, rules 1 and 5 (N N F) ask for Po and LNo.

Example:
    1: N N F - => S Po
    5: N N F - => M LNo   # conflicts with rule 1 on u and omega",
    check,
};

fn check(context: &Context) -> Vec<Finding> {
    let mut findings = Vec::new();
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        for pair in context.cell_pairs(b) {
            if pair.first != pair.second {
                continue;
            }
            let (first, second) = (&behaviour.rules[pair.earlier], &behaviour.rules[pair.later]);
            let differences = context.differing_conclusions(first, second);
            if differences.is_empty() {
                continue;
            }
            let condition = context.describe_cells(&pair.second);
            findings.push(
                Finding::new(
                    second.span,
                    format!(
                        "{} and rule {} have the same conditions ({}) but conclude {}",
                        context.rule_name(b, pair.later),
                        first.label,
                        if condition.is_empty() {
                            "none".into()
                        } else {
                            condition
                        },
                        differences.join(" and ")
                    ),
                    "conflicting conclusions",
                )
                .note(first.span, format!("rule {}", first.label))
                .help("keep one of the two, or make their conditions differ")
                .about_pair(b, pair.later, pair.earlier),
            );
        }
    }
    findings
}
