//! Stage 3: checks on the IR that names alone cannot catch: numbers in range,
//! shapes well formed, grids of a sane size. Returns every problem, in order.
//!
//! Name resolution errors come from `ir::lower`; this stage assumes the IR is
//! structurally whole and only judges its values.

use crate::diagnostic::{Diagnostic, MAX_GRID_POINTS, Problem};
use crate::ir::{Controller, Fusion, Term, Variable};
use crate::membership::Shape;

mod weighted;

/// Every value problem of the controller.
/// What a file lacks to be a controller: an output, or a behaviour with a
/// rule; `None` for a controller.
pub fn not_a_controller(controller: &Controller) -> Option<&'static str> {
    if controller.outputs.is_empty() {
        Some("no output")
    } else if controller.behaviours.iter().all(|b| b.rules.is_empty()) {
        Some("no behaviour with a rule")
    } else {
        None
    }
}

pub fn check(controller: &Controller) -> Vec<Diagnostic> {
    let mut diagnostics = Vec::new();

    for variable in &controller.inputs {
        check_variable(variable, false, &mut diagnostics);
    }
    for (o, variable) in controller.outputs.iter().enumerate() {
        let weighted = match &controller.fusion {
            Fusion::Aggregate { outputs, .. } => {
                outputs.get(o).is_some_and(|s| s.defuzzifier.is_weighted())
            }
            _ => false,
        };
        check_variable(variable, weighted, &mut diagnostics);
    }
    // Every output term is sampled on its grid: bound the tables' memory.
    let samples: f64 = controller
        .outputs
        .iter()
        .filter_map(|v| {
            grid_points(v)
                .filter(|p| *p <= MAX_GRID_POINTS as f64)
                .map(|p| v.terms.len() as f64 * p)
        })
        .sum();
    if samples > MAX_SAMPLES as f64
        && let Some(widest) = controller.outputs.iter().max_by(|a, b| {
            grid_points(a)
                .unwrap_or(0.0)
                .total_cmp(&grid_points(b).unwrap_or(0.0))
        })
    {
        diagnostics.push(
            Problem::TooLarge {
                what: "sampled output memberships (terms x grid points)".into(),
                limit: MAX_SAMPLES,
            }
            .at(widest.step_span),
        );
    }
    for behaviour in &controller.behaviours {
        if behaviour.threshold.is_finite() && !(0.0..=1.0).contains(&behaviour.threshold) {
            diagnostics.push(
                Problem::OutOfUnitRange {
                    setting: "threshold",
                    value: behaviour.threshold,
                }
                .at(behaviour.threshold_span),
            );
        }
        for rule in &behaviour.rules {
            if rule.weight.is_finite() && !(0.0..=1.0).contains(&rule.weight) {
                diagnostics.push(
                    Problem::OutOfUnitRange {
                        setting: "weight",
                        value: rule.weight,
                    }
                    .at(rule.weight_span),
                );
            }
        }
    }
    check_tuning(controller, &mut diagnostics);
    weighted::check(controller, &mut diagnostics);
    let fusions = std::iter::once(&controller.fusion)
        .chain(controller.alternatives.iter().map(|a| &a.fusion));
    for fusion in fusions {
        if let Fusion::Lexicographic {
            tolerance,
            tolerance_span,
            ..
        } = fusion
            && tolerance.is_finite()
            && !(0.0..=1.0).contains(tolerance)
        {
            diagnostics.push(
                Problem::OutOfUnitRange {
                    setting: "tolerance",
                    value: *tolerance,
                }
                .at(*tolerance_span),
            );
        }
    }
    diagnostics
}

