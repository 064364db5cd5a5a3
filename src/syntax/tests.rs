use super::ast::*;
use super::parse;

/// A number without parameters.
fn value(number: &Number) -> f64 {
    number.evaluate(|_| None).expect("a literal")
}

fn ok(text: &str) -> File {
    let (file, diagnostics) = parse(text);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    file
}

#[test]
fn parses_numbers_with_pi_degrees_and_signs() {
    let file = ok("input a in [-pi, 3*pi/4] { Z = gaussian(30deg, -1e-1) }");
    let Item::Variable(v) = &file.items[0] else {
        panic!("a variable")
    };
    assert_eq!(value(&v.min), -std::f64::consts::PI);
    assert!((value(&v.max) - 3.0 * std::f64::consts::PI / 4.0).abs() < 1e-15);
    let TermSource::Inline(terms) = &v.terms else {
        panic!("inline terms")
    };
    assert!((value(&terms[0].args[0]) - std::f64::consts::PI / 6.0).abs() < 1e-15);
    assert_eq!(value(&terms[0].args[1]), -0.1);
}

#[test]
fn parses_a_table_with_labels_and_dont_cares() {
    let file = ok(
        "behaviour b {\n  threshold 0.1\n  table (x, y) => (u) {\n    1: N - => S  # c\n    M F => L\n  }\n}\n",
    );
    let Item::Behaviour(b) = &file.items[0] else {
        panic!("a behaviour")
    };
    let BehaviourStatement::Table(t) = &b.statements[1] else {
        panic!("a table")
    };
    assert_eq!(t.rows.len(), 2);
    assert_eq!(t.rows[0].label.as_ref().map(|l| l.text.as_str()), Some("1"));
    assert!(matches!(t.rows[0].conditions[1], Cell::DontCare(_)));
    assert_eq!(t.rows[1].label, None);
}

#[test]
fn parses_rule_statements_with_precedence() {
    let file = ok(
        "behaviour b { rule r: if x is A or not y is B and (z is not C) then u is S, w is T with 0.5 }",
    );
    let Item::Behaviour(b) = &file.items[0] else {
        panic!("a behaviour")
    };
    let BehaviourStatement::Rule(r) = &b.statements[0] else {
        panic!("a rule")
    };
    let Expr::Or(parts) = &r.antecedent else {
        panic!("or at the top: {:?}", r.antecedent)
    };
    assert!(matches!(&parts[1], Expr::And(inner) if inner.len() == 2));
    assert_eq!(r.consequents.len(), 2);
    assert_eq!(r.weight.as_ref().map(value), Some(0.5));
}

#[test]
fn reports_every_broken_row_and_item() {
    let text = "behaviour b {\n  table (x) => (u) {\n    N => \n    M => S\n    N N = S\n  }\n}\ninput x in [0 1] uses d\noutput u in [0, 1] step 0.1 { S = gaussian(0, 1) }\n";
    let (file, diagnostics) = parse(text);
    assert_eq!(diagnostics.len(), 3, "{diagnostics:#?}");
    assert!(diagnostics.iter().all(|d| d.code == "E0001"));
    // The good parts are still there.
    assert_eq!(file.items.len(), 2);
}

#[test]
fn errors_name_tokens_not_rules() {
    let (_, diagnostics) = parse("input x in [0 1] uses d\n");
    assert_eq!(
        diagnostics[0].message, "expected `,`, found `1`",
        "{diagnostics:#?}"
    );
}

#[test]
fn deep_nesting_is_refused() {
    let text = format!(
        "behaviour b {{ rule r: if {}x is A{} then u is S }}",
        "(".repeat(10_000),
        ")".repeat(10_000)
    );
    let (_, diagnostics) = parse(&text);
    assert_eq!(diagnostics[0].code, "E0003");
}

#[test]
fn empty_and_comment_only_files_parse() {
    assert!(ok("").items.is_empty());
    assert!(ok("# nothing\n\n   # here\n").items.is_empty());
}

#[test]
fn long_not_chains_are_refused_but_ordinary_nots_are_not() {
    let chain = format!(
        "behaviour b {{ rule r: if {}x is A then u is S }}",
        "not (".repeat(100)
    );
    let (_, diagnostics) = parse(&chain);
    assert_eq!(diagnostics[0].code, "E0003");
    // Many `not`s separated by other words are no chain.
    let many = "behaviour b { rule r: if not x is A and not y is B then u is S }\n".repeat(200);
    let (_, diagnostics) = parse(&many);
    assert!(
        diagnostics.iter().all(|d| d.code != "E0003"),
        "{diagnostics:#?}"
    );
}

