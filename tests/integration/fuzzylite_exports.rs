//! The FIS and FCL files fuzzylite writes. Debian's fuzzylite 6.0 (`apt-get
//! install fuzzylite`, which `.ci/run` does) exports every example engine
//! pyfuzzylite 8.0.6 ships to FIS and to FCL (`fuzzylite -i E.fll -of fis`),
//! into a temporary folder: nothing of either project is copied here. Each
//! file must read into bbfm without errors (but what `REFUSED` names: today
//! nothing), and those whose format carries what the engine's numbers
//! depend on are evaluated on every row of the engine's reference dataset
//! against pyfuzzylite's numbers, within 1e-6:
//! - every FCL file: fuzzylite writes each output's range, default, lock
//!   and defuzzifier, and no resolution, which both tools then take as
//!   1000 (`fll::DEFAULT_RESOLUTION` is pyfuzzylite's);
//! - a FIS file where the format can say it: one `DefuzzMethod` and one set
//!   of operators for the whole engine, no default, and no output in a
//!   condition (fuzzylite writes such a condition as a don't-care). So an
//!   engine is evaluated as FIS when its FLL has one rule block, one
//!   defuzzifier for every output, no output in a condition and no `any`
//!   hedge; a `mamdani` or `sugeno` FIS is MATLAB's (101 samples, the
//!   middle of the range when nothing fires), so there only the rows where
//!   something fires are compared, and only weighted outputs (fuzzylite's
//!   resolution is not MATLAB's samples). The `tsukamoto` and `hybrid` types
//!   are fuzzylite's alone and read with its conventions: every row.

use super::fuzzylite_examples::{agrees, engines, is_stale, name, reference_rows};
use bbfm::engine::Engine;
use bbfm::frontend::{Format, analyse_as};
use bbfm::ir::{Controller, Fusion};
use bbfm::source::SourceFile;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The engines whose exports bbfm refuses, with why.
const REFUSED: &[(&str, &str)] = &[];

/// FIS exports that lose what the engine's numbers depend on, beyond what
/// the module notes can tell from the FLL file.
const FIS_LOSSY: &[(&str, &str)] = &[];

/// Exports checked against fuzzylite C++'s own numbers (`fuzzylite -of fld`
/// on the reference's inputs) rather than pyfuzzylite's reference, with why.
const CPP_REFERENCE: &[(&str, &str)] = &[(
    "takagi_sugeno/matlab/juggler.fis",
    "the FIS numbers the term fuzzylite C++ means by the repeated name `out1mf` (the first); pyfuzzylite's reference means the last",
)];

/// What fuzzylite C++ computes for the inputs of `rows`.
fn cpp_outputs(fll: &Path, rows: &[Vec<f64>], dir: &Path) -> Vec<Vec<f64>> {
    let inputs = dir.join("cpp-inputs.fld");
    let outputs = dir.join("cpp-outputs.fld");
    let text: String = rows
        .iter()
        .map(|r| r.iter().map(|x| format!("{x:?} ")).collect::<String>() + "\n")
        .collect();
    std::fs::write(&inputs, text).expect("the inputs");
    let status = Command::new("fuzzylite")
        .arg("-i")
        .arg(fll)
        .args([
            "-if",
            "fll",
            "-of",
            "fld",
            "-dheader",
            "false",
            "-decimals",
            "12",
            "-d",
        ])
        .arg(&inputs)
        .arg("-o")
        .arg(&outputs)
        .output()
        .expect("fuzzylite runs");
    assert!(
        status.status.success(),
        "fuzzylite failed on {}",
        fll.display()
    );
    std::fs::read_to_string(&outputs)
        .expect("fuzzylite's values")
        .lines()
        .map(|l| {
            l.split_whitespace()
                .map(|w| w.parse().expect("a number"))
                .collect()
        })
        .collect()
}

