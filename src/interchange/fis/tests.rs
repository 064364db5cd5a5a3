use super::*;
use crate::diagnostic::Severity;
use crate::fuzzy::{Defuzzifier, SNorm, TNorm};
use crate::ir::{Antecedent, Fusion};
use crate::membership::Shape;

const DIMMER: &str = "[System]
Name='dimmer'
Type='mamdani'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='mom'

[Input1]
Name='ambient'
Range=[0 1]
NumMFs=2
MF1='dark':'trimf',[0 0.25 0.5]
MF2='bright':'trimf',[0.5 0.75 1]

[Output1]
Name='power'
Range=[0 2]
NumMFs=2
MF1='low':'gaussmf',[0.2 0.5]
MF2='high':'gaussmf',[0.2 1.5]

[Rules]
1, 2 (1) : 1
-2, 1 (0.5) : 1
";

fn messages(text: &str) -> Vec<(&'static str, String)> {
    let (_, diagnostics) = import(text);
    diagnostics
        .into_iter()
        .map(|d| (d.code, d.message))
        .collect()
}

#[test]
fn a_mamdani_system_imports_with_its_methods() {
    let (controller, diagnostics) = import(DIMMER);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let behaviour = &controller.behaviours[0];
    assert_eq!(behaviour.operators.conjunction, TNorm::AlgebraicProduct);
    assert_eq!(behaviour.operators.disjunction, SNorm::AlgebraicSum);
    assert_eq!(behaviour.operators.implication, TNorm::AlgebraicProduct);
    assert_eq!(behaviour.rules[1].weight, 0.5);
    assert!(matches!(behaviour.rules[1].antecedent, Antecedent::Not(_)));
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].aggregation, SNorm::UnboundedSum);
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::MeanOfMaximum);
    assert_eq!(outputs[0].default, Some(1.0));
    // gaussmf is [sigma c]: the centre is the second number.
    assert_eq!(
        controller.outputs[0].terms[1].shape,
        Shape::Gaussian {
            center: 1.5,
            sigma: 0.2
        }
    );
}

#[test]
fn outputs_are_sampled_at_101_points_including_both_ends() {
    for (min, max) in [
        (0.0, 30.0),
        (0.0, 1.0),
        (-5.0, 5.0),
        (-1.3, 0.7),
        (1000.0, 1000.001),
        (0.1, 0.3),
        (-1e6, 1e-3),
    ] {
        let text = DIMMER.replace("Range=[0 2]", &format!("Range=[{min} {max}]"));
        let (controller, diagnostics) = import(&text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        // The points `compile` samples the output at.
        let output = &controller.outputs[0];
        let grid: Vec<f64> = (0..output.grid_len())
            .map(|i| output.grid_point(i))
            .collect();
        assert_eq!(grid.len(), SAMPLE_POINTS, "[{min}, {max}]");
        assert_eq!(grid[0], min);
        let last = grid[SAMPLE_POINTS - 1];
        assert!(
            (last - max).abs() <= 4.0 * f64::EPSILON * max.abs().max(min.abs()),
            "[{min}, {max}]: last sample {last}"
        );
    }
}

/// DIMMER as a Takagi-Sugeno system: a `linear` and a `constant` output.
fn sugeno_dimmer() -> String {
    DIMMER
        .replace("Type='mamdani'", "Type='sugeno'")
        .replace("DefuzzMethod='mom'", "DefuzzMethod='wtsum'")
        .replace("'gaussmf',[0.2 0.5]", "'linear',[0.2 0.5]")
        .replace("'gaussmf',[0.2 1.5]", "'constant',[1.5]")
}

#[test]
fn a_sugeno_system_imports_with_weighted_outputs_and_no_grid() {
    let (controller, diagnostics) = import(&sugeno_dimmer());
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let power = &controller.outputs[0];
    assert_eq!((power.step, power.midpoints), (None, None));
    assert_eq!(
        power.terms[0].shape,
        Shape::Linear {
            coefficients: vec![0.2],
            constant: 0.5
        }
    );
    assert_eq!(power.terms[1].shape, Shape::Constant { value: 1.5 });
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    // AggMethod='sum' is ignored as in MATLAB; the sum is what makes the
    // term-grouped weighted sum MATLAB's per-rule one (see the module notes).
    assert_eq!(outputs[0].aggregation, SNorm::UnboundedSum);
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::WeightedSum);
    assert_eq!(
        outputs[0].weighted,
        crate::fuzzy::WeightedType::TakagiSugeno
    );
    assert_eq!(outputs[0].default, Some(1.0));
    let without = sugeno_dimmer().replace("DefuzzMethod='wtsum'\n", "");
    let (controller, diagnostics) = import(&without);
    assert!(diagnostics.is_empty(), "{diagnostics:?}");
    let Fusion::Aggregate { outputs, .. } = &controller.fusion else {
        panic!("an aggregate fusion");
    };
    assert_eq!(outputs[0].defuzzifier, Defuzzifier::WeightedAverage);
}