#[test]
fn parses_parameters_and_numbers_that_name_them() {
    let file = ok("param near_at = 35deg in [0.5, 0.9]\nkeep coverage 0.4\n\
                   input a in [0, 4] { N = sigmoid(-near_at, 2*near_at/pi) }");
    let Item::Parameter(p) = &file.items[0] else {
        panic!("{:?}", file.items[0])
    };
    assert_eq!(p.name.text, "near_at");
    assert!((value(&p.value) - 35f64.to_radians()).abs() < 1e-15);
    assert_eq!((value(&p.min), value(&p.max)), (0.5, 0.9));
    assert!(matches!(&file.items[1], Item::KeepCoverage(n) if value(n) == 0.4));
    let Item::Variable(v) = &file.items[2] else {
        panic!("{:?}", file.items[2])
    };
    let TermSource::Inline(terms) = &v.terms else {
        panic!("{:?}", v.terms)
    };
    let lookup = |n: &Name| (n.text == "near_at").then_some(0.5);
    assert_eq!(terms[0].args[0].evaluate(lookup), Some(-0.5));
    assert_eq!(
        terms[0].args[1].evaluate(lookup),
        Some(2.0 * 0.5 / std::f64::consts::PI)
    );
    let names: Vec<&str> = terms[0].args[1]
        .parameters()
        .map(|n| n.text.as_str())
        .collect();
    assert_eq!(names, ["near_at"]);
    assert_eq!(terms[0].args[0].evaluate(|_| None), None);
}

#[test]
fn a_keyword_is_never_read_as_a_parameter() {
    // `threshold` with its number left out: the next statement is not its value.
    let (_, diagnostics) = parse("behaviour b {\n  threshold\n  partial\n}");
    assert_eq!(diagnostics.len(), 1, "{diagnostics:#?}");
    assert!(
        diagnostics[0].message.contains("expected a number"),
        "{}",
        diagnostics[0].message
    );
}

#[test]
fn unclosed_braces_are_marked_and_recovery_stays_linear() {
    assert_eq!(super::mark_unclosed_braces("a { b } c"), None);
    assert_eq!(
        super::mark_unclosed_braces("{ { } {").as_deref(),
        Some("\u{1} { } \u{1}")
    );
    // Each `{` no `}` closes once made recovery scan the rest of the file:
    // 6,000 such lines took seconds (quadratic), now milliseconds.
    let text = format!("behaviour b {{\n{}", ") {\n".repeat(6_000));
    let start = std::time::Instant::now();
    let (_, diagnostics) = parse(&text);
    assert!(!diagnostics.is_empty());
    assert!(diagnostics.iter().all(|d| d.code == "E0001"));
    let elapsed = start.elapsed();
    assert!(elapsed < std::time::Duration::from_secs(3), "{elapsed:?}");
}

#[test]
fn formulas_parse_with_the_languages_precedence_and_deep_ones_are_refused() {
    let file = ok("input a in [0, 1] { t = function(-x ^ 2 + 3 * sin(x) - -1) }");
    let Item::Variable(input) = &file.items[0] else {
        panic!("an input");
    };
    let TermSource::Inline(terms) = &input.terms else {
        panic!("inline terms");
    };
    let formula = terms[0].formula.as_ref().expect("a formula");
    // ((-(x ^ 2)) + (3 * sin(x))) - -1: the negated literal is folded.
    let FormulaNode::Operator { op, args } = &formula.node else {
        panic!("an operator");
    };
    assert_eq!(op, "-");
    assert_eq!(args[1].node, FormulaNode::Number(-1.0));
    let FormulaNode::Operator { op, args } = &args[0].node else {
        panic!("a sum");
    };
    assert_eq!(op, "+");
    assert!(matches!(&args[0].node, FormulaNode::Operator { op, .. } if op == "-"));
    for deep in [
        vec!["x"; 300].join(" + "),
        format!("{}x", "- ".repeat(70)),
        vec!["x"; 70].join(" ^ "),
    ] {
        let text = format!("input a in [0, 1] {{ t = function({deep}) }}");
        let (_, diagnostics) = parse(&text);
        assert!(
            diagnostics.iter().any(|d| d.code == "E0003"),
            "{diagnostics:?}"
        );
    }
}
