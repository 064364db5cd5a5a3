use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L012",
    name: "near-duplicate-terms",
    default: Level::Warn,
    summary: "two terms of a variable that are nearly identical",
    doc: "What it does: compares every pair of terms of a variable on 401+ samples of its universe and reports pairs whose memberships never differ by more than 0.05.

Why is this bad? Two names for the same fuzzy set make rules that look different but behave the same, and usually mean a parameter was copied without being changed.

Example:
    P  = gaussian(0.8, 0.3)
    LP = gaussian(0.82, 0.3)   # nearly identical to P",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let near = context.settings.near_identical;
    for (variable, samples) in context.sampled_variables() {
        // Terms with the very same samples form a class; past the cap, a pair
        // is counted from its classes alone, so 8,000 copies of one term take
        // milliseconds instead of comparing 32 million pairs sample by sample.
        let mut classes = std::collections::HashMap::new();
        let class: Vec<usize> = samples
            .memberships
            .iter()
            .enumerate()
            .map(|(k, m)| {
                let bits: Vec<u64> = m.iter().map(|x| x.to_bits()).collect();
                *classes.entry(bits).or_insert(k)
            })
            .collect();
        let mut near_classes = std::collections::HashMap::new();
        for b in 0..variable.terms.len() {
            for a in 0..b {
                let (ma, mb) = (&samples.memberships[a], &samples.memberships[b]);
                if findings.full() {
                    // Only counted: stop at the first sample that tells them apart.
                    let close = class[a] == class[b]
                        || *near_classes.entry((class[a], class[b])).or_insert_with(|| {
                            !ma.iter().zip(mb).any(|(x, y)| (x - y).abs() > near)
                        });
                    if close {
                        findings.count(None, None, None);
                    }
                    continue;
                }
                let difference = ma
                    .iter()
                    .zip(mb)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
                if difference <= near {
                    let (ta, tb) = (&variable.terms[a], &variable.terms[b]);
                    findings.push(
                        Finding::new(
                            tb.span,
                            format!(
                                "terms `{}` and `{}` of `{}` differ by at most {} anywhere",
                                ta.name,
                                tb.name,
                                variable.name,
                                num(difference)
                            ),
                            "nearly identical",
                        )
                        .note(ta.span, format!("`{}`", ta.name))
                        .help("remove one, or move them apart"),
                    );
                }
            }
        }
    }
}