#[test]
fn sugeno_misfits_and_other_unsupported_constructs_are_named_at_their_place() {
    let text = sugeno_dimmer()
        .replace("DefuzzMethod='wtsum'", "DefuzzMethod='mom'")
        .replace("'constant',[1.5]", "'gaussmf',[0.2 1.5]")
        .replace("AndMethod='prod'", "AndMethod='mytnorm'");
    let found = messages(&text);
    assert_eq!(
        found,
        vec![
            (
                "E0511",
                "bbfm cannot import the AndMethod `mytnorm` (neither one of MATLAB's built-in methods nor one of fuzzylite's) yet"
                    .into()
            ),
            (
                "E0511",
                "bbfm cannot import the `gaussmf` membership function `high` on a Takagi-Sugeno output (MATLAB's are `constant` or `linear`) yet"
                    .into()
            ),
            (
                "E0511",
                "bbfm cannot import the Mamdani `DefuzzMethod='mom'` in a Takagi-Sugeno FIS yet"
                    .into()
            ),
        ]
    );
    let (_, diagnostics) = import(&text);
    let at = diagnostics[1].span.start;
    assert_eq!(&text[at..at + 7], "gaussmf");
}

#[test]
fn counts_and_indices_are_checked() {
    let text = DIMMER
        .replace("NumRules=2", "NumRules=3")
        .replace("NumMFs=2\nMF1='dark'", "NumMFs=3\nMF1='dark'")
        .replace("1, 2 (1) : 1", "3, 2 (1) : 1");
    assert_eq!(
        messages(&text),
        vec![
            (
                "E0518",
                "`NumRules=3`, but `[Rules]` lists 2 rules: bbfm reads it as MATLAB's readfis does"
                    .into()
            ),
            ("E0513", "expected 3 membership functions, found 2".into()),
            (
                "E0514",
                "membership function 3 of `ambient` does not exist: it has 2".into()
            ),
        ]
    );
}

#[test]
fn missing_and_repeated_pieces_are_errors() {
    let text = DIMMER
        .replace("Name='ambient'\n", "")
        .replace("Type='mamdani'\n", "")
        .replace("Range=[0 2]", "Range=[0 2]\nRange=[0 3]")
        .replace("MF2='high'", "MF2='low'");
    assert_eq!(
        messages(&text),
        vec![
            ("E0516", "the key `Range` is given twice".into()),
            (
                "E0518",
                "the membership function name `low` of `power` is given twice: bbfm reads it as MATLAB and fuzzylite do"
                    .into()
            ),
            ("E0515", "`[System]` has no `Type`".into()),
            ("E0515", "`[Input1]` has no `Name`".into()),
        ]
    );
    assert_eq!(
        messages(""),
        vec![("E0515", "the file has no `[System]` section".into())]
    );
}

#[test]
fn som_and_lom_need_a_range_on_one_side_of_zero() {
    let text = DIMMER
        .replace("DefuzzMethod='mom'", "DefuzzMethod='som'")
        .replace("Range=[0 2]", "Range=[-1 1]");
    assert_eq!(
        messages(&text),
        vec![(
            "E0511",
            "bbfm cannot import `DefuzzMethod='som'` on output `power`, an output range with negative and positive values yet".into()
        )]
    );
    let bisector = DIMMER.replace("DefuzzMethod='mom'", "DefuzzMethod='bisector'");
    let (_, diagnostics) = import(&bisector);
    assert_eq!(diagnostics.len(), 1);
    assert_eq!(diagnostics[0].severity, Severity::Warning);
    assert_eq!(diagnostics[0].code, "E0517");
}

