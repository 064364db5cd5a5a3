//! The IR as FCL, in the dialect fuzzylite's `FclImporter` reads (and bbfm's
//! `fcl::import`): shapes as fuzzylite class names with fuzzylite's
//! parameter orders (`Triangle 0 1 2`), `ACCU` in `DEFUZZIFY`, rules in
//! fuzzylite's rule syntax with every compound part bracketed, so that
//! fuzzylite's precedence and jFuzzyLogic's left-to-right reading agree.
//!
//! Only a plain fuzzylite engine (the aggregate fusion) has an FCL form.
//! Everything FCL cannot say is an error naming the construct and its place:
//! the lexicographic and blend fusions, named alternative fusions,
//! thresholds, hedges other than `not`, `not` of a compound condition,
//! bbfm's singleton shape, a sampled output not at 1000 midpoints (FCL has
//! no resolution; bbfm and pyfuzzylite read 1000), names FCL cannot write.

use super::DEFAULT_RESOLUTION;
use crate::fuzzy::{Hedge, Vocabulary, WeightedType};
use crate::interchange::fuzzylite_terms;
use crate::interchange::refusal::{About, Refusal};
use crate::ir::{Antecedent, Controller, Fusion, Term, Variable};
use crate::membership::Shape;
use std::fmt::Write;

