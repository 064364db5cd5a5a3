use super::context::covers;
use super::{Context, Finding, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L004",
    name: "shadowed-rule",
    default: Level::Warn,
    summary: "a more general rule (with don't cares) covers a more specific one with different conclusions",
    doc: "What it does: finds a rule whose condition cells are those of another rule of the same behaviour with some cells replaced by don't cares (`-`), when the two conclude different terms for an output.

Why is this bad? Wherever the specific rule fires, the general one fires at least as strongly, so the specific rule can never win on its own: its conclusion is always mixed with the general rule's at equal or greater height. In the paper's Table 1, rule 11 (N N N, alpha don't care) covers rule 19 as printed (N N N LP) and asks for a different speed and turn.

Example:
    11: N N N -  => S Po
    19: N N N LP => L Zo   # shadowed by rule 11",
    check,
};

fn check(context: &Context) -> Vec<Finding> {
    let mut findings = Vec::new();
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        for pair in context.cell_pairs(b) {
            if pair.first == pair.second {
                continue;
            }
            // Either rule may be the general one.
            let (general, specific) = if covers(&pair.first, &pair.second) {
                (pair.earlier, pair.later)
            } else if covers(&pair.second, &pair.first) {
                (pair.later, pair.earlier)
            } else {
                continue;
            };
            let (g, s) = (&behaviour.rules[general], &behaviour.rules[specific]);
            // A lighter general rule does not fire at least as strongly.
            if g.weight < s.weight {
                continue;
            }
            let differences = context.differing_conclusions(g, s);
            if differences.is_empty() {
                continue;
            }
            findings.push(
                Finding::new(
                    s.span,
                    format!(
                        "{} is shadowed by the more general rule {}, which concludes {}",
                        context.rule_name(b, specific),
                        g.label,
                        differences.join(" and ")
                    ),
                    "wherever this rule fires, the general one fires at least as strongly",
                )
                .note(
                    g.span,
                    format!(
                        "rule {} has don't cares where rule {} has terms",
                        g.label, s.label
                    ),
                )
                .help(format!(
                    "give rule {} a term where rule {} is specific, or drop one of them",
                    g.label, s.label
                ))
                .about_pair(b, specific, general),
            );
        }
    }
    findings
}
