//! Inference and fusion on small rule bases whose answers are worked out by hand.

use super::*;
use crate::source::SourceFile;

fn engine(text: &str) -> (crate::ir::Controller, Engine) {
    let (controller, tables) = crate::frontend::build(&SourceFile::new("test", text))
        .unwrap_or_else(|d| {
            panic!(
                "{}",
                crate::render::render(&SourceFile::new("test", text), &d)
            )
        });
    (controller, Engine::new(tables))
}

/// One input x in [0, 1] with terms Lo and Hi (triangles), output y on [0, 1]
/// step 0.1 with a centred triangle C, a left one Left and a right one Right.
fn base(behaviours: &str, fusion: &str) -> String {
    format!(
        "input x in [0, 1] {{ Lo = triangle(-1, 0, 1)  Hi = triangle(0, 1, 2) }}
output y in [0, 1] step 0.1 {{ C = triangle(0, 0.5, 1)  Left = triangle(-0.5, 0, 0.5)  Right = triangle(0.5, 1, 1.5) }}
{behaviours}
fusion lexicographic {{ {fusion} }}"
    )
}

fn decide(text: &str, x: f64) -> f64 {
    let (controller, mut engine) = engine(text);
    let value = engine.decide(&[x]).expect("valid input")[0];
    let plain = crate::reference::decide(&controller, &[x]).expect("valid input")[0];
    assert_eq!(value, plain, "compiled and plain evaluators disagree");
    value
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn a_fully_firing_rule_pins_the_peak() {
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }",
        "priority a  tiebreak y largest",
    );
    // x = 1: Hi = 1, the clipped set is C itself, whose only maximiser is 0.5.
    assert!(close(decide(&text, 1.0), 0.5));
}

#[test]
fn clipping_makes_a_plateau_and_each_tiebreak_picks_from_it() {
    // x = 0.5: Hi = 0.5, so min(0.5, C) is 0.5 wherever C >= 0.5: y in [0.25, 0.75],
    // grid points 0.3 .. 0.7.
    let rules = "behaviour a { table (x) => (y) { Hi => C } }";
    let pick = |tiebreak: &str| {
        decide(
            &base(rules, &format!("priority a  tiebreak y {tiebreak}")),
            0.5,
        )
    };
    assert!(close(pick("largest"), 0.7));
    assert!(close(pick("smallest"), 0.3));
    assert!(close(pick("middle"), 0.5));
    assert!(close(pick("smallest_magnitude"), 0.3));
}

#[test]
fn a_lower_priority_behaviour_chooses_within_the_plateau() {
    // a's plateau is 0.3 .. 0.7; b (Right, fully firing) grows with y there, so b picks 0.7
    // even under the `smallest` tie-break.
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }
         behaviour b { table (x) => (y) { - => Right } }",
        "priority a > b  tiebreak y smallest",
    );
    assert!(close(decide(&text, 0.5), 0.7));
    let (_, mut e) = engine(&text);
    let trace = e.decide_traced(&[0.5]).expect("valid");
    let stages = &trace.outputs[0].stages;
    assert!(stages[0].narrowed() && stages[1].narrowed());
    assert_eq!(stages[0].remaining_points, 5);
    assert_eq!(stages[1].remaining_points, 1);
}

#[test]
fn an_inactive_top_behaviour_leaves_the_set_unchanged() {
    // a fires at 0.5, below its threshold 0.6: b alone decides, and b pins Right's peak 1.0.
    let text = base(
        "behaviour a { threshold 0.6  table (x) => (y) { Hi => Left } }
         behaviour b { table (x) => (y) { - => Right } }",
        "priority a > b  tiebreak y smallest",
    );
    assert!(close(decide(&text, 0.5), 1.0));
    let (_, mut e) = engine(&text);
    let trace = e.decide_traced(&[0.5]).expect("valid");
    assert!(!trace.behaviours[0].active);
    assert_eq!(
        trace.outputs[0].stages[0].outcome,
        StageOutcome::NotTakingPart
    );
    // At the threshold exactly, a is active and pins Left's plateau (0 .. 0.2 at H = 0.6).
    let text = text.replace("threshold 0.6", "threshold 0.5");
    assert!(close(decide(&text, 0.5), 0.0));
}