/// Every parameter's range is a range and holds its value; a declared
/// coverage to keep is a degree.
fn check_tuning(controller: &Controller, diagnostics: &mut Vec<Diagnostic>) {
    for parameter in &controller.tuning.parameters {
        let (name, value, min, max) = (
            parameter.name.clone(),
            parameter.value,
            parameter.min,
            parameter.max,
        );
        if min >= max {
            diagnostics
                .push(Problem::EmptyParameterRange { name, min, max }.at(parameter.range_span));
        } else if !(min..=max).contains(&value) {
            diagnostics.push(
                Problem::ParameterOutOfRange {
                    name,
                    value,
                    min,
                    max,
                }
                .at(parameter.value_span)
                .with_note(parameter.range_span, "the range"),
            );
        }
    }
    if let Some(degree) = controller.tuning.keep_coverage
        && !(0.0..=1.0).contains(&degree)
    {
        diagnostics.push(
            Problem::OutOfUnitRange {
                setting: "keep coverage",
                value: degree,
            }
            .at(controller.tuning.keep_coverage_span),
        );
    }
}

/// A `weighted` output (Takagi-Sugeno, Tsukamoto) has no grid: its range
/// may be one point (fuzzylite's examples write `range: 0 0`).
fn check_variable(variable: &Variable, weighted: bool, diagnostics: &mut Vec<Diagnostic>) {
    let finite = variable.min.is_finite() && variable.max.is_finite();
    let empty = variable.min > variable.max || (variable.min == variable.max && !weighted);
    if finite && empty {
        diagnostics.push(
            Problem::EmptyUniverse {
                min: variable.min,
                max: variable.max,
            }
            .at(variable.universe_span),
        );
    }
    if let Some(step) = variable.step.filter(|s| s.is_finite()) {
        if step <= 0.0 {
            diagnostics.push(Problem::StepNotPositive { step }.at(variable.step_span));
        } else if let Some(points) = grid_points(variable)
            && points > MAX_GRID_POINTS as f64
        {
            diagnostics.push(Problem::TooManyPoints { points }.at(variable.step_span));
        }
    }
    for term in &variable.terms {
        if let Some(problem) = shape_problem(term) {
            // Point at the one parameter at fault where there is one.
            let parameter = match problem {
                Problem::SigmaNotPositive { .. } => term.param_spans.get(1),
                Problem::ZeroSlope => term.param_spans.first(),
                Problem::OutOfUnitRange { value, .. } => term
                    .param_spans
                    .iter()
                    .zip(term.shape.parameters())
                    .skip(1)
                    .step_by(2)
                    .find(|(_, y)| *y == value)
                    .map(|(span, _)| span),
                _ => None,
            };
            diagnostics.push(problem.at(parameter.copied().unwrap_or(term.args_span)));
        }
    }
}

/// At most this many sampled output memberships in all (8 bytes each).
pub const MAX_SAMPLES: usize = 20_000_000;

/// The number of grid points of an output, as `Variable::grid_len` counts
/// them but in floating point (no overflow for absurd universes).
fn grid_points(variable: &Variable) -> Option<f64> {
    let step = variable.step.filter(|s| s.is_finite() && *s > 0.0)?;
    let span = variable.max / step - variable.min / step;
    (variable.min.is_finite() && variable.max.is_finite() && span > 0.0)
        .then(|| (span + 1e-9).floor() + 1.0)
}

/// A discrete term's points must run left to right with degrees in [0, 1].
fn discrete_problem(points: &[(f64, f64)]) -> Option<Problem> {
    if points.windows(2).any(|w| w[0].0 > w[1].0) {
        return Some(Problem::ParametersOutOfOrder {
            shape: "discrete",
            order: "x1 <= x2 <= ...",
        });
    }
    points
        .iter()
        .find(|(_, y)| !(0.0..=1.0).contains(y))
        .map(|&(_, y)| Problem::OutOfUnitRange {
            setting: "y",
            value: y,
        })
}

