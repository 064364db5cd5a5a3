use super::*;

const DIMMER: &str = "Engine: SimpleDimmer
InputVariable: Ambient
  enabled: true
  range: 0.000 1.000
  term: DARK Triangle 0.000 0.250 0.500
  term: BRIGHT Triangle 0.500 0.750 1.000
OutputVariable: Power
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: LOW Triangle 0.000 0.250 0.500
  term: HIGH Triangle 0.500 0.750 1.000
RuleBlock:
  conjunction: none
  implication: Minimum
  activation: General
  rule: if Ambient is very DARK then Power is HIGH with 0.5
  rule: if Ambient is not BRIGHT then Power is LOW
";

#[test]
fn a_simple_engine_imports() {
    let (controller, diagnostics) = import(DIMMER);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    assert_eq!(controller.inputs[0].terms.len(), 2);
    assert_eq!(controller.outputs[0].grid_len(), 200);
    assert_eq!(controller.outputs[0].grid_point(0), 0.0025);
    let rules = &controller.behaviours[0].rules;
    assert_eq!(rules[0].weight, 0.5);
    assert!(matches!(
        rules[0].antecedent,
        crate::ir::Antecedent::Hedged(..)
    ));
    assert!(matches!(
        rules[1].antecedent,
        crate::ir::Antecedent::Not(..)
    ));
}

#[test]
fn every_unsupported_construct_is_named_at_its_place() {
    let text = DIMMER
        .replace("Centroid 200", "WeightedMedian")
        .replace(
            "term: LOW Triangle 0.000 0.250 0.500",
            "term: LOW Sinusoid 1 2",
        )
        .replace("activation: General", "activation: Threshold > 0.5");
    let (_, diagnostics) = import(&text);
    let codes: Vec<(&str, String)> = diagnostics
        .iter()
        .map(|d| (d.code, d.message.clone()))
        .collect();
    assert_eq!(
        codes,
        vec![
            (
                "E0501",
                "bbfm cannot import the defuzzifier `WeightedMedian` yet".into()
            ),
            (
                "E0501",
                "bbfm cannot import the term shape `Sinusoid` yet".into()
            ),
            (
                "E0501",
                "bbfm cannot import the activation `Threshold > 0.5` yet".into()
            ),
            ("E0503", "unknown term `Power.LOW`".into()),
        ]
    );
    let at = diagnostics[1].span.start;
    assert_eq!(&text[at..at + 8], "Sinusoid");
}

#[test]
fn garbage_never_panics() {
    for text in [
        "",
        ":",
        "rule: if",
        "InputVariable: x\nrange: a b\nterm: T",
        "RuleBlock:\nrule: if ( x is",
        "term: a b c",
    ] {
        let _ = import(text);
    }
}

#[test]
fn a_weighted_output_without_an_aggregation_line_sums_its_degrees() {
    // pyfuzzylite 8.0.6 gives 0.36153846153846153 at x = 0.3: term `a` has
    // degree 0.7 + 0.3 (UnboundedSum, its fallback for no aggregation).
    let text = "Engine: t
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedAverage TakagiSugeno
  term: a Constant 0.2
  term: b Constant 0.9
RuleBlock:
  implication: Minimum
  activation: General
  rule: if x is low then y is a
  rule: if x is high then y is a
  rule: if x is high then y is b
";
    let (controller, diagnostics) = import(text);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let mut engine = crate::engine::Engine::new(crate::compile::compile(&controller));
    let y = engine.decide(&[0.3]).expect("decides")[0];
    assert!((y - 0.36153846153846153).abs() < 1e-12, "{y}");
}

