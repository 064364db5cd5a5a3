use super::context::{Conclusions, conflict};
use super::{Context, Finding, Findings, Level, Lint};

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

fn check(context: &Context, findings: &mut Findings) {
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        if findings.allowed_in(b) {
            continue;
        }
        let rows = context.rows(b);
        let conclusions = Conclusions::new(context, b);
        for later in rows.conjunctions() {
            for &earlier in rows.same_as(later).iter().take_while(|&&e| e < later) {
                if !conflict(conclusions.of(earlier), conclusions.of(later)) {
                    continue;
                }
                let (first, second) = (&behaviour.rules[earlier], &behaviour.rules[later]);
                findings.pair(b, later, earlier, || {
                    let differences = context.differing_conclusions(first, second);
                    let condition = context.describe_cells(rows.cells(later).unwrap_or_default());
                    Finding::new(
                        second.span,
                        format!(
                            "{} and rule {} have the same conditions ({}) but conclude {}",
                            context.rule_name(b, later),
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
                });
            }
        }
    }
}
