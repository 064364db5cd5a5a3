//! The `[System]` methods of a FIS: MATLAB's built-in names -> the
//! IR's norms and defuzzifiers. fuzzylite's FIS exporter writes MATLAB's
//! names where MATLAB has the norm and otherwise the norm's snake-case name,
//! which is the language's (`einstein_product`, `hamacher_sum`; its
//! FisExporter's `toString`), or failing that its class name
//! (`EinsteinProduct`), and its importer reads all three: so does bbfm. Any
//! other name is a custom MATLAB function and is not imported.

use crate::fuzzy::{Defuzzifier, SNorm, TNorm, Vocabulary};

/// A norm by MATLAB's name, else the language's (fuzzylite's FIS name),
/// else fuzzylite's class name.
fn norm<V: Vocabulary>(name: &str) -> Option<V> {
    V::from_matlab_name(name)
        .or_else(|| V::from_name(name))
        .or_else(|| V::from_fuzzylite_name(name))
}

/// `AndMethod` and `ImpMethod`: MATLAB's `min` or `prod`, or fuzzylite's t-norms.
pub fn tnorm(name: &str) -> Option<TNorm> {
    norm(name)
}

/// `OrMethod`: MATLAB's `max` or `probor` (a + b - ab), or fuzzylite's
/// s-norms; MATLAB's `sum` only aggregates.
pub fn or_method(name: &str) -> Option<SNorm> {
    norm(name).filter(|s| *s != SNorm::UnboundedSum)
}

/// `AggMethod`: `max`, `probor` or `sum` (MATLAB's sum is not bounded by
/// 1), or fuzzylite's s-norms.
pub fn agg_method(name: &str) -> Option<SNorm> {
    norm(name)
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
        assert_eq!(agg_method("mysnorm"), None);
        assert_eq!(tnorm("mytnorm"), None);
        // What fuzzylite's FisExporter writes for the norms MATLAB lacks.
        for (written, expected) in [
            ("bounded_difference", TNorm::BoundedDifference),
            ("drastic_product", TNorm::DrasticProduct),
            ("einstein_product", TNorm::EinsteinProduct),
            ("hamacher_product", TNorm::HamacherProduct),
            ("nilpotent_minimum", TNorm::NilpotentMinimum),
            ("EinsteinProduct", TNorm::EinsteinProduct),
        ] {
            assert_eq!(tnorm(written), Some(expected), "{written}");
        }
        for (written, expected) in [
            ("bounded_sum", SNorm::BoundedSum),
            ("normalized_sum", SNorm::NormalizedSum),
            ("drastic_sum", SNorm::DrasticSum),
            ("einstein_sum", SNorm::EinsteinSum),
            ("hamacher_sum", SNorm::HamacherSum),
            ("nilpotent_maximum", SNorm::NilpotentMaximum),
        ] {
            assert_eq!(or_method(written), Some(expected), "{written}");
            assert_eq!(agg_method(written), Some(expected), "{written}");
        }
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