/// What is wrong with a term's parameters, if anything.
fn shape_problem(term: &Term) -> Option<Problem> {
    if term.shape.parameters().iter().any(|p| !p.is_finite()) {
        return None; // Already reported where the number was written.
    }
    let out_of_order = |shape, order| Some(Problem::ParametersOutOfOrder { shape, order });
    match term.shape {
        Shape::Discrete { ref points } => discrete_problem(points),
        Shape::Gaussian { sigma, .. } if sigma <= 0.0 => Some(Problem::SigmaNotPositive { sigma }),
        Shape::Sigmoid { slope: 0.0, .. } => Some(Problem::ZeroSlope),
        Shape::Triangle { a, b, c } if !(a <= b && b <= c && a < c) => {
            out_of_order("triangle", "a <= b <= c and a < c")
        }
        Shape::Trapezoid { a, b, c, d } if !(a <= b && b <= c && c <= d && a < d) => {
            out_of_order("trapezoid", "a <= b <= c <= d and a < d")
        }
        Shape::ZShape { start, end } if start >= end => out_of_order("zshape", "start < end"),
        Shape::SShape { start, end } if start >= end => out_of_order("sshape", "start < end"),
        // A zero radius divides by zero (NaN at the one point).
        Shape::SemiEllipse { start, end } if start == end => {
            out_of_order("semi_ellipse", "start != end")
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn codes(text: &str) -> Vec<&'static str> {
        let (file, syntax) = crate::syntax::parse(text);
        assert!(syntax.is_empty(), "{syntax:#?}");
        let (controller, names) = crate::ir::lower(&file);
        assert!(names.is_empty(), "{names:#?}");
        check(&controller).iter().map(|d| d.code).collect()
    }

    #[test]
    fn a_file_without_output_or_rule_is_not_a_controller() {
        let lowered = |text: &str| crate::ir::lower(&crate::syntax::parse(text).0).0;
        let no_output = lowered("input x in [0, 1] { A = triangle(0, 0, 1) }");
        assert_eq!(not_a_controller(&no_output), Some("no output"));
        let no_rule = lowered("output u in [0, 1] step 0.5 { S = triangle(0, 0, 1) }");
        assert_eq!(not_a_controller(&no_rule), Some("no behaviour with a rule"));
    }

    #[test]
    fn discrete_points_run_left_to_right_with_degrees_in_the_unit_interval() {
        let output =
            |points: &str| format!("output u in [0, 1] step 0.5 {{ D = discrete({points}) }}");
        assert!(codes(&output("0, 0, 0.5, 1, 0.5, 0.2, 1, 0")).is_empty());
        assert_eq!(codes(&output("0, 0, 1, 1.5")), ["E0208"]);
        assert_eq!(codes(&output("1, 0, 0, 1")), ["E0204"]);
    }

    #[test]
    fn accepts_good_values() {
        assert!(
            codes(
                "output u in [0, 1] step 0.5 { S = triangle(0, 0, 1)  T = trapezoid(0, 1, 1, 1) }"
            )
            .is_empty()
        );
    }

    #[test]
    fn rejects_bad_shapes_universes_and_steps() {
        assert_eq!(
            codes("input x in [1, 1] { A = gaussian(0, 0) }"),
            vec!["E0205", "E0202"]
        );
        assert_eq!(
            codes("output u in [0, 1] step -1 { A = sigmoid(0, 1) }"),
            vec!["E0206", "E0203"]
        );
        assert_eq!(
            codes("output u in [0, 1] step 1e-7 { A = triangle(1, 0, 2) }"),
            vec!["E0207", "E0204"]
        );
        assert_eq!(
            codes(
                "input x in [0, 1] { A = zshape(1, 0)  B = sshape(1, 1)  C = trapezoid(0, 2, 1, 3) }"
            ),
            vec!["E0204"; 3]
        );
    }

    #[test]
    fn rejects_settings_outside_unit_range() {
        let text = "input x in [0, 1] { A = sigmoid(1, 0) }
output u in [0, 1] step 0.5 { S = gaussian(0, 1) }
behaviour b { threshold 1.5  rule if x is A then u is S with 2 }
fusion lexicographic { priority b  tolerance -0.1  tiebreak u largest }";
        assert_eq!(codes(text), vec!["E0208"; 3]);
    }
}
