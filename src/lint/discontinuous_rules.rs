use super::{Context, Finding, Findings, Level, Lint};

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

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    let input_rank: Vec<Vec<usize>> = context.fine_inputs.iter().map(rank).collect();
    let input_order: Vec<Vec<usize>> = context.fine_inputs.iter().map(|s| s.order()).collect();
    let output_rank: Vec<Vec<usize>> = context.fine_outputs.iter().map(rank).collect();
    let mut key = Vec::new();
    let mut partners = Vec::new();
    for (b, behaviour) in c.behaviours.iter().enumerate() {
        if findings.allowed_in(b) {
            continue;
        }
        let rows = context.rows(b);
        for later in rows.conjunctions() {
            let c2 = rows.cells(later).unwrap_or_default();
            // The earlier rules equal but in one input, with a neighbouring term there.
            partners.clear();
            for (input, cell) in c2.iter().enumerate() {
                let Some(t2) = *cell else { continue };
                let r = input_rank[input][t2];
                let neighbours = [r.checked_sub(1), Some(r + 1)];
                for t1 in neighbours
                    .into_iter()
                    .flatten()
                    .filter_map(|n| input_order[input].get(n).copied())
                {
                    key.clear();
                    key.extend_from_slice(c2);
                    key[input] = Some(t1);
                    let earlier = rows.with_cells(&key);
                    let below = earlier.partition_point(|&e| e < later);
                    partners.extend(earlier[..below].iter().map(|&e| (e, input, t1, t2)));
                }
            }
            partners.sort_unstable();
            for &(earlier, input, t1, t2) in &partners {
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
                    findings.pair(b, later, earlier, || {
                        let (iv, ov) = (&c.inputs[input], &c.outputs[k1.output]);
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
                    });
                }
            }
        }
    }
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
