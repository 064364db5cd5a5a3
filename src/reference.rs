//! The plain evaluator: the paper's equations applied to the IR directly, with
//! no tables, no rule grouping and no reuse of buffers.
//!
//! It exists to be obviously right, as the oracle the compiled engine is tested
//! against (and, later, any fast path). It shares only the definitions of the
//! shapes and of the output grids with the engine.

use crate::fuzzy::{
    Combine, Defuzzifier, MAXIMUM_TOLERANCE, TieBreak, WeightedType, fuzzylite_defuzzify_within,
    fuzzylite_degree, weighted_defuzzify,
};
use crate::ir::{
    AggregateOutput, Antecedent, Controller, Fusion, HedgedConclusion, Operators, Variable,
};

/// The decision for `inputs` (in input order), or the name of a NaN input.
pub fn decide(controller: &Controller, inputs: &[f64]) -> Result<Vec<f64>, String> {
    let mut x = Vec::with_capacity(inputs.len());
    for (variable, &value) in controller.inputs.iter().zip(inputs) {
        if value.is_nan() {
            return Err(variable.name.clone());
        }
        x.push(clamp(value, variable.min, variable.max));
    }
    // Eq. (9): H for every rule of every behaviour.
    let strengths: Vec<Vec<f64>> = controller
        .behaviours
        .iter()
        .map(|b| {
            b.rules
                .iter()
                .map(|r| r.weight * truth(&r.antecedent, &b.operators, controller, &x, &[]))
                .collect()
        })
        .collect();
    let active: Vec<bool> = controller
        .behaviours
        .iter()
        .zip(&strengths)
        .map(|(b, h)| h.iter().cloned().fold(0.0, f64::max) >= b.threshold)
        .collect();
    // Each term on each output's grid, once per decision (a cache, not a
    // table: the tests run this evaluator on tens of thousands of situations).
    let weighted = |o: usize| match &controller.fusion {
        Fusion::Aggregate { outputs, .. } => outputs[o].defuzzifier.is_weighted(),
        _ => false,
    };
    // A weighted output has no set: nothing of it is sampled.
    let sampled: Vec<Vec<Vec<f64>>> = controller
        .outputs
        .iter()
        .enumerate()
        .map(|(o, output)| {
            let points = if weighted(o) { 0 } else { output.grid_len() };
            output
                .terms
                .iter()
                .map(|term| {
                    (0..points)
                        .map(|j| output.sampled_membership(term, j))
                        .collect()
                })
                .collect()
        })
        .collect();
    // Eq. (10): behaviour b's set on output o, the max over its rules of the
    // clipped consequents. A rule of strength 0 clips its consequent to 0,
    // which the max over a set starting at 0 ignores: only the rules that fire
    // are visited.
    let set = |b: usize, o: usize| -> Vec<f64> {
        let behaviour = &controller.behaviours[b];
        let mut values = vec![0.0f64; controller.outputs[o].grid_len()];
        for (rule, &h) in behaviour.rules.iter().zip(&strengths[b]) {
            if !fires(h) {
                continue;
            }
            for c in rule.consequents.iter().filter(|c| c.output == o) {
                for (value, &m) in values.iter_mut().zip(&sampled[o][c.term]) {
                    *value = value.max(h.min(m));
                }
            }
        }
        values
    };
    match &controller.fusion {
        Fusion::Aggregate {
            behaviours,
            outputs,
            hedged_conclusions,
        } => Ok(aggregate(
            controller,
            behaviours,
            outputs,
            hedged_conclusions,
            &x,
            &sampled,
        )),
        Fusion::Lexicographic {
            priority,
            tolerance,
            tiebreaks,
            ..
        } => Ok(controller
            .outputs
            .iter()
            .enumerate()
            .map(|(o, output)| {
                let mut remaining: Vec<usize> = (0..output.grid_len()).collect();
                for &b in priority {
                    let behaviour = &controller.behaviours[b];
                    if !active[b] || !behaviour.concludes_on(o) || remaining.len() == 1 {
                        continue;
                    }
                    let values = set(b, o);
                    let best = remaining.iter().map(|&j| values[j]).fold(0.0, f64::max);
                    if best > 0.0 {
                        remaining.retain(|&j| values[j] >= best - tolerance);
                    }
                }
                output.grid_point(pick(output, tiebreaks[o], &remaining))
            })
            .collect()),
        Fusion::Blend {
            behaviours,
            contexts,
            combine,
            defuzzifiers,
        } => {
            // A behaviour below its threshold weighs 0; otherwise its context's truth, or 1.
            let weight = |b: usize| -> f64 {
                if !active[b] {
                    return 0.0;
                }
                contexts.iter().find(|c| c.behaviour == b).map_or(1.0, |c| {
                    truth(&c.condition, &Operators::default(), controller, &x, &[])
                })
            };
            Ok(controller
                .outputs
                .iter()
                .enumerate()
                .map(|(o, output)| {
                    let weighted: Vec<(f64, Vec<f64>)> = behaviours
                        .iter()
                        .filter(|&&b| controller.behaviours[b].concludes_on(o))
                        .map(|&b| (weight(b), set(b, o)))
                        .filter(|(w, mu)| *w > 0.0 && mu.iter().any(|&m| m > 0.0))
                        .collect();
                    let value = match combine {
                        Combine::Sets => {
                            let combined: Vec<f64> = (0..output.grid_len())
                                .map(|j| {
                                    weighted
                                        .iter()
                                        .map(|(w, mu)| w.min(mu[j]))
                                        .fold(0.0, f64::max)
                                })
                                .collect();
                            defuzzify(output, defuzzifiers[o], &combined)
                        }
                        Combine::Values => {
                            let (mut sum, mut total) = (0.0, 0.0);
                            for (w, mu) in &weighted {
                                if let Some(v) = defuzzify(output, defuzzifiers[o], mu) {
                                    sum += w * v;
                                    total += w;
                                }
                            }
                            (total > 0.0).then(|| sum / total)
                        }
                    };
                    value.unwrap_or_else(|| nearest_zero(output))
                })
                .collect())
        }
    }
}

