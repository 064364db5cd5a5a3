//! The syntax tree: what the file says, with byte spans, before any name is resolved.

use crate::source::Span;

/// A name as written, with where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    pub text: String,
    pub span: Span,
}

/// A number as written (`-pi/2`, `30deg`, `2*near_at`): factors multiplied or
/// divided left to right, starting from 1. Literals are in plain units
/// (radians for `deg`); parameter names are resolved by the IR.
#[derive(Debug, Clone, PartialEq)]
pub struct Number {
    pub factors: Vec<Factor>,
    pub span: Span,
}

/// One factor of a number and whether it divides (`/`) or multiplies.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    pub divides: bool,
    pub value: FactorValue,
}

#[derive(Debug, Clone, PartialEq)]
pub enum FactorValue {
    Literal(f64),
    /// `near_at` or `-near_at`.
    Parameter {
        name: Name,
        negated: bool,
    },
}

impl Number {
    /// A plain number, as a single literal factor.
    pub fn literal(value: f64, span: Span) -> Number {
        Number {
            factors: vec![Factor {
                divides: false,
                value: FactorValue::Literal(value),
            }],
            span,
        }
    }

    /// The parameter names this number uses, in order.
    pub fn parameters(&self) -> impl Iterator<Item = &Name> {
        self.factors.iter().filter_map(|f| match &f.value {
            FactorValue::Parameter { name, .. } => Some(name),
            FactorValue::Literal(_) => None,
        })
    }

    /// The value, with each parameter's value from `value_of`; `None` when
    /// some parameter has none. Folded left to right from 1, so a plain
    /// literal is its value bit for bit.
    pub fn evaluate(&self, mut value_of: impl FnMut(&Name) -> Option<f64>) -> Option<f64> {
        let mut value = 1.0;
        for factor in &self.factors {
            let f = match &factor.value {
                FactorValue::Literal(v) => *v,
                FactorValue::Parameter { name, negated } => {
                    let v = value_of(name)?;
                    if *negated { -v } else { v }
                }
            };
            value = if factor.divides { value / f } else { value * f };
        }
        Some(value)
    }
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct File {
    pub items: Vec<Item>,
    /// Items that did not parse, by keyword and name where those could be
    /// read, so later stages can stay quiet about references to them.
    pub broken: Vec<BrokenItem>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BrokenItem {
    /// `terms`, `input`, `output`, `behaviour` or `fusion`.
    pub keyword: String,
    pub name: String,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    Parameter(Parameter),
    /// `keep coverage DEGREE`.
    KeepCoverage(Number),
    TermSet(TermSet),
    Variable(Variable),
    Behaviour(Behaviour),
    Fusion(Fusion),
}

/// `param NAME = VALUE in [MIN, MAX]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: Name,
    pub value: Number,
    pub min: Number,
    pub max: Number,
    /// `[MIN, MAX]`.
    pub range_span: Span,
    pub span: Span,
}

/// `terms NAME { ... }`.
#[derive(Debug, Clone, PartialEq)]
pub struct TermSet {
    pub name: Name,
    pub terms: Vec<TermDef>,
    pub span: Span,
}

/// `N = gaussian(0, 0.3)`, or `F = function(sin(x) / x)` (the shape
/// `function`, no numbers, the formula).
#[derive(Debug, Clone, PartialEq)]
pub struct TermDef {
    pub name: Name,
    pub shape: Name,
    pub args: Vec<Number>,
    pub formula: Option<FormulaExpr>,
    /// The `( ... )` part, for arity errors.
    pub args_span: Span,
    pub span: Span,
}

/// A formula as written, before its operators, functions and names are
/// looked up.
#[derive(Debug, Clone, PartialEq)]
pub struct FormulaExpr {
    pub node: FormulaNode,
    pub span: Span,
    /// The tree's depth, `usize::MAX` once past `MAX_FORMULA_DEPTH` (the
    /// tree is then cut short and reported, never walked).
    pub depth: usize,
}

pub use crate::diagnostic::MAX_FORMULA_DEPTH;

#[derive(Debug, Clone, PartialEq)]
pub enum FormulaNode {
    /// A literal (`pi` included); a negated literal is folded into one.
    Number(f64),
    /// `x` or a variable's name.
    Name(Name),
    /// `sin(x)`.
    Call { name: Name, args: Vec<FormulaExpr> },
    /// An operator as written (`+`, `not`, prefix `-` with one operand).
    Operator { op: String, args: Vec<FormulaExpr> },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Input,
    Output,
}

/// `input NAME in [min, max] (step s)? (uses SET | { terms })`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub role: Role,
    pub name: Name,
    pub min: Number,
    pub max: Number,
    pub universe_span: Span,
    pub step: Option<Number>,
    /// `midpoints N` (outputs only; the grammar admits it instead of `step`).
    pub midpoints: Option<Number>,
    pub terms: TermSource,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum TermSource {
    Uses(Name),
    Inline(Vec<TermDef>),
}

/// `behaviour NAME { statements }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Behaviour {
    pub name: Name,
    pub statements: Vec<BehaviourStatement>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum BehaviourStatement {
    Threshold {
        value: Number,
        span: Span,
    },
    Partial {
        span: Span,
    },
    /// `allow(lint, ...)` for the whole behaviour.
    Allow {
        lints: Vec<Name>,
    },
    /// `conjunction NAME`, `disjunction NAME` or `implication NAME`.
    Operator {
        kind: Name,
        operator: Name,
        span: Span,
    },
    Table(Table),
    Rule(RuleStatement),
}

/// `table (inputs) => (outputs) { rows }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub inputs: Vec<Name>,
    pub outputs: Vec<Name>,
    pub rows: Vec<Row>,
    pub span: Span,
}

