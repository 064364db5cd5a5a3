//! The fast lexicographic selection: the same stages as `fusion::select`, on
//! index ranges instead of aggregated sets.
//!
//! When every term of an output is unimodal (`UnimodalTerm`), a behaviour's
//! aggregated set `mu(j) = max_g min(H_g, term_g(j))` need not be built:
//! - its maximum over the remaining set R is `max_g min(H_g, max_R term_g)`,
//!   because min and max are exact and commute in floating point;
//! - with `cutoff = best - tolerance > 0`, `mu(j) >= cutoff` holds exactly
//!   when some group has `H_g >= cutoff` and `term_g(j) >= cutoff`, and that
//!   is one index range per group.
//!
//! These are the dense pass's comparisons on the same f64 values, so the set,
//! the narrowed bits and the tie-break index are the dense pass's own.

use super::min_max::higher;
use super::ranges::IndexRanges;
use super::unimodal::UnimodalTerm;
use crate::compile::{Output, Tables, TermGroup};
use crate::fuzzy::TieBreak;

/// What the fast path keeps for one output.
#[derive(Debug, Clone)]
pub struct FastOutput {
    /// Per term of the output; `None` for a term no rule concludes on.
    terms: Vec<Option<UnimodalTerm>>,
    /// The first grid index whose value is >= 0, when the grid's magnitudes
    /// allow the magnitude tie-break without a scan (see `smallest_magnitude`).
    zero: Option<u32>,
    /// Most ranges the remaining set can hold, and most groups of one behaviour.
    max_ranges: usize,
    max_groups: usize,
}

impl FastOutput {
    /// `None` when some term a rule concludes on is not unimodal, or when the
    /// grid is not `min + j * step`: that output then takes the dense pass.
    pub fn new(tables: &Tables, output: usize) -> Option<FastOutput> {
        let out = &tables.outputs[output];
        let on_grid = out
            .grid
            .iter()
            .enumerate()
            .all(|(j, &g)| grid_value(out, j as u32) == g);
        if out.grid.is_empty() || out.grid.len() > u32::MAX as usize || !on_grid {
            return None;
        }
        let groups = tables
            .behaviours
            .iter()
            .flat_map(|b| &b.outputs)
            .filter(|rules| rules.output == output)
            .map(|rules| &rules.groups);
        let mut used = vec![false; out.samples.len()];
        let (mut max_ranges, mut max_groups) = (1, 0);
        for groups in groups {
            groups.iter().for_each(|g| used[g.term] = true);
            max_ranges += groups.len();
            max_groups = max_groups.max(groups.len());
        }
        let mut terms = Vec::with_capacity(used.len());
        for (t, used) in used.into_iter().enumerate() {
            terms.push(match used {
                true => Some(UnimodalTerm::new(
                    &out.samples[t],
                    out.shapes[t].clone(),
                    out.min,
                    out.step,
                )?),
                false => None,
            });
        }
        Some(FastOutput {
            terms,
            zero: magnitudes_fall_then_rise(out),
            max_ranges,
            max_groups,
        })
    }

    /// Heap bytes of the tables, for the memory budget.
    pub fn heap_bytes(&self) -> usize {
        self.terms.capacity() * std::mem::size_of::<Option<UnimodalTerm>>()
            + self
                .terms
                .iter()
                .flatten()
                .map(UnimodalTerm::heap_bytes)
                .sum::<usize>()
    }

    fn term(&self, t: usize) -> &UnimodalTerm {
        self.terms[t]
            .as_ref()
            .expect("every concluded term has a table")
    }
}

/// The buffers of the fast selection, sized for every output when the engine is built.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    remaining: IndexRanges,
    keep: Vec<(u32, u32)>,
    heights: Vec<f64>,
}

impl Scratch {
    pub fn new<'a>(outputs: impl Iterator<Item = &'a FastOutput>) -> Scratch {
        let (mut ranges, mut groups) = (1, 1);
        for o in outputs {
            ranges = ranges.max(o.max_ranges);
            groups = groups.max(o.max_groups);
        }
        Scratch {
            remaining: IndexRanges::with_capacity(ranges),
            keep: Vec::with_capacity(groups),
            heights: Vec::with_capacity(groups),
        }
    }
}

/// A behaviour taking part in the selection of one output.
pub struct Objective<'a> {
    /// Its rules on this output, grouped by consequent term.
    pub groups: &'a [TermGroup],
    /// Its rule strengths.
    pub strengths: &'a [f64],
}

