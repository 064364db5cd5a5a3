//! Where two controllers' decisions differ over a set of input points: per
//! output the share of points that differ beyond a tolerance, the largest
//! difference with its input and the rules that fired there in each, and the
//! differing points as linguistic cells. Inputs and outputs are matched by
//! name, so the two may come from different formats (a `.bbfm` and the
//! `.fll` it was exported to).

use super::cells::{self, Cell};
use super::rules::{self, Fired, RuleChange, RuleText};
use crate::compile::Tables;
use crate::engine::Engine;
use std::sync::Arc;

/// Why two controllers cannot be compared.
#[derive(Debug, Clone, PartialEq)]
pub enum Mismatch {
    /// The inputs differ by name; a decision of one is not one of the other.
    Inputs {
        only_old: Vec<String>,
        only_new: Vec<String>,
    },
    /// No output has the same name in both.
    NoCommonOutput,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Mismatch::Inputs { only_old, only_new } => {
                let side = |names: &[String], which: &str| {
                    (!names.is_empty()).then(|| format!("only {which} reads {}", names.join(", ")))
                };
                let parts: Vec<String> = [side(only_old, "OLD"), side(only_new, "NEW")]
                    .into_iter()
                    .flatten()
                    .collect();
                write!(
                    f,
                    "the controllers read different inputs ({}); both must read the same names",
                    parts.join("; ")
                )
            }
            Mismatch::NoCommonOutput => {
                write!(
                    f,
                    "the controllers have no output of the same name to compare"
                )
            }
        }
    }
}

/// The comparison of one output.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputDiff {
    pub name: String,
    /// Points where the values differ by more than the tolerance.
    pub differing: usize,
    /// The largest difference (infinite where one value is NaN and the other
    /// is not) and where it is, when some point differs.
    pub largest: Option<Largest>,
    /// The differing points as linguistic cells of OLD's terms, largest first.
    pub cells: Vec<Cell>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Largest {
    pub difference: f64,
    /// The input values, in OLD's input order.
    pub at: Vec<f64>,
    pub old: f64,
    pub new: f64,
    pub old_fired: Vec<Fired>,
    pub new_fired: Vec<Fired>,
}

/// A whole comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Diff {
    pub points: usize,
    pub outputs: Vec<OutputDiff>,
    /// Outputs only one of the two has.
    pub only_old: Vec<String>,
    pub only_new: Vec<String>,
    /// Inputs whose universes differ: (name, OLD's, NEW's).
    pub universes: Vec<(String, [f64; 2], [f64; 2])>,
    /// Rules added, removed or changed, matched by behaviour and label.
    pub rule_changes: Vec<RuleChange>,
}

impl Diff {
    /// No output differs and both have the same outputs.
    pub fn equal(&self) -> bool {
        self.only_old.is_empty()
            && self.only_new.is_empty()
            && self.outputs.iter().all(|o| o.differing == 0)
    }
}

/// |a - b|, with two NaNs (nothing fired in either) equal and one NaN infinitely far.
pub fn difference(a: f64, b: f64) -> f64 {
    match (a.is_nan(), b.is_nan()) {
        (true, true) => 0.0,
        (false, false) => (a - b).abs(),
        _ => f64::INFINITY,
    }
}

/// For each of `old`'s inputs, its index among `new`'s (by name).
fn input_map(old: &Tables, new: &Tables) -> Result<Vec<usize>, Mismatch> {
    let names = |t: &Tables| t.inputs.iter().map(|i| i.name.clone()).collect::<Vec<_>>();
    let (old_names, new_names) = (names(old), names(new));
    let only_old: Vec<String> = old_names
        .iter()
        .filter(|n| !new_names.contains(n))
        .cloned()
        .collect();
    let only_new: Vec<String> = new_names
        .iter()
        .filter(|n| !old_names.contains(n))
        .cloned()
        .collect();
    if !only_old.is_empty() || !only_new.is_empty() {
        return Err(Mismatch::Inputs { only_old, only_new });
    }
    Ok(old_names
        .iter()
        .map(|n| new_names.iter().position(|m| m == n).unwrap_or(0))
        .collect())
}

