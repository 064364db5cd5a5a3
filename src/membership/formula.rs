//! Formulas: the expression of a `function` term (fuzzylite's `Function`),
//! a tree over `x` (the term's argument: a point of the universe, or a
//! weighted output's activation degree), numbers, the values of the
//! controller's variables and fuzzylite's operators and functions. Each
//! operation is computed as pyfuzzylite 8 computes it (numpy's functions,
//! `fuzzylite.operation.Op`), so an imported engine gives its numbers.
//! Pure math: names are resolved to slots by the IR.

use serde::{Deserialize, Serialize};

/// A formula as a tree, evaluated children first, left to right, as
/// fuzzylite evaluates its parse tree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "node", rename_all = "snake_case")]
pub enum Formula {
    Number {
        value: f64,
    },
    /// The term's own argument.
    X,
    /// A variable's value: `slot` indexes the values an evaluation is given
    /// (the inputs in order, then the outputs); `usize::MAX` while the name
    /// is unresolved, which evaluates to NaN.
    Variable {
        name: String,
        slot: usize,
    },
    Apply {
        op: Op,
        args: Vec<Formula>,
    },
}

/// What an unresolved variable's slot holds.
pub const UNRESOLVED: usize = usize::MAX;

/// The operations of a formula, fuzzylite's operators and functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Op {
    Negate,
    Not,
    Add,
    Subtract,
    Multiply,
    Divide,
    Modulo,
    Power,
    And,
    Or,
    Gt,
    Ge,
    Eq,
    Neq,
    Le,
    Lt,
    Min,
    Max,
    Atan2,
    Fmod,
    Abs,
    Fabs,
    Acos,
    Asin,
    Atan,
    Ceil,
    Cos,
    Cosh,
    Exp,
    Floor,
    Log,
    Log10,
    Log1p,
    Round,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
    Acosh,
    Asinh,
    Atanh,
}

/// How an operation is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// Before its operand (`-x`, `not x`).
    Prefix,
    /// Between its two operands, with the language's precedence (higher
    /// binds tighter) and whether it groups to the right (`^`).
    Infix { precedence: u8, right: bool },
    /// A call `name(a, b)`.
    Call,
}

/// One operation: how the language and fuzzylite write it, and its arity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OpRow {
    pub op: Op,
    /// The language's word (`sin`, `+`, `not`).
    pub bbfm: &'static str,
    /// fuzzylite's (`sin`, `+`, `!`).
    pub fuzzylite: &'static str,
    pub arity: usize,
    pub form: Form,
    /// fuzzylite's precedence of an operator (`FunctionFactory`: 100 for
    /// `!` and `~` down to 50 for `or`), 0 for a function.
    pub fuzzylite_precedence: u8,
}

const fn row(
    op: Op,
    bbfm: &'static str,
    fuzzylite: &'static str,
    arity: usize,
    form: Form,
    fuzzylite_precedence: u8,
) -> OpRow {
    OpRow {
        op,
        bbfm,
        fuzzylite,
        arity,
        form,
        fuzzylite_precedence,
    }
}

const fn call(op: Op, name: &'static str, arity: usize) -> OpRow {
    row(op, name, name, arity, Form::Call, 0)
}

const fn infix(op: Op, bbfm: &'static str, fl: &'static str, prec: u8, flp: u8) -> OpRow {
    let form = Form::Infix {
        precedence: prec,
        right: matches!(op, Op::Power),
    };
    row(op, bbfm, fl, 2, form, flp)
}

/// The language's precedence of `-` and `not` (between `^` and `*`).
pub const PREFIX: u8 = 45;

