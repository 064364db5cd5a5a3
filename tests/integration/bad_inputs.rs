//! The bad-input table: malformed inputs of every kind bbfm reads, each run
//! through the real binary as a user would, each with the error code and the
//! location (file:line:col) its first error must have. The whole table is one
//! snapshot, a row per input with the message a user reads.

use super::common::bbfm;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A small, valid rule file that the rows below break.
const BBFM: &str = "input x in [0, 1] { A = triangle(0, 0, 1)  B = triangle(0, 1, 1) }
output u in [0, 1] step 0.1 { S = triangle(0, 0, 1)  L = triangle(0, 1, 1) }
behaviour b {
  rule 1: if x is A then u is S
  rule 2: if x is B then u is L
}
fusion lexicographic { priority b  tiebreak u largest }
";

const FLL: &str = "Engine: e
InputVariable: x
  range: 0 1
  term: a Triangle 0 0.5 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  term: b Triangle 0 0.5 1
RuleBlock: r
  conjunction: Minimum
  implication: Minimum
  activation: General
  rule: if x is a then y is b
";

const FIS: &str = "[System]
Name='t'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 1]
NumMFs=1
MF1='a':'trimf',[0 0.5 1]

[Output1]
Name='y'
Range=[0 1]
NumMFs=1
MF1='b':'trimf',[0 0.5 1]

[Rules]
1, 1 (1) : 1
";

const FCL: &str = "FUNCTION_BLOCK t
VAR_INPUT
  x : REAL;
END_VAR
VAR_OUTPUT
  y : REAL;
END_VAR
FUZZIFY x
  RANGE := (0 .. 1);
  TERM a := (0, 0) (0.5, 1) (1, 0);
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 1);
  TERM b := (0, 0) (0.5, 1) (1, 0);
  METHOD : COG;
  DEFAULT := 0;
END_DEFUZZIFY
RULEBLOCK r
  AND : MIN;
  ACT : MIN;
  ACCU : MAX;
  RULE 1 : IF x IS a THEN y IS b;
END_RULEBLOCK
END_FUNCTION_BLOCK
";

const SCENARIO: &str = "name = \"t\"
start = { x = 0.0, y = 0.0, theta_deg = 90.0 }
goal = { x = 1.0, y = 2.0 }
time_limit_s = 5.0
";

const MAP_YAML: &str = "image: m.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
";

const MAP_PGM: &str = "P2\n3 2\n255\n255 255 255\n0 255 255\n";

const CSV: &str = "d_l,d_f,d_r,alpha,rho,e_d\n4,4,4,0,8,-0.1\n";

const FLD: &str = "d_l d_f d_r alpha rho e_d u omega\n4 4 4 0 8 -0.1 0.5 0\n";

/// `base` with the first `from` replaced by `to` (which must be there).
fn edit(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "`{from}` is not in the base text");
    base.replacen(from, to, 1)
}

struct Row {
    kind: &'static str,
    what: &'static str,
    text: String,
    code: &'static str,
    at: &'static str,
}

fn row(
    kind: &'static str,
    what: &'static str,
    text: String,
    code: &'static str,
    at: &'static str,
) -> Row {
    Row {
        kind,
        what,
        text,
        code,
        at,
    }
}

