use super::format;

#[test]
fn blocks_are_indented_and_tables_aligned_with_comments_kept() {
    let text = "# head\n\nterms distance {\nN = sigmoid(-8, 0.6)   # near\nFAR=sigmoid( 8,1.4)\n}\nbehaviour b {\n    threshold 0.1\ntable (d_l, alpha) => (u, omega) {\n1: N Z => S Zo # one\n  # 2: F N => M No   dropped\n12: FAR LN => M No\n}\n}\n\n\n";
    let expected = "# head\n\nterms distance {\n  N   = sigmoid(-8, 0.6)  # near\n  FAR = sigmoid(8, 1.4)\n}\nbehaviour b {\n  threshold 0.1\n  table (d_l, alpha) => (u, omega) {\n     1: N   Z  => S Zo  # one\n    # 2: F N => M No   dropped\n    12: FAR LN => M No\n  }\n}\n";
    assert_eq!(format(text), expected);
    assert_eq!(format(expected), expected, "idempotent");
}

#[test]
fn trailing_comments_align_within_a_run_of_lines() {
    let text = "param a = 1 in [0, 2]  # one\nparam long_name = 0.5 in [0, 1] # two\n\nparam b = 2 in [0, 3] # three\n";
    assert_eq!(
        format(text),
        "param a = 1 in [0, 2]            # one\nparam long_name = 0.5 in [0, 1]  # two\n\nparam b = 2 in [0, 3]  # three\n"
    );
}

#[test]
fn continuation_lines_are_indented_under_their_statement() {
    let text = "behaviour b {\nrule 1: if a is N and\nb is F then u is S\nrule 2: if (a is N\nor b is F) then u is S\n}\n";
    assert_eq!(
        format(text),
        "behaviour b {\n  rule 1: if a is N and\n      b is F then u is S\n  rule 2: if (a is N\n      or b is F) then u is S\n}\n"
    );
}

#[test]
fn unlabelled_rows_line_up_with_labelled_ones_and_one_liners_stay() {
    let text = "behaviour b {\n  table (a) => (u) {\n    10: N => S\n    F => L\n  }\n}\nterms t { N = s(1, 2)  F = s(3, 4) }\n";
    assert_eq!(
        format(text),
        "behaviour b {\n  table (a) => (u) {\n    10: N => S\n        F => L\n  }\n}\nterms t { N = s(1, 2) F = s(3, 4) }\n"
    );
}

#[test]
fn odd_text_never_panics() {
    for text in [
        "",
        "\n\n",
        "}}}",
        "{ {",
        "é = ü(",
        "a # é\n  # ü",
        "!= ! !!",
        "=>=>",
        "table {\n:\n: =>\n",
    ] {
        let once = format(text);
        assert_eq!(format(&once), once, "{text:?}");
    }
}
