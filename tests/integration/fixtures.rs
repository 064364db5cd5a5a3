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
    for code in [
        "E0001", "E0101", "E0102", "E0103", "E0104", "E0105", "E0106", "E0107", "E0108", "E0109",
        "E0110", "E0111", "E0112", "E0113", "E0114", "E0115", "E0116", "E0117", "E0118", "E0119",
        "E0120", "E0121", "E0122", "E0123", "E0124", "E0201", "E0202", "E0203", "E0204", "E0205",
        "E0206", "E0207", "E0208", "E0210", "E0211", "E0215", "E0140", "E0141", "E0216", "E0217",
    ] {
        assert!(covered.iter().any(|c| c == code), "no fixture for {code}");
    }
}