#[test]
fn garbage_never_panics() {
    for text in [
        "",
        "[",
        "[System]\n=",
        "[Input1]\nMF1=",
        "[Input1]\nMF1=''",
        "[Input1]\nMF1=':'",
        "[Input1]\nMF1='a':'trimf',",
        "[Input1]\nRange=[",
        "[Rules]\n,",
        "[Rules]\n, (:",
        "[Rules]\n1, 1 () : 1",
        "[System]\nNumInputs=-1\nNumRules=1e300",
        "[Output1]\nRange=[1 1]\n[Output1]\nRange=[2 -2]",
    ] {
        let _ = import(text);
    }
}

/// An older MATLAB's padded vectors read to the same terms as the unpadded
/// ones, without a word where the padding is zeros.
#[test]
fn zero_padded_vectors_read_as_the_unpadded_ones() {
    let padded = DIMMER
        .replace("[0 0.25 0.5]", "[0 0.25 0.5 0]")
        .replace("[0.2 0.5]", "[0.2 0.5 0 0]");
    let (plain, plain_diagnostics) = import(DIMMER);
    let (read, diagnostics) = import(&padded);
    assert!(
        plain_diagnostics.is_empty() && diagnostics.is_empty(),
        "{diagnostics:?}"
    );
    let shapes = |c: &Controller| -> Vec<Shape> {
        c.inputs
            .iter()
            .chain(&c.outputs)
            .flat_map(|v| v.terms.iter().map(|t| t.shape.clone()))
            .collect()
    };
    assert_eq!(shapes(&read), shapes(&plain));
    // A non-zero padded value is dropped too, with a warning at it.
    let (read, diagnostics) = import(&DIMMER.replace("[0.2 1.5]", "[0.2 1.5 9]"));
    assert_eq!(shapes(&read), shapes(&plain));
    assert_eq!(diagnostics.len(), 1, "{diagnostics:?}");
    assert_eq!(diagnostics[0].code, "E0518");
    assert_eq!(diagnostics[0].severity, Severity::Warning);
}

/// MATLAB reads every rule line whatever `NumRules` says; bbfm too, and warns.
#[test]
fn num_rules_that_disagrees_is_a_warning_and_every_rule_is_read() {
    for declared in ["NumRules=1", "NumRules=5"] {
        let (read, diagnostics) = import(&DIMMER.replace("NumRules=2", declared));
        assert_eq!(read.behaviours[0].rules.len(), 2);
        let codes: Vec<(&str, Severity)> =
            diagnostics.iter().map(|d| (d.code, d.severity)).collect();
        assert_eq!(codes, vec![("E0518", Severity::Warning)], "{declared}");
    }
}

/// A rule of don't cares: MATLAB's AND counts each as 1 (always fires), its
/// OR as 0 (never fires); both read back from a rule file.
#[test]
fn a_rule_without_conditions_fires_as_matlab_says_and_reads_back() {
    for (connection, fires) in [("1", true), ("2", false)] {
        let text = DIMMER.replace("-2, 1 (0.5) : 1", &format!("0, 1 (1) : {connection}"));
        let (read, diagnostics) = import(&text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let written = crate::interchange::bbfm_text::write(&read, "").expect("a rule file");
        let (file, syntax) = crate::syntax::parse(&written);
        let (again, names) = crate::ir::lower(&file);
        assert!(syntax.is_empty() && names.is_empty(), "{written}");
        let rule = |c: &Controller| c.behaviours[0].rules[1].antecedent.clone();
        assert_eq!(rule(&again), rule(&read), "{written}");
        // At ambient 0.9 only this rule can fire: on `low` (0.5) when it
        // always fires, else nothing and MATLAB's middle of the range, 1.
        let reference = crate::reference::decide(&read, &[0.9]).expect("a decision");
        assert_eq!(reference[0] < 1.0, fires, "{connection}: {reference:?}");
    }
}
