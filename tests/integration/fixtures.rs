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
fn every_registered_code_is_triggered_by_a_fixture_or_a_test() {
    let files = super::common::files_with_extension("tests/data/check", "bbfm");
    assert!(files.len() >= 26, "{}", files.len());
    let mut covered: Vec<String> = files
        .iter()
        .map(|f| std::fs::read_to_string(f).expect("readable"))
        .flat_map(|t| expected_codes(&t))
        .collect();
    covered.sort();
    covered.dedup();
    // Every code of the registry is triggered by a test: a fixture that
    // expects it (`# expect:` here, `% expect:` in FIS files and the like
    // under tests/data), or an integration test that asserts it (E0002, not
    // UTF-8, cannot be a text fixture; the Takagi-Sugeno checks are tested
    // with the engines they guard; E03xx-E05xx in `error_codes`).
    let mut evidence: String = super::common::files_with_extension("tests/integration", "rs")
        .iter()
        .filter(|f| !f.ends_with("fixtures.rs"))
        .map(|f| std::fs::read_to_string(f).expect("readable"))
        .collect();
    for folder in ["tests/data/fis", "tests/data/fcl", "tests/data/fll"] {
        for ext in ["fis", "fcl", "fll"] {
            for f in super::common::files_with_extension(folder, ext) {
                evidence.push_str(&std::fs::read_to_string(f).unwrap_or_default());
            }
        }
    }
    for code in bbfm::diagnostic::codes::all() {
        let asserted = evidence.contains(&format!("\"{}\"", code.code))
            || evidence.contains(&format!("[{}]", code.code))
            || evidence.contains(&format!("expect: {}", code.code));
        assert!(
            asserted || covered.iter().any(|c| c == code.code),
            "no fixture and no test triggers {} ({})",
            code.code,
            code.name
        );
    }
}
