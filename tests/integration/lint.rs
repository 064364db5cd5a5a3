//! The linter: the paper's tables as printed, the bundled controller, one
//! fixture per lint, and the `bbfm lint` / `bbfm explain` command line.

use super::common::bbfm;

use super::common::{relative, source};
use bbfm::diagnostic::Diagnostic;
use bbfm::lint::{LINTS, Level, Options, UNKNOWN_LINT};

/// Front-end diagnostics and lint findings of a repository file, rendered.
fn lint_file(relative_path: &str, options: &Options) -> (Vec<Diagnostic>, String) {
    let file = source(relative_path);
    let analysis = bbfm::frontend::analyse(&file);
    let mut diagnostics = analysis.diagnostics.clone();
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("the IR compiles for linting");
    diagnostics.extend(bbfm::lint::lint(&analysis.controller, &tables, options));
    bbfm::diagnostic::sort(&mut diagnostics);
    let text = bbfm::render::render(&file, &diagnostics);
    (diagnostics, text)
}

fn codes_and_messages(diagnostics: &[Diagnostic]) -> Vec<(&str, &str)> {
    diagnostics
        .iter()
        .map(|d| (d.code, d.message.as_str()))
        .collect()
}

#[test]
fn the_paper_tables_as_printed_show_every_known_defect_by_rule_number() {
    let (diagnostics, text) =
        lint_file("rules/paper/table1-3-as-printed.bbfm", &Options::default());
    for expected in [
        "error[E0102]: unknown term `N` for `u` in rule 4 of `obstacle_avoidance`",
        "error[E0102]: unknown term `Lpo` for `omega` in rule 7 of `obstacle_avoidance`",
        "error[E0102]: unknown term `Lno` for `omega` in rule 16 of `obstacle_avoidance`",
        "error[E0102]: unknown term `Lpo` for `omega` in rule 27 of `obstacle_avoidance`",
        "warning[L002]: rule 5 of `obstacle_avoidance` and rule 1 have the same conditions",
        "warning[L002]: rule 9 of `obstacle_avoidance` and rule 4 have the same conditions",
        "warning[L004]: rule 19 of `obstacle_avoidance` is shadowed by the more general rule 11",
    ] {
        assert!(text.contains(expected), "missing `{expected}` in:\n{text}");
    }
    assert_eq!(
        diagnostics
            .iter()
            .filter(|d| d.help.as_deref() == Some("did you mean `LPo`?"))
            .count(),
        2
    );
    insta::assert_snapshot!(text);
}

#[test]
fn the_bundled_controller_lints_with_only_its_explained_warnings() {
    let (diagnostics, text) = lint_file("rules/bbfm.bbfm", &Options::default());
    // rules/bbfm.bbfm explains why e_d keeps NT and ZT although no rule of Table 3 uses them.
    assert_eq!(
        codes_and_messages(&diagnostics),
        [
            ("L008", "term `NT` of `e_d` is used by no rule"),
            ("L008", "term `ZT` of `e_d` is used by no rule")
        ],
        "{text}"
    );
}

/// The extended controller: 10 inputs, expression rules over up to 7 of
/// them, so the lints sample its product grids instead of walking them (an
/// exhaustive walk took more than five minutes). Only the terms its comments
/// say are kept on purpose are reported.
#[test]
fn the_extended_controller_lints_with_only_its_explained_warnings() {
    let (diagnostics, text) = lint_file("rules/bbfm-plus.bbfm", &Options::default());
    assert_eq!(
        codes_and_messages(&diagnostics),
        [
            ("L008", "term `M` of `d_l_hold` is used by no rule"),
            ("L008", "term `M` of `d_r_hold` is used by no rule"),
            ("L008", "term `F` of `d_f_hold` is used by no rule"),
            ("L008", "term `F` of `d_l_hold` is used by no rule"),
            ("L008", "term `F` of `d_r_hold` is used by no rule"),
            ("L008", "term `F` of `d_3_hold` is used by no rule"),
            ("L008", "term `F` of `d_6_hold` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_1` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_2` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_3` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_4` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_5` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_6` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_7` is used by no rule"),
            ("L008", "term `BLOCKED` of `d_8` is used by no rule"),
            ("L008", "term `LARGE` of `rho_gap` is used by no rule"),
            (
                "L013",
                "term `SEC1` of `alpha` lies at -2.2688, left of `BESIDE_L` declared before it at 3.1259"
            ),
            ("L008", "term `MOVING` of `u_prev` is used by no rule"),
            ("L008", "term `SHORT` of `stall_s` is used by no rule"),
            ("L008", "term `NONE` of `follow` is used by no rule"),
        ],
        "{text}"
    );
}

