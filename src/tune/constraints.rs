//! What tuning keeps of the original controller, beyond what `check`
//! rejects: the order of every input's terms along its universe, and the
//! coverage of every input's partition. Outputs are not ordered: their
//! terms are consequents, and in a lexicographic controller many are
//! permissions ("u at most 0.3", "any left turn") whose extents may cross
//! one another legitimately; `check` still rejects a malformed shape.
//!
//! - **Order**: each term is placed at its centre (a Gaussian's centre, a
//!   sigmoid's inflection, a triangle's peak, the middle of a trapezoid's or
//!   a shoulder's plateau; for other shapes the middle of the samples where
//!   it is highest). Terms sorted by their centres in the original keep that
//!   order in a candidate (N < M < F stays so; terms at one place may move
//!   either way).
//! - **Coverage**: the least, over `COVERAGE_SAMPLES` points of an input's
//!   universe, of the best term's degree there. A candidate keeps at least
//!   the file's `keep coverage D`, or else the original's own coverage.
//!
//! A candidate that breaks either is infeasible: the tuner does not simulate
//! it and scores it by how far it is from feasible (`Violation::amount`).

use crate::ir::{Controller, Variable};
use crate::membership::Shape;

/// Points per input universe at which coverage is measured.
pub const COVERAGE_SAMPLES: usize = 1001;

/// What a candidate must keep.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// Per input: its term indices in the order of
    /// their centres in the original, and whether each neighbour pair was
    /// strictly ordered.
    orders: Vec<(Vec<usize>, Vec<bool>)>,
    /// Per input: the least coverage a candidate keeps.
    pub coverage: Vec<f64>,
}

/// Why a candidate is infeasible, and by how much.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    pub reasons: Vec<String>,
    /// The sum of the distances (in universe units and degrees) to feasibility.
    pub amount: f64,
}

impl Constraints {
    pub fn of(original: &Controller) -> Constraints {
        let orders = variables(original)
            .map(|v| {
                let centres: Vec<f64> = v.terms.iter().map(|t| centre(v, &t.shape)).collect();
                let mut order: Vec<usize> = (0..centres.len()).collect();
                order.sort_by(|&a, &b| centres[a].total_cmp(&centres[b]));
                let strict = order
                    .windows(2)
                    .map(|w| centres[w[0]] < centres[w[1]])
                    .collect();
                (order, strict)
            })
            .collect();
        let coverage = original
            .inputs
            .iter()
            .map(|v| original.tuning.keep_coverage.unwrap_or_else(|| coverage(v)))
            .collect();
        Constraints { orders, coverage }
    }

    /// `None` when `candidate` (the original with other parameter values)
    /// keeps every constraint.
    pub fn violation(&self, candidate: &Controller) -> Option<Violation> {
        let mut reasons = Vec::new();
        let mut amount = 0.0;
        for (v, (order, strict)) in variables(candidate).zip(&self.orders) {
            for (pair, &strict) in order.windows(2).zip(strict) {
                let (a, b) = (&v.terms[pair[0]], &v.terms[pair[1]]);
                let (ca, cb) = (centre(v, &a.shape), centre(v, &b.shape));
                if ca > cb || (strict && ca == cb) {
                    reasons.push(format!(
                        "`{}` of `{}` lies at {ca:.4}, not left of `{}` at {cb:.4}",
                        a.name, v.name, b.name
                    ));
                    amount += (ca - cb).abs() / (v.max - v.min).max(f64::MIN_POSITIVE) + 1e-3;
                }
            }
        }
        for (v, &least) in candidate.inputs.iter().zip(&self.coverage) {
            let kept = coverage(v);
            if kept < least - 1e-9 {
                reasons.push(format!(
                    "`{}` is covered to {kept:.3} only, less than {least:.3}",
                    v.name
                ));
                amount += least - kept;
            }
        }
        (!reasons.is_empty()).then_some(Violation { reasons, amount })
    }
}

