//! What a decision did, for `--trace` and for tests: inputs as used, every
//! rule's strength, every behaviour's output sets, and every lexicographic
//! stage or the blend's weights and values.

use super::Engine;
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    pub inputs: Vec<InputTrace>,
    pub behaviours: Vec<BehaviourTrace>,
    pub outputs: Vec<OutputTrace>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputTrace {
    pub name: String,
    pub given: f64,
    /// The value after clamping to the universe.
    pub used: f64,
    pub clamped: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BehaviourTrace {
    pub name: String,
    pub strongest: f64,
    pub threshold: f64,
    pub active: bool,
    pub rules: Vec<RuleTrace>,
    /// Output name -> membership over that output's grid.
    pub sets: Vec<(String, Vec<f64>)>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RuleTrace {
    pub label: String,
    pub strength: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputTrace {
    pub name: String,
    pub value: f64,
    pub tiebreak: crate::fuzzy::TieBreak,
    /// The lexicographic stages (empty under a blend).
    pub stages: Vec<Stage>,
    /// The blend, when the fusion is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blend: Option<BlendTrace>,
}

/// How a blend fusion decided one output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BlendTrace {
    pub combine: crate::fuzzy::Combine,
    pub defuzzifier: crate::fuzzy::Defuzzifier,
    /// One per behaviour taking part, in `Tables::priority` order.
    pub shares: Vec<BlendShare>,
    /// `combine sets`: the combined set max_b min(w_b, mu_b) over the grid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub combined: Option<Vec<f64>>,
    /// Every weighted set was zero: the value is the grid point nearest to 0.
    pub nothing_fired: bool,
}

/// One behaviour's part in a blend.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BlendShare {
    pub behaviour: usize,
    /// The truth of its context; `None` without one (weight 1).
    pub context: Option<f64>,
    /// 0 below its threshold, else the context's truth (or 1).
    pub weight: f64,
    /// Its weight was above 0 and its set not all zero.
    pub contributed: bool,
    /// `combine values`: its set's defuzzified value, when it contributed.
    pub value: Option<f64>,
}

/// One step of the lexicographic selection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stage {
    pub behaviour: usize,
    pub outcome: StageOutcome,
    /// The set after this stage, as closed value intervals of consecutive grid points.
    pub remaining: Vec<[f64; 2]>,
    pub remaining_points: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StageOutcome {
    /// The behaviour kept only its maximisers, a strict subset.
    Narrowed { max: f64 },
    /// Its maximum was reached on the whole remaining set.
    KeptAll { max: f64 },
    /// Zero on the whole remaining set: the set is unchanged.
    ZeroOnRemaining,
    /// Inactive (below its threshold) or no rule on this output.
    NotTakingPart,
    /// A single point was already left.
    AlreadyUnique,
}

impl Stage {
    pub(super) fn new(
        behaviour: usize,
        outcome: StageOutcome,
        grid: &[f64],
        remaining: &[u32],
    ) -> Stage {
        let mut intervals: Vec<[f64; 2]> = Vec::new();
        let mut run_start = None;
        for (k, &i) in remaining.iter().enumerate() {
            let start = *run_start.get_or_insert(i);
            let run_ends = remaining.get(k + 1).is_none_or(|&next| next != i + 1);
            if run_ends {
                intervals.push([grid[start as usize], grid[i as usize]]);
                run_start = None;
            }
        }
        Stage {
            behaviour,
            outcome,
            remaining: intervals,
            remaining_points: remaining.len(),
        }
    }

    pub fn narrowed(&self) -> bool {
        matches!(self.outcome, StageOutcome::Narrowed { .. })
    }
}

/// A decided output: its value, its lexicographic stages, its blend.
pub(super) type Decided = (f64, Vec<Stage>, Option<BlendTrace>);

pub(super) fn build(engine: &Engine, given: &[f64], outputs: Vec<Decided>) -> Trace {
    let tables = &*engine.tables;
    let inputs = tables
        .inputs
        .iter()
        .zip(given)
        .zip(&engine.used)
        .map(|((input, &given), &used)| InputTrace {
            name: input.name.clone(),
            given,
            used,
            clamped: given != used,
        })
        .collect();
    let behaviours = tables
        .behaviours
        .iter()
        .enumerate()
        .map(|(b, behaviour)| {
            let strengths = &engine.strengths[engine.rule_offset[b]..][..behaviour.rules.len()];
            BehaviourTrace {
                name: behaviour.name.clone(),
                strongest: engine.max_strength[b],
                threshold: behaviour.threshold,
                active: engine.active[b],
                rules: behaviour
                    .rules
                    .iter()
                    .zip(strengths)
                    .map(|(rule, &strength)| RuleTrace {
                        label: rule.label.clone(),
                        strength,
                    })
                    .collect(),
                sets: behaviour
                    .outputs
                    .iter()
                    .map(|o| {
                        let mu = &engine.mu[b * tables.outputs.len() + o.output];
                        (tables.outputs[o.output].name.clone(), mu.clone())
                    })
                    .collect(),
            }
        })
        .collect();
    let outputs = tables
        .outputs
        .iter()
        .zip(outputs)
        .map(|(output, (value, stages, blend))| OutputTrace {
            name: output.name.clone(),
            value,
            tiebreak: output.tiebreak,
            stages,
            blend,
        })
        .collect();
    Trace {
        inputs,
        behaviours,
        outputs,
    }
}
