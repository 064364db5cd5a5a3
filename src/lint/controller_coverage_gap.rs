use super::context::Sampled;
use super::coverage::{Covering, Gaps, describe_grid, uncovered};
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L006",
    name: "controller-coverage-gap",
    default: Level::Warn,
    summary: "part of the input space where no behaviour is active",
    doc: "What it does: samples every input any behaviour reads at each term's peak (the first point where it is maximal), at the midpoints between neighbouring peaks, on both sides of every point of the fine grid where the dominant term changes (where neighbouring terms cross, the weakest places of a partition) and at both ends of the universe, and at each point of the product checks that at least one behaviour is active (its strongest rule fires at or above its threshold, and above epsilon 0.01). Uncovered points are grouped by dominant terms as in `coverage-gap`.

Why is this bad? Where no behaviour is active, every output set is ignored and the command is the tie-break over the whole domain (e.g. full speed, straight on): the controller has no idea what to do there. Behaviours declared `partial` are allowed gaps of their own, but the controller as a whole must cover the space.

Example: obstacle avoidance `partial` with threshold 0.4 and goal reaching with a rule only for rho N: far from the target with nothing near, nobody decides.",
    check,
};

const MAX_REPORTED: usize = 12;

/// Per input: both ends, each term's peak, and the midpoints between
/// neighbouring peaks (where neighbouring terms cross).
fn landmark_samples(context: &Context) -> Vec<Sampled> {
    context
        .controller
        .inputs
        .iter()
        .zip(&context.fine_inputs)
        .map(|(variable, fine)| {
            let mut peaks: Vec<f64> = (0..variable.terms.len()).map(|t| fine.peak(t).1).collect();
            peaks.sort_by(f64::total_cmp);
            let mut points = vec![variable.min, variable.max];
            points.extend(&peaks);
            points.extend(peaks.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            points.extend(fine.crossings());
            points.sort_by(f64::total_cmp);
            points.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
            Sampled::at(variable, points)
        })
        .collect()
}

fn check(context: &Context, findings: &mut Findings) {
    let behaviours = &context.controller.behaviours;
    if behaviours.is_empty() {
        return;
    }
    let mut used = vec![false; context.controller.inputs.len()];
    for b in 0..behaviours.len() {
        for i in context.inputs_of(b) {
            used[i] = true;
        }
    }
    let inputs: Vec<usize> = (0..used.len()).filter(|&i| used[i]).collect();
    let samples = landmark_samples(context);
    let mut gaps = Gaps::new(&inputs);
    // A behaviour is active where one of its rules reaches its threshold.
    let rules: Vec<Covering> = behaviours
        .iter()
        .enumerate()
        .flat_map(|(b, behaviour)| {
            (0..behaviour.rules.len()).map(move |rule| Covering {
                behaviour: b,
                rule,
                at_least: behaviour.threshold,
                above: context.settings.epsilon,
            })
        })
        .collect();
    uncovered(context, &rules, &inputs, &samples, |index| {
        gaps.add(&samples, index)
    });
    let grid = describe_grid(context, &inputs, &samples);
    let merged = gaps.merged(context);
    let total = merged.len();
    let span = behaviours[0].span;
    let found = merged
        .into_iter()
        .take(MAX_REPORTED)
        .enumerate()
        .map(|(k, (combination, witness, count))| {
            let mut message = format!("no behaviour is active where {}", Gaps::describe(context, &inputs, &combination));
            if k + 1 == MAX_REPORTED && total > MAX_REPORTED {
                message.push_str(&format!(" (and {} more uncovered combinations)", total - MAX_REPORTED));
            }
            Finding::new(span, message, format!("{} sample points, e.g. {}", count, Gaps::witness(context, &inputs, &witness)))
                .help(format!("add rules to a behaviour that should decide here, or lower its threshold (grid: {grid})"))
        })
        .collect::<Vec<_>>();
    found.into_iter().for_each(|f| findings.push(f));
}
