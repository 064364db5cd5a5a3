//! Semantic profiles: the conventions of the tool an imported engine is
//! meant to reproduce, applied to the IR's aggregate fusion. The same FLL
//! (or FIS) file gives different numbers in different tools; a profile sets
//! the IR fields where they differ. Controllers of the other fusions are
//! left as they are.
//!
//! - `Pyfuzzylite` (pyfuzzylite 8, what `interchange::fll` produces): every
//!   rule adds its activated term, even at degree 0 (`General.activate`,
//!   `Rule.trigger`); exact comparisons in the maximum defuzzifiers
//!   (`defuzzifier.py`); integral resolution 1000 unless the file gives one
//!   (`IntegralDefuzzifier.default_resolution`), sampled at midpoints
//!   (`Op.midpoints`).
//! - `Fuzzylite` (fuzzylite C++ 6 and 7): a rule triggers only when
//!   `Op::isGt(degree, 0.0)` (`Rule::trigger`), i.e. a degree at least
//!   `fuzzylite::macheps` = 1e-6 (`fuzzylite.cpp`); an output no rule
//!   reaches is empty and takes its previous value or default
//!   (`OutputVariable::defuzzify`); maximum comparisons use `Op::isEq` with
//!   the same tolerance (`MeanOfMaximum.cpp` and the others); integral
//!   resolution 100 unless the file gives one
//!   (`IntegralDefuzzifier::_defaultResolution`), midpoints
//!   (`x = minimum + (i + 0.5) * dx`). A term name a variable repeats
//!   means the *first* term of the name: C++ resolves a rule's words with
//!   `Variable::getTerm(name)`, which returns the first match (pyfuzzylite
//!   the last), in every format it reads, so the rules are pointed there
//!   (the juggler example's reference data: `tests/integration/conformance.rs`).
//! - `Matlab` (MATLAB's `evalfis`, Fuzzy Logic Toolbox): an output range is
//!   sampled at 101 points including both ends (`NumSamplePoints` 101:
//!   step (max - min) / 100, no midpoints), and an output no rule fires on is
//!   the middle of its range (evalfis warns "No rules fired ... output set to
//!   the average of the range").
//! - `Jfuzzylogic` (jFuzzyLogic 3, pcingola/jFuzzyLogic): an output is
//!   sampled at 1000 points `min + i (max - min) / 1000`, i = 0..999, the
//!   left ends of 1000 cells (`DefuzzifierContinuous.DEFAULT_NUMBER_OF_POINTS`,
//!   `init`, `RuleActivationMethod.imply`), and COG is `sum x m / sum m`
//!   over them, NaN where the sum is 0 (`DefuzzifierCenterOfGravity`); the
//!   universe is the output's `RANGE` in `DEFUZZIFY`, else the estimate
//!   from its terms (`Variable.estimateUniverse`, which the FCL reader takes
//!   already; jFuzzyLogic drops a `RANGE` in `VAR_OUTPUT`, which
//!   `apply_universes` models with `fcl::jfuzzylogic_universes`). An
//!   output NaN leaves unchanged (`Variable.defuzzify` assigns only a number)
//!   is its `DEFAULT`, set anew before each evaluation (`Variable.reset`),
//!   or without one the last value: the profile sets `lock previous` where
//!   the file gives no default. Every rule adds its term, even at degree 0
//!   (`Rule.evaluate`), as pyfuzzylite. Checked against jFuzzyLogic itself
//!   (`tests/integration/jfuzzylogic.rs`). Not modelled: its other
//!   defuzzifiers (COA, MM, LM, RM scan the same 1000 points with their own
//!   rules), its default `ACCU` (SUM, where the FCL reader takes MAX: the
//!   IR does not keep whether the file named one), and inputs outside their
//!   range (jFuzzyLogic warns and evaluates; bbfm clamps).
//!
//! C++ 6's and 7's MeanOfMaximum, the middle of the *first* maximal plateau
//! rather than the mean of every maximiser, comes with the tolerance
//! (`fuzzy::fuzzylite_defuzzify_within`). Checked against fuzzylite C++ 6.0
//! itself on every example engine (`tests/integration/fuzzylite_exports.rs`).
//!
//! Differences between fuzzylite C++ and pyfuzzylite 8 this module does not
//! model (the engine keeps pyfuzzylite's behaviour there): C++ Smallest/LargestOfMaximum and Bisector
//! compare with `Op::isGt`/`isLt` along the scan; C++ 6's WeightedAverage
//! sums every activation separately where pyfuzzylite 8 (and C++ 7) first
//! groups them per term with the aggregation; C++ `lock-previous` keeps the
//! last finite value only.

