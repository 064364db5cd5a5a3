//! `bbfm export --to c`: the generated header, compiled by the system C
//! compiler, decides exactly (bit for bit) as `Engine::decide` does.

use super::common::bbfm;

use super::common::{SplitMix, build};
use bbfm::compile::{Tables, compile};
use bbfm::engine::Engine;
use bbfm::export::c;
use bbfm::ir::Controller;
use bbfm::membership::Shape;
use std::io::Write as _;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// A driver that reads rows of inputs from stdin and prints each decision
/// with 17 significant digits (`nan` when decide refuses the row).
const DRIVER: &str = r#"#include <stdio.h>
#include "controller.h"

int main(void)
{
    double in[PFX_N_INPUTS], out[PFX_N_OUTPUTS];
    int i;
    for (;;) {
        for (i = 0; i < PFX_N_INPUTS; i++) {
            if (scanf("%lf", &in[i]) != 1) return 0;
        }
        if (pfx_decide(in, out) != PFX_OK) {
            printf("nan\n");
            continue;
        }
        for (i = 0; i < PFX_N_OUTPUTS; i++) printf(i ? " %.17g" : "%.17g", out[i]);
        printf("\n");
    }
}
"#;

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-export-c-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Writes the header and the driver, compiles them with `cc` and returns the program.
fn compile_driver(tables: &Tables, name: &str) -> PathBuf {
    let dir = scratch_dir(name);
    let prefix = format!("t_{name}");
    let header = c::header(
        tables,
        &c::Options {
            prefix: prefix.clone(),
            source: name.to_string(),
        },
    )
    .expect("a valid prefix");
    std::fs::write(dir.join("controller.h"), &header.text).expect("write header");
    let driver = DRIVER
        .replace("PFX", &prefix.to_ascii_uppercase())
        .replace("pfx", &prefix);
    std::fs::write(dir.join("driver.c"), driver).expect("write driver");
    let program = dir.join("driver");
    let compiled = Command::new("cc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-O2",
        ])
        .arg(dir.join("driver.c"))
        .arg("-o")
        .arg(&program)
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run the C compiler `cc` ({e}): these tests need a C99 compiler such as gcc"
            )
        });
    assert!(
        compiled.status.success(),
        "cc failed on the header of {name}:\n{}",
        String::from_utf8_lossy(&compiled.stderr)
    );
    program
}

/// Runs every row through the program in one process.
fn run_driver(program: &PathBuf, rows: &[Vec<f64>]) -> Vec<String> {
    let mut input = String::new();
    for row in rows {
        let values: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        input.push_str(&values.join(" "));
        input.push('\n');
    }
    let mut child = Command::new(program)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the driver runs");
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let output = child.wait_with_output().expect("the driver ends");
    writer.join().expect("writer").expect("stdin written");
    assert!(output.status.success(), "the driver failed");
    String::from_utf8(output.stdout)
        .expect("utf-8")
        .lines()
        .map(str::to_string)
        .collect()
}

/// Requires the C decisions to be the engine's, bit for bit; returns how
/// many rows were decided (not refused).
fn assert_same_decisions(tables: Tables, name: &str, rows: &[Vec<f64>]) -> usize {
    let program = compile_driver(&tables, name);
    let lines = run_driver(&program, rows);
    assert_eq!(lines.len(), rows.len(), "one line per row");
    let mut engine = Engine::new(tables);
    let mut decided = 0;
    for (row, line) in rows.iter().zip(&lines) {
        match engine.decide(row) {
            Err(_) => assert_eq!(line, "nan", "{name}: the engine refused {row:?}"),
            Ok(expected) => {
                let found: Vec<f64> = line
                    .split(' ')
                    .map(|v| v.parse().unwrap_or_else(|_| panic!("{name}: `{line}`")))
                    .collect();
                let same = found.len() == expected.len()
                    && found
                        .iter()
                        .zip(expected)
                        .all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(
                    same,
                    "{name}: inputs {row:?}: C {found:?}, engine {expected:?}"
                );
                decided += 1;
            }
        }
    }
    decided
}

