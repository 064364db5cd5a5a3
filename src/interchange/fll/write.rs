//! The IR as fuzzylite's FLL: the inverse of `interchange::fll`. A
//! controller under the aggregate fusion becomes one `Engine:` with its
//! variables and one `RuleBlock:` per behaviour, written so that fuzzylite
//! and `fll::import` read back the same controller: every number in Rust's
//! shortest round-tripping form (`{}`), each output's fuzzylite sampling as
//! its defuzzifier's resolution.
//!
//! Whatever FLL cannot say is listed by name and place instead: the
//! lexicographic and blend fusions, named alternatives, behaviour
//! thresholds, a grid other than fuzzylite's midpoints, shapes and
//! conditions FLL has no words for, names FLL cannot spell. Rule labels and
//! lint settings are not part of a fuzzylite engine and are not written.

use crate::fuzzy::{Hedge, SNorm, Vocabulary};
use crate::interchange::fuzzylite_terms;
use crate::interchange::refusal::{About, Refusal};
use crate::ir::{AggregateOutput, Antecedent, Behaviour, Controller, Fusion, Rule, Variable};
use std::fmt::Write;

/// Writes `controller` as an FLL engine, or lists every construct FLL cannot express.
pub fn write(controller: &Controller) -> Result<String, Vec<Refusal>> {
    let mut writer = Writer {
        out: String::new(),
        problems: Vec::new(),
    };
    let settings = writer.fusion(controller);
    for alternative in &controller.alternatives {
        writer.cannot(
            Some(About::Alternative(alternative.name.clone())),
            format!(
                "the named fusion `{}` (an FLL engine has one)",
                alternative.name
            ),
        );
    }
    writer.names(controller);
    writer.line("Engine: exported");
    for input in &controller.inputs {
        writer.input(input);
    }
    for (index, output) in controller.outputs.iter().enumerate() {
        match settings.and_then(|s| s.get(index)) {
            Some(setting) => writer.output(output, setting),
            None => writer.cannot(
                Some(About::variable(&output.name)),
                format!("output `{}` without aggregate settings", output.name),
            ),
        }
    }
    for (index, behaviour) in controller.behaviours.iter().enumerate() {
        writer.block(controller, index, behaviour);
    }
    if writer.problems.is_empty() {
        Ok(writer.out)
    } else {
        Err(writer.problems)
    }
}

struct Writer {
    out: String,
    problems: Vec<Refusal>,
}

