//! FCL import and export.
//!
//! The decisive test: every pyfuzzylite example engine that bbfm imports
//! goes FLL -> IR -> FCL -> IR, and the FCL engine must give fuzzylite's
//! reference numbers (within 1e-6) and exactly the FLL engine's decisions
//! (bit for bit: the round trip must lose nothing). Engines with constructs
//! FCL cannot carry are listed as skipped with the exporter's reason.
//!
//! Then the fixtures of `tests/data/fcl/`: files that import clean and
//! broken files whose rendered diagnostics are snapshots, and a property:
//! importing any text, or any mutation of a fixture, never panics.

use super::common::{files_with_extension, relative, source};
use super::fuzzylite_examples::{agrees, engines, is_stale, name, reference_rows};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::interchange::fcl;
use bbfm::source::SourceFile;
use proptest::prelude::*;
use std::path::Path;

/// The engines whose round trip runs today; fewer is a regression.
const MINIMUM_ROUND_TRIPS: usize = 54;

enum Outcome {
    Skipped(String),
    Ran {
        rows: usize,
        /// Rows where the FCL engine is off fuzzylite's numbers.
        off_reference: usize,
        /// Rows where the FCL engine differs from the FLL engine in any bit.
        off_fll: usize,
        first: Option<String>,
    },
}

/// The same value, bit for bit (any NaN matches any NaN).
fn identical(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
}

fn round_trip(fll: &Path, stale: bool) -> Outcome {
    let text = std::fs::read_to_string(fll).expect("readable engine");
    let analysis = analyse_as(
        &SourceFile::new(fll.display().to_string(), text),
        Format::Fll,
    );
    if let Some(error) = analysis.diagnostics.iter().find(|d| d.is_error()) {
        return Outcome::Skipped(format!("FLL import: {} {}", error.code, error.message));
    }
    let exported = match fcl::write(&analysis.controller) {
        Ok(text) => text,
        Err(reasons) => {
            return Outcome::Skipped(format!(
                "FCL export: {}{}",
                reasons[0],
                match reasons.len() {
                    1 => String::new(),
                    n => format!(" (and {} more)", n - 1),
                }
            ));
        }
    };
    let (controller, mut diagnostics) = fcl::import(&exported);
    diagnostics.extend(bbfm::check::check(&controller));
    let file = SourceFile::new(format!("{}.fcl", fll.display()), exported);
    assert!(
        !bbfm::diagnostic::has_errors(&diagnostics),
        "the exported FCL of {} does not import:\n{}\n{}",
        fll.display(),
        bbfm::render::render(&file, &diagnostics),
        file.text
    );
    let inputs = controller.inputs.len();
    let mut via_fll = Engine::new(bbfm::compile::compile(&analysis.controller));
    let mut via_fcl = Engine::new(bbfm::compile::compile(&controller));
    let (mut rows, mut off_reference, mut off_fll, mut first) = (0, 0, 0, None);
    for (line_number, values) in reference_rows(fll, stale, inputs) {
        rows += 1;
        let from_fll = via_fll.decide(&values[..inputs]).map(|d| d.to_vec());
        let from_fcl = via_fcl.decide(&values[..inputs]).map(|d| d.to_vec());
        let (Ok(from_fll), Ok(from_fcl)) = (from_fll, from_fcl) else {
            panic!("{}: line {line_number} refused", fll.display());
        };
        let reference = agrees(&from_fcl, &values[inputs..]);
        let same = identical(&from_fcl, &from_fll);
        off_reference += usize::from(!reference);
        off_fll += usize::from(!same);
        if !(reference && same) {
            first.get_or_insert_with(|| {
                format!("line {line_number}: fcl {from_fcl:?}, fll {from_fll:?}")
            });
        }
    }
    Outcome::Ran {
        rows,
        off_reference,
        off_fll,
        first,
    }
}

#[test]
fn fuzzylite_examples_survive_fll_to_fcl_to_ir() {
    let Some((dir, found)) = engines("FCL round trip") else {
        return;
    };
    let (mut passing, mut failing, mut skipped) = (0, Vec::new(), 0);
    println!(
        "{:<44} {:>6} {:>10} {:>10}  note",
        "engine", "rows", "off .fld", "off FLL"
    );
    for fll in &found {
        let name = name(&dir, fll);
        match round_trip(fll, is_stale(&name)) {
            Outcome::Skipped(reason) => {
                skipped += 1;
                println!(
                    "{name:<44} {:>6} {:>10} {:>10}  skipped: {reason}",
                    "-", "-", "-"
                );
            }
            Outcome::Ran {
                rows,
                off_reference,
                off_fll,
                first,
            } => {
                if off_reference == 0 && off_fll == 0 {
                    passing += 1;
                } else {
                    failing.push(name.clone());
                }
                println!(
                    "{name:<44} {rows:>6} {off_reference:>10} {off_fll:>10}  {}",
                    first.unwrap_or_default()
                );
            }
        }
    }
    println!(
        "round trips: passed {passing}, failed {}, skipped {skipped} of {}",
        failing.len(),
        found.len()
    );
    assert!(failing.is_empty(), "engines with mismatches: {failing:?}");
    assert!(
        passing >= MINIMUM_ROUND_TRIPS,
        "only {passing} engines round-trip, expected {MINIMUM_ROUND_TRIPS}"
    );
}

