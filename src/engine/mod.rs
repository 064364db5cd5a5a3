//! Stage 5: the engine. Fuzzification, max-min inference per behaviour
//! (eqs. 9-13) and lexicographic fusion per output (eqs. 14-17), on compiled
//! tables. It knows nothing of text, files or the IR.
//!
//! `Engine::decide` allocates nothing: every buffer lives in the engine and is
//! sized when it is built. `Engine::decide_traced` also returns a [`Trace`].
//!
//! A blend fusion (`blend`) takes the dense pass: every behaviour's
//! aggregated set, weighted and combined, then defuzzified.
//!
//! Two paths give the same lexicographic decisions. The dense pass (`fusion`) builds every
//! behaviour's aggregated set on the whole grid; it is the reference, and the
//! trace uses it. The fast path (`range_fusion`) works on index ranges found
//! from unimodal term tables (`unimodal`) and never builds the sets.

mod aggregate;
pub mod batch;
mod blend;
mod flat_rules;
mod footprint;
mod fusion;
mod min_max;
mod range_fusion;
mod ranges;
mod trace;
mod unimodal;

pub use blend::defuzzify;
pub use fusion::select;
pub use trace::{
    BehaviourTrace, BlendShare, BlendTrace, InputTrace, OutputTrace, RuleTrace, Stage,
    StageOutcome, Trace,
};

use crate::compile::{Operators, Tables};
use flat_rules::FlatRules;
use range_fusion::{FastOutput, Objective, Scratch};
use std::sync::Arc;

/// Why a set of input values cannot be decided on.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    WrongCount { expected: usize, found: usize },
    NotANumber { input: String },
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InputError::WrongCount { expected, found } => {
                write!(f, "expected {expected} input values, found {found}")
            }
            InputError::NotANumber { input } => write!(f, "input `{input}` is NaN"),
        }
    }
}

impl std::error::Error for InputError {}

/// A compiled controller with the buffers one decision needs.
#[derive(Debug, Clone)]
pub struct Engine {
    tables: Arc<Tables>,
    /// Input values after clamping to their universes.
    used: Vec<f64>,
    /// Membership of each input in each of its terms (flat, like `Tables::input_terms`).
    memberships: Vec<f64>,
    /// Rule strengths, behaviour by behaviour; `rule_offset[b]` is where `b` starts.
    strengths: Vec<f64>,
    rule_offset: Vec<usize>,
    max_strength: Vec<f64>,
    active: Vec<bool>,
    /// `mu[b * outputs + o]`: behaviour `b`'s aggregated set over output `o`'s
    /// grid, empty when `b` does not conclude on `o`.
    mu: Vec<Vec<f64>>,
    remaining: Vec<u32>,
    /// Per output, the fast path's tables, or `None` where it takes the dense pass.
    fast: Arc<Vec<Option<FastOutput>>>,
    /// The conditions of the behaviours whose rules are all table rows.
    flat: Arc<FlatRules>,
    scratch: Scratch,
    decision: Vec<f64>,
    /// Per output, bit k set when the k-th behaviour in priority order
    /// narrowed its set in the last decision (blend: contributed to it).
    narrowed: Vec<u64>,
    /// Blend only: each behaviour's weight in the last decision.
    weights: Vec<f64>,
    /// Blend only: the combined set, sized for the widest grid.
    combined: Vec<f64>,
    /// Per output, the grid index nearest to 0 (a blend's output when nothing fires).
    zero_index: Vec<usize>,
    /// Aggregate only: each output's last value, for `lock_previous`.
    previous: Vec<f64>,
    /// Aggregate only: the values a function term reads, the inputs then
    /// the outputs' latest values (`Shape::weighted_value`).
    formula_values: Vec<f64>,
}

impl Engine {
    pub fn new(tables: impl Into<Arc<Tables>>) -> Engine {
        let tables: Arc<Tables> = tables.into();
        let outputs = tables.outputs.len();
        let mut rule_offset = Vec::with_capacity(tables.behaviours.len());
        let mut rules = 0;
        for b in &tables.behaviours {
            rule_offset.push(rules);
            rules += b.rules.len();
        }
        let mut mu = vec![Vec::new(); tables.behaviours.len() * outputs];
        for (index, b) in tables.behaviours.iter().enumerate() {
            for o in &b.outputs {
                mu[index * outputs + o.output] = vec![0.0; tables.outputs[o.output].grid.len()];
            }
        }
        let widest = tables
            .outputs
            .iter()
            .map(|o| o.grid.len())
            .max()
            .unwrap_or(0);
        let fast: Vec<Option<FastOutput>> =
            (0..outputs).map(|o| FastOutput::new(&tables, o)).collect();
        let memberships = tables.input_terms.len() + tables.degree_slots;
        Engine {
            flat: Arc::new(FlatRules::new(&tables, memberships)),
            scratch: Scratch::new(fast.iter().flatten()),
            fast: Arc::new(fast),
            used: vec![0.0; tables.inputs.len()],
            // An imported engine's output term degrees follow the input memberships.
            memberships: vec![0.0; memberships],
            strengths: vec![0.0; rules],
            rule_offset,
            max_strength: vec![0.0; tables.behaviours.len()],
            active: vec![false; tables.behaviours.len()],
            mu,
            remaining: Vec::with_capacity(widest),
            decision: vec![0.0; outputs],
            narrowed: vec![0; outputs],
            weights: vec![0.0; tables.behaviours.len()],
            combined: vec![0.0; widest],
            zero_index: tables
                .outputs
                .iter()
                .map(|o| blend::nearest_zero(&o.grid))
                .collect(),
            previous: vec![f64::NAN; outputs],
            formula_values: vec![f64::NAN; tables.inputs.len() + outputs],
            tables,
        }
    }