/// Options that turn on exactly one lint.
fn only(code: &str) -> Options {
    let mut options = Options::default();
    for lint in LINTS.iter().chain(std::iter::once(&UNKNOWN_LINT)) {
        let level = if lint.code == code {
            Level::Warn
        } else {
            Level::Allow
        };
        options.overrides.push((lint.code, level));
    }
    options
}

#[test]
fn every_lint_has_a_fixture_whose_findings_are_counted_and_snapshotted() {
    let fixtures = super::common::files_with_extension("tests/data/lint", "bbfm");
    for lint in LINTS.iter().chain(std::iter::once(&UNKNOWN_LINT)) {
        let name = format!("{}_{}.bbfm", lint.code, lint.name);
        assert!(
            fixtures.iter().any(|f| f.ends_with(&name)),
            "no fixture tests/data/lint/{name}"
        );
    }
    insta::glob!(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/lint"),
        "*.bbfm",
        |path| {
            let file_name = path
                .file_name()
                .and_then(|n| n.to_str())
                .expect("a file name");
            let code = file_name.split('_').next().expect("CODE_name.bbfm");
            let relative_path = relative(path);
            let file = source(&relative_path);
            let expected: usize = file
                .text
                .lines()
                .find_map(|l| l.strip_prefix("# fires:"))
                .and_then(|n| n.trim().parse().ok())
                .unwrap_or_else(|| panic!("{relative_path} has no `# fires: N` header"));
            let (diagnostics, text) = lint_file(&relative_path, &only(code));
            assert!(
                diagnostics.iter().all(|d| d.code == code),
                "{relative_path}: other findings:\n{text}"
            );
            assert_eq!(diagnostics.len(), expected, "{relative_path}:\n{text}");
            insta::assert_snapshot!(text);
        }
    );
}

#[test]
fn lint_exit_codes_follow_errors_and_deny_warnings() {
    let clean = bbfm(&["lint", "rules/bbfm.bbfm"]);
    assert_eq!(
        clean.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&clean.stderr)
    );
    let denied = bbfm(&["lint", "rules/bbfm.bbfm", "--deny", "warnings"]);
    assert_eq!(denied.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&denied.stderr).contains("error[L008]"));
    let allowed = bbfm(&[
        "lint",
        "rules/bbfm.bbfm",
        "--deny",
        "warnings",
        "--allow",
        "unused-term",
    ]);
    assert_eq!(
        allowed.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&allowed.stderr)
    );
    assert!(String::from_utf8_lossy(&allowed.stdout).contains("rules/bbfm.bbfm: no findings"));
    let printed = bbfm(&["lint", "rules/paper/table1-3-as-printed.bbfm"]);
    assert_eq!(printed.status.code(), Some(1));
    let unknown = bbfm(&["lint", "rules/bbfm.bbfm", "--allow", "L999"]);
    assert_eq!(unknown.status.code(), Some(2));
    let typo = bbfm(&["lint", "rules/bbfm.bbfm", "--warn", "coverage-gaps"]);
    assert_eq!(typo.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&typo.stderr).contains("did you mean `coverage-gap`?"));
    let missing = bbfm(&["lint", "no/such.bbfm"]);
    assert_eq!(missing.status.code(), Some(2));
}

