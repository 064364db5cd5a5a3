//! Defuzzifiers and operators against pyfuzzylite itself: the example
//! engines mostly use Centroid, Maximum and Minimum, so every example engine
//! bbfm imports whose outputs are all integral (not weighted) is changed in
//! its IR to each of fuzzylite's other integral defuzzifiers, to other
//! aggregation s-norms and to other implication t-norms, written back as
//! FLL, and the installed pyfuzzylite decides a subsample of the engine's
//! `.fld` input rows; bbfm's engine must agree within 1e-6 on every row (a
//! NaN matches a NaN).
//!
//! One Python start costs more than a variant's rows, so the variants are
//! run in two batches: each batch is one FLL engine holding every variant
//! side by side, its variables and rule blocks renamed with a prefix. Its
//! outputs are independent (a rule reads and writes only its own variant's
//! variables), so pyfuzzylite's numbers for a variant are those of the
//! variant alone; bbfm decides each variant's own controller.

use super::fuzzylite_examples::{agrees, engines, name, pyfuzzylite_outputs, reference_rows};
use bbfm::engine::Engine;
use bbfm::fuzzy::{Defuzzifier, SNorm, TNorm, Vocabulary};
use bbfm::interchange::fll;
use bbfm::ir::{Antecedent, Controller, Fusion};
use std::path::Path;

/// Rows per variant, spread evenly over the engine's dataset: enough to
/// reach ties and plateaus, few enough for a debug run of some seconds.
const ROWS: usize = 48;

/// The variants that agree today; fewer is a regression.
const MINIMUM_PASSING: usize = 374;

/// Variants where bbfm and pyfuzzylite disagree, as `(engine, variant,
/// reason)`; any other mismatch fails, and so does a listed one that agrees.
const KNOWN_MISMATCHES: &[(&str, &str, &str)] = &[];

/// One change to an engine's IR.
#[derive(Clone, Copy)]
enum Change {
    Defuzzifier(Defuzzifier),
    Aggregation(SNorm),
    Implication(TNorm),
}

const CHANGES: &[Change] = &[
    Change::Defuzzifier(Defuzzifier::Bisector),
    Change::Defuzzifier(Defuzzifier::MeanOfMaximum),
    Change::Defuzzifier(Defuzzifier::SmallestOfMaximum),
    Change::Defuzzifier(Defuzzifier::LargestOfMaximum),
    Change::Aggregation(SNorm::AlgebraicSum),
    Change::Aggregation(SNorm::BoundedSum),
    Change::Aggregation(SNorm::NormalizedSum),
    Change::Aggregation(SNorm::EinsteinSum),
    Change::Implication(TNorm::AlgebraicProduct),
    Change::Implication(TNorm::HamacherProduct),
    Change::Implication(TNorm::DrasticProduct),
];

impl Change {
    fn label(self) -> String {
        match self {
            Change::Defuzzifier(d) => format!("defuzzifier {}", d.name()),
            Change::Aggregation(s) => format!("aggregation {}", s.name()),
            Change::Implication(t) => format!("implication {}", t.name()),
        }
    }

    /// Applies the change to every output (or every rule block).
    fn apply(self, controller: &mut Controller) {
        match self {
            Change::Implication(t) => {
                for behaviour in &mut controller.behaviours {
                    behaviour.operators.implication = t;
                }
            }
            Change::Defuzzifier(_) | Change::Aggregation(_) => {
                let Fusion::Aggregate { outputs, .. } = &mut controller.fusion else {
                    unreachable!("only aggregate engines get variants")
                };
                for setting in outputs {
                    match self {
                        Change::Defuzzifier(d) => setting.defuzzifier = d,
                        Change::Aggregation(s) => setting.aggregation = s,
                        Change::Implication(_) => unreachable!(),
                    }
                }
            }
        }
    }
}

/// One variant of one engine, with the input rows both sides decide.
struct Variant {
    engine: String,
    label: String,
    controller: Controller,
    rows: Vec<Vec<f64>>,
}

