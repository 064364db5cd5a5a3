use super::*;
use crate::syntax::parse;

fn lower_text(text: &str) -> (Controller, Vec<crate::diagnostic::Diagnostic>) {
    let (file, syntax) = parse(text);
    assert!(syntax.is_empty(), "{syntax:#?}");
    lower(&file)
}

const SMALL: &str = "
terms d { N = sigmoid(-8, 0.6)  F = sigmoid(8, 1.4) }
input x in [0, 4] uses d
input y in [0, 4] uses d
output u in [0, 1] step 0.1 { S = gaussian(0, 0.2)  L = gaussian(1, 0.2) }
behaviour b {
  threshold 0.2
  table (x, y) => (u) {
    1: N - => S
    F F => L
  }
  rule r: if x is not N or y is F then u is L with 0.5
}
fusion lexicographic { priority b  tolerance 0.01  tiebreak u largest }
";

#[test]
fn lowers_names_to_indices() {
    let (c, diagnostics) = lower_text(SMALL);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    assert_eq!(c.inputs.len(), 2);
    assert_eq!(c.inputs[1].term_set.as_deref(), Some("d"));
    let b = &c.behaviours[0];
    assert_eq!(b.threshold, 0.2);
    assert_eq!(b.rules.len(), 3);
    assert_eq!(b.rules[0].label, "1");
    assert_eq!(b.rules[1].label, "#2");
    assert_eq!(
        b.rules[0].antecedent,
        Antecedent::And(vec![Antecedent::Is { input: 0, term: 0 }])
    );
    assert_eq!(
        b.rules[1].consequents,
        vec![Consequent { output: 0, term: 1 }]
    );
    assert_eq!(b.rules[2].weight, 0.5);
    assert!(
        matches!(&b.rules[2].antecedent, Antecedent::Or(parts) if matches!(parts[0], Antecedent::Not(_)))
    );
    let Fusion::Lexicographic {
        priority,
        tolerance,
        tiebreaks,
        ..
    } = &c.fusion
    else {
        panic!("a lexicographic fusion: {:?}", c.fusion)
    };
    assert_eq!(
        (priority.as_slice(), *tolerance, tiebreaks.as_slice()),
        (&[0][..], 0.01, &[TieBreak::Largest][..])
    );
}

#[test]
fn grid_has_the_expected_points() {
    let (c, _) = lower_text(SMALL);
    assert_eq!(c.outputs[0].grid_len(), 11);
    assert!((c.outputs[0].grid_point(10) - 1.0).abs() < 1e-12);
    let u = Variable {
        step: Some(0.01),
        max: 1.3,
        ..c.outputs[0].clone()
    };
    assert_eq!(u.grid_len(), 131);
    let w = Variable {
        step: Some(0.01),
        min: -4.3,
        max: 4.3,
        ..c.outputs[0].clone()
    };
    assert_eq!(w.grid_len(), 861);
}

#[test]
fn ir_round_trips_through_json() {
    let (c, _) = lower_text(SMALL);
    let json = serde_json::to_string(&c).expect("serialises");
    let back: Controller = serde_json::from_str(&json).expect("deserialises");
    // Spans are not serialised; everything else must survive.
    assert_eq!(serde_json::to_string(&back).expect("serialises"), json);
    assert_eq!(
        back.behaviours[0].rules,
        c.behaviours[0]
            .rules
            .iter()
            .map(|r| Rule {
                span: Default::default(),
                weight_span: Default::default(),
                ..r.clone()
            })
            .collect::<Vec<_>>()
    );
}

#[test]
fn miscased_term_gets_did_you_mean() {
    let text = SMALL.replace("F F => L", "F F => l");
    let (_, diagnostics) = lower_text(&text);
    assert_eq!(diagnostics.len(), 1, "{diagnostics:#?}");
    assert_eq!(diagnostics[0].code, "E0102");
    assert_eq!(diagnostics[0].help.as_deref(), Some("did you mean `L`?"));
}

#[test]
fn poisoned_terms_do_not_cascade() {
    let text = SMALL.replace("N = sigmoid(-8, 0.6)", "N = sigmod(-8, 0.6)");
    let (_, diagnostics) = lower_text(&text);
    let codes: Vec<_> = diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, vec!["E0107"], "{diagnostics:#?}");
}

#[test]
fn tiebreak_names_come_from_the_vocabulary() {
    use crate::fuzzy::Vocabulary;
    let names: Vec<&str> = TieBreak::ALL.iter().map(|t| t.name()).collect();
    assert_eq!(names, TieBreak::bbfm_names().collect::<Vec<_>>());
    assert_eq!(
        TieBreak::from_name("smallest_magnitude"),
        Some(TieBreak::SmallestMagnitude)
    );
}

const WITH_ALTERNATIVES: &str = "
input x in [0, 4] { N = sigmoid(-8, 0.6)  F = sigmoid(8, 1.4) }
output u in [0, 1] step 0.1 { S = gaussian(0, 0.2)  L = gaussian(1, 0.2) }
output v in [0, 1] step 0.1 { S = gaussian(0, 0.2) }
behaviour a { rule 1: if x is N then u is S, v is S }
behaviour b { rule 1: if x is F then u is L }
fusion lexicographic { priority a > b  tiebreak u largest  tiebreak v largest }
fusion cdb: blend {
  context a if x is N
  combine values
  defuzzify v bisector
}
fusion plain: lexicographic { priority b > a  tiebreak u smallest  tiebreak v smallest }
";

