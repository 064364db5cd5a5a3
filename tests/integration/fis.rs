//! MATLAB FIS files (`tests/data/fis/`, written for these tests) through the
//! importer, the checks, the compiler and the engine: MATLAB's documented
//! tipper values, every membership function and method against a plain
//! evalfis written here from MATLAB's documentation, the broken files'
//! diagnostics as snapshots, and no panic on any text.

use super::common::{relative, source};
use bbfm::diagnostic::{self, Diagnostic};
use bbfm::engine::Engine;
use bbfm::fuzzy::{Defuzzifier, SNorm};
use bbfm::interchange::fis;
use bbfm::ir::{Controller, Fusion};
use bbfm::membership::Shape;
use bbfm::source::SourceFile;
use proptest::prelude::*;

/// What `bbfm::frontend::analyse_as` does for the other formats: import,
/// check, sort. (The front end has no FIS format yet.)
fn analyse(file: &SourceFile) -> (Controller, Vec<Diagnostic>) {
    let (controller, mut diagnostics) = fis::import(&file.text);
    diagnostics.extend(bbfm::check::check(&controller));
    diagnostic::sort(&mut diagnostics);
    (controller, diagnostics)
}

fn engine(file: &SourceFile) -> Engine {
    let (controller, diagnostics) = analyse(file);
    assert!(
        diagnostics.iter().all(|d| !d.is_error()),
        "{}",
        bbfm::render::render(file, &diagnostics)
    );
    Engine::new(bbfm::compile::compile(&controller))
}

#[test]
fn tipper_gives_matlabs_documented_values() {
    let file = source("tests/data/fis/tipper.fis");
    let (_, diagnostics) = analyse(&file);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let mut engine = engine(&file);
    // evalfis(readfis('tipper'), ...) as MATLAB's documentation prints it.
    for (service, food, tip) in [
        (1.0, 2.0, 5.5586),
        (2.0, 1.0, 7.0169),
        (4.0, 5.0, 14.4585),
        (7.0, 8.0, 20.3414),
    ] {
        let decided = engine.decide(&[service, food]).expect("a decision")[0];
        let printed = (decided * 1e4).round() / 1e4;
        assert_eq!(printed, tip, "tipper({service}, {food}) = {decided}");
    }
}

#[test]
fn the_compiled_grid_is_matlabs_101_points_with_both_ends() {
    let (controller, _) = analyse(&source("tests/data/fis/tipper.fis"));
    let tables = bbfm::compile::compile(&controller);
    let grid = &tables.outputs[0].grid;
    assert_eq!(grid.len(), 101);
    assert_eq!(grid[0], 0.0);
    assert_eq!(grid[1], 0.3);
    assert_eq!(grid[100], 30.0);
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].default, Some(15.0));
}

#[test]
fn nothing_fired_gives_the_middle_of_the_range() {
    let text = source("tests/data/fis/tipper.fis")
        .text
        .replace("2 0, 2 (1) : 1", "2 2, 2 (1) : 1")
        .replace("3 2, 3 (1) : 2", "3 2, 3 (1) : 1")
        .replace("1 1, 1 (1) : 2", "1 1, 1 (1) : 1");
    let mut engine = engine(&SourceFile::new("tipper-and.fis", text));
    // Good service (rule 2 needs delicious food, rule 1 rancid): nothing fires.
    assert_eq!(engine.decide(&[5.0, 5.0]).expect("a decision")[0], 15.0);
}

