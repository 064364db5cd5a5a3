//! The blend fusion (context-dependent blending; the paper's Figure 4) on
//! the dense aggregated sets. Formulas in `ir::blend`: each behaviour's
//! weight is 0 below its threshold, else its context's truth (1 without
//! one); `combine sets` defuzzifies max_b min(w_b, mu_b), `combine values`
//! takes the weighted mean of each set's defuzzified value. Nothing fired:
//! the grid point nearest to 0. No allocation unless a trace is asked for.

use super::Engine;
use super::trace::{BlendShare, BlendTrace};
use crate::fuzzy::{Combine, Defuzzifier, MAXIMUM_TOLERANCE};

impl Engine {
    /// Every behaviour's weight for the last `fire`: 0 for one that does not
    /// take part or is below its threshold.
    pub(super) fn blend_weights(&mut self) {
        let tables = &*self.tables;
        let blend = tables.blend.as_ref().expect("a blend fusion");
        self.weights.fill(0.0);
        for &b in &tables.priority {
            self.weights[b] = match &blend.contexts[b] {
                _ if !self.active[b] => 0.0,
                Some(context) => context.truth(&self.memberships),
                None => 1.0,
            };
        }
    }

    /// The blended value of `output`, and a bit per behaviour taking part
    /// (bit k: the k-th of `Tables::priority`) set when its weight was above
    /// 0 and its set was not all zero. Reads the sets `aggregate_output`
    /// left and the weights of `blend_weights`.
    pub(super) fn fuse_blend(
        &mut self,
        output: usize,
        trace: Option<&mut Option<BlendTrace>>,
    ) -> (f64, u64) {
        let tables = &*self.tables;
        let blend = tables.blend.as_ref().expect("a blend fusion");
        let grid = &tables.outputs[output].grid;
        let method = blend.defuzzifiers[output];
        let outputs = tables.outputs.len();
        let mut narrowed = 0u64;
        let mut shares = Vec::new();
        let value = match blend.combine {
            Combine::Sets => {
                let combined = &mut self.combined[..grid.len()];
                combined.fill(0.0);
                for (position, &b) in tables.priority.iter().enumerate() {
                    let (weight, mu) = (self.weights[b], &self.mu[b * outputs + output]);
                    let mut contributed = false;
                    if weight > 0.0 && !mu.is_empty() {
                        for (c, &m) in combined.iter_mut().zip(mu) {
                            let clipped = weight.min(m);
                            contributed |= clipped > 0.0;
                            *c = c.max(clipped);
                        }
                    }
                    if contributed {
                        narrowed |= 1u64.checked_shl(position as u32).unwrap_or(0);
                    }
                    if trace.is_some() {
                        shares.push((b, weight, contributed, None));
                    }
                }
                defuzzify(grid, combined, method)
            }
            Combine::Values => {
                let (mut sum, mut total) = (0.0, 0.0);
                for (position, &b) in tables.priority.iter().enumerate() {
                    let (weight, mu) = (self.weights[b], &self.mu[b * outputs + output]);
                    let value = (weight > 0.0 && !mu.is_empty())
                        .then(|| defuzzify(grid, mu, method))
                        .flatten();
                    if let Some(v) = value {
                        sum += weight * v;
                        total += weight;
                        narrowed |= 1u64.checked_shl(position as u32).unwrap_or(0);
                    }
                    if trace.is_some() {
                        shares.push((b, weight, value.is_some(), value));
                    }
                }
                (total > 0.0).then(|| sum / total)
            }
        };
        let nothing_fired = value.is_none();
        let value = value.unwrap_or(grid[self.zero_index[output]]);
        if let Some(slot) = trace {
            *slot = Some(BlendTrace {
                combine: blend.combine,
                defuzzifier: method,
                shares: shares
                    .into_iter()
                    .map(|(behaviour, weight, contributed, value)| BlendShare {
                        behaviour,
                        context: blend.contexts[behaviour]
                            .as_ref()
                            .map(|c| c.truth(&self.memberships)),
                        weight,
                        contributed,
                        value,
                    })
                    .collect(),
                combined: (blend.combine == Combine::Sets)
                    .then(|| self.combined[..grid.len()].to_vec()),
                nothing_fired,
            });
        }
        (value, narrowed)
    }
}

/// The grid index nearest to 0, the smaller value on a tie: the blend's
/// output when nothing fires.
pub(super) fn nearest_zero(grid: &[f64]) -> usize {
    let mut best = 0;
    for (j, y) in grid.iter().enumerate() {
        if y.abs() < grid[best].abs() {
            best = j;
        }
    }
    best
}

/// One value for the set `mu` over `grid`, `None` when the set is all zero.
pub fn defuzzify(grid: &[f64], mu: &[f64], method: Defuzzifier) -> Option<f64> {
    let mass: f64 = mu.iter().sum();
    if mass <= 0.0 {
        return None;
    }
    let height = mu.iter().cloned().fold(0.0, f64::max);
    let is_maximal = |m: f64| m >= height - MAXIMUM_TOLERANCE;
    Some(match method {
        Defuzzifier::Centroid => {
            let moment: f64 = grid.iter().zip(mu).map(|(y, m)| y * m).sum();
            moment / mass
        }
        Defuzzifier::Bisector => {
            let mut cumulative = 0.0;
            let mut at = grid.len() - 1;
            for (j, &m) in mu.iter().enumerate() {
                cumulative += m;
                if cumulative >= mass / 2.0 {
                    at = j;
                    break;
                }
            }
            grid[at]
        }
        Defuzzifier::MeanOfMaximum => {
            let (mut sum, mut count) = (0.0, 0usize);
            for (y, &m) in grid.iter().zip(mu) {
                if is_maximal(m) {
                    sum += y;
                    count += 1;
                }
            }
            sum / count as f64
        }
        Defuzzifier::SmallestOfMaximum => {
            let first = mu.iter().position(|&m| is_maximal(m));
            grid[first.expect("the maximum is reached")]
        }
        Defuzzifier::LargestOfMaximum => {
            let last = mu.iter().rposition(|&m| is_maximal(m));
            grid[last.expect("the maximum is reached")]
        }
        // The checker keeps weighted defuzzifiers out of a blend (E0212).
        Defuzzifier::WeightedAverage | Defuzzifier::WeightedSum => return None,
    })
}

#[cfg(test)]
mod tests;
