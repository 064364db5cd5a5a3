//! `--profile jfuzzylogic` against jFuzzyLogic itself: bbfm's own FCL
//! fixtures of each class jFuzzyLogic reads (`tests/data/fcl/jfuzzylogic/
//! reference/*.fcl`: point lists and an output without RANGE under a
//! DEFAULT; its shape keywords, no DEFAULT, PROD, SUM, NOT and a weight;
//! RANGE in the declarations, BSUM) and the numbers jFuzzyLogic computed for
//! them on grids of inputs, rows in order (`*.fld`, made by
//! `scripts/jfuzzylogic/reference.sh`, which builds jFuzzyLogic from its
//! public source and skips without Java). Every output within 1e-6. The
//! same files without the profile (pyfuzzylite's 1000 midpoints, no lock)
//! are off, so the profile is what makes them agree.

use super::fuzzylite_examples::{TOLERANCE, agrees};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::interchange::profile::{Profile, apply};
use bbfm::source::SourceFile;

const FIXTURES: &[&str] = &[
    "points_default",
    "shapes_last_value",
    "ranges_in_declarations",
];

fn text_of(name: &str) -> String {
    let dir = super::common::root().join("tests/data/fcl/jfuzzylogic/reference");
    std::fs::read_to_string(dir.join(format!("{name}.fcl"))).expect("the fixture")
}

/// Rows compared, rows within the tolerance, and the largest difference.
fn run(name: &str, profile: Option<Profile>) -> (usize, usize, f64) {
    let dir = super::common::root().join("tests/data/fcl/jfuzzylogic/reference");
    let text = std::fs::read_to_string(dir.join(format!("{name}.fcl"))).expect("the fixture");
    let analysis = analyse_as(&SourceFile::new(format!("{name}.fcl"), text), Format::Fcl);
    let errors: Vec<_> = analysis
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .collect();
    assert!(errors.is_empty(), "{name}: {errors:?}");
    let mut controller = analysis.controller;
    if let Some(profile) = profile {
        let universes = bbfm::interchange::fcl::jfuzzylogic_universes(&text_of(name), &controller);
        bbfm::interchange::profile::apply_universes(&mut controller, &universes);
        apply(profile, &mut controller);
    }
    let inputs = controller.inputs.len();
    let mut engine = Engine::new(bbfm::compile::compile(&controller));
    let data = std::fs::read_to_string(dir.join(format!("{name}.fld"))).expect("the reference");
    let (mut rows, mut agreeing, mut worst) = (0, 0, 0.0f64);
    for line in data.lines().skip(1) {
        let values: Vec<f64> = line
            .split_whitespace()
            .map(|w| w.parse().expect("a number"))
            .collect();
        let decided = engine.decide(&values[..inputs]).expect("a decision");
        rows += 1;
        if agrees(decided, &values[inputs..]) {
            agreeing += 1;
        }
        for (a, b) in decided.iter().zip(&values[inputs..]) {
            if a.is_finite() && b.is_finite() {
                worst = worst.max((a - b).abs());
            }
        }
    }
    (rows, agreeing, worst)
}

#[test]
fn the_jfuzzylogic_profile_gives_jfuzzylogics_numbers() {
    for name in FIXTURES {
        let (rows, agreeing, worst) = run(name, Some(Profile::Jfuzzylogic));
        println!(
            "{name:<24} {rows:>4} rows, {agreeing:>4} within {TOLERANCE}, largest difference {worst:e}"
        );
        assert!(rows > 40, "{name}: {rows} rows");
        assert_eq!(agreeing, rows, "{name}: largest difference {worst:e}");
    }
}

#[test]
fn without_the_profile_the_fixtures_are_off_jfuzzylogic() {
    for name in FIXTURES {
        let (rows, agreeing, worst) = run(name, None);
        assert!(
            agreeing < rows,
            "{name}: every row agrees without the profile"
        );
        assert!(worst > TOLERANCE, "{name}");
    }
}