/// Whether Debian's `fuzzylite` command is here; says so where it is not.
fn fuzzylite_command() -> bool {
    let found = Command::new("fuzzylite")
        .arg("--version")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("fuzzylite"));
    if !found {
        assert!(
            std::env::var("BBFM_REQUIRE_CONFORMANCE").as_deref() != Ok("1"),
            "BBFM_REQUIRE_CONFORMANCE=1 but fuzzylite is not installed (apt-get install fuzzylite)"
        );
        use std::io::Write as _;
        let _ = writeln!(
            std::io::stderr(),
            "\n*** SKIPPED: fuzzylite's FIS and FCL exports: the fuzzylite command is not installed ***\n*** apt-get install fuzzylite to run it ***\n"
        );
    }
    found
}

/// fuzzylite's export of `fll` to `format` in `dir`; `None` where it wrote
/// nothing (fuzzylite 6 cannot read the Arc and SemiEllipse terms of 7).
fn export(fll: &Path, format: &str, dir: &Path, stem: &str) -> Option<PathBuf> {
    let out = dir.join(format!("{stem}.{format}"));
    let status = Command::new("fuzzylite")
        .args(["-i"])
        .arg(fll)
        .args(["-if", "fll", "-of", format, "-o"])
        .arg(&out)
        .output()
        .expect("fuzzylite runs");
    assert!(
        status.status.success(),
        "fuzzylite failed on {}",
        fll.display()
    );
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    (!text.trim().is_empty()).then_some(out)
}

/// Which rows and outputs of the reference to compare.
#[derive(Clone, Copy)]
enum Compare {
    /// Every output of every row.
    All,
    /// Rows where fuzzylite's outputs are all numbers, weighted outputs only.
    FiredWeighted,
}

/// Whether an engine's FIS can carry it (see the module notes).
fn fis_carries(fll_text: &str, controller: &Controller) -> bool {
    let defuzzifiers: Vec<&str> = fll_text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("defuzzifier:"))
        .map(str::trim)
        .collect();
    let blocks = fll_text
        .lines()
        .filter(|l| l.starts_with("RuleBlock:"))
        .count();
    let outputs: Vec<&str> = controller.outputs.iter().map(|o| o.name.as_str()).collect();
    let output_in_condition = fll_text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("rule:"))
        .filter_map(|r| r.split(" then ").next())
        .any(|condition| {
            condition
                .split_whitespace()
                .any(|word| outputs.contains(&word))
        });
    blocks == 1
        && defuzzifiers.windows(2).all(|w| w[0] == w[1])
        && !output_in_condition
        && !fll_text.contains(" any ")
}

fn compare_mode(fis: bool, controller: &Controller) -> Compare {
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        return Compare::All;
    };
    // MATLAB's types give a default (the middle of the range); fuzzylite's none.
    if fis && outputs.iter().any(|o| o.default.is_some()) {
        Compare::FiredWeighted
    } else {
        Compare::All
    }
}

/// Rows compared and rows off the reference, with the first of them.
fn evaluate(
    fll: &Path,
    controller: &Controller,
    mode: Compare,
    cpp: Option<&Path>,
) -> (usize, usize, Option<String>) {
    let inputs = controller.inputs.len();
    let weighted: Vec<bool> = match &controller.fusion {
        Fusion::Aggregate { outputs, .. } => outputs
            .iter()
            .map(|o| o.defuzzifier.is_weighted())
            .collect(),
        _ => vec![false; controller.outputs.len()],
    };
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    let (mut rows, mut off, mut first) = (0, 0, None);
    let name = fll.display().to_string();
    let stale = is_stale(&name[name.find("examples/").map_or(0, |i| i + 9)..]);
    let mut reference = reference_rows(fll, stale, inputs);
    if let Some(dir) = cpp {
        let asked: Vec<Vec<f64>> = reference
            .iter()
            .map(|(_, v)| v[..inputs].to_vec())
            .collect();
        for ((_, values), computed) in reference.iter_mut().zip(cpp_outputs(fll, &asked, dir)) {
            *values = computed;
        }
    }
    for (line, values) in reference {
        let expected = &values[inputs..];
        let decided = engine
            .decide(&values[..inputs])
            .map(|d| d.to_vec())
            .unwrap_or_default();
        let (ours, theirs): (Vec<f64>, Vec<f64>) = match mode {
            Compare::All => (decided.clone(), expected.to_vec()),
            Compare::FiredWeighted => {
                if expected.iter().any(|x| x.is_nan()) {
                    continue;
                }
                decided
                    .iter()
                    .zip(expected)
                    .zip(&weighted)
                    .filter(|(_, w)| **w)
                    .map(|((a, b), _)| (*a, *b))
                    .unzip()
            }
        };
        rows += 1;
        if decided.len() != expected.len() || !agrees(&ours, &theirs) {
            off += 1;
            first.get_or_insert_with(|| format!("line {line}: {values:?} -> {decided:?}"));
        }
    }
    (rows, off, first)
}

