use super::{Context, Finding, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L016",
    name: "discontinuous-rules",
    default: Level::Hint,
    summary: "neighbouring condition cells whose conclusions jump by more than one term",
    doc: "What it does: finds two table rows (or plain conjunction rules) of a behaviour whose conditions are the same except in one input, where they use neighbouring terms (next to each other when the terms are ordered by where they peak), and whose conclusions for some output are more than one term apart in that output's order. Reported as a hint: some jumps are deliberate.

Why is this bad? As the input crosses from one term to its neighbour, the requested output jumps across a whole term: the command changes abruptly, and near the crossover both requests are active at once (see `overlapping-conflict`). Smooth controllers change by at most one term between neighbouring cells.

Example:
    N Z => S Zo
    N P => S LPo   # alpha Z -> P, omega Zo -> LPo skips Po",
    check,
};

fn check(context: &Context) -> Vec<Finding> {
    let c = context.controller;
    let input_rank: Vec<Vec<usize>> = context.fine_inputs.iter().map(rank).collect();
    let output_rank: Vec<Vec<usize>> = context.fine_outputs.iter().map(rank).collect();
    let mut findings = Vec::new();
    for (b, behaviour) in c.behaviours.iter().enumerate() {
        for pair in context.cell_pairs(b) {
            let (earlier, later, c1, c2) = (pair.earlier, pair.later, &pair.first, &pair.second);
            let differing: Vec<usize> = (0..c1.len()).filter(|&i| c1[i] != c2[i]).collect();
            let [input] = differing[..] else { continue };
            let (Some(t1), Some(t2)) = (c1[input], c2[input]) else {
                continue;
            };
            if input_rank[input][t1].abs_diff(input_rank[input][t2]) != 1 {
                continue;
            }
            let (r1, r2) = (&behaviour.rules[earlier], &behaviour.rules[later]);
            for k1 in &r1.consequents {
                let Some(k2) = r2.consequents.iter().find(|k| k.output == k1.output) else {
                    continue;
                };
                let jump =
                    output_rank[k1.output][k1.term].abs_diff(output_rank[k1.output][k2.term]);
                if jump <= 1 {
                    continue;
                }
                let (iv, ov) = (&c.inputs[input], &c.outputs[k1.output]);
                findings.push(
                    Finding::new(
                        r2.span,
                        format!(
                            "{} and rule {} differ only in `{}` ({} vs {}, neighbours) but `{}` jumps from {} to {}",
                            context.rule_name(b, later),
                            r1.label,
                            iv.name,
                            iv.terms[t1].name,
                            iv.terms[t2].name,
                            ov.name,
                            ov.terms[k1.term].name,
                            ov.terms[k2.term].name
                        ),
                        format!("{jump} terms apart"),
                    )
                    .note(r1.span, format!("rule {}", r1.label))
                    .help("if the jump is not deliberate, conclude a term in between")
                    .about_pair(b, later, earlier),
                );
            }
        }
    }
    findings
}

/// Each term's rank when the terms are ordered by position.
fn rank(samples: &super::context::Sampled) -> Vec<usize> {
    let order = samples.order();
    let mut rank = vec![0; order.len()];
    for (r, t) in order.into_iter().enumerate() {
        rank[t] = r;
    }
    rank
}
