//! Stage 2: the intermediate representation: names resolved to indices, units
//! applied, serialisable with serde under a format version.
//!
//! The IR is what every later stage reads (check, lint, compile, the reference
//! evaluator, importers and exporters). It knows nothing of pest; `lower` builds
//! it from the syntax tree. Spans are kept for diagnostics but not serialised.

mod aggregate;
mod blend;
mod disable;
pub mod formula;
mod lower;
mod select;

pub use aggregate::{AggregateOutput, HedgedConclusion};
pub use blend::{Context, NamedFusion};
pub use disable::NoSuchBehaviour;
pub use lower::{DEFAULT_MIDPOINTS, lower};
pub use select::NoSuchFusion;

use crate::fuzzy::{Combine, Defuzzifier, Hedge, SNorm, Strategy, TNorm, TieBreak};
use crate::membership::Shape;
use crate::source::Span;
use serde::{Deserialize, Serialize};

/// Bumped whenever the serialised form changes incompatibly.
pub const IR_VERSION: u32 = 3;

/// A whole controller: variables, behaviours and how their outputs are fused.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    pub version: u32,
    pub inputs: Vec<Variable>,
    pub outputs: Vec<Variable>,
    pub behaviours: Vec<Behaviour>,
    /// The active fusion: the file's default (its one unnamed `fusion`
    /// block) unless `select_fusion` made an alternative active.
    pub fusion: Fusion,
    /// The named alternatives (`fusion NAME: STRATEGY { ... }`), in file order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub alternatives: Vec<NamedFusion>,
    /// The alternative that `fusion` is a copy of; `None` for the default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub selected: Option<String>,
    /// What `bbfm tune` may change: every use of a parameter is already
    /// resolved to its value above, so nothing else reads this.
    #[serde(default, skip_serializing_if = "Tuning::is_empty")]
    pub tuning: Tuning,
}

/// The file's tunable parameters and what tuning must keep.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Tuning {
    /// In file order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<Parameter>,
    /// `keep coverage DEGREE`: the least degree of the best term at every
    /// point of every input's universe that tuning keeps.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub keep_coverage: Option<f64>,
    #[serde(skip)]
    pub keep_coverage_span: Span,
}

impl Tuning {
    pub fn is_empty(&self) -> bool {
        self.parameters.is_empty() && self.keep_coverage.is_none()
    }
}

/// `param NAME = VALUE in [MIN, MAX]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    pub name: String,
    pub value: f64,
    pub min: f64,
    pub max: f64,
    /// The name in its declaration.
    #[serde(skip)]
    pub span: Span,
    /// The value as written: what a tuner rewrites.
    #[serde(skip)]
    pub value_span: Span,
    #[serde(skip)]
    pub range_span: Span,
    /// The range's bounds as written.
    #[serde(skip)]
    pub min_span: Span,
    #[serde(skip)]
    pub max_span: Span,
    /// Every number that names the parameter.
    #[serde(skip)]
    pub uses: Vec<Span>,
}

/// An input or output variable with its universe and linguistic terms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    pub name: String,
    pub min: f64,
    pub max: f64,
    /// The discretisation step of an output's domain; `None` for inputs.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub step: Option<f64>,
    /// The shared term set the terms came from, if any.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub term_set: Option<String>,
    /// An output sampled fuzzylite's way: at the midpoints of this many equal
    /// cells of the universe instead of `min, min + step, ...`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub midpoints: Option<usize>,
    /// An output sampled jFuzzyLogic's way (`--profile jfuzzylogic`): at
    /// the left ends of this many equal cells, `min + i (max - min) / n`
    /// for i = 0..n-1 (`DefuzzifierContinuous`); the rule language cannot
    /// write it.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub left_ends: Option<usize>,
    pub terms: Vec<Term>,
    #[serde(skip)]
    pub span: Span,
    #[serde(skip)]
    pub universe_span: Span,
    #[serde(skip)]
    pub step_span: Span,
}

/// A linguistic term: a name and a membership function.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Term {
    pub name: String,
    #[serde(flatten)]
    pub shape: Shape,
    #[serde(skip)]
    pub span: Span,
    /// The parameter list `( ... )` as written.
    #[serde(skip)]
    pub args_span: Span,
    /// Each parameter as written.
    #[serde(skip)]
    pub param_spans: Vec<Span>,
}

