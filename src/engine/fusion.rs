//! Lexicographic selection on a discrete domain (eqs. 15 and 17).
//!
//! The remaining set starts as the whole grid. Each behaviour, most important
//! first, keeps the points where its membership is within `tolerance` of its
//! maximum over the remaining set. A behaviour that is inactive, says nothing
//! about this output, or is zero on the whole remaining set leaves the set
//! unchanged. Once one point remains the rest cannot change it. A tie-break
//! then picks one value.

use super::trace::{Stage, StageOutcome};
use crate::compile::Output;
use crate::fuzzy::TieBreak;

/// The selected value, and a bit per stage (bit k: the k-th behaviour in
/// priority order) that is set when that behaviour narrowed the set.
/// `objectives` yields, in priority order, each behaviour's index and its
/// membership over the grid (`None` when it does not take part). `remaining`
/// is scratch space with capacity for the whole grid.
pub fn select<'a>(
    output: &Output,
    objectives: impl Iterator<Item = (usize, Option<&'a [f64]>)>,
    tolerance: f64,
    remaining: &mut Vec<u32>,
    mut stages: Option<&mut Vec<Stage>>,
) -> (f64, u64) {
    remaining.clear();
    remaining.extend(0..output.grid.len() as u32);
    let mut narrowed = 0u64;
    for (position, (behaviour, mu)) in objectives.enumerate() {
        let outcome = match mu {
            _ if remaining.len() == 1 => StageOutcome::AlreadyUnique,
            None => StageOutcome::NotTakingPart,
            Some(mu) => {
                let best = remaining
                    .iter()
                    .map(|&i| mu[i as usize])
                    .fold(0.0, f64::max);
                if best <= 0.0 {
                    StageOutcome::ZeroOnRemaining
                } else {
                    let before = remaining.len();
                    let cutoff = best - tolerance;
                    remaining.retain(|&i| mu[i as usize] >= cutoff);
                    if remaining.len() < before {
                        narrowed |= 1u64.checked_shl(position as u32).unwrap_or(0);
                        StageOutcome::Narrowed { max: best }
                    } else {
                        StageOutcome::KeptAll { max: best }
                    }
                }
            }
        };
        if let Some(stages) = stages.as_deref_mut() {
            stages.push(Stage::new(behaviour, outcome, &output.grid, remaining));
        }
    }
    (output.grid[tiebreak(output, remaining) as usize], narrowed)
}

/// The grid index the tie-break picks from a non-empty, ascending set.
fn tiebreak(output: &Output, remaining: &[u32]) -> u32 {
    match output.tiebreak {
        TieBreak::Largest => remaining[remaining.len() - 1],
        TieBreak::Smallest => remaining[0],
        TieBreak::Middle => remaining[(remaining.len() - 1) / 2],
        TieBreak::SmallestMagnitude => {
            // Ascending order: on a magnitude tie the earlier (smaller) value stays.
            let mut best = remaining[0];
            for &i in &remaining[1..] {
                if output.grid[i as usize].abs()
                    < output.grid[best as usize].abs() - output.resolution
                {
                    best = i;
                }
            }
            best
        }
    }
}