    pub fn tables(&self) -> &Tables {
        &self.tables
    }

    /// Decides a blend or an aggregate fusion (one path each, fast or not);
    /// `false` for a lexicographic one, which has a fast and a dense path.
    fn decide_non_lexicographic(&mut self) -> bool {
        if self.tables.blend.is_some() {
            self.decide_blend();
        } else if self.tables.aggregate.is_some() {
            self.decide_aggregate();
        } else {
            return false;
        }
        true
    }

    /// One decision: the value of every output, in output order.
    pub fn decide(&mut self, inputs: &[f64]) -> Result<&[f64], InputError> {
        self.fire(inputs)?;
        if self.decide_non_lexicographic() {
            return Ok(&self.decision);
        }
        for output in 0..self.tables.outputs.len() {
            // The choice of path: an output whose concluded terms all have
            // unimodal tables (checked when the engine was built) is decided on
            // index ranges; any other output, e.g. one with a term that has two
            // bumps, gets the dense pass over its aggregated sets.
            (self.decision[output], self.narrowed[output]) = if self.fast[output].is_some() {
                self.fuse_fast(output)
            } else {
                self.aggregate_output(output, true);
                self.fuse(output, None)
            };
        }
        Ok(&self.decision)
    }

    /// One decision on the dense pass only, as the reference for the fast
    /// path (tests and benchmarks).
    pub fn decide_dense(&mut self, inputs: &[f64]) -> Result<&[f64], InputError> {
        self.fire(inputs)?;
        if self.decide_non_lexicographic() {
            return Ok(&self.decision);
        }
        for output in 0..self.tables.outputs.len() {
            self.aggregate_output(output, false);
            (self.decision[output], self.narrowed[output]) = self.fuse(output, None);
        }
        Ok(&self.decision)
    }

    /// A blend decision on the sets of the active behaviours.
    fn decide_blend(&mut self) {
        self.blend_weights();
        for output in 0..self.tables.outputs.len() {
            self.aggregate_output(output, true);
            (self.decision[output], self.narrowed[output]) = self.fuse_blend(output, None);
        }
    }

    /// Whether `output` takes the fast path in `decide` (never under a blend).
    pub fn is_fast(&self, output: usize) -> bool {
        self.fast[output].is_some() && self.tables.blend.is_none()
    }

    /// Bytes of what `decide` reads on the fast path for every output (see
    /// `footprint`), for the memory budget.
    pub fn decision_table_bytes(&self) -> Option<usize> {
        footprint::decision_table_bytes(&self.tables, &self.fast, &self.flat)
    }

    /// For the last decision: whether the behaviour at `position` in the
    /// priority order narrowed the set of any output (under a blend: had a
    /// weight above 0 and a set that was not all zero).
    pub fn narrowed_any(&self, position: usize) -> bool {
        let bit = 1u64.checked_shl(position as u32).unwrap_or(0);
        self.narrowed.iter().any(|mask| mask & bit != 0)
    }

    /// For the last decision, per output: bit k set when the k-th behaviour in
    /// priority order narrowed that output's set.
    pub fn narrowed_masks(&self) -> &[u64] {
        &self.narrowed
    }

    /// One decision with everything that led to it.
    pub fn decide_traced(&mut self, inputs: &[f64]) -> Result<Trace, InputError> {
        if self.tables.aggregate.is_some() {
            // An imported engine's trace is its rules' strengths; there are no
            // lexicographic stages or blend shares to show.
            self.decide(inputs)?;
            let outputs = self
                .decision
                .iter()
                .map(|&v| (v, Vec::new(), None))
                .collect();
            return Ok(trace::build(self, inputs, outputs));
        }
        self.fire(inputs)?;
        for output in 0..self.tables.outputs.len() {
            self.aggregate_output(output, false);
        }
        let blend = self.tables.blend.is_some();
        if blend {
            self.blend_weights();
        }
        let mut outputs = Vec::with_capacity(self.tables.outputs.len());
        for output in 0..self.tables.outputs.len() {
            let mut stages = Vec::new();
            let mut blended = None;
            let (value, narrowed) = if blend {
                self.fuse_blend(output, Some(&mut blended))
            } else {
                self.fuse(output, Some(&mut stages))
            };
            self.decision[output] = value;
            self.narrowed[output] = narrowed;
            outputs.push((value, stages, blended));
        }
        Ok(trace::build(self, inputs, outputs))
    }

