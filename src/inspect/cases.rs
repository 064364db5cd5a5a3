//! Golden decision cases for a controller (`bbfm test`): input vectors with
//! the outputs they are expected to give. A new set has one case per rule,
//! where that rule fires fully: each input its condition names at the peak
//! of the term, every other input in the middle of its universe.

use crate::compile::{Condition, Node, Tables};
use crate::engine::Engine;

/// One case: a name, the inputs (in the controller's order) and per output
/// the expected value (`None`: not checked; NaN: nothing fires).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub name: String,
    pub inputs: Vec<f64>,
    pub expected: Vec<Option<f64>>,
}

/// Where a term of an input is highest: the middle of its highest samples
/// over 1001 points of the universe.
fn peak(tables: &Tables, input: usize, term: usize) -> f64 {
    let input = &tables.inputs[input];
    let shape = &tables.input_terms[input.first_term + term];
    let points: Vec<f64> = super::space::axis(input.min, input.max, 1001);
    let top = points
        .iter()
        .map(|&x| shape.membership(x))
        .fold(f64::NEG_INFINITY, f64::max);
    let at_top: Vec<f64> = points
        .iter()
        .copied()
        .filter(|&x| shape.membership(x) >= top)
        .collect();
    match (at_top.first(), at_top.last()) {
        (Some(a), Some(b)) => (a + b) / 2.0,
        _ => (input.min + input.max) / 2.0,
    }
}

/// The input and term of flat input term `t`.
fn input_term(tables: &Tables, t: usize) -> Option<(usize, usize)> {
    tables.inputs.iter().enumerate().find_map(|(i, input)| {
        (t >= input.first_term && t < input.first_term + input.term_names.len())
            .then(|| (i, t - input.first_term))
    })
}

/// The terms a condition needs to be true: every conjunct, the first
/// alternative of a disjunction, nothing under a negation.
fn needed(node: &Node, found: &mut Vec<usize>) {
    match node {
        Node::Term(t) => found.push(*t),
        Node::Output(_) | Node::Not(_) => {}
        Node::Hedged(_, inner) => needed(inner, found),
        Node::And(parts) => parts.iter().for_each(|p| needed(p, found)),
        Node::Or(parts) => {
            if let Some(first) = parts.first() {
                needed(first, found);
            }
        }
    }
}

/// One case per rule (the same inputs twice make one case), outputs not yet decided.
pub fn generate(tables: &Tables) -> Vec<Case> {
    let middle: Vec<f64> = tables
        .inputs
        .iter()
        .map(|i| (i.min + i.max) / 2.0)
        .collect();
    let mut cases: Vec<Case> = Vec::new();
    for behaviour in &tables.behaviours {
        for rule in &behaviour.rules {
            let mut terms = Vec::new();
            match &rule.condition {
                Condition::AllOf(all) => terms.extend(all),
                Condition::Expression(node) => needed(node, &mut terms),
            }
            let mut inputs = middle.clone();
            let mut set = vec![false; inputs.len()];
            for (i, t) in terms.into_iter().filter_map(|t| input_term(tables, t)) {
                if !std::mem::replace(&mut set[i], true) {
                    inputs[i] = peak(tables, i, t);
                }
            }
            if cases.iter().any(|c| c.inputs == inputs) {
                continue;
            }
            cases.push(Case {
                name: format!("{} {}", behaviour.name, rule.label),
                inputs,
                expected: vec![None; tables.outputs.len()],
            });
        }
    }
    cases
}

/// A case whose decision is not what it expects.
#[derive(Debug, Clone, PartialEq)]
pub struct Changed {
    /// Its index in the cases.
    pub case: usize,
    pub decided: Vec<f64>,
    /// The outputs that differ.
    pub outputs: Vec<usize>,
}

/// Two expected and decided values agree: within `tolerance`, or both NaN.
pub fn agree(expected: f64, decided: f64, tolerance: f64) -> bool {
    super::diff::difference(expected, decided) <= tolerance
}

/// Decides every case; returns every decision and the cases that changed.
/// A case the engine refuses (NaN input) is reported as changed with NaN outputs.
pub fn run(engine: &mut Engine, cases: &[Case], tolerance: f64) -> (Vec<Vec<f64>>, Vec<Changed>) {
    let outputs = engine.tables().outputs.len();
    let mut decisions = Vec::with_capacity(cases.len());
    let mut changed = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let decided = match engine.decide(&case.inputs) {
            Ok(values) => values.to_vec(),
            Err(_) => vec![f64::NAN; outputs],
        };
        let differing: Vec<usize> = (0..outputs)
            .filter(|&o| {
                case.expected
                    .get(o)
                    .copied()
                    .flatten()
                    .is_some_and(|e| !agree(e, decided[o], tolerance))
            })
            .collect();
        if !differing.is_empty() {
            changed.push(Changed {
                case: k,
                decided: decided.clone(),
                outputs: differing,
            });
        }
        decisions.push(decided);
    }
    (decisions, changed)
}

/// The cases as a CSV file: a header comment, then `case`, the inputs and
/// the outputs; values in Rust's shortest exact form, so they read back
/// bit for bit.
pub fn write(tables: &Tables, about: &str, cases: &[Case], decisions: &[Vec<f64>]) -> String {
    let mut text = String::new();
    for line in about.lines() {
        text.push_str(&format!("# {line}\n"));
    }
    let header: Vec<&str> = std::iter::once("case")
        .chain(tables.inputs.iter().map(|i| i.name.as_str()))
        .chain(tables.outputs.iter().map(|o| o.name.as_str()))
        .collect();
    text.push_str(&header.join(","));
    text.push('\n');
    for (case, decided) in cases.iter().zip(decisions) {
        let cells: Vec<String> = std::iter::once(case.name.clone())
            .chain(case.inputs.iter().map(|v| format!("{v}")))
            .chain(decided.iter().map(|v| {
                if v.is_nan() {
                    "nan".to_string()
                } else {
                    format!("{v}")
                }
            }))
            .collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    text
}
