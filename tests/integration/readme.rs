//! README's commands stay true.

use super::common::root;
use std::process::Command;

fn readme() -> String {
    std::fs::read_to_string(root().join("README.md")).expect("README.md")
}

#[test]
fn readme_opens_with_the_two_commands() {
    let text = readme();
    let blocks: Vec<&str> = text
        .split("```")
        .skip(1)
        .step_by(2)
        .take(2)
        .map(str::trim)
        .collect();
    assert_eq!(blocks, ["cargo run --release", "tests/run-all.sh"]);
    let ci = std::fs::read_to_string(root().join(".ci/run")).expect(".ci/run");
    assert!(
        ci.lines().any(|l| l.trim() == "bash tests/run-all.sh"),
        ".ci/run must run README's test command"
    );
    let all = std::fs::read_to_string(root().join("tests/run-all.sh")).expect("run-all.sh");
    assert!(
        all.lines().any(|l| l.trim() == "cargo test"),
        "tests/run-all.sh runs cargo test first"
    );
}

#[test]
fn every_bbfm_command_in_readme_runs() {
    // Commands written as `cargo run --release -- ARGS` in README's text.
    let text = readme().replace('\n', " ");
    let mut ran = 0;
    for piece in text.split("`cargo run --release -- ").skip(1) {
        let command = piece.split('`').next().expect("closing backtick");
        let args: Vec<&str> = command.split_whitespace().collect();
        let out = Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .args(&args)
            .current_dir(root())
            .output()
            .expect("runs");
        assert_eq!(
            out.status.code(),
            Some(0),
            "`{command}`: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        ran += 1;
    }
    assert!(ran >= 1);
}

#[test]
fn the_error_sample_in_readme_is_what_bbfm_prints() {
    let text = readme();
    let start = text
        .find("error[E0102]: unknown term `Lpo`")
        .expect("the sample");
    let sample = &text[start..start + text[start..].find("```").expect("closing fence")];
    let out = Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args(["check", "rules/paper/table1-3-as-printed.bbfm"])
        .current_dir(root())
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(sample.trim_end()),
        "README sample:\n{sample}\nbbfm printed:\n{stderr}"
    );
}
