//! Function terms (fuzzylite's `Function`, the language's `function(...)`):
//! the FLL fixture of every class (`tests/data/fll/function_terms.fll`)
//! against pyfuzzylite 8.0.6's numbers on a grid of inputs, within 1e-6;
//! the same engine as a rule file and through bbfm's FLL and FCL writers
//! decides bit for bit alike; a rule file of function terms agrees with the
//! reference evaluator.

use super::fuzzylite_examples::{agrees, engines, pyfuzzylite_outputs};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::ir::Controller;
use bbfm::source::SourceFile;

fn read(name: &str, text: String, format: Format) -> Controller {
    let analysis = analyse_as(&SourceFile::new(name, text), format);
    let errors: Vec<_> = analysis
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .collect();
    assert!(errors.is_empty(), "{name}: {errors:?}");
    analysis.controller
}

fn fixture() -> (std::path::PathBuf, Controller) {
    let path = super::common::root().join("tests/data/fll/function_terms.fll");
    let text = std::fs::read_to_string(&path).expect("the fixture");
    let controller = read("function_terms.fll", text, Format::Fll);
    (path, controller)
}

/// angle x load, 9 x 11 points, every row decided in order (the outputs'
/// formulas read the outputs decided before them).
fn grid() -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    for i in 0..9 {
        for j in 0..11 {
            rows.push(vec![6.2 * f64::from(i) / 8.0, f64::from(j)]);
        }
    }
    rows
}

fn decisions(controller: &Controller, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    rows.iter()
        .map(|r| engine.decide(r).expect("a decision").to_vec())
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn function_terms_give_pyfuzzylites_numbers() {
    let (path, controller) = fixture();
    if engines("function terms against pyfuzzylite").is_none() {
        return;
    }
    let rows = grid();
    let ours = decisions(&controller, &rows);
    let theirs = pyfuzzylite_outputs(&path, &rows);
    assert_eq!(theirs.len(), rows.len());
    let mut compared = 0;
    for ((row, a), b) in rows.iter().zip(&ours).zip(&theirs) {
        assert!(agrees(a, b), "{row:?}: bbfm {a:?}, pyfuzzylite {b:?}");
        compared += a.iter().filter(|v| v.is_finite()).count();
    }
    // Most outputs are numbers: the test compares values, not NaNs.
    assert!(compared > 200, "{compared}");
}

#[test]
fn function_terms_survive_the_rule_language_and_the_writers() {
    let (_, controller) = fixture();
    let rows = grid();
    let expected = bits(&decisions(&controller, &rows));
    let text = bbfm::interchange::bbfm_text::write(&controller, "").expect("a rule file");
    assert!(
        text.contains("k = function(sin(angle) * load / 10 + round(load / 4) - load % 3 + power)"),
        "{text}"
    );
    let as_bbfm = read("rewritten.bbfm", text, Format::Bbfm);
    assert_eq!(
        bits(&decisions(&as_bbfm, &rows)),
        expected,
        "as a rule file"
    );
    let fll = bbfm::interchange::fll::write(&controller).expect("FLL");
    let from_fll = read("written.fll", fll, Format::Fll);
    // The IR without places: spans are not serialised.
    let ir = |c: &Controller| serde_json::to_string(c).expect("serialisable");
    assert_eq!(ir(&from_fll), ir(&controller));
    assert_eq!(bits(&decisions(&from_fll, &rows)), expected, "through FLL");
}

#[test]
fn a_rule_file_of_function_terms_agrees_with_the_reference() {
    let text = "\
input angle in [0, 6.283] {
  low = function(max(0, 1 - x / 2))
  high = ramp(2, 6.283)
}
output power in [0, 1] midpoints 200 {
  soft = function((1 - 2 * x) * gt(0.5, x))
  strong = function(-x ^ 2 + 2 * x)
}
output gain in [-10, 10] {
  k = function(sin(angle) * 3 + power % 0.3)
  c = constant(0.5)
}
behaviour b {
  rule if angle is low then power is soft
  rule if angle is high then power is strong, gain is k
  rule if angle is low then gain is c
}
fusion aggregate {
  defuzzify gain weighted_average
}
";
    let controller = read("function.bbfm", text.into(), Format::Bbfm);
    let mut engine = Engine::new(bbfm::compile::compile(&controller));
    for i in 0..=20 {
        let angle = 6.2 * f64::from(i) / 20.0;
        let decided = engine.decide(&[angle]).expect("a decision").to_vec();
        let reference = bbfm::reference::decide(&controller, &[angle]).expect("a decision");
        assert!(
            agrees(&decided, &reference),
            "{angle}: {decided:?} {reference:?}"
        );
        // `-x ^ 2` is `-(x ^ 2)`: strong peaks at 1, where the formula is 1.
        let strong = &controller.outputs[0].terms[1].shape;
        assert_eq!(strong.membership(1.0), 1.0);
    }
}
