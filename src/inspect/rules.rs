//! Rules as a person reads them, from the compiled tables: `if d_l is N and
//! d_f is N then u is S, omega is Po`, and the rules that fired at a point.
//! The text names inputs and terms, so two controllers' rules compare by it
//! whatever format each was read from.

use crate::compile::{Condition, Node, Tables};
use crate::engine::Trace;
use crate::fuzzy::Vocabulary;

/// A rule of a controller: where it is and what it says.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleText {
    pub behaviour: String,
    pub label: String,
    /// `d_l is N and d_f is N`.
    pub condition: String,
    /// `u is S, omega is Po`.
    pub conclusion: String,
    pub weight: f64,
}

impl RuleText {
    /// `obstacle_avoidance 5`.
    pub fn name(&self) -> String {
        format!("{} {}", self.behaviour, self.label)
    }

    /// `if ... then ...` (and `with W` below 1).
    pub fn sentence(&self) -> String {
        let weight = if self.weight == 1.0 {
            String::new()
        } else {
            format!(" with {}", self.weight)
        };
        format!("if {} then {}{weight}", self.condition, self.conclusion)
    }
}

/// The name of flat input term `t`: `d_l is N`.
fn term_name(tables: &Tables, t: usize) -> String {
    for input in &tables.inputs {
        if t >= input.first_term && t < input.first_term + input.term_names.len() {
            return format!(
                "{} is {}",
                input.name,
                input.term_names[t - input.first_term]
            );
        }
    }
    for output in &tables.outputs {
        if t >= output.first_degree && t < output.first_degree + output.term_names.len() {
            return format!(
                "{} is {}",
                output.name,
                output.term_names[t - output.first_degree]
            );
        }
    }
    format!("term {t}")
}

fn node_text(tables: &Tables, node: &Node, nested: bool) -> String {
    let joined = |parts: &[Node], word: &str| {
        let text = parts
            .iter()
            .map(|p| node_text(tables, p, true))
            .collect::<Vec<_>>()
            .join(word);
        if nested && parts.len() > 1 {
            format!("({text})")
        } else {
            text
        }
    };
    match node {
        Node::Term(t) | Node::Output(t) => term_name(tables, *t),
        Node::Not(inner) => format!("not {}", node_text(tables, inner, true)),
        Node::Hedged(hedge, inner) => {
            format!("{} {}", hedge.name(), node_text(tables, inner, true))
        }
        Node::And(parts) => joined(parts, " and "),
        Node::Or(parts) => joined(parts, " or "),
    }
}

/// The condition of a rule as text; an empty conjunction is `true`.
pub fn condition_text(tables: &Tables, condition: &Condition) -> String {
    match condition {
        Condition::AllOf(terms) if terms.is_empty() => "true".into(),
        Condition::AllOf(terms) => terms
            .iter()
            .map(|&t| term_name(tables, t))
            .collect::<Vec<_>>()
            .join(" and "),
        Condition::Expression(node) => node_text(tables, node, false),
    }
}

/// Every rule of `tables`, behaviour by behaviour, in file order.
pub fn all(tables: &Tables) -> Vec<Vec<RuleText>> {
    tables
        .behaviours
        .iter()
        .map(|behaviour| {
            behaviour
                .rules
                .iter()
                .enumerate()
                .map(|(r, rule)| {
                    let conclusion = behaviour
                        .outputs
                        .iter()
                        .flat_map(|o| {
                            let output = &tables.outputs[o.output];
                            o.groups.iter().filter(|g| g.rules.contains(&r)).map(|g| {
                                format!("{} is {}", output.name, output.term_names[g.term])
                            })
                        })
                        .collect::<Vec<_>>()
                        .join(", ");
                    RuleText {
                        behaviour: behaviour.name.clone(),
                        label: rule.label.clone(),
                        condition: condition_text(tables, &rule.condition),
                        conclusion,
                        weight: rule.weight,
                    }
                })
                .collect()
        })
        .collect()
}

/// A rule that fired in a decision, with its strength.
#[derive(Debug, Clone, PartialEq)]
pub struct Fired {
    pub rule: RuleText,
    pub strength: f64,
    /// Its behaviour was active (at or above its threshold).
    pub active: bool,
}

/// Rules firing at least this strongly are listed as having fired.
pub const FIRED_AT_LEAST: f64 = 1e-3;

/// The rules of `trace` that fired at least `FIRED_AT_LEAST`, behaviour by
/// behaviour in `priority` order (the fusion's; others after, and inactive
/// behaviours' rules after the active ones'), strongest
/// first within one (file order among equals).
pub fn fired(rules: &[Vec<RuleText>], trace: &Trace, priority: &[usize]) -> Vec<Fired> {
    let rank = |name: &str| {
        priority
            .iter()
            .position(|&b| trace.behaviours.get(b).is_some_and(|t| t.name == name))
            .unwrap_or(usize::MAX)
    };
    let mut found: Vec<Fired> = trace
        .behaviours
        .iter()
        .zip(rules)
        .flat_map(|(behaviour, texts)| {
            behaviour
                .rules
                .iter()
                .zip(texts)
                .filter(|(r, _)| r.strength >= FIRED_AT_LEAST)
                .map(|(r, text)| Fired {
                    rule: text.clone(),
                    strength: r.strength,
                    active: behaviour.active,
                })
        })
        .collect();
    found.sort_by(|a, b| {
        (!a.active, rank(&a.rule.behaviour))
            .cmp(&(!b.active, rank(&b.rule.behaviour)))
            .then(b.strength.total_cmp(&a.strength))
    });
    found
}

/// What differs between two controllers' rules, matched by behaviour and label.
#[derive(Debug, Clone, PartialEq)]
pub enum RuleChange {
    Added(RuleText),
    Removed(RuleText),
    Changed { old: RuleText, new: RuleText },
}

impl RuleChange {
    /// `obstacle_avoidance 5`.
    pub fn name(&self) -> String {
        match self {
            RuleChange::Added(r) | RuleChange::Removed(r) => r.name(),
            RuleChange::Changed { old, .. } => old.name(),
        }
    }
}

/// The rules that were added, removed or changed from `old` to `new`, in
/// `old`'s order, then the added ones in `new`'s.
pub fn changes(old: &[Vec<RuleText>], new: &[Vec<RuleText>]) -> Vec<RuleChange> {
    let key = |r: &RuleText| (r.behaviour.clone(), r.label.clone());
    let new_flat: Vec<&RuleText> = new.iter().flatten().collect();
    let old_flat: Vec<&RuleText> = old.iter().flatten().collect();
    let mut found = Vec::new();
    for o in &old_flat {
        match new_flat.iter().find(|n| key(n) == key(o)) {
            None => found.push(RuleChange::Removed((*o).clone())),
            Some(n) if *n != *o => found.push(RuleChange::Changed {
                old: (*o).clone(),
                new: (*n).clone(),
            }),
            Some(_) => {}
        }
    }
    for n in &new_flat {
        if !old_flat.iter().any(|o| key(o) == key(n)) {
            found.push(RuleChange::Added((*n).clone()));
        }
    }
    found
}