/// The engine's imported controller if bbfm imports it and every output is
/// integral; `None` otherwise.
fn integral_engine(fll_path: &Path) -> Option<Controller> {
    let text = std::fs::read_to_string(fll_path).expect("readable engine");
    let (controller, diagnostics) = fll::import(&text);
    if diagnostics.iter().any(|d| d.is_error()) {
        return None;
    }
    match &controller.fusion {
        Fusion::Aggregate { outputs, .. }
            if outputs.iter().all(|o| !o.defuzzifier.is_weighted()) =>
        {
            Some(controller)
        }
        _ => None,
    }
}

/// `ROWS` input rows spread evenly over the dataset (repeated if it is shorter).
fn subsample(fll_path: &Path, inputs: usize) -> Vec<Vec<f64>> {
    let all = reference_rows(fll_path, false, 0);
    (0..ROWS)
        .map(|i| all[i * all.len() / ROWS].1[..inputs].to_vec())
        .collect()
}

/// Shifts the variable indices of a condition by the merged engine's offsets.
fn shift(antecedent: &mut Antecedent, inputs: usize, outputs: usize) {
    match antecedent {
        Antecedent::Is { input, .. } => *input += inputs,
        Antecedent::OutputIs { output, .. } => *output += outputs,
        Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => shift(inner, inputs, outputs),
        Antecedent::And(parts) | Antecedent::Or(parts) => {
            for part in parts {
                shift(part, inputs, outputs);
            }
        }
    }
}

/// The variants side by side as one aggregate controller, each one's names
/// prefixed with `v{index}_` so that they stay apart.
fn merge(variants: &[&Variant]) -> Controller {
    let mut merged = variants[0].controller.clone();
    merged.inputs.clear();
    merged.outputs.clear();
    merged.behaviours.clear();
    let (mut all_behaviours, mut all_settings, mut all_hedged) =
        (Vec::new(), Vec::new(), Vec::new());
    for (index, variant) in variants.iter().enumerate() {
        let mut part = variant.controller.clone();
        let (inputs, outputs, behaviours) = (
            merged.inputs.len(),
            merged.outputs.len(),
            merged.behaviours.len(),
        );
        for variable in part.inputs.iter_mut().chain(&mut part.outputs) {
            variable.name = format!("v{index}_{}", variable.name);
        }
        for behaviour in &mut part.behaviours {
            behaviour.name = format!("v{index}_{}", behaviour.name);
            for rule in &mut behaviour.rules {
                shift(&mut rule.antecedent, inputs, outputs);
                for consequent in &mut rule.consequents {
                    consequent.output += outputs;
                }
            }
        }
        let Fusion::Aggregate {
            behaviours: taking_part,
            outputs: settings,
            hedged_conclusions,
        } = part.fusion
        else {
            unreachable!("only aggregate engines get variants")
        };
        all_behaviours.extend(taking_part.iter().map(|b| b + behaviours));
        all_settings.extend(settings);
        all_hedged.extend(hedged_conclusions.into_iter().map(|mut h| {
            h.behaviour += behaviours;
            h
        }));
        merged.inputs.extend(part.inputs);
        merged.outputs.extend(part.outputs);
        merged.behaviours.extend(part.behaviours);
    }
    merged.fusion = Fusion::Aggregate {
        behaviours: all_behaviours,
        outputs: all_settings,
        hedged_conclusions: all_hedged,
    };
    merged
}

/// pyfuzzylite's outputs for each variant of the batch, row by row.
fn pyfuzzylite_batch(variants: &[&Variant], file: &Path) -> Vec<Vec<Vec<f64>>> {
    let merged = merge(variants);
    let text = fll::write(&merged).unwrap_or_else(|p| panic!("the batch exports: {p:?}"));
    std::fs::write(file, text).expect("the batch is written");
    let rows: Vec<Vec<f64>> = (0..ROWS)
        .map(|i| variants.iter().flat_map(|v| v.rows[i].clone()).collect())
        .collect();
    let computed = pyfuzzylite_outputs(file, &rows);
    assert_eq!(computed.len(), ROWS, "pyfuzzylite decides every row");
    let mut per_variant = Vec::new();
    let mut offset = 0;
    for variant in variants {
        let outputs = variant.controller.outputs.len();
        per_variant.push(
            computed
                .iter()
                .map(|row| row[offset..offset + outputs].to_vec())
                .collect(),
        );
        offset += outputs;
    }
    per_variant
}

