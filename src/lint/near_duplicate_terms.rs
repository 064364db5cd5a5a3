use super::context::num;
use super::{Context, Finding, Level, Lint};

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

fn check(context: &Context) -> Vec<Finding> {
    let mut findings = Vec::new();
    for (variable, samples) in context.sampled_variables() {
        for b in 0..variable.terms.len() {
            for a in 0..b {
                let difference = samples.memberships[a]
                    .iter()
                    .zip(&samples.memberships[b])
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
                if difference <= context.settings.near_identical {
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
    findings
}
