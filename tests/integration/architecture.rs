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

/// The top-level modules each module may use (ARCHITECTURE.md's code map).
/// Every module of `src/` has a row, so a new module must be placed.
const MAY_IMPORT: &[(&str, &[&str])] = &[
    ("source", &[]),
    ("suggest", &[]),
    ("rng", &[]),
    ("membership", &[]),
    ("format", &[]),
    ("fuzzy", &["membership"]),
    ("diagnostic", &["source", "suggest", "membership", "fuzzy"]),
    ("render", &["source", "diagnostic"]),
    ("syntax", &["source", "diagnostic"]),
    (
        "ir",
        &[
            "syntax",
            "membership",
            "fuzzy",
            "diagnostic",
            "source",
            "suggest",
        ],
    ),
    ("check", &["ir", "membership", "fuzzy", "diagnostic"]),
    ("compile", &["ir", "membership", "fuzzy"]),
    (
        "lint",
        &[
            "ir",
            "compile",
            "membership",
            "fuzzy",
            "diagnostic",
            "suggest",
            "rng",
            "source",
        ],
    ),
    ("engine", &["compile", "membership", "fuzzy"]),
    ("export", &["compile", "membership", "fuzzy"]),
    ("reference", &["ir", "membership", "fuzzy"]),
    (
        "interchange",
        &["ir", "membership", "fuzzy", "diagnostic", "source"],
    ),
    (
        "frontend",
        &[
            "syntax",
            "ir",
            "check",
            "compile",
            "interchange",
            "lint",
            "diagnostic",
            "source",
        ],
    ),
    ("sim", &["engine", "compile", "rng", "diagnostic", "source"]),
    ("worlds", &["sim", "rng"]),
    // `src/bin/`: the binaries besides bbfm reach the library through `bbfm::cli`.
    ("bin", &["cli"]),
    ("baseline", &["sim"]),
    (
        "inspect",
        &["compile", "engine", "fuzzy", "membership", "rng", "sim"],
    ),
    (
        "tune",
        &[
            "frontend",
            "ir",
            "compile",
            "engine",
            "sim",
            "membership",
            "rng",
            "source",
        ],
    ),
];

/// The top-level module of a source file (`src/ir/lower.rs` -> `ir`).
fn module_of(path: &str) -> String {
    let inner = path.trim_start_matches("src/");
    let first = inner.split('/').next().unwrap_or(inner);
    first.trim_end_matches(".rs").to_string()
}

/// Every top-level module the production code of `path` names: `crate::X`
/// paths anywhere (`use`, `pub use`, inline paths) and each first segment of
/// a grouped `use crate::{X, Y::Z}`. Comments are skipped.
fn modules_named(path: &std::path::Path) -> Vec<String> {
    let code: String = production_code(path)
        .lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n");
    let mut found = Vec::new();
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + 7..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            for item in group.split(',') {
                let first: String = item
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !first.is_empty() {
                    found.push(first);
                }
            }
        } else {
            found.push(
                rest.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect(),
            );
        }
    }
    found
}

/// Every `(file, module)` the production code under `src/DIR` refers to.
fn references(dir: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    for path in files_with_extension(&format!("src/{dir}"), "rs") {
        for module in modules_named(&path) {
            found.push((relative(&path), module));
        }
    }
    found
}

#[test]
fn every_module_imports_only_what_the_code_map_allows() {
    for path in files_with_extension("src", "rs") {
        let file = relative(&path);
        let module = module_of(&file);
        if module == "lib" || module == "main" || module == "cli" {
            continue; // the CLI may use everything
        }
        let Some((_, allowed)) = MAY_IMPORT.iter().find(|(m, _)| *m == module) else {
            panic!("{file}: module `{module}` has no row in MAY_IMPORT (and ARCHITECTURE.md)");
        };
        for used in modules_named(&path) {
            assert!(
                used == module || allowed.contains(&used.as_str()),
                "{file} uses crate::{used}, which `{module}` may not import"
            );
        }
    }
}

#[test]
fn the_import_scan_sees_grouped_imports_and_re_exports() {
    let dir = std::env::temp_dir().join(format!("bbfm-arch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("probe.rs");
    std::fs::write(
        &file,
        "use crate::{ir::Controller, engine};\npub use crate::compile::Tables;\n// crate::cli in a comment\nfn f() { crate::sim::run(); }\n#[cfg(test)]\nuse crate::syntax;\n",
    )
    .expect("write probe");
    let found = modules_named(&file);
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(found, ["ir", "engine", "compile", "sim"]);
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
            ["compile", "membership", "fuzzy"].contains(&module.as_str()),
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
fn the_vocabulary_is_a_leaf() {
    for (file, module) in references("fuzzy") {
        assert!(
            ["fuzzy", "membership"].contains(&module.as_str()),
            "{file} refers to crate::{module}"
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