#[test]
fn named_fusions_are_kept_beside_the_default_and_one_can_be_selected() {
    let (mut c, diagnostics) = lower_text(WITH_ALTERNATIVES);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    assert_eq!(c.fusion.strategy(), crate::fuzzy::Strategy::Lexicographic);
    let names: Vec<&str> = c.alternatives.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(names, ["cdb", "plain"]);
    c.select_fusion("cdb").expect("named");
    assert_eq!(c.selected.as_deref(), Some("cdb"));
    let Fusion::Blend {
        behaviours,
        contexts,
        combine,
        defuzzifiers,
    } = &c.fusion
    else {
        panic!("cdb is a blend: {:?}", c.fusion)
    };
    assert_eq!(behaviours, &[0, 1]);
    assert_eq!(contexts.len(), 1);
    assert_eq!(contexts[0].behaviour, 0);
    assert_eq!(*combine, Combine::Values);
    // `u` is not named: centroid by default.
    assert_eq!(
        defuzzifiers,
        &[Defuzzifier::Centroid, Defuzzifier::Bisector]
    );
    c.select_fusion("plain").expect("named");
    assert_eq!(c.fusion.participants(), &[1, 0]);
    let error = c.select_fusion("lexicographic").expect_err("not a name");
    assert_eq!(error.known, ["cdb", "plain"]);
    assert!(
        error
            .to_string()
            .contains("the named fusions are cdb, plain"),
        "{error}"
    );
}

#[test]
fn disabling_a_behaviour_removes_it_from_every_fusion() {
    let (mut c, _) = lower_text(WITH_ALTERNATIVES);
    c.disable_behaviour("a").expect("a behaviour");
    assert_eq!(c.fusion.participants(), &[1]);
    for alternative in &c.alternatives {
        assert_eq!(
            alternative.fusion.participants(),
            &[1],
            "{}",
            alternative.name
        );
    }
}

#[test]
fn parameters_resolve_to_their_values_everywhere_and_are_kept_with_their_uses() {
    let with_parameters = "
param at = 0.6 in [0.5, 0.9]
param width = 0.2 in [0.1, 0.3]
param strength = 0.2 in [0, 0.5]
keep coverage 0.4
terms d { N = sigmoid(-8, at)  F = sigmoid(8, 1.4) }
input x in [0, 4] uses d
input y in [0, 4] uses d
output u in [0, 1] step 0.1 { S = gaussian(0, width)  L = gaussian(1, width) }
behaviour b {
  threshold strength
  table (x, y) => (u) {
    1: N - => S
    F F => L
  }
  rule r: if x is not N or y is F then u is L with 0.5
}
fusion lexicographic { priority b  tolerance 0.01  tiebreak u largest }
";
    let (tuned, diagnostics) = lower_text(with_parameters);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let (plain, _) = lower_text(SMALL);
    // The values are the literals': everything but the tuning equals (spans aside).
    let mut without = tuned.clone();
    without.tuning = Tuning::default();
    let json = |c: &Controller| serde_json::to_value(c).expect("serialisable");
    assert_eq!(json(&without), json(&plain));
    let names: Vec<(&str, f64, usize)> = tuned
        .tuning
        .parameters
        .iter()
        .map(|p| (p.name.as_str(), p.value, p.uses.len()))
        .collect();
    assert_eq!(
        names,
        [("at", 0.6, 1), ("width", 0.2, 2), ("strength", 0.2, 1)]
    );
    assert_eq!(tuned.tuning.keep_coverage, Some(0.4));
    let at = &tuned.tuning.parameters[0];
    assert_eq!(
        &with_parameters[at.value_span.start..at.value_span.end],
        "0.6"
    );
    assert_eq!(&with_parameters[at.uses[0].start..at.uses[0].end], "at");
}

#[test]
fn a_negated_parameter_mirrors_its_term() {
    let (c, diagnostics) = lower_text(
        "param turn = 0.6 in [0.3, 0.9]
input a in [-pi, pi] { N = gaussian(-turn, 0.3)  P = gaussian(turn, 0.3)  W = gaussian(0, turn/2) }
output u in [0, 1] step 0.1 { S = gaussian(0, 0.2) }
behaviour b { table (a) => (u) { N => S } }
fusion lexicographic { priority b  tolerance 0  tiebreak u largest }",
    );
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let shapes: Vec<&Shape> = c.inputs[0].terms.iter().map(|t| &t.shape).collect();
    assert_eq!(
        shapes,
        [
            &Shape::Gaussian {
                center: -0.6,
                sigma: 0.3
            },
            &Shape::Gaussian {
                center: 0.6,
                sigma: 0.3
            },
            &Shape::Gaussian {
                center: 0.0,
                sigma: 0.3
            },
        ]
    );
}

#[test]
fn a_hedge_chain_longer_than_the_nesting_limit_is_e0004_at_the_first_extra_hedge() {
    let text = |n: usize| {
        format!(
            "input x in [0, 1] {{ A = triangle(0, 0.5, 1) }}
output u in [0, 1] step 0.1 {{ L = triangle(0, 0, 1) }}
behaviour b {{ rule if x is {}A then u is L }}
fusion lexicographic {{ priority b  tiebreak u smallest }}",
            "very ".repeat(n)
        )
    };
    let (_, diagnostics) = lower_text(&text(crate::syntax::MAX_NESTING));
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let long = text(200_000);
    let (_, diagnostics) = lower_text(&long);
    let codes: Vec<_> = diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["E0004"]);
    let at = long.find("very").unwrap() + 5 * crate::syntax::MAX_NESTING;
    assert_eq!(diagnostics[0].span.start, at);
}