    /// Fuzzification and rule strengths: fills used, memberships, strengths,
    /// max_strength and active.
    fn fire(&mut self, inputs: &[f64]) -> Result<(), InputError> {
        let tables = &*self.tables;
        if inputs.len() != tables.inputs.len() {
            return Err(InputError::WrongCount {
                expected: tables.inputs.len(),
                found: inputs.len(),
            });
        }
        for (index, (input, &value)) in tables.inputs.iter().zip(inputs).enumerate() {
            if value.is_nan() {
                return Err(InputError::NotANumber {
                    input: input.name.clone(),
                });
            }
            let x = clamp(value, input.min, input.max);
            self.used[index] = x;
            let terms = input.first_term..input.first_term + input.term_names.len();
            for t in terms {
                self.memberships[t] = tables.input_terms[t].membership(x);
            }
        }
        for (b, behaviour) in tables.behaviours.iter().enumerate() {
            let strengths = &mut self.strengths[self.rule_offset[b]..][..behaviour.rules.len()];
            let strongest = if self.flat.covers(b) {
                self.flat.fire(b, &self.memberships, strengths)
            } else {
                let mut strongest = 0.0f64;
                let plain = behaviour.operators == Operators::default();
                for (strength, rule) in strengths.iter_mut().zip(&behaviour.rules) {
                    let truth = if plain {
                        rule.condition.truth(&self.memberships)
                    } else {
                        rule.condition
                            .truth_with(&self.memberships, &behaviour.operators)
                    };
                    *strength = rule.weight * truth;
                    strongest = strongest.max(*strength);
                }
                strongest
            };
            self.max_strength[b] = strongest;
            self.active[b] = strongest >= behaviour.threshold;
        }
        Ok(())
    }

    /// Inference on the dense grid: every behaviour's aggregated set on
    /// `output` (only the active ones' when `active_only`).
    fn aggregate_output(&mut self, output: usize, active_only: bool) {
        let tables = &*self.tables;
        let outputs = tables.outputs.len();
        let samples = &tables.outputs[output].samples;
        for (b, behaviour) in tables.behaviours.iter().enumerate() {
            if active_only && !self.active[b] {
                continue;
            }
            let strengths = &self.strengths[self.rule_offset[b]..][..behaviour.rules.len()];
            for rules in behaviour.outputs.iter().filter(|r| r.output == output) {
                let mu = &mut self.mu[b * outputs + output];
                mu.fill(0.0);
                for group in &rules.groups {
                    let h = group
                        .rules
                        .iter()
                        .map(|&r| strengths[r])
                        .fold(0.0, f64::max);
                    if h <= 0.0 {
                        continue;
                    }
                    // Eq. (9) clipped, eq. (10) aggregated: mu = max(mu, min(H, mu_B)).
                    for (m, &s) in mu.iter_mut().zip(&samples[group.term]) {
                        *m = m.max(s.min(h));
                    }
                }
            }
        }
    }

    /// The fast lexicographic selection for one output (see `range_fusion`).
    fn fuse_fast(&mut self, output: usize) -> (f64, u64) {
        let tables = &*self.tables;
        let fast = self.fast[output].as_ref().expect("a fast output");
        let objectives = tables.priority.iter().map(|&b| {
            let behaviour = &tables.behaviours[b];
            let rules = behaviour.outputs.iter().find(|r| r.output == output)?;
            self.active[b].then(|| Objective {
                groups: &rules.groups,
                strengths: &self.strengths[self.rule_offset[b]..][..behaviour.rules.len()],
            })
        });
        range_fusion::select(
            &tables.outputs[output],
            fast,
            objectives,
            tables.tolerance,
            &mut self.scratch,
        )
    }

    /// Lexicographic selection for one output over the behaviours in priority order.
    fn fuse(&mut self, output: usize, stages: Option<&mut Vec<Stage>>) -> (f64, u64) {
        let tables = &*self.tables;
        let outputs = tables.outputs.len();
        let objectives = tables.priority.iter().map(|&b| {
            let mu = &self.mu[b * outputs + output];
            (
                b,
                (self.active[b] && !mu.is_empty()).then_some(mu.as_slice()),
            )
        });
        select(
            &tables.outputs[output],
            objectives,
            tables.tolerance,
            &mut self.remaining,
            stages,
        )
    }
}

/// `value.clamp(min, max)` for a well-formed universe; `value` itself for a
/// NaN or empty one (a caller that skipped `check`), where `clamp` panics.
pub(crate) fn clamp(value: f64, min: f64, max: f64) -> f64 {
    if min <= max {
        value.clamp(min, max)
    } else {
        value
    }
}

#[cfg(test)]
mod tests;