use crate::ir::{Antecedent, Controller, Fusion, Variable};

/// fuzzylite C++'s `fuzzylite::macheps`.
pub const FUZZYLITE_MACHEPS: f64 = 1e-6;

/// fuzzylite C++'s `IntegralDefuzzifier::_defaultResolution`.
pub const FUZZYLITE_RESOLUTION: usize = 100;

/// pyfuzzylite's `IntegralDefuzzifier.default_resolution`.
pub const PYFUZZYLITE_RESOLUTION: usize = super::fll::DEFAULT_RESOLUTION;

/// MATLAB's `NumSamplePoints` - 1: the output range in 100 steps, 101 points.
pub const MATLAB_STEPS: usize = 100;

/// jFuzzyLogic's `DefuzzifierContinuous.DEFAULT_NUMBER_OF_POINTS`.
pub const JFUZZYLOGIC_POINTS: usize = 1000;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    Fuzzylite,
    Pyfuzzylite,
    Matlab,
    Jfuzzylogic,
}

impl Profile {
    pub const ALL: [Profile; 4] = [
        Profile::Fuzzylite,
        Profile::Pyfuzzylite,
        Profile::Matlab,
        Profile::Jfuzzylogic,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Profile::Fuzzylite => "fuzzylite",
            Profile::Pyfuzzylite => "pyfuzzylite",
            Profile::Matlab => "matlab",
            Profile::Jfuzzylogic => "jfuzzylogic",
        }
    }

    pub fn from_name(name: &str) -> Option<Profile> {
        Profile::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// Sets the aggregate fusion's thresholds, tolerances, output sampling and
/// (MATLAB) defaults to `profile`'s conventions. Weighted outputs
/// (Takagi-Sugeno, Tsukamoto) have no grid and keep none.
pub fn apply(profile: Profile, controller: &mut Controller) {
    let Fusion::Aggregate { outputs, .. } = &mut controller.fusion else {
        return;
    };
    if profile == Profile::Fuzzylite {
        first_of_repeated_names(
            &controller.inputs,
            &controller.outputs,
            &mut controller.behaviours,
        );
    }
    for (setting, variable) in outputs.iter_mut().zip(&mut controller.outputs) {
        let (threshold, tolerance) = match profile {
            Profile::Fuzzylite => (Some(FUZZYLITE_MACHEPS), FUZZYLITE_MACHEPS),
            Profile::Pyfuzzylite | Profile::Matlab | Profile::Jfuzzylogic => (None, 0.0),
        };
        setting.activation_threshold = threshold;
        setting.tolerance = tolerance;
        if profile == Profile::Matlab {
            setting.default = Some(0.5 * (variable.min + variable.max));
        }
        if profile == Profile::Jfuzzylogic && setting.default.is_none() {
            setting.lock_previous = true;
        }
        if setting.defuzzifier.is_weighted() {
            continue;
        }
        let span = variable.max - variable.min;
        variable.left_ends = None;
        match profile {
            Profile::Fuzzylite | Profile::Pyfuzzylite => {
                let default = match profile {
                    Profile::Fuzzylite => FUZZYLITE_RESOLUTION,
                    _ => PYFUZZYLITE_RESOLUTION,
                };
                let cells = setting.resolution.unwrap_or(default);
                variable.midpoints = Some(cells);
                variable.step = Some(span / cells as f64);
            }
            Profile::Matlab => {
                variable.midpoints = None;
                variable.step = Some(span / MATLAB_STEPS as f64);
            }
            Profile::Jfuzzylogic => {
                variable.midpoints = None;
                variable.left_ends = Some(JFUZZYLOGIC_POINTS);
                variable.step = Some(span / JFUZZYLOGIC_POINTS as f64);
            }
        }
    }
}

/// Sets each output's universe to the one `universes` gives (jFuzzyLogic's
/// where it differs from the file's range: `fcl::jfuzzylogic_universes`),
/// before `apply` samples it.
pub fn apply_universes(controller: &mut Controller, universes: &[Option<(f64, f64)>]) {
    for (variable, universe) in controller.outputs.iter_mut().zip(universes) {
        if let Some((min, max)) = *universe {
            let cells = variable.grid_len().max(1) as f64;
            (variable.min, variable.max) = (min, max);
            if variable.step.is_some() {
                variable.step = Some((max - min) / cells);
            }
        }
    }
}

/// Points every rule's term at the first term of its name, as C++ reads a
/// repeated name.
fn first_of_repeated_names(
    inputs: &[Variable],
    outputs: &[Variable],
    behaviours: &mut [crate::ir::Behaviour],
) {
    let first = |variable: &Variable, term: usize| {
        let Some(name) = variable.terms.get(term).map(|t| &t.name) else {
            return term;
        };
        variable
            .terms
            .iter()
            .position(|t| &t.name == name)
            .unwrap_or(term)
    };
    fn visit(antecedent: &mut Antecedent, map: &mut dyn FnMut(bool, usize, usize) -> usize) {
        match antecedent {
            Antecedent::Is { input, term } => *term = map(false, *input, *term),
            Antecedent::OutputIs { output, term } => *term = map(true, *output, *term),
            Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => visit(inner, map),
            Antecedent::And(parts) | Antecedent::Or(parts) => {
                parts.iter_mut().for_each(|p| visit(p, map));
            }
        }
    }
    let mut map = |output: bool, variable: usize, term: usize| {
        let variables = if output { outputs } else { inputs };
        variables.get(variable).map_or(term, |v| first(v, term))
    };
    for rule in behaviours.iter_mut().flat_map(|b| b.rules.iter_mut()) {
        visit(&mut rule.antecedent, &mut map);
        for consequent in &mut rule.consequents {
            consequent.term = map(true, consequent.output, consequent.term);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Engine;

    /// One input, one output on [0, 1], one rule: `if x is high then y is up`.
    fn engine(profile: Profile, defuzzifier: &str, default: &str) -> Engine {
        let text = format!(
            "Engine: small\n\
             InputVariable: x\n  range: 0 1\n  term: high Ramp 0 1\n\
             OutputVariable: y\n  range: 0 1\n  defuzzifier: {defuzzifier}\n  default: {default}\n  \
             term: up Triangle 0 1 1\n\
             RuleBlock:\n  implication: Minimum\n  rule: if x is high then y is up\n"
        );
        let (mut controller, diagnostics) = crate::interchange::fll::import(&text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        apply(profile, &mut controller);
        Engine::new(crate::compile::compile(&controller))
    }

    fn decide(engine: &mut Engine, x: f64) -> f64 {
        engine.decide(&[x]).expect("decides")[0]
    }

    #[test]
    fn names_round_trip() {
        for profile in Profile::ALL {
            assert_eq!(Profile::from_name(profile.name()), Some(profile));
        }
        assert_eq!(Profile::from_name("octave"), None);
    }

    #[test]
    fn fuzzylite_samples_100_midpoints_and_pyfuzzylite_1000() {
        // Full strength: the triangle 0-1-1 is mu(x) = x. On n midpoints
        // x = (j + 1/2) / n, sum (j + 1/2)^2 = n^3/3 - n/12 and
        // sum (j + 1/2) = n^2/2, so the centroid is (n^3/3 - n/12) / (n^3/2).
        let centroid = |n: f64| (n * n * n / 3.0 - n / 12.0) / (n * n * n / 2.0);
        let mut fuzzylite = engine(Profile::Fuzzylite, "Centroid", "nan");
        let mut pyfuzzylite = engine(Profile::Pyfuzzylite, "Centroid", "nan");
        assert!((decide(&mut fuzzylite, 1.0) - centroid(100.0)).abs() < 1e-12);
        assert!((decide(&mut pyfuzzylite, 1.0) - centroid(1000.0)).abs() < 1e-12);
        // A resolution in the file wins over the profile's.
        let mut given = engine(Profile::Fuzzylite, "Centroid 10", "nan");
        assert!((decide(&mut given, 1.0) - centroid(10.0)).abs() < 1e-12);
    }

    #[test]
    fn fuzzylite_ignores_a_rule_below_its_macheps() {
        // x = 5e-7: the rule's degree is 5e-7, below 1e-6.
        let mut fuzzylite = engine(Profile::Fuzzylite, "Centroid", "0.25");
        let mut pyfuzzylite = engine(Profile::Pyfuzzylite, "Centroid", "0.25");
        assert_eq!(decide(&mut fuzzylite, 5e-7), 0.25);
        // pyfuzzylite clips the triangle at 5e-7: a flat set from 5e-7 on,
        // whose centroid is about (1 + 5e-7) / 2.
        let value = decide(&mut pyfuzzylite, 5e-7);
        assert!((value - 0.5).abs() < 1e-3, "{value}");
        // At 2e-6 both fire.
        assert!((decide(&mut fuzzylite, 2e-6) - 0.5).abs() < 1e-2);
    }

    #[test]
    fn fuzzylite_counts_memberships_within_macheps_of_the_maximum_as_maximal() {
        // Clipped at 0.5, mu(x) = min(x, 0.5) is maximal on the midpoints
        // from 0.5 up: 0.505 ... 0.995 (fuzzylite) and 0.5005 ... 0.9995
        // (pyfuzzylite), both with mean 0.75.
        let mut fuzzylite = engine(Profile::Fuzzylite, "MeanOfMaximum", "nan");
        assert!((decide(&mut fuzzylite, 0.5) - 0.75).abs() < 1e-12);
        let mut pyfuzzylite = engine(Profile::Pyfuzzylite, "MeanOfMaximum", "nan");
        assert!((decide(&mut pyfuzzylite, 0.5) - 0.75).abs() < 1e-12);
        // 5e-7 below the maximum is maximal within macheps, not exactly.
        let grid = [0.25, 0.75];
        let within = crate::fuzzy::fuzzylite_defuzzify_within(
            &grid,
            &[1.0 - 5e-7, 1.0],
            crate::fuzzy::Defuzzifier::MeanOfMaximum,
            FUZZYLITE_MACHEPS,
        );
        assert_eq!(within, 0.5);
        let exact = crate::fuzzy::fuzzylite_defuzzify(
            &grid,
            &[1.0 - 5e-7, 1.0],
            crate::fuzzy::Defuzzifier::MeanOfMaximum,
        );
        assert_eq!(exact, 0.75);
    }

    #[test]
    fn matlab_samples_101_points_with_both_ends_and_defaults_to_the_middle() {
        // Full strength: the triangle 0-1-1 on x = j / 100, j = 0..=100:
        // sum x^2 / sum x = (100 * 101 * 201 / 6 / 100^2) / (100 * 101 / 2 / 100) = 201 / 300.
        let mut matlab = engine(Profile::Matlab, "Centroid", "nan");
        assert!((decide(&mut matlab, 1.0) - 201.0 / 300.0).abs() < 1e-12);
        // Nothing fires at x = 0: the middle of [0, 1], whatever the file's default.
        assert_eq!(decide(&mut matlab, 0.0), 0.5);
        let mut pyfuzzylite = engine(Profile::Pyfuzzylite, "Centroid", "nan");
        assert!(decide(&mut pyfuzzylite, 0.0).is_nan());
    }

    #[test]
    fn jfuzzylogic_sums_1000_left_ends_and_keeps_the_last_value_without_a_default() {
        // Full strength: mu(x) = x on x = j / 1000, j = 0..999:
        // sum j^2 / (1000 sum j) = (999 * 1000 * 1999 / 6) / (1000 * 999 * 1000 / 2).
        let mut jfuzzylogic = engine(Profile::Jfuzzylogic, "Centroid", "nan");
        let expected = 1999.0 / 3000.0;
        assert!((decide(&mut jfuzzylogic, 1.0) - expected).abs() < 1e-12);
        // Nothing fires at x = 0: the last value, as jFuzzyLogic keeps it.
        assert!((decide(&mut jfuzzylogic, 0.0) - expected).abs() < 1e-12);
        // With a default, the default.
        let mut with_default = engine(Profile::Jfuzzylogic, "Centroid", "0.25");
        assert_eq!(decide(&mut with_default, 0.0), 0.25);
    }
}