fn rows() -> Vec<Row> {
    vec![
        // The rule language.
        row(
            "bbfm",
            "missing `then`",
            edit(BBFM, "A then", "A"),
            "E0001",
            "4:21",
        ),
        row(
            "bbfm",
            "row with `=` for `=>`",
            edit(
                BBFM,
                "rule 1: if x is A then u is S",
                "table (x) => (u) { A = S }",
            ),
            "E0001",
            "4:24",
        ),
        row(
            "bbfm",
            "universe without a comma",
            edit(BBFM, "[0, 1] {", "[0 1] {"),
            "E0001",
            "1:15",
        ),
        row("bbfm", "not UTF-8", String::new(), "E0002", "8:1"),
        row(
            "bbfm",
            "unknown term",
            edit(BBFM, "x is A", "x is C"),
            "E0102",
            "4:19",
        ),
        row(
            "bbfm",
            "unknown variable",
            edit(BBFM, "if x is A", "if z is A"),
            "E0104",
            "4:14",
        ),
        row(
            "bbfm",
            "input as a conclusion",
            edit(BBFM, "then u is S", "then x is A"),
            "E0105",
            "4:26",
        ),
        row(
            "bbfm",
            "unknown shape",
            edit(BBFM, "A = triangle", "A = triangel"),
            "E0107",
            "1:25",
        ),
        row(
            "bbfm",
            "too few shape parameters",
            edit(BBFM, "triangle(0, 0, 1)  B", "triangle(0, 0)  B"),
            "E0108",
            "1:33",
        ),
        row(
            "bbfm",
            "unknown behaviour in priority",
            edit(BBFM, "priority b", "priority c"),
            "E0110",
            "7:24",
        ),
        row(
            "bbfm",
            "unknown tie-break",
            edit(BBFM, "u largest", "u biggest"),
            "E0112",
            "7:47",
        ),
        row(
            "bbfm",
            "output without a step",
            edit(BBFM, " step 0.1", ""),
            "E0119",
            "2:13",
        ),
        row(
            "bbfm",
            "triangle out of order",
            edit(BBFM, "triangle(0, 1, 1)", "triangle(1, 0, 1)"),
            "E0204",
            "1:56",
        ),
        row(
            "bbfm",
            "universe min above max",
            edit(BBFM, "[0, 1] {", "[1, 0] {"),
            "E0205",
            "1:12",
        ),
        row(
            "bbfm",
            "zero step",
            edit(BBFM, "step 0.1", "step 0"),
            "E0206",
            "2:25",
        ),
        row(
            "bbfm",
            "threshold above one",
            edit(BBFM, "behaviour b {\n", "behaviour b {\n  threshold 1.5\n"),
            "E0208",
            "4:13",
        ),
        row(
            "bbfm",
            "overflowing number",
            edit(BBFM, "[0, 1] {", "[0, 1e999] {"),
            "E0201",
            "1:16",
        ),
        row(
            "bbfm",
            "64 nested brackets and more",
            edit(
                BBFM,
                "x is A",
                &format!("{}x is A{}", "(".repeat(70), ")".repeat(70)),
            ),
            "E0003",
            "4:77",
        ),
        // fuzzylite's FLL.
        row(
            "fll",
            "a NaN range",
            edit(FLL, "range: 0 1\n  term: a", "range: nan 1\n  term: a"),
            "E0201",
            "3:10",
        ),
        row(
            "fll",
            "a NaN in a Discrete term",
            edit(FLL, "a Triangle 0 0.5 1", "a Discrete nan 0 1 1"),
            "E0201",
            "4:20",
        ),
        row(
            "fll",
            "two inputs named x",
            edit(
                FLL,
                "OutputVariable: y",
                "InputVariable: x\n  range: 0 1\nOutputVariable: y",
            ),
            "E0504",
            "5:16",
        ),
        row(
            "fll",
            "unknown term class",
            edit(FLL, "a Triangle", "a Triangel"),
            "E0501",
            "4:11",
        ),
        row(
            "fll",
            "unknown defuzzifier",
            edit(FLL, "Centroid 100", "Centroyd 100"),
            "E0501",
            "8:16",
        ),
        row(
            "fll",
            "a rule without `then`",
            edit(FLL, "x is a then y is b", "x is a y is b"),
            "E0502",
            "15:19",
        ),
        row(
            "fll",
            "a rule naming an unknown term",
            edit(FLL, "x is a then", "x is c then"),
            "E0503",
            "15:17",
        ),
        // MATLAB's FIS.
        row(
            "fis",
            "a rule index past the terms",
            edit(FIS, "1, 1 (1) : 1", "3, 1 (1) : 1"),
            "E0514",
            "26:1",
        ),
        row(
            "fis",
            "NumMFs disagrees with the terms",
            edit(FIS, "NumMFs=1\nMF1='a'", "NumMFs=2\nMF1='a'"),
            "E0513",
            "16:8",
        ),
        row(
            "fis",
            "a custom membership function",
            edit(FIS, "'a':'trimf'", "'a':'mymf'"),
            "E0511",
            "17:10",
        ),
        row(
            "fis",
            "a malformed range",
            edit(
                FIS,
                "Range=[0 1]\nNumMFs=1\nMF1='a'",
                "Range=[0 1\nNumMFs=1\nMF1='a'",
            ),
            "E0512",
            "15:7",
        ),
        row(
            "fis",
            "a key given twice",
            edit(FIS, "Name='x'", "Name='x'\nName='z'"),
            "E0516",
            "15:1",
        ),
        row(
            "fis",
            "an input section missing",
            edit(FIS, "NumInputs=1", "NumInputs=2"),
            "E0513",
            "4:11",
        ),
        // IEC 61131-7 FCL.
        row(
            "fcl",
            "a NaN range",
            edit(
                FCL,
                "RANGE := (0 .. 1);\n  TERM a",
                "RANGE := (nan .. 1);\n  TERM a",
            ),
            "E0201",
            "9:13",
        ),
        row(
            "fcl",
            "two rules labelled 1",
            edit(
                FCL,
                "END_RULEBLOCK",
                "  RULE 1 : IF x IS a THEN y IS b;\nEND_RULEBLOCK",
            ),
            "E0534",
            "23:8",
        ),
        row(
            "fcl",
            "an unknown defuzzifier",
            edit(FCL, "METHOD : COG", "METHOD : COGG"),
            "E0532",
            "15:12",
        ),
        row(
            "fcl",
            "a rule naming an unknown variable",
            edit(FCL, "IF x IS a THEN", "IF z IS a THEN"),
            "E0533",
            "22:15",
        ),
        row(
            "fcl",
            "a missing END_FUZZIFY",
            edit(FCL, "END_FUZZIFY\n", ""),
            "E0532",
            "11:1",
        ),
        // Scenario files.
        row(
            "scenario",
            "not TOML",
            edit(SCENARIO, "time_limit_s = 5.0", "time_limit_s = "),
            "E0401",
            "4:16",
        ),
        row(
            "scenario",
            "a NaN start",
            edit(SCENARIO, "x = 0.0, y = 0.0", "x = nan, y = 0.0"),
            "E0402",
            "2:9",
        ),
        row(
            "scenario",
            "a negative time limit",
            edit(SCENARIO, "time_limit_s = 5.0", "time_limit_s = -5.0"),
            "E0402",
            "1:1",
        ),
        row(
            "scenario",
            "a control period of 136 years",
            format!("{SCENARIO}control_period_s = 4294967296\n"),
            "E0402",
            "1:1",
        ),
        row(
            "scenario",
            "a missing map",
            format!("{SCENARIO}map = \"nowhere.yaml\"\n"),
            "E0402",
            "5:7",
        ),
        row(
            "scenario",
            "an unknown key",
            format!("{SCENARIO}speed = 3\n"),
            "E0401",
            "5:1",
        ),
        // map_server maps.
        row(
            "map-yaml",
            "a negative resolution",
            edit(MAP_YAML, "0.05", "-0.05"),
            "E0403",
            "2:13",
        ),
        row(
            "map-yaml",
            "a rotated origin",
            edit(MAP_YAML, "0.0, 0.0]", "0.0, 0.5]"),
            "E0403",
            "3:9",
        ),
        row(
            "map-yaml",
            "no image",
            edit(MAP_YAML, "image: m.pgm\n", ""),
            "E0403",
            "1:1",
        ),
        row(
            "map-pgm",
            "not a PGM",
            "P7\n3 2\n255\n".into(),
            "E0403",
            "1:8",
        ),
        row(
            "map-pgm",
            "too few pixels",
            "P2\n3 2\n255\n255 255\n".into(),
            "E0403",
            "1:8",
        ),
        // CSV and .fld inputs for `bbfm eval rules/bbfm.bbfm --csv`.
        row(
            "csv",
            "a value that is not a number",
            edit(CSV, "4,4,4,0,8", "4,x,4,0,8"),
            "E0301",
            "2:3",
        ),
        row(
            "csv",
            "a NaN value",
            edit(CSV, "4,4,4,0,8", "4,4,4,nan,8"),
            "E0301",
            "2:7",
        ),
        row(
            "csv",
            "an unknown column",
            edit(CSV, "e_d", "e_x"),
            "E0302",
            "1:23",
        ),
        row(
            "csv",
            "a missing column",
            edit(CSV, ",e_d\n4,4,4,0,8,-0.1", "\n4,4,4,0,8"),
            "E0303",
            "1:1",
        ),
        row(
            "csv",
            "a short row",
            edit(CSV, "4,4,4,0,8,-0.1", "4,4,4"),
            "E0304",
            "2:1",
        ),
        row(
            "fld",
            "a short row",
            edit(FLD, "4 4 4 0 8 -0.1 0.5 0", "4 4 4 0"),
            "E0304",
            "2:1",
        ),
        row(
            "fld",
            "a value that is not a number",
            edit(FLD, "4 4 4 0 8", "4 4 four 0 8"),
            "E0301",
            "2:5",
        ),
    ]
}

