//! `tests/data/check/*.bbfm`: broken rule files, one defect each (and one with
//! many). Each file's `# expect: CODE` lines must be exactly the codes reported,
//! in order; the rendered diagnostics are snapshots.

use super::common::{relative, source};
use bbfm::frontend::analyse;

fn expected_codes(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("# expect:"))
        .map(|c| c.trim().to_string())
        .collect()
}

#[test]
fn every_broken_file_reports_exactly_its_defects() {
    insta::glob!(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/check"),
        "*.bbfm",
        |path| {
            let file = source(&relative(path));
            let analysis = analyse(&file);
            let codes: Vec<String> = analysis
                .diagnostics
                .iter()
                .map(|d| d.code.to_string())
                .collect();
            assert_eq!(codes, expected_codes(&file.text), "{}", file.name);
            insta::assert_snapshot!(bbfm::render::render(&file, &analysis.diagnostics));
        }
    );
}

#[test]
fn there_are_at_least_25_single_defect_fixtures_covering_every_code() {
    let files = super::common::files_with_extension("tests/data/check", "bbfm");
    assert!(files.len() >= 26, "{}", files.len());
    let mut covered: Vec<String> = files
        .iter()
        .map(|f| std::fs::read_to_string(f).expect("readable"))
        .flat_map(|t| expected_codes(&t))
        .collect();
    covered.sort();
    covered.dedup();
    // Every code of the rule language (E00xx-E02xx in the registry) has a
    // fixture, or an integration test that triggers it and asserts its code
    // (E0002, not UTF-8, cannot be a text fixture; the Takagi-Sugeno checks
    // are tested with the engines they guard).
    let tests: String = super::common::files_with_extension("tests/integration", "rs")
        .iter()
        .filter(|f| !f.ends_with("fixtures.rs"))
        .map(|f| std::fs::read_to_string(f).expect("readable"))
        .collect();
    for code in bbfm::diagnostic::codes::all() {
        if code.code >= "E0300" {
            continue;
        }
        let asserted = tests.contains(&format!("\"{}\"", code.code))
            || tests.contains(&format!("[{}]", code.code));
        assert!(
            asserted || covered.iter().any(|c| c == code.code),
            "no fixture in tests/data/check and no test for {} ({})",
            code.code,
            code.name
        );
    }
}
