//! FLL export: every pyfuzzylite example engine bbfm imports is exported and
//! imported again, and the second controller decides every row of the
//! engine's reference dataset bit for bit as the first (a NaN matches a
//! NaN); the IR itself comes back the same. The paper's controller, under
//! the lexicographic fusion, is refused with that construct named.

use super::common::build;
use super::fuzzylite_examples::{engines, name, reference_rows};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::interchange::fll;
use bbfm::source::SourceFile;

/// The engines that round-trip today; fewer is a regression.
const MINIMUM_ROUND_TRIPS: usize = 60;

/// Engines the exporter refuses, by name: juggler has nine output terms
/// named `out1mf` (fuzzylite's rules mean the last one), which the exporter
/// does not write as they read back only by fuzzylite's last-one rule.
const REFUSED: &[&str] = &["takagi_sugeno/matlab/juggler.fll"];

fn decisions(controller: &bbfm::ir::Controller, rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    let inputs = controller.inputs.len();
    rows.iter()
        .map(|row| {
            let decided = engine.decide(&row[..inputs]).expect("a decision");
            // NaN = NaN: every NaN counts as one bit pattern.
            let bits = |x: &f64| if x.is_nan() { u64::MAX } else { x.to_bits() };
            decided.iter().map(bits).collect()
        })
        .collect()
}

#[test]
fn exported_engines_decide_bit_for_bit_as_imported() {
    let Some((dir, found)) = engines("FLL export round trip") else {
        return;
    };
    let (mut round_trips, mut failed, mut skipped) = (0, Vec::new(), 0);
    println!("{:<48} {:>6} {:>10}  note", "engine", "rows", "mismatches");
    for path in found {
        let name = name(&dir, &path);
        let text = std::fs::read_to_string(&path).expect("readable engine");
        let analysis = analyse_as(&SourceFile::new(name.clone(), text), Format::Fll);
        if let Some(error) = analysis.diagnostics.iter().find(|d| d.is_error()) {
            skipped += 1;
            println!(
                "{name:<48} {:>6} {:>10}  skipped: {} {}",
                "-", "-", error.code, error.message
            );
            continue;
        }
        let exported = match fll::write(&analysis.controller) {
            Ok(exported) => exported,
            Err(problems) => {
                let problems: Vec<String> = problems.iter().map(ToString::to_string).collect();
                if REFUSED.contains(&name.as_str()) {
                    skipped += 1;
                } else {
                    failed.push(name.clone());
                }
                println!(
                    "{name:<48} {:>6} {:>10}  not exported: {problems:?}",
                    "-", "-"
                );
                continue;
            }
        };
        let (again, diagnostics) = fll::import(&exported);
        assert!(
            diagnostics.is_empty(),
            "{name}: {diagnostics:?}\n{exported}"
        );
        let same_ir =
            serde_json::to_string(&again).ok() == serde_json::to_string(&analysis.controller).ok();
        // Only the inputs matter here: both controllers decide the same rows.
        let rows: Vec<Vec<f64>> = reference_rows(&path, false, 0)
            .into_iter()
            .map(|(_, values)| values)
            .collect();
        let first = decisions(&analysis.controller, &rows);
        let second = decisions(&again, &rows);
        let mismatches = first.iter().zip(&second).filter(|(a, b)| a != b).count();
        if mismatches == 0 && same_ir {
            round_trips += 1;
        } else {
            failed.push(name.clone());
        }
        let note = if same_ir { "" } else { "the IR differs" };
        println!("{name:<48} {:>6} {mismatches:>10}  {note}", rows.len());
    }
    println!(
        "round trips {round_trips}, failed {}, skipped {skipped}",
        failed.len()
    );
    assert!(
        failed.is_empty(),
        "engines that do not round-trip: {failed:?}"
    );
    assert!(
        round_trips >= MINIMUM_ROUND_TRIPS,
        "only {round_trips} engines round-trip, expected {MINIMUM_ROUND_TRIPS}"
    );
}

#[test]
fn the_paper_controller_is_refused_naming_the_lexicographic_fusion() {
    let (controller, _) = build("rules/bbfm.bbfm");
    let problems = fll::write(&controller).expect_err("not expressible in FLL");
    assert!(
        problems
            .iter()
            .any(|p| p.about.is_none() && p.message.contains("the lexicographic fusion")),
        "{problems:?}"
    );
}
