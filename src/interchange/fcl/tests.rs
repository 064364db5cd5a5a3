use super::*;
use crate::ir::{Antecedent, Fusion};

/// fuzzylite's dialect, as its `FclExporter` writes an engine.
const DIMMER: &str = "//Code automatically generated with fuzzylite 6.0.

FUNCTION_BLOCK SimpleDimmer

VAR_INPUT
  Ambient: REAL;
END_VAR

VAR_OUTPUT
  Power: REAL;
END_VAR

FUZZIFY Ambient
  RANGE := (0.000 .. 1.000);
  TERM DARK := Triangle 0.000 0.250 0.500;
  TERM BRIGHT := Triangle 0.500 0.750 1.000;
END_FUZZIFY

DEFUZZIFY Power
  RANGE := (0.000 .. 1.000);
  TERM LOW := Triangle 0.000 0.250 0.500;
  TERM HIGH := Triangle 0.500 0.750 1.000;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY

RULEBLOCK 
  ACT : MIN;
  RULE 1 : if Ambient is very DARK then Power is HIGH with 0.5
  RULE 2 : if Ambient is not BRIGHT then Power is LOW
END_RULEBLOCK

END_FUNCTION_BLOCK
";

fn errors(text: &str) -> Vec<(&'static str, String)> {
    let (_, diagnostics) = import(text);
    diagnostics
        .iter()
        .map(|d| (d.code, d.message.clone()))
        .collect()
}

#[test]
fn fuzzylites_dialect_imports() {
    let (controller, diagnostics) = import(DIMMER);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    assert_eq!(controller.inputs[0].terms.len(), 2);
    assert_eq!(controller.outputs[0].grid_len(), DEFAULT_RESOLUTION);
    assert_eq!(controller.outputs[0].grid_point(0), 0.0005);
    let rules = &controller.behaviours[0].rules;
    assert_eq!(rules[0].label, "1");
    assert_eq!(rules[0].weight, 0.5);
    assert!(matches!(rules[0].antecedent, Antecedent::Hedged(..)));
    assert!(matches!(rules[1].antecedent, Antecedent::Not(..)));
    assert_eq!(controller.behaviours[0].name, "block1");
}

#[test]
fn jfuzzylogics_dialect_imports() {
    let text = "FUNCTION_BLOCK tipper
VAR_INPUT service : REAL; RANGE := (0 .. 10); food : REAL; END_VAR
VAR_OUTPUT tip : REAL; END_VAR
FUZZIFY service
  TERM poor := gauss 0 1.5 ;
  TERM good := gbell 2 4 5;
  TERM excellent := sigm 3 8;
END_FUZZIFY
fuzzify food term rancid := trian 0 1 3; TERM delicious := trape 6 8 9 10; end_fuzzify
DEFUZZIFY tip
  TERM cheap := gauss2 0 2 5 2;
  TERM generous := cosine 5 25;
  METHOD : RM; DEFAULT := 0 | NC; RANGE := (0 .. 30);
END_DEFUZZIFY
RULEBLOCK No1
  AND : PROD;
  ACCU : PROBOR;
  RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;
  RULE 2 : IF NOT (service IS good) AND (food IS NOT rancid OR service IS excellent)
           THEN tip IS generous WITH 0.7;
  RULE 3 : IF service IS excellent THEN (tip IS generous), tip IS cheap;
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let (controller, diagnostics) = import(text);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let operators = controller.behaviours[0].operators;
    assert_eq!(operators.conjunction, TNorm::AlgebraicProduct);
    // IEC's de Morgan pair of `AND : PROD`.
    assert_eq!(operators.disjunction, SNorm::AlgebraicSum);
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].aggregation, SNorm::AlgebraicSum);
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::LargestOfMaximum);
    assert_eq!(outputs[0].default, Some(0.0));
    assert!(outputs[0].lock_previous);
    assert_eq!(controller.inputs[0].max, 10.0);
    assert_eq!(controller.inputs[1].min, f64::NEG_INFINITY);
    let rules = &controller.behaviours[0].rules;
    assert_eq!(rules.len(), 3);
    assert!(matches!(&rules[1].antecedent, Antecedent::And(parts) if parts.len() == 2));
    assert_eq!(rules[2].consequents.len(), 2);
}

