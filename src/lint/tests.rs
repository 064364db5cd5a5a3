use super::*;

#[test]
fn codes_and_names_are_unique_and_well_formed() {
    let mut codes: Vec<&str> = LINTS.iter().map(|l| l.code).collect();
    let mut names: Vec<&str> = LINTS.iter().map(|l| l.name).collect();
    codes.sort();
    names.sort();
    codes.dedup();
    names.dedup();
    assert_eq!(codes.len(), LINTS.len());
    assert_eq!(names.len(), LINTS.len());
    for lint in LINTS {
        assert!(
            lint.code.starts_with('L') && lint.code.len() == 4,
            "{}",
            lint.code
        );
        assert!(
            lint.name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c == '-'),
            "{}",
            lint.name
        );
        for section in ["What it does:", "Why is this bad?", "Example:"] {
            assert!(
                lint.doc.contains(section),
                "{} lacks `{section}`",
                lint.name
            );
        }
    }
}

#[test]
fn lints_are_found_by_code_or_name() {
    assert_eq!(find("L002").map(|l| l.name), Some("conflicting-rules"));
    assert_eq!(find("l002").map(|l| l.name), Some("conflicting-rules"));
    assert_eq!(find("coverage-gap").map(|l| l.code), Some("L005"));
    assert!(find("no-such-lint").is_none());
}
