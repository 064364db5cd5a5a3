//! Takagi-Sugeno and Tsukamoto engines (fuzzylite's weighted defuzzifiers):
//! hand-computed numbers (checked against pyfuzzylite 8.0.6), the compiled
//! engine against the plain evaluator, and the C export refusing them by name.

use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::source::SourceFile;

/// `y`: a constant and `2a + b + 0.25` (WeightedAverage TakagiSugeno);
/// `s`: a WeightedSum whose last rule reads `y is slope`; `k`: Tsukamoto
/// ramps (inferred), one concluded as `very down`.
const ENGINE: &str = "Engine: ts
InputVariable: a
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
InputVariable: b
  range: 0 2
  term: mid Triangle 0 1 2
OutputVariable: y
  range: 0 0
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  term: flat Constant 0.5
  term: slope Linear 2 1 0.25
OutputVariable: s
  range: 0 1
  aggregation: none
  defuzzifier: WeightedSum
  term: one Constant 1
OutputVariable: k
  range: 0 1
  aggregation: none
  defuzzifier: WeightedAverage
  term: up Ramp 0 1
  term: down Ramp 1 0
RuleBlock: rules
  conjunction: Minimum
  disjunction: Maximum
  activation: General
  rule: if a is low then y is flat and s is one
  rule: if a is high and b is mid then y is slope and k is up
  rule: if a is high then k is very down
  rule: if y is slope then s is one with 0.5
";

fn controller(text: &str) -> bbfm::ir::Controller {
    let analysis = analyse_as(&SourceFile::new("ts.fll", text), Format::Fll);
    assert!(!analysis.has_errors(), "{:?}", analysis.diagnostics);
    analysis.controller
}

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan()) || (a - b).abs() < 1e-12
}

#[test]
fn weighted_outputs_give_pyfuzzylite_numbers() {
    let controller = controller(ENGINE);
    let mut engine = Engine::new(bbfm::compile::compile(&controller));
    // a = 0.25, b = 1: y = (0.75 * 0.5 + 0.25 * 1.75) / 1; s's degree is
    // 0.75 + 0.5 * 0.25 (the degree of y.slope so far); k = (0.25 * 0.25 +
    // 0.0625 * 0.9375) / 0.3125, `very` squaring the degree of `down`.
    let rows: [([f64; 2], [f64; 3]); 4] = [
        ([0.25, 1.0], [0.8125, 0.875, 0.3875]),
        // Zero weights: NaN, not 0 (a Tsukamoto ramp at degree 0 is its start).
        ([0.0, 1.0], [0.5, 1.0, f64::NAN]),
        ([1.0, 0.0], [f64::NAN, f64::NAN, 0.0]),
        ([0.6, 0.3], [1.0357142857142858, 0.55, 0.4854545454545455]),
    ];
    for (inputs, expected) in rows {
        let decided = engine.decide(&inputs).expect("decides").to_vec();
        let reference = bbfm::reference::decide(&controller, &inputs).expect("decides");
        for o in 0..3 {
            assert!(same(decided[o], expected[o]), "{inputs:?}: {decided:?}");
            assert!(same(reference[o], expected[o]), "{inputs:?}: {reference:?}");
        }
    }
}

#[test]
fn the_engine_equals_the_plain_evaluator_on_a_grid() {
    let controller = controller(ENGINE);
    let mut engine = Engine::new(bbfm::compile::compile(&controller));
    for i in 0..=40 {
        for j in 0..=40 {
            let inputs = [i as f64 / 40.0, j as f64 / 20.0];
            let decided = engine.decide(&inputs).expect("decides").to_vec();
            let reference = bbfm::reference::decide(&controller, &inputs).expect("decides");
            for (a, b) in decided.iter().zip(&reference) {
                assert!(same(*a, *b), "{inputs:?}: {decided:?} != {reference:?}");
            }
        }
    }
}

