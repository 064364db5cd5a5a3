//! The plain evaluator: the paper's equations applied to the IR directly, with
//! no tables, no rule grouping and no reuse of buffers.
//!
//! It exists to be obviously right, as the oracle the compiled engine is tested
//! against (and, later, any fast path). It shares only the definitions of the
//! shapes and of the output grids with the engine.

use crate::ir::{Antecedent, Controller, Fusion, TieBreak, Variable};

/// The decision for `inputs` (in input order), or the name of a NaN input.
pub fn decide(controller: &Controller, inputs: &[f64]) -> Result<Vec<f64>, String> {
    let mut x = Vec::with_capacity(inputs.len());
    for (variable, &value) in controller.inputs.iter().zip(inputs) {
        if value.is_nan() {
            return Err(variable.name.clone());
        }
        x.push(value.clamp(variable.min, variable.max));
    }
    // Eq. (9): H for every rule of every behaviour.
    let strengths: Vec<Vec<f64>> = controller
        .behaviours
        .iter()
        .map(|b| {
            b.rules
                .iter()
                .map(|r| r.weight * truth(&r.antecedent, controller, &x))
                .collect()
        })
        .collect();
    let active: Vec<bool> = controller
        .behaviours
        .iter()
        .zip(&strengths)
        .map(|(b, h)| h.iter().cloned().fold(0.0, f64::max) >= b.threshold)
        .collect();
    let Fusion::Lexicographic {
        priority,
        tolerance,
        tiebreaks,
        ..
    } = &controller.fusion;
    let mut decision = Vec::new();
    for (o, output) in controller.outputs.iter().enumerate() {
        let points = output.grid_len();
        // Each term on the grid, once per decision (a cache, not a table: the
        // tests run this evaluator on 100,000 situations).
        let sampled: Vec<Vec<f64>> = output
            .terms
            .iter()
            .map(|term| {
                (0..points)
                    .map(|j| output.sampled_membership(term, j))
                    .collect()
            })
            .collect();
        let mut remaining: Vec<usize> = (0..points).collect();
        for &b in priority {
            let behaviour = &controller.behaviours[b];
            if !active[b] || !behaviour.concludes_on(o) || remaining.len() == 1 {
                continue;
            }
            // Eq. (10): the max over the rules of the clipped consequents.
            let mu = |j: usize| -> f64 {
                let mut value = 0.0f64;
                for (rule, &h) in behaviour.rules.iter().zip(&strengths[b]) {
                    for c in rule.consequents.iter().filter(|c| c.output == o) {
                        value = value.max(h.min(sampled[c.term][j]));
                    }
                }
                value
            };
            let values: Vec<f64> = (0..points).map(mu).collect();
            let best = remaining.iter().map(|&j| values[j]).fold(0.0, f64::max);
            if best > 0.0 {
                remaining.retain(|&j| values[j] >= best - tolerance);
            }
        }
        decision.push(output.grid_point(pick(output, tiebreaks[o], &remaining)));
    }
    Ok(decision)
}

fn truth(antecedent: &Antecedent, controller: &Controller, x: &[f64]) -> f64 {
    match antecedent {
        Antecedent::Is { input, term } => controller.inputs[*input].terms[*term]
            .shape
            .membership(x[*input]),
        Antecedent::Not(inner) => 1.0 - truth(inner, controller, x),
        Antecedent::And(parts) => parts
            .iter()
            .map(|p| truth(p, controller, x))
            .fold(1.0, f64::min),
        Antecedent::Or(parts) => parts
            .iter()
            .map(|p| truth(p, controller, x))
            .fold(0.0, f64::max),
    }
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