/// Writes a row's files in `dir` and runs the command a user would.
fn run(dir: &Path, index: usize, row: &Row) -> std::process::Output {
    let path = |name: &str| -> PathBuf { dir.join(format!("{index:02}-{name}")) };
    let write = |p: &PathBuf, text: &[u8]| std::fs::write(p, text).expect("scratch file");
    let text = if row.what == "not UTF-8" {
        // A byte that is no UTF-8 at all, not the replacement character.
        let mut bytes = BBFM.as_bytes().to_vec();
        bytes.push(0xFF);
        bytes
    } else {
        row.text.clone().into_bytes()
    };
    let arg = |p: &PathBuf| p.to_str().expect("utf-8 path").to_string();
    match row.kind {
        "bbfm" | "fll" | "fis" | "fcl" => {
            let file = path(&format!("case.{}", row.kind));
            write(&file, &text);
            bbfm(&["check", &arg(&file)])
        }
        "scenario" | "map-yaml" | "map-pgm" => {
            let folder = path("maps");
            std::fs::create_dir_all(&folder).expect("scratch folder");
            let (yaml, pgm) = match row.kind {
                "map-yaml" => (text.clone(), MAP_PGM.as_bytes().to_vec()),
                "map-pgm" => (MAP_YAML.as_bytes().to_vec(), text.clone()),
                _ => (MAP_YAML.as_bytes().to_vec(), MAP_PGM.as_bytes().to_vec()),
            };
            write(&folder.join("m.yaml"), &yaml);
            write(&folder.join("m.pgm"), &pgm);
            let scenario = if row.kind == "scenario" {
                text
            } else {
                format!("{SCENARIO}map = \"{index:02}-maps/m.yaml\"\n").into_bytes()
            };
            let file = path("case.toml");
            write(&file, &scenario);
            bbfm(&["sim", &arg(&file), "--runs", "1"])
        }
        _ => {
            let file = path(&format!("case.{}", row.kind));
            write(&file, &text);
            bbfm(&["eval", "rules/bbfm.bbfm", "--csv", &arg(&file)])
        }
    }
}

