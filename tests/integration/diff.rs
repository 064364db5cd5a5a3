//! `bbfm diff`: equal controllers exit 0, a one-rule edit is found with the
//! rule named, and controllers compare across formats.

use super::common::{bbfm, root};
use std::path::PathBuf;

/// A scratch folder of this test process.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-diff-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

/// The paper's controller with rule 6 of obstacle avoidance turning the other way.
fn edited_paper_controller() -> PathBuf {
    let text = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("rules/bbfm.bbfm");
    let row = "     6: N N M -  => M No\n";
    assert!(
        text.contains(row),
        "rule 6 of obstacle avoidance is as expected"
    );
    let path = scratch("edit").join("bbfm-edited.bbfm");
    std::fs::write(&path, text.replace(row, "     6: N N M -  => M Po\n")).expect("written");
    path
}

fn stdout(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn a_controller_equals_itself() {
    let output = bbfm(&["diff", "rules/bbfm.bbfm", "rules/bbfm.bbfm", "--grid", "5"]);
    assert_eq!(output.status.code(), Some(0), "{}", stdout(&output));
    insta::assert_snapshot!("diff_equal", stdout(&output));
}

#[test]
fn a_one_rule_edit_is_found_with_the_rule_named() {
    let edited = edited_paper_controller();
    let edited_name = edited.to_string_lossy().into_owned();
    let output = bbfm(&["diff", "rules/bbfm.bbfm", &edited_name, "--grid", "5"]);
    assert_eq!(output.status.code(), Some(1));
    let text = stdout(&output).replace(&edited_name, "EDITED");
    // The edited rule is named as changed and as having fired at the witness.
    assert!(text.contains("obstacle_avoidance 6: changed"), "{text}");
    assert!(text.contains("obstacle_avoidance 6 at"), "{text}");
    assert!(text.contains("u: equal"), "{text}");
    assert!(text.contains("omega: differs"), "{text}");
    insta::assert_snapshot!("diff_one_rule_edit", text);
}

#[test]
fn a_csv_of_inputs_limits_the_comparison_to_its_rows() {
    let edited = edited_paper_controller();
    let edited_name = edited.to_string_lossy().into_owned();
    // examples/situations.csv has no row where rule 6 fires alone; both rows
    // below do differ or not as the rule says.
    let csv = scratch("csv").join("rows.csv");
    std::fs::write(
        &csv,
        "d_l,d_f,d_r,alpha,rho,e_d\n0.2,0.2,1.05,0,5,0\n4,4,4,0,5,0\n",
    )
    .expect("written");
    let output = bbfm(&[
        "diff",
        "rules/bbfm.bbfm",
        &edited_name,
        "--csv",
        &csv.to_string_lossy(),
    ]);
    let text = stdout(&output);
    assert_eq!(output.status.code(), Some(1), "{text}");
    assert!(text.contains("2 inputs compared (the rows of"), "{text}");
    assert!(text.contains("omega: differs at 1 of 2 inputs"), "{text}");
}

#[test]
fn an_engine_equals_its_import_in_another_format() {
    let dir = scratch("formats");
    let imported = dir.join("fan.bbfm");
    let imported_name = imported.to_string_lossy().into_owned();
    let import = bbfm(&["import", "tests/data/fll/fan.fll", "-o", &imported_name]);
    assert_eq!(import.status.code(), Some(0));
    let output = bbfm(&[
        "diff",
        "tests/data/fll/fan.fll",
        &imported_name,
        "--grid",
        "21",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stdout(&output));
    assert!(stdout(&output).contains("speed: equal at all 441 inputs"));
}

#[test]
fn matlab_sampling_against_fuzzylite_integration_differs_everywhere_slightly() {
    // The same tipper under MATLAB's 101 points and pyfuzzylite's 1000 midpoints.
    let dir = scratch("tipper");
    let fll = dir.join("tipper.fll");
    let fll_name = fll.to_string_lossy().into_owned();
    let export = bbfm(&[
        "export",
        "tests/data/fis/tipper.fis",
        "--to",
        "fll",
        "--profile",
        "pyfuzzylite",
        "-o",
        &fll_name,
    ]);
    assert_eq!(export.status.code(), Some(0));
    let output = bbfm(&[
        "diff",
        "tests/data/fis/tipper.fis",
        &fll_name,
        "--grid",
        "11",
    ]);
    assert_eq!(output.status.code(), Some(1));
    let loose = bbfm(&[
        "diff",
        "tests/data/fis/tipper.fis",
        &fll_name,
        "--grid",
        "11",
        "--tolerance",
        "0.01",
    ]);
    assert_eq!(loose.status.code(), Some(0), "{}", stdout(&loose));
}

#[test]
fn controllers_of_different_inputs_are_a_usage_error() {
    let output = bbfm(&["diff", "rules/bbfm.bbfm", "tests/data/fll/fan.fll"]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("the controllers read different inputs"),
        "{stderr}"
    );
}
