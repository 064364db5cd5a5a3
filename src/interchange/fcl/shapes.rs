//! An FCL term definition (`TERM name := DEFINITION;`) into a bbfm shape.
//!
//! Three forms are read:
//! - IEC 61131-7 point lists `(x1, y1) (x2, y2) ...`: linear between the
//!   points, the first and last y held outside them: bbfm's `discrete`
//!   (fuzzylite's `Discrete`, also read as `Discrete x1 y1 x2 y2 ...`).
//! - jFuzzyLogic's shape keywords (any case), in its parameter order
//!   (`FunctionBlock.fclTreeFuzzifyTerm*` and the `MembershipFunction*`
//!   classes of pcingola/jFuzzyLogic): `trian a b c`, `trape a b c d`,
//!   `gauss mean stdev`, `gauss2 mean1 stdev1 mean2 stdev2`,
//!   `gbell a b mean` (width, slope, centre), `sigm gain center`,
//!   `dsigm gain1 center1 gain2 center2`, `cosine net_max offset`.
//!   (jFuzzyLogic's own `toStringFcl` writes `GBELL mean a b`, which its
//!   parser would read as `a b mean`; bbfm follows the parser.)
//! - fuzzylite's class names (exact case, as its `FclExporter` writes them:
//!   `Triangle 0 1 2`), with fuzzylite's parameter orders
//!   (`interchange::fuzzylite_terms`);
//!   `Cosine` is fuzzylite's (centre, width), not jFuzzyLogic's `COSINE`.
//!   fuzzylite's Takagi-Sugeno `Linear c1 ... cn [k]` (one coefficient per
//!   input, then the constant, 0 when left out) is read as in FLL.
//!
//! - fuzzylite's `Function FORMULA` (`interchange::fuzzylite_formula`).
//!
//! A lone number is fuzzylite's `Constant` (jFuzzyLogic reads it as a
//! singleton at that value, meant for its `COGS` defuzzifier).

// A term fails at most once, so a large error costs nothing worth boxing.
#![allow(clippy::result_large_err)]

use super::lex::{Kind, Token};
use crate::diagnostic::{Diagnostic, Problem};
use crate::interchange::fuzzylite_terms::{self, TermError};
use crate::ir::Term;
use crate::membership::{Shape, jfuzzylogic_row};
use crate::source::Span;

/// A term's shape and the span of each parameter as written.
pub struct ParsedShape {
    pub shape: Shape,
    pub param_spans: Vec<Span>,
}

/// The shape of `definition` (the tokens after `:=`); `whole` is their span.
/// `inputs` is the number of input variables, which a `Linear` term's
/// coefficients must match.
pub fn parse(definition: &[Token], whole: Span, inputs: usize) -> Result<ParsedShape, Diagnostic> {
    let Some(first) = definition.first() else {
        return Err(syntax(
            "a term definition",
            "the end of the statement",
            whole,
        ));
    };
    if first.is_symbol("(") {
        return point_list(definition, whole);
    }
    if first.kind == Kind::Number {
        let [only] = definition else {
            return Err(syntax(
                "`;` after the number",
                &definition[1].found(),
                definition[1].span,
            ));
        };
        return Ok(ParsedShape {
            shape: Shape::Constant {
                value: finite(only)?,
            },
            param_spans: vec![only.span],
        });
    }
    if first.kind != Kind::Word {
        return Err(syntax("a term definition", &first.found(), first.span));
    }
    // fuzzylite's formula, read from its tokens as fuzzylite joins them.
    if first.text == "Function" {
        let text: Vec<&str> = definition[1..].iter().map(|t| t.text).collect();
        let span = match definition.get(1) {
            Some(second) => Span::new(second.span.start, whole.end),
            None => first.span,
        };
        return Ok(ParsedShape {
            shape: crate::interchange::build::function_term(&text.join(" "), span)?,
            param_spans: Vec::new(),
        });
    }
    // Name an unsupported form before its parameters, which may be a formula.
    let keyword = first.text.to_ascii_lowercase();
    if keyword == "singletons" || keyword == "function" {
        return Err(unsupported(
            format!("the term form `{}`", first.text),
            first.span,
        ));
    }
    let jfuzzylogic_keyword = is_jfuzzylogic(&keyword) && first.text != "Cosine";
    let linear = first.text == "Linear";
    if !jfuzzylogic_keyword
        && !linear
        && fuzzylite_terms::shape(first.text, &[]) == Err(TermError::Unsupported)
    {
        return Err(unsupported(
            format!("the term shape `{}`", first.text),
            first.span,
        ));
    }
    // fuzzylite skips brackets and commas among a shape's parameters.
    let mut parameters = Vec::new();
    let mut spans = Vec::new();
    for token in &definition[1..] {
        if token.is_symbol("(") || token.is_symbol(")") || token.is_symbol(",") {
            continue;
        }
        let value = number(token)?;
        // fuzzylite writes Binary's direction as `inf` or `-inf`.
        let infinity = first.text == "Binary"
            && crate::membership::infinity_allowed("binary", parameters.len());
        parameters.push(crate::interchange::build::finite(
            value, token.span, infinity,
        )?);
        spans.push(token.span);
    }
    let shape = if jfuzzylogic_keyword {
        jfuzzylogic(first, &parameters, whole)?
    } else {
        fuzzylite(first, &parameters, whole, inputs)?
    };
    Ok(ParsedShape {
        shape,
        param_spans: spans,
    })
}

