use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};
use crate::ir::{Antecedent, Fusion};

pub const LINT: Lint = Lint {
    code: "L017",
    name: "constant-context",
    default: Level::Warn,
    summary: "a blend context whose truth cannot vary",
    doc: "What it does: for every blend fusion (the default and the named ones), reports a `context` whose every tested term is constant over its input's universe (it varies by at most the lint epsilon on the fine grid), so the behaviour's weight is the same in every situation.

Why is this bad? A context is a meta-rule: it is there to weigh a behaviour by the situation. One that cannot vary is a fixed weight in disguise: under `combine sets` it only caps the behaviour's sets, under `combine values` it only scales its share, and a term that reads as a situation (\"an obstacle is near\") suggests a role the context does not play. Usually a term or an input was mistyped.

Example:
    input d in [0, 4] { N = sigmoid(-10, 8) }    # 1 everywhere on [0, 4]
    fusion cdb: blend { context avoid if d is N }",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    let fusions = std::iter::once((None, &c.fusion)).chain(
        c.alternatives
            .iter()
            .map(|a| (Some(a.name.as_str()), &a.fusion)),
    );
    for (name, fusion) in fusions {
        let Fusion::Blend { contexts, .. } = fusion else {
            continue;
        };
        for meta in contexts {
            if !constant(&meta.condition, context) {
                continue;
            }
            let behaviour = &c.behaviours[meta.behaviour].name;
            let fusion = name.map_or("the default fusion".to_string(), |n| {
                format!("fusion `{n}`")
            });
            findings.push(
                Finding::new(
                    meta.span,
                    format!(
                        "the context of `{behaviour}` in {fusion} cannot vary: every term it tests is constant over its input's universe, so the weight is always about {}",
                        num(truth_at_min(&meta.condition, context))
                    ),
                    "constant weight",
                )
                .help("test a term that changes over the input's universe, or drop the context (weight 1)")
                .about(meta.behaviour, None),
            );
        }
    }
}

/// Whether every term the condition tests varies by at most epsilon.
fn constant(condition: &Antecedent, context: &Context) -> bool {
    match condition {
        Antecedent::Is { input, term } => {
            let samples = &context.fine_inputs[*input].memberships[*term];
            let (lo, hi) = samples
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &m| {
                    (lo.min(m), hi.max(m))
                });
            hi - lo <= context.settings.epsilon
        }
        // An output's degree depends on the other rules: not judged constant.
        Antecedent::OutputIs { .. } => false,
        Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => constant(inner, context),
        Antecedent::And(parts) | Antecedent::Or(parts) => {
            parts.iter().all(|p| constant(p, context))
        }
    }
}

/// The condition's truth with every input at the first fine sample (its minimum).
fn truth_at_min(condition: &Antecedent, context: &Context) -> f64 {
    match condition {
        Antecedent::Is { input, term } => context.fine_inputs[*input].memberships[*term][0],
        Antecedent::OutputIs { .. } => 0.0,
        Antecedent::Not(inner) => 1.0 - truth_at_min(inner, context),
        Antecedent::Hedged(hedge, inner) => hedge.apply(truth_at_min(inner, context)),
        Antecedent::And(parts) => parts
            .iter()
            .map(|p| truth_at_min(p, context))
            .fold(1.0, f64::min),
        Antecedent::Or(parts) => parts
            .iter()
            .map(|p| truth_at_min(p, context))
            .fold(0.0, f64::max),
    }
}
