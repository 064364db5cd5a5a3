//! The TextMate grammar (`editors/vscode/syntaxes/bbfm.tmLanguage.json`) run
//! as an editor runs it, on every bundled rule file: every character that
//! is not white space gets a scope, none is `invalid`, and the scopes that
//! matter are the expected ones.

use crate::common::{files_with_extension, root};
use fancy_regex::Regex;

struct Pattern {
    scope: String,
    regex: Regex,
}

fn grammar() -> Vec<Pattern> {
    let path = root().join("editors/vscode/syntaxes/bbfm.tmLanguage.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("grammar")).expect("json");
    json["patterns"]
        .as_array()
        .expect("patterns")
        .iter()
        .map(|p| Pattern {
            scope: p["name"].as_str().expect("name").to_string(),
            regex: Regex::new(p["match"].as_str().expect("match-only patterns")).expect("regex"),
        })
        .collect()
}

/// A line's tokens as TextMate finds them: at each position the pattern
/// whose match starts first (the earlier pattern on a tie); what lies
/// between matches is returned as unscoped text.
fn tokens<'a>(patterns: &[Pattern], line: &'a str) -> Vec<(&'a str, Option<String>)> {
    let mut out = Vec::new();
    let mut at = 0;
    while at < line.len() {
        let best = patterns
            .iter()
            .filter_map(|p| {
                let m = p.regex.find_from_pos(line, at).ok().flatten()?;
                (m.end() > m.start()).then(|| (m.start(), m.end(), &p.scope))
            })
            .min_by_key(|(start, _, _)| *start);
        match best {
            Some((start, end, scope)) => {
                if start > at {
                    out.push((&line[at..start], None));
                }
                out.push((&line[start..end], Some(scope.clone())));
                at = end;
            }
            None => {
                out.push((&line[at..], None));
                break;
            }
        }
    }
    out
}

#[test]
fn every_token_of_the_bundled_rule_files_is_classified() {
    let patterns = grammar();
    let mut files = files_with_extension("rules", "bbfm");
    files.extend(files_with_extension("tests/data/lint", "bbfm"));
    assert!(files.len() > 5);
    for path in files {
        let text = std::fs::read_to_string(&path).expect("read");
        for (k, line) in text.lines().enumerate() {
            for (token, scope) in tokens(&patterns, line) {
                match scope {
                    None => assert!(
                        token.trim().is_empty(),
                        "{}:{}: `{token}` has no scope in `{line}`",
                        path.display(),
                        k + 1
                    ),
                    Some(scope) => assert!(!scope.starts_with("invalid"), "{scope}"),
                }
            }
        }
    }
}

#[test]
fn keywords_shapes_numbers_and_comments_get_their_scopes() {
    let patterns = grammar();
    let line = "  N = gaussian(-pi/2, 0.3e-1)  # near";
    let scoped: Vec<(&str, String)> = tokens(&patterns, line)
        .into_iter()
        .filter_map(|(t, s)| Some((t, s?)))
        .collect();
    let scope_of = |token: &str| {
        scoped
            .iter()
            .find(|(t, _)| *t == token)
            .map(|(_, s)| s.as_str())
            .unwrap_or("none")
    };
    assert_eq!(scope_of("gaussian"), "support.function.shape.bbfm");
    assert_eq!(scope_of("-pi"), "constant.language.bbfm");
    assert_eq!(scope_of("0.3e-1"), "constant.numeric.bbfm");
    assert_eq!(scope_of("# near"), "comment.line.number-sign.bbfm");
    let line = "behaviour b { rule 3: if d_l is not N then u is S }";
    let scoped: Vec<(&str, Option<String>)> = tokens(&patterns, line);
    let find = |token: &str| {
        scoped
            .iter()
            .find(|(t, _)| *t == token)
            .and_then(|(_, s)| s.clone())
    };
    assert_eq!(
        find("behaviour").as_deref(),
        Some("keyword.declaration.bbfm")
    );
    assert_eq!(find("rule").as_deref(), Some("keyword.control.bbfm"));
    assert_eq!(find("3").as_deref(), Some("entity.name.label.bbfm"));
    assert_eq!(find("not").as_deref(), Some("keyword.operator.word.bbfm"));
    assert_eq!(find("d_l").as_deref(), Some("variable.other.bbfm"));
}

#[test]
fn the_vscode_extension_starts_bbfm_lsp_for_the_languages_it_declares() {
    let dir = root().join("editors/vscode");
    let package: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("package.json")).expect("package"))
            .expect("json");
    let languages: Vec<&str> = package["contributes"]["languages"]
        .as_array()
        .expect("languages")
        .iter()
        .filter_map(|l| l["id"].as_str())
        .collect();
    assert_eq!(languages, ["bbfm", "fll", "fis", "fcl"]);
    let grammar = package["contributes"]["grammars"][0]["path"]
        .as_str()
        .expect("grammar path");
    assert!(dir.join(grammar).exists());
    let extension = std::fs::read_to_string(dir.join("extension.js")).expect("extension.js");
    assert!(extension.contains(r#"args: ["lsp"]"#));
    for language in languages {
        assert!(extension.contains(&format!("\"{language}\"")), "{language}");
    }
}

#[test]
fn shell_completions_name_every_command() {
    for shell in ["bash", "zsh", "fish"] {
        let out = crate::common::bbfm(&["completions", shell]);
        assert!(out.status.success(), "{shell}");
        let script = String::from_utf8_lossy(&out.stdout);
        for command in ["check", "lint", "fmt", "lsp", "sim", "tune"] {
            assert!(script.contains(command), "{shell} lacks {command}");
        }
    }
}
