//! How a set becomes one value: the defuzzifiers of the blend and aggregate
//! fusions, with fuzzylite's formulas (`fuzzylite/defuzzifier.py`) and the
//! names FCL (IEC 61131-7 and fuzzylite's) and MATLAB give them.

use super::vocabulary::{Names, Vocabulary};
use serde::{Deserialize, Serialize};

/// How a set m over an output's grid becomes one value (M = sum_j m_j > 0,
/// h = max_j m_j; the maximisers are the y_j with m_j >= h - MAXIMUM_TOLERANCE).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Defuzzifier {
    /// sum_j y_j m_j / M.
    #[default]
    Centroid,
    /// The first y_k with m_0 + ... + m_k >= M / 2.
    Bisector,
    /// The mean of the maximisers.
    MeanOfMaximum,
    /// The smallest maximiser.
    SmallestOfMaximum,
    /// The largest maximiser.
    LargestOfMaximum,
    /// fuzzylite's weighted average of a Takagi-Sugeno or Tsukamoto output:
    /// sum_i w_i z_i / sum_i w_i over the concluded terms, with no set and no
    /// grid (`ir::aggregate`). The aggregate fusion's only; the checker
    /// rejects it elsewhere (E0212).
    WeightedAverage,
    /// fuzzylite's weighted sum, sum_i w_i z_i (`ir::aggregate`); the
    /// aggregate fusion's only.
    WeightedSum,
}

/// Memberships this close to the maximum count as maximal, a rounding guard
/// like the bundled lexicographic tolerance: mirrored grid points differ in
/// the last bits.
pub const MAXIMUM_TOLERANCE: f64 = 1e-9;

impl Defuzzifier {
    pub const ALL: [Defuzzifier; 5] = [
        Defuzzifier::Centroid,
        Defuzzifier::Bisector,
        Defuzzifier::MeanOfMaximum,
        Defuzzifier::SmallestOfMaximum,
        Defuzzifier::LargestOfMaximum,
    ];

    /// The weighted defuzzifiers of an imported engine, which the blend's
    /// `defuzzify` does not accept (`is_weighted`), and which are not in `ALL`.
    pub const WEIGHTED: [Defuzzifier; 2] = [Defuzzifier::WeightedAverage, Defuzzifier::WeightedSum];

    /// Whether this is a weighted defuzzifier, which needs no sampled set.
    pub fn is_weighted(self) -> bool {
        Defuzzifier::WEIGHTED.contains(&self)
    }
}

impl Vocabulary for Defuzzifier {
    const WHAT: &'static str = "defuzzifier";
    // MATLAB's `som` and `lom` pick by |x|: the importer says where that is
    // the smallest or largest x (`interchange::fis::methods`).
    const TABLE: &'static [(Defuzzifier, Names)] = &[
        (
            Defuzzifier::Centroid,
            Names::new("centroid", "Centroid", &["COG"], &[], &["centroid"]),
        ),
        (
            Defuzzifier::Bisector,
            Names::new("bisector", "Bisector", &["COA"], &[], &["bisector"]),
        ),
        (
            Defuzzifier::MeanOfMaximum,
            Names::new("mean_of_maximum", "MeanOfMaximum", &["MM"], &[], &["mom"]),
        ),
        (
            Defuzzifier::SmallestOfMaximum,
            Names::new(
                "smallest_of_maximum",
                "SmallestOfMaximum",
                &["LM"],
                &[],
                &["som"],
            ),
        ),
        (
            Defuzzifier::LargestOfMaximum,
            Names::new(
                "largest_of_maximum",
                "LargestOfMaximum",
                &["RM"],
                &[],
                &["lom"],
            ),
        ),
        (
            Defuzzifier::WeightedAverage,
            Names::new(
                "weighted_average",
                "WeightedAverage",
                &["COGS"],
                &[],
                &["wtaver"],
            ),
        ),
        (
            Defuzzifier::WeightedSum,
            Names::new("weighted_sum", "WeightedSum", &["COGSS"], &[], &["wtsum"]),
        ),
    ];
}

/// A weighted defuzzifier's value from the concluded terms' degrees and
/// values `(w_i, z_i)`, NaN for none (pyfuzzylite's `weighted_sum` starts
/// at NaN without terms). `method` must be weighted.
pub fn weighted_defuzzify(method: Defuzzifier, terms: impl Iterator<Item = (f64, f64)>) -> f64 {
    let (mut sum, mut weights, mut any) = (0.0, 0.0, false);
    for (w, z) in terms {
        sum += w * z;
        weights += w;
        any = true;
    }
    if !any {
        return f64::NAN;
    }
    let average = sum / weights;
    match method {
        // Times the weights again so that zero weights give NaN, not 0.
        Defuzzifier::WeightedSum => average * weights,
        _ => average,
    }
}

/// fuzzylite's degree setter (`Activated.degree`): NaN and -inf are 0, +inf is 1.
pub fn fuzzylite_degree(degree: f64) -> f64 {
    if degree.is_nan() || degree == f64::NEG_INFINITY {
        0.0
    } else if degree == f64::INFINITY {
        1.0
    } else {
        degree
    }
}

/// fuzzylite's defuzzification of the set `mu` sampled at `grid` (NaN when
/// the set is empty), with its exact comparisons: a maximiser is a point
/// equal to the maximum and above 0; the bisector is the mean of the points
/// whose normalised cumulative area is nearest to one half.
pub fn fuzzylite_defuzzify(grid: &[f64], mu: &[f64], method: Defuzzifier) -> f64 {
    fuzzylite_defuzzify_within(grid, mu, method, 0.0)
}