fn syntax(expected: &str, found: &str, span: Span) -> Diagnostic {
    Problem::FclSyntax {
        expected: expected.into(),
        found: found.into(),
    }
    .at(span)
}

fn unsupported(construct: String, span: Span) -> Diagnostic {
    Problem::FclUnsupported { construct }.at(span)
}

fn number(token: &Token) -> Result<f64, Diagnostic> {
    if token.kind == Kind::Word {
        // jFuzzyLogic lets a parameter name another variable.
        return Err(unsupported(
            format!("a variable (`{}`) as a shape parameter", token.text),
            token.span,
        ));
    }
    token
        .text
        .parse::<f64>()
        .ok()
        .filter(|_| token.kind == Kind::Number)
        .ok_or_else(|| syntax("a number", &token.found(), token.span))
}

/// A number that is finite (E0201 at it otherwise).
fn finite(token: &Token) -> Result<f64, Diagnostic> {
    crate::interchange::build::finite(number(token)?, token.span, false)
}

fn arity(name: &Token, expected: usize, found: usize, whole: Span) -> Diagnostic {
    syntax(
        &format!("{expected} parameters for `{}`", name.text),
        &format!("{found}"),
        whole,
    )
}

/// Whether `keyword` (any case) is one of jFuzzyLogic's shapes: those of
/// `membership::SHAPES`' jFuzzyLogic column, and the two it defines
/// differently from any shape, converted here.
fn is_jfuzzylogic(keyword: &str) -> bool {
    jfuzzylogic_row(keyword).is_some() || keyword == "cosine" || keyword == "dsigm"
}

/// A jFuzzyLogic shape; `name` is one `is_jfuzzylogic` accepts.
fn jfuzzylogic(name: &Token, p: &[f64], whole: Span) -> Result<Shape, Diagnostic> {
    let keyword = name.text.to_ascii_lowercase();
    let row = jfuzzylogic_row(&keyword)
        .and_then(|row| Some((row.bbfm, row.parameters.len(), row.jfuzzylogic?)));
    let expected = match (&row, keyword.as_str()) {
        (Some((_, count, _)), _) => *count,
        (None, "dsigm") => 4,
        _ => 2,
    };
    if p.len() != expected {
        return Err(arity(name, expected, p.len(), whole));
    }
    match (row, keyword.as_str()) {
        (Some((shape, _, order)), _) => Shape::from_call(shape, &order.to_bbfm(p))
            .map_err(|_| unsupported(format!("the term shape `{}`", name.text), name.span)),
        // jFuzzyLogic's (1 + cos(pi (x - offset) / net_max)) / 2 within net_max of offset.
        (None, "cosine") => Ok(Shape::Cosine {
            center: p[1],
            width: 2.0 * p[0],
        }),
        _ => dsigm(p, whole),
    }
}

