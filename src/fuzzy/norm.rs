//! The t-norms (conjunction, implication) and s-norms (disjunction,
//! aggregation) a behaviour can name. The formulas are fuzzylite's
//! (`fuzzylite/norm.py`), so imported engines give its numbers; the names
//! are IEC 61131-7's and fuzzylite's in FCL (`FclImporter::parseTNorm`,
//! `parseSNorm`), jFuzzyLogic's as read-only aliases, and MATLAB's built-ins.

use super::vocabulary::{Names, Vocabulary};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TNorm {
    #[default]
    Minimum,
    AlgebraicProduct,
    BoundedDifference,
    DrasticProduct,
    EinsteinProduct,
    HamacherProduct,
    NilpotentMinimum,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SNorm {
    #[default]
    Maximum,
    AlgebraicSum,
    BoundedSum,
    DrasticSum,
    EinsteinSum,
    HamacherSum,
    NilpotentMaximum,
    NormalizedSum,
    UnboundedSum,
}

impl Vocabulary for TNorm {
    const WHAT: &'static str = "t-norm";
    const TABLE: &'static [(TNorm, Names)] = &[
        (
            TNorm::Minimum,
            Names::new("minimum", "Minimum", &["MIN"], &[], &["min"]),
        ),
        (
            TNorm::AlgebraicProduct,
            Names::new(
                "algebraic_product",
                "AlgebraicProduct",
                &["PROD"],
                &[],
                &["prod"],
            ),
        ),
        (
            TNorm::BoundedDifference,
            Names::new(
                "bounded_difference",
                "BoundedDifference",
                &["BDIF"],
                &[],
                &[],
            ),
        ),
        (
            TNorm::DrasticProduct,
            Names::new(
                "drastic_product",
                "DrasticProduct",
                &["DPROD"],
                &["DMIN"],
                &[],
            ),
        ),
        (
            TNorm::EinsteinProduct,
            Names::new("einstein_product", "EinsteinProduct", &["EPROD"], &[], &[]),
        ),
        (
            TNorm::HamacherProduct,
            Names::new(
                "hamacher_product",
                "HamacherProduct",
                &["HPROD"],
                &["HAMACHER"],
                &[],
            ),
        ),
        (
            TNorm::NilpotentMinimum,
            Names::new(
                "nilpotent_minimum",
                "NilpotentMinimum",
                &["NMIN"],
                &["NIPMIN"],
                &[],
            ),
        ),
    ];
}

impl Vocabulary for SNorm {
    const WHAT: &'static str = "s-norm";
    const TABLE: &'static [(SNorm, Names)] = &[
        (
            SNorm::Maximum,
            Names::new("maximum", "Maximum", &["MAX"], &[], &["max"]),
        ),
        (
            SNorm::AlgebraicSum,
            Names::new(
                "algebraic_sum",
                "AlgebraicSum",
                &["ASUM"],
                &["PROBOR"],
                &["probor"],
            ),
        ),
        (
            SNorm::BoundedSum,
            Names::new("bounded_sum", "BoundedSum", &["BSUM"], &[], &[]),
        ),
        (
            SNorm::DrasticSum,
            Names::new("drastic_sum", "DrasticSum", &["DSUM"], &["DMAX"], &[]),
        ),
        (
            SNorm::EinsteinSum,
            Names::new("einstein_sum", "EinsteinSum", &["ESUM"], &["EINSTEIN"], &[]),
        ),
        (
            SNorm::HamacherSum,
            Names::new("hamacher_sum", "HamacherSum", &["HSUM"], &[], &[]),
        ),
        (
            SNorm::NilpotentMaximum,
            Names::new(
                "nilpotent_maximum",
                "NilpotentMaximum",
                &["NMAX"],
                &["NIPMAX"],
                &[],
            ),
        ),
        (
            SNorm::NormalizedSum,
            Names::new("normalized_sum", "NormalizedSum", &["NSUM"], &[], &[]),
        ),
        // fuzzylite has no FCL abbreviation (its importer takes the class
        // name); jFuzzyLogic's `SUM` adds without bound; MATLAB's `sum`
        // aggregation is not bounded by 1 either.
        (
            SNorm::UnboundedSum,
            Names::new("unbounded_sum", "UnboundedSum", &[], &["SUM"], &["sum"]),
        ),
    ];
}