#[test]
fn lint_json_gives_codes_names_and_positions() {
    let out = bbfm(&[
        "lint",
        "rules/paper/table1-3-as-printed.bbfm",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let value: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let diagnostics = value[0]["diagnostics"].as_array().expect("an array");
    let shadowed = diagnostics
        .iter()
        .find(|d| d["code"] == "L004")
        .expect("the shadowed rule");
    assert_eq!(shadowed["name"], "shadowed-rule");
    assert_eq!(shadowed["severity"], "warning");
    let line = shadowed["line"].as_u64().expect("a line");
    let text = source("rules/paper/table1-3-as-printed.bbfm").text;
    assert!(
        text.lines()
            .nth(line as usize - 1)
            .expect("the line")
            .trim()
            .starts_with("19: N N N LP")
    );
}

#[test]
fn explain_prints_the_documentation_of_every_lint() {
    for lint in LINTS {
        for key in [lint.code, lint.name] {
            let out = bbfm(&["explain", key]);
            assert_eq!(out.status.code(), Some(0));
            let text = String::from_utf8_lossy(&out.stdout);
            assert!(
                text.starts_with(&format!("{} {}", lint.code, lint.name))
                    && text.contains("Why is this bad?"),
                "{text}"
            );
        }
    }
    let out = bbfm(&["explain", "L999"]);
    assert_eq!(out.status.code(), Some(2));
    let listing = String::from_utf8_lossy(&out.stderr);
    assert!(listing.contains("L005 coverage-gap"), "{listing}");
    assert!(listing.contains("E0102 unknown-term"), "{listing}");
}

#[test]
fn explain_prints_the_documentation_of_every_error_code() {
    for code in bbfm::diagnostic::codes::all() {
        for key in [code.code, code.name] {
            let out = bbfm(&["explain", key]);
            assert_eq!(out.status.code(), Some(0), "{key}");
            let text = String::from_utf8_lossy(&out.stdout);
            assert!(
                text.starts_with(&format!("{} {}: {}", code.code, code.name, code.summary))
                    && text.contains(code.doc),
                "{text}"
            );
        }
    }
}

#[test]
fn allow_attributes_and_partial_silence_one_rule_or_behaviour() {
    let base = "input x in [0, 1] { A = triangle(0, 0, 0.5)  B = triangle(0.5, 1, 1) }
output u in [0, 1] step 0.1 { S = triangle(0, 0, 0.5)  L = triangle(0.5, 1, 1) }
behaviour b {
  table (x) => (u) {
    1: A => S
    ATTR2: A => L
  }
}
fusion lexicographic { priority b  tiebreak u largest }
";
    let run = |text: &str| {
        let file = bbfm::source::SourceFile::new("t", text);
        let analysis = bbfm::frontend::analyse(&file);
        assert!(
            analysis.diagnostics.is_empty(),
            "{:?}",
            analysis.diagnostics
        );
        let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
        bbfm::lint::lint(&analysis.controller, &tables, &only("L002")).len()
    };
    assert_eq!(run(&base.replace("ATTR", "")), 1);
    assert_eq!(
        run(&base.replace("ATTR", "@allow(conflicting-rules)\n    ")),
        0
    );
    assert_eq!(run(&base.replace("ATTR", "@allow(L002)\n    ")), 0);
    // An allow on the other rule of the pair counts too.
    assert_eq!(
        run(&base.replace("ATTR", "").replace(
            "    1: A => S",
            "    @allow(conflicting-rules)\n    1: A => S"
        )),
        0
    );
    assert_eq!(
        run(&base
            .replace("ATTR", "")
            .replace("behaviour b {", "behaviour b {\n  allow(conflicting-rules)")),
        0
    );
    // `partial` silences the coverage gap of B (no rule reads it) but not the conflict.
    let gap = base.replace("ATTR2: A => L", "2: A => S");
    let gaps = |text: &str| {
        let file = bbfm::source::SourceFile::new("t", text);
        let analysis = bbfm::frontend::analyse(&file);
        let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
        bbfm::lint::lint(&analysis.controller, &tables, &only("L005")).len()
    };
    assert_eq!(gaps(&gap), 1);
    assert_eq!(
        gaps(&gap.replace("behaviour b {", "behaviour b {\n  partial")),
        0
    );
}

#[test]
fn a_gap_between_two_narrow_terms_is_found() {
    let text =
        "input x in [0, 10] { A = gaussian(0, 0.1)  B = gaussian(1, 0.1)  C = sshape(1, 10) }
output u in [0, 1] step 0.1 { S = triangle(0, 0, 1) }
behaviour b { table (x) => (u) {
 A => S
 B => S
 C => S
 } }
fusion lexicographic { priority b  tiebreak u largest }
";
    let file = bbfm::source::SourceFile::new("g", text);
    let analysis = bbfm::frontend::analyse(&file);
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
    let found = bbfm::lint::lint(&analysis.controller, &tables, &only("L005"));
    assert_eq!(found.len(), 1, "{found:#?}");
    assert!(
        found[0].label.contains("x = 0.5")
            || found[0].label.contains("x = 0.4")
            || found[0].label.contains("x = 0.3")
            || found[0].label.contains("x = 0.6"),
        "{}",
        found[0].label
    );
}

/// Lints a generated file's text (which must be free of front-end errors).
fn lint_text(text: &str, options: &Options) -> Vec<Diagnostic> {
    let file = bbfm::source::SourceFile::new("generated.bbfm", text);
    let analysis = bbfm::frontend::analyse(&file);
    assert!(
        analysis.diagnostics.is_empty(),
        "{:?}",
        analysis.diagnostics
    );
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
    bbfm::lint::lint(&analysis.controller, &tables, options)
}

/// `n` identical triangles of one input, one rule using the first.
fn identical_terms(n: usize) -> String {
    let terms: String = (0..n)
        .map(|k| format!("  t{k} = triangle(0, 0.5, 1)\n"))
        .collect();
    format!(
        "input x in [0, 1] {{\n{terms}}}\noutput u in [0, 1] step 0.1 {{ L = triangle(0, 0, 1) }}\n\
         behaviour b {{\n  rule if x is t0 then u is L\n}}\n\
         fusion lexicographic {{\n  priority b\n  tiebreak u smallest\n}}\n"
    )
}

/// `n` table rows with the same condition, alternating between two conclusions
/// (or always the same one).
fn same_condition_rows(n: usize, alternate: bool) -> String {
    let rows: String = (0..n)
        .map(|k| {
            let to = if alternate && k % 2 == 0 { "H" } else { "L" };
            format!("    r{k}: A => {to}\n")
        })
        .collect();
    format!(
        "input x in [0, 1] {{ A = triangle(0, 0, 1)  B = triangle(0, 1, 1) }}\n\
         output u in [0, 1] step 0.1 {{ L = triangle(0, 0, 1)  H = triangle(0, 1, 1) }}\n\
         behaviour b {{\n  table (x) => (u) {{\n{rows}  }}\n}}\n\
         fusion lexicographic {{\n  priority b\n  tiebreak u smallest\n}}\n"
    )
}

/// The findings of one code, and the "and N more" note if there is one.
fn shown_and_note<'d>(diagnostics: &'d [Diagnostic], code: &str) -> (usize, Vec<&'d str>) {
    let of_code = || diagnostics.iter().filter(|d| d.code == code);
    let notes: Vec<&str> = of_code()
        .filter(|d| d.message.starts_with("and "))
        .map(|d| d.message.as_str())
        .collect();
    (of_code().count() - notes.len(), notes)
}

#[test]
fn a_thousand_identical_terms_give_capped_findings_and_the_count_of_the_rest() {
    let diagnostics = lint_text(&identical_terms(1000), &only("L012"));
    let (shown, notes) = shown_and_note(&diagnostics, "L012");
    assert_eq!(shown, bbfm::lint::MAX_FINDINGS);
    assert_eq!(bbfm::lint::MAX_FINDINGS, 100);
    // 1000 * 999 / 2 = 499,500 pairs.
    assert_eq!(notes, ["and 499,400 more L012 findings like these"]);
    // The note comes after the findings it follows (they are sorted by place).
    let last = diagnostics.last().expect("findings");
    assert_eq!(last.code, "L012");
    assert!(
        last.message.starts_with("and 499,400 more"),
        "{}",
        last.message
    );
    assert_eq!(last.severity, bbfm::diagnostic::Severity::Note);
    // The cap is an option; below it nothing is summarised.
    let options = Options {
        max_findings: Some(1_000_000),
        ..only("L012")
    };
    let all = lint_text(&identical_terms(60), &options);
    assert_eq!(shown_and_note(&all, "L012"), (60 * 59 / 2, vec![]));
    let options = Options {
        max_findings: Some(10),
        ..only("L012")
    };
    let few = lint_text(&identical_terms(60), &options);
    assert_eq!(
        shown_and_note(&few, "L012"),
        (10, vec!["and 1,760 more L012 findings like these"])
    );
}

#[test]
fn the_cap_of_the_pair_lints_counts_every_pair_and_is_the_same_each_run() {
    let text = same_condition_rows(1000, true);
    let mut options = only("L002");
    options.overrides.push(("L001", Level::Warn));
    let diagnostics = lint_text(&text, &options);
    // 500 rows say H and 500 say L: 500 * 500 conflicting pairs.
    assert_eq!(
        shown_and_note(&diagnostics, "L002"),
        (100, vec!["and 249,900 more L002 findings like these"])
    );
    // Each row after the first of its conclusion duplicates that first one: 998.
    assert_eq!(
        shown_and_note(&diagnostics, "L001"),
        (100, vec!["and 898 more L001 findings like these"])
    );
    // The first ones found are shown: rows 1 ... 14 against the rows before them.
    let first = diagnostics
        .iter()
        .find(|d| d.code == "L002")
        .expect("a conflict");
    assert!(
        first.message.starts_with("rule r1 of `b` and rule r0"),
        "{}",
        first.message
    );
    let again = lint_text(&text, &options);
    let messages = |d: &[Diagnostic]| d.iter().map(|d| d.message.clone()).collect::<Vec<_>>();
    assert_eq!(messages(&diagnostics), messages(&again));
}

#[test]
fn allowed_findings_are_neither_shown_nor_counted() {
    // Allowing the lint on a rule silences its pairs before the cap: the
    // 20 pairs of r0 go, and are not counted among the rest.
    let text = same_condition_rows(40, true).replace(
        "    r0: A => H",
        "    @allow(conflicting-rules)\n    r0: A => H",
    );
    let options = Options {
        max_findings: Some(50),
        ..only("L002")
    };
    let diagnostics = lint_text(&text, &options);
    // 20 H rows x 20 L rows = 400 pairs, 20 of them with r0.
    assert_eq!(
        shown_and_note(&diagnostics, "L002"),
        (50, vec!["and 330 more L002 findings like these"])
    );
}

#[test]
fn an_allowed_lint_does_not_run() {
    let mut options = Options::default();
    options.overrides.push(("L003", Level::Allow));
    let running: Vec<&str> = bbfm::lint::enabled(&options)
        .map(|(lint, _)| lint.code)
        .collect();
    assert!(!running.contains(&"L003"), "{running:?}");
    assert!(running.contains(&"L002"), "{running:?}");
    assert_eq!(running.len(), LINTS.len());
    assert_eq!(bbfm::lint::enabled(&only("L012")).count(), 1);
}

#[test]
fn identical_rows_are_indexed_once_not_paired() {
    // 4,000 identical rows: one class of identical cells, and one bit per
    // row and cell value; no pair of rows is built.
    let text = same_condition_rows(4000, false);
    let file = bbfm::source::SourceFile::new("generated.bbfm", text.as_str());
    let analysis = bbfm::frontend::analyse(&file);
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
    let context = bbfm::lint::Context::new(&analysis.controller, &tables, Default::default());
    let rows = context.rows(0);
    assert_eq!(rows.same_as(0).len(), 4000);
    assert_eq!(rows.same_as(3999).len(), 4000);
    assert_eq!(rows.words(), 4000usize.div_ceil(64));
    assert_eq!(rows.conjunctions().count(), 4000);
    // All 3,999 later rows duplicate row 0, counted exactly under the cap.
    let diagnostics = bbfm::lint::lint(&analysis.controller, &tables, &only("L001"));
    assert_eq!(
        shown_and_note(&diagnostics, "L001"),
        (100, vec!["and 3,899 more L001 findings like these"])
    );
}

#[test]
fn lint_caps_findings_in_text_and_json() {
    let dir = std::env::temp_dir().join(format!("bbfm-lint-cap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let path = dir.join("identical-terms.bbfm");
    std::fs::write(&path, identical_terms(1000)).expect("written");
    let path = path.to_str().expect("a UTF-8 path");
    let out = bbfm(&["lint", path, "--format", "json"]);
    let value: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let diagnostics = value[0]["diagnostics"].as_array().expect("an array");
    let l012: Vec<&serde_json::Value> =
        diagnostics.iter().filter(|d| d["code"] == "L012").collect();
    assert_eq!(l012.len(), 101);
    assert_eq!(l012[100]["severity"], "note");
    assert_eq!(
        l012[100]["message"],
        "and 499,400 more L012 findings like these"
    );
    let out = bbfm(&["lint", path, "--max-findings", "5"]);
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("and 499,495 more L012 findings like these"),
        "{text}"
    );
    assert_eq!(text.matches("warning[L012]").count(), 5, "{text}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn lint_on_a_file_with_errors_shows_them_first_and_counts_the_warnings_they_explain() {
    let out = bbfm(&["lint", "tests/data/lint/with-errors/errors-first.bbfm"]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8_lossy(&out.stderr).into_owned();
    let heads: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("error[") || l.starts_with("warning[") || l.starts_with("note["))
        .collect();
    assert!(heads[0].starts_with("error[E0102]"), "{text}");
    // What the dropped rule used is not reported as unused, only counted.
    assert!(
        heads.iter().all(|h| !h.starts_with("warning[L008]")),
        "{text}"
    );
    assert!(
        heads.iter().any(|h| h.starts_with("note[L008]: 3 L008")),
        "{text}"
    );
    // What no error explains is still reported.
    assert!(
        heads.iter().any(|h| h.starts_with("warning[L012]")),
        "{text}"
    );
    insta::assert_snapshot!(text);
}

#[test]
fn deleting_goal_reachings_row_m_ln_leaves_a_weakly_covered_cell() {
    let text = std::fs::read_to_string(super::common::root().join("rules/bbfm.bbfm"))
        .expect("rules/bbfm.bbfm");
    let weak = |text: &str| -> Vec<String> {
        lint_text(text, &only("L019"))
            .into_iter()
            .filter(|d| d.code == "L019")
            .map(|d| format!("{} / {}", d.message, d.label))
            .collect()
    };
    assert_eq!(weak(&text), Vec::<String>::new());
    let row = "     8: M LN => M LNo\n";
    assert!(text.contains(row));
    // Without it the strongest rule at rho = 1, alpha = -pi fires at about 0.01: covered in name only.
    let found = weak(&text.replacen(row, "", 1));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("`goal_reaching`") && found[0].contains("alpha is LN, rho is M"),
        "{found:?}"
    );
    assert!(found[0].contains("alpha = -3.1416"), "{found:?}");
}