/// jFuzzyLogic's `dsigm` is max(s1 - s2, 0), fuzzylite's difference |s1 - s2|:
/// the same function only where s1 >= s2 everywhere (equal gains, the
/// second sigmoid behind the first).
fn dsigm(p: &[f64], whole: Span) -> Result<Shape, Diagnostic> {
    let (gain1, center1, gain2, center2) = (p[0], p[1], p[2], p[3]);
    if gain1 != gain2 || gain1 * (center2 - center1) < 0.0 {
        return Err(unsupported(
            "a `dsigm` whose second sigmoid can exceed its first (jFuzzyLogic clips the difference at 0)".into(),
            whole,
        ));
    }
    Ok(Shape::SigmoidDifference {
        left: center1,
        rising: gain1,
        falling: gain2,
        right: center2,
    })
}

fn fuzzylite(name: &Token, p: &[f64], whole: Span, inputs: usize) -> Result<Shape, Diagnostic> {
    let shape = match name.text {
        "Linear" => fuzzylite_terms::linear(p, inputs),
        _ => fuzzylite_terms::shape(name.text, p),
    };
    shape.map_err(|error| match error {
        TermError::Unsupported => unsupported(format!("the term shape `{}`", name.text), name.span),
        TermError::Arity(expected) => arity(name, expected, p.len(), whole),
        TermError::Height => unsupported("a term height other than 1".into(), whole),
    })
}

/// `(x1, y1) (x2, y2) ...`; `check` judges the order of x and the range of y.
fn point_list(definition: &[Token], whole: Span) -> Result<ParsedShape, Diagnostic> {
    let mut points = Vec::new();
    let mut spans = Vec::new();
    let mut rest = definition;
    while !rest.is_empty() {
        let expect = |at: usize, symbol: &str, rest: &[Token]| match rest.get(at) {
            Some(t) if t.is_symbol(symbol) => Ok(()),
            Some(t) => Err(syntax(&format!("`{symbol}`"), &t.found(), t.span)),
            None => Err(syntax(
                &format!("`{symbol}`"),
                "the end of the statement",
                Span::new(whole.end, whole.end),
            )),
        };
        expect(0, "(", rest)?;
        let x = rest
            .get(1)
            .ok_or_else(|| syntax("a number", "the end of the statement", whole))?;
        let x_value = finite(x)?;
        expect(2, ",", rest)?;
        let y = rest
            .get(3)
            .ok_or_else(|| syntax("a number", "the end of the statement", whole))?;
        let y_value = finite(y)?;
        expect(4, ")", rest)?;
        points.push((x_value, y_value));
        spans.push(x.span);
        spans.push(y.span);
        rest = &rest[5..];
    }
    Ok(ParsedShape {
        // IEC's point list is fuzzylite's Discrete: numpy.interp semantics.
        shape: Shape::Discrete { points },
        param_spans: spans,
    })
}