/// The first error's code, message and `line:col` (file name without its folder).
fn first_error(stderr: &str) -> Option<(String, String, String, String)> {
    let mut lines = stderr.lines();
    let head = lines.find(|l| l.starts_with("error["))?;
    let code = head.get(6..11)?.to_string();
    let message = head.get(14..).unwrap_or("").to_string();
    let arrow = lines.find(|l| l.trim_start().starts_with("--> "))?;
    let place = arrow.trim_start().trim_start_matches("--> ");
    let (file, at) = place.split_once(':')?;
    // `07-case.bbfm` -> `case.bbfm`; a map keeps its own name.
    let name = Path::new(file).file_name()?.to_string_lossy().into_owned();
    let file = match name.split_once('-') {
        Some((_, rest)) => rest.to_string(),
        None => name,
    };
    Some((code, message, file, at.to_string()))
}

#[test]
fn every_bad_input_is_a_located_error_with_its_code() {
    let dir = std::env::temp_dir().join(format!("bbfm-bad-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let rows = rows();
    assert!(rows.len() >= 40, "{} rows", rows.len());
    let mut table = String::new();
    let mut wrong = Vec::new();
    for (index, row) in rows.iter().enumerate() {
        let out = run(&dir, index, row);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let Some((code, message, file, at)) = first_error(&stderr) else {
            wrong.push(format!(
                "{} / {}: no located error: {stderr}",
                row.kind, row.what
            ));
            continue;
        };
        if out.status.code() != Some(1) || code != row.code || at != row.at {
            wrong.push(format!(
                "{} / {}: expected {} at {}, got {code} at {at} (exit {:?}): {message}",
                row.kind,
                row.what,
                row.code,
                row.at,
                out.status.code()
            ));
        }
        // The scratch folder's name changes from run to run.
        let message = message.replace(&format!("{}/", dir.display()), "");
        let _ = writeln!(
            table,
            "{:<8} | {:<32} | {code} | {file}:{at} | {message}",
            row.kind, row.what
        );
    }
    std::fs::remove_dir_all(&dir).ok();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    insta::assert_snapshot!(table);
}
