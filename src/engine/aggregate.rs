//! The aggregate fusion (an imported fuzzylite engine; formulas in
//! `ir::aggregate`): per output, every rule of every taking-part behaviour
//! adds `implication(strength, term)` with the output's s-norm, and the set
//! is defuzzified fuzzylite's way; a weighted output (Takagi-Sugeno,
//! Tsukamoto) is the weighted mean of its terms' values at their degrees.
//! No allocation per decision.

use super::Engine;
use crate::compile::{AggregateOutput, Tables};
use crate::fuzzy::WeightedType;
use crate::fuzzy::{fuzzylite_defuzzify_within, fuzzylite_degree, weighted_defuzzify};

impl Engine {
    /// Every output's value for the strengths of the last `fire`.
    pub(super) fn decide_aggregate(&mut self) {
        if self.tables.degree_slots > 0 {
            self.fire_in_order();
        }
        let tables = &*self.tables;
        let settings = tables.aggregate.as_ref().expect("an aggregate fusion");
        for (output, setting) in settings.iter().enumerate() {
            let table = &tables.outputs[output];
            let mut value = if setting.defuzzifier.is_weighted() {
                // What a function term reads: this decision's values of the
                // outputs before this one, the last decision's of the others
                // (fuzzylite's `variable.value` while it defuzzifies in order).
                let inputs = self.used.len();
                self.formula_values[..inputs].copy_from_slice(&self.used);
                self.formula_values[inputs..].copy_from_slice(&self.previous);
                self.weighted(output, setting)
            } else {
                let set = &mut self.combined[..table.grid.len()];
                set.fill(0.0);
                let mut triggered = false;
                for &b in &tables.priority {
                    let behaviour = &tables.behaviours[b];
                    let implication = behaviour.operators.implication;
                    let strengths = &self.strengths[self.rule_offset[b]..][..behaviour.rules.len()];
                    for rules in behaviour.outputs.iter().filter(|r| r.output == output) {
                        for group in &rules.groups {
                            for &rule in &group.rules {
                                let h = match &behaviour.rules[rule] {
                                    r if r.conclusion_hedges.is_empty() => strengths[rule],
                                    r => {
                                        let at = r.consequents.iter().position(|c| {
                                            c.output == output && c.term == group.term
                                        });
                                        let degree =
                                            r.conclusion_degree(strengths[rule], at.unwrap_or(0));
                                        fuzzylite_degree(degree)
                                    }
                                };
                                if !setting.triggers(h) {
                                    continue;
                                }
                                triggered = true;
                                for (m, &s) in set.iter_mut().zip(&table.samples[group.term]) {
                                    *m = setting.aggregation.apply(*m, implication.apply(h, s));
                                }
                            }
                        }
                    }
                }
                if triggered {
                    let method = setting.defuzzifier;
                    fuzzylite_defuzzify_within(&table.grid, set, method, setting.tolerance)
                } else {
                    f64::NAN
                }
            };
            if value.is_nan() && setting.lock_previous {
                value = self.previous[output];
            }
            if value.is_nan() {
                value = setting.default.unwrap_or(f64::NAN);
            }
            if setting.lock_range {
                value = super::clamp(value, table.min, table.max);
            }
            self.previous[output] = value;
            self.decision[output] = value;
            self.narrowed[output] = 0;
        }
    }

    /// The rules in file order, each adding its strength to its concluded
    /// terms' degrees (after the input memberships); a rule whose condition
    /// reads an output's degree is re-evaluated on the degrees so far.
    fn fire_in_order(&mut self) {
        let tables = &*self.tables;
        let settings = tables.aggregate.as_ref().expect("an aggregate fusion");
        self.memberships[tables.input_terms.len()..].fill(0.0);
        for &b in &tables.priority {
            let behaviour = &tables.behaviours[b];
            for (r, rule) in behaviour.rules.iter().enumerate() {
                let strength = &mut self.strengths[self.rule_offset[b] + r];
                if rule.reads_outputs {
                    let truth = rule
                        .condition
                        .truth_with(&self.memberships, &behaviour.operators);
                    *strength = rule.weight * truth;
                }
                let strength = *strength;
                for (k, c) in rule.consequents.iter().enumerate() {
                    let degree = fuzzylite_degree(rule.conclusion_degree(strength, k));
                    let setting = &settings[c.output];
                    if setting.triggers(degree) {
                        let slot =
                            &mut self.memberships[tables.outputs[c.output].first_degree + c.term];
                        *slot = setting.aggregation.apply(*slot, degree);
                    }
                }
            }
        }
    }

    /// A weighted output's value from its terms' degrees (`fire_in_order`).
    fn weighted(&self, output: usize, setting: &AggregateOutput) -> f64 {
        let tables = &*self.tables;
        let table = &tables.outputs[output];
        let degrees = &self.memberships[table.first_degree..][..table.shapes.len()];
        let inputs = &self.used;
        let reached = |t: usize| reached(tables, output, t, setting, degrees[t]);
        weighted_defuzzify(
            setting.defuzzifier,
            (0..table.shapes.len()).filter(|&t| reached(t)).map(|t| {
                let w = degrees[t];
                let shape = &table.shapes[t];
                let z = match setting.weighted {
                    WeightedType::Tsukamoto => shape.tsukamoto(w).unwrap_or(f64::NAN),
                    _ => shape.weighted_value(w, inputs, &self.formula_values),
                };
                (w, z)
            }),
        )
    }
}

/// Whether some rule added term `t` of `output` in this decision: any rule
/// concluding on it under pyfuzzylite's convention (even at degree 0), only
/// a triggered one under a threshold, which leaves a degree above 0.
fn reached(
    tables: &Tables,
    output: usize,
    t: usize,
    setting: &AggregateOutput,
    degree: f64,
) -> bool {
    let concluded = tables
        .behaviours
        .iter()
        .flat_map(|b| &b.outputs)
        .filter(|r| r.output == output)
        .any(|r| r.groups.iter().any(|g| g.term == t));
    concluded && (setting.activation_threshold.is_none() || degree > 0.0)
}
