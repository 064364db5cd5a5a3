//! The real binary: exit codes, stdout and stderr.

use super::common::bbfm;

use super::common::root;
use std::process::Command;

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn scratch(name: &str, contents: &[u8]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write scratch file");
    path
}

const PAPER_INPUTS: [&str; 12] = [
    "--set", "d_l=4", "--set", "d_f=4", "--set", "d_r=4", "--set", "alpha=0", "--set", "rho=8",
    "--set", "e_d=-0.1",
];

#[test]
fn check_exit_codes() {
    let clean = bbfm(&["check", "rules/bbfm.bbfm"]);
    assert_eq!(clean.status.code(), Some(0), "{}", text(&clean.stderr));
    assert!(text(&clean.stdout).contains("rules/bbfm.bbfm: ok"));
    let broken = bbfm(&["check", "tests/data/check/many-errors.bbfm"]);
    assert_eq!(broken.status.code(), Some(1));
    let stderr = text(&broken.stderr);
    assert_eq!(stderr.matches("error[E").count(), 8, "{stderr}");
    assert!(
        stderr.contains("--> tests/data/check/many-errors.bbfm:"),
        "{stderr}"
    );
    let missing = bbfm(&["check", "no/such/file.bbfm"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(text(&missing.stderr).contains("cannot read `no/such/file.bbfm`"));
    let usage = bbfm(&["check"]);
    assert_eq!(usage.status.code(), Some(2));
    let unknown = bbfm(&["frobnicate"]);
    assert_eq!(unknown.status.code(), Some(2));
}

#[test]
fn eval_prints_outputs_as_text_and_json() {
    let plain = bbfm(&[&["eval", "rules/bbfm.bbfm"][..], &PAPER_INPUTS].concat());
    assert_eq!(plain.status.code(), Some(0), "{}", text(&plain.stderr));
    let stdout = text(&plain.stdout);
    assert!(
        stdout.starts_with("u = ") && stdout.contains("\nomega = "),
        "{stdout}"
    );
    let json = bbfm(
        &[
            &["eval", "rules/bbfm.bbfm", "--json", "--trace"][..],
            &PAPER_INPUTS,
        ]
        .concat(),
    );
    assert_eq!(json.status.code(), Some(0), "{}", text(&json.stderr));
    let value: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    assert!(
        value["outputs"]["u"].is_f64() && value["outputs"]["omega"].is_f64(),
        "{value}"
    );
    assert_eq!(
        value["trace"]["behaviours"].as_array().map(Vec::len),
        Some(3)
    );
    assert_eq!(
        value["trace"]["outputs"][0]["stages"]
            .as_array()
            .map(Vec::len),
        Some(3)
    );
}

#[test]
fn eval_trace_says_when_an_input_was_clamped() {
    let mut args = vec!["eval", "rules/bbfm.bbfm", "--trace"];
    args.extend(
        PAPER_INPUTS
            .iter()
            .map(|a| if *a == "rho=8" { "rho=99" } else { a }),
    );
    let out = bbfm(&args);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        text(&out.stdout).contains("rho = 20  (given 99, clamped to the universe)"),
        "{}",
        text(&out.stdout)
    );
}

#[test]
fn eval_refuses_bad_values_with_the_variable_named() {
    let nan: Vec<&str> = PAPER_INPUTS
        .iter()
        .map(|a| if *a == "d_f=4" { "d_f=NaN" } else { a })
        .collect();
    let out = bbfm(&[&["eval", "rules/bbfm.bbfm"][..], &nan].concat());
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("`d_f` is NaN"),
        "{}",
        text(&out.stderr)
    );
    let typo: Vec<&str> = PAPER_INPUTS
        .iter()
        .map(|a| if *a == "d_f=4" { "d_g=4" } else { a })
        .collect();
    let out = bbfm(&[&["eval", "rules/bbfm.bbfm"][..], &typo].concat());
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("`d_g` is not an input") && stderr.contains("did you mean `d_"),
        "{stderr}"
    );
    let missing = bbfm(&["eval", "rules/bbfm.bbfm", "--set", "d_l=1"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        text(&missing.stderr).contains("no value for d_f, d_r, alpha, rho, e_d"),
        "{}",
        text(&missing.stderr)
    );
}