/// Every operation. In the language `-` and `not` bind looser than `^`
/// (`-x^2` is `-(x^2)`); fuzzylite's `~` and `!` bind tighter than its `^`,
/// and its writer parenthesises to keep the tree.
pub const OPS: &[OpRow] = &[
    row(Op::Negate, "-", "~", 1, Form::Prefix, 100),
    row(Op::Not, "not", "!", 1, Form::Prefix, 100),
    infix(Op::Power, "^", "^", 50, 90),
    infix(Op::Multiply, "*", "*", 40, 80),
    infix(Op::Divide, "/", "/", 40, 80),
    infix(Op::Modulo, "%", "%", 40, 80),
    infix(Op::Add, "+", "+", 30, 70),
    infix(Op::Subtract, "-", "-", 30, 70),
    infix(Op::And, "and", "and", 20, 60),
    infix(Op::Or, "or", "or", 10, 50),
    call(Op::Gt, "gt", 2),
    call(Op::Ge, "ge", 2),
    call(Op::Eq, "eq", 2),
    call(Op::Neq, "neq", 2),
    call(Op::Le, "le", 2),
    call(Op::Lt, "lt", 2),
    call(Op::Min, "min", 2),
    call(Op::Max, "max", 2),
    call(Op::Atan2, "atan2", 2),
    call(Op::Fmod, "fmod", 2),
    call(Op::Abs, "abs", 1),
    call(Op::Fabs, "fabs", 1),
    call(Op::Acos, "acos", 1),
    call(Op::Asin, "asin", 1),
    call(Op::Atan, "atan", 1),
    call(Op::Ceil, "ceil", 1),
    call(Op::Cos, "cos", 1),
    call(Op::Cosh, "cosh", 1),
    call(Op::Exp, "exp", 1),
    call(Op::Floor, "floor", 1),
    call(Op::Log, "log", 1),
    call(Op::Log10, "log10", 1),
    call(Op::Log1p, "log1p", 1),
    call(Op::Round, "round", 1),
    call(Op::Sin, "sin", 1),
    call(Op::Sinh, "sinh", 1),
    call(Op::Sqrt, "sqrt", 1),
    call(Op::Tan, "tan", 1),
    call(Op::Tanh, "tanh", 1),
    call(Op::Acosh, "acosh", 1),
    call(Op::Asinh, "asinh", 1),
    call(Op::Atanh, "atanh", 1),
];

impl Op {
    pub fn row(self) -> &'static OpRow {
        OPS.iter()
            .find(|r| r.op == self)
            .expect("every op has a row")
    }

    /// The function the language calls `name` (`sin(x)`), if any.
    pub fn function(name: &str) -> Option<&'static OpRow> {
        OPS.iter().find(|r| r.form == Form::Call && r.bbfm == name)
    }

    /// The language's function names, for did-you-mean.
    pub fn function_names() -> impl Iterator<Item = &'static str> {
        OPS.iter().filter(|r| r.form == Form::Call).map(|r| r.bbfm)
    }

    fn apply(self, a: f64, b: f64) -> f64 {
        let truth = |t: bool| if t { 1.0 } else { 0.0 };
        // numpy's comparisons of fuzzylite's `Op`: equality counts two NaNs equal.
        let same = a == b || (a.is_nan() && b.is_nan());
        match self {
            Op::Negate => -a,
            Op::Not => truth(a == 0.0),
            Op::Add => a + b,
            Op::Subtract => a - b,
            Op::Multiply => a * b,
            Op::Divide => a / b,
            Op::Modulo => remainder(a, b),
            Op::Power => a.powf(b),
            Op::And => truth(a != 0.0 && b != 0.0),
            Op::Or => truth(a != 0.0 || b != 0.0),
            Op::Gt => truth(a > b),
            Op::Ge => truth(a >= b || same),
            Op::Eq => truth(same),
            Op::Neq => truth(!same),
            Op::Le => truth(a <= b || same),
            Op::Lt => truth(a < b),
            // Python's built-in min and max of two: the first unless the second is strictly beyond.
            Op::Min => {
                if b < a {
                    b
                } else {
                    a
                }
            }
            Op::Max => {
                if b > a {
                    b
                } else {
                    a
                }
            }
            Op::Atan2 => a.atan2(b),
            Op::Fmod => a % b,
            Op::Abs | Op::Fabs => a.abs(),
            Op::Acos => a.acos(),
            Op::Asin => a.asin(),
            Op::Atan => a.atan(),
            Op::Ceil => a.ceil(),
            Op::Cos => a.cos(),
            Op::Cosh => a.cosh(),
            Op::Exp => a.exp(),
            Op::Floor => a.floor(),
            Op::Log => a.ln(),
            Op::Log10 => a.log10(),
            Op::Log1p => a.ln_1p(),
            // numpy rounds halves to even.
            Op::Round => a.round_ties_even(),
            Op::Sin => a.sin(),
            Op::Sinh => a.sinh(),
            Op::Sqrt => a.sqrt(),
            Op::Tan => a.tan(),
            Op::Tanh => a.tanh(),
            Op::Acosh => a.acosh(),
            Op::Asinh => a.asinh(),
            Op::Atanh => a.atanh(),
        }
    }
}