/// Random rows for a controller: mostly inside the universes, some beyond
/// them, on their ends, at term parameters (peaks, crossings), infinite or
/// NaN, and mirrored pairs for symmetric ties.
fn rows(tables: &Tables, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix(seed);
    let mut rows = Vec::with_capacity(count);
    while rows.len() < count {
        let row: Vec<f64> = tables
            .inputs
            .iter()
            .map(|input| {
                let span = input.max - input.min;
                let terms = &tables.input_terms[input.first_term..][..input.term_names.len()];
                match rng.next_u64() % 100 {
                    0 => f64::INFINITY,
                    1 => f64::NEG_INFINITY,
                    2..=4 => input.min,
                    5..=7 => input.max,
                    8..=15 => {
                        let term = &terms[rng.next_u64() as usize % terms.len()];
                        let params = term.parameters();
                        params[rng.next_u64() as usize % params.len()]
                    }
                    // Coarse values make exact ties between rules likely.
                    16..=35 => (rng.uniform(input.min, input.max) * 20.0).round() / 20.0,
                    36..=50 => rng.uniform(input.min - 0.5 * span, input.max + 0.5 * span),
                    _ => rng.uniform(input.min, input.max),
                }
            })
            .collect();
        rows.push(row);
    }
    for row in rows.iter_mut().step_by(997) {
        row[0] = f64::NAN;
    }
    rows
}

/// For `rules/bbfm.bbfm`: each row with its mirror image (d_l and d_r
/// swapped, alpha negated), and rows with alpha = 0 and d_l = d_r.
fn with_mirrors(tables: &Tables, mut rows: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let index = |name: &str| {
        tables
            .inputs
            .iter()
            .position(|i| i.name == name)
            .expect("an input of rules/bbfm.bbfm")
    };
    let (left, right, alpha) = (index("d_l"), index("d_r"), index("alpha"));
    let half = rows.len() / 2;
    for k in 0..half / 2 {
        let mut mirrored = rows[k].clone();
        mirrored.swap(left, right);
        mirrored[alpha] = -mirrored[alpha];
        rows[half + k] = mirrored;
    }
    for row in rows.iter_mut().skip(3).step_by(11) {
        row[alpha] = 0.0;
        row[right] = row[left];
    }
    rows
}

fn bbfm_tables(fusion: Option<&str>) -> Tables {
    let (mut controller, tables) = build("rules/bbfm.bbfm");
    match fusion {
        None => tables,
        Some(name) => {
            controller.select_fusion(name).expect("a named fusion");
            compile(&controller)
        }
    }
}

#[test]
fn bbfm_default_fusion_in_c_decides_as_the_engine() {
    let tables = bbfm_tables(None);
    let rows = with_mirrors(&tables, rows(&tables, 6000, 7));
    let decided = assert_same_decisions(tables, "lexicographic", &rows);
    assert!(decided > 5000, "{decided} decided rows");
}

#[test]
fn bbfm_blend_fusions_in_c_decide_as_the_engine() {
    for (fusion, seed) in [("cdb", 11), ("combine_then_defuzzify", 12)] {
        let tables = bbfm_tables(Some(fusion));
        let rows = with_mirrors(&tables, rows(&tables, 5200, seed));
        let decided = assert_same_decisions(tables, fusion, &rows);
        assert!(decided > 5000, "{fusion}: {decided} decided rows");
    }
}

/// Every shape of `membership::SHAPES` as an input and an output term, an
/// expression rule with a weight, every tie-break and every defuzzifier.
const EVERY_SHAPE: &str = "
input x in [-2, 2] {
  G = gaussian(0, 0.5)
  S = sigmoid(4, 0.5)
  T = triangle(-1.5, -0.5, 0.5)
  P = trapezoid(-2, -1.5, -1, 0)
  Z = zshape(-1, 0)
  H = sshape(0.5, 1.5)
  O = singleton(0)
}
input v in [0, 1] { L = sshape(0.2, 0.6)  D = zshape(0.3, 0.8) }
output y in [-1, 1] step 0.05 {
  A = triangle(-1, -0.5, 0)
  B = trapezoid(-0.2, 0, 0.3, 0.6)
  C = singleton(0.8)
  E = gaussian(0.5, 0.2)
}
output w in [0, 2] step 0.1 {
  F = sigmoid(-8, 0.6)
  I = zshape(0.2, 1)
  J = sshape(1, 1.8)
}
behaviour first {
  threshold 0.1
  rule r1: if x is G and v is L then y is B, w is I
  rule r2: if (x is S or x is H) and not v is D then y is E, w is J with 0.7
  rule r3: if x is T or x is P then y is A with 0.9
  rule r4: if x is O then y is C, w is F
}
behaviour second {
  rule s1: if x is Z then y is A, w is F
  rule s2: if not (x is Z or v is L) then y is E, w is J with 0.5
  rule s3: if v is D then w is I
}
fusion lexicographic {
  priority first > second
  tolerance 0.01
  tiebreak y middle
  tiebreak w smallest
}
fusion values: blend {
  combine values
  defuzzify y bisector
  defuzzify w mean_of_maximum
}
fusion sets: blend {
  context first if x is G or not v is D
  context second if v is L
  combine sets
  defuzzify y smallest_of_maximum
  defuzzify w largest_of_maximum
}
fusion magnitude: lexicographic {
  priority second > first
  tiebreak y smallest_magnitude
  tiebreak w largest
}
";

