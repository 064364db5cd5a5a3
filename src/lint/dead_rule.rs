use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L007",
    name: "dead-rule",
    default: Level::Warn,
    summary: "a rule that never fires above epsilon anywhere",
    doc: "What it does: computes the highest strength a rule can reach. For a conjunction of cells that is exact up to sampling: the weight times the minimum over its cells of each term's maximum over its universe (401+ samples). For an expression it is the maximum over the coarse product grid of the inputs it reads. Reports rules that never exceed epsilon (0.01).

Why is this bad? A rule that never fires does nothing: a term peaks outside its universe, an expression contradicts itself (`x is A and x is not A` with A crisp), or a weight is 0. Whatever the author meant it to do does not happen.

Example:
    rule r: if d_f is N and d_f is F then u is S   # N and F never overlap",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        for (r, rule) in behaviour.rules.iter().enumerate() {
            let best = context.strongest(b, r);
            if best <= context.settings.epsilon {
                findings.push(
                    Finding::new(
                        rule.span,
                        format!(
                            "{} never fires above {}: its strength is at most {}",
                            context.rule_name(b, r),
                            context.settings.epsilon,
                            num(best)
                        ),
                        "dead rule",
                    )
                    .help("check its terms' parameters and universes, and its weight")
                    .about(b, Some(r)),
                );
            }
        }
    }
}