/// A behaviour: a fuzzy controller with fuzzification and inference only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Behaviour {
    pub name: String,
    /// The behaviour is inactive when its strongest rule fires below this.
    pub threshold: f64,
    pub operators: Operators,
    pub rules: Vec<Rule>,
    /// Meant to be silent in parts of the input space: no coverage lint.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub partial: bool,
    /// Lints silenced for the whole behaviour.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allow: Vec<LintName>,
    #[serde(skip)]
    pub span: Span,
    #[serde(skip)]
    pub threshold_span: Span,
}

/// A lint name (or code) as written in `allow(...)` or `@allow(...)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct LintName {
    pub name: String,
    #[serde(skip)]
    pub span: Span,
}

impl Behaviour {
    /// Whether any rule of this behaviour concludes on output `output`.
    pub fn concludes_on(&self, output: usize) -> bool {
        self.rules
            .iter()
            .any(|r| r.consequents.iter().any(|c| c.output == output))
    }
}

/// The fuzzy operators of a behaviour. The paper's max-min inference is the
/// only combination so far; the fields exist so imported engines can say theirs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Operators {
    pub conjunction: TNorm,
    pub disjunction: SNorm,
    pub implication: TNorm,
    pub aggregation: SNorm,
}

/// One if-then rule. A table row is a conjunction of its non-don't-care cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// The row label as written (the paper's rule number), or `#N` for the
    /// N-th unlabelled rule of its behaviour.
    pub label: String,
    pub antecedent: Antecedent,
    pub consequents: Vec<Consequent>,
    /// Scales the rule's strength; 1 unless written `with W`.
    pub weight: f64,
    /// Lints silenced for this rule.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allow: Vec<LintName>,
    #[serde(skip)]
    pub span: Span,
    #[serde(skip)]
    pub weight_span: Span,
}

/// A condition over the inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Antecedent {
    /// `inputs[input] is terms[term]`.
    Is {
        input: usize,
        term: usize,
    },
    /// `outputs[output] is terms[term]` in an imported rule's condition: the
    /// degree that term has from the rules fired before (fuzzylite's
    /// `Aggregated.activation_degree`; `ir::aggregate`).
    OutputIs {
        output: usize,
        term: usize,
    },
    Not(Box<Antecedent>),
    /// A hedge applied to the truth of the part (imported rules only).
    Hedged(Hedge, Box<Antecedent>),
    /// The minimum of the parts; an empty conjunction (a row of don't cares) is 1.
    And(Vec<Antecedent>),
    /// The maximum of the parts; an empty disjunction is 0.
    Or(Vec<Antecedent>),
}

impl Antecedent {
    /// Whether the condition reads an output's term degree anywhere.
    pub fn reads_outputs(&self) -> bool {
        match self {
            Antecedent::Is { .. } => false,
            Antecedent::OutputIs { .. } => true,
            Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => inner.reads_outputs(),
            Antecedent::And(parts) | Antecedent::Or(parts) => {
                parts.iter().any(Antecedent::reads_outputs)
            }
        }
    }

    /// The `(input, term)` pairs when this is a plain conjunction of terms (a
    /// table row), the form the fast paths and lints understand.
    pub fn as_conjunction(&self) -> Option<Vec<(usize, usize)>> {
        match self {
            Antecedent::Is { input, term } => Some(vec![(*input, *term)]),
            Antecedent::And(parts) => parts
                .iter()
                .map(|p| match p {
                    Antecedent::Is { input, term } => Some((*input, *term)),
                    _ => None,
                })
                .collect(),
            _ => None,
        }
    }
}

/// `outputs[output] is terms[term]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Consequent {
    pub output: usize,
    pub term: usize,
}

