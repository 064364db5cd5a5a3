use super::context::num;
use super::coverage::{Covering, Gaps, describe_grid, uncovered};
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L019",
    name: "weak-coverage",
    default: Level::Warn,
    summary: "part of the input space where a behaviour's strongest rule fires far below its rules' usual strength",
    doc: "What it does: on the grid of `coverage-gap`, finds the points where the behaviour's strongest rule fires above epsilon (0.01; below it is a coverage gap) but below a tenth of the usual peak strength of its rules (the median over its rules of the highest strength each can reach), groups them by the combination of terms that dominate there, and reports each combination once with a witness input. Silent for a behaviour declared `partial`.

Why is this bad? A rule firing at 0.011 counts as covering the point, but the behaviour's set there is a sliver that the next-strongest conclusion, a tolerance or a lower-priority behaviour easily outweighs: the decision is made by whichever neighbouring rule leaks furthest, not by a rule written for the case. It usually means a row is missing: the combination of dominant terms has no rule of its own.

Example:
    table (rho, alpha) => (u, omega) {
      M LP => M LPo
      M Z  => M Zo
      # M LN deleted: at rho = 0.9, alpha = -pi the strongest rule fires at 0.011
    }",
    check,
};

/// A point is weakly covered below this share of the usual strength.
const WEAK_SHARE: f64 = 0.1;

/// At most this many combinations are reported per behaviour.
const MAX_REPORTED: usize = 12;

/// The median of the highest strength each rule of behaviour `b` can reach.
fn usual_strength(context: &Context, b: usize) -> f64 {
    let rules = context.controller.behaviours[b].rules.len();
    let mut peaks: Vec<f64> = (0..rules)
        .map(|r| context.strongest(b, r))
        .filter(|p| p.is_finite())
        .collect();
    if peaks.is_empty() {
        return 0.0;
    }
    peaks.sort_by(f64::total_cmp);
    peaks[peaks.len() / 2]
}

/// A point's sample indices as one number, for the set of coverage gaps.
fn code(index: &[usize], sizes: &[usize]) -> u64 {
    index.iter().zip(sizes).fold(0u64, |c, (&k, &n)| {
        c.wrapping_mul(n as u64).wrapping_add(k as u64)
    })
}

fn check(context: &Context, findings: &mut Findings) {
    let epsilon = context.settings.epsilon;
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        if behaviour.partial || behaviour.rules.is_empty() || findings.allowed_in(b) {
            continue;
        }
        let usual = usual_strength(context, b);
        let floor = WEAK_SHARE * usual;
        if floor <= epsilon {
            continue;
        }
        let inputs = context.inputs_of(b);
        let samples = &context.coarse_inputs;
        let sizes: Vec<usize> = inputs.iter().map(|&i| samples[i].points.len()).collect();
        let covering = |above: f64| -> Vec<Covering> {
            (0..behaviour.rules.len())
                .map(|rule| Covering {
                    behaviour: b,
                    rule,
                    at_least: behaviour.threshold,
                    above,
                })
                .collect()
        };
        // The points no rule covers at all are `coverage-gap`'s.
        let mut gaps = std::collections::HashSet::new();
        uncovered(context, &covering(epsilon), &inputs, samples, |index| {
            gaps.insert(code(index, &sizes));
        });
        let mut weak = Gaps::new(&inputs);
        uncovered(context, &covering(floor), &inputs, samples, |index| {
            if !gaps.contains(&code(index, &sizes)) {
                weak.add(samples, index);
            }
        });
        if weak.is_empty() {
            continue;
        }
        let grid = describe_grid(context, &inputs, samples);
        let merged = weak.merged(context);
        let total = merged.len();
        for (k, (combination, witness, count)) in merged.into_iter().enumerate().take(MAX_REPORTED)
        {
            let mut finding = Finding::new(
                behaviour.span,
                format!(
                    "the strongest rule of `{}` fires below {} (a tenth of its rules' usual {}) where {}",
                    behaviour.name,
                    num(floor),
                    num(usual),
                    Gaps::describe(context, &inputs, &combination)
                ),
                format!(
                    "weakly covered at {} sample points, e.g. {}",
                    count,
                    Gaps::witness(context, &inputs, &witness)
                ),
            )
            .help(format!(
                "add a rule for this combination of terms, or widen the terms of the rules beside it (grid: {grid})"
            ))
            .about(b, None);
            if k + 1 == MAX_REPORTED && total > MAX_REPORTED {
                finding.message.push_str(&format!(
                    " (and {} more weakly covered combinations)",
                    total - MAX_REPORTED
                ));
            }
            findings.push(finding);
        }
    }
}