fn every_shape() -> Controller {
    let file = bbfm::source::SourceFile::new("every_shape.bbfm", EVERY_SHAPE.to_string());
    let (controller, _) = bbfm::frontend::build(&file)
        .unwrap_or_else(|d| panic!("{}", bbfm::render::render(&file, &d)));
    controller
}

#[test]
fn every_shape_weighted_expressions_and_fusion_in_c_decide_as_the_engine() {
    let controller = every_shape();
    let shapes: Vec<&str> = controller
        .inputs
        .iter()
        .chain(&controller.outputs)
        .flat_map(|v| v.terms.iter().map(|t| t.shape.name()))
        .collect();
    // The shapes the C runtime implements; the others are refused by name
    // (`constructs_the_c_runtime_lacks_are_refused_by_name`).
    let in_c = [
        "gaussian",
        "sigmoid",
        "triangle",
        "trapezoid",
        "zshape",
        "sshape",
        "singleton",
    ];
    for name in in_c {
        assert!(
            shapes.contains(&name),
            "{name} is not in the test controller"
        );
    }
    let default = compile(&controller);
    let has_weighted_expression =
        default.behaviours.iter().flat_map(|b| &b.rules).any(|r| {
            matches!(r.condition, bbfm::compile::Condition::Expression(_)) && r.weight < 1.0
        });
    assert!(has_weighted_expression);
    assert!(matches!(default.input_terms[6], Shape::Singleton { .. }));
    for fusion in [None, Some("values"), Some("sets"), Some("magnitude")] {
        let mut selected = controller.clone();
        if let Some(name) = fusion {
            selected.select_fusion(name).expect("a named fusion");
        }
        let tables = compile(&selected);
        let rows = rows(&tables, 3000, 5);
        let name = fusion.unwrap_or("default");
        assert!(assert_same_decisions(tables, name, &rows) > 2900);
    }
}

#[test]
fn export_command_writes_the_header_and_reports_errors() {
    let dir = scratch_dir("cli");
    let out = dir.join("controller.h");
    let out_text = out.to_string_lossy().into_owned();
    let ok = bbfm(&["export", "rules/bbfm.bbfm", "--to", "c", "-o", &out_text]);
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let header = std::fs::read_to_string(&out).expect("the header was written");
    assert!(header.contains("static inline int bbfm_decide(const double in[BBFM_N_INPUTS]"));
    assert!(String::from_utf8_lossy(&ok.stdout).contains("tables 46882 bytes"));

    let unknown = bbfm(&["export", "rules/bbfm.bbfm", "--to", "rust"]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("invalid value 'rust'"));

    let unwritable = bbfm(&[
        "export",
        "rules/bbfm.bbfm",
        "--to",
        "c",
        "-o",
        "/nonexistent-dir/controller.h",
    ]);
    assert_eq!(unwritable.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&unwritable.stderr)
            .contains("error: cannot write `/nonexistent-dir/controller.h`")
    );

    let prefix = bbfm(&["export", "rules/bbfm.bbfm", "--to", "c", "--prefix", "9x"]);
    assert_eq!(prefix.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&prefix.stderr).contains("prefix `9x` is not a C identifier"));

    let broken = dir.join("broken.bbfm");
    std::fs::write(&broken, "input x in [0, 1] { A = gaussian(0, -1) }\n").expect("write");
    let errors = bbfm(&["export", &broken.to_string_lossy(), "--to", "c"]);
    assert_eq!(errors.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&errors.stderr).contains("error"));
    assert!(errors.stdout.is_empty());
}

#[test]
fn constructs_the_c_runtime_lacks_are_refused_by_name() {
    let text = "input x in [0, 1] { A = bell(0.5, 0.2, 2) }
output u in [0, 1] step 0.5 { S = singleton(0) }
behaviour b { table (x) => (u) {\n A => S\n } }
fusion lexicographic { priority b  tiebreak u largest }";
    let file = bbfm::source::SourceFile::new("bell.bbfm", text);
    let (_, tables) = bbfm::frontend::build(&file)
        .unwrap_or_else(|d| panic!("{}", bbfm::render::render(&file, &d)));
    let options = bbfm::export::c::Options {
        prefix: "bell".to_string(),
        source: "bell.bbfm".to_string(),
    };
    let error =
        bbfm::export::c::header(&tables, &options).expect_err("bell is not in the C runtime");
    assert!(
        error.to_string().contains("the input term shape Bell"),
        "{error}"
    );
}