/// Whether a rule of strength `h` adds to its behaviour's sets (a NaN
/// strength, which `check` keeps out, is passed on as it is).
fn fires(h: f64) -> bool {
    h > 0.0 || h.is_nan()
}

/// A set over the output's grid as one value, `None` when it is zero everywhere.
fn defuzzify(output: &Variable, method: Defuzzifier, mu: &[f64]) -> Option<f64> {
    let y = |j: usize| output.grid_point(j);
    let mass: f64 = mu.iter().sum();
    if mass <= 0.0 {
        return None;
    }
    let height = mu.iter().cloned().fold(0.0, f64::max);
    let maximisers: Vec<usize> = (0..mu.len())
        .filter(|&j| mu[j] >= height - MAXIMUM_TOLERANCE)
        .collect();
    Some(match method {
        Defuzzifier::Centroid => {
            let moment: f64 = mu.iter().enumerate().map(|(j, m)| y(j) * m).sum();
            moment / mass
        }
        Defuzzifier::Bisector => {
            let mut cumulative = 0.0;
            let half = (0..mu.len())
                .find(|&j| {
                    cumulative += mu[j];
                    cumulative >= mass / 2.0
                })
                .unwrap_or(mu.len() - 1);
            y(half)
        }
        Defuzzifier::MeanOfMaximum => {
            maximisers.iter().map(|&j| y(j)).sum::<f64>() / maximisers.len() as f64
        }
        Defuzzifier::SmallestOfMaximum => y(maximisers[0]),
        Defuzzifier::LargestOfMaximum => y(maximisers[maximisers.len() - 1]),
        // The checker keeps weighted defuzzifiers out of a blend (E0212).
        Defuzzifier::WeightedAverage | Defuzzifier::WeightedSum => return None,
    })
}