/// Imports and checks an FCL file as the front end would: its diagnostics sorted.
fn analyse(file: &SourceFile) -> (bbfm::ir::Controller, Vec<bbfm::diagnostic::Diagnostic>) {
    let (controller, mut diagnostics) = fcl::import(&file.text);
    diagnostics.extend(bbfm::check::check(&controller));
    bbfm::diagnostic::sort(&mut diagnostics);
    (controller, diagnostics)
}

fn expected_codes(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("// expect:"))
        .map(|c| c.trim().to_string())
        .collect()
}

#[test]
fn every_broken_fcl_file_reports_exactly_its_defects() {
    insta::glob!(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/fcl/err"),
        "*.fcl",
        |path| {
            let file = source(&relative(path));
            let (_, diagnostics) = analyse(&file);
            let codes: Vec<String> = diagnostics.iter().map(|d| d.code.to_string()).collect();
            insta::assert_snapshot!(bbfm::render::render(&file, &diagnostics));
            assert_eq!(codes, expected_codes(&file.text), "{}", file.name);
        }
    );
}

/// Decisions on a grid over the inputs' ranges, row by row.
fn decisions(controller: &bbfm::ir::Controller, per_input: usize) -> Vec<Vec<f64>> {
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    let mut rows = Vec::new();
    let n = controller.inputs.len() as u32;
    for index in 0..per_input.pow(n) {
        let mut rest = index;
        let inputs: Vec<f64> = controller
            .inputs
            .iter()
            .map(|v| {
                let k = rest % per_input;
                rest /= per_input;
                v.min + (v.max - v.min) * k as f64 / (per_input - 1) as f64
            })
            .collect();
        rows.push(engine.decide(&inputs).expect("inputs in range").to_vec());
    }
    rows
}

#[test]
fn the_good_fixtures_import_clean_and_survive_export() {
    let files = files_with_extension("tests/data/fcl/ok", "fcl");
    assert!(files.len() >= 4, "{files:?}");
    for path in files {
        let file = source(&relative(&path));
        let (controller, diagnostics) = analyse(&file);
        assert!(
            diagnostics.is_empty(),
            "{}",
            bbfm::render::render(&file, &diagnostics)
        );
        let exported = fcl::write(&controller).unwrap_or_else(|e| panic!("{}: {e:?}", file.name));
        let (again, diagnostics) = analyse(&SourceFile::new("exported.fcl", exported.clone()));
        assert!(
            diagnostics.is_empty(),
            "{}: {diagnostics:?}\n{exported}",
            file.name
        );
        let (a, b) = (decisions(&controller, 23), decisions(&again, 23));
        assert!(
            a.iter().zip(&b).all(|(x, y)| identical(x, y)),
            "{}: the exported file decides differently",
            file.name
        );
    }
}

/// The same Takagi-Sugeno engine as FLL, the way fuzzylite writes it
/// (`aggregation: none`, the type left to inference).
const SUGENO_TIPPER_FLL: &str = "Engine: sugeno_tipper
InputVariable: service
  enabled: true
  range: 0.000 10.000
  term: poor Gaussian 0.000 1.500
  term: good Gaussian 5.000 1.500
  term: excellent Gaussian 10.000 1.500
InputVariable: food
  enabled: true
  range: 0.000 10.000
  term: rancid Trapezoid -2.000 0.000 1.000 3.000
  term: delicious Trapezoid 7.000 9.000 10.000 12.000
OutputVariable: tip
  enabled: true
  range: 0.000 30.000
  default: nan
  aggregation: none
  defuzzifier: WeightedAverage
  term: cheap Constant 5.000
  term: average Constant 15.000
  term: generous Linear 2.000 1.000 5.000
RuleBlock: rules
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: none
  rule: if service is poor or food is rancid then tip is cheap
  rule: if service is good then tip is average
  rule: if service is excellent or food is delicious then tip is generous
  rule: if service is excellent then tip is average with 0.500
";