#[test]
fn every_unsupported_construct_is_named_at_its_place() {
    let text = DIMMER
        .replace("METHOD : COG;", "METHOD : COGF;")
        .replace(
            "TERM LOW := Triangle 0.000 0.250 0.500",
            "TERM LOW := FUNCTION 1 2",
        )
        .replace("ACT : MIN;", "ACT : MIN;\n  ENABLED : FALSE;");
    assert_eq!(
        errors(&text),
        vec![
            (
                "E0531",
                "bbfm cannot import the term form `FUNCTION` yet".into()
            ),
            (
                "E0531",
                "bbfm cannot import the defuzzifier `COGF` yet".into()
            ),
            (
                "E0531",
                "bbfm cannot import a disabled variable or rule block yet".into()
            ),
            // The rule naming `LOW` adds nothing: the term stands in.
        ]
    );
}

#[test]
fn cogs_reads_a_weighted_output_without_a_grid() {
    let text = DIMMER.replace("METHOD : COG;", "METHOD : COGS;").replace(
        "TERM LOW := Triangle 0.000 0.250 0.500",
        "TERM LOW := Linear 1 2",
    );
    let (controller, diagnostics) = import(&text);
    let refused: Vec<_> = diagnostics.iter().filter(|d| d.is_error()).collect();
    // Only the checks of the output's other terms may remain, no refusal.
    let power = &controller.outputs[0];
    assert_eq!((power.step, power.midpoints), (None, None));
    assert_eq!(
        power.terms[0].shape,
        crate::membership::Shape::Linear {
            coefficients: vec![1.0],
            constant: 2.0
        }
    );
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::WeightedAverage);
    assert!(refused.iter().all(|d| d.code != "E0531"), "{refused:?}");
    let wrong = text.replace("Linear 1 2", "Linear 1 2 3");
    let found = errors(&wrong);
    assert!(
        found
            .iter()
            .any(|(_, m)| m == "expected 2 parameters for `Linear`, found 3"),
        "{found:?}"
    );
}

#[test]
fn broken_structure_is_reported_and_reading_goes_on() {
    let text = "VAR_INPUT x : REAL;
FUZZIFY x
  TERM a := trian 0 1;
  TERM a := trian 0 1 2;
  TERM a := trian 0 1 2;
VAR_OUTPUT y : INT; END_VAR
DEFUZZIFY y RANGE := (0 .. ); TERM b := 1; END_DEFUZZIFY
RULEBLOCK r
  OR : ASUM;
  RULE 1 : IF x IS a OR x IS a AND x IS a THEN y IS b;
  RULE 2 : IF y IS b THEN y IS b;
  RULE 3 : IF x IS c THEN z IS b;
";
    let found = errors(text);
    let codes: Vec<&str> = found.iter().map(|f| f.0).collect();
    assert_eq!(
        codes,
        vec![
            "E0532", // FUZZIFY before END_VAR
            "E0532", // trian with two parameters
            // the second and third `a` are kept: a rule means the last
            "E0532", // VAR_OUTPUT before END_FUZZIFY
            "E0531", // INT
            "E0532", // range without max
            "E0532", // no END_RULEBLOCK
            // y has no range: its number term gives jFuzzyLogic's universe, [1, 1]
            "E0536", // mixed and/or (a warning)
            // rule 2 reads the output y's degree: chained rules, read
            "E0533", // x.c
        ],
        "{found:#?}"
    );
}

#[test]
fn accu_in_two_places_must_agree() {
    let text = DIMMER.replace("ACT : MIN;", "ACT : MIN;\n  ACCU : BSUM;");
    assert_eq!(
        errors(&text),
        vec![(
            "E0535",
            "`ACCU` of the output `Power` is set twice, differently".into()
        )]
    );
    let same = DIMMER.replace("ACT : MIN;", "ACT : MIN;\n  ACCU : MAX;");
    assert!(errors(&same).is_empty());
}

#[test]
fn garbage_never_panics() {
    for text in [
        "",
        ";",
        "(*",
        "END_VAR",
        "RULEBLOCK\nRULE",
        "RULEBLOCK\nRULE 1 :",
        "RULEBLOCK\nRULE 1 : IF (((",
        "VAR_INPUT x : REAL; END_VAR FUZZIFY x TERM",
        "DEFUZZIFY",
        "FUNCTION_BLOCK a END_FUNCTION_BLOCK FUNCTION_BLOCK b",
        "TERM a := (0, 1",
        "\u{1F600} := ..",
    ] {
        let _ = import(text);
    }
}