/// Compares `old` and `new` at every point (values in `old`'s input order).
/// A point that an engine refuses (NaN) is not a point the caller may pass.
pub fn compare(
    old: Arc<Tables>,
    new: Arc<Tables>,
    points: &[Vec<f64>],
    tolerance: f64,
) -> Result<Diff, Mismatch> {
    let map = input_map(&old, &new)?;
    let common: Vec<(usize, usize)> = old
        .outputs
        .iter()
        .enumerate()
        .filter_map(|(o, output)| {
            let n = new.outputs.iter().position(|x| x.name == output.name)?;
            Some((o, n))
        })
        .collect();
    if common.is_empty() {
        return Err(Mismatch::NoCommonOutput);
    }
    let only = |a: &Tables, b: &Tables| -> Vec<String> {
        a.outputs
            .iter()
            .filter(|o| !b.outputs.iter().any(|x| x.name == o.name))
            .map(|o| o.name.clone())
            .collect()
    };
    let universes = old
        .inputs
        .iter()
        .zip(&map)
        .filter_map(|(i, &n)| {
            let j = &new.inputs[n];
            (i.min != j.min || i.max != j.max)
                .then(|| (i.name.clone(), [i.min, i.max], [j.min, j.max]))
        })
        .collect();
    let (old_rules, new_rules) = (rules::all(&old), rules::all(&new));
    let mut old_engine = Engine::new(old.clone());
    let mut new_engine = Engine::new(new.clone());
    // Per common output: the differing points and the largest (difference, point index, values).
    let mut differing: Vec<Vec<usize>> = vec![Vec::new(); common.len()];
    let mut largest: Vec<Option<(f64, usize, f64, f64)>> = vec![None; common.len()];
    let mut reordered = vec![0.0; map.len()];
    for (p, point) in points.iter().enumerate() {
        for (i, &n) in map.iter().enumerate() {
            reordered[n] = point[i];
        }
        let (Ok(a), Ok(b)) = (old_engine.decide(point), new_engine.decide(&reordered)) else {
            continue;
        };
        for (k, &(o, n)) in common.iter().enumerate() {
            let d = difference(a[o], b[n]);
            if d > tolerance {
                differing[k].push(p);
                if largest[k].is_none_or(|(best, ..)| d > best) {
                    largest[k] = Some((d, p, a[o], b[n]));
                }
            }
        }
    }
    let fired_at = |engine: &mut Engine, rules: &[Vec<RuleText>], values: &[f64]| {
        let priority = engine.tables().priority.clone();
        engine
            .decide_traced(values)
            .map(|trace| rules::fired(rules, &trace, &priority))
            .unwrap_or_default()
    };
    let reachable = cells::dominant_terms(&old, points);
    let outputs = common
        .iter()
        .zip(differing.iter().zip(&largest))
        .map(|(&(o, _), (points_differing, best))| {
            let largest = best.map(|(difference, p, a, b)| {
                let at = points[p].clone();
                for (i, &n) in map.iter().enumerate() {
                    reordered[n] = at[i];
                }
                Largest {
                    difference,
                    old: a,
                    new: b,
                    old_fired: fired_at(&mut old_engine, &old_rules, &at),
                    new_fired: fired_at(&mut new_engine, &new_rules, &reordered),
                    at,
                }
            });
            let chosen: Vec<Vec<f64>> = points_differing
                .iter()
                .map(|&p| points[p].clone())
                .collect();
            OutputDiff {
                name: old.outputs[o].name.clone(),
                differing: points_differing.len(),
                largest,
                cells: cells::group(&old, &chosen, &reachable),
            }
        })
        .collect();
    Ok(Diff {
        points: points.len(),
        outputs,
        only_old: only(&old, &new),
        only_new: only(&new, &old),
        universes,
        rule_changes: rules::changes(&old_rules, &new_rules),
    })
}