#[test]
fn a_non_finite_number_is_e0201_at_the_number() {
    let text = "InputVariable: x\n  range: nan 1\n  term: t Discrete nan 0 1 1\n  term: u Binary 0 inf\n\
OutputVariable: y\n  range: 0 inf\n  default: nan\n  term: b Triangle 0 0.5 1\n  term: c Triangle 0 0.5 -inf\n\
RuleBlock: r\n  rule: if x is u then y is b with nan\n";
    let (_, diagnostics) = import(text);
    let found: Vec<_> = diagnostics
        .iter()
        .map(|d| (d.code, &text[d.span.range()]))
        .collect();
    assert_eq!(
        found,
        [
            ("E0201", "nan"),
            ("E0201", "nan"),
            ("E0201", "inf"),
            ("E0201", "-inf"),
            ("E0201", "nan")
        ]
    );
    assert_eq!(diagnostics[0].span.start, text.find("nan").unwrap());
}

#[test]
fn deep_brackets_and_long_hedge_chains_are_refused_at_their_place() {
    let rule = |condition: String| DIMMER.replace("if Ambient is very DARK", &condition);
    let deep = rule(format!(
        "if {}Ambient is DARK{}",
        "(".repeat(10_000),
        ")".repeat(10_000)
    ));
    let (_, diagnostics) = import(&deep);
    assert_eq!(diagnostics.len(), 1, "{diagnostics:?}");
    assert_eq!(diagnostics[0].code, "E0003");
    let first = deep.find("((").unwrap();
    assert_eq!(
        diagnostics[0].span.start,
        first + crate::diagnostic::MAX_NESTING
    );
    let (_, diagnostics) = import(&rule(format!(
        "if {}Ambient is DARK{}",
        "(".repeat(64),
        ")".repeat(64)
    )));
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    for hedged in [
        rule(format!("if Ambient is {}DARK", "very ".repeat(100_000))),
        DIMMER.replace(
            "Power is HIGH",
            &format!("Power is {}HIGH", "very ".repeat(100_000)),
        ),
    ] {
        let (_, diagnostics) = import(&hedged);
        let codes: Vec<_> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["E0004"]);
    }
}

#[test]
fn a_repeated_variable_or_rule_block_is_e0504_at_the_repeat() {
    let text = "InputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n\
InputVariable: x\n  range: 0 2\n  term: b Triangle 0 0.5 1\n\
OutputVariable: x\n  range: 0 1\n  term: c Triangle 0 0.5 1\n\
OutputVariable: y\n  range: 0 1\n  term: c Triangle 0 0.5 1\n\
RuleBlock: r\n  rule: if x is a then y is c\nRuleBlock: r\n  rule: if x is a then y is c\n";
    let (controller, diagnostics) = import(text);
    let found: Vec<_> = diagnostics
        .iter()
        .map(|d| (d.code, &text[d.span.range()], d.notes.len()))
        .collect();
    assert_eq!(
        found,
        [("E0504", "x", 1), ("E0504", "x", 1), ("E0504", "r", 1)]
    );
    assert_eq!(
        diagnostics[0].span.start,
        text.find("x\n  range: 0 2").unwrap()
    );
    assert_eq!((controller.inputs.len(), controller.outputs.len()), (1, 1));
    assert_eq!(controller.inputs[0].max, 1.0);
}

#[test]
fn an_unnamed_rule_block_takes_a_name_no_other_block_has() {
    let text =
        "InputVariable: x\n  range: 0 1\nRuleBlock: block2\nRuleBlock:\nRuleBlock: block2_\n";
    let (controller, diagnostics) = import(text);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let names: Vec<_> = controller
        .behaviours
        .iter()
        .map(|b| b.name.as_str())
        .collect();
    assert_eq!(names, ["block2", "block2__", "block2_"]);
}

#[test]
fn a_misspelt_term_class_gets_a_did_you_mean() {
    let text = DIMMER.replace(
        "term: LOW Triangle 0.000 0.250 0.500",
        "term: LOW Trianlge 0.000 0.250 0.500",
    );
    let (_, diagnostics) = import(&text);
    let typo = diagnostics
        .iter()
        .find(|d| d.message.contains("Trianlge"))
        .expect("the misspelt class");
    assert_eq!(typo.code, "E0501");
    assert_eq!(typo.help.as_deref(), Some("did you mean `Triangle`?"));
}