impl TNorm {
    pub const ALL: [TNorm; 7] = [
        TNorm::Minimum,
        TNorm::AlgebraicProduct,
        TNorm::BoundedDifference,
        TNorm::DrasticProduct,
        TNorm::EinsteinProduct,
        TNorm::HamacherProduct,
        TNorm::NilpotentMinimum,
    ];

    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            TNorm::Minimum => a.min(b),
            TNorm::AlgebraicProduct => a * b,
            TNorm::BoundedDifference => (a + b - 1.0).max(0.0),
            TNorm::DrasticProduct if a.max(b) == 1.0 => a.min(b),
            TNorm::DrasticProduct => 0.0,
            TNorm::EinsteinProduct => (a * b) / (2.0 - (a + b - a * b)),
            TNorm::HamacherProduct if a + b != 0.0 => (a * b) / (a + b - a * b),
            TNorm::HamacherProduct => 0.0,
            TNorm::NilpotentMinimum if a + b > 1.0 => a.min(b),
            TNorm::NilpotentMinimum => 0.0,
        }
    }

    /// The s-norm IEC 61131-7 pairs with this t-norm for de Morgan's law
    /// (jFuzzyLogic sets both when one is given).
    pub fn dual(self) -> SNorm {
        match self {
            TNorm::Minimum => SNorm::Maximum,
            TNorm::AlgebraicProduct => SNorm::AlgebraicSum,
            TNorm::BoundedDifference => SNorm::BoundedSum,
            TNorm::DrasticProduct => SNorm::DrasticSum,
            TNorm::EinsteinProduct => SNorm::EinsteinSum,
            TNorm::HamacherProduct => SNorm::HamacherSum,
            TNorm::NilpotentMinimum => SNorm::NilpotentMaximum,
        }
    }
}

impl SNorm {
    pub const ALL: [SNorm; 9] = [
        SNorm::Maximum,
        SNorm::AlgebraicSum,
        SNorm::BoundedSum,
        SNorm::DrasticSum,
        SNorm::EinsteinSum,
        SNorm::HamacherSum,
        SNorm::NilpotentMaximum,
        SNorm::NormalizedSum,
        SNorm::UnboundedSum,
    ];

    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            SNorm::Maximum => a.max(b),
            SNorm::AlgebraicSum => a + b - a * b,
            SNorm::BoundedSum => (a + b).min(1.0),
            SNorm::DrasticSum if a.min(b) == 0.0 => a.max(b),
            SNorm::DrasticSum => 1.0,
            SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
            SNorm::HamacherSum if a * b != 1.0 => (a + b - 2.0 * a * b) / (1.0 - a * b),
            SNorm::HamacherSum => 1.0,
            SNorm::NilpotentMaximum if a + b < 1.0 => a.max(b),
            SNorm::NilpotentMaximum => 1.0,
            SNorm::NormalizedSum => (a + b) / (a + b).max(1.0),
            SNorm::UnboundedSum => a + b,
        }
    }

    /// The t-norm paired with this s-norm; `None` for the sums without a
    /// t-norm twin.
    pub fn dual(self) -> Option<TNorm> {
        TNorm::ALL.into_iter().find(|t| t.dual() == self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norms_match_fuzzylite_hand_values() {
        assert_eq!(TNorm::AlgebraicProduct.apply(0.5, 0.4), 0.2);
        assert!((TNorm::BoundedDifference.apply(0.5, 0.4)).abs() < 1e-15);
        assert_eq!(TNorm::DrasticProduct.apply(1.0, 0.4), 0.4);
        assert_eq!(TNorm::DrasticProduct.apply(0.9, 0.4), 0.0);
        assert!((TNorm::EinsteinProduct.apply(0.5, 0.5) - 0.25 / 1.25).abs() < 1e-15);
        assert_eq!(TNorm::HamacherProduct.apply(0.0, 0.0), 0.0);
        assert_eq!(TNorm::NilpotentMinimum.apply(0.5, 0.4), 0.0);
        assert_eq!(SNorm::AlgebraicSum.apply(0.5, 0.5), 0.75);
        assert_eq!(SNorm::BoundedSum.apply(0.7, 0.5), 1.0);
        assert_eq!(SNorm::DrasticSum.apply(0.0, 0.3), 0.3);
        assert_eq!(SNorm::HamacherSum.apply(1.0, 1.0), 1.0);
        assert_eq!(SNorm::NilpotentMaximum.apply(0.7, 0.5), 1.0);
        assert_eq!(SNorm::NormalizedSum.apply(0.75, 0.75), 1.0);
    }

    #[test]
    fn every_norm_has_one_row_and_every_written_name_reads_back() {
        assert_eq!(TNorm::TABLE.len(), TNorm::ALL.len());
        assert_eq!(SNorm::TABLE.len(), SNorm::ALL.len());
        for t in TNorm::ALL {
            assert_eq!(TNorm::from_name(t.name()), Some(t));
            assert_eq!(TNorm::from_fuzzylite_name(t.fuzzylite_name()), Some(t));
            assert_eq!(TNorm::from_fcl_name(t.fcl_name()), Some(t));
            assert_eq!(t.dual().dual(), Some(t));
        }
        for s in SNorm::ALL {
            assert_eq!(SNorm::from_name(s.name()), Some(s));
            assert_eq!(SNorm::from_fuzzylite_name(s.fuzzylite_name()), Some(s));
            assert_eq!(SNorm::from_fcl_name(s.fcl_name()), Some(s));
        }
        assert_eq!(SNorm::from_fcl_name("sum"), Some(SNorm::UnboundedSum));
        assert_eq!(SNorm::UnboundedSum.fcl_name(), "UnboundedSum");
        assert_eq!(TNorm::from_fcl_name("dmin"), Some(TNorm::DrasticProduct));
        assert_eq!(
            TNorm::from_matlab_name("prod"),
            Some(TNorm::AlgebraicProduct)
        );
    }
}
