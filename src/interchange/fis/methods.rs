//! The `[System]` methods of a FIS: MATLAB's built-in names -> the
//! IR's norms and defuzzifiers. Any other name is a custom MATLAB function
//! (or a fuzzylite extension) and is not imported.

use crate::fuzzy::{Defuzzifier, SNorm, TNorm, Vocabulary};

/// `AndMethod` and `ImpMethod`: `min` or `prod`.
pub fn tnorm(name: &str) -> Option<TNorm> {
    TNorm::from_matlab_name(name)
}

/// `OrMethod`: `max` or `probor` (a + b - ab); `sum` only aggregates.
pub fn or_method(name: &str) -> Option<SNorm> {
    SNorm::from_matlab_name(name).filter(|s| *s != SNorm::UnboundedSum)
}

/// `AggMethod`: `max`, `probor` or `sum` (MATLAB's sum is not bounded by 1).
pub fn agg_method(name: &str) -> Option<SNorm> {
    SNorm::from_matlab_name(name)
}

/// How `DefuzzMethod` can be evaluated on an output with universe `[min, max]`.
#[derive(Debug, PartialEq)]
pub enum Defuzz {
    /// bbfm's defuzzifier gives MATLAB's value.
    Exact(Defuzzifier),
    /// bbfm's defuzzifier is the nearest, and can differ from MATLAB's.
    Differs(Defuzzifier, &'static str),
    /// MATLAB's method needs what no defuzzifier has.
    Unsupported(&'static str),
    /// Takagi-Sugeno's `wtaver` or `wtsum`.
    Sugeno,
    Unknown,
}

/// MATLAB's defuzzification of a sampled set: `centroid` and `mom` are
/// fuzzylite's formulas on the same points; `som` and `lom` pick the
/// maximiser of smallest and largest |x|, which is the smallest and largest
/// x on a universe of nonnegative values and the other way round on one of
/// nonpositive values; `bisector` takes the first point where the running
/// sum reaches half the total, fuzzylite the point nearest to half.
pub fn defuzz(name: &str, min: f64, max: f64) -> Defuzz {
    let by_magnitude = |smallest: bool| {
        if min >= 0.0 {
            Defuzz::Exact(if smallest {
                Defuzzifier::SmallestOfMaximum
            } else {
                Defuzzifier::LargestOfMaximum
            })
        } else if max <= 0.0 {
            Defuzz::Exact(if smallest {
                Defuzzifier::LargestOfMaximum
            } else {
                Defuzzifier::SmallestOfMaximum
            })
        } else {
            Defuzz::Unsupported("an output range with negative and positive values")
        }
    };
    match Defuzzifier::from_matlab_name(name) {
        Some(d @ (Defuzzifier::Centroid | Defuzzifier::MeanOfMaximum)) => Defuzz::Exact(d),
        Some(Defuzzifier::SmallestOfMaximum) => by_magnitude(true),
        Some(Defuzzifier::LargestOfMaximum) => by_magnitude(false),
        Some(Defuzzifier::Bisector) => Defuzz::Differs(
            Defuzzifier::Bisector,
            "MATLAB's bisector is the first sample where the running sum of the set reaches half its total; bbfm's (fuzzylite's) is the mean of the samples nearest to half, which can be one sample away",
        ),
        Some(Defuzzifier::WeightedAverage | Defuzzifier::WeightedSum) => Defuzz::Sugeno,
        None => Defuzz::Unknown,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_in_names_map_and_others_do_not() {
        assert_eq!(tnorm("prod"), Some(TNorm::AlgebraicProduct));
        assert_eq!(tnorm("max"), None);
        assert_eq!(or_method("probor"), Some(SNorm::AlgebraicSum));
        assert_eq!(or_method("sum"), None);
        assert_eq!(agg_method("sum"), Some(SNorm::UnboundedSum));
        assert_eq!(agg_method("einstein_sum"), None);
    }

    #[test]
    fn smallest_and_largest_of_maximum_follow_the_magnitude() {
        use Defuzzifier::*;
        assert_eq!(defuzz("som", 0.0, 30.0), Defuzz::Exact(SmallestOfMaximum));
        assert_eq!(defuzz("lom", 0.0, 30.0), Defuzz::Exact(LargestOfMaximum));
        assert_eq!(defuzz("som", -30.0, 0.0), Defuzz::Exact(LargestOfMaximum));
        assert_eq!(defuzz("lom", -30.0, -1.0), Defuzz::Exact(SmallestOfMaximum));
        assert!(matches!(defuzz("som", -1.0, 1.0), Defuzz::Unsupported(_)));
        assert!(matches!(defuzz("bisector", 0.0, 1.0), Defuzz::Differs(..)));
        assert_eq!(defuzz("wtaver", 0.0, 1.0), Defuzz::Sugeno);
        assert_eq!(defuzz("mydefuzz", 0.0, 1.0), Defuzz::Unknown);
    }
}