#[test]
fn a_sugeno_fcl_engine_is_what_fll_makes_of_the_same_engine() {
    let (from_fcl, diagnostics) = analyse(&source("tests/data/fcl/ok/sugeno_fuzzylite_style.fcl"));
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let fll = SourceFile::new("sugeno_tipper.fll", SUGENO_TIPPER_FLL.to_string());
    let analysis = analyse_as(&fll, Format::Fll);
    assert!(
        analysis.diagnostics.is_empty(),
        "{:?}",
        analysis.diagnostics
    );
    let from_fll = analysis.controller;
    assert_eq!(
        (from_fcl.outputs[0].step, from_fcl.outputs[0].midpoints),
        (None, None)
    );
    let (
        bbfm::ir::Fusion::Aggregate { outputs: a, .. },
        bbfm::ir::Fusion::Aggregate { outputs: b, .. },
    ) = (&from_fcl.fusion, &from_fll.fusion)
    else {
        panic!("aggregate fusions");
    };
    assert_eq!(a, b, "the output settings");
    assert_eq!(from_fcl.outputs[0].terms.len(), 3);
    for (x, y) in from_fcl.outputs[0]
        .terms
        .iter()
        .zip(&from_fll.outputs[0].terms)
    {
        assert_eq!(x.shape, y.shape);
    }
    let (x, y) = (decisions(&from_fcl, 21), decisions(&from_fll, 21));
    assert!(x.iter().zip(&y).all(|(x, y)| identical(x, y)));
    // COGSS is the weighted sum.
    let text = source("tests/data/fcl/ok/sugeno_fuzzylite_style.fcl")
        .text
        .replace("COGS;", "COGSS;");
    let (summed, diagnostics) = analyse(&SourceFile::new("sum.fcl", text));
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let bbfm::ir::Fusion::Aggregate { outputs, .. } = &summed.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(
        outputs[0].defuzzifier,
        bbfm::fuzzy::Defuzzifier::WeightedSum
    );
}

#[test]
fn a_point_list_tipper_decides_as_the_same_tipper_in_shapes() {
    let (points, d1) = analyse(&source("tests/data/fcl/ok/tipper_points.fcl"));
    let (shapes, d2) = analyse(&source("tests/data/fcl/ok/tipper_shapes.fcl"));
    assert!(d1.is_empty() && d2.is_empty(), "{d1:?} {d2:?}");
    let (a, b) = (decisions(&points, 41), decisions(&shapes, 41));
    let worst = a
        .iter()
        .zip(&b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max);
    assert!(worst < 1e-12, "the two tippers differ by {worst}");
    // Service poor and food rancid: only `cheap` fires, its centroid is 5.
    // (5 up to the midpoint grid's asymmetry about it.)
    assert!((a[0][0] - 5.0).abs() < 1e-4, "{:?}", a[0]);
}

#[test]
fn what_fcl_cannot_say_is_named_by_the_exporter() {
    let (controller, _) = super::common::build("rules/bbfm.bbfm");
    let errors = fcl::write(&controller).expect_err("a lexicographic controller");
    let errors: Vec<String> = errors.iter().map(ToString::to_string).collect();
    insta::assert_snapshot!(errors.join("\n"));
}

/// A fixture with a few tokens deleted, doubled or swapped for another's.
fn mutate(text: &str, seed: u64, edits: usize) -> String {
    let mut words: Vec<&str> = text.split_inclusive(char::is_whitespace).collect();
    let mut rng = super::common::SplitMix(seed);
    for _ in 0..edits {
        if words.is_empty() {
            break;
        }
        let at = (rng.next_u64() % words.len() as u64) as usize;
        match rng.next_u64() % 3 {
            0 => {
                words.remove(at);
            }
            1 => words.insert(at, words[at]),
            _ => {
                let other = (rng.next_u64() % words.len() as u64) as usize;
                words.swap(at, other);
            }
        }
    }
    words.concat()
}

fn fixtures() -> Vec<String> {
    ["tests/data/fcl/ok", "tests/data/fcl/err"]
        .iter()
        .flat_map(|dir| files_with_extension(dir, "fcl"))
        .map(|p| std::fs::read_to_string(p).expect("readable"))
        .collect()
}

/// Importing never panics, and every diagnostic points into the text.
fn imports_without_panic(text: &str) {
    let (controller, diagnostics) = fcl::import(text);
    let _ = bbfm::check::check(&controller);
    for d in &diagnostics {
        assert!(
            d.span.end <= text.len() && d.span.start <= d.span.end,
            "{d:?}"
        );
        assert!(text.is_char_boundary(d.span.start) && text.is_char_boundary(d.span.end));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        imports_without_panic(&text);
    }

    #[test]
    fn fcl_shaped_text_never_panics(
        text in "((FUZZIFY|DEFUZZIFY|RULEBLOCK|END_[A-Z]+|TERM|RULE|IF|THEN|IS|AND|OR|NOT|WITH|RANGE|METHOD|ACCU|x|y|a|0|1|-2.5e1|nan|\\(|\\)|,|;|:=|:|\\.\\.|\\||\\(\\*|\\*\\)|//|\n) ){0,80}"
    ) {
        imports_without_panic(&text);
    }

    #[test]
    fn mutated_fixtures_never_panic(which in 0usize..64, seed in any::<u64>(), edits in 1usize..12) {
        let fixtures = fixtures();
        let text = mutate(&fixtures[which % fixtures.len()], seed, edits);
        imports_without_panic(&text);
    }
}