/// The grid point nearest to 0; on a tie the smaller one.
fn nearest_zero(output: &Variable) -> f64 {
    (0..output.grid_len())
        .map(|j| output.grid_point(j))
        .min_by(|a, b| a.abs().total_cmp(&b.abs()))
        .unwrap_or(0.0)
}

/// The truth of a condition under a behaviour's operators (min and max by
/// default, the paper's); `degrees[o][t]` is output `o`'s term `t` so far
/// (an imported rule's `OUTPUT is TERM`), 0 where not given.
fn truth(
    antecedent: &Antecedent,
    ops: &Operators,
    controller: &Controller,
    x: &[f64],
    degrees: &[Vec<f64>],
) -> f64 {
    let part = |p: &Antecedent| truth(p, ops, controller, x, degrees);
    match antecedent {
        Antecedent::Is { input, term } => controller.inputs[*input].terms[*term]
            .shape
            .membership(x[*input]),
        Antecedent::OutputIs { output, term } => degrees
            .get(*output)
            .and_then(|d| d.get(*term))
            .copied()
            .unwrap_or(0.0),
        Antecedent::Not(inner) => 1.0 - part(inner),
        Antecedent::Hedged(hedge, inner) => hedge.apply(part(inner)),
        Antecedent::And(parts) => parts
            .iter()
            .map(part)
            .fold(1.0, |a, b| ops.conjunction.apply(a, b)),
        Antecedent::Or(parts) => parts
            .iter()
            .map(part)
            .fold(0.0, |a, b| ops.disjunction.apply(a, b)),
    }
}