/// The rows where bbfm disagrees, and the first one described.
fn compare(variant: &Variant, expected: &[Vec<f64>]) -> (usize, Option<String>) {
    let mut engine = Engine::new(bbfm::compile::compile(&variant.controller));
    let (mut mismatches, mut first) = (0, None);
    for (row, wanted) in variant.rows.iter().zip(expected) {
        let decided = engine.decide(row).map(|d| d.to_vec());
        if !decided.as_ref().is_ok_and(|d| agrees(d, wanted)) {
            mismatches += 1;
            first.get_or_insert_with(|| {
                format!("inputs {row:?}: bbfm {decided:?}, pyfuzzylite {wanted:?}")
            });
        }
    }
    (mismatches, first)
}

#[test]
fn other_defuzzifiers_and_norms_give_pyfuzzylite_numbers() {
    let Some((dir, found)) = engines("defuzzifier and norm conformance") else {
        return;
    };
    let mut variants = Vec::new();
    for fll_path in &found {
        let Some(controller) = integral_engine(fll_path) else {
            continue;
        };
        let rows = subsample(fll_path, controller.inputs.len());
        for change in CHANGES {
            let mut changed = controller.clone();
            change.apply(&mut changed);
            variants.push(Variant {
                engine: name(&dir, fll_path),
                label: change.label(),
                controller: changed,
                rows: rows.clone(),
            });
        }
    }
    let scratch = std::env::temp_dir().join(format!("bbfm-defuzzifiers-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("a scratch folder");
    let halves: Vec<&[Variant]> = variants.chunks(variants.len().div_ceil(2).max(1)).collect();
    let expected: Vec<Vec<Vec<f64>>> = std::thread::scope(|scope| {
        let runs: Vec<_> = halves
            .iter()
            .enumerate()
            .map(|(index, half)| {
                let file = scratch.join(format!("batch{index}.fll"));
                scope.spawn(move || pyfuzzylite_batch(&half.iter().collect::<Vec<_>>(), &file))
            })
            .collect();
        runs.into_iter()
            .flat_map(|run| run.join().expect("a batch runs"))
            .collect()
    });
    std::fs::remove_dir_all(&scratch).ok();

    let (mut passing, mut unexpected, mut known, mut fixed) = (0, Vec::new(), 0, Vec::new());
    println!(
        "{:<40} {:<34} {:>5} {:>10}  first mismatch",
        "engine", "variant", "rows", "mismatches"
    );
    for (variant, wanted) in variants.iter().zip(&expected) {
        let (mismatches, first) = compare(variant, wanted);
        let listed = KNOWN_MISMATCHES
            .iter()
            .find(|(e, v, _)| *e == variant.engine && *v == variant.label);
        let note = match (mismatches, listed) {
            (0, None) => {
                passing += 1;
                String::new()
            }
            (0, Some(_)) => {
                fixed.push(format!("{} / {}", variant.engine, variant.label));
                "agrees now: remove it from KNOWN_MISMATCHES".to_string()
            }
            (_, Some((_, _, reason))) => {
                known += 1;
                format!("known: {reason}; {}", first.unwrap_or_default())
            }
            (_, None) => {
                unexpected.push(format!("{} / {}", variant.engine, variant.label));
                first.unwrap_or_default()
            }
        };
        println!(
            "{:<40} {:<34} {:>5} {mismatches:>10}  {note}",
            variant.engine,
            variant.label,
            variant.rows.len()
        );
    }
    println!(
        "variants {}, passed {passing}, known mismatches {known}, new mismatches {}",
        variants.len(),
        unexpected.len()
    );
    assert!(
        unexpected.is_empty(),
        "variants with mismatches: {unexpected:?}"
    );
    assert!(
        fixed.is_empty(),
        "known mismatches that agree now: {fixed:?}"
    );
    assert!(
        passing >= MINIMUM_PASSING,
        "only {passing} variants pass, expected {MINIMUM_PASSING}"
    );
}