/// numpy's `remainder` (Python's `%`): the sign of the divisor.
fn remainder(a: f64, b: f64) -> f64 {
    let r = a % b;
    if b == 0.0 {
        r
    } else if r != 0.0 {
        if (b < 0.0) != (r < 0.0) { r + b } else { r }
    } else {
        0.0f64.copysign(b)
    }
}

impl Formula {
    pub fn number(value: f64) -> Formula {
        Formula::Number { value }
    }

    pub fn apply(op: Op, args: Vec<Formula>) -> Formula {
        Formula::Apply { op, args }
    }

    /// The value at `x` with the variables' `values` (a slot without a
    /// value, or unresolved, reads NaN).
    pub fn evaluate(&self, x: f64, values: &[f64]) -> f64 {
        match self {
            Formula::Number { value } => *value,
            Formula::X => x,
            Formula::Variable { slot, .. } => values.get(*slot).copied().unwrap_or(f64::NAN),
            Formula::Apply { op, args } => {
                let a = args.first().map_or(f64::NAN, |f| f.evaluate(x, values));
                let b = args.get(1).map_or(f64::NAN, |f| f.evaluate(x, values));
                op.apply(a, b)
            }
        }
    }

    /// Whether the formula reads a variable (then it is no function of x alone).
    pub fn reads_variables(&self) -> bool {
        let mut found = false;
        self.visit(&mut |f| found |= matches!(f, Formula::Variable { .. }));
        found
    }

    /// Every node, parents before children.
    pub fn visit(&self, f: &mut impl FnMut(&Formula)) {
        f(self);
        if let Formula::Apply { args, .. } = self {
            for arg in args {
                arg.visit(f);
            }
        }
    }

    /// Every variable node, to resolve names to slots.
    pub fn variables_mut(&mut self, f: &mut impl FnMut(&str, &mut usize)) {
        match self {
            Formula::Variable { name, slot } => f(name, slot),
            Formula::Apply { args, .. } => {
                for arg in args {
                    arg.variables_mut(f);
                }
            }
            _ => {}
        }
    }

    /// The value when the formula reads neither `x` nor a variable (a
    /// divisor known before any evaluation); `None` otherwise.
    pub fn constant(&self) -> Option<f64> {
        match self {
            Formula::Number { value } => Some(*value),
            Formula::X | Formula::Variable { .. } => None,
            Formula::Apply { op, args } => {
                let values: Option<Vec<f64>> = args.iter().map(Formula::constant).collect();
                let values = values?;
                Some(op.apply(
                    values.first().copied().unwrap_or(f64::NAN),
                    values.get(1).copied().unwrap_or(f64::NAN),
                ))
            }
        }
    }

    /// The divisions (`/`, `%`, `fmod`) whose divisor is a known zero.
    pub fn zero_divisors(&self) -> Vec<&Formula> {
        let mut found = Vec::new();
        self.collect_zero_divisors(&mut found);
        found
    }

