//! The invariants of ARCHITECTURE.md, checked on the source text.

use super::common::{files_with_extension, relative};

/// The non-test code of a source file: unit tests may reach anywhere.
fn production_code(path: &std::path::Path) -> String {
    if path.file_name().is_some_and(|n| n == "tests.rs") {
        return String::new();
    }
    let text = std::fs::read_to_string(path).expect("readable");
    match text.find("#[cfg(test)]") {
        Some(at) => text[..at].to_string(),
        None => text,
    }
}

/// Every `crate::MODULE` the production code under `src/DIR` refers to.
fn references(dir: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    for path in files_with_extension(&format!("src/{dir}"), "rs") {
        let text = production_code(&path);
        for (i, _) in text.match_indices("crate::") {
            let module: String = text[i + 7..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            found.push((relative(&path), module));
        }
    }
    found
}

fn assert_no_reference(dir: &str, forbidden: &[&str]) {
    for (file, module) in references(dir) {
        assert!(
            !forbidden.contains(&module.as_str()),
            "{file} refers to crate::{module}"
        );
    }
}

#[test]
fn engine_runs_on_tables_alone() {
    assert_no_reference(
        "engine",
        &[
            "ir",
            "syntax",
            "source",
            "cli",
            "frontend",
            "reference",
            "check",
        ],
    );
}

#[test]
fn exporters_read_the_tables_alone() {
    for (file, module) in references("export") {
        assert!(
            ["compile", "membership"].contains(&module.as_str()),
            "{file} refers to crate::{module}"
        );
    }
}

#[test]
fn reference_evaluator_is_independent_of_the_compiled_path() {
    let text =
        std::fs::read_to_string(super::common::root().join("src/reference.rs")).expect("readable");
    for forbidden in ["crate::compile", "crate::engine"] {
        assert!(
            !text.contains(forbidden),
            "src/reference.rs uses {forbidden}"
        );
    }
}

#[test]
fn stages_only_look_backwards() {
    assert_no_reference(
        "syntax",
        &["ir", "check", "compile", "engine", "cli", "frontend"],
    );
    assert_no_reference("ir", &["check", "compile", "engine", "cli", "frontend"]);
    assert_no_reference("check", &["compile", "engine", "cli", "frontend", "syntax"]);
    assert_no_reference(
        "compile",
        &["engine", "cli", "frontend", "syntax", "check", "lint"],
    );
    assert_no_reference(
        "lint",
        &["syntax", "engine", "cli", "frontend", "reference"],
    );
}

#[test]
fn baselines_know_the_simulator_and_nothing_of_rule_files() {
    assert_no_reference(
        "baseline",
        &[
            "engine",
            "compile",
            "ir",
            "syntax",
            "source",
            "check",
            "lint",
            "frontend",
            "reference",
            "cli",
        ],
    );
}

#[test]
fn the_world_generator_knows_the_simulator_and_the_generator_alone() {
    for (file, module) in references("worlds") {
        assert!(
            ["sim", "rng"].contains(&module.as_str()),
            "{file} refers to crate::{module}"
        );
    }
}

#[test]
fn nothing_outside_syntax_names_pest() {
    for path in files_with_extension("src", "rs") {
        let name = relative(&path);
        if name.starts_with("src/syntax/") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        assert!(
            !text.contains("pest::") && !text.contains("pest_derive"),
            "{name} names pest"
        );
    }
}

#[test]
fn only_the_cli_prints() {
    for path in files_with_extension("src", "rs") {
        let name = relative(&path);
        if name.starts_with("src/cli/") || name == "src/main.rs" {
            continue;
        }
        let text = production_code(&path);
        for call in ["println!", "eprintln!", "print!(", "eprint!(", "std::fs::"] {
            assert!(!text.contains(call), "{name} uses {call}");
        }
    }
}