/// A plain fuzzylite engine (`ir::aggregate`), without `lock_previous`:
/// this evaluator keeps no state between decisions. The rules fire in file
/// order, each on the term degrees of the rules before it.
fn aggregate(
    controller: &Controller,
    behaviours: &[usize],
    outputs: &[AggregateOutput],
    hedged: &[HedgedConclusion],
    x: &[f64],
    sampled: &[Vec<Vec<f64>>],
) -> Vec<f64> {
    let mut degrees: Vec<Vec<f64>> = controller
        .outputs
        .iter()
        .map(|o| vec![0.0; o.terms.len()])
        .collect();
    let mut reached: Vec<Vec<bool>> = degrees.iter().map(|d| vec![false; d.len()]).collect();
    // (behaviour, strength, consequents) of every rule that adds its term.
    let mut fired = Vec::new();
    for &b in behaviours {
        let behaviour = &controller.behaviours[b];
        for (r, rule) in behaviour.rules.iter().enumerate() {
            let mut h = rule.weight
                * truth(
                    &rule.antecedent,
                    &behaviour.operators,
                    controller,
                    x,
                    &degrees,
                );
            for (k, c) in rule.consequents.iter().enumerate() {
                // A hedged conclusion hedges this degree and the later ones'.
                let at =
                    |hc: &&HedgedConclusion| (hc.behaviour, hc.rule, hc.consequent) == (b, r, k);
                for hc in hedged.iter().filter(at) {
                    h = hc.hedge.apply(h);
                }
                let h = fuzzylite_degree(h);
                let settings = &outputs[c.output];
                if settings.triggers(h) {
                    let d = &mut degrees[c.output][c.term];
                    *d = settings.aggregation.apply(*d, h);
                    reached[c.output][c.term] = true;
                    fired.push((b, h, *c));
                }
            }
        }
    }
    // What a function term reads: the inputs, then the outputs decided so
    // far (NaN for the later ones: this evaluator has no last decision).
    let mut values: Vec<f64> = x
        .iter()
        .copied()
        .chain(controller.outputs.iter().map(|_| f64::NAN))
        .collect();
    controller
        .outputs
        .iter()
        .enumerate()
        .map(|(o, output)| {
            let settings = outputs[o];
            let mut value = if settings.defuzzifier.is_weighted() {
                let weighted = match settings.weighted {
                    WeightedType::Automatic => {
                        let concluded = controller
                            .behaviours
                            .iter()
                            .flat_map(|b| &b.rules)
                            .flat_map(|r| &r.consequents)
                            .filter(|c| c.output == o)
                            .map(|c| &output.terms[c.term].shape);
                        WeightedType::infer(concluded).unwrap_or(WeightedType::Automatic)
                    }
                    given => given,
                };
                let terms = (0..output.terms.len()).filter(|&t| reached[o][t]).map(|t| {
                    let (w, shape) = (degrees[o][t], &output.terms[t].shape);
                    let z = match (weighted, shape) {
                        (WeightedType::Tsukamoto, shape) => shape.tsukamoto(w).unwrap_or(f64::NAN),
                        (
                            _,
                            crate::membership::Shape::Linear {
                                coefficients,
                                constant,
                            },
                        ) => coefficients.iter().zip(x).map(|(c, v)| c * v).sum::<f64>() + constant,
                        (_, crate::membership::Shape::Function { formula }) => {
                            formula.evaluate(w, &values)
                        }
                        (_, shape) => shape.membership(w),
                    };
                    (w, z)
                });
                weighted_defuzzify(settings.defuzzifier, terms)
            } else {
                let grid: Vec<f64> = (0..output.grid_len())
                    .map(|j| output.grid_point(j))
                    .collect();
                let mut set = vec![0.0; grid.len()];
                let mut any = false;
                for &(b, h, c) in fired.iter().filter(|(_, _, c)| c.output == o) {
                    let implication = controller.behaviours[b].operators.implication;
                    any = true;
                    for (j, value) in set.iter_mut().enumerate() {
                        let activated = implication.apply(h, sampled[o][c.term][j]);
                        *value = settings.aggregation.apply(*value, activated);
                    }
                }
                if any {
                    fuzzylite_defuzzify_within(
                        &grid,
                        &set,
                        settings.defuzzifier,
                        settings.tolerance,
                    )
                } else {
                    f64::NAN
                }
            };
            if value.is_nan() {
                value = settings.default.unwrap_or(f64::NAN);
            }
            if settings.lock_range {
                value = clamp(value, output.min, output.max);
            }
            values[x.len() + o] = value;
            value
        })
        .collect()
}

fn pick(output: &Variable, tiebreak: TieBreak, remaining: &[usize]) -> usize {
    let value = |j: usize| output.grid_point(j);
    match tiebreak {
        TieBreak::Largest => *remaining
            .iter()
            .max_by(|a, b| value(**a).total_cmp(&value(**b)))
            .expect("non-empty"),
        TieBreak::Smallest => *remaining
            .iter()
            .min_by(|a, b| value(**a).total_cmp(&value(**b)))
            .expect("non-empty"),
        TieBreak::Middle => remaining[(remaining.len() - 1) / 2],
        TieBreak::SmallestMagnitude => {
            // Magnitudes closer than a millionth of a step are equal (grid rounding).
            let resolution = output.step.unwrap_or(0.0) * 1e-6;
            let smallest = remaining
                .iter()
                .map(|&j| value(j).abs())
                .fold(f64::INFINITY, f64::min);
            *remaining
                .iter()
                .filter(|&&j| value(j).abs() <= smallest + resolution)
                .min_by(|a, b| value(**a).total_cmp(&value(**b)))
                .expect("non-empty")
        }
    }
}

/// `value.clamp(min, max)`, or `value` for a NaN or empty universe (which
/// `check` reports), where `clamp` panics.
fn clamp(value: f64, min: f64, max: f64) -> f64 {
    if min <= max {
        value.clamp(min, max)
    } else {
        value
    }
}