#[test]
fn a_non_finite_number_is_e0201_at_the_number() {
    let text = "FUNCTION_BLOCK f
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x
  RANGE := (nan .. 10);
  TERM a := (0, 0) (inf, 1);
  TERM b := Binary 0 inf;
  TERM e := Triangle 0 1 2;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 1);
  TERM c := Triangle 0 nan 1;
  TERM d := nan;
  TERM f := Triangle 0 1 2;
  METHOD : COG;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK r
  RULE 1 : IF x IS e THEN y IS f WITH nan;
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let (_, diagnostics) = import(text);
    let found: Vec<_> = diagnostics
        .iter()
        .map(|d| (d.code, &text[d.span.range()]))
        .collect();
    assert_eq!(
        found,
        [
            ("E0201", "nan"),
            ("E0201", "inf"),
            ("E0201", "nan"),
            ("E0201", "nan"),
            ("E0201", "nan")
        ]
    );
}

#[test]
fn a_long_hedge_chain_is_refused_at_its_first_extra_hedge() {
    let text = DIMMER.replacen(
        "is very DARK",
        &format!("is {}DARK", "very ".repeat(100_000)),
        1,
    );
    assert_ne!(text, DIMMER);
    let (_, diagnostics) = import(&text);
    let codes: Vec<_> = diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["E0004"]);
}

#[test]
fn a_repeated_rule_label_is_e0534_at_the_repeat() {
    let text = DIMMER.replace("RULE 2 :", "RULE 1 :");
    assert_ne!(text, DIMMER);
    let (_, diagnostics) = import(&text);
    let found: Vec<_> = diagnostics
        .iter()
        .map(|d| (d.code, &text[d.span.range()]))
        .collect();
    assert_eq!(found, [("E0534", "1")]);
    assert_eq!(diagnostics[0].span.start, text.rfind("RULE 1").unwrap() + 5);
}

/// jFuzzyLogic's universe of an output without `RANGE`: its terms' spans,
/// a number term counting as its point; a term that cannot be read adds one
/// error, not one per rule naming it.
#[test]
fn an_output_without_range_takes_its_universe_from_its_terms() {
    let valves = "VAR_INPUT t : REAL; END_VAR
VAR_OUTPUT v : REAL; w : REAL; END_VAR
FUZZIFY t RANGE := (0 .. 1); TERM cold := trian 0 0 1; END_FUZZIFY
DEFUZZIFY v TERM open := 100; TERM closed := 0; METHOD : COGS; END_DEFUZZIFY
DEFUZZIFY w TERM low := (1, 0) (2, 1) (3, 0); TERM high := gauss 6 0.5; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF t IS cold THEN v IS open, w IS high; END_RULEBLOCK
";
    let (controller, diagnostics) = import(valves);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let universes: Vec<(f64, f64)> = controller.outputs.iter().map(|o| (o.min, o.max)).collect();
    assert_eq!(universes, vec![(0.0, 100.0), (1.0, 8.0)]);
    let broken = valves.replace("TERM open := 100;", "TERM open := FUNCTION t * 2;");
    let codes: Vec<&str> = errors(&broken).iter().map(|e| e.0).collect();
    assert_eq!(codes, vec!["E0531"]);
}

/// Two function blocks in one file (one of jFuzzyLogic's own files has
/// them): unpicked, the first is read, and the error at the second lists
/// the blocks and says how to pick one.
#[test]
fn a_second_function_block_says_how_to_read_it() {
    let second = DIMMER.replace("FUNCTION_BLOCK SimpleDimmer", "FUNCTION_BLOCK Other");
    let (controller, diagnostics) = import(&format!("{DIMMER}\n{second}"));
    assert_eq!(controller.inputs.len(), 1);
    let messages: Vec<&str> = diagnostics.iter().map(|d| d.message.as_str()).collect();
    assert_eq!(
        messages,
        vec![
            "bbfm cannot import a second `FUNCTION_BLOCK` in one file (its blocks are `SimpleDimmer`, `Other`; bbfm reads one block as a controller: pick one by name with `--fusion NAME`, as a named fusion is picked, e.g. `bbfm eval FILE --fusion Other`) yet"
        ]
    );
}
