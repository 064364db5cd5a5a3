//! The aggregate fusion: a plain fuzzylite engine. Every rule of every
//! behaviour (rule block) adds `implication(strength, term)` to its output's
//! set with the output's aggregation s-norm, starting from 0; the set is
//! sampled at the output's grid (fuzzylite's midpoints) and defuzzified with
//! fuzzylite's formulas (`fuzzy::fuzzylite_defuzzify`). When nothing fires the
//! value is NaN, then the previous value (`lock_previous`), then `default`;
//! `lock_range` clamps the result to the universe.
//!
//! A weighted output (Takagi-Sugeno or Tsukamoto: `WeightedAverage`,
//! `WeightedSum`) has no set and no grid. Each term `i` some rule concludes
//! on gets the degree `w_i`, its rules' strengths folded with the output's
//! s-norm in rule order (`Aggregated.grouped_terms`), and the value
//! `z_i = tsukamoto_i(w_i)` for a Tsukamoto output, else `z_i = mu_i(w_i)`
//! (a `Constant`'s value, a `Linear`'s `c . v + k` on the inputs); then
//! `WeightedAverage = sum w_i z_i / sum w_i` and `WeightedSum = (sum w_i z_i
//! / sum w_i) * sum w_i`, NaN without terms (pyfuzzylite 8,
//! `fuzzylite/defuzzifier.py`). The same degree is what a rule's condition
//! `OUTPUT is TERM` reads: the degree so far, from the rules before it.

use crate::fuzzy::{Defuzzifier, Hedge, SNorm, WeightedType};
use serde::{Deserialize, Serialize};

/// `then OUTPUT is HEDGE TERM` in an imported rule: the hedge applies to
/// the rule's degree for conclusion `consequent` and, as pyfuzzylite keeps
/// the hedged degree (`Consequent.modify`), for the conclusions after it in
/// the same rule. Several hedges of one conclusion come in the order they
/// apply (right to left as written).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct HedgedConclusion {
    pub behaviour: usize,
    pub rule: usize,
    pub consequent: usize,
    pub hedge: Hedge,
}

/// How one output of an aggregate fusion is aggregated and defuzzified.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct AggregateOutput {
    /// The s-norm of the set, and the one that folds a term's degrees (a
    /// weighted output's `none` is fuzzylite's fallback, UnboundedSum).
    pub aggregation: SNorm,
    pub defuzzifier: Defuzzifier,
    /// How a weighted defuzzifier evaluates the terms (unused otherwise).
    #[serde(default, skip_serializing_if = "WeightedType::is_automatic")]
    pub weighted: WeightedType,
    /// `None`: every rule adds its activated term, even at degree 0
    /// (pyfuzzylite 8). `Some(t)`: only a rule whose degree d is above 0 by
    /// t or more (fuzzylite C++: `Op::isGt(d, 0)` with `macheps`); an output
    /// no rule reaches is then empty, NaN before `default`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub activation_threshold: Option<f64>,
    /// Memberships within this of the maximum count as maximal in the
    /// maximum defuzzifiers (fuzzylite C++: `Op::isEq` with `macheps`); 0 is
    /// pyfuzzylite's exact comparison.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub tolerance: f64,
    /// The integration resolution the file gave (`Centroid 200`); `None`
    /// leaves it to the convention (`interchange::profile`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resolution: Option<usize>,
    /// The value when the defuzzified set is empty; `None` leaves NaN.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default: Option<f64>,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub lock_previous: bool,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub lock_range: bool,
}

fn is_zero(value: &f64) -> bool {
    *value == 0.0
}

impl AggregateOutput {
    /// Whether a rule of degree `degree` adds its activated term.
    pub fn triggers(&self, degree: f64) -> bool {
        match self.activation_threshold {
            None => true,
            // isGt(d, 0) is d > 0 and not |d - 0| < t.
            Some(t) => degree > 0.0 && degree >= t,
        }
    }
}
