//! fuzzylite's `Function` formulas (FLL `term: f Function sin(x)/x`, FCL
//! `TERM f := Function ...;`, FIS `'function',[...]`) <-> `membership::Formula`,
//! read as pyfuzzylite 8 reads them (`Function.format_infix`,
//! `infix_to_postfix`, `parse`): every operator spaced apart, then the
//! shunting-yard algorithm with `FunctionFactory`'s precedences (fuzzylite
//! C++'s `Function::space` and `toPostfix` agree on the formulas C++ reads;
//! `**`, `.-`, `.+` and `pi` are pyfuzzylite's alone). Names other than `x`
//! are variables, resolved by the reader (`ir::formula`). A negated number
//! (`~3`) becomes the number, as the rule language reads `-3`. Written back
//! by `Formula::to_fuzzylite`.

use crate::membership::Formula;
use crate::membership::formula::{Form, OPS, Op, OpRow, UNRESOLVED};

/// A token of fuzzylite's own: a row of `OPS`, one of pyfuzzylite's
/// spellings of a row, or a bracket or comma.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Token<'a> {
    Op(&'static OpRow),
    Open,
    Close,
    Comma,
    Operand(&'a str),
}

/// pyfuzzylite's other spellings: `**` (power), `.-` (negation), `.+`
/// (unary plus, dropped), and the function `pow`.
const UNARY_PLUS: &str = ".+";

/// fuzzylite's (precedence, right-associative) of an operator token; its
/// functions have precedence 100 in pyfuzzylite, which only matters to `pi`.
fn precedence(row: &OpRow) -> (u8, bool) {
    match row.form {
        Form::Prefix => (row.fuzzylite_precedence, true),
        Form::Infix { right, .. } => (row.fuzzylite_precedence, right),
        Form::Call => (100, false),
    }
}

/// The operator strings the tokenizer spaces apart, longest first at each
/// place (pyfuzzylite's regular expression of them sorted in reverse).
const SPACED: &[&str] = &[
    "~", "^", "/", ".-", ".+", "-", ",", "+", "**", "*", ")", "(", "%", "!",
];

fn lookup(word: &str) -> Option<Token<'_>> {
    Some(match word {
        "(" => Token::Open,
        ")" => Token::Close,
        "," => Token::Comma,
        "**" => Token::Op(Op::Power.row()),
        ".-" => Token::Op(Op::Negate.row()),
        "pow" => Token::Op(Op::Power.row()),
        _ => {
            let row = OPS
                .iter()
                .find(|r| r.fuzzylite == word && r.form != Form::Call);
            let row = row.or_else(|| OPS.iter().find(|r| r.fuzzylite == word))?;
            Token::Op(row)
        }
    })
}

/// Whether a `pow` token is the function (its `^` twin is the operator).
fn is_function(token: &str, row: &OpRow) -> bool {
    row.form == Form::Call || token == "pow"
}

