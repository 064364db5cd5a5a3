//! The blend fusion on situations whose answers are worked out by hand.

use super::nearest_zero;
use crate::engine::{Engine, defuzzify};
use crate::fuzzy::Defuzzifier;
use crate::source::SourceFile;

/// The paper's introduction in miniature: an obstacle straight ahead makes
/// obstacle avoidance turn right, a target on the left makes goal reaching
/// turn left. Triangles on a 0.5 grid, so every set is a spike: Right is 1 at
/// -1.5 only, Left at +1.5 only.
const INTRO: &str = "
input d_f in [0, 4] { N = triangle(-1, 0, 1)  F = triangle(0.5, 4, 7.5) }
input alpha in [-pi, pi] { R = triangle(-1.6, -0.8, 0)  L = triangle(0, 0.8, 1.6) }
output omega in [-2, 2] step 0.5 { Right = triangle(-2, -1.5, -1)  Left = triangle(1, 1.5, 2) }
behaviour obstacle_avoidance { threshold 0.1  rule 1: if d_f is N then omega is Right }
behaviour goal_reaching {
  rule 1: if alpha is L then omega is Left
  rule 2: if alpha is R then omega is Right
}
fusion lexicographic { priority obstacle_avoidance > goal_reaching  tolerance 0  tiebreak omega smallest_magnitude }
fusion sets: blend { combine sets  defuzzify omega centroid }
fusion values: blend { combine values }
fusion cdb: blend {
  context obstacle_avoidance if d_f is N
  context goal_reaching if not d_f is N
}
";