    fn collect_zero_divisors<'a>(&'a self, found: &mut Vec<&'a Formula>) {
        if let Formula::Apply { op, args } = self {
            if matches!(op, Op::Divide | Op::Modulo | Op::Fmod)
                && args.get(1).and_then(Formula::constant) == Some(0.0)
            {
                found.push(self);
            }
            for arg in args {
                arg.collect_zero_divisors(found);
            }
        }
    }

    /// The formula in the language's words, parenthesised only where the
    /// language's precedence needs it.
    pub fn to_bbfm(&self) -> String {
        Writer {
            name: |r: &OpRow| r.bbfm,
            precedence: |r: &OpRow| match r.form {
                Form::Infix { precedence, .. } => precedence,
                // Below `^` and above `*`: `-x^2` is `-(x^2)`, `-x * y` is `(-x) * y`.
                Form::Prefix => PREFIX,
                Form::Call => u8::MAX,
            },
            number: |v: f64| {
                if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
                    (format!("-{}", -v), PREFIX)
                } else {
                    (format!("{v}"), u8::MAX)
                }
            },
            spaced_prefix: |r: &OpRow| r.op == Op::Not,
        }
        .write(self)
        .0
    }

    /// The formula as fuzzylite reads it back to the same tree: its `~` for
    /// a negative number, which its tokenizer would split (`x - 3`), and
    /// numbers without exponents.
    pub fn to_fuzzylite(&self) -> String {
        Writer {
            name: |r: &OpRow| r.fuzzylite,
            precedence: |r: &OpRow| r.fuzzylite_precedence,
            number: |v: f64| {
                if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
                    (format!("~{}", -v), 100)
                } else {
                    (format!("{v}"), u8::MAX)
                }
            },
            spaced_prefix: |_: &OpRow| false,
        }
        .write(self)
        .0
    }
}

/// Writes a tree with the fewest parentheses a precedence table needs.
struct Writer<N, P, V, S> {
    name: N,
    precedence: P,
    number: V,
    spaced_prefix: S,
}

