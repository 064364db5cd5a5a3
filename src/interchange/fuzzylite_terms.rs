//! fuzzylite's term classes and parameter orders <-> bbfm shapes: what an
//! FLL `term:` line and an FCL `TERM` in fuzzylite's dialect say, read by
//! `fll` and `fcl` and written by both their writers.

use crate::membership::{Shape, fuzzylite_row, shape_row};

/// Why an FLL term could not become a shape.
#[derive(Debug, PartialEq)]
pub enum TermError {
    /// A shape bbfm does not have (a function term, an arc, ...).
    Unsupported,
    /// The number of parameters fuzzylite's shape takes, without its height.
    Arity(usize),
    /// A height other than 1 (fuzzylite's optional last parameter).
    Height,
}

/// The shape of `term: NAME SHAPE PARAMS...` in fuzzylite's parameter order
/// (the class and order from `membership::SHAPES`). `Linear` is read by
/// `linear`, which needs the engine's input count.
pub fn shape(name: &str, p: &[f64]) -> Result<Shape, TermError> {
    if name == "Discrete" {
        return discrete(p);
    }
    let row = fuzzylite_row(name)
        .filter(|row| row.bbfm != "linear")
        .ok_or(TermError::Unsupported)?;
    let foreign = row.fuzzylite.ok_or(TermError::Unsupported)?;
    let arity = row.parameters.len();
    let height_given = name != "Constant" && p.len() == arity + 1;
    if p.len() != arity && !height_given {
        return Err(TermError::Arity(arity));
    }
    if height_given && p[arity] != 1.0 {
        return Err(TermError::Height);
    }
    Shape::from_call(row.bbfm, &foreign.to_bbfm(&p[..arity])).map_err(|_| TermError::Unsupported)
}

/// `Linear c1 ... cn [k]` of an engine with `inputs` input variables: one
/// coefficient per input, then the constant, 0 when left out (pyfuzzylite's
/// `Linear.membership`). The arity error names the full form.
pub fn linear(p: &[f64], inputs: usize) -> Result<Shape, TermError> {
    if p.len() == inputs {
        return Ok(Shape::Linear {
            coefficients: p.to_vec(),
            constant: 0.0,
        });
    }
    match p.split_last() {
        Some((&constant, coefficients)) if coefficients.len() == inputs => Ok(Shape::Linear {
            coefficients: coefficients.to_vec(),
            constant,
        }),
        _ => Err(TermError::Arity(inputs + 1)),
    }
}

/// fuzzylite's class name and parameter order of a shape (`shape`'s
/// inverse); `None` for a shape fuzzylite has not (the singleton).
pub fn written(shape: &Shape) -> Option<(&'static str, Vec<f64>)> {
    let foreign = shape_row(shape.name())?.fuzzylite?;
    Some((foreign.name, foreign.from_bbfm(&shape.parameters())))
}

/// A function term's formula as fuzzylite writes and reads it back
/// (`Formula::to_fuzzylite`); `Err` for a number fuzzylite's parser cannot
/// read back (not finite).
pub fn formula(formula: &crate::membership::Formula) -> Result<String, String> {
    let mut finite = true;
    formula.visit(&mut |node| {
        if let crate::membership::Formula::Number { value } = node {
            finite &= value.is_finite();
        }
    });
    if finite {
        Ok(formula.to_fuzzylite())
    } else {
        Err("a number that is not finite".into())
    }
}

/// `Discrete x1 y1 x2 y2 ... [height]`: pairs, with an odd last number the height.
fn discrete(p: &[f64]) -> Result<Shape, TermError> {
    let pairs = &p[..p.len() - p.len() % 2];
    if pairs.is_empty() {
        return Err(TermError::Arity(2));
    }
    if !p.len().is_multiple_of(2) && p[p.len() - 1] != 1.0 {
        return Err(TermError::Height);
    }
    let points = pairs.chunks_exact(2).map(|xy| (xy[0], xy[1])).collect();
    Ok(Shape::Discrete { points })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_follow_fuzzylite_order() {
        assert_eq!(
            shape("Sigmoid", &[0.5, 10.0]),
            Ok(Shape::Sigmoid {
                slope: 10.0,
                inflection: 0.5
            })
        );
        assert_eq!(shape("Triangle", &[0.0, 1.0]), Err(TermError::Arity(3)));
        assert_eq!(
            shape("Triangle", &[0.0, 1.0, 2.0, 0.5]),
            Err(TermError::Height)
        );
        assert!(shape("Triangle", &[0.0, 1.0, 2.0, 1.0]).is_ok());
        assert_eq!(shape("Function", &[1.0]), Err(TermError::Unsupported));
        assert_eq!(
            shape("Arc", &[0.0, 1.0]),
            Ok(Shape::Arc {
                start: 0.0,
                end: 1.0
            })
        );
    }

    #[test]
    fn a_linear_term_has_one_coefficient_per_input_and_an_optional_constant() {
        let linear = |coefficients: &[f64], constant| Shape::Linear {
            coefficients: coefficients.to_vec(),
            constant,
        };
        assert_eq!(
            linear(&[1.0, 2.0], 0.0),
            super::linear(&[1.0, 2.0], 2).unwrap()
        );
        assert_eq!(
            linear(&[1.0, 2.0], 3.0),
            super::linear(&[1.0, 2.0, 3.0], 2).unwrap()
        );
        assert_eq!(super::linear(&[1.0], 2), Err(TermError::Arity(3)));
        assert_eq!(super::linear(&[], 0), Ok(linear(&[], 0.0)));
    }

    #[test]
    fn written_is_the_inverse_of_shape() {
        let classes = [
            ("Constant", 1),
            ("Rectangle", 2),
            ("Gaussian", 2),
            ("Sigmoid", 2),
            ("SShape", 2),
            ("ZShape", 2),
            ("Ramp", 2),
            ("Cosine", 2),
            ("Concave", 2),
            ("Spike", 2),
            ("Binary", 2),
            ("SemiEllipse", 2),
            ("Arc", 2),
            ("Triangle", 3),
            ("Bell", 3),
            ("Trapezoid", 4),
            ("GaussianProduct", 4),
            ("SigmoidDifference", 4),
            ("SigmoidProduct", 4),
            ("PiShape", 4),
            ("Discrete", 4),
        ];
        for (class, arity) in classes {
            let p: Vec<f64> = (1..=arity).map(f64::from).collect();
            let read = shape(class, &p).expect("a shape");
            assert_eq!(written(&read), Some((class, p)), "{class}");
        }
        let read = linear(&[1.0, 2.0, 3.0], 2).expect("a linear term");
        assert_eq!(written(&read), Some(("Linear", vec![1.0, 2.0, 3.0])));
        assert_eq!(written(&Shape::Singleton { at: 0.0 }), None);
    }
}