/// The engine's decision under `fusion` (None: the default), checked
/// against the plain evaluator.
fn omega(fusion: Option<&str>, d_f: f64, alpha: f64) -> f64 {
    let (mut controller, _) = crate::frontend::build(&SourceFile::new("intro", INTRO))
        .unwrap_or_else(|d| panic!("{d:#?}"));
    if let Some(name) = fusion {
        controller.select_fusion(name).expect("a named fusion");
    }
    let mut engine = Engine::new(crate::compile::compile(&controller));
    let value = engine.decide(&[d_f, alpha]).expect("valid")[0];
    let plain = crate::reference::decide(&controller, &[d_f, alpha]).expect("valid")[0];
    assert_eq!(
        value, plain,
        "engine and reference disagree under {fusion:?}"
    );
    value
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn combining_then_defuzzifying_drives_between_two_opposite_turns() {
    // d_f = 0.2: N = 0.8, so obstacle avoidance's set is 0.8 at -1.5; alpha =
    // 0.64: L = 0.8, goal reaching's set is 0.8 at +1.5. Centroid of the union:
    // (-1.5 * 0.8 + 1.5 * 0.8) / 1.6 = 0, straight into the obstacle: the
    // paper's argument against defuzzification.
    assert!(close(omega(Some("sets"), 0.2, 0.64), 0.0));
    // Defuzzify each (-1.5 and +1.5), then the mean with weights 1 and 1: 0 too.
    assert!(close(omega(Some("values"), 0.2, 0.64), 0.0));
    // Lexicographic fusion keeps obstacle avoidance's maximiser: turn right.
    assert_eq!(omega(None, 0.2, 0.64), -1.5);
}

#[test]
fn contexts_weight_the_behaviours() {
    // Weights 0.8 (d_f is N) and 0.2 (not N): the combined set is 0.8 at -1.5
    // and min(0.2, 0.8) = 0.2 at +1.5; centroid (-1.2 + 0.3) / 1.0 = -0.9.
    assert!(close(omega(Some("cdb"), 0.2, 0.64), -0.9));
}

#[test]
fn a_behaviour_below_its_threshold_weighs_nothing() {
    // d_f = 0.95: N = 0.05, below obstacle avoidance's threshold 0.1, so only
    // goal reaching's Left spike is left: +1.5 under every blend.
    for fusion in ["sets", "values", "cdb"] {
        assert!(close(omega(Some(fusion), 0.95, 0.64), 1.5), "{fusion}");
    }
}

#[test]
fn when_nothing_fires_the_output_is_the_grid_point_nearest_zero() {
    // d_f = 2 (N = 0) and alpha = 0 (L = R = 0): every set is zero.
    let (controller, _) = crate::frontend::build(&SourceFile::new("intro", INTRO))
        .unwrap_or_else(|d| panic!("{d:#?}"));
    for fusion in ["sets", "values", "cdb"] {
        assert_eq!(omega(Some(fusion), 2.0, 0.0), 0.0, "{fusion}");
        let mut c = controller.clone();
        c.select_fusion(fusion).expect("named");
        let mut engine = Engine::new(crate::compile::compile(&c));
        let trace = engine.decide_traced(&[2.0, 0.0]).expect("valid");
        let blend = trace.outputs[0].blend.as_ref().expect("a blend trace");
        assert!(blend.nothing_fired, "{fusion}");
        assert!(!engine.narrowed_any(0) && !engine.narrowed_any(1));
    }
}

#[test]
fn narrowed_any_reports_the_behaviours_that_contributed() {
    let (mut controller, _) = crate::frontend::build(&SourceFile::new("intro", INTRO))
        .unwrap_or_else(|d| panic!("{d:#?}"));
    controller.select_fusion("cdb").expect("named");
    let mut engine = Engine::new(crate::compile::compile(&controller));
    engine.decide(&[0.2, 0.64]).expect("valid");
    assert!(engine.narrowed_any(0) && engine.narrowed_any(1));
    // Below its threshold obstacle avoidance does not contribute.
    engine.decide(&[0.95, 0.64]).expect("valid");
    assert!(!engine.narrowed_any(0) && engine.narrowed_any(1));
}

#[test]
fn the_trace_explains_weights_values_and_the_combined_set() {
    let (mut controller, _) = crate::frontend::build(&SourceFile::new("intro", INTRO))
        .unwrap_or_else(|d| panic!("{d:#?}"));
    controller.select_fusion("values").expect("named");
    let mut engine = Engine::new(crate::compile::compile(&controller));
    let trace = engine.decide_traced(&[0.2, 0.64]).expect("valid");
    let blend = trace.outputs[0].blend.as_ref().expect("a blend trace");
    let values: Vec<f64> = blend.shares.iter().filter_map(|s| s.value).collect();
    assert!(values.len() == 2 && close(values[0], -1.5) && close(values[1], 1.5));
    assert!(blend.combined.is_none() && trace.outputs[0].stages.is_empty());
    controller.select_fusion("cdb").expect("named");
    let mut engine = Engine::new(crate::compile::compile(&controller));
    let trace = engine.decide_traced(&[0.2, 0.64]).expect("valid");
    let blend = trace.outputs[0].blend.as_ref().expect("a blend trace");
    let weights: Vec<f64> = blend.shares.iter().map(|s| s.weight).collect();
    assert!(close(weights[0], 0.8) && close(weights[1], 0.2));
    let combined = blend.combined.as_ref().expect("combine sets");
    assert!(close(combined[1], 0.8) && close(combined[7], 0.2));
}

#[test]
fn every_defuzzifier_follows_its_formula() {
    let grid = [0.0, 1.0, 2.0, 3.0, 4.0];
    let mu = [0.0, 0.5, 1.0, 1.0, 0.0];
    let at = |method| defuzzify(&grid, &mu, method).expect("non-zero");
    // (1 * 0.5 + 2 + 3) / 2.5
    assert!(close(at(Defuzzifier::Centroid), 2.2));
    // Mass 2.5, half 1.25: cumulative 0, 0.5, 1.5 first reaches it at y = 2.
    assert_eq!(at(Defuzzifier::Bisector), 2.0);
    assert_eq!(at(Defuzzifier::MeanOfMaximum), 2.5);
    assert_eq!(at(Defuzzifier::SmallestOfMaximum), 2.0);
    assert_eq!(at(Defuzzifier::LargestOfMaximum), 3.0);
    assert_eq!(defuzzify(&grid, &[0.0; 5], Defuzzifier::Centroid), None);
}

#[test]
fn the_nearest_grid_point_to_zero_prefers_the_smaller_on_a_tie() {
    assert_eq!(nearest_zero(&[-1.0, 1.0, 2.0]), 0);
    assert_eq!(nearest_zero(&[0.5, 1.0]), 0);
    assert_eq!(nearest_zero(&[-2.0, -1.0]), 1);
}
