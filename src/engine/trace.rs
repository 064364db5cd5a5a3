//! What a decision did, for `--trace` and for tests: inputs as used, every
//! rule's strength, every behaviour's output sets, and every lexicographic stage.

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
    pub tiebreak: crate::compile::TieBreak,
    pub stages: Vec<Stage>,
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

pub(super) fn build(engine: &Engine, given: &[f64], outputs: Vec<(f64, Vec<Stage>)>) -> Trace {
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
        .map(|(output, (value, stages))| OutputTrace {
            name: output.name.clone(),
            value,
            tiebreak: output.tiebreak,
            stages,
        })
        .collect();
    Trace {
        inputs,
        behaviours,
        outputs,
    }
}