/// `LABEL: cells => cells`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Lints silenced for this row by `@allow(...)` lines before it.
    pub allow: Vec<Name>,
    pub label: Option<Name>,
    pub conditions: Vec<Cell>,
    pub conclusions: Vec<Cell>,
    pub conditions_span: Span,
    pub conclusions_span: Span,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    DontCare(Span),
    Term(Name),
}

impl Cell {
    pub fn span(&self) -> Span {
        match self {
            Cell::DontCare(span) => *span,
            Cell::Term(name) => name.span,
        }
    }
}

/// `rule LABEL: if EXPR then v is T, ... (with W)?`.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleStatement {
    pub allow: Vec<Name>,
    pub label: Option<Name>,
    pub antecedent: Expr,
    /// `variable is [hedges] term`, each as written.
    pub consequents: Vec<Conclusion>,
    pub weight: Option<Number>,
    pub span: Span,
}

/// `u is S` or `u is very S` in a rule's `then` part.
#[derive(Debug, Clone, PartialEq)]
pub struct Conclusion {
    pub variable: Name,
    pub hedges: Vec<Name>,
    pub term: Name,
}

/// An antecedent expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// `variable is term`, `variable is not term`, `variable is very term`:
    /// the hedges (`not` among them) as written, left to right.
    Is {
        variable: Name,
        hedges: Vec<Name>,
        term: Name,
    },
    Not(Box<Expr>),
    And(Vec<Expr>),
    Or(Vec<Expr>),
}

/// `fusion STRATEGY { statements }` (the default) or `fusion NAME: STRATEGY { ... }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fusion {
    /// The name of an alternative fusion; `None` for the file's default.
    pub label: Option<Name>,
    pub strategy: Name,
    pub statements: Vec<FusionStatement>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum FusionStatement {
    Priority {
        order: Vec<Name>,
        span: Span,
    },
    /// `tolerance VALUE`, or `tolerance OUTPUT VALUE` in an aggregate fusion.
    Tolerance {
        output: Option<Name>,
        value: Number,
        span: Span,
    },
    Tiebreak {
        output: Name,
        rule: Name,
        span: Span,
    },
    /// `context BEHAVIOUR if EXPR`.
    Context {
        behaviour: Name,
        condition: Expr,
        span: Span,
    },
    /// `combine sets | values`.
    Combine {
        mode: Name,
        span: Span,
    },
    /// `defuzzify OUTPUT METHOD`.
    Defuzzify {
        output: Name,
        method: Name,
        span: Span,
    },
    /// `aggregation OUTPUT SNORM`.
    Aggregation {
        output: Name,
        norm: Name,
        span: Span,
    },
    /// `default OUTPUT VALUE`.
    Default {
        output: Name,
        value: Number,
        span: Span,
    },
    /// `lock OUTPUT previous | range`.
    Lock {
        output: Name,
        what: Name,
        span: Span,
    },
    /// `weighted OUTPUT takagi_sugeno | tsukamoto | automatic`.
    Weighted {
        output: Name,
        kind: Name,
        span: Span,
    },
    /// `activation OUTPUT THRESHOLD`.
    Activation {
        output: Name,
        value: Number,
        span: Span,
    },
}

impl FusionStatement {
    /// The keyword the statement starts with, for messages.
    pub fn keyword(&self) -> &'static str {
        match self {
            FusionStatement::Priority { .. } => "priority",
            FusionStatement::Tolerance { .. } => "tolerance",
            FusionStatement::Tiebreak { .. } => "tiebreak",
            FusionStatement::Context { .. } => "context",
            FusionStatement::Combine { .. } => "combine",
            FusionStatement::Defuzzify { .. } => "defuzzify",
            FusionStatement::Aggregation { .. } => "aggregation",
            FusionStatement::Default { .. } => "default",
            FusionStatement::Lock { .. } => "lock",
            FusionStatement::Weighted { .. } => "weighted",
            FusionStatement::Activation { .. } => "activation",
        }
    }

    pub fn span(&self) -> Span {
        match self {
            FusionStatement::Priority { span, .. }
            | FusionStatement::Tolerance { span, .. }
            | FusionStatement::Tiebreak { span, .. }
            | FusionStatement::Context { span, .. }
            | FusionStatement::Combine { span, .. }
            | FusionStatement::Defuzzify { span, .. }
            | FusionStatement::Aggregation { span, .. }
            | FusionStatement::Default { span, .. }
            | FusionStatement::Lock { span, .. }
            | FusionStatement::Weighted { span, .. }
            | FusionStatement::Activation { span, .. } => *span,
        }
    }
}