/// As `fusion::select`: the selected value and the narrowed bits.
/// `objectives` yields, in priority order, each behaviour or `None` when it
/// does not take part.
pub fn select<'a>(
    output: &Output,
    fast: &FastOutput,
    objectives: impl Iterator<Item = Option<Objective<'a>>>,
    tolerance: f64,
    scratch: &mut Scratch,
) -> (f64, u64) {
    let Scratch {
        remaining,
        keep,
        heights,
    } = scratch;
    remaining.reset(output.grid.len());
    let mut narrowed = 0u64;
    for (position, objective) in objectives.enumerate() {
        if remaining.len() == 1 {
            break;
        }
        let Some(objective) = objective else { continue };
        heights.clear();
        let mut best = 0.0f64;
        for group in objective.groups {
            let h = group
                .rules
                .iter()
                .fold(0.0, |h, &r| higher(h, objective.strengths[r]));
            heights.push(h);
            let term = fast.term(group.term);
            // A group below the best so far cannot raise it: skip its search.
            if h > 0.0 && h.min(term.top()) > best {
                best = best.max(h.min(term.max_over(remaining.ranges())));
            }
        }
        let cutoff = best - tolerance;
        // best <= 0: zero on the remaining set. cutoff <= 0: every point is
        // within tolerance of the best (all memberships are >= 0). Either way
        // the set stays as it is.
        if best <= 0.0 || cutoff <= 0.0 {
            continue;
        }
        keep.clear();
        for (group, &h) in objective.groups.iter().zip(heights.iter()) {
            if h >= cutoff {
                keep.extend(fast.term(group.term).at_least(cutoff));
            }
        }
        let before = remaining.len();
        remaining.retain_union(keep);
        debug_assert!(!remaining.is_empty(), "the maximiser stays");
        if remaining.len() < before {
            narrowed |= 1u64.checked_shl(position as u32).unwrap_or(0);
        }
    }
    let index = tiebreak(output, fast, remaining);
    (grid_value(output, index), narrowed)
}

/// `output.grid[j]`, recomputed so that a decision does not read the grid
/// (`FastOutput::new` checks that they agree bit for bit).
fn grid_value(output: &Output, j: u32) -> f64 {
    output.min + j as f64 * output.step
}

/// The grid index the tie-break picks, as `fusion`'s tie-break on the same set.
fn tiebreak(output: &Output, fast: &FastOutput, remaining: &IndexRanges) -> u32 {
    match output.tiebreak {
        TieBreak::Largest => remaining.last(),
        TieBreak::Smallest => remaining.first(),
        TieBreak::Middle => remaining.nth((remaining.len() - 1) / 2),
        TieBreak::SmallestMagnitude => smallest_magnitude(output, fast.zero, remaining),
    }
}

/// The dense tie-break scans the set in ascending order and moves to a point
/// whose magnitude is smaller by more than `resolution`. Where the grid's
/// magnitudes fall by more than `resolution` at every step below `zero` and
/// never fall from `zero` on (checked by `magnitudes_fall_then_rise`), that
/// scan ends on the last point below `zero` unless the first point from
/// `zero` on beats it, so two look-ups give the same index.
fn smallest_magnitude(output: &Output, zero: Option<u32>, remaining: &IndexRanges) -> u32 {
    let magnitude = |j: u32| grid_value(output, j).abs();
    let beats = |j: u32, best: u32| magnitude(j) < magnitude(best) - output.resolution;
    let Some(zero) = zero else {
        let mut points = remaining.iter();
        let first = points.next().expect("a non-empty set");
        return points.fold(first, |best, j| if beats(j, best) { j } else { best });
    };
    match (remaining.last_below(zero), remaining.first_from(zero)) {
        (Some(below), Some(from)) if beats(from, below) => from,
        (Some(below), _) => below,
        (None, from) => from.expect("a non-empty set"),
    }
}

/// The first grid index with a value >= 0, if below it every step lowers the
/// magnitude by more than `resolution` and from it on no step lowers it.
fn magnitudes_fall_then_rise(output: &Output) -> Option<u32> {
    let grid = &output.grid;
    let zero = grid.partition_point(|&g| g < 0.0);
    let ascending = grid.windows(2).all(|w| w[0] < w[1]);
    let falls = grid[..zero]
        .windows(2)
        .all(|w| w[1].abs() < w[0].abs() - output.resolution);
    let rises = grid[zero..].windows(2).all(|w| w[1].abs() >= w[0].abs());
    (ascending && falls && rises && output.resolution >= 0.0).then_some(zero as u32)
}