#[test]
fn weighted_engines_have_no_grid_and_no_samples() {
    let tables = bbfm::compile::compile(&controller(ENGINE));
    for output in &tables.outputs {
        assert!(output.grid.is_empty(), "{}", output.name);
        assert!(output.samples.iter().all(Vec::is_empty), "{}", output.name);
    }
}

#[test]
fn the_c_export_refuses_weighted_outputs_and_linear_terms_by_name() {
    let options = bbfm::export::c::Options {
        prefix: "ts".to_string(),
        source: "ts.fll".to_string(),
    };
    let tables = bbfm::compile::compile(&controller(ENGINE));
    let error = bbfm::export::c::header(&tables, &options).expect_err("no TS runtime");
    assert!(
        error
            .to_string()
            .contains("the weighted defuzzifier `weighted_average` of output `y`"),
        "{error}"
    );
    // A linear term that reached the tables anyway (the checker forbids it
    // outside a weighted output) and a new input shape are named too.
    let text = "input x in [0, 1] { A = semi_ellipse(0, 1) }
output u in [0, 1] step 0.5 { S = singleton(0) }
behaviour b { table (x) => (u) {\n A => S\n } }
fusion lexicographic { priority b  tiebreak u largest }";
    let (_, mut tables) =
        bbfm::frontend::build(&SourceFile::new("e.bbfm", text)).unwrap_or_else(|d| panic!("{d:?}"));
    let error = bbfm::export::c::header(&tables, &options).expect_err("no semi-ellipse");
    assert!(error.to_string().contains("SemiEllipse"), "{error}");
    tables.outputs[0].shapes[0] = bbfm::membership::Shape::Linear {
        coefficients: vec![1.0],
        constant: 0.0,
    };
    let error = bbfm::export::c::header(&tables, &options).expect_err("no linear");
    assert!(
        error.to_string().contains("the linear term `u.S`"),
        "{error}"
    );
}

fn codes(text: &str) -> Vec<&'static str> {
    let analysis = analyse_as(&SourceFile::new("ts.fll", text), Format::Fll);
    analysis.diagnostics.iter().map(|d| d.code).collect()
}

#[test]
fn the_checker_names_what_a_weighted_output_cannot_evaluate() {
    // Constant and ramp terms together: no type to infer.
    let mixed = ENGINE.replace("term: down Ramp 1 0", "term: down Constant 1");
    assert_eq!(codes(&mixed), ["E0213"]);
    // Tsukamoto on a triangle.
    let triangle = ENGINE.replace("term: down Ramp 1 0", "term: down Triangle 0 0.5 1");
    assert_eq!(
        codes(&triangle.replace(
            "defuzzifier: WeightedAverage\n",
            "defuzzifier: WeightedAverage Tsukamoto\n"
        )),
        ["E0214"]
    );
    // A linear term under an integral defuzzifier, and on an input.
    let centroid = ENGINE.replace(
        "defuzzifier: WeightedAverage TakagiSugeno",
        "defuzzifier: Centroid",
    );
    assert!(
        codes(&centroid).contains(&"E0211"),
        "{:?}",
        codes(&centroid)
    );
    let input = ENGINE.replace("term: mid Triangle 0 1 2", "term: mid Linear 1 1");
    assert!(codes(&input).contains(&"E0210"), "{:?}", codes(&input));
    // A weighted defuzzifier in a blend (only a serialised IR can say so).
    let mut blend = controller(ENGINE);
    blend.fusion = bbfm::ir::Fusion::Blend {
        behaviours: vec![0],
        contexts: Vec::new(),
        combine: bbfm::fuzzy::Combine::Sets,
        defuzzifiers: vec![bbfm::fuzzy::Defuzzifier::WeightedSum; 3],
    };
    let found: Vec<&str> = bbfm::check::check(&blend).iter().map(|d| d.code).collect();
    assert!(found.contains(&"E0212"), "{found:?}");
}
