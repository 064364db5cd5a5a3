//! Stage 4: IR -> lookup tables the engine runs on.
//!
//! Output terms are sampled once on their output grid; input terms stay
//! analytic (inputs are continuous) in one flat list so that fuzzification is
//! one pass; rules are grouped by consequent term so that inference costs one
//! pass over the grid per term, with the max of its rules' strengths. The
//! result serialises (`bbfm tables`) under a format version.

use crate::fuzzy::{Combine, Defuzzifier, Hedge, TieBreak, WeightedType};
use crate::ir::{self, Antecedent, Consequent, Controller, Fusion};
use crate::membership::Shape;
use serde::Serialize;

pub use crate::ir::{AggregateOutput, Operators};

/// Bumped whenever the serialised tables change incompatibly.
pub const TABLES_VERSION: u32 = 2;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tables {
    pub version: u32,
    pub inputs: Vec<Input>,
    /// Every input term, input by input; `Input::first_term` indexes into it.
    pub input_terms: Vec<Shape>,
    pub outputs: Vec<Output>,
    pub behaviours: Vec<Behaviour>,
    /// The behaviours that take part in the fusion: most important first for
    /// a lexicographic fusion, in file order for a blend.
    pub priority: Vec<usize>,
    /// The lexicographic tolerance (0 for a blend).
    pub tolerance: f64,
    /// The blend fusion, when the active fusion is one; `None` for lexicographic.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blend: Option<Blend>,
    /// The aggregate fusion (an imported fuzzylite engine), one entry per
    /// output, a weighted output's Automatic type resolved; `None` otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub aggregate: Option<Vec<AggregateOutput>>,
    /// Aggregate only: how many term degrees follow the input memberships
    /// (one per output term, `Output::first_degree` on); 0 otherwise.
    #[serde(skip)]
    pub degree_slots: usize,
}

