//! The blend fusion's settings: context meta-rules, how the behaviours'
//! sets are combined, and how a set becomes one value.
//!
//! Weights: w_b = 0 for a behaviour below its threshold, else the truth of its
//! context (1 without one). Per output, with mu_b the behaviour's aggregated
//! set on the grid y_0 < ... < y_{n-1}:
//! - `Combine::Sets` (Figure 4b, combine then defuzzify): the combined set is
//!   mu(y_j) = max_b min(w_b, mu_b(y_j)), and the output is its defuzzified value.
//! - `Combine::Values` (Figure 4a, defuzzify then combine): v_b is the
//!   defuzzified value of mu_b for each b with w_b > 0 and mu_b not all zero;
//!   the output is sum(w_b v_b) / sum(w_b) over those b.
//!
//! When nothing fires (every weighted set is zero) the output is the grid
//! point nearest to 0: stop, go straight.

use super::{Antecedent, Span};
use serde::{Deserialize, Serialize};

/// An alternative fusion of a file, selected by name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedFusion {
    pub name: String,
    pub fusion: super::Fusion,
    #[serde(skip)]
    pub span: Span,
}

/// `context BEHAVIOUR if CONDITION`: the behaviour's weight is the truth of
/// the condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Context {
    pub behaviour: usize,
    pub condition: Antecedent,
    #[serde(skip)]
    pub span: Span,
}