impl Writer {
    fn line(&mut self, text: &str) {
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn cannot(&mut self, about: Option<About>, construct: String) {
        self.problems.push(Refusal::new(about, construct));
    }

    /// The aggregate fusion's settings; any other fusion is a problem.
    fn fusion<'c>(&mut self, controller: &'c Controller) -> Option<&'c [AggregateOutput]> {
        match &controller.fusion {
            Fusion::Aggregate {
                behaviours,
                outputs,
                ..
            } => {
                // fuzzylite aggregates every rule block, in file order.
                let all: Vec<usize> = (0..controller.behaviours.len()).collect();
                if *behaviours != all {
                    self.cannot(
None,
                        "an aggregate fusion of some behaviours or in another order (fuzzylite aggregates every rule block in order)"
                            .into(),
                    );
                }
                Some(outputs)
            }
            Fusion::Lexicographic { .. } => {
                self.cannot(
                    None,
                    "the lexicographic fusion (fuzzylite aggregates its rule blocks)".into(),
                );
                None
            }
            Fusion::Blend { .. } => {
                self.cannot(
                    None,
                    "the blend fusion (fuzzylite aggregates its rule blocks)".into(),
                );
                None
            }
        }
    }

    /// Names FLL can spell (fuzzylite's `Op.valid_name`), each once.
    fn names(&mut self, controller: &Controller) {
        let variables = controller.inputs.iter().chain(&controller.outputs);
        let mut seen: Vec<&str> = Vec::new();
        for variable in variables {
            if seen.contains(&variable.name.as_str()) {
                self.cannot(
                    Some(About::variable(&variable.name)),
                    format!("the repeated variable name `{}`", variable.name),
                );
            }
            seen.push(&variable.name);
            self.name(
                "variable",
                &variable.name,
                Some(About::variable(&variable.name)),
            );
            for (i, term) in variable.terms.iter().enumerate() {
                let place = format!("term of `{}`", variable.name);
                self.name(
                    &place,
                    &term.name,
                    Some(About::term(&variable.name, &term.name)),
                );
                if variable.terms[..i].iter().any(|t| t.name == term.name) {
                    self.cannot(
                        Some(About::term(&variable.name, &term.name)),
                        format!(
                            "the repeated term name `{}` of `{}`",
                            term.name, variable.name
                        ),
                    );
                }
            }
        }
        for behaviour in &controller.behaviours {
            self.name(
                "behaviour",
                &behaviour.name,
                Some(About::behaviour(&behaviour.name)),
            );
        }
    }

    fn name(&mut self, what: &str, name: &str, about: Option<About>) {
        let valid = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.');
        if !valid || is_keyword(name) {
            self.cannot(
about,format!(
                "the {what} name `{name}` (FLL names are letters, digits, `_` and `.`, and no rule keyword)"
            ));
        }
    }

    fn input(&mut self, input: &Variable) {
        self.line(&format!("InputVariable: {}", input.name));
        self.line("  enabled: true");
        self.line(&format!("  range: {} {}", input.min, input.max));
        self.line("  lock-range: false");
        self.terms(input);
    }

    fn output(&mut self, output: &Variable, setting: &AggregateOutput) {
        let weighted = setting.defuzzifier.is_weighted();
        let resolution = match output.midpoints {
            _ if weighted => 0,
            Some(cells) if output.step == Some((output.max - output.min) / cells as f64) => cells,
            Some(_) => {
                self.cannot(
                    Some(About::variable(&output.name)),
                    format!(
                        "the step of output `{}`, which is not its range over its resolution",
                        output.name
                    ),
                );
                1
            }
            None => {
                self.cannot(
Some(About::variable(&output.name)),format!(
                    "the grid of output `{}` (min, min + step, ... max: fuzzylite samples at midpoints)",
                    output.name
                ));
                1
            }
        };
        self.line(&format!("OutputVariable: {}", output.name));
        self.line("  enabled: true");
        self.line(&format!("  range: {} {}", output.min, output.max));
        self.line(&format!("  lock-range: {}", setting.lock_range));
        self.line(&format!(
            "  aggregation: {}",
            setting.aggregation.fuzzylite_name()
        ));
        if weighted {
            self.line(&format!(
                "  defuzzifier: {} {}",
                setting.defuzzifier.fuzzylite_name(),
                setting.weighted.fuzzylite_name()
            ));
        } else if setting.resolution.is_none() && resolution == crate::ir::DEFAULT_MIDPOINTS {
            // fuzzylite's default, as the file left it.
            self.line(&format!(
                "  defuzzifier: {}",
                setting.defuzzifier.fuzzylite_name()
            ));
        } else {
            self.line(&format!(
                "  defuzzifier: {} {resolution}",
                setting.defuzzifier.fuzzylite_name()
            ));
        }
        if setting.activation_threshold.is_some() || setting.tolerance != 0.0 {
            self.cannot(
Some(About::variable(&output.name)),format!(
                "the fuzzylite C++ conventions of output `{}` (FLL does not carry them: use `--profile fuzzylite`)",
                output.name
            ));
        }
        let default = setting.default.unwrap_or(f64::NAN);
        self.line(&format!("  default: {}", number(default)));
        self.line(&format!("  lock-previous: {}", setting.lock_previous));
        self.terms(output);
    }

    fn terms(&mut self, variable: &Variable) {
        for term in &variable.terms {
            if let crate::membership::Shape::Function { formula } = &term.shape {
                match fuzzylite_terms::formula(formula) {
                    Ok(text) => self.line(&format!("  term: {} Function {text}", term.name)),
                    Err(why) => self.cannot(
                        Some(About::term(&variable.name, &term.name)),
                        format!(
                            "the formula of term `{}.{}`: {why}",
                            variable.name, term.name
                        ),
                    ),
                }
                continue;
            }
            match fuzzylite_terms::written(&term.shape) {
                Some((kind, parameters)) => {
                    let mut line = format!("  term: {} {kind}", term.name);
                    for p in parameters {
                        let _ = write!(line, " {}", number(p));
                    }
                    self.line(&line);
                }
                None => self.cannot(
                    Some(About::term(&variable.name, &term.name)),
                    format!(
                        "the {} shape of term `{}.{}`",
                        term.shape.name(),
                        variable.name,
                        term.name
                    ),
                ),
            }
        }
    }

    fn block(&mut self, controller: &Controller, index: usize, behaviour: &Behaviour) {
        if behaviour.threshold != 0.0 {
            self.cannot(
                Some(About::behaviour(&behaviour.name)),
                format!(
                    "the threshold {} of behaviour `{}`",
                    behaviour.threshold, behaviour.name
                ),
            );
        }
        let operators = behaviour.operators;
        if operators.aggregation != SNorm::default() {
            self.cannot(
                Some(About::behaviour(&behaviour.name)),
                format!(
                    "the aggregation of behaviour `{}` (fuzzylite aggregates per output)",
                    behaviour.name
                ),
            );
        }
        self.line(&format!("RuleBlock: {}", behaviour.name));
        self.line("  enabled: true");
        self.line(&format!(
            "  conjunction: {}",
            operators.conjunction.fuzzylite_name()
        ));
        self.line(&format!(
            "  disjunction: {}",
            operators.disjunction.fuzzylite_name()
        ));
        self.line(&format!(
            "  implication: {}",
            operators.implication.fuzzylite_name()
        ));
        self.line("  activation: General");
        for (position, rule) in behaviour.rules.iter().enumerate() {
            match rule_text(controller, (index, position), rule) {
                Ok(text) => self.line(&format!("  rule: {text}")),
                Err(construct) => self.cannot(
                    Some(About::rule(&behaviour.name, &rule.label)),
                    format!(
                        "{construct} in rule {} of behaviour `{}`",
                        rule.label, behaviour.name
                    ),
                ),
            }
        }
    }
}

