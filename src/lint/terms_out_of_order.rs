use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L013",
    name: "terms-out-of-order",
    default: Level::Warn,
    summary: "a variable's terms are not declared in the order they lie on the universe",
    doc: "What it does: places each term where it reaches its maximum (the middle of its plateau for a shoulder) and reports a variable whose terms, in declaration order, do not lie left to right.

Why is this bad? Readers and the `discontinuous-rules` lint read neighbouring terms as neighbouring values (N < M < F); a term out of place usually means swapped parameters, e.g. the centres of N and P exchanged.

Example:
    input alpha in [-pi, pi] { N = gaussian(0.8, 0.3)  Z = gaussian(0, 0.1)  P = gaussian(-0.8, 0.3) }",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    for (variable, samples) in context.sampled_variables() {
        let positions: Vec<f64> = (0..variable.terms.len())
            .map(|t| samples.position(t))
            .collect();
        if let Some(k) = (1..positions.len()).find(|&k| positions[k] < positions[k - 1]) {
            let (before, after) = (&variable.terms[k - 1], &variable.terms[k]);
            findings.push(
                Finding::new(
                    after.span,
                    format!(
                        "term `{}` of `{}` lies at {}, left of `{}` declared before it at {}",
                        after.name,
                        variable.name,
                        num(positions[k]),
                        before.name,
                        num(positions[k - 1])
                    ),
                    "out of order",
                )
                .note(before.span, format!("`{}`", before.name))
                .help("declare the terms from the smallest value to the largest, or check their parameters"),
            );
        }
    }
}
