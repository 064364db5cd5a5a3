//! MATLAB's membership functions (name and parameter order as its
//! documentation gives them) -> bbfm shapes with the same values, and the
//! extensions fuzzylite's FIS exporter writes for its other terms
//! (`rampmf`, `cosinemf`, `concavemf`, `spikemf`, `binarymf`, `rectmf`,
//! `discretemf`: `membership::SHAPES`' `fuzzylite_fis`, in fuzzylite's order).
//!
//! The orders differ from fuzzylite's: `gaussmf` is `[sigma c]`, `gbellmf`
//! `[a b c]` (width, slope, centre), `sigmf` `[a c]` (slope, inflection),
//! `gauss2mf` `[sigma1 c1 sigma2 c2]`, `dsigmf`/`psigmf` `[a1 c1 a2 c2]`.
//! A Takagi-Sugeno output's `linear` is `[a1 ... an c]`: one coefficient
//! per input in input order, then the constant (`a1 x1 + ... + an xn + c`);
//! whether n is the number of inputs is for `finish` to say.

use crate::membership::{Shape, fis_row};

/// Why a MATLAB membership function could not become a shape.
#[derive(Debug, PartialEq)]
pub enum MfError {
    /// Neither one of MATLAB's built-in functions nor one of the extensions
    /// fuzzylite's FIS exporter writes (`rampmf`): a custom function.
    Unknown,
    /// `linear` without even its constant.
    EmptyLinear,
    /// The number of parameters the function takes.
    Arity(usize),
    /// `discretemf` without an even, non-zero number of values.
    Pairs,
    /// A parameter combination MATLAB evaluates in a way no shape matches.
    Unsupported(&'static str),
}

/// The shape of `'name':'KIND',[p...]`: MATLAB's name and parameter order
/// from `membership::SHAPES`, and the cases where MATLAB's function is not
/// the shape's (ramps for `linsmf`/`linzmf`, steps where `a >= b`).
pub fn shape(kind: &str, p: &[f64]) -> Result<Shape, MfError> {
    match kind {
        "linear" => {
            let Some((&constant, coefficients)) = p.split_last() else {
                return Err(MfError::EmptyLinear);
            };
            return Ok(Shape::Linear {
                coefficients: coefficients.to_vec(),
                constant,
            });
        }
        "linsmf" | "linzmf" if p.len() != 2 => return Err(MfError::Arity(2)),
        "linsmf" | "linzmf" => return linear_shoulder(kind == "linsmf", p[0], p[1]),
        _ => {}
    }
    let (row, foreign) = fis_row(kind).ok_or(MfError::Unknown)?;
    // fuzzylite's `discretemf` is its points `x1 y1 x2 y2 ...`, any number.
    let any_length = foreign.order.is_empty();
    if !any_length && p.len() != row.parameters.len() {
        return Err(MfError::Arity(row.parameters.len()));
    }
    if any_length && (p.is_empty() || !p.len().is_multiple_of(2)) {
        return Err(MfError::Pairs);
    }
    match kind {
        // MATLAB switches smf and zmf to a step when a >= b, at (a + b) / 2;
        // bbfm's splines step at a: no shape has MATLAB's values there.
        "smf" | "zmf" if p[0] >= p[1] => return Err(MfError::Unsupported("a >= b")),
        // pimf is smf(a, b) times zmf(c, d), with the same step cases.
        "pimf" if p[0] >= p[1] || p[2] >= p[3] => {
            return Err(MfError::Unsupported("a >= b or c >= d"));
        }
        _ => {}
    }
    Shape::from_call(row.bbfm, &foreign.to_bbfm(p)).map_err(|_| MfError::Unknown)
}

/// How many parameters MATLAB's function `kind` takes; `None` for the
/// functions of any length (`linear`, whose length the inputs give, and
/// fuzzylite's `discretemf`) and for names that are no function.
pub fn arity(kind: &str) -> Option<usize> {
    match kind {
        "linear" => None,
        "linsmf" | "linzmf" => Some(2),
        _ => {
            let (row, foreign) = fis_row(kind)?;
            (!foreign.order.is_empty()).then_some(row.parameters.len())
        }
    }
}

/// For each of the `count` parameters of the shape (in `Shape::parameters`
/// order), its position in MATLAB's parameter list, so each keeps the place
/// it was written.
pub fn written_position(kind: &str, count: usize) -> Vec<usize> {
    match kind {
        // A falling ramp is written from its 0 end: `linzmf [a b]` is `ramp(b, a)`.
        "linzmf" => vec![1, 0],
        _ => match fis_row(kind).map(|(_, foreign)| foreign) {
            Some(foreign) if foreign.order.len() == count || foreign.order.is_empty() => {
                foreign.written_positions(count)
            }
            _ => (0..count).collect(),
        },
    }
}

/// MATLAB's `linsmf` (0 up to a, 1 from b) and `linzmf` (1 up to a, 0
/// from b) as ramps. With a == b each is crisp, stepping at a (`linsmf` is 1
/// at a, `linzmf` 0): a ramp over the one float below a gives exactly that.
fn linear_shoulder(rising: bool, a: f64, b: f64) -> Result<Shape, MfError> {
    if a > b {
        return Err(MfError::Unsupported("a > b"));
    }
    let foot = if a == b { a.next_down() } else { a };
    Ok(if rising {
        Shape::Ramp {
            start: foot,
            end: b,
        }
    } else {
        // A falling ramp is 1 up to `end` and 0 from `start`.
        Shape::Ramp {
            start: b,
            end: foot,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(kind: &str, p: &[f64], x: f64) -> f64 {
        shape(kind, p).expect("a shape").membership(x)
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    /// Every value here is worked out by hand from the formulas on MATLAB's
    /// documentation pages of each function.
    #[test]
    fn shapes_give_matlab_values() {
        // trimf [a b c]
        assert_eq!(value("trimf", &[0.0, 5.0, 10.0], 2.5), 0.5);
        // trapmf [a b c d]
        assert_eq!(value("trapmf", &[0.0, 0.0, 1.0, 3.0], 2.0), 0.5);
        assert_eq!(value("trapmf", &[0.0, 0.0, 1.0, 3.0], 0.0), 1.0);
        // gaussmf [sigma c]: one sigma from the centre is exp(-1/2).
        assert!(close(value("gaussmf", &[1.5, 5.0], 6.5), (-0.5f64).exp()));
        // gauss2mf [sigma1 c1 sigma2 c2]: 1 between the centres.
        assert_eq!(value("gauss2mf", &[1.0, 3.0, 2.0, 6.0], 4.0), 1.0);
        assert!(close(
            value("gauss2mf", &[1.0, 3.0, 2.0, 6.0], 8.0),
            (-0.5f64).exp()
        ));
        assert!(close(
            value("gauss2mf", &[1.0, 3.0, 2.0, 6.0], 1.0),
            (-2.0f64).exp()
        ));
        // gbellmf [a b c] = 1 / (1 + |(x - c) / a|^(2b)): at x = c + a it is 1/2,
        // at x = c + 2a with b = 2 it is 1 / (1 + 16).
        assert_eq!(value("gbellmf", &[2.0, 4.0, 6.0], 8.0), 0.5);
        assert!(close(value("gbellmf", &[2.0, 2.0, 6.0], 10.0), 1.0 / 17.0));
        // sigmf [a c] = 1 / (1 + exp(-a (x - c))).
        assert_eq!(value("sigmf", &[2.0, 4.0], 4.0), 0.5);
        assert!(close(
            value("sigmf", &[2.0, 4.0], 5.0),
            1.0 / (1.0 + (-2.0f64).exp())
        ));
        // dsigmf [a1 c1 a2 c2] = sigmf(a1, c1) - sigmf(a2, c2); at x = 4.5 with
        // [5 2 5 7] both are far from their inflections: 1/(1+e^-12.5) - 1/(1+e^12.5).
        let left = 1.0 / (1.0 + (-12.5f64).exp());
        let right = 1.0 / (1.0 + (12.5f64).exp());
        assert!(close(
            value("dsigmf", &[5.0, 2.0, 5.0, 7.0], 4.5),
            left - right
        ));
        assert!(close(
            value("dsigmf", &[5.0, 2.0, 5.0, 7.0], 2.0),
            0.5 - 1.0 / (1.0 + (25.0f64).exp())
        ));
        // psigmf [a1 c1 a2 c2] = sigmf(a1, c1) * sigmf(a2, c2): at c1 it is 1/2
        // times the second, which is 1/(1+e^-25) at x = 3 with [2 3 -5 8].
        assert!(close(
            value("psigmf", &[2.0, 3.0, -5.0, 8.0], 3.0),
            0.5 / (1.0 + (-25.0f64).exp())
        ));
    }

    /// MATLAB's smf, zmf and pimf are the quadratic splines
    /// smf: 2((x-a)/(b-a))^2 up to (a+b)/2, then 1 - 2((x-b)/(b-a))^2;
    /// zmf: 1 - 2((x-a)/(b-a))^2, then 2((x-b)/(b-a))^2; pimf = smf(a,b) zmf(c,d).
    /// bbfm's sshape, zshape and pishape give the same values.
    #[test]
    fn splines_give_matlab_values() {
        // smf [1 8]: x = 2 is 2 (1/7)^2 = 2/49; x = 6 is 1 - 2 (2/7)^2 = 41/49.
        assert!(close(value("smf", &[1.0, 8.0], 2.0), 2.0 / 49.0));
        assert!(close(value("smf", &[1.0, 8.0], 6.0), 41.0 / 49.0));
        assert_eq!(value("smf", &[1.0, 8.0], 4.5), 0.5);
        assert_eq!(value("smf", &[1.0, 8.0], 1.0), 0.0);
        assert_eq!(value("smf", &[1.0, 8.0], 8.0), 1.0);
        // zmf [3 7]: x = 4 is 1 - 2 (1/4)^2 = 0.875; x = 6 is 2 (1/4)^2 = 0.125.
        assert!(close(value("zmf", &[3.0, 7.0], 4.0), 0.875));
        assert!(close(value("zmf", &[3.0, 7.0], 6.0), 0.125));
        assert_eq!(value("zmf", &[3.0, 7.0], 5.0), 0.5);
        assert_eq!(value("zmf", &[3.0, 7.0], 3.0), 1.0);
        assert_eq!(value("zmf", &[3.0, 7.0], 7.0), 0.0);
        // pimf [1 4 5 10]: x = 2 is 2 (1/3)^2 = 2/9; 1 on [4, 5];
        // x = 6 is 1 - 2 (1/5)^2 = 0.92; x = 9 is 2 (1/5)^2 = 0.08.
        let pi = [1.0, 4.0, 5.0, 10.0];
        assert!(close(value("pimf", &pi, 2.0), 2.0 / 9.0));
        assert_eq!(value("pimf", &pi, 4.5), 1.0);
        assert!(close(value("pimf", &pi, 6.0), 0.92));
        assert!(close(value("pimf", &pi, 9.0), 0.08));
        assert_eq!(value("pimf", &pi, 10.0), 0.0);
        // The step cases are refused rather than evaluated differently.
        assert_eq!(
            shape("smf", &[2.0, 2.0]),
            Err(MfError::Unsupported("a >= b"))
        );
        assert!(shape("pimf", &[1.0, 4.0, 6.0, 5.0]).is_err());
    }

    #[test]
    fn linear_shoulders_are_ramps_even_when_crisp() {
        assert_eq!(value("linsmf", &[4.0, 6.0], 5.0), 0.5);
        assert_eq!(value("linsmf", &[4.0, 6.0], 4.0), 0.0);
        assert_eq!(value("linsmf", &[4.0, 6.0], 7.0), 1.0);
        assert_eq!(value("linzmf", &[4.0, 6.0], 4.5), 0.75);
        assert_eq!(value("linzmf", &[4.0, 6.0], 3.0), 1.0);
        assert_eq!(value("linzmf", &[4.0, 6.0], 6.0), 0.0);
        // a == b: linsmf is 0 below a and 1 from a; linzmf 1 below a, 0 from a.
        for (x, s, z) in [(4.0, 1.0, 0.0), (3.999, 0.0, 1.0), (4.001, 1.0, 0.0)] {
            assert_eq!(value("linsmf", &[4.0, 4.0], x), s, "linsmf at {x}");
            assert_eq!(value("linzmf", &[4.0, 4.0], x), z, "linzmf at {x}");
        }
    }

    #[test]
    fn written_positions_follow_the_shape_parameters() {
        let written = [1.5, 5.0];
        let shape = shape("gaussmf", &written).expect("a gaussian");
        let order = written_position("gaussmf", 2);
        let reordered: Vec<f64> = order.iter().map(|&i| written[i]).collect();
        assert_eq!(reordered, shape.parameters());
        for (kind, p) in [
            ("gbellmf", &[1.0, 2.0, 3.0][..]),
            ("gauss2mf", &[1.0, 2.0, 3.0, 4.0]),
            ("dsigmf", &[1.0, 2.0, 3.0, 4.0]),
            ("psigmf", &[1.0, 2.0, 3.0, 4.0]),
            ("linzmf", &[1.0, 2.0]),
            ("trapmf", &[1.0, 2.0, 3.0, 4.0]),
            ("linear", &[1.0, 2.0, 3.0, 4.0, 5.0]),
        ] {
            let parameters = super::shape(kind, p).expect("a shape").parameters();
            let order = written_position(kind, p.len());
            let reordered: Vec<f64> = order.iter().map(|&i| p[i]).collect();
            assert_eq!(reordered, parameters, "{kind}");
        }
    }

    #[test]
    fn arities_are_matlabs() {
        assert_eq!(arity("trimf"), Some(3));
        assert_eq!(arity("gbellmf"), Some(3));
        assert_eq!(arity("zmf"), Some(2));
        assert_eq!(arity("linzmf"), Some(2));
        assert_eq!(arity("pimf"), Some(4));
        assert_eq!(arity("constant"), Some(1));
        assert_eq!(arity("linear"), None);
        assert_eq!(arity("mymf"), None);
    }

    #[test]
    fn names_and_arities_are_checked() {
        assert_eq!(shape("trimf", &[0.0, 1.0]), Err(MfError::Arity(3)));
        assert_eq!(
            shape("linear", &[1.0, 2.0, 3.0]),
            Ok(Shape::Linear {
                coefficients: vec![1.0, 2.0],
                constant: 3.0
            })
        );
        assert_eq!(shape("linear", &[]), Err(MfError::EmptyLinear));
        assert_eq!(
            shape("rampmf", &[1.0, 2.0]),
            Ok(Shape::Ramp {
                start: 1.0,
                end: 2.0
            })
        );
        assert_eq!(shape("discretemf", &[1.0, 2.0, 3.0]), Err(MfError::Pairs));
        assert_eq!(shape("mymf", &[]), Err(MfError::Unknown));
        assert_eq!(
            shape("constant", &[0.25]),
            Ok(Shape::Constant { value: 0.25 })
        );
    }
}