/// Words the FLL rule parser reads as keywords, so no name may be one (the
/// hedges come from the vocabulary).
const KEYWORDS: &[&str] = &["if", "then", "and", "or", "is", "with", "not", "any"];

fn is_keyword(name: &str) -> bool {
    KEYWORDS.contains(&name) || Hedge::from_name(name).is_some()
}

/// `{}` of an f64 reads back to the same bits (NaN as `nan`, fuzzylite's spelling).
fn number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else {
        format!("{x}")
    }
}

/// The hedges of conclusion `consequent` of rule `at` (behaviour, rule), as
/// written: left to right, the reverse of the order they apply in.
fn conclusion_hedges(controller: &Controller, at: (usize, usize), consequent: usize) -> String {
    let Fusion::Aggregate {
        hedged_conclusions, ..
    } = &controller.fusion
    else {
        return String::new();
    };
    hedged_conclusions
        .iter()
        .rev()
        .filter(|h| (h.behaviour, h.rule, h.consequent) == (at.0, at.1, consequent))
        .map(|h| format!("{} ", h.hedge.name()))
        .collect()
}

fn rule_text(controller: &Controller, at: (usize, usize), rule: &Rule) -> Result<String, String> {
    let mut text = format!(
        "if {} then ",
        condition(controller, &rule.antecedent, false)?
    );
    if rule.consequents.is_empty() {
        return Err("a rule without a conclusion".into());
    }
    let conclusions: Vec<String> = rule
        .consequents
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let output = &controller.outputs[c.output];
            let hedges = conclusion_hedges(controller, at, k);
            format!("{} is {hedges}{}", output.name, output.terms[c.term].name)
        })
        .collect();
    text.push_str(&conclusions.join(" and "));
    if rule.weight != 1.0 {
        let _ = write!(text, " with {}", number(rule.weight));
    }
    Ok(text)
}

/// The condition as FLL words; `nested` parenthesises a joined part, so
/// the reader rebuilds the same tree (`and` binds tighter than `or`).
fn condition(
    controller: &Controller,
    antecedent: &Antecedent,
    nested: bool,
) -> Result<String, String> {
    let joined = |parts: &[Antecedent], word: &str| -> Result<String, String> {
        let words: Result<Vec<String>, String> = parts
            .iter()
            .map(|p| condition(controller, p, true))
            .collect();
        let text = words?.join(&format!(" {word} "));
        Ok(if nested && parts.len() > 1 {
            format!("({text})")
        } else {
            text
        })
    };
    match antecedent {
        Antecedent::And(parts) if !parts.is_empty() => joined(parts, "and"),
        Antecedent::Or(parts) if !parts.is_empty() => joined(parts, "or"),
        Antecedent::Or(_) => Err("an empty disjunction (never true)".into()),
        _ => proposition(controller, antecedent, Vec::new()),
    }
}