/// MATLAB's Takagi-Sugeno output, rule by rule as its documentation gives
/// it: w_i = weight_i times the rule's AND (prod) or OR (max) of its input
/// memberships, z_i the rule's output function at the inputs, and
/// `sum w_i z_i / sum w_i` (`wtaver`) or `sum w_i z_i` (`wtsum`).
fn matlab_sugeno(controller: &Controller, rules: &[MatlabRule], x: &[f64], sum: bool) -> f64 {
    let (mut weighted, mut weights) = (0.0, 0.0);
    for rule in rules {
        let memberships = rule.inputs.iter().enumerate().filter(|&(_, &i)| i != 0);
        let degrees = memberships.map(|(v, &i)| {
            let term = &controller.inputs[v].terms[i as usize - 1];
            term.shape.membership(x[v])
        });
        let firing = if rule.and {
            degrees.product::<f64>()
        } else {
            degrees.fold(0.0, f64::max)
        };
        let w = rule.weight * firing;
        let z = match &controller.outputs[0].terms[rule.outputs[0] as usize - 1].shape {
            Shape::Constant { value } => *value,
            Shape::Linear {
                coefficients,
                constant,
            } => coefficients.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() + constant,
            other => panic!("a Sugeno output function, not {other:?}"),
        };
        weighted += w * z;
        weights += w;
    }
    if sum { weighted } else { weighted / weights }
}

#[test]
fn sugeno_tipper_gives_matlabs_weighted_average_and_sum() {
    let file = source("tests/data/fis/sugeno_tipper.fis");
    let (controller, diagnostics) = analyse(&file);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let tip = &controller.outputs[0];
    assert_eq!((tip.step, tip.midpoints), (None, None));
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::WeightedAverage);
    assert_eq!(outputs[0].aggregation, SNorm::UnboundedSum);
    assert_eq!(outputs[0].default, Some(15.0));
    let mut engine = engine(&file);
    // By hand at (5, 5): poor = excellent = e = exp(-25 / 4.5), good = 1,
    // rancid = delicious = 0; the rules' (w, z) are (e, 5), (1, 15),
    // (e, 2*5 + 5 + 5 = 20) and (e/2, 15).
    let e = (-25.0f64 / 4.5).exp();
    let at_5_5 = (5.0 * e + 15.0 + 20.0 * e + 7.5 * e) / (e + 1.0 + e + 0.5 * e);
    // At (10, 10): poor = p = exp(-100 / 4.5), good = e, excellent =
    // delicious = 1: (p, 5), (e, 15), (1, 2*10 + 10 + 5 = 35), (1/2, 15).
    let p = (-100.0f64 / 4.5).exp();
    let at_10_10 = (5.0 * p + 15.0 * e + 35.0 + 7.5) / (p + e + 1.0 + 0.5);
    for (x, expected) in [([5.0, 5.0], at_5_5), ([10.0, 10.0], at_10_10)] {
        let decided = engine.decide(&x).expect("a decision")[0];
        assert!(
            (decided - expected).abs() < 1e-12,
            "{x:?}: {decided} vs {expected}"
        );
    }
    let wtsum = file.text.replace("'wtaver'", "'wtsum'");
    let mut summed = engine_of(&wtsum);
    let decided = summed.decide(&[5.0, 5.0]).expect("a decision")[0];
    let expected = 5.0 * e + 15.0 + 20.0 * e + 7.5 * e;
    assert!(
        (decided - expected).abs() < 1e-12,
        "{decided} vs {expected}"
    );
    // Everywhere on a grid, the term-grouped sums are MATLAB's per-rule ones.
    let rules = matlab_rules(&file.text);
    let mut worst: f64 = 0.0;
    for i in 0..=40 {
        for j in 0..=40 {
            let x = [i as f64 / 4.0, j as f64 / 4.0];
            for (sum, engine) in [(false, &mut engine), (true, &mut summed)] {
                let decided = engine.decide(&x).expect("a decision")[0];
                let expected = matlab_sugeno(&controller, &rules, &x, sum);
                worst = worst.max((decided - expected).abs() / expected.abs().max(1.0));
            }
        }
    }
    assert!(worst < 1e-13, "worst relative difference {worst}");
    println!("sugeno tipper: worst relative difference from the per-rule sums {worst:e}");
}

fn engine_of(text: &str) -> Engine {
    engine(&SourceFile::new("inline.fis", text.to_string()))
}