/// The FCL text of `controller`, or one refusal per construct FCL cannot express.
pub fn write(controller: &Controller) -> Result<String, Vec<Refusal>> {
    let mut errors = Vec::new();
    let mut fcl = String::from("FUNCTION_BLOCK bbfm\n\n");
    let settings =
        match &controller.fusion {
            Fusion::Aggregate { outputs, .. } => Some(outputs),
            fusion => {
                errors.push(Refusal::new(
None,format!(
                "the fusion: the {} fusion has no FCL form (FCL aggregates every rule block)",
                fusion.strategy()
            )));
                None
            }
        };
    if !controller.alternatives.is_empty() {
        let names: Vec<String> = controller
            .alternatives
            .iter()
            .map(|a| format!("`{}`", a.name))
            .collect();
        errors.push(Refusal::new(
            None,
            format!("the named fusions {}: FCL has one fusion", names.join(", ")),
        ));
    }
    for (keyword, variables) in [
        ("VAR_INPUT", &controller.inputs),
        ("VAR_OUTPUT", &controller.outputs),
    ] {
        fcl.push_str(keyword);
        fcl.push('\n');
        for variable in variables {
            check_name(
                &variable.name,
                &format!("variable `{}`", variable.name),
                Some(About::variable(&variable.name)),
                &mut errors,
            );
            let _ = writeln!(fcl, "  {} : REAL;", variable.name);
        }
        fcl.push_str("END_VAR\n\n");
    }
    for input in &controller.inputs {
        fcl.push_str(&format!("FUZZIFY {}\n", input.name));
        // An unbounded input (fuzzylite's default) is written without a range.
        if input.min.is_finite() || input.max.is_finite() {
            fcl.push_str(&range(input));
        }
        terms(input, "input", &mut fcl, &mut errors);
        fcl.push_str("END_FUZZIFY\n\n");
    }
    for (index, output) in controller.outputs.iter().enumerate() {
        let place = format!("output `{}`", output.name);
        fcl.push_str(&format!("DEFUZZIFY {}\n", output.name));
        fcl.push_str(&range(output));
        terms(output, "output", &mut fcl, &mut errors);
        let setting = settings.and_then(|s| s.get(index));
        // A weighted output has no grid; `fcl::import` gives it none.
        let weighted = setting.is_some_and(|s| s.defuzzifier.is_weighted());
        if !weighted && output.midpoints != Some(DEFAULT_RESOLUTION) {
            errors.push(Refusal::new(
Some(About::variable(&output.name)),match output.midpoints {
                Some(cells) => format!(
                    "{place}: a resolution of {cells} (FCL has none; it is read as {DEFAULT_RESOLUTION})"
                ),
                None => format!("{place}: a grid of steps, not fuzzylite's midpoints"),
            }));
        }
        if let Some(setting) = setting {
            // FCL cannot name the weighted type: it is read back as inferred
            // from the terms, which must then give the same one.
            let inferred = WeightedType::infer(output.terms.iter().map(|t| &t.shape));
            if weighted && !setting.weighted.is_automatic() && inferred != Ok(setting.weighted) {
                errors.push(Refusal::new(
Some(About::variable(&output.name)),format!(
                    "{place}: the weighted type `{}` (FCL cannot name it, and the terms do not imply it)",
                    setting.weighted.fuzzylite_name()
                )));
            }
            if setting.activation_threshold.is_some() || setting.tolerance != 0.0 {
                errors.push(Refusal::new(
Some(About::variable(&output.name)),format!(
                    "{place}: fuzzylite C++'s conventions (FCL does not carry them: use `--profile fuzzylite`)"
                )));
            }
            let _ = writeln!(fcl, "  METHOD : {};", setting.defuzzifier.fcl_name());
            let _ = writeln!(fcl, "  ACCU : {};", setting.aggregation.fcl_name());
            if let Some(default) = setting.default {
                let _ = writeln!(fcl, "  DEFAULT := {};", number(default));
            }
            let lock = match (setting.lock_previous, setting.lock_range) {
                (true, true) => Some("PREVIOUS | RANGE"),
                (true, false) => Some("PREVIOUS"),
                (false, true) => Some("RANGE"),
                (false, false) => None,
            };
            if let Some(lock) = lock {
                let _ = writeln!(fcl, "  LOCK : {lock};");
            }
        }
        fcl.push_str("END_DEFUZZIFY\n\n");
    }
    for &index in controller.fusion.participants() {
        let Some(behaviour) = controller.behaviours.get(index) else {
            continue;
        };
        let place = format!("rule block `{}`", behaviour.name);
        check_name(
            &behaviour.name,
            &place,
            Some(About::behaviour(&behaviour.name)),
            &mut errors,
        );
        if behaviour.threshold != 0.0 {
            errors.push(Refusal::new(
                Some(About::behaviour(&behaviour.name)),
                format!(
                    "{place}: the threshold {} (FCL rule blocks have none)",
                    behaviour.threshold
                ),
            ));
        }
        let operators = behaviour.operators;
        let _ = writeln!(fcl, "RULEBLOCK {}", behaviour.name);
        let _ = writeln!(fcl, "  AND : {};", operators.conjunction.fcl_name());
        let _ = writeln!(fcl, "  OR : {};", operators.disjunction.fcl_name());
        let _ = writeln!(fcl, "  ACT : {};", operators.implication.fcl_name());
        for (number_in_block, rule) in behaviour.rules.iter().enumerate() {
            let rule_place = format!("{place}, rule {}", rule.label);
            let condition = condition(&rule.antecedent, controller, false)
                .map_err(|e| {
                    let about = About::rule(&behaviour.name, &rule.label);
                    errors.push(Refusal::new(Some(about), format!("{rule_place}: {e}")))
                })
                .unwrap_or_default();
            let conclusions: Vec<String> = rule
                .consequents
                .iter()
                .map(|c| {
                    let output = &controller.outputs[c.output];
                    format!("{} is {}", output.name, output.terms[c.term].name)
                })
                .collect();
            let _ = write!(
                fcl,
                "  RULE {} : if {condition} then {}",
                number_in_block + 1,
                conclusions.join(" and ")
            );
            if rule.weight != 1.0 {
                let _ = write!(fcl, " with {}", number(rule.weight));
            }
            fcl.push_str(";\n");
        }
        fcl.push_str("END_RULEBLOCK\n\n");
    }
    fcl.push_str("END_FUNCTION_BLOCK\n");
    if errors.is_empty() {
        Ok(fcl)
    } else {
        Err(errors)
    }
}

/// A number as FCL readers parse it back exactly (`nan`, `inf` as fuzzylite writes them).
fn number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        // Rust prints the shortest text that parses back to the same f64.
        format!("{x}")
    }
}

fn range(variable: &Variable) -> String {
    format!(
        "  RANGE := ({} .. {});\n",
        number(variable.min),
        number(variable.max)
    )
}

fn terms(variable: &Variable, role: &str, fcl: &mut String, errors: &mut Vec<Refusal>) {
    for (t, term) in variable.terms.iter().enumerate() {
        let place = format!("{role} `{}`, term `{}`", variable.name, term.name);
        let about = About::term(&variable.name, &term.name);
        check_name(&term.name, &place, Some(about.clone()), errors);
        // fuzzylite's FLL allows it; an FCL reader takes one term per name.
        if variable.terms[..t].iter().any(|u| u.name == term.name) {
            errors.push(Refusal::new(
                Some(About::term(&variable.name, &term.name)),
                format!("{place}: a second term of that name"),
            ));
        }
        match shape(term) {
            Ok(text) => {
                let _ = writeln!(fcl, "  TERM {} := {text};", term.name);
            }
            Err(e) => errors.push(Refusal::new(Some(about), format!("{place}: {e}"))),
        }
    }
}