/// `input is [hedges] term`: hedges and `not` over one term (or `any`, an
/// empty conjunction), outermost first.
fn proposition(
    controller: &Controller,
    antecedent: &Antecedent,
    mut hedges: Vec<&'static str>,
) -> Result<String, String> {
    match antecedent {
        Antecedent::Not(inner) => {
            hedges.push("not");
            proposition(controller, inner, hedges)
        }
        Antecedent::Hedged(hedge, inner) => {
            hedges.push(hedge.name());
            proposition(controller, inner, hedges)
        }
        Antecedent::Is { input, term } => {
            let variable = &controller.inputs[*input];
            let mut words = vec![variable.name.as_str(), "is"];
            words.extend(hedges);
            words.push(&variable.terms[*term].name);
            Ok(words.join(" "))
        }
        // fuzzylite reads an output's degree so far (a chained engine).
        Antecedent::OutputIs { output, term } => {
            let variable = &controller.outputs[*output];
            let mut words = vec![variable.name.as_str(), "is"];
            words.extend(hedges);
            words.push(&variable.terms[*term].name);
            Ok(words.join(" "))
        }
        Antecedent::And(parts) if parts.is_empty() => {
            // `any` needs a variable to stand on; which one does not matter.
            let Some(first) = controller.inputs.first() else {
                return Err("a condition that is always true, without an input".into());
            };
            let mut words = vec![first.name.as_str(), "is"];
            words.extend(hedges);
            words.push("any");
            Ok(words.join(" "))
        }
        _ => Err("`not` or a hedge over a joined condition".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interchange::fll;
    use crate::membership::Shape;

    const ENGINE: &str = "Engine: e
InputVariable: a
  range: -1 1
  term: low Triangle -1 -0.5 0.1
  term: high Sigmoid 0.3 12.5
InputVariable: b
  range: 0 2
  term: one Bell 1 0.5 2
OutputVariable: u
  range: 0 1
  aggregation: AlgebraicSum
  defuzzifier: MeanOfMaximum 333
  default: 0.25
  lock-previous: true
  term: s PiShape 0 0.1 0.2 0.3
  term: t Concave 0.7 0.9
RuleBlock: first
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: Minimum
  rule: if a is very low or a is high and b is not one then u is s with 0.125
  rule: if (a is low or a is high) and b is somewhat not one then u is t
RuleBlock: second
  rule: if a is any then u is s and u is t
";

    fn json(controller: &Controller) -> String {
        serde_json::to_string(controller).expect("serialisable")
    }

    #[test]
    fn an_imported_engine_reads_back_the_same() {
        let (controller, diagnostics) = fll::import(ENGINE);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        let text = write(&controller).expect("exportable");
        let (again, diagnostics) = fll::import(&text);
        assert!(diagnostics.is_empty(), "{text}\n{diagnostics:?}");
        assert_eq!(json(&again), json(&controller), "{text}");
        // Export is a fixed point from then on.
        assert_eq!(write(&again).expect("exportable"), text);
    }

    #[test]
    fn numbers_are_written_to_read_back_exactly() {
        for x in [
            0.1,
            1.0 / 3.0,
            -0.0,
            1e-300,
            123456789.12345679,
            5e-324,
            f64::MAX,
        ] {
            assert_eq!(number(x).parse::<f64>().map(f64::to_bits), Ok(x.to_bits()));
        }
        assert_eq!(number(f64::NAN), "nan");
    }

    #[test]
    fn what_fll_cannot_say_is_listed_by_name() {
        let (mut controller, _) = fll::import(ENGINE);
        controller.behaviours[0].threshold = 0.5;
        controller.outputs[0].midpoints = None;
        controller.inputs[0].terms[0].shape = Shape::Singleton { at: 0.0 };
        controller.inputs[1].name = "b c".into();
        controller.behaviours[1].rules[0].antecedent = Antecedent::Or(Vec::new());
        let problems = write(&controller).expect_err("not exportable");
        let about: Vec<Option<About>> = problems.iter().map(|p| p.about.clone()).collect();
        assert_eq!(
            about,
            [
                Some(About::variable("b c")),
                Some(About::term("a", "low")),
                Some(About::variable("u")),
                Some(About::behaviour("first")),
                Some(About::rule("second", "#1")),
            ]
        );
        assert_eq!(
            problems.iter().map(ToString::to_string).collect::<Vec<_>>(),
            vec![
                "the variable name `b c` (FLL names are letters, digits, `_` and `.`, and no rule keyword)",
                "the singleton shape of term `a.low`",
                "the grid of output `u` (min, min + step, ... max: fuzzylite samples at midpoints)",
                "the threshold 0.5 of behaviour `first`",
                "an empty disjunction (never true) in rule #1 of behaviour `second`",
            ]
        );
    }
}
