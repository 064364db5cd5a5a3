use super::{Context, Finding, Level, Lint};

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

fn check(context: &Context) -> Vec<Finding> {
    let mut findings = Vec::new();
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        let mut reported = Vec::new();
        for pair in context.cell_pairs(b) {
            let (first, second) = (&behaviour.rules[pair.earlier], &behaviour.rules[pair.later]);
            if pair.first != pair.second
                || reported.contains(&pair.later)
                || context.conclusions(first) != context.conclusions(second)
            {
                continue;
            }
            reported.push(pair.later);
            findings.push(
                Finding::new(
                    second.span,
                    format!(
                        "{} duplicates rule {}",
                        context.rule_name(b, pair.later),
                        first.label
                    ),
                    "same conditions and conclusions",
                )
                .note(first.span, format!("rule {} says the same", first.label))
                .help(format!(
                    "remove rule {}, or change it into the rule that was meant",
                    second.label
                ))
                .about_pair(b, pair.later, pair.earlier),
            );
        }
    }
    findings
}
