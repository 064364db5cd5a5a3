//! The conditions of the behaviours whose rules are all table rows (the min
//! of some input terms' memberships, under the paper's min and max), as one
//! array per behaviour of `arity` term indices per rule: the hot loop of
//! `Engine::fire` reads that array, unrolled for the usual arities, instead
//! of a vector per rule behind a match.
//!
//! A row with fewer terms than the behaviour's arity is padded with its first
//! term again. The truth is the same fold as `Condition::truth` (from 1, term
//! by term, in the row's order): after the first term the running min is at
//! most that term's membership, so taking it again changes no bit.

use super::min_max::{higher, lower};
use crate::compile::{Behaviour, Condition, Operators, Tables};

#[derive(Debug, Clone, Default)]
pub struct FlatRules {
    /// Per behaviour, its rows, or `None` when its rules take the tree path.
    blocks: Vec<Option<Block>>,
}

#[derive(Debug, Clone)]
struct Block {
    arity: usize,
    /// Rule `r`'s terms are `terms[r * arity..][..arity]`.
    terms: Vec<u32>,
    weights: Vec<f64>,
}

impl FlatRules {
    /// The rows of `tables`' behaviours; `memberships` is the length of the
    /// engine's membership buffer, which every index is checked against.
    pub fn new(tables: &Tables, memberships: usize) -> FlatRules {
        FlatRules {
            blocks: tables
                .behaviours
                .iter()
                .map(|b| Block::new(b, memberships))
                .collect(),
        }
    }

    /// Whether behaviour `b`'s rules are rows here.
    pub fn covers(&self, b: usize) -> bool {
        self.blocks[b].is_some()
    }

    /// Behaviour `b`'s rule strengths into `strengths`, and the largest of
    /// them (0 when none is above 0). `b` must be covered.
    pub fn fire(&self, b: usize, memberships: &[f64], strengths: &mut [f64]) -> f64 {
        let Some(block) = &self.blocks[b] else {
            return 0.0;
        };
        let (terms, weights) = (&block.terms[..], &block.weights[..]);
        match block.arity {
            1 => fire_rows::<1>(terms, weights, memberships, strengths),
            2 => fire_rows::<2>(terms, weights, memberships, strengths),
            3 => fire_rows::<3>(terms, weights, memberships, strengths),
            4 => fire_rows::<4>(terms, weights, memberships, strengths),
            5 => fire_rows::<5>(terms, weights, memberships, strengths),
            6 => fire_rows::<6>(terms, weights, memberships, strengths),
            arity => {
                let mut strongest = 0.0f64;
                let rows = terms.chunks_exact(arity).zip(weights);
                for ((row, &weight), strength) in rows.zip(strengths) {
                    *strength = weight * truth(row, memberships);
                    strongest = higher(strongest, *strength);
                }
                strongest
            }
        }
    }

    /// Heap bytes of the table, for the memory budget.
    pub fn heap_bytes(&self) -> usize {
        let blocks = self.blocks.iter().flatten().map(|block| {
            block.terms.capacity() * size_of::<u32>() + block.weights.capacity() * size_of::<f64>()
        });
        self.blocks.capacity() * size_of::<Option<Block>>() + blocks.sum::<usize>()
    }
}

impl Block {
    /// `None` unless every rule is a non-empty row of valid term indices
    /// under min and max.
    fn new(behaviour: &Behaviour, memberships: usize) -> Option<Block> {
        if behaviour.operators != Operators::default() {
            return None;
        }
        let rows: Vec<&Vec<usize>> = behaviour
            .rules
            .iter()
            .map(|rule| match &rule.condition {
                Condition::AllOf(terms)
                    if !terms.is_empty() && terms.iter().all(|&t| t < memberships) =>
                {
                    Some(terms)
                }
                _ => None,
            })
            .collect::<Option<_>>()?;
        if memberships > u32::MAX as usize {
            return None;
        }
        let arity = rows.iter().map(|row| row.len()).max().unwrap_or(1);
        let mut terms = Vec::with_capacity(rows.len() * arity);
        for row in rows {
            terms.extend(row.iter().map(|&t| t as u32));
            terms.extend(std::iter::repeat_n(row[0] as u32, arity - row.len()));
        }
        Some(Block {
            arity,
            terms,
            weights: behaviour.rules.iter().map(|rule| rule.weight).collect(),
        })
    }
}

/// The strengths of rows of `K` terms (the loop over a row unrolled).
fn fire_rows<const K: usize>(
    terms: &[u32],
    weights: &[f64],
    memberships: &[f64],
    strengths: &mut [f64],
) -> f64 {
    let mut strongest = 0.0f64;
    let rows = terms.chunks_exact(K).zip(weights);
    for ((row, &weight), strength) in rows.zip(strengths) {
        *strength = weight * truth(row, memberships);
        strongest = higher(strongest, *strength);
    }
    strongest
}

/// The min of a row's memberships, folded from 1 as `Condition::truth` does.
#[inline(always)]
fn truth(row: &[u32], memberships: &[f64]) -> f64 {
    row.iter()
        .fold(1.0, |truth, &t| lower(truth, memberships[t as usize]))
}