#[test]
fn a_behaviour_zero_on_the_remaining_set_leaves_it_unchanged() {
    // At x = 0.5, a keeps Left's plateau: Left >= 0.5 on y <= 0.25, grid 0, 0.1, 0.2.
    // Right is 0 on all three, so b leaves the set as it is and `largest` takes 0.2.
    let text = base(
        "behaviour a { table (x) => (y) { Hi => Left } }
         behaviour b { table (x) => (y) { - => Right } }",
        "priority a > b  tiebreak y largest",
    );
    assert!(close(decide(&text, 0.5), 0.2));
    let (_, mut e) = engine(&text);
    let trace = e.decide_traced(&[0.5]).expect("valid");
    assert_eq!(
        trace.outputs[0].stages[1].outcome,
        StageOutcome::ZeroOnRemaining
    );
    // Where b is positive on part of the set it narrows: C on a's plateau 0.3 .. 0.7 and
    // Left (positive below 0.5) keeps its maximiser 0.3.
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }
         behaviour b { table (x) => (y) { - => Left } }",
        "priority a > b  tiebreak y largest",
    );
    assert!(close(decide(&text, 0.5), 0.3));
}

#[test]
fn tolerance_keeps_near_maxima() {
    // Two rules: Lo => Left fires at 0.6 (x = 0.4), Hi => Right fires at 0.4. Without
    // tolerance Left's plateau 0 .. 0.2 wins; with tolerance 0.25 the points of Right's
    // plateau (>= 0.35) also count, and `largest` takes 1.0.
    let rules = "behaviour a { table (x) => (y) { Lo => Left  \n Hi => Right } }";
    let strict = base(
        &rules.replace("  \n", "\n"),
        "priority a  tiebreak y largest",
    );
    assert!(close(decide(&strict, 0.4), 0.2));
    let loose = base(
        &rules.replace("  \n", "\n"),
        "priority a  tolerance 0.25  tiebreak y largest",
    );
    assert!(close(decide(&loose, 0.4), 1.0));
}

#[test]
fn smallest_magnitude_prefers_zero_then_the_negative_twin() {
    // Two fully firing rules peak at -0.3 and 0.3: an exact tie up to grid rounding,
    // which the magnitude tie-break resolves to the smaller value, -0.3.
    let twins = "input x in [0, 1] { A = triangle(-1, 0, 1) }
output w in [-1, 1] step 0.1 { N = triangle(-0.6, -0.3, 0)  P = triangle(0, 0.3, 0.6) }
behaviour a { table (x) => (w) {\n - => N\n - => P\n } }
fusion lexicographic { priority a  tiebreak w smallest_magnitude }";
    assert!(close(decide(twins, 0.0), -0.3));
    assert!(close(
        decide(&twins.replace("smallest_magnitude", "largest"), 0.0),
        0.3
    ));
    // A plateau across zero: 0 itself (up to rounding) is taken.
    let plateau = "input x in [0, 1] { A = triangle(-1, 0, 1) }
output w in [-1, 1] step 0.1 { Z = trapezoid(-0.5, -0.4, 0.4, 0.5) }
behaviour a { table (x) => (w) { - => Z } }
fusion lexicographic { priority a  tiebreak w smallest_magnitude }";
    assert!(decide(plateau, 0.0).abs() < 1e-9);
    assert!(close(
        decide(&plateau.replace("smallest_magnitude", "smallest"), 0.0),
        -0.4
    ));
}

#[test]
fn expressions_use_min_max_and_complement() {
    // x = 0.25: Lo = 0.75, Hi = 0.25. `not x is Lo or x is Hi` = max(0.25, 0.25) = 0.25,
    // so C is clipped at 0.25: plateau 0.125 .. 0.875, grid 0.2 .. 0.8.
    let text = base(
        "behaviour a { rule if not x is Lo or x is Hi then y is C }",
        "priority a  tiebreak y largest",
    );
    assert!(close(decide(&text, 0.25), 0.8));
    let text = base(
        "behaviour a { rule if x is Lo and x is not Hi then y is C with 0.5 }",
        "priority a  tiebreak y largest",
    );
    // min(0.75, 0.75) * 0.5 = 0.375: C >= 0.375 on 0.1875 .. 0.8125, grid 0.2 .. 0.8.
    assert!(close(decide(&text, 0.25), 0.8));
}