/// fuzzylite's class name and parameters for the term's shape.
fn shape(term: &Term) -> Result<String, String> {
    // IEC's point list, which fuzzylite's exporter writes for its Discrete.
    if let Shape::Discrete { ref points } = term.shape {
        let points: Vec<String> = points
            .iter()
            .map(|&(x, y)| format!("({}, {})", number(x), number(y)))
            .collect();
        return Ok(points.join(" "));
    }
    if let Shape::Function { formula } = &term.shape {
        return Ok(format!("Function {}", fuzzylite_terms::formula(formula)?));
    }
    let Some((class, parameters)) = fuzzylite_terms::written(&term.shape) else {
        return Err("bbfm's singleton shape (fuzzylite has no singleton term)".into());
    };
    let parameters: Vec<String> = parameters.into_iter().map(number).collect();
    Ok(format!("{class} {}", parameters.join(" ")))
}

/// The condition in fuzzylite's rule syntax; `nested` brackets a compound.
fn condition(
    antecedent: &Antecedent,
    controller: &Controller,
    nested: bool,
) -> Result<String, String> {
    let is = |input: usize, term: usize, not: &str| {
        let variable = &controller.inputs[input];
        format!("{} is {not}{}", variable.name, variable.terms[term].name)
    };
    Ok(match antecedent {
        Antecedent::Is { input, term } => is(*input, *term, ""),
        Antecedent::Not(inner) => match **inner {
            Antecedent::Is { input, term } => is(input, term, "not "),
            Antecedent::Hedged(..) => return condition(inner, controller, nested),
            _ => return Err("`not` of a compound condition (fuzzylite negates terms only)".into()),
        },
        Antecedent::Hedged(hedge, _) => {
            return Err(format!("the hedge `{}` (FCL has no hedges)", hedge.name()));
        }
        Antecedent::OutputIs { .. } => {
            return Err("an output variable in a condition".into());
        }
        Antecedent::And(parts) | Antecedent::Or(parts) => {
            let word = if matches!(antecedent, Antecedent::And(_)) {
                " and "
            } else {
                " or "
            };
            match parts.as_slice() {
                [] => return Err("a condition of no parts (always true or false)".into()),
                [only] => return condition(only, controller, nested),
                _ => {}
            }
            let parts = parts
                .iter()
                .map(|p| condition(p, controller, true))
                .collect::<Result<Vec<_>, _>>()?;
            let joined = parts.join(word);
            if nested {
                format!("({joined})")
            } else {
                joined
            }
        }
    })
}

/// The words an FCL reader takes for keywords wherever a name stands (and
/// the hedges, from the vocabulary).
const RESERVED: &[&str] = &[
    "IF",
    "THEN",
    "IS",
    "AND",
    "OR",
    "NOT",
    "WITH",
    "RULE",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "LOCK",
    "ENABLED",
    "ACCU",
    "ACT",
    "REAL",
    "NC",
    "NAN",
    "INF",
    "ANY",
    "FUZZIFY",
    "DEFUZZIFY",
    "RULEBLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "END_VAR",
    "END_FUZZIFY",
    "END_DEFUZZIFY",
    "END_RULEBLOCK",
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
];

