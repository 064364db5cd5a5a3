//! The aggregate fusion (an imported fuzzylite engine; formulas in
//! `ir::aggregate`): per output, every rule of every taking-part behaviour
//! adds `implication(strength, term)` with the output's s-norm, and the set
//! is defuzzified fuzzylite's way. No allocation per decision.

use super::Engine;
use crate::compile::fuzzylite_defuzzify;

impl Engine {
    /// Every output's value for the strengths of the last `fire`.
    pub(super) fn decide_aggregate(&mut self) {
        let tables = &*self.tables;
        let settings = tables.aggregate.as_ref().expect("an aggregate fusion");
        for (output, setting) in settings.iter().enumerate() {
            let table = &tables.outputs[output];
            let set = &mut self.combined[..table.grid.len()];
            set.fill(0.0);
            for &b in &tables.priority {
                let behaviour = &tables.behaviours[b];
                let implication = behaviour.operators.implication;
                let strengths = &self.strengths[self.rule_offset[b]..][..behaviour.rules.len()];
                for rules in behaviour.outputs.iter().filter(|r| r.output == output) {
                    for group in &rules.groups {
                        for &rule in &group.rules {
                            let h = strengths[rule];
                            for (m, &s) in set.iter_mut().zip(&table.samples[group.term]) {
                                *m = setting.aggregation.apply(*m, implication.apply(h, s));
                            }
                        }
                    }
                }
            }
            let mut value = fuzzylite_defuzzify(&table.grid, set, setting.defuzzifier);
            if value.is_nan() && setting.lock_previous {
                value = self.previous[output];
            }
            if value.is_nan() {
                value = setting.default.unwrap_or(f64::NAN);
            }
            if setting.lock_range {
                value = value.clamp(table.min, table.max);
            }
            self.previous[output] = value;
            self.decision[output] = value;
            self.narrowed[output] = 0;
        }
    }
}
