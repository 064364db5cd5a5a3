use super::context::{Conclusions, and, and_either, conflict, ones};
use super::{Context, Finding, Findings, Level, Lint};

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

fn check(context: &Context, findings: &mut Findings) {
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        if findings.allowed_in(b) {
            continue;
        }
        let rows = context.rows(b);
        let conclusions = Conclusions::new(context, b);
        let mut general_rules = Vec::new();
        for specific in rows.conjunctions() {
            let cells = rows.cells(specific).unwrap_or_default();
            // The rules equal to this one or don't care in every input.
            rows.matching(
                behaviour.rules.len(),
                &mut general_rules,
                |input, set| match cells[input] {
                    None => and(set, rows.having(input, None)),
                    Some(t) => {
                        and_either(set, rows.having(input, None), rows.having(input, Some(t)))
                    }
                },
            );
            // Identical cells are the other lints' business: cleared from the
            // set first, so 6,000 copies of one row cost bit clears, not 36
            // million searches.
            for &same in rows.same_as(specific) {
                if let Some(word) = general_rules.get_mut(same / 64) {
                    *word &= !(1u64 << (same % 64));
                }
            }
            for general in ones(&general_rules) {
                let (g, s) = (&behaviour.rules[general], &behaviour.rules[specific]);
                // A lighter general rule does not fire at least as strongly.
                if conclusions.weights[general] < conclusions.weights[specific]
                    || !conflict(conclusions.of(general), conclusions.of(specific))
                {
                    continue;
                }
                findings.pair(b, specific, general, || {
                    let differences = context.differing_conclusions(g, s);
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
                });
            }
        }
    }
}