/// jFuzzyLogic's universe of an output without `RANGE`: the smallest and
/// largest of its terms' own estimates (`Variable.estimateUniverse`, each
/// `MembershipFunction*.estimateUniverse`): a shape's support where it has
/// one, a Gaussian's centre +- 4 sigma, a sigmoid's inflection +- 9 / |slope|,
/// a bell's centre +- 999^(1 / 2 slope) width (where it is 0.001), a
/// singleton's (and a number term's) point. `None` without terms, or with a
/// term no estimate bounds (a linear one, fuzzylite's binary, concave and spike).
pub fn estimated_universe(terms: &[Term]) -> Option<(f64, f64)> {
    let sigmoid = |inflection: f64, slope: f64| {
        let reach = 9.0 / slope.abs();
        (inflection - reach, inflection + reach)
    };
    let ordered = |a: f64, b: f64| (a.min(b), a.max(b));
    let mut universe: Option<(f64, f64)> = None;
    for term in terms {
        let (low, high) = match term.shape {
            Shape::Triangle { a, c, .. } => (a, c),
            Shape::Trapezoid { a, d, .. } | Shape::PiShape { a, d, .. } => (a, d),
            Shape::Gaussian { center, sigma } => (center - 4.0 * sigma, center + 4.0 * sigma),
            Shape::GaussianProduct {
                center_a,
                sigma_a,
                center_b,
                sigma_b,
            } => (center_a - 4.0 * sigma_a, center_b + 4.0 * sigma_b),
            Shape::Bell {
                center,
                width,
                slope,
            } => {
                let delta = 999f64.powf(1.0 / (2.0 * slope)) * width;
                (center - delta, center + delta)
            }
            Shape::Sigmoid { slope, inflection } => sigmoid(inflection, slope),
            Shape::SigmoidDifference {
                left,
                rising,
                falling,
                right,
            }
            | Shape::SigmoidProduct {
                left,
                rising,
                falling,
                right,
            } => {
                let (a, b) = (sigmoid(left, rising), sigmoid(right, falling));
                (a.0.min(b.0), a.1.max(b.1))
            }
            Shape::Cosine { center, width } => (center - width / 2.0, center + width / 2.0),
            // A number term (`TERM a := 5;`) is a singleton to jFuzzyLogic.
            Shape::Singleton { at: value } | Shape::Constant { value } => (value, value),
            Shape::Discrete { ref points } => (points.first()?.0, points.last()?.0),
            Shape::ZShape { start, end }
            | Shape::SShape { start, end }
            | Shape::Rectangle { start, end }
            | Shape::Ramp { start, end }
            | Shape::SemiEllipse { start, end }
            | Shape::Arc { start, end } => ordered(start, end),
            // fuzzylite's shapes jFuzzyLogic lacks and no support bounds.
            Shape::Concave { .. }
            | Shape::Spike { .. }
            | Shape::Binary { .. }
            | Shape::Linear { .. }
            | Shape::Function { .. } => return None,
        };
        let (low, high) = universe.map_or((low, high), |(l, h)| (l.min(low), h.max(high)));
        universe = Some((low, high));
    }
    universe.filter(|(low, high)| low.is_finite() && high.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interchange::fcl::lex::tokenize;

    fn shape(text: &str) -> Result<Shape, String> {
        let (tokens, _) = tokenize(text);
        let tokens: Vec<Token> = tokens.into_iter().map(|t| t.0).collect();
        parse(&tokens, Span::new(0, text.len()), 2)
            .map(|p| p.shape)
            .map_err(|d| d.message)
    }

    #[test]
    fn jfuzzylogic_orders_become_bbfm_shapes() {
        assert_eq!(
            shape("gbell 2 4 5"),
            Ok(Shape::Bell {
                center: 5.0,
                width: 2.0,
                slope: 4.0
            })
        );
        assert_eq!(
            shape("SIGM 3 7"),
            Ok(Shape::Sigmoid {
                slope: 3.0,
                inflection: 7.0
            })
        );
        assert_eq!(
            shape("cosine 2 5"),
            Ok(Shape::Cosine {
                center: 5.0,
                width: 4.0
            })
        );
        assert_eq!(
            shape("Cosine 5 4"),
            Ok(Shape::Cosine {
                center: 5.0,
                width: 4.0
            })
        );
        assert!(shape("dsigm 5 2 5 7").is_ok());
        assert!(shape("dsigm 5 7 5 2").unwrap_err().contains("clips"));
        assert_eq!(shape("0.5"), Ok(Shape::Constant { value: 0.5 }));
        // Two inputs (see `shape`): the constant may be left out.
        for (text, constant) in [("Linear 1 -2 3", 3.0), ("Linear 1 -2", 0.0)] {
            assert_eq!(
                shape(text),
                Ok(Shape::Linear {
                    coefficients: vec![1.0, -2.0],
                    constant
                })
            );
        }
        assert_eq!(
            shape("Triangle(0, 1, 2)"),
            Ok(Shape::Triangle {
                a: 0.0,
                b: 1.0,
                c: 2.0
            })
        );
    }

    #[test]
    fn broken_definitions_say_what_is_wrong() {
        assert_eq!(
            shape("trian 1 2").unwrap_err(),
            "expected 3 parameters for `trian`, found 2"
        );
        assert_eq!(
            shape("Linear 1").unwrap_err(),
            "expected 3 parameters for `Linear`, found 1"
        );
        assert!(shape("(0, 1) (1").unwrap_err().contains("expected `,`"));
        assert_eq!(
            shape("(0, 0) (1, 1.0) (2.5, 0)"),
            Ok(Shape::Discrete {
                points: vec![(0.0, 0.0), (1.0, 1.0), (2.5, 0.0)]
            })
        );
        assert_eq!(
            shape("Discrete 0 1 1 0"),
            Ok(Shape::Discrete {
                points: vec![(0.0, 1.0), (1.0, 0.0)]
            })
        );
        assert!(shape("trian a 1 2").unwrap_err().contains("a variable"));
    }
}