/// jFuzzyLogic's reading of outputs without `RANGE` (the universe from the
/// terms), a hedge in a conclusion, an output in a condition and a term
/// name given twice (a rule means the last): the fixture decides as
/// pyfuzzylite decides the same engine written in FLL with the estimated
/// ranges (`chained_without_ranges.fll`), within 1e-6 on 101 inputs.
#[test]
fn jfuzzylogic_style_outputs_without_ranges_read_as_jfuzzylogic_does() {
    let fcl = source("tests/data/fcl/jfuzzylogic/chained_without_ranges.fcl");
    let (controller, diagnostics) = analyse(&fcl);
    assert!(
        diagnostics.is_empty(),
        "{}",
        bbfm::render::render(&fcl, &diagnostics)
    );
    let universes: Vec<(f64, f64)> = controller.outputs.iter().map(|o| (o.min, o.max)).collect();
    // tip: the triangle's 0 to the trapezoid's 20; level: the gaussian's 8 +- 4 * 2.5.
    assert_eq!(universes, vec![(0.0, 20.0), (-2.0, 18.0)]);
    let bbfm::ir::Fusion::Aggregate {
        hedged_conclusions, ..
    } = &controller.fusion
    else {
        panic!("an aggregate fusion");
    };
    assert_eq!(hedged_conclusions.len(), 1);
    assert_eq!(
        controller.behaviours[0].rules[2].consequents[0].term, 1,
        "the last `big`"
    );
    let Some(_) = super::fuzzylite_examples::engines("jFuzzyLogic-style FCL against pyfuzzylite")
    else {
        return;
    };
    let fll = super::common::root().join("tests/data/fcl/jfuzzylogic/chained_without_ranges.fll");
    let rows: Vec<Vec<f64>> = (0..=100).map(|i| vec![i as f64 / 10.0]).collect();
    let expected = super::fuzzylite_examples::pyfuzzylite_outputs(&fll, &rows);
    let mut engine = Engine::new(bbfm::compile::compile(&controller));
    for (row, expected) in rows.iter().zip(&expected) {
        let decided = engine.decide(row).expect("a decision").to_vec();
        assert!(
            agrees(&decided, expected),
            "service {}: {decided:?}, pyfuzzylite {expected:?}",
            row[0]
        );
    }
}

#[test]
fn a_file_of_two_function_blocks_is_read_one_block_at_a_time_by_name() {
    let path = super::common::root().join("tests/data/fcl/jfuzzylogic/two_blocks.fcl");
    let text = std::fs::read_to_string(&path).expect("the fixture");
    assert_eq!(fcl::block_names(&text), ["fan", "heater"]);
    // Unpicked, the second block is an error that says how to pick one.
    let (_, diagnostics) = fcl::import(&text);
    let errors: Vec<_> = diagnostics.iter().filter(|d| d.is_error()).collect();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0].message.contains("`fan`, `heater`") && errors[0].message.contains("--fusion"),
        "{}",
        errors[0].message
    );
    // Picked, each block is what it is alone in a file.
    let second = text
        .find("FUNCTION_BLOCK heater")
        .expect("the second block");
    for (name, alone) in [("fan", &text[..second]), ("heater", &text[second..])] {
        let (picked, diagnostics) = fcl::import_block(&text, Some(name));
        assert!(
            !diagnostics.iter().any(|d| d.is_error()),
            "{name}: {diagnostics:?}"
        );
        let (single, _) = fcl::import(alone);
        let ir = |c: &bbfm::ir::Controller| serde_json::to_string(c).expect("serialisable");
        assert_eq!(ir(&picked), ir(&single), "{name}");
    }
    let (_, diagnostics) = fcl::import_block(&text, Some("boiler"));
    assert!(
        diagnostics
            .iter()
            .any(|d| d.message.contains("named `boiler`") && d.message.contains("`fan`, `heater`")),
        "{diagnostics:?}"
    );
    // The CLI picks the block with `--fusion`, as it picks a named fusion.
    let eval = |fusion: &str| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .args(["eval"])
            .arg(&path)
            .args(["--fusion", fusion, "--set", "temperature=10"])
            .output()
            .expect("bbfm runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    assert!(eval("heater").starts_with("power = "));
    assert!(eval("fan").starts_with("speed = "));
}
