//! `bbfm fmt`: the repository's rule files are formatted, formatting keeps
//! the IR and is idempotent, and no layout of a file changes its formatted
//! text (random white space, random damage).

use crate::common::{bbfm, files_with_extension};
use bbfm::format::format;
use bbfm::frontend::analyse;
use bbfm::source::SourceFile;
use proptest::prelude::*;
use std::path::PathBuf;

/// The folders whose rule files must be formatted (`bbfm fmt --check`).
const FORMATTED: &[&str] = &["rules", "tests/data"];

#[test]
fn the_repositorys_rule_files_are_formatted() {
    let mut args = vec!["fmt", "--check"];
    args.extend(FORMATTED);
    let out = bbfm(&args);
    assert!(
        out.status.success(),
        "run `cargo run --release -- fmt {}`:\n{}",
        FORMATTED.join(" "),
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn check_exits_1_with_a_diff_and_fmt_rewrites_the_file() {
    let dir = std::env::temp_dir().join(format!("bbfm-fmt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("messy.bbfm");
    let messy = "input a in [0,1] {\nN=sigmoid(-8,0.5)\nFAR = sigmoid(8, 0.5)  # far\n}\noutput u in [0, 1] step 0.1 {\n  S = gaussian(0, 0.2)\n}\nbehaviour b {\ntable (a)=>(u) {\n1: N => S\n10: FAR => S\n}\n}\nfusion lexicographic { priority b }\n";
    std::fs::write(&file, messy).expect("write");
    let path = file.to_string_lossy().to_string();
    let check = bbfm(&["fmt", "--check", &path]);
    assert_eq!(check.status.code(), Some(1));
    let diff = String::from_utf8_lossy(&check.stdout);
    assert!(
        diff.contains("-N=sigmoid(-8,0.5)") && diff.contains("+  N   = sigmoid(-8, 0.5)"),
        "{diff}"
    );
    assert_eq!(
        std::fs::read_to_string(&file).expect("read"),
        messy,
        "--check writes nothing"
    );
    assert!(bbfm(&["fmt", &path]).status.success());
    let formatted = std::fs::read_to_string(&file).expect("read");
    assert!(
        formatted.contains("     1: N   => S\n    10: FAR => S\n"),
        "{formatted}"
    );
    assert_eq!(bbfm(&["fmt", "--check", &path]).status.code(), Some(0));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_with_syntax_errors_is_left_as_it_is_and_its_errors_reported() {
    let out = bbfm(&["fmt", "--check", "tests/data/check/many-errors.bbfm"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("error[E0") && stderr.contains("not formatted"),
        "{stderr}"
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("1 left as they are"));
}

/// Every rule file of the repository that parses, with its text (read once
/// per test process: the property tests pick from it per case).
fn parsing_files() -> &'static [(PathBuf, String)] {
    static FILES: std::sync::OnceLock<Vec<(PathBuf, String)>> = std::sync::OnceLock::new();
    FILES.get_or_init(read_parsing_files)
}

fn read_parsing_files() -> Vec<(PathBuf, String)> {
    ["rules", "tests/data"]
        .iter()
        .flat_map(|folder| files_with_extension(folder, "bbfm"))
        .map(|path| {
            let text = std::fs::read_to_string(&path).expect("read");
            (path, text)
        })
        .filter(|(_, text)| !bbfm::diagnostic::has_errors(&bbfm::syntax::parse(text).1))
        .collect()
}

fn ir(text: &str) -> serde_json::Value {
    serde_json::to_value(analyse(&SourceFile::new("f.bbfm", text)).controller).expect("json")
}

#[test]
fn formatting_every_rule_file_keeps_its_ir_and_is_idempotent() {
    let files = parsing_files();
    assert!(files.len() > 50, "{} files", files.len());
    for (path, text) in files {
        let once = format(text);
        assert_eq!(ir(&once), ir(text), "{}", path.display());
        assert_eq!(format(&once), once, "{} is not idempotent", path.display());
    }
}

/// The same file with its white space changed: each run of spaces or tabs
/// becomes 1-3 random ones, lines get random indentation and trailing
/// spaces.
fn relaid(text: &str, seed: u64) -> String {
    let mut rng = crate::common::SplitMix(seed);
    let mut out = String::new();
    for line in text.lines() {
        out.push_str(&" ".repeat((rng.next_u64() % 5) as usize));
        let mut in_space = false;
        for c in line.trim_start().chars() {
            if c == ' ' || c == '\t' {
                if !in_space {
                    let n = 1 + (rng.next_u64() % 3) as usize;
                    out.push_str(if rng.next_u64().is_multiple_of(4) {
                        "\t"
                    } else {
                        " "
                    });
                    out.push_str(&" ".repeat(n - 1));
                }
                in_space = true;
            } else {
                in_space = false;
                out.push(c);
            }
        }
        out.push_str(&" ".repeat((rng.next_u64() % 3) as usize));
        out.push('\n');
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn any_layout_of_a_file_formats_to_the_same_text(pick in 0usize..1000, seed in any::<u64>()) {
        let files = parsing_files();
        let (path, text) = &files[pick % files.len()];
        // Spaces inside comments are the author's: compare files without them.
        let text: String = text.lines().filter(|l| !l.contains('#')).map(|l| format!("{l}\n")).collect();
        let shaken = relaid(&text, seed);
        prop_assert_eq!(format(&shaken), format(&text), "{}", path.display());
    }

    #[test]
    fn a_damaged_file_formats_to_the_same_ir_or_is_refused(pick in 0usize..1000, at in any::<prop::sample::Index>(), byte in any::<u8>()) {
        let files = parsing_files();
        let (_, text) = &files[pick % files.len()];
        let mut bytes = text.clone().into_bytes();
        let k = at.index(bytes.len().max(1)).min(bytes.len().saturating_sub(1));
        if !bytes.is_empty() {
            bytes[k] = byte;
        }
        let damaged = String::from_utf8_lossy(&bytes).to_string();
        let (_, diagnostics) = bbfm::syntax::parse(&damaged);
        if !bbfm::diagnostic::has_errors(&diagnostics) {
            let once = format(&damaged);
            prop_assert_eq!(ir(&once), ir(&damaged));
            prop_assert_eq!(format(&once), once);
        }
    }
}