fn check_name(name: &str, place: &str, about: Option<About>, errors: &mut Vec<Refusal>) {
    let mut chars = name.chars();
    let identifier = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !identifier {
        errors.push(Refusal::new(
            about.clone(),
            format!("{place}: the name `{name}` is not an FCL identifier (letters, digits, `_`)"),
        ));
    } else if RESERVED.iter().any(|r| r.eq_ignore_ascii_case(name))
        || Hedge::from_name(&name.to_ascii_lowercase()).is_some()
    {
        errors.push(Refusal::new(
            about,
            format!("{place}: the name `{name}` is an FCL keyword"),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::super::import;
    use super::*;

    const ENGINE: &str = "VAR_INPUT a : REAL; RANGE := (0 .. 1); b : REAL; END_VAR
VAR_OUTPUT y : REAL; RANGE := (-1 .. 1); END_VAR
FUZZIFY a TERM t := (0, 0) (1, 1); TERM u := SIGM 4 0.5; END_FUZZIFY
FUZZIFY b TERM t := trian 0 0.5 1; END_FUZZIFY
DEFUZZIFY y TERM z := trian -1 0 1; TERM w := Constant 0.25; METHOD : MM; DEFAULT := 0.1; LOCK : RANGE; END_DEFUZZIFY
RULEBLOCK r
  AND : PROD;
  RULE 1 : IF a IS t OR (b IS NOT t AND a IS u) THEN y IS z WITH 0.5;
  RULE 2 : IF (a IS t OR b IS t) AND a IS u THEN y IS w, y IS z;
END_RULEBLOCK
";

    #[test]
    fn compound_parts_are_bracketed_and_settings_written() {
        let (controller, diagnostics) = import(ENGINE);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let fcl = write(&controller).expect("exportable");
        for line in [
            "  TERM t := (0, 0) (1, 1);",
            "  TERM u := Sigmoid 0.5 4;",
            "  TERM w := Constant 0.25;",
            "  METHOD : MM;",
            "  DEFAULT := 0.1;",
            "  LOCK : RANGE;",
            "  OR : ASUM;",
            "  RULE 1 : if a is t or (b is not t and a is u) then y is z with 0.5;",
            "  RULE 2 : if (a is t or b is t) and a is u then y is w and y is z;",
        ] {
            assert!(fcl.lines().any(|l| l == line), "no `{line}` in\n{fcl}");
        }
        // The unbounded input `b` has no range line.
        assert!(fcl.contains("FUZZIFY b\n  TERM"), "{fcl}");
        let (again, diagnostics) = import(&fcl);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let meaning = |c: &Controller| -> Vec<_> {
            c.behaviours[0]
                .rules
                .iter()
                .map(|r| (r.antecedent.clone(), r.consequents.clone(), r.weight))
                .collect()
        };
        assert_eq!(meaning(&again), meaning(&controller));
    }

    #[test]
    fn a_weighted_output_is_written_without_a_grid_and_its_type_only_when_implied() {
        let text = "VAR_INPUT a : REAL; RANGE := (0 .. 1); END_VAR
VAR_OUTPUT y : REAL; RANGE := (0 .. 2); END_VAR
FUZZIFY a TERM t := trian 0 0.5 1; END_FUZZIFY
DEFUZZIFY y TERM c := 0.5; TERM l := Linear 2 1; METHOD : COGSS; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF a IS t THEN y IS c; RULE 2 : IF a IS NOT t THEN y IS l; END_RULEBLOCK
";
        let (mut controller, diagnostics) = import(text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let fcl = write(&controller).expect("exportable");
        for line in [
            "  TERM c := Constant 0.5;",
            "  TERM l := Linear 2 1;",
            "  METHOD : COGSS;",
            "  ACCU : UnboundedSum;",
        ] {
            assert!(fcl.lines().any(|l| l == line), "no `{line}` in\n{fcl}");
        }
        let Fusion::Aggregate { outputs, .. } = &mut controller.fusion else {
            panic!("an aggregate fusion");
        };
        // Constant and Linear terms imply Takagi-Sugeno, never Tsukamoto.
        outputs[0].weighted = WeightedType::TakagiSugeno;
        assert!(write(&controller).is_ok());
        let Fusion::Aggregate { outputs, .. } = &mut controller.fusion else {
            panic!("an aggregate fusion");
        };
        outputs[0].weighted = WeightedType::Tsukamoto;
        let errors = write(&controller).expect_err("a type FCL cannot name");
        assert_eq!(errors[0].about, Some(About::variable("y")));
        assert_eq!(
            errors.iter().map(ToString::to_string).collect::<Vec<_>>(),
            vec![
                "output `y`: the weighted type `Tsukamoto` (FCL cannot name it, and the terms do not imply it)"
            ]
        );
    }

    #[test]
    fn what_fcl_cannot_say_is_refused_with_its_place() {
        let text = ENGINE
            .replace("IF a IS t OR", "IF NOT (a IS t OR b IS t) OR")
            .replace("AND a IS u THEN", "AND a IS very u THEN")
            .replace("TERM t := trian 0 0.5 1;", "TERM and := trian 0 0.5 1;")
            .replace("b IS NOT t", "b IS NOT and")
            .replace("b IS t", "b IS and");
        let (controller, diagnostics) = import(&text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let refusals = write(&controller).expect_err("not exportable");
        let about: Vec<Option<About>> = refusals.iter().map(|r| r.about.clone()).collect();
        assert_eq!(
            about,
            [
                Some(About::term("b", "and")),
                Some(About::rule("r", "1")),
                Some(About::rule("r", "2")),
            ]
        );
        assert_eq!(
            refusals.iter().map(ToString::to_string).collect::<Vec<_>>(),
            vec![
                "input `b`, term `and`: the name `and` is an FCL keyword",
                "rule block `r`, rule 1: `not` of a compound condition (fuzzylite negates terms only)",
                "rule block `r`, rule 2: the hedge `very` (FCL has no hedges)",
            ]
        );
    }
}
