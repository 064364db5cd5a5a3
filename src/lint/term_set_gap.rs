use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L010",
    name: "term-set-gap",
    default: Level::Warn,
    summary: "part of a universe where every term of the variable is below epsilon",
    doc: "What it does: samples each variable's universe on 401 equal points plus its terms' landmarks and reports the intervals where every term's membership is at most epsilon (0.01), with their ends.

Why is this bad? An input value in such an interval matches no term, so no rule about that input fires: the behaviour goes silent for a reason that has nothing to do with its rules. For an output, values in the gap can never be asked for.

Example:
    terms distance { N = gaussian(0, 0.2)  F = gaussian(4, 0.5) }   # nothing covers 1 .. 2.5",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    for (variable, samples) in context.sampled_variables() {
        if variable.terms.is_empty() {
            continue;
        }
        let mut gaps: Vec<(f64, f64)> = Vec::new();
        let mut open: Option<(f64, f64)> = None;
        for (k, &x) in samples.points.iter().enumerate() {
            let covered = samples
                .memberships
                .iter()
                .any(|m| m[k] > context.settings.epsilon);
            open = match (covered, open) {
                (false, None) => Some((x, x)),
                (false, Some((a, _))) => Some((a, x)),
                (true, Some(gap)) => {
                    gaps.push(gap);
                    None
                }
                (true, None) => None,
            };
        }
        gaps.extend(open);
        if gaps.is_empty() {
            continue;
        }
        let listed: Vec<String> = gaps
            .iter()
            .map(|(a, b)| {
                if a == b {
                    num(*a)
                } else {
                    format!("[{}, {}]", num(*a), num(*b))
                }
            })
            .collect();
        findings.push(
            Finding::new(
                variable.span,
                format!(
                    "no term of `{}` exceeds {} on {}",
                    variable.name,
                    context.settings.epsilon,
                    listed.join(", ")
                ),
                "term set leaves part of the universe uncovered",
            )
            .help("widen the neighbouring terms or add a term there"),
        );
    }
}