#[test]
fn sugeno_with_nothing_fired_gives_the_middle_of_the_range() {
    let text = source("tests/data/fis/sugeno_tipper.fis")
        .text
        .replace("1 1, 1 (1) : 2", "0 1, 1 (1) : 2")
        .replace("3 2, 3 (1) : 2", "0 2, 3 (1) : 2")
        .replace("2 0, 2 (1) : 1", "0 1, 2 (1) : 1")
        .replace("3 0, 2 (0.5) : 1", "0 2, 2 (0.5) : 1");
    // Food 5 is neither rancid nor delicious; the rules read only the food.
    for method in ["'wtaver'", "'wtsum'"] {
        let mut engine = engine_of(&text.replace("'wtaver'", method));
        assert_eq!(engine.decide(&[5.0, 5.0]).expect("a decision")[0], 15.0);
    }
}

/// One `[Rules]` line of the fixture, read here without the importer.
struct MatlabRule {
    inputs: Vec<i32>,
    outputs: Vec<i32>,
    weight: f64,
    and: bool,
}

fn matlab_rules(text: &str) -> Vec<MatlabRule> {
    let rules = text.split("[Rules]").nth(1).expect("a [Rules] section");
    rules
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let (inputs, rest) = line.split_once(',').expect("a comma");
            let (outputs, rest) = rest.split_once('(').expect("a weight");
            let (weight, connective) = rest.split_once(':').expect("a connective");
            let weight = weight.trim().trim_end_matches(')');
            let codes = |s: &str| {
                s.split_whitespace()
                    .map(|c| c.parse().expect("an index"))
                    .collect()
            };
            MatlabRule {
                inputs: codes(inputs),
                outputs: codes(outputs),
                weight: weight.trim().parse().expect("a weight"),
                and: connective.trim() == "1",
            }
        })
        .collect()
}