/// pyfuzzylite's `format_infix`: every operator with spaces around it.
fn spaced(formula: &str) -> String {
    let mut out = String::with_capacity(formula.len() * 2);
    let mut rest = formula;
    while let Some(c) = rest.chars().next() {
        if let Some(op) = SPACED.iter().find(|op| rest.starts_with(**op)) {
            out.push(' ');
            out.push_str(op);
            out.push(' ');
            rest = &rest[op.len()..];
        } else {
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The formula fuzzylite would build from `text`, or why it fails.
pub fn parse(text: &str) -> Result<Formula, String> {
    let spaced = spaced(text);
    let mut queue: Vec<(&str, Token)> = Vec::new();
    let mut stack: Vec<(&str, Token)> = Vec::new();
    let mismatched = || "mismatching brackets".to_string();
    for word in spaced.split_whitespace() {
        if word == UNARY_PLUS {
            // numpy's positive: the operand unchanged.
            continue;
        }
        let token = lookup(word).unwrap_or(Token::Operand(word));
        match token {
            Token::Operand(_) => queue.push((word, token)),
            Token::Op(row) if is_function(word, row) => stack.push((word, token)),
            Token::Comma => {
                while let Some(&top) = stack.last().filter(|t| t.1 != Token::Open) {
                    queue.push(top);
                    stack.pop();
                }
                if stack.last().is_none() {
                    return Err(mismatched());
                }
            }
            Token::Op(row) => {
                let (prec, right) = precedence(row);
                while let Some(&(top_word, Token::Op(top))) = stack.last() {
                    let top_prec = if is_function(top_word, top) {
                        100
                    } else {
                        precedence(top).0
                    };
                    if (!right && prec <= top_prec) || (right && prec < top_prec) {
                        queue.push(stack.pop().expect("a top"));
                    } else {
                        break;
                    }
                }
                stack.push((word, token));
            }
            Token::Open => stack.push((word, token)),
            Token::Close => {
                while let Some(&top) = stack.last().filter(|t| t.1 != Token::Open) {
                    queue.push(top);
                    stack.pop();
                }
                if stack.pop().is_none() {
                    return Err(mismatched());
                }
                if let Some(&(top_word, Token::Op(top))) = stack.last()
                    && is_function(top_word, top)
                {
                    queue.push(stack.pop().expect("a top"));
                }
            }
        }
    }
    while let Some(top) = stack.pop() {
        if matches!(top.1, Token::Open | Token::Close) {
            return Err(mismatched());
        }
        queue.push(top);
    }
    build(&queue, text)
}

/// pyfuzzylite's `parse` of the postfix queue: operands and applications.
fn build(queue: &[(&str, Token)], text: &str) -> Result<Formula, String> {
    // Each operand's tree with its depth, kept within the rule language's
    // limit so that nothing walking the tree recurses far.
    let mut stack: Vec<(Formula, usize)> = Vec::new();
    let limit = crate::diagnostic::MAX_FORMULA_DEPTH;
    for &(word, token) in queue {
        match token {
            Token::Op(row) => {
                let arity = if word == "pow" { 2 } else { row.arity };
                if arity > stack.len() {
                    return Err(format!(
                        "`{word}` takes {arity} operand{}, found {}",
                        if arity == 1 { "" } else { "s" },
                        stack.len()
                    ));
                }
                let (args, depths): (Vec<Formula>, Vec<usize>) =
                    stack.split_off(stack.len() - arity).into_iter().unzip();
                let depth = depths.into_iter().max().unwrap_or(0) + 1;
                if depth > limit {
                    return Err(format!("it nests more than {limit} deep"));
                }
                stack.push(match (row.op, args.as_slice()) {
                    (Op::Negate, [Formula::Number { value }]) => (Formula::number(-value), 1),
                    _ => (Formula::apply(row.op, args), depth),
                });
            }
            Token::Operand("x") => stack.push((Formula::X, 1)),
            Token::Operand("pi") => stack.push((Formula::number(std::f64::consts::PI), 1)),
            Token::Operand(word) => stack.push((operand(word)?, 1)),
            _ => return Err("mismatching brackets".into()),
        }
    }
    match stack.len() {
        1 => Ok(stack.pop().expect("one").0),
        0 => Err("an empty formula".into()),
        _ => Err(format!("`{}` is not one expression", text.trim())),
    }
}

/// A number as Python's `float` reads it (finite only), else a variable's name.
fn operand(word: &str) -> Result<Formula, String> {
    let number = word.parse::<f64>().ok().filter(|_| {
        word.chars()
            .all(|c| c.is_ascii_digit() || ".eE+".contains(c))
    });
    match number {
        Some(value) if value.is_finite() => Ok(Formula::number(value)),
        Some(_) => Err(format!("`{word}` is not a finite number")),
        None if word.starts_with(|c: char| c.is_ascii_digit() || c == '.') => Err(format!(
            "`{word}` is neither a number nor a name (write numbers without exponents)"
        )),
        None => Ok(Formula::Variable {
            name: word.to_string(),
            slot: UNRESOLVED,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str, x: f64) -> f64 {
        parse(text).expect("a formula").evaluate(x, &[])
    }

    #[test]
    fn precedence_and_grouping_are_fuzzylites() {
        assert_eq!(eval("1 + 2 * 3", 0.0), 7.0);
        assert_eq!(eval("2 ^ 3 ^ 2", 0.0), 512.0);
        assert_eq!(eval("2**3", 0.0), 8.0);
        assert_eq!(eval("10 - 4 - 3", 0.0), 3.0);
        assert_eq!(eval("~2 ^ 2", 0.0), 4.0);
        assert_eq!(eval("~x ^ 2", 3.0), 9.0);
        assert_eq!(eval(".-x * 2", 3.0), -6.0);
        assert_eq!(eval("max(x, 1) * pow(2, 3)", 0.0), 8.0);
        assert_eq!(eval("1 and 0 or 1", 0.0), 1.0);
        assert_eq!(eval("!x", 0.0), 1.0);
        assert_eq!(eval("pi", 0.0), std::f64::consts::PI);
        assert_eq!(eval("fabs(x-3)", 1.0), 2.0);
        assert_eq!(
            eval("lt(x, 0.333) * (x - 0) / (0.333 - 0)", 0.1),
            0.1 / 0.333
        );
    }

    #[test]
    fn variables_are_unresolved_names() {
        let f = parse("sin(inputX)/inputX").expect("a formula");
        let mut names = Vec::new();
        f.visit(&mut |n| {
            if let Formula::Variable { name, .. } = n {
                names.push(name.clone());
            }
        });
        assert_eq!(names, ["inputX", "inputX"]);
    }

    #[test]
    fn what_fuzzylite_cannot_read_is_an_error() {
        assert!(parse("sin(x").is_err());
        assert!(parse("x)").is_err());
        assert!(parse("(-3)").is_err());
        assert!(parse("1e-3 * x").is_err());
        assert!(parse("x x").is_err());
        assert!(parse("").is_err());
        assert!(parse("max(x)").is_err());
        let deep = vec!["x"; 300].join("+");
        assert_eq!(parse(&deep), Err("it nests more than 256 deep".into()));
        assert!(parse(&vec!["x"; 200].join("+")).is_ok());
    }

    #[test]
    fn the_writer_reads_back_to_the_same_tree() {
        for text in [
            "sin(inputX)/inputX",
            "~2 ^ 2",
            "2 ^ 3 ^ 2",
            "(2 ^ 3) ^ 2",
            "10 - (4 - 3)",
            "~(x * 2)",
            "!(x and 1) or gt(x, 0.000001)",
            "lt(x, 0.333) * (x - 0) / (0.333 - 0) + gt(x, 0.333) * (0.666 - x) / (0.666 - 0.333) + eq(x, 0.333)",
            "x % ~3",
        ] {
            let read = parse(text).expect(text);
            let written = read.to_fuzzylite();
            assert_eq!(parse(&written), Ok(read.clone()), "{text} -> {written}");
        }
    }
}
