use super::coverage::{Covering, Gaps, describe_grid, uncovered};
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L005",
    name: "coverage-gap",
    default: Level::Warn,
    summary: "part of the input space where no rule of a behaviour fires",
    doc: "What it does: samples every input the behaviour reads on a grid (9 equal points of each universe, both sides of every place where neighbouring terms cross, and every term's landmarks: a Gaussian's centre and +-1, 2 sigma, a sigmoid's inflection and +-2/|slope|, corners of piecewise shapes), and at each point of the product computes the strongest rule. Points where no rule fires above epsilon (0.01) are grouped by the combination of terms that dominate there (the term of each input with the highest membership) and reported once per combination with one witness input; combinations that differ only in one input and cover all its terms are merged into `any`. Silent for a behaviour declared `partial`.

Why is this bad? Where no rule fires, the behaviour's output set is zero: it has no opinion, so the fusion ignores it there. For a behaviour that must always decide (goal reaching) that is a hole in the controller; for one that is meant to be silent in places (obstacle avoidance when nothing is near), declare it `partial` and let `controller-coverage-gap` check that another behaviour decides there.

Example:
    table (d_l, d_f) => (u) {
      N N => S
      N F => M
    }   # nothing for d_l = F",
    check,
};

/// At most this many gaps are reported per behaviour; the last finding says how many more.
const MAX_REPORTED: usize = 12;

fn check(context: &Context, findings: &mut Findings) {
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        if behaviour.partial || behaviour.rules.is_empty() {
            continue;
        }
        let inputs = context.inputs_of(b);
        let samples = &context.coarse_inputs;
        let mut gaps = Gaps::new(&inputs);
        let rules: Vec<Covering> = (0..behaviour.rules.len())
            .map(|rule| Covering {
                behaviour: b,
                rule,
                // Below its threshold the behaviour is silent too.
                at_least: behaviour.threshold,
                above: context.settings.epsilon,
            })
            .collect();
        uncovered(context, &rules, &inputs, samples, |index| {
            gaps.add(samples, index)
        });
        if gaps.is_empty() {
            continue;
        }
        let grid = describe_grid(context, &inputs, samples);
        let merged = gaps.merged(context);
        let total = merged.len();
        for (k, (combination, witness, count)) in merged.into_iter().enumerate().take(MAX_REPORTED)
        {
            let mut finding = Finding::new(
                behaviour.span,
                format!(
                    "no rule of `{}` fires above {} where {}",
                    behaviour.name,
                    context.settings.epsilon,
                    Gaps::describe(context, &inputs, &combination)
                ),
                format!("uncovered at {} sample points, e.g. {}", count, Gaps::witness(context, &inputs, &witness)),
            )
            .help(format!(
                "add a rule for this case, or declare the behaviour `partial` if it is meant to be silent here (grid: {grid})"
            ))
            .about(b, None);
            if k + 1 == MAX_REPORTED && total > MAX_REPORTED {
                finding.message.push_str(&format!(
                    " (and {} more uncovered combinations)",
                    total - MAX_REPORTED
                ));
            }
            findings.push(finding);
        }
    }
}