impl<N, P, V, S> Writer<N, P, V, S>
where
    N: Fn(&OpRow) -> &'static str,
    P: Fn(&OpRow) -> u8,
    V: Fn(f64) -> (String, u8),
    S: Fn(&OpRow) -> bool,
{
    /// The text and its precedence (`u8::MAX` for an atom).
    fn write(&self, formula: &Formula) -> (String, u8) {
        match formula {
            Formula::Number { value } => (self.number)(*value),
            Formula::X => ("x".into(), u8::MAX),
            Formula::Variable { name, .. } => (name.clone(), u8::MAX),
            Formula::Apply { op, args } => {
                let row = op.row();
                let name = (self.name)(row);
                let prec = (self.precedence)(row);
                let texts: Vec<(String, u8)> = args.iter().map(|a| self.write(a)).collect();
                match row.form {
                    Form::Call => {
                        let inner: Vec<&str> = texts.iter().map(|t| t.0.as_str()).collect();
                        (format!("{name}({})", inner.join(", ")), u8::MAX)
                    }
                    Form::Prefix => {
                        let (text, p) = &texts[0];
                        // A prefix operator groups to the right: only a looser operand needs parentheses.
                        let operand = if *p < prec {
                            format!("({text})")
                        } else {
                            text.clone()
                        };
                        let gap = if (self.spaced_prefix)(row) { " " } else { "" };
                        (format!("{name}{gap}{operand}"), prec)
                    }
                    Form::Infix { right, .. } => {
                        let wrap = |(text, p): &(String, u8), tight: bool| {
                            if *p < prec || (tight && *p == prec) {
                                format!("({text})")
                            } else {
                                text.clone()
                            }
                        };
                        let left = wrap(&texts[0], right);
                        let right_text = wrap(&texts[1], !right);
                        (format!("{left} {name} {right_text}"), prec)
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(name: &str, slot: usize) -> Formula {
        Formula::Variable {
            name: name.into(),
            slot,
        }
    }

    #[test]
    fn operations_follow_numpy_and_python() {
        let eval = |op: Op, a: f64, b: f64| {
            Formula::apply(op, vec![Formula::number(a), Formula::number(b)]).evaluate(0.0, &[])
        };
        assert_eq!(eval(Op::Modulo, -7.0, 3.0), 2.0);
        assert_eq!(eval(Op::Modulo, 7.0, -3.0), -2.0);
        assert_eq!(eval(Op::Fmod, -7.0, 3.0), -1.0);
        assert_eq!(eval(Op::Round, 2.5, 0.0), 2.0);
        assert_eq!(eval(Op::Round, 3.5, 0.0), 4.0);
        assert_eq!(eval(Op::Eq, f64::NAN, f64::NAN), 1.0);
        assert_eq!(eval(Op::Lt, f64::NAN, 1.0), 0.0);
        assert_eq!(eval(Op::Ge, 1.0, 1.0), 1.0);
        assert!(eval(Op::Min, f64::NAN, 1.0).is_nan());
        assert_eq!(eval(Op::Min, 1.0, f64::NAN), 1.0);
        assert_eq!(eval(Op::And, f64::NAN, 2.0), 1.0);
        assert_eq!(eval(Op::Divide, 1.0, 0.0), f64::INFINITY);
    }

    #[test]
    fn variables_read_their_slots_and_unresolved_ones_nan() {
        let f = Formula::apply(
            Op::Divide,
            vec![Formula::apply(Op::Sin, vec![var("a", 0)]), var("a", 0)],
        );
        assert_eq!(f.evaluate(0.0, &[2.0]), 2f64.sin() / 2.0);
        assert!(var("b", UNRESOLVED).evaluate(0.0, &[1.0]).is_nan());
        assert!(f.reads_variables());
        assert!(!Formula::X.reads_variables());
    }

    #[test]
    fn known_zero_divisors_are_found() {
        let zero = Formula::apply(
            Op::Subtract,
            vec![Formula::number(1.0), Formula::number(1.0)],
        );
        let f = Formula::apply(Op::Divide, vec![Formula::X, zero]);
        assert_eq!(f.zero_divisors().len(), 1);
        let g = Formula::apply(Op::Divide, vec![Formula::number(1.0), Formula::X]);
        assert!(g.zero_divisors().is_empty());
    }

    #[test]
    fn writers_parenthesise_by_precedence() {
        let x = || Formula::X;
        let n = Formula::number;
        let sum = Formula::apply(Op::Add, vec![x(), n(1.0)]);
        let f = Formula::apply(Op::Multiply, vec![sum.clone(), n(-2.0)]);
        assert_eq!(f.to_bbfm(), "(x + 1) * -2");
        assert_eq!(f.to_fuzzylite(), "(x + 1) * ~2");
        let power = Formula::apply(Op::Power, vec![n(-2.0), n(2.0)]);
        assert_eq!(power.to_bbfm(), "(-2) ^ 2");
        assert_eq!(power.to_fuzzylite(), "~2 ^ 2");
        let neg_power = Formula::apply(
            Op::Negate,
            vec![Formula::apply(Op::Power, vec![x(), n(2.0)])],
        );
        assert_eq!(neg_power.to_bbfm(), "-x ^ 2");
        let neg_product = Formula::apply(
            Op::Negate,
            vec![Formula::apply(Op::Multiply, vec![x(), x()])],
        );
        assert_eq!(neg_product.to_bbfm(), "-(x * x)");
        assert_eq!(neg_power.to_fuzzylite(), "~(x ^ 2)");
        let left = Formula::apply(Op::Subtract, vec![x(), sum]);
        assert_eq!(left.to_bbfm(), "x - (x + 1)");
        let right_power = Formula::apply(
            Op::Power,
            vec![x(), Formula::apply(Op::Power, vec![x(), x()])],
        );
        assert_eq!(right_power.to_bbfm(), "x ^ x ^ x");
        let call = Formula::apply(Op::Lt, vec![x(), n(0.000001)]);
        assert_eq!(call.to_fuzzylite(), "lt(x, 0.000001)");
        let not = Formula::apply(Op::Not, vec![x()]);
        assert_eq!(not.to_bbfm(), "not x");
        assert_eq!(not.to_fuzzylite(), "!x");
    }
}
