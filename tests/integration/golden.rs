//! `bbfm test`: the golden decision cases beside a rule file.

use super::common::{bbfm, root};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-golden-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn the_paper_controller_passes_its_shipped_cases() {
    let output = bbfm(&["test", "rules/bbfm.bbfm"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stdout));
    assert!(text(&output.stdout).contains("rules/bbfm.bbfm: 47 cases, 0 changed"));
}

#[test]
fn a_one_rule_edit_changes_its_case_and_names_the_rule() {
    let dir = scratch("edit");
    let original = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("readable");
    let row = "     6: N N M -  => M No\n";
    assert!(original.contains(row));
    std::fs::write(
        dir.join("bbfm.bbfm"),
        original.replace(row, "     6: N N M -  => M Po\n"),
    )
    .expect("written");
    std::fs::copy(
        root().join("rules/bbfm.cases.csv"),
        dir.join("bbfm.cases.csv"),
    )
    .expect("copied");
    let file = dir.join("bbfm.bbfm").to_string_lossy().into_owned();
    let output = bbfm(&["test", &file]);
    assert_eq!(output.status.code(), Some(1));
    let report = text(&output.stdout).replace(&dir.to_string_lossy().into_owned(), "DIR");
    assert!(
        report.contains("case `obstacle_avoidance 6` changed"),
        "{report}"
    );
    insta::assert_snapshot!("test_one_rule_edit", report);
    // Accepting the new decisions makes the next run pass.
    let update = bbfm(&["test", &file, "--update"]);
    assert_eq!(update.status.code(), Some(0));
    assert!(text(&update.stdout).contains("47 cases (1 changed)"));
    assert_eq!(bbfm(&["test", &file]).status.code(), Some(0));
}

#[test]
fn a_file_without_cases_fails_until_update_writes_one_case_per_rule() {
    let dir = scratch("new");
    let engine = dir.join("fan.fll");
    std::fs::copy(root().join("tests/data/fll/fan.fll"), &engine).expect("copied");
    let file = engine.to_string_lossy().into_owned();
    let missing = bbfm(&["test", &file]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(
        text(&missing.stderr).contains("--update` writes one"),
        "{}",
        text(&missing.stderr)
    );
    let update = bbfm(&["test", &file, "--update"]);
    assert_eq!(update.status.code(), Some(0), "{}", text(&update.stderr));
    let cases = std::fs::read_to_string(dir.join("fan.cases.csv")).expect("written");
    let rows = cases.lines().filter(|l| !l.starts_with('#')).count() - 1;
    let rules = std::fs::read_to_string(&engine)
        .expect("readable")
        .lines()
        .filter(|l| l.trim_start().starts_with("rule:"))
        .count();
    assert!(
        rows >= 1 && rows <= rules,
        "{rows} cases for {rules} rules:\n{cases}"
    );
    assert_eq!(bbfm(&["test", &file]).status.code(), Some(0));
}

#[test]
fn every_error_of_a_cases_file_is_reported_at_once() {
    let dir = scratch("broken");
    std::fs::copy(root().join("rules/bbfm.bbfm"), dir.join("bbfm.bbfm")).expect("copied");
    std::fs::write(
        dir.join("bbfm.cases.csv"),
        "case,d_l,d_f,d_r,alpha,rho,e_d,u,omegaa\n\
         a,1,1,1,0,5,0,0.3,1\n\
         b,1,x,1,0,5,0,0.3\n\
         c,1,1,1,0,5,0,fast,1\n",
    )
    .expect("written");
    let file = dir.join("bbfm.bbfm").to_string_lossy().into_owned();
    let output = bbfm(&["test", &file]);
    assert_eq!(output.status.code(), Some(1));
    let stderr = text(&output.stderr).replace(&dir.to_string_lossy().into_owned(), "DIR");
    insta::assert_snapshot!("test_broken_cases_file", stderr);
}