#[test]
fn eval_csv_gives_one_row_per_input_row_and_reports_every_bad_cell() {
    let good = scratch(
        "good.csv",
        b"alpha,d_l,d_f,d_r,rho,e_d\n0,4,4,4,8,-0.1\n0.5,4,0.4,4,8,-0.1\n",
    );
    let out = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        good.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 3, "{stdout}");
    assert_eq!(lines[0], "alpha,d_l,d_f,d_r,rho,e_d,u,omega");
    assert!(lines[2].starts_with("0.5,4,0.4,4,8,-0.1,"), "{stdout}");
    let bad = scratch(
        "bad.csv",
        b"d_l,d_f,d_r,alpha,rho,e_d\n4,x,4,0,8,0\n4,4,4,nan,8,0\n1,2\n",
    );
    let out = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        bad.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("bad.csv:2:3")
            && stderr.contains("bad.csv:3:7")
            && stderr.contains("bad.csv:4:1"),
        "{stderr}"
    );
}

#[test]
fn ir_and_tables_are_json_with_a_version() {
    for (command, version) in [
        ("ir", bbfm::ir::IR_VERSION),
        ("tables", bbfm::compile::TABLES_VERSION),
    ] {
        let out = bbfm(&[command, "rules/bbfm.bbfm"]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let value: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert_eq!(value["version"], version);
    }
    // Bumped when the IR gained its tuning parameters.
    assert_eq!(bbfm::ir::IR_VERSION, 3);
    assert_eq!(bbfm::compile::TABLES_VERSION, 2);
}

#[test]
fn malformed_files_never_crash() {
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("empty.bbfm", Vec::new()),
        ("binary.bbfm", (0..=255u8).cycle().take(4096).collect()),
        (
            "one-line.bbfm",
            b"behaviour b { "
                .iter()
                .chain(&vec![b'x'; 10 * 1024 * 1024])
                .copied()
                .collect(),
        ),
        (
            "deep.bbfm",
            format!(
                "behaviour b {{ rule r: if {}x is A then u is S }}",
                "(".repeat(100_000)
            )
            .into_bytes(),
        ),
        ("braces.bbfm", "{".repeat(200_000).into_bytes()),
        (
            "nots.bbfm",
            format!("input x in [0,1] {{ A = gaussian(0, 1) }}\nbehaviour b {{ rule r: if {}x is A then u is S }}", "not ".repeat(16_000)).into_bytes(),
        ),
        ("unclosed.bbfm", (0..70).map(|i| format!("input x{i} in [0, 1 {{ A = gaussian(0, 1) }}\n")).collect::<String>().into_bytes()),
        ("unterminated.bbfm", b"terms t { N = gaussian(0, ".to_vec()),
    ];
    for (name, bytes) in cases {
        let path = scratch(name, &bytes);
        let out = bbfm(&["check", path.to_str().expect("utf-8 path")]);
        let code = out.status.code();
        assert!(
            code == Some(0) || code == Some(1),
            "{name}: {code:?} {}",
            text(&out.stderr)
        );
        let stderr = text(&out.stderr);
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
        assert!(
            stderr.len() < 20_000,
            "{name}: {} bytes of diagnostics",
            stderr.len()
        );
    }
    // Unclosed brackets in many items are many syntax errors, not one nesting error.
    let unclosed = scratch(
        "unclosed2.bbfm",
        (0..70)
            .map(|i| format!("input x{i} in [0, 1 {{ A = gaussian(0, 1) }}\n"))
            .collect::<String>()
            .as_bytes(),
    );
    let out = bbfm(&["check", unclosed.to_str().expect("utf-8 path")]);
    assert_eq!(text(&out.stderr).matches("error[E0001]").count(), 70);
    // A byte order mark is not text.
    let mut bom = b"\xef\xbb\xbf".to_vec();
    bom.extend(std::fs::read(root().join("rules/bbfm.bbfm")).expect("readable"));
    let out = bbfm(&[
        "check",
        scratch("bom.bbfm", &bom).to_str().expect("utf-8 path"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // Not a regular file.
    assert_eq!(bbfm(&["check", "/dev/null"]).status.code(), Some(2));
    let binary = scratch("binary2.bbfm", b"input x \xff\xfe in [0, 1]");
    let out = bbfm(&["check", binary.to_str().expect("utf-8 path")]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("error[E0002]: the file is not UTF-8 text"));
    assert!(text(&out.stderr).contains(":1:9"), "{}", text(&out.stderr));
}

#[test]
fn the_default_job_runs_both_bundled_controllers_on_every_bundled_scenario() {
    let out = bbfm(&[]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains("rules/bbfm.bbfm: ok: 3 behaviours"),
        "{stdout}"
    );
    assert!(stdout.contains("rules/bbfm-plus.bbfm: ok:"), "{stdout}");
    let scenarios = super::common::files_with_extension("scenarios", "toml").len();
    let runs = format!(
        "{} runs of {scenarios} scenarios by 2 controllers; reports written to report/bbfm/ and report/bbfm-plus/",
        2 * 15 * scenarios
    );
    assert!(stdout.contains(&runs), "{stdout}");
    // One row per scenario, the two controllers' columns side by side.
    assert!(
        stdout.contains("| scenario | runs | bbfm: success | outcomes | time (s) | min clearance (m) | bbfm-plus: success |"),
        "{stdout}"
    );
    let row = stdout
        .lines()
        .find(|l| l.starts_with("| scenario1 | 15 |"))
        .unwrap_or_else(|| panic!("{stdout}"));
    assert_eq!(row.matches('%').count(), 2, "{row}");
    for folder in ["report/bbfm", "report/bbfm-plus"] {
        assert!(root().join(folder).join("summary.md").is_file(), "{folder}");
        assert!(
            root().join(folder).join("scenario1-paths.svg").is_file(),
            "{folder}"
        );
    }
    assert!(root().join("report/summary.md").is_file());
}

#[test]
fn a_closed_stdout_is_not_a_crash() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args(["tables", "rules/bbfm.bbfm"])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    drop(child.stdout.take()); // the reader goes away, as with `| head -0`
    let out = child.wait_with_output().expect("ends");
    assert!(
        !text(&out.stderr).contains("panicked"),
        "{}",
        text(&out.stderr)
    );
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn eval_csv_runs_the_bundled_situations() {
    let out = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        "examples/situations.csv",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout).lines().count(), 12);
}

#[test]
fn eval_reads_and_writes_fuzzylites_fld_layout() {
    // Inputs and (reference) output columns, space-separated, as fuzzylite writes them.
    let fld = scratch(
        "situations.fld",
        b"d_l d_f d_r alpha rho e_d u omega\n4 0.4 1.05 -0.8 8 -0.05 nan nan\n4 4 4 0 8 -0.1 0.5 0\n",
    );
    let csv = scratch(
        "situations.csv",
        b"d_l,d_f,d_r,alpha,rho,e_d\n4,0.4,1.05,-0.8,8,-0.05\n4,4,4,0,8,-0.1\n",
    );
    let from_fld = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        fld.to_str().expect("utf-8"),
    ]);
    assert_eq!(
        from_fld.status.code(),
        Some(0),
        "{}",
        text(&from_fld.stderr)
    );
    let from_csv = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        csv.to_str().expect("utf-8"),
    ]);
    let fld_text = text(&from_fld.stdout);
    assert!(
        fld_text.starts_with("d_l d_f d_r alpha rho e_d u omega\n"),
        "{fld_text}"
    );
    // The same decisions as from the CSV, only the separator differs.
    assert_eq!(fld_text.replace(' ', ","), text(&from_csv.stdout));
    // An unknown column is still an error at its place.
    let bad = scratch(
        "bad.fld",
        b"d_l d_f d_r alpha rho e_d speed\n4 4 4 0 8 0 1\n",
    );
    let out = bbfm(&[
        "eval",
        "rules/bbfm.bbfm",
        "--csv",
        bad.to_str().expect("utf-8"),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("bad.fld:1:"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn import_writes_an_fll_engine_as_a_rule_file_that_decides_alike() {
    let imported = bbfm(&["import", "tests/data/fll/fan.fll"]);
    assert_eq!(
        imported.status.code(),
        Some(0),
        "{}",
        text(&imported.stderr)
    );
    let rule_file = text(&imported.stdout);
    insta::assert_snapshot!("import_fan_fll", rule_file);
    let written = scratch("fan.bbfm", rule_file.as_bytes());
    let written = written.to_str().expect("utf-8 path");
    // The values pyfuzzylite 8.0.6 gives for this engine (checked by hand).
    for (temperature, expected) in [("12", 0.3589518711), ("31", 0.7108781661)] {
        let set = [
            "--set".to_string(),
            format!("temperature={temperature}"),
            "--set".to_string(),
            "humidity=55".to_string(),
        ];
        let eval = |file: &str| {
            let mut args = vec!["eval", file, "--json"];
            args.extend(set.iter().map(String::as_str));
            let out = bbfm(&args);
            assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
            let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
            json["outputs"]["speed"].as_f64().expect("a number")
        };
        let (from_fll, from_bbfm) = (eval("tests/data/fll/fan.fll"), eval(written));
        assert_eq!(from_fll.to_bits(), from_bbfm.to_bits());
        assert!((from_fll - expected).abs() < 1e-9, "{from_fll}");
    }
}

#[test]
fn import_reports_what_it_cannot_read_and_refuses_unknown_formats() {
    let broken = scratch(
        "broken.fll",
        b"Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Sinusoid x*x\nOutputVariable: y\n  range: 0 one\n",
    );
    let out = bbfm(&["import", broken.to_str().expect("utf-8 path")]);
    assert_eq!(out.status.code(), Some(1));
    let errors = text(&out.stderr);
    assert!(errors.contains("Sinusoid"), "{errors}");
    assert!(errors.contains("one"), "{errors}");
    let out = bbfm(&["import", "tests/data/fll/fan.fll", "--from", "matlab"]);
    assert_eq!(out.status.code(), Some(2));
}

/// `bbfm eval FILE --json --set ...`'s value of `output`.
fn eval_json(file: &str, sets: &[&str], extra: &[&str], output: &str) -> f64 {
    let mut args = vec!["eval", file, "--json"];
    for set in sets {
        args.extend(["--set", set]);
    }
    args.extend(extra);
    let out = bbfm(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        text(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    json["outputs"][output].as_f64().expect("a number")
}

#[test]
fn fis_and_fcl_files_are_read_directly_and_imported() {
    for file in [
        "tests/data/fis/tipper.fis",
        "tests/data/fcl/ok/tipper_points.fcl",
    ] {
        let out = bbfm(&["check", file]);
        assert_eq!(out.status.code(), Some(0), "{file}: {}", text(&out.stderr));
        let imported = bbfm(&["import", file]);
        assert_eq!(
            imported.status.code(),
            Some(0),
            "{file}: {}",
            text(&imported.stderr)
        );
        let rule_file = scratch(
            &format!("{}.bbfm", file.replace('/', "_")),
            &imported.stdout,
        );
        let rule_file = rule_file.to_str().expect("utf-8 path");
        for sets in [["service=1", "food=2"], ["service=7", "food=8"]] {
            let original = eval_json(file, &sets, &[], "tip");
            let as_bbfm = eval_json(rule_file, &sets, &[], "tip");
            assert_eq!(original.to_bits(), as_bbfm.to_bits(), "{file} {sets:?}");
        }
    }
    // MATLAB documents evalfis(readfis('tipper'), [1 2]) = 5.5586.
    let tip = eval_json(
        "tests/data/fis/tipper.fis",
        &["service=1", "food=2"],
        &[],
        "tip",
    );
    assert!((tip - 5.5586).abs() < 5e-5, "{tip}");
    // An explicit format wins over the extension.
    let copy = scratch(
        "tipper.txt",
        &std::fs::read(root().join("tests/data/fis/tipper.fis")).expect("fixture"),
    );
    let out = bbfm(&[
        "import",
        copy.to_str().expect("utf-8 path"),
        "--from",
        "fis",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
}

#[test]
fn export_writes_fll_and_fcl_that_decide_alike() {
    let sets = ["temperature=31", "humidity=55"];
    let fll = bbfm(&["export", "tests/data/fll/fan.fll", "--to", "fll"]);
    assert_eq!(fll.status.code(), Some(0), "{}", text(&fll.stderr));
    let exported = scratch("fan_exported.fll", &fll.stdout);
    let exported = exported.to_str().expect("utf-8 path");
    let original = eval_json("tests/data/fll/fan.fll", &sets, &[], "speed");
    assert_eq!(
        original.to_bits(),
        eval_json(exported, &sets, &[], "speed").to_bits()
    );
    // FCL has no hedges: the fan engine is refused, naming them.
    let refused = bbfm(&["export", "tests/data/fll/fan.fll", "--to", "fcl"]);
    assert_eq!(refused.status.code(), Some(1));
    assert!(
        text(&refused.stderr).contains("hedge `very`"),
        "{}",
        text(&refused.stderr)
    );
    let tipper = "tests/data/fcl/ok/tipper_points.fcl";
    let fcl = bbfm(&["export", tipper, "--to", "fcl"]);
    assert_eq!(fcl.status.code(), Some(0), "{}", text(&fcl.stderr));
    let again = scratch("tipper_again.fcl", &fcl.stdout);
    let tip_sets = ["service=3", "food=6"];
    assert_eq!(
        eval_json(tipper, &tip_sets, &[], "tip").to_bits(),
        eval_json(again.to_str().expect("utf-8 path"), &tip_sets, &[], "tip").to_bits()
    );
}

#[test]
fn profiles_change_an_imported_engines_conventions_only() {
    let sets = ["temperature=31", "humidity=55"];
    let fan = "tests/data/fll/fan.fll";
    let pyfuzzylite = eval_json(fan, &sets, &["--profile", "pyfuzzylite"], "speed");
    assert_eq!(
        pyfuzzylite.to_bits(),
        eval_json(fan, &sets, &[], "speed").to_bits()
    );
    // MATLAB samples 101 points with both ends: another centroid.
    let matlab = eval_json(fan, &sets, &["--profile", "matlab"], "speed");
    assert!(
        (matlab - pyfuzzylite).abs() > 1e-4,
        "{matlab} {pyfuzzylite}"
    );
    let lexicographic = bbfm(&["eval", "rules/bbfm.bbfm", "--profile", "matlab"]);
    assert_eq!(lexicographic.status.code(), Some(2));
    assert!(text(&lexicographic.stderr).contains("lexicographic"));
    let unknown = bbfm(&["eval", fan, "--profile", "octave"]);
    assert_eq!(unknown.status.code(), Some(2));
}

/// The first `error[CODE]` bbfm prints on stderr.
fn first_error(out: &std::process::Output) -> String {
    let errors = text(&out.stderr);
    errors
        .lines()
        .find(|l| l.starts_with("error["))
        .unwrap_or_else(|| panic!("no coded error: {errors}"))
        .to_string()
}

#[test]
fn hostile_inputs_end_in_located_errors_never_a_panic_or_an_internal_error() {
    let fll = |range: &str, term: &str, rule: &str| {
        format!(
            "InputVariable: x\n  range: {range}\n  term: {term}\n\
OutputVariable: y\n  range: 0 1\n  lock-range: true\n  default: 0\n  term: b Triangle 0 0.5 1\n\
RuleBlock: r\n  rule: {rule}\n"
        )
    };
    let cases = [
        (
            "discrete-nan.fll",
            fll("0 1", "a Discrete nan 0 1 1", "if x is a then y is b"),
            "lint",
            "error[E0201]",
        ),
        (
            "range-nan.fll",
            fll("nan 1", "a Triangle 0 0.5 1", "if x is a then y is b"),
            "eval",
            "error[E0201]",
        ),
        (
            "deep-brackets.fll",
            fll(
                "0 1",
                "a Triangle 0 0.5 1",
                &format!(
                    "if {}x is a{} then y is b",
                    "(".repeat(10_000),
                    ")".repeat(10_000)
                ),
            ),
            "check",
            "error[E0003]",
        ),
        (
            "hedge-chain.fll",
            fll(
                "0 1",
                "a Triangle 0 0.5 1",
                &format!("if x is {}a then y is b", "very ".repeat(100_000)),
            ),
            "lint",
            "error[E0004]",
        ),
        (
            "duplicate.fll",
            "InputVariable: x\n  range: 0 1\nInputVariable: x\n  range: 0 1\n".into(),
            "import",
            "error[E0504]",
        ),
    ];
    for (name, body, command, expected) in cases {
        let file = scratch(name, body.as_bytes());
        let file = file.to_str().expect("utf-8 path");
        let out = match command {
            "eval" => bbfm(&["eval", file, "--set", "x=0.5"]),
            _ => bbfm(&[command, file]),
        };
        assert_eq!(out.status.code(), Some(1), "{name}: {}", text(&out.stderr));
        assert!(
            first_error(&out).starts_with(expected),
            "{name}: {}",
            text(&out.stderr)
        );
    }
    let fcl = std::fs::read_to_string(root().join("tests/data/fcl/ok/tipper_points.fcl"))
        .expect("fixture");
    let nan = scratch(
        "range-nan.fcl",
        fcl.replacen("RANGE := (0", "RANGE := (nan", 1).as_bytes(),
    );
    let out = bbfm(&[
        "eval",
        nan.to_str().expect("utf-8 path"),
        "--set",
        "service=5",
        "--set",
        "food=5",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(first_error(&out).starts_with("error[E0201]"));
    // What passes check imports, and what is imported reads back.
    for (name, body, from) in [
        ("empty.bbfm", String::new(), "bbfm"),
        (
            "allow-row.bbfm",
            "input x in [0, 1] { A = triangle(0, 0, 1) }
output u in [0, 1] step 0.5 { L = triangle(0, 0, 1) }
behaviour b {
  table (x) => (u) {
    @allow(duplicate-rules)
    A => L
  }
}
fusion lexicographic { priority b  tiebreak u largest }
"
            .into(),
            "bbfm",
        ),
    ] {
        let file = scratch(name, body.as_bytes());
        let out = bbfm(&["import", file.to_str().expect("utf-8 path"), "--from", from]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", text(&out.stderr));
    }
    for profile in ["matlab", "fuzzylite", "pyfuzzylite"] {
        let out = bbfm(&["import", "tests/data/fll/fan.fll", "--profile", profile]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{profile}: {}",
            text(&out.stderr)
        );
    }
}
