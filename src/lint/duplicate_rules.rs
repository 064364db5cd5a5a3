use super::{Context, Finding, Findings, Level, Lint};
use std::collections::HashMap;

pub const LINT: Lint = Lint {
    code: "L001",
    name: "duplicate-rules",
    default: Level::Warn,
    summary: "two rules of a behaviour have the same conditions and the same conclusions",
    doc: "What it does: finds pairs of table rows (or plain conjunction rules) in one behaviour whose condition cells are identical, don't cares included, and whose conclusions are identical too.

Why is this bad? The second rule changes nothing (max-min aggregation takes the same clipped set twice); it is usually a copy-and-paste slip that hides the rule that was meant to be written there.

Example:
    3: M N N => M Po
    7: M N N => M Po   # duplicate of rule 3",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        if findings.allowed_in(b) {
            continue;
        }
        let rows = context.rows(b);
        // Per class of identical cells, the first rule of each conclusion.
        let mut first: HashMap<(usize, Vec<Option<usize>>), usize> = HashMap::new();
        for later in rows.conjunctions() {
            let second = &behaviour.rules[later];
            let class = rows.same_as(later)[0];
            let earlier = *first
                .entry((class, context.conclusions(second)))
                .or_insert(later);
            if earlier == later {
                continue;
            }
            let first = &behaviour.rules[earlier];
            findings.pair(b, later, earlier, || {
                Finding::new(
                    second.span,
                    format!(
                        "{} duplicates rule {}",
                        context.rule_name(b, later),
                        first.label
                    ),
                    "same conditions and conclusions",
                )
                .note(first.span, format!("rule {} says the same", first.label))
                .help(format!(
                    "remove rule {}, or change it into the rule that was meant",
                    second.label
                ))
            });
        }
    }
}
