use super::context::{covers, num};
use super::{Context, Finding, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L003",
    name: "overlapping-conflict",
    default: Level::Warn,
    summary: "two rules fire together strongly but ask for barely overlapping outputs",
    doc: "What it does: the graded version of `conflicting-rules`. For two conjunction rules of one behaviour whose conditions differ (and neither covers the other), it computes how strongly they can fire together, sup over the inputs of min(H1, H2) (per input, the sup of the min of the two cells' memberships, sampled on 401+ points of the universe; the min over inputs), and how much their consequents overlap, sup over the output grid of min(B1, B2). It reports pairs that fire together above 0.6 (neighbouring terms of a partition cross at about 0.5, so 0.6 means the two conditions overlap more than neighbours do) while their consequents overlap at 0.1 or less, with the input where they both fire and the two conclusions.

Why is this bad? Where both fire, the behaviour's output set has two separate peaks of similar height: the fusion picks one by the tie-break or by a lower priority, and a small change of input flips the command between them. This is how a robot oscillates in front of a symmetric obstacle.

Example:
    3: M N N => M Po
    6: N N M => M No   # both fire at 0.7 where d_l = d_r = 0.6, if N and M overlap that much",
    check,
};

fn check(context: &Context) -> Vec<Finding> {
    let settings = context.settings;
    let mut findings = Vec::new();
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        for pair in context.cell_pairs(b) {
            let (earlier, later, c1, c2) = (pair.earlier, pair.later, &pair.first, &pair.second);
            if covers(c1, c2) || covers(c2, c1) {
                continue; // identical or shadowed: the other lints say it
            }
            let (r1, r2) = (&behaviour.rules[earlier], &behaviour.rules[later]);
            let mut together = 1.0f64;
            let mut witness = Vec::new();
            for (input, (t1, t2)) in c1.iter().zip(c2).enumerate() {
                let samples = &context.fine_inputs[input];
                let (height, at) = match (t1, t2) {
                    (None, None) => continue,
                    (Some(t), None) | (None, Some(t)) => samples.peak(*t),
                    (Some(a), Some(b)) => samples.overlap(*a, *b),
                };
                together = together.min(height);
                witness.push(format!(
                    "{} = {}",
                    context.controller.inputs[input].name,
                    num(at)
                ));
            }
            // Each rule's strength is its weight times its condition.
            together *= r1.weight.min(r2.weight);
            if together <= settings.overlap {
                continue;
            }
            for c in &r1.consequents {
                let Some(other) = r2.consequents.iter().find(|o| o.output == c.output) else {
                    continue;
                };
                if other.term == c.term {
                    continue;
                }
                let (apart, at) = context.fine_outputs[c.output].overlap(c.term, other.term);
                if apart > settings.consequent_overlap {
                    continue;
                }
                let output = &context.controller.outputs[c.output];
                findings.push(
                    Finding::new(
                        r2.span,
                        format!(
                            "{} and rule {} both fire at {} (at {}) but ask for `{}` {} and {}, which overlap only {} (at {} = {})",
                            context.rule_name(b, later),
                            r1.label,
                            num(together),
                            witness.join(", "),
                            output.name,
                            output.terms[c.term].name,
                            output.terms[other.term].name,
                            num(apart),
                            output.name,
                            num(at)
                        ),
                        "conflicts with an overlapping rule",
                    )
                    .note(r1.span, format!("rule {}", r1.label))
                    .help("make the conditions overlap less (narrower terms), or the conclusions agree more")
                    .about_pair(b, later, earlier),
                );
            }
        }
    }
    findings
}
