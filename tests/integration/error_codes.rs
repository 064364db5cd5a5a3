//! The error codes of the inputs that are not rule files, each triggered by
//! a small bad input through the CLI as a user meets it: E03xx (`bbfm eval
//! --csv`), E04xx (scenario, map and controller files), E05xx (FLL, with its
//! formulas). With
//! the rule-language fixtures (`tests/data/check`) and the FIS and FCL
//! fixtures, every code of the registry is triggered by some test
//! (`fixtures::every_registered_code_is_triggered_by_a_test`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh folder for one case's files.
fn folder(case: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-codes-{}-{case}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("rules")).expect("temp folder");
    dir
}

/// Runs bbfm in `dir` and returns the codes of the errors it printed.
fn codes_in(dir: &Path, args: &[&str]) -> Vec<String> {
    let out = Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the bbfm binary runs");
    assert_ne!(out.status.code(), Some(0), "{args:?} should fail");
    assert_ne!(out.status.code(), Some(101), "{args:?} panicked");
    let stderr = String::from_utf8_lossy(&out.stderr);
    stderr
        .lines()
        .filter_map(|l| l.strip_prefix("error["))
        .map(|l| l[..5].to_string())
        .collect()
}

fn repository(path: &str) -> String {
    super::common::root().join(path).display().to_string()
}

#[test]
fn bad_csv_inputs_are_located_errors() {
    let header = "d_l,d_f,d_r,alpha,rho,e_d";
    for (case, text, code) in [
        (
            "value",
            format!("{header}\n1,1,1,0,abc,0\n"),
            &["E0301"][..],
        ),
        // d_x is unknown, so d_r is missing too.
        (
            "column",
            "d_l,d_f,d_x,alpha,rho,e_d\n1,1,1,0,1,0\n".into(),
            &["E0302", "E0303"],
        ),
        (
            "missing",
            "d_l,d_f,d_r,alpha,rho\n1,1,1,0,1\n".into(),
            &["E0303"],
        ),
        ("width", format!("{header}\n1,1,1,0,1\n"), &["E0304"]),
    ] {
        let dir = folder(&format!("csv-{case}"));
        std::fs::write(dir.join("in.csv"), text).expect("write");
        let rules = repository("rules/bbfm.bbfm");
        let codes = codes_in(&dir, &["eval", &rules, "--csv", "in.csv"]);
        assert_eq!(codes, code, "{case}");
    }
}

#[test]
fn bad_scenarios_maps_and_controller_lists_are_located_errors() {
    let start = "start = { x = 0, y = 0, theta_deg = 0 }\ngoal = { x = 1, y = 1 }\n";
    let rules = repository("rules/bbfm.bbfm");
    for (case, text, code) in [
        ("syntax", "name = \n".to_string(), "E0401"),
        (
            "invalid",
            format!("name = \"x\"\n{start}control_period_s = -1\n"),
            "E0402",
        ),
        (
            "map",
            format!("name = \"x\"\nmap = \"bad.yaml\"\n{start}"),
            "E0403",
        ),
    ] {
        let dir = folder(&format!("scenario-{case}"));
        std::fs::write(dir.join("bad.yaml"), "image: none.pgm\nresolution: -1\n").expect("write");
        std::fs::write(dir.join("s.toml"), text).expect("write");
        let codes = codes_in(&dir, &["sim", "s.toml", "--controller", &rules]);
        assert_eq!(codes, [code], "{case}");
    }
    let dir = folder("controllers");
    std::fs::write(dir.join("rules/controllers.toml"), "[x]\nrules = 5\n").expect("write");
    let scenario = repository("scenarios/scenario1.toml");
    let codes = codes_in(&dir, &["sim", &scenario, "--controller", "x"]);
    assert_eq!(codes, ["E0404"]);
}

#[test]
fn bad_fll_files_are_located_errors() {
    let fan = std::fs::read_to_string(repository("tests/data/fll/fan.fll")).expect("fan.fll");
    for (case, from, to, code) in [
        (
            "unsupported",
            "term: cool Ramp 25.000 10.000",
            "term: cool Sinusoid 25.000",
            "E0501",
        ),
        (
            "formula",
            "term: cool Ramp 25.000 10.000",
            "term: cool Function max(0, min(1, (25 - x) / 15)",
            "E0519",
        ),
        (
            "formula-name",
            "term: cool Ramp 25.000 10.000",
            "term: cool Function max(0, min(1, (25 - temperatur) / 15))",
            "E0145",
        ),
        ("syntax", "  enabled: true\n", "  enabled true ?\n", "E0502"),
        (
            "unknown",
            "if temperature is cool then",
            "if temperature is boiling then",
            "E0503",
        ),
    ] {
        assert!(fan.contains(from), "{case}: the fixture changed");
        let dir = folder(&format!("fll-{case}"));
        std::fs::write(dir.join("e.fll"), fan.replacen(from, to, 1)).expect("write");
        let codes = codes_in(&dir, &["check", "e.fll"]);
        assert!(codes.contains(&code.to_string()), "{case}: {codes:?}");
    }
}

#[test]
fn a_file_that_decides_nothing_is_refused_where_a_controller_runs() {
    let dir = folder("not-a-controller");
    std::fs::write(dir.join("empty.bbfm"), "").expect("write");
    let check = Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args(["check", "empty.bbfm"])
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert_eq!(check.status.code(), Some(0), "check only warns");
    assert!(String::from_utf8_lossy(&check.stderr).contains("warning[E0142]"));
    assert_eq!(codes_in(&dir, &["eval", "empty.bbfm"]), ["E0142"]);
    assert_eq!(
        codes_in(&dir, &["export", "empty.bbfm", "--to", "c"]),
        ["E0142"]
    );
}
