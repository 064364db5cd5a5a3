//! The memory budget of a decision (issue 6: the tables of `rules/bbfm.bbfm`
//! in 32 KiB): the bytes of every table `Engine::decide` reads when all
//! outputs take the fast path, struct sizes plus the heap buffers they own.
//!
//! Left out, because a fast decision never reads them: the rules of a
//! behaviour whose conditions are rows of `flat_rules` (that table is counted
//! instead), the dense samples and
//! grids of the outputs (the dense pass, the trace and the linter use them),
//! names and rule labels (the trace and error messages), and the engine's
//! per-decision buffers (working memory, not tables).

use super::flat_rules::FlatRules;
use super::range_fusion::FastOutput;
use crate::compile::{Condition, Node, Tables};
use std::mem::size_of;

/// `None` when some output takes the dense pass (or the fusion is a blend),
/// whose tables are the dense samples.
pub fn decision_table_bytes(
    tables: &Tables,
    fast: &[Option<FastOutput>],
    flat: &FlatRules,
) -> Option<usize> {
    if tables.blend.is_some() {
        return None; // a blend always takes the dense pass
    }
    let mut bytes = size_of::<Tables>() + size_of_val(fast);
    bytes += size_of::<FlatRules>() + flat.heap_bytes();
    for output in fast {
        bytes += output.as_ref()?.heap_bytes();
    }
    bytes += heap(&tables.inputs);
    bytes += heap(&tables.input_terms);
    bytes += heap(&tables.outputs);
    bytes += heap(&tables.priority);
    for (b, behaviour) in tables.behaviours.iter().enumerate() {
        bytes += size_of_val(behaviour);
        let rules = if flat.covers(b) {
            &[][..]
        } else {
            &behaviour.rules[..]
        };
        if !flat.covers(b) {
            bytes += heap(&behaviour.rules);
        }
        for rule in rules {
            bytes += match &rule.condition {
                Condition::AllOf(terms) => heap(terms),
                Condition::Expression(node) => node_heap_bytes(node),
            };
        }
        bytes += heap(&behaviour.outputs);
        for rules in &behaviour.outputs {
            bytes += heap(&rules.groups);
            bytes += rules.groups.iter().map(|g| heap(&g.rules)).sum::<usize>();
        }
    }
    Some(bytes)
}

fn node_heap_bytes(node: &Node) -> usize {
    match node {
        Node::Term(_) | Node::Output(_) => 0,
        Node::Not(inner) | Node::Hedged(_, inner) => size_of::<Node>() + node_heap_bytes(inner),
        Node::And(parts) | Node::Or(parts) => {
            heap(parts) + parts.iter().map(node_heap_bytes).sum::<usize>()
        }
    }
}

/// The heap buffer of a vector: its capacity, not its length.
fn heap<T>(items: &Vec<T>) -> usize {
    items.capacity() * size_of::<T>()
}