/// `fuzzylite_defuzzify` where memberships within `tolerance` of the
/// maximum count as maximal (fuzzylite C++'s `Op::isEq`); with a tolerance
/// (C++'s comparisons), MeanOfMaximum is C++ 6's and 7's too, the middle of
/// the first maximal plateau (`first_plateau_middle`).
pub fn fuzzylite_defuzzify_within(
    grid: &[f64],
    mu: &[f64],
    method: Defuzzifier,
    tolerance: f64,
) -> f64 {
    match method {
        // No set to defuzzify: the engine and the evaluator take the weighted path.
        Defuzzifier::WeightedAverage | Defuzzifier::WeightedSum => f64::NAN,
        Defuzzifier::Centroid => {
            let moment: f64 = grid.iter().zip(mu).map(|(x, y)| x * y).sum();
            moment / mu.iter().sum::<f64>()
        }
        Defuzzifier::Bisector => {
            let total: f64 = mu.iter().sum();
            let mut cumulative = 0.0;
            let distance: Vec<f64> = mu
                .iter()
                .map(|y| {
                    cumulative += y;
                    (cumulative / total - 0.5).abs()
                })
                .collect();
            let nearest = distance.iter().cloned().fold(f64::INFINITY, f64::min);
            mean(grid.iter().zip(&distance).filter(|(_, d)| **d == nearest))
        }
        Defuzzifier::MeanOfMaximum if tolerance > 0.0 => first_plateau_middle(grid, mu, tolerance),
        Defuzzifier::MeanOfMaximum
        | Defuzzifier::SmallestOfMaximum
        | Defuzzifier::LargestOfMaximum => {
            let height = mu.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let maximal = grid
                .iter()
                .zip(mu)
                .filter(|(_, y)| **y > 0.0 && (**y == height || (height - **y).abs() < tolerance));
            match method {
                Defuzzifier::MeanOfMaximum => mean(maximal),
                Defuzzifier::SmallestOfMaximum => {
                    maximal.map(|(x, _)| *x).next().unwrap_or(f64::NAN)
                }
                _ => maximal.map(|(x, _)| *x).next_back().unwrap_or(f64::NAN),
            }
        }
    }
}

/// fuzzylite C++ 6's and 7's MeanOfMaximum (`MeanOfMaximum.cpp` before
/// fuzzylite 8): one scan that restarts at every point above the maximum so
/// far (`Op::isGt`), extends the plateau while the points equal it
/// (`Op::isEq`) and closes it at the first point below (`Op::isLt`); the
/// middle of that first plateau. A later plateau of the same height is not
/// counted, where pyfuzzylite (and C++ 8) take the mean of every maximiser.
/// NaN for a set that is 0 everywhere, as the other maximum defuzzifiers.
fn first_plateau_middle(grid: &[f64], mu: &[f64], tolerance: f64) -> f64 {
    let equal = |a: f64, b: f64| a == b || (a - b).abs() < tolerance;
    let (mut height, mut low, mut high, mut open) = (-1.0, f64::NAN, f64::NAN, false);
    for (&x, &y) in grid.iter().zip(mu) {
        if y > height && !equal(y, height) {
            (height, low, high, open) = (y, x, x, true);
        } else if open && equal(y, height) {
            high = x;
        } else if y < height && !equal(y, height) {
            open = false;
        }
    }
    if height > 0.0 {
        0.5 * (low + high)
    } else {
        f64::NAN
    }
}

/// The mean of the points' x, NaN for none.
fn mean<'a, T: 'a>(points: impl Iterator<Item = (&'a f64, T)>) -> f64 {
    let (mut sum, mut count) = (0.0, 0usize);
    for (x, _) in points {
        sum += x;
        count += 1;
    }
    sum / count as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_cpps_comparisons_mean_of_maximum_is_the_first_plateaus_middle() {
        // Two plateaus of height 1: [1, 2] and [4, 5]; a dip between.
        let grid = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mu = [0.2, 1.0, 1.0, 0.5, 1.0, 1.0, 0.0];
        let method = Defuzzifier::MeanOfMaximum;
        assert_eq!(fuzzylite_defuzzify_within(&grid, &mu, method, 1e-6), 1.5);
        assert_eq!(fuzzylite_defuzzify(&grid, &mu, method), 3.0);
        // Within the tolerance of the maximum counts as on the plateau.
        let mu = [0.2, 1.0 - 5e-7, 1.0, 0.5, 1.0, 1.0, 0.0];
        assert_eq!(fuzzylite_defuzzify_within(&grid, &mu, method, 1e-6), 1.5);
        assert!(fuzzylite_defuzzify_within(&grid, &[0.0; 7], method, 1e-6).is_nan());
    }

    #[test]
    fn an_empty_set_defuzzifies_to_nan() {
        let grid = [0.25, 0.75];
        for method in Defuzzifier::ALL {
            assert!(fuzzylite_defuzzify(&grid, &[0.0, 0.0], method).is_nan());
        }
        assert_eq!(
            fuzzylite_defuzzify(&grid, &[1.0, 1.0], Defuzzifier::Centroid),
            0.5
        );
        assert_eq!(
            fuzzylite_defuzzify(&grid, &[0.5, 1.0], Defuzzifier::LargestOfMaximum),
            0.75
        );
    }

    #[test]
    fn every_defuzzifier_has_one_row_and_its_names_read_back() {
        assert_eq!(
            Defuzzifier::TABLE.len(),
            Defuzzifier::ALL.len() + Defuzzifier::WEIGHTED.len()
        );
        for d in Defuzzifier::all() {
            assert_eq!(Defuzzifier::from_name(d.name()), Some(d));
            assert_eq!(Defuzzifier::from_fcl_name(d.fcl_name()), Some(d));
            assert_eq!(
                Defuzzifier::from_fuzzylite_name(d.fuzzylite_name()),
                Some(d)
            );
        }
    }
}