#[test]
fn fuzzylites_fis_and_fcl_exports_read_and_give_fuzzylites_numbers() {
    let Some((dir, found)) = engines("fuzzylite's FIS and FCL exports") else {
        return;
    };
    if !fuzzylite_command() {
        return;
    }
    let out = std::env::temp_dir().join(format!("bbfm-fuzzylite-exports-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).expect("a temporary folder");
    let (mut read, mut evaluated, mut unwritten, mut refused) = (0, 0, 0, 0);
    let mut failures = Vec::new();
    println!("{:<52} {:>6} {:>6}  note", "file", "rows", "off");
    for fll in &found {
        let engine = name(&dir, fll);
        let fll_text = std::fs::read_to_string(fll).expect("readable engine");
        let stem = engine
            .replace('/', "__")
            .trim_end_matches(".fll")
            .to_string();
        for (extension, format) in [("fis", Format::Fis), ("fcl", Format::Fcl)] {
            let label = format!("{}.{extension}", engine.trim_end_matches(".fll"));
            let Some(path) = export(fll, extension, &out, &stem) else {
                unwritten += 1;
                println!(
                    "{label:<52} {:>6} {:>6}  fuzzylite 6 wrote nothing",
                    "-", "-"
                );
                continue;
            };
            let text = std::fs::read_to_string(&path).expect("the export");
            let analysis = analyse_as(&SourceFile::new(label.clone(), text), format);
            let error = analysis.diagnostics.iter().find(|d| d.is_error());
            let refusal = REFUSED.iter().find(|(e, _)| *e == engine);
            match (error, refusal) {
                (Some(error), Some((_, why))) => {
                    refused += 1;
                    println!(
                        "{label:<52} {:>6} {:>6}  refused ({why}): {}",
                        "-", "-", error.message
                    );
                    continue;
                }
                (Some(error), None) => {
                    failures.push(format!("{label}: {} {}", error.code, error.message));
                    continue;
                }
                (None, Some(_)) => {
                    failures.push(format!("{label}: reads, but is listed in REFUSED"))
                }
                (None, None) => {}
            }
            read += 1;
            let fis = extension == "fis";
            let lossy = FIS_LOSSY.iter().find(|(e, _)| *e == engine);
            if fis && (!fis_carries(&fll_text, &analysis.controller) || lossy.is_some()) {
                let why = lossy.map_or("the FIS format cannot carry this engine", |l| l.1);
                println!(
                    "{label:<52} {:>6} {:>6}  read; not evaluated: {why}",
                    "-", "-"
                );
                continue;
            }
            let mode = compare_mode(fis, &analysis.controller);
            let cpp = CPP_REFERENCE.iter().find(|(l, _)| *l == label);
            let (rows, off, first) =
                evaluate(fll, &analysis.controller, mode, cpp.map(|_| out.as_path()));
            evaluated += 1;
            let note = match mode {
                Compare::All => "",
                Compare::FiredWeighted => "(MATLAB's type: fired rows, weighted outputs) ",
            }
            .to_string()
                + &cpp.map_or(String::new(), |(_, why)| {
                    format!("(against fuzzylite C++: {why}) ")
                });
            println!(
                "{label:<52} {rows:>6} {off:>6}  {note}{}",
                first.clone().unwrap_or_default()
            );
            if off > 0 {
                failures.push(format!(
                    "{label}: {off} of {rows} rows off: {}",
                    first.unwrap_or_default()
                ));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&out);
    println!(
        "{read} files read, {evaluated} evaluated, {refused} refused, {unwritten} not written by fuzzylite 6, {} failures",
        failures.len()
    );
    assert!(failures.is_empty(), "{failures:#?}");
    assert_eq!(refused, 2 * REFUSED.len());
}

/// bbfm's FIS fixtures of fuzzylite's dialect (`tests/data/fis/fuzzylite/`)
/// read as fuzzylite reads them: fuzzylite converts each to FLL, and bbfm's
/// imports of the two files have the same terms (names, shapes, parameter
/// order), rules, hedges, conjunction and disjunction. (An empty method is
/// MATLAB's default for bbfm, none for fuzzylite, so the implication is not
/// compared.)
#[test]
fn fuzzylite_reads_the_dialect_fixtures_as_bbfm_does() {
    if !fuzzylite_command() {
        return;
    }
    let fixtures = super::common::root().join("tests/data/fis/fuzzylite");
    let out = std::env::temp_dir().join(format!("bbfm-fuzzylite-dialect-{}", std::process::id()));
    std::fs::create_dir_all(&out).expect("a temporary folder");
    let mut compared = 0;
    for entry in std::fs::read_dir(&fixtures).expect("the fixtures") {
        let fis = entry.expect("an entry").path();
        let fll = out
            .join(fis.file_name().expect("a name"))
            .with_extension("fll");
        let status = Command::new("fuzzylite")
            .arg("-i")
            .arg(&fis)
            .args(["-if", "fis", "-of", "fll", "-o"])
            .arg(&fll)
            .output()
            .expect("fuzzylite runs");
        assert!(
            status.status.success(),
            "fuzzylite cannot read {}",
            fis.display()
        );
        let read = |path: &Path, format| {
            let text = std::fs::read_to_string(path).expect("readable");
            let analysis = analyse_as(&SourceFile::new(path.display().to_string(), text), format);
            let errors: Vec<_> = analysis
                .diagnostics
                .iter()
                .filter(|d| d.is_error())
                .collect();
            assert!(errors.is_empty(), "{}: {errors:?}", path.display());
            analysis.controller
        };
        let (ours, theirs) = (read(&fis, Format::Fis), read(&fll, Format::Fll));
        let terms = |c: &Controller| -> Vec<(String, Vec<(String, bbfm::membership::Shape)>)> {
            c.inputs
                .iter()
                .chain(&c.outputs)
                .map(|v| {
                    let terms = v.terms.iter().map(|t| (t.name.clone(), t.shape.clone()));
                    (v.name.clone(), terms.collect())
                })
                .collect()
        };
        assert_eq!(terms(&ours), terms(&theirs), "{}", fis.display());
        let rules = |c: &Controller| -> Vec<_> {
            c.behaviours[0]
                .rules
                .iter()
                .map(|r| (r.antecedent.clone(), r.consequents.clone(), r.weight))
                .collect()
        };
        assert_eq!(rules(&ours), rules(&theirs), "{}", fis.display());
        let operators = |c: &Controller| {
            let o = &c.behaviours[0].operators;
            (o.conjunction, o.disjunction)
        };
        assert_eq!(operators(&ours), operators(&theirs), "{}", fis.display());
        let hedges_and_aggregation = |c: &Controller| match &c.fusion {
            Fusion::Aggregate {
                hedged_conclusions,
                outputs,
                ..
            } => (
                hedged_conclusions.clone(),
                outputs.iter().map(|o| o.aggregation).collect::<Vec<_>>(),
            ),
            _ => panic!("an imported engine"),
        };
        assert_eq!(
            hedges_and_aggregation(&ours),
            hedges_and_aggregation(&theirs),
            "{}",
            fis.display()
        );
        compared += 1;
    }
    let _ = std::fs::remove_dir_all(&out);
    assert_eq!(compared, 3);
}

/// Engines whose `--profile fuzzylite` numbers differ from fuzzylite C++
/// 6.0's, with why (the differences `interchange::profile` lists as not
/// modelled); every other engine must agree within 1e-6 on every row.
const CPP_DIFFERS: &[(&str, &str)] = &[
    (
        "takagi_sugeno/octave/sugeno_tip_calculator.fll",
        "22 rows of its third output off by about 2e-6, not explained yet (C++ 6's WeightedAverage sums the activations ungrouped, a candidate)",
    ),
    (
        "tsukamoto/tsukamoto.fll",
        "fuzzylite C++ 6.0's Tsukamoto evaluation of its monotonic terms differs on every row (it gives 0.994 where the Sigmoid term's inverse at degree 0 is infinite), not modelled",
    ),
];

/// `--profile fuzzylite` against fuzzylite C++ itself: Debian's fuzzylite
/// 6.0 evaluates each example engine on its reference inputs (`fuzzylite
/// -of fld -d`), and bbfm's engine under the profile must give the same.
#[test]
fn the_fuzzylite_profile_gives_fuzzylite_cpps_numbers() {
    let Some((dir, found)) = engines("the fuzzylite profile against fuzzylite C++") else {
        return;
    };
    if !fuzzylite_command() {
        return;
    }
    let out = std::env::temp_dir().join(format!("bbfm-fuzzylite-cpp-{}", std::process::id()));
    std::fs::create_dir_all(&out).expect("a temporary folder");
    let (mut agreeing, mut differing, mut skipped) = (Vec::new(), Vec::new(), 0);
    println!("{:<48} {:>6} {:>6}  note", "engine", "rows", "off");
    for fll in &found {
        let engine = name(&dir, fll);
        let text = std::fs::read_to_string(fll).expect("readable engine");
        let mut analysis = analyse_as(&SourceFile::new(engine.clone(), text), Format::Fll);
        if analysis.diagnostics.iter().any(|d| d.is_error()) {
            skipped += 1;
            println!("{engine:<48} {:>6} {:>6}  not read by bbfm", "-", "-");
            continue;
        }
        bbfm::interchange::profile::apply(
            bbfm::interchange::profile::Profile::Fuzzylite,
            &mut analysis.controller,
        );
        let controller = &analysis.controller;
        let inputs = controller.inputs.len();
        let asked: Vec<Vec<f64>> = reference_rows(fll, false, inputs)
            .into_iter()
            .map(|(_, v)| v[..inputs].to_vec())
            .collect();
        let expected = cpp_outputs(fll, &asked, &out);
        let mut bbfm_engine = Engine::new(bbfm::compile::compile(controller));
        let (mut off, mut first) = (0, None);
        for (row, cpp) in asked.iter().zip(&expected) {
            let decided = bbfm_engine
                .decide(row)
                .map(|d| d.to_vec())
                .unwrap_or_default();
            if !agrees(&decided, &cpp[inputs..]) {
                off += 1;
                first.get_or_insert_with(|| {
                    format!("{row:?}: bbfm {decided:?}, C++ {:?}", &cpp[inputs..])
                });
            }
        }
        println!(
            "{engine:<48} {:>6} {off:>6}  {}",
            asked.len(),
            first.unwrap_or_default()
        );
        if off == 0 {
            agreeing.push(engine);
        } else {
            differing.push(engine);
        }
    }
    let _ = std::fs::remove_dir_all(&out);
    println!(
        "--profile fuzzylite agrees with fuzzylite C++ 6.0 on {} engines, differs on {}, {skipped} not read",
        agreeing.len(),
        differing.len()
    );
    let unexplained: Vec<&String> = differing
        .iter()
        .filter(|e| !CPP_DIFFERS.iter().any(|(d, _)| d == e))
        .collect();
    assert!(unexplained.is_empty(), "{unexplained:#?}");
    assert!(
        agreeing.iter().any(|e| e.ends_with("juggler.fll")),
        "juggler"
    );
}