#[test]
fn inputs_are_clamped_and_nan_is_refused() {
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }",
        "priority a  tiebreak y largest",
    );
    let (_, mut e) = engine(&text);
    let trace = e.decide_traced(&[7.0]).expect("clamped");
    assert!(trace.inputs[0].clamped);
    assert_eq!(trace.inputs[0].used, 1.0);
    assert_eq!(
        e.decide(&[f64::NAN]),
        Err(InputError::NotANumber { input: "x".into() })
    );
    assert_eq!(
        e.decide(&[0.0, 1.0]),
        Err(InputError::WrongCount {
            expected: 1,
            found: 2
        })
    );
}

#[test]
fn no_rule_firing_leaves_the_whole_grid_to_the_tiebreak() {
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }",
        "priority a  tiebreak y middle",
    );
    // x = 0: Hi = 0, a is zero everywhere; middle of 0 .. 1 is 0.5.
    assert!(close(decide(&text, 0.0), 0.5));
}

#[test]
fn an_output_with_a_two_bump_term_takes_the_dense_pass_with_the_same_answers() {
    let text = base(
        "behaviour a { table (x) => (y) { Lo => Left  \n Hi => C } }
         behaviour b { table (x) => (y) { - => Right } }",
        "priority a > b  tiebreak y smallest",
    );
    let (_, mut tables) = crate::frontend::build(&SourceFile::new("test", &text)).expect("builds");
    assert!(Engine::new(tables.clone()).is_fast(0));
    // Give Left a second bump at the right end: its plateaus are no longer one range.
    let samples = &mut tables.outputs[0].samples;
    let right = samples[2].clone();
    for (left, r) in samples[1].iter_mut().zip(right) {
        *left = left.max(r);
    }
    let mut e = Engine::new(tables);
    assert!(!e.is_fast(0));
    for k in 0..=20 {
        let x = k as f64 / 20.0;
        let fast = e.decide(&[x]).expect("valid")[0];
        let narrowed = [e.narrowed_any(0), e.narrowed_any(1)];
        assert_eq!(e.decide_dense(&[x]).expect("valid")[0], fast);
        assert_eq!([e.narrowed_any(0), e.narrowed_any(1)], narrowed);
    }
    // At x = 0.8 C (H = 0.8) wins, and its second bump 0.9 .. 1.0 is part of the plateau.
    // At x = 0.2 Left (H = 0.8) wins on 0 .. 0.1 and on its second bump 0.9 .. 1.0;
    // b (Right) then picks 1.0 from the second bump.
    assert!(close(e.decide(&[0.2]).expect("valid")[0], 1.0));
    // At x = 0.8 C (H = 0.8) wins on 0.4 .. 0.5, where Right is 0: `smallest` takes 0.4.
    assert!(close(e.decide(&[0.8]).expect("valid")[0], 0.4));
}

#[test]
fn a_nan_universe_that_skipped_check_gives_no_panic() {
    let text = base(
        "behaviour a { table (x) => (y) { Hi => C } }",
        "priority a  tiebreak y largest",
    );
    let (mut controller, _) = engine(&text);
    controller.inputs[0].min = f64::NAN;
    let mut e = Engine::new(crate::compile::compile(&controller));
    assert!(e.decide(&[0.5]).is_ok());
    // An aggregate output locked to a NaN range, from FLL.
    let fll = "InputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n\
OutputVariable: y\n  range: 0 1\n  lock-range: true\n  default: 0\n  term: b Triangle 0 0.5 1\n\
RuleBlock: r\n  rule: if x is a then y is b\n";
    let (mut controller, diagnostics) = crate::interchange::fll::import(fll);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    controller.outputs[0].min = f64::NAN;
    controller.inputs[0].max = f64::NAN;
    let mut e = Engine::new(crate::compile::compile(&controller));
    assert!(e.decide(&[0.5]).is_ok());
}