/// MATLAB's Mamdani evalfis as its documentation describes it, on the
/// imported membership functions (their formulas are tested against
/// MATLAB's by hand in `interchange::fis::shapes`).
fn matlab_evalfis(
    controller: &Controller,
    rules: &[MatlabRule],
    methods: &Methods,
    x: &[f64],
    rounding: Rounding,
) -> Vec<f64> {
    let and = |a: f64, b: f64| {
        if methods.and == "min" {
            a.min(b)
        } else {
            a * b
        }
    };
    let or = |a: f64, b: f64| {
        if methods.or == "max" {
            a.max(b)
        } else {
            a + b - a * b
        }
    };
    let imp = |a: f64, b: f64| {
        if methods.imp == "min" {
            a.min(b)
        } else {
            a * b
        }
    };
    let agg = |a: f64, b: f64| match methods.agg {
        "max" => a.max(b),
        "sum" => a + b,
        _ => a + b - a * b,
    };
    let firing: Vec<f64> = rules
        .iter()
        .map(|rule| {
            let mut degrees = rule
                .inputs
                .iter()
                .enumerate()
                .filter(|(_, c)| **c != 0)
                .map(|(i, &c)| {
                    let term = &controller.inputs[i].terms[c.unsigned_abs() as usize - 1];
                    let mu = term.shape.membership(x[i]);
                    if c < 0 { 1.0 - mu } else { mu }
                });
            let first = degrees.next().expect("a condition");
            let strength = degrees.fold(first, |a, b| if rule.and { and(a, b) } else { or(a, b) });
            strength * rule.weight
        })
        .collect();
    let mut decisions = Vec::new();
    for (j, output) in controller.outputs.iter().enumerate() {
        // MATLAB's linspace: min + k (max - min) / 100, the last exactly max;
        // bbfm's grid is min + k step, which can differ in the last bit.
        let points: Vec<f64> = (0..=100)
            .map(|k| match (rounding, k) {
                (Rounding::Bbfm, _) => output.min + k as f64 * output.step.expect("a step"),
                (Rounding::Matlab, 100) => output.max,
                (Rounding::Matlab, _) => output.min + k as f64 * (output.max - output.min) / 100.0,
            })
            .collect();
        // MATLAB aggregates in rule order; bbfm's tables group the rules by
        // their conclusion (in order of first appearance), and `sum` and
        // `probor` round differently in another order.
        let mut order: Vec<usize> = (0..rules.len())
            .filter(|&r| rules[r].outputs[j] != 0)
            .collect();
        if rounding == Rounding::Bbfm {
            let first = |term: i32| rules.iter().position(|r| r.outputs[j] == term);
            order.sort_by_key(|&r| first(rules[r].outputs[j]));
        }
        let set: Vec<f64> = points
            .iter()
            .map(|&y| {
                order.iter().fold(0.0, |s, &r| {
                    let term = &output.terms[rules[r].outputs[j] as usize - 1];
                    agg(s, imp(firing[r], term.shape.membership(y)))
                })
            })
            .collect();
        let total: f64 = set.iter().sum();
        if total == 0.0 {
            decisions.push((output.min + output.max) / 2.0);
            continue;
        }
        let height = set.iter().cloned().fold(0.0, f64::max);
        let maximal: Vec<f64> = points
            .iter()
            .zip(&set)
            .filter(|(_, m)| **m == height)
            .map(|(y, _)| *y)
            .collect();
        let by_magnitude = |smallest: bool| {
            let mut best = maximal[0];
            for &y in &maximal[1..] {
                if (smallest && y.abs() < best.abs()) || (!smallest && y.abs() > best.abs()) {
                    best = y;
                }
            }
            best
        };
        decisions.push(match methods.defuzz {
            "centroid" => points.iter().zip(&set).map(|(y, m)| y * m).sum::<f64>() / total,
            "bisector" => {
                let mut running = 0.0;
                let k = set.iter().position(|m| {
                    running += m;
                    running >= total / 2.0
                });
                points[k.expect("half the area")]
            }
            "mom" => maximal.iter().sum::<f64>() / maximal.len() as f64,
            "som" => by_magnitude(true),
            _ => by_magnitude(false),
        });
    }
    decisions
}

/// Whose floating-point rounding of the samples and the aggregation order.
#[derive(Clone, Copy, PartialEq)]
enum Rounding {
    Matlab,
    Bbfm,
}

struct Methods {
    and: &'static str,
    or: &'static str,
    imp: &'static str,
    agg: &'static str,
    defuzz: &'static str,
}

