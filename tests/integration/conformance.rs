//! Conformance with fuzzylite: every example engine pyfuzzylite 8.0.6 ships
//! (`fuzzylite/examples/**/*.fll`) whose constructs bbfm imports is run on
//! every row of its reference dataset (`.fld`: a header of variable names,
//! then inputs and outputs per row, `nan` when nothing fires), and every
//! output must be within 1e-6 of fuzzylite's (a NaN matches a NaN, an
//! infinity the same infinity: a Tsukamoto term at degree 0). The
//! files are read from the installed package, never copied here (licence).

use super::fuzzylite_examples::{agrees, engines, is_stale, name, reference_rows};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::source::SourceFile;
use std::path::Path;

/// Engines `bbfm import` refuses, with the reason: juggler names nine
/// output terms `out1mf` (fuzzylite's rules mean the last one), and a rule
/// file's names are unique.
const NOT_RULE_FILES: &[&str] = &["takagi_sugeno/matlab/juggler.fll"];

/// The engines that pass today; fewer is a regression.
const MINIMUM_PASSING: usize = 61;

enum Outcome {
    Skipped(String),
    Ran {
        rows: usize,
        mismatches: usize,
        first: Option<String>,
    },
}

fn run(fll: &Path, stale: bool) -> Outcome {
    let text = std::fs::read_to_string(fll).expect("readable engine");
    let source = SourceFile::new(fll.display().to_string(), text);
    let analysis = analyse_as(&source, Format::Fll);
    if let Some(error) = analysis.diagnostics.iter().find(|d| d.is_error()) {
        return Outcome::Skipped(format!("{} {}", error.code, error.message));
    }
    let inputs = analysis.controller.inputs.len();
    let mut engine = Engine::new(bbfm::compile::compile(&analysis.controller));
    // `bbfm import`: the engine as a rule file must decide bit for bit alike;
    // only the engines of `NOT_RULE_FILES` may be refused, by name.
    let mut rewritten = match bbfm::interchange::bbfm_text::write(&analysis.controller, "") {
        Ok(text) => {
            let rewritten = analyse_as(&SourceFile::new("rewritten.bbfm", text), Format::Bbfm);
            let errors: Vec<_> = rewritten
                .diagnostics
                .iter()
                .filter(|d| d.is_error())
                .collect();
            assert!(
                errors.is_empty(),
                "{}: its bbfm text has errors: {errors:?}",
                fll.display()
            );
            Some(Engine::new(bbfm::compile::compile(&rewritten.controller)))
        }
        Err(problems) => {
            let name = fll.display().to_string();
            assert!(
                NOT_RULE_FILES.iter().any(|n| name.ends_with(n)),
                "{name} cannot be written as bbfm: {problems:?}"
            );
            None
        }
    };
    let (mut rows, mut mismatches, mut first) = (0, 0, None);
    for (line_number, values) in reference_rows(fll, stale, inputs) {
        rows += 1;
        let decided = engine.decide(&values[..inputs]).map(|d| d.to_vec());
        let as_bbfm = match rewritten.as_mut() {
            Some(engine) => engine.decide(&values[..inputs]).map(|d| d.to_vec()),
            None => decided.clone(),
        };
        let same_bits = |a: &[f64], b: &[f64]| {
            a.iter()
                .map(|x| x.to_bits())
                .eq(b.iter().map(|x| x.to_bits()))
        };
        assert!(
            matches!((&decided, &as_bbfm), (Ok(a), Ok(b)) if same_bits(a, b)),
            "{} line {line_number}: FLL {decided:?}, as bbfm {as_bbfm:?}",
            fll.display(),
        );
        if !decided.as_ref().is_ok_and(|d| agrees(d, &values[inputs..])) {
            mismatches += 1;
            first.get_or_insert_with(|| format!("line {line_number}: {values:?} -> {decided:?}"));
        }
    }
    Outcome::Ran {
        rows,
        mismatches,
        first,
    }
}

#[test]
fn fuzzylite_examples_give_fuzzylite_numbers() {
    let Some((dir, found)) = engines("fuzzylite conformance") else {
        return;
    };
    let (mut passing, mut failing, mut skipped) = (0, Vec::new(), 0);
    println!("{:<48} {:>6} {:>10}  note", "engine", "rows", "mismatches");
    for fll in &found {
        let name = name(&dir, fll);
        let stale = is_stale(&name);
        match run(fll, stale) {
            Outcome::Skipped(reason) => {
                skipped += 1;
                println!("{name:<48} {:>6} {:>10}  skipped: {reason}", "-", "-");
            }
            Outcome::Ran {
                rows,
                mismatches,
                first,
            } => {
                if mismatches == 0 {
                    passing += 1;
                } else {
                    failing.push(name.clone());
                }
                let against = if stale {
                    "against pyfuzzylite itself (the .fld is stale) "
                } else {
                    ""
                };
                println!(
                    "{name:<48} {rows:>6} {mismatches:>10}  {against}{}",
                    first.unwrap_or_default()
                );
            }
        }
    }
    println!(
        "passed {passing}, failed {}, skipped {skipped} of {}",
        failing.len(),
        found.len()
    );
    assert!(failing.is_empty(), "engines with mismatches: {failing:?}");
    assert!(
        passing >= MINIMUM_PASSING,
        "only {passing} engines pass, expected {MINIMUM_PASSING}"
    );
}