/// How the behaviours' output sets become one command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "strategy", rename_all = "snake_case")]
pub enum Fusion {
    /// Eqs. 14-17: per output, each behaviour in priority order keeps the
    /// maximisers of its membership among what the previous ones kept.
    Lexicographic {
        /// Behaviour indices, most important first.
        priority: Vec<usize>,
        /// Values within this of the maximum count as maximal.
        tolerance: f64,
        /// One per output, in output order.
        tiebreaks: Vec<TieBreak>,
        #[serde(skip)]
        tolerance_span: Span,
    },
    /// Context-dependent blending (Saffiotti) and the two fuzzy fusions of
    /// the paper's Figure 4; the formulas are in `ir::blend`.
    Blend {
        /// Behaviour indices that take part, in file order.
        behaviours: Vec<usize>,
        /// The meta-rules; a behaviour without one has weight 1.
        contexts: Vec<Context>,
        combine: Combine,
        /// One per output, in output order.
        defuzzifiers: Vec<Defuzzifier>,
    },
    /// A plain fuzzylite engine (imported): every behaviour's rules
    /// aggregated per output, then defuzzified; the formulas are in
    /// `ir::aggregate`.
    Aggregate {
        /// Behaviour indices that take part, in file order.
        behaviours: Vec<usize>,
        /// One per output, in output order.
        outputs: Vec<AggregateOutput>,
        /// The hedged conclusions of the rules, in rule and application order.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        hedged_conclusions: Vec<HedgedConclusion>,
    },
}

impl Fusion {
    /// The behaviours that take part: the priority order of a lexicographic
    /// fusion, the blended behaviours of a blend.
    pub fn participants(&self) -> &[usize] {
        match self {
            Fusion::Lexicographic { priority, .. } => priority,
            Fusion::Blend { behaviours, .. } | Fusion::Aggregate { behaviours, .. } => behaviours,
        }
    }

    pub fn strategy(&self) -> Strategy {
        match self {
            Fusion::Lexicographic { .. } => Strategy::Lexicographic,
            Fusion::Blend { .. } => Strategy::Blend,
            Fusion::Aggregate { .. } => Strategy::Aggregate,
        }
    }
}

impl Variable {
    /// The number of grid points of an output's domain: min, min + step, ...
    /// up to max (a last partial step is dropped). 0 for inputs.
    pub fn grid_len(&self) -> usize {
        if let Some(cells) = self.midpoints.or(self.left_ends) {
            return cells;
        }
        match self.step {
            Some(step) if step > 0.0 && self.max > self.min => {
                // The epsilon keeps [0, 1.3] step 0.01 at 131 points despite rounding;
                // max/step - min/step cannot overflow where (max - min)/step can.
                (self.max / step - self.min / step + 1e-9).floor() as usize + 1
            }
            _ => 0,
        }
    }

    /// The value of grid point `index`.
    pub fn grid_point(&self, index: usize) -> f64 {
        if let Some(cells) = self.midpoints {
            // fuzzylite's `Op.midpoints`, operation for operation.
            return self.min + (index as f64 + 0.5) * ((self.max - self.min) / cells as f64);
        }
        if let Some(cells) = self.left_ends {
            return self.min + index as f64 * ((self.max - self.min) / cells as f64);
        }
        self.min + index as f64 * self.step.unwrap_or(0.0)
    }

    /// The membership of grid point `index` in `term`: the shape's value
    /// there, except that a singleton is 1 at the grid point nearest to it.
    pub fn sampled_membership(&self, term: &Term, index: usize) -> f64 {
        match term.shape {
            Shape::Singleton { at } => {
                let step = self.step.unwrap_or(1.0);
                // A singleton inside the universe but in the dropped partial
                // last step belongs to the last grid point.
                let last = self.grid_len().saturating_sub(1) as f64;
                let nearest = ((at - self.min) / step).round().min(last);
                let inside = (self.min..=self.max).contains(&at);
                if inside && nearest >= 0.0 && nearest as usize == index {
                    1.0
                } else {
                    0.0
                }
            }
            ref shape => shape.membership(self.grid_point(index)),
        }
    }

    pub fn term_index(&self, name: &str) -> Option<usize> {
        self.terms.iter().position(|t| t.name == name)
    }
}

impl Controller {
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| v.name == name)
    }

    /// The terms of output `o` that some rule concludes on, in term order.
    pub fn concluded_terms(&self, o: usize) -> Vec<usize> {
        let mut used = vec![false; self.outputs.get(o).map_or(0, |v| v.terms.len())];
        for rule in self.behaviours.iter().flat_map(|b| &b.rules) {
            for c in rule.consequents.iter().filter(|c| c.output == o) {
                if let Some(u) = used.get_mut(c.term) {
                    *u = true;
                }
            }
        }
        (0..used.len()).filter(|&t| used[t]).collect()
    }

    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|v| v.name == name)
    }
}

#[cfg(test)]
mod tests;