#[test]
fn every_shape_and_method_gives_matlabs_numbers() {
    let file = source("tests/data/fis/every_shape.fis");
    let rules = matlab_rules(&file.text);
    let (mut cases, mut worst_bisector, mut ties_moved) = (0, 0.0f64, 0);
    for and in ["min", "prod"] {
        for or in ["max", "probor"] {
            for imp in ["min", "prod"] {
                for agg in ["max", "sum", "probor"] {
                    for defuzz in ["centroid", "bisector", "mom", "som", "lom"] {
                        let methods = Methods {
                            and,
                            or,
                            imp,
                            agg,
                            defuzz,
                        };
                        let text = file
                            .text
                            .replace("AndMethod='min'", &format!("AndMethod='{and}'"))
                            .replace("OrMethod='max'", &format!("OrMethod='{or}'"))
                            .replace("ImpMethod='min'", &format!("ImpMethod='{imp}'"))
                            .replace("AggMethod='max'", &format!("AggMethod='{agg}'"))
                            .replace(
                                "DefuzzMethod='centroid'",
                                &format!("DefuzzMethod='{defuzz}'"),
                            );
                        let variant = SourceFile::new("every_shape.fis", text);
                        let (controller, diagnostics) = analyse(&variant);
                        let warnings = usize::from(defuzz == "bisector");
                        assert_eq!(
                            diagnostics.len(),
                            warnings,
                            "{}",
                            bbfm::render::render(&variant, &diagnostics)
                        );
                        let mut engine = Engine::new(bbfm::compile::compile(&controller));
                        for i in 0..=10 {
                            for k in 0..=10 {
                                let x = [i as f64, -5.0 + k as f64];
                                let decided = engine.decide(&x).expect("a decision").to_vec();
                                let expected = matlab_evalfis(
                                    &controller,
                                    &rules,
                                    &methods,
                                    &x,
                                    Rounding::Matlab,
                                );
                                let same_rounding = matlab_evalfis(
                                    &controller,
                                    &rules,
                                    &methods,
                                    &x,
                                    Rounding::Bbfm,
                                );
                                for (j, (a, b)) in decided.iter().zip(&expected).enumerate() {
                                    let output = &controller.outputs[j];
                                    let close = |b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
                                    if defuzz == "bisector" {
                                        // fuzzylite's bisector: at most one sample from MATLAB's.
                                        let step = (output.max - output.min) / 100.0;
                                        worst_bisector = worst_bisector.max((a - b).abs() / step);
                                        assert!(
                                            (a - b).abs() <= step * (1.0 + 1e-9),
                                            "{defuzz} at {x:?}: {a} vs {b}"
                                        );
                                    } else if !close(*b) && defuzz != "centroid" {
                                        // A maximum that is flat only up to rounding: the
                                        // last bit decides which samples tie.
                                        assert!(
                                            close(same_rounding[j]),
                                            "{and} {or} {imp} {agg} {defuzz} at {x:?}, output {j}: {a} vs MATLAB {b}"
                                        );
                                        ties_moved += 1;
                                    } else {
                                        assert!(
                                            close(*b),
                                            "{and} {or} {imp} {agg} {defuzz} at {x:?}, output {j}: {a} vs MATLAB {b}"
                                        );
                                    }
                                }
                                cases += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(cases, 120 * 121);
    println!(
        "bisector: at most {worst_bisector} samples from MATLAB's; mom/som/lom: {ties_moved} of {} decisions moved by rounding",
        cases * 2 * 3 / 5
    );
}

fn expected_codes(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("% expect:"))
        .map(|c| c.trim().to_string())
        .collect()
}

#[test]
fn every_broken_file_reports_exactly_its_defects() {
    insta::glob!(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/fis/broken"),
        "*.fis",
        |path| {
            let file = source(&relative(path));
            let (_, diagnostics) = analyse(&file);
            let codes: Vec<String> = diagnostics.iter().map(|d| d.code.to_string()).collect();
            assert_eq!(codes, expected_codes(&file.text), "{}", file.name);
            insta::assert_snapshot!(bbfm::render::render(&file, &diagnostics));
        }
    );
}

proptest! {
    #[test]
    fn import_never_panics_on_arbitrary_text(text in "\\PC{0,400}") {
        let _ = fis::import(&text);
    }

    #[test]
    fn import_never_panics_on_mutated_fixtures(
        which in 0usize..3,
        cut in 0usize..2000,
        len in 0usize..40,
        junk in "[ -~\\n]{0,20}",
    ) {
        let name = [
            "tests/data/fis/tipper.fis",
            "tests/data/fis/every_shape.fis",
            "tests/data/fis/sugeno_tipper.fis",
        ][which];
        let text = source(name).text;
        let mut at = cut.min(text.len());
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        let mut end = (at + len).min(text.len());
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let mutated = format!("{}{junk}{}", &text[..at], &text[end..]);
        let (controller, diagnostics) = fis::import(&mutated);
        // Whatever survives without errors must also compile and decide.
        let mut all = diagnostics;
        all.extend(bbfm::check::check(&controller));
        if !all.iter().any(Diagnostic::is_error) {
            let mut engine = Engine::new(bbfm::compile::compile(&controller));
            let inputs: Vec<f64> = controller.inputs.iter().map(|v| (v.min + v.max) / 2.0).collect();
            let _ = engine.decide(&inputs);
        }
    }
}