fn variables(c: &Controller) -> impl Iterator<Item = &Variable> {
    c.inputs.iter()
}

/// Where a term lies along its variable's universe.
pub fn centre(variable: &Variable, shape: &Shape) -> f64 {
    match *shape {
        Shape::Gaussian { center, .. }
        | Shape::Bell { center, .. }
        | Shape::Cosine { center, .. }
        | Shape::Spike { center, .. } => center,
        Shape::Sigmoid { inflection, .. } => inflection,
        Shape::Triangle { b, .. } => b,
        Shape::Trapezoid { b, c, .. } => 0.5 * (b + c),
        Shape::Singleton { at } => at,
        Shape::ZShape { start, end }
        | Shape::SShape { start, end }
        | Shape::Ramp { start, end } => 0.5 * (start + end),
        Shape::GaussianProduct {
            center_a, center_b, ..
        } => 0.5 * (center_a + center_b),
        ref other => highest(variable, other),
    }
}

/// The middle of the samples where `shape` is highest over the universe.
fn highest(variable: &Variable, shape: &Shape) -> f64 {
    let points = sample_points(variable);
    let degrees: Vec<f64> = points.iter().map(|&x| shape.membership(x)).collect();
    let top = degrees.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let at_top: Vec<f64> = points
        .iter()
        .zip(&degrees)
        .filter(|(_, d)| **d >= top - 1e-9)
        .map(|(x, _)| *x)
        .collect();
    match (at_top.first(), at_top.last()) {
        (Some(a), Some(b)) => 0.5 * (a + b),
        _ => 0.5 * (variable.min + variable.max),
    }
}

fn sample_points(variable: &Variable) -> Vec<f64> {
    (0..COVERAGE_SAMPLES)
        .map(|k| {
            variable.min + (variable.max - variable.min) * k as f64 / (COVERAGE_SAMPLES - 1) as f64
        })
        .collect()
}

/// The least, over the universe's samples, of the best term's degree.
pub fn coverage(variable: &Variable) -> f64 {
    sample_points(variable)
        .iter()
        .map(|&x| {
            variable
                .terms
                .iter()
                .map(|t| t.shape.membership(x))
                .fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn controller(text: &str) -> Controller {
        let (file, errors) = crate::syntax::parse(text);
        assert!(errors.is_empty(), "{errors:#?}");
        crate::ir::lower(&file).0
    }

    fn with(n: f64, m: f64, f: f64) -> String {
        format!(
            "input d in [0, 4] {{ N = sigmoid(-10, {n})  M = gaussian({m}, 0.3)  F = sigmoid(10, {f}) }}"
        )
    }

    #[test]
    fn the_original_is_feasible_and_keeps_its_own_coverage() {
        let original = controller(&with(0.7, 1.05, 1.4));
        let constraints = Constraints::of(&original);
        assert_eq!(constraints.violation(&original), None);
        let c = constraints.coverage[0];
        assert!((0.4..0.6).contains(&c), "{c}");
    }

    #[test]
    fn terms_out_of_order_or_a_gap_are_infeasible() {
        let constraints = Constraints::of(&controller(&with(0.7, 1.05, 1.4)));
        let swapped = constraints
            .violation(&controller(&with(1.2, 1.05, 1.4)))
            .expect("N right of M");
        assert!(swapped.reasons[0].contains("`N` of `d`"), "{swapped:?}");
        let gap = constraints
            .violation(&controller(&with(0.3, 1.05, 2.5)))
            .expect("a gap between the terms");
        assert!(gap.reasons.iter().any(|r| r.contains("covered")), "{gap:?}");
        assert!(gap.amount > 0.0);
    }

    #[test]
    fn a_declared_coverage_replaces_the_original_one() {
        let text = format!("keep coverage 0.2\n{}", with(0.7, 1.05, 1.4));
        let constraints = Constraints::of(&controller(&text));
        assert_eq!(constraints.coverage, [0.2]);
    }
}