/// A blend fusion's tables (the formulas are in `ir::blend`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Blend {
    /// Per behaviour, in behaviour order: its context over the flat
    /// input-term list, `None` for weight 1.
    pub contexts: Vec<Option<Condition>>,
    pub combine: Combine,
    /// One per output, in output order.
    pub defuzzifiers: Vec<Defuzzifier>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Input {
    pub name: String,
    pub min: f64,
    pub max: f64,
    pub first_term: usize,
    pub term_names: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Output {
    pub name: String,
    /// `grid[j] = min + j * step`.
    pub min: f64,
    pub step: f64,
    /// The universe's upper end, for an imported engine's `lock-range`; the
    /// grid says the rest, so the dump leaves it out.
    #[serde(skip)]
    pub max: f64,
    pub grid: Vec<f64>,
    /// The smallest distance between two grid values that counts as different,
    /// for the magnitude tie-break.
    pub resolution: f64,
    pub term_names: Vec<String>,
    /// Each term's shape, so that the engine's compact fast path can recompute
    /// a sample exactly instead of storing it (see `engine::unimodal`).
    pub shapes: Vec<Shape>,
    /// `samples[term][j]`: the membership of grid point `j` in the term.
    pub samples: Vec<Vec<f64>>,
    /// The lexicographic tie-break (`largest`, unused, under a blend).
    pub tiebreak: TieBreak,
    /// Aggregate only: where this output's term degrees start in the
    /// engine's memberships (after the input terms'), which a weighted
    /// defuzzifier and a condition on the output read.
    #[serde(skip)]
    pub first_degree: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Behaviour {
    pub name: String,
    pub threshold: f64,
    /// The paper's min and max unless the behaviour was imported with others.
    #[serde(skip_serializing_if = "is_default")]
    pub operators: Operators,
    pub rules: Vec<Rule>,
    /// One entry per output the behaviour concludes on.
    pub outputs: Vec<OutputRules>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rule {
    pub label: String,
    pub weight: f64,
    pub condition: Condition,
    /// Aggregate only: the rule's conclusions in order, for the term degrees.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub consequents: Vec<Consequent>,
    /// Aggregate only, empty when no conclusion is hedged: per consequent,
    /// the hedges that apply to the degree from it on (`ir::HedgedConclusion`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub conclusion_hedges: Vec<Vec<Hedge>>,
    /// The condition reads an output's term degree, so its strength is
    /// known only when the rules before it have fired (aggregate only).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub reads_outputs: bool,
}

/// A rule's antecedent over the flat input-term list.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// The minimum of these memberships (a table row; empty means 1).
    AllOf(Vec<usize>),
    /// Anything else, evaluated as a tree.
    Expression(Node),
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Node {
    Term(usize),
    /// The degree so far of an output's term, at this index of the engine's
    /// memberships (`Output::first_degree` + term).
    Output(usize),
    Not(Box<Node>),
    Hedged(Hedge, Box<Node>),
    And(Vec<Node>),
    Or(Vec<Node>),
}

/// The rules of one behaviour that conclude on one output, grouped by term.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputRules {
    pub output: usize,
    pub groups: Vec<TermGroup>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermGroup {
    pub term: usize,
    pub rules: Vec<usize>,
}

/// Compiles a checked controller. The caller must not pass an IR with check
/// errors: universes must be non-empty and steps positive.
pub fn compile(controller: &Controller) -> Tables {
    let mut input_terms = Vec::new();
    let inputs = controller
        .inputs
        .iter()
        .map(|v| {
            let first_term = input_terms.len();
            input_terms.extend(v.terms.iter().map(|t| t.shape.clone()));
            Input {
                name: v.name.clone(),
                min: v.min,
                max: v.max,
                first_term,
                term_names: v.terms.iter().map(|t| t.name.clone()).collect(),
            }
        })
        .collect();
    let (priority, tolerance, tiebreaks) = match &controller.fusion {
        Fusion::Lexicographic {
            priority,
            tolerance,
            tiebreaks,
            ..
        } => (priority.clone(), *tolerance, tiebreaks.clone()),
        Fusion::Blend { behaviours, .. } | Fusion::Aggregate { behaviours, .. } => (
            behaviours.clone(),
            0.0,
            vec![TieBreak::Largest; controller.outputs.len()],
        ),
    };
    let aggregate = match &controller.fusion {
        Fusion::Aggregate { outputs, .. } => Some(resolve_weighted(controller, outputs)),
        _ => None,
    };
    let weighted = |o: usize| {
        aggregate
            .as_ref()
            .is_some_and(|a: &Vec<AggregateOutput>| a[o].defuzzifier.is_weighted())
    };
    let mut degree_slots = 0;
    let outputs = controller
        .outputs
        .iter()
        .zip(&tiebreaks)
        .enumerate()
        .map(|(o, (v, tiebreak))| {
            let mut table = output(v, *tiebreak, weighted(o));
            if aggregate.is_some() {
                table.first_degree = input_terms.len() + degree_slots;
                degree_slots += v.terms.len();
            }
            table
        })
        .collect::<Vec<Output>>();
    let term_offset = |input: usize| -> usize {
        controller.inputs[..input]
            .iter()
            .map(|v| v.terms.len())
            .sum()
    };
    let slots = Slots {
        term_offset: &term_offset,
        outputs: &outputs,
    };
    let behaviours = controller
        .behaviours
        .iter()
        .enumerate()
        .map(|(index, b)| {
            let mut table = behaviour(b, controller.outputs.len(), &slots, aggregate.is_some());
            if let Fusion::Aggregate {
                hedged_conclusions, ..
            } = &controller.fusion
            {
                for h in hedged_conclusions.iter().filter(|h| h.behaviour == index) {
                    if let Some(rule) = table.rules.get_mut(h.rule) {
                        let count = rule.consequents.len();
                        rule.conclusion_hedges.resize(count, Vec::new());
                        if let Some(hedges) = rule.conclusion_hedges.get_mut(h.consequent) {
                            hedges.push(h.hedge);
                        }
                    }
                }
            }
            table
        })
        .collect();
    let blend = match &controller.fusion {
        Fusion::Lexicographic { .. } | Fusion::Aggregate { .. } => None,
        Fusion::Blend {
            contexts,
            combine,
            defuzzifiers,
            ..
        } => Some(Blend {
            contexts: (0..controller.behaviours.len())
                .map(|b| {
                    let context = contexts.iter().find(|c| c.behaviour == b)?;
                    Some(condition(&context.condition, &slots))
                })
                .collect(),
            combine: *combine,
            defuzzifiers: defuzzifiers.clone(),
        }),
    };
    Tables {
        version: TABLES_VERSION,
        inputs,
        input_terms,
        outputs,
        behaviours,
        priority,
        tolerance,
        blend,
        aggregate,
        degree_slots,
    }
}

/// Where a condition's parts are read: input terms in the flat list, output
/// term degrees after them.
struct Slots<'a> {
    term_offset: &'a dyn Fn(usize) -> usize,
    outputs: &'a [Output],
}

/// The aggregate settings with each weighted output's Automatic type
/// replaced by the type its concluded terms give (pyfuzzylite infers it per
/// decision from the same terms; mixed kinds are a checker error, E0212).
fn resolve_weighted(controller: &Controller, outputs: &[AggregateOutput]) -> Vec<AggregateOutput> {
    outputs
        .iter()
        .enumerate()
        .map(|(o, setting)| {
            let mut setting = *setting;
            if setting.defuzzifier.is_weighted() && setting.weighted == WeightedType::Automatic {
                let concluded = controller.concluded_terms(o);
                let terms = &controller.outputs[o].terms;
                setting.weighted = WeightedType::infer(concluded.iter().map(|&t| &terms[t].shape))
                    .unwrap_or(WeightedType::Automatic);
            }
            setting
        })
        .collect()
}

fn is_default(operators: &Operators) -> bool {
    *operators == Operators::default()
}

/// An output's table; a `weighted` output (Takagi-Sugeno, Tsukamoto) has
/// no grid and no samples: its terms are evaluated at the degrees.
fn output(variable: &ir::Variable, tiebreak: TieBreak, weighted: bool) -> Output {
    let points = if weighted { 0 } else { variable.grid_len() };
    Output {
        name: variable.name.clone(),
        min: variable.min,
        step: variable.step.unwrap_or(0.0),
        max: variable.max,
        grid: (0..points).map(|j| variable.grid_point(j)).collect(),
        resolution: variable.step.unwrap_or(0.0) * 1e-6,
        term_names: variable.terms.iter().map(|t| t.name.clone()).collect(),
        shapes: variable.terms.iter().map(|t| t.shape.clone()).collect(),
        samples: variable
            .terms
            .iter()
            .map(|t| {
                (0..points)
                    .map(|j| variable.sampled_membership(t, j))
                    .collect()
            })
            .collect(),
        tiebreak,
        first_degree: 0,
    }
}

fn behaviour(b: &ir::Behaviour, outputs: usize, slots: &Slots, aggregate: bool) -> Behaviour {
    let rules = b
        .rules
        .iter()
        .map(|r| Rule {
            label: r.label.clone(),
            weight: r.weight,
            condition: condition(&r.antecedent, slots),
            consequents: if aggregate {
                r.consequents.clone()
            } else {
                Vec::new()
            },
            conclusion_hedges: Vec::new(),
            reads_outputs: r.antecedent.reads_outputs(),
        })
        .collect();
    let output_rules = (0..outputs)
        .filter_map(|output| {
            let mut groups: Vec<TermGroup> = Vec::new();
            for (index, rule) in b.rules.iter().enumerate() {
                for c in rule.consequents.iter().filter(|c| c.output == output) {
                    match groups.iter_mut().find(|g| g.term == c.term) {
                        Some(group) => group.rules.push(index),
                        None => groups.push(TermGroup {
                            term: c.term,
                            rules: vec![index],
                        }),
                    }
                }
            }
            (!groups.is_empty()).then_some(OutputRules { output, groups })
        })
        .collect();
    Behaviour {
        name: b.name.clone(),
        threshold: b.threshold,
        operators: b.operators,
        rules,
        outputs: output_rules,
    }
}

fn condition(antecedent: &Antecedent, slots: &Slots) -> Condition {
    match antecedent.as_conjunction() {
        Some(pairs) => Condition::AllOf(
            pairs
                .iter()
                .map(|(i, t)| (slots.term_offset)(*i) + t)
                .collect(),
        ),
        None => Condition::Expression(node(antecedent, slots)),
    }
}

fn node(antecedent: &Antecedent, slots: &Slots) -> Node {
    match antecedent {
        Antecedent::Is { input, term } => Node::Term((slots.term_offset)(*input) + term),
        Antecedent::OutputIs { output, term } => {
            Node::Output(slots.outputs[*output].first_degree + term)
        }
        Antecedent::Not(inner) => Node::Not(Box::new(node(inner, slots))),
        Antecedent::Hedged(hedge, inner) => Node::Hedged(*hedge, Box::new(node(inner, slots))),
        Antecedent::And(parts) => Node::And(parts.iter().map(|p| node(p, slots)).collect()),
        Antecedent::Or(parts) => Node::Or(parts.iter().map(|p| node(p, slots)).collect()),
    }
}

impl Rule {
    /// The degree the rule gives its conclusion `index` for `strength`: the
    /// hedges of that conclusion and of the ones before it applied in turn.
    pub fn conclusion_degree(&self, strength: f64, index: usize) -> f64 {
        self.conclusion_hedges
            .iter()
            .take(index + 1)
            .flatten()
            .fold(strength, |d, h| h.apply(d))
    }
}

impl Condition {
    /// The truth degree of the condition given every input term's membership
    /// (flat, as `Tables::input_terms`): min for and, max for or, 1 - x for not.
    pub fn truth(&self, memberships: &[f64]) -> f64 {
        match self {
            Condition::AllOf(terms) => terms.iter().map(|&t| memberships[t]).fold(1.0, f64::min),
            Condition::Expression(node) => node.truth(memberships),
        }
    }

    /// The truth degree under other operators than min and max (imported
    /// engines); `truth` is this with the defaults, kept apart as the hot path.
    pub fn truth_with(&self, memberships: &[f64], operators: &Operators) -> f64 {
        match self {
            Condition::AllOf(terms) => terms
                .iter()
                .fold(1.0, |a, &t| operators.conjunction.apply(a, memberships[t])),
            Condition::Expression(node) => node.truth_with(memberships, operators),
        }
    }
}

impl Node {
    pub fn truth(&self, memberships: &[f64]) -> f64 {
        match self {
            Node::Term(t) => memberships[*t],
            Node::Output(t) => output_degree(memberships, *t),
            Node::Not(inner) => 1.0 - inner.truth(memberships),
            Node::Hedged(hedge, inner) => hedge.apply(inner.truth(memberships)),
            Node::And(parts) => parts
                .iter()
                .map(|p| p.truth(memberships))
                .fold(1.0, f64::min),
            Node::Or(parts) => parts
                .iter()
                .map(|p| p.truth(memberships))
                .fold(0.0, f64::max),
        }
    }

    pub fn truth_with(&self, memberships: &[f64], operators: &Operators) -> f64 {
        match self {
            Node::Term(t) => memberships[*t],
            Node::Output(t) => output_degree(memberships, *t),
            Node::Not(inner) => 1.0 - inner.truth_with(memberships, operators),
            Node::Hedged(hedge, inner) => hedge.apply(inner.truth_with(memberships, operators)),
            Node::And(parts) => parts.iter().fold(1.0, |a, p| {
                operators
                    .conjunction
                    .apply(a, p.truth_with(memberships, operators))
            }),
            Node::Or(parts) => parts.iter().fold(0.0, |a, p| {
                operators
                    .disjunction
                    .apply(a, p.truth_with(memberships, operators))
            }),
        }
    }
}

/// An output term's degree where the caller keeps the degrees after the
/// input memberships (the engine); 0, as before any rule fired, where it
/// gives the input memberships alone (the linter's samples).
fn output_degree(memberships: &[f64], slot: usize) -> f64 {
    memberships.get(slot).copied().unwrap_or(0.0)
}
