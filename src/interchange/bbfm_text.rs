//! The IR as bbfm rule-language text: what `bbfm import` writes, so an
//! engine from another tool becomes a rule file that reads back to the same
//! IR (spans aside). Numbers are written in Rust's shortest round-trip form,
//! so every parameter reads back bit for bit.
//!
//! What the language cannot say is refused by name: names that are not
//! identifiers, non-finite numbers, a hedge over more than one test.

use crate::fuzzy::{Hedge, Vocabulary};
use crate::ir::{
    AggregateOutput, Antecedent, Behaviour, Controller, DEFAULT_MIDPOINTS, Fusion, LintName,
    Operators, Rule, Term, Variable,
};
use std::fmt::Write;

/// The controller as rule-file text, or every construct the language cannot express.
pub fn write(controller: &Controller, header: &str) -> Result<String, Vec<String>> {
    let mut writer = Writer {
        controller,
        out: String::new(),
        problems: Vec::new(),
    };
    writer.file(header);
    if writer.problems.is_empty() {
        Ok(writer.out)
    } else {
        Err(writer.problems)
    }
}

struct Writer<'a> {
    controller: &'a Controller,
    out: String,
    problems: Vec<String>,
}

/// Whether the language reads `name` as one name.
fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A rule label the language reads back: digits, or a name.
fn is_label(label: &str) -> bool {
    is_identifier(label) || (!label.is_empty() && label.chars().all(|c| c.is_ascii_digit()))
}

impl Writer<'_> {
    fn name<'n>(&mut self, what: &str, name: &'n str) -> &'n str {
        if !is_identifier(name) {
            self.problems.push(format!(
                "the {what} name `{name}` is not a bbfm name (letters, digits and `_`, not starting with a digit)"
            ));
        }
        name
    }

    fn number(&mut self, what: &str, x: f64) -> String {
        if !x.is_finite() {
            self.problems
                .push(format!("{what} is {x}, which a rule file cannot write"));
        }
        format!("{x:?}")
    }

    fn file(&mut self, header: &str) {
        for line in header.lines() {
            let _ = writeln!(self.out, "# {line}");
        }
        if self.controller.selected.is_some() {
            self.problems.push(
                "a controller whose fusion was selected by name (write it before selecting)".into(),
            );
        }
        let mut sets_written: Vec<&str> = Vec::new();
        for variable in &self.controller.inputs {
            self.variable("input", variable, None, &mut sets_written);
        }
        let settings = match &self.controller.fusion {
            Fusion::Aggregate { outputs, .. } => Some(outputs),
            _ => None,
        };
        for (index, variable) in self.controller.outputs.iter().enumerate() {
            let setting = settings.and_then(|s| s.get(index));
            self.variable("output", variable, setting, &mut sets_written);
        }
        for (index, behaviour) in self.controller.behaviours.iter().enumerate() {
            self.behaviour(index, behaviour);
        }
        let fusion = self.controller.fusion.clone();
        // An empty file has no fusion block (nor needs one); an empty
        // `priority` would not read back.
        let empty = self.controller.behaviours.is_empty()
            && self.controller.outputs.is_empty()
            && self.controller.alternatives.is_empty()
            && matches!(&fusion, Fusion::Lexicographic { priority, tolerance, tiebreaks, .. }
                if priority.is_empty() && *tolerance == 0.0 && tiebreaks.is_empty());
        if !empty {
            self.fusion(None, &fusion);
        }
        for alternative in self.controller.alternatives.clone() {
            self.fusion(Some(&alternative.name), &alternative.fusion);
        }
    }

    fn variable<'v>(
        &mut self,
        role: &str,
        variable: &'v Variable,
        setting: Option<&AggregateOutput>,
        sets: &mut Vec<&'v str>,
    ) {
        let name = self.name(role, &variable.name);
        let (min, max) = (
            self.number(&format!("the minimum of `{name}`"), variable.min),
            self.number(&format!("the maximum of `{name}`"), variable.max),
        );
        let resolution = setting.and_then(|s| s.resolution);
        if let Some(points) = variable.left_ends {
            self.problems.push(format!(
                "output `{name}` is sampled at the left ends of {points} cells (jFuzzyLogic's sampling), which a rule file cannot write"
            ));
        }
        let sampling = match (role, variable.midpoints, variable.step) {
            // An aggregate fusion's output without a clause is sampled at
            // fuzzylite's default, and `midpoints N` says the file gave N.
            ("output", Some(DEFAULT_MIDPOINTS), _) if setting.is_some() && resolution.is_none() => {
                String::new()
            }
            ("output", Some(cells), _) => {
                if setting.is_some() && resolution != Some(cells) {
                    self.problems.push(format!(
                        "output `{name}` is sampled at {cells} midpoints while its resolution is {resolution:?}"
                    ));
                }
                format!(" midpoints {cells}")
            }
            ("output", None, Some(step)) => {
                format!(
                    " step {}",
                    self.number(&format!("the step of `{name}`"), step)
                )
            }
            _ => String::new(),
        };
        let _ = write!(self.out, "\n{role} {name} in [{min}, {max}]{sampling}");
        match &variable.term_set {
            Some(set) if sets.contains(&set.as_str()) => {
                let set = self.name("term set", set);
                let _ = writeln!(self.out, " uses {set}");
            }
            Some(set) => {
                // The set's definition goes first; later users share it.
                let text = self.terms(&variable.terms);
                let set = self.name("term set", set);
                let position = self.out.rfind(&format!("\n{role} ")).unwrap_or(0);
                self.out
                    .insert_str(position, &format!("\nterms {set} {{\n{text}}}\n"));
                let _ = writeln!(self.out, " uses {set}");
                sets.push(set);
            }
            None => {
                let text = self.terms(&variable.terms);
                let _ = write!(self.out, " {{\n{text}}}\n");
            }
        }
    }

    fn terms(&mut self, terms: &[Term]) -> String {
        let mut text = String::new();
        for (k, term) in terms.iter().enumerate() {
            if terms[..k].iter().any(|t| t.name == term.name) {
                self.problems.push(format!(
                    "two terms named `{}` in one variable (a rule file's names are unique)",
                    term.name
                ));
            }
            let name = self.name("term", &term.name);
            if let crate::membership::Shape::Function { formula } = &term.shape {
                let mut finite = true;
                formula.visit(&mut |node| {
                    if let crate::membership::Formula::Number { value } = node {
                        finite &= value.is_finite();
                    }
                });
                if !finite {
                    self.problems.push(format!(
                        "the formula of term `{name}` holds a number that is not finite, which a rule file cannot write"
                    ));
                }
                let _ = writeln!(text, "  {name} = function({})", formula.to_bbfm());
                continue;
            }
            let shape = term.shape.name();
            let parameters: Vec<String> = term
                .shape
                .parameters()
                .into_iter()
                .enumerate()
                .map(|(i, p)| {
                    if p.is_infinite() && crate::membership::infinity_allowed(shape, i) {
                        format!("{p:?}")
                    } else {
                        self.number(&format!("a parameter of term `{name}`"), p)
                    }
                })
                .collect();
            let _ = writeln!(text, "  {name} = {shape}({})", parameters.join(", "));
        }
        text
    }

    fn behaviour(&mut self, index: usize, behaviour: &Behaviour) {
        let name = self.name("behaviour", &behaviour.name);
        let _ = writeln!(self.out, "\nbehaviour {name} {{");
        // -0.0 is written too, so it reads back as itself.
        if behaviour.threshold.to_bits() != 0 {
            let threshold = self.number("a threshold", behaviour.threshold);
            let _ = writeln!(self.out, "  threshold {threshold}");
        }
        if behaviour.partial {
            let _ = writeln!(self.out, "  partial");
        }
        if !behaviour.allow.is_empty() {
            let _ = writeln!(self.out, "  allow({})", lint_list(&behaviour.allow));
        }
        let defaults = Operators::default();
        let ops = behaviour.operators;
        if ops.conjunction != defaults.conjunction {
            let _ = writeln!(self.out, "  conjunction {}", ops.conjunction.name());
        }
        if ops.disjunction != defaults.disjunction {
            let _ = writeln!(self.out, "  disjunction {}", ops.disjunction.name());
        }
        if ops.implication != defaults.implication {
            let _ = writeln!(self.out, "  implication {}", ops.implication.name());
        }
        if ops.aggregation != defaults.aggregation {
            self.problems.push(format!(
                "behaviour `{name}` aggregates with {}: the language sets aggregation per output in an aggregate fusion",
                ops.aggregation.name()
            ));
        }
        for (position, rule) in behaviour.rules.iter().enumerate() {
            self.rule(index, position, rule);
        }
        let _ = writeln!(self.out, "}}");
    }

    /// The hedges of a conclusion as written, left to right.
    fn conclusion_hedges(&self, behaviour: usize, rule: usize, consequent: usize) -> Vec<Hedge> {
        let Fusion::Aggregate {
            hedged_conclusions, ..
        } = &self.controller.fusion
        else {
            return Vec::new();
        };
        let mut hedges: Vec<Hedge> = hedged_conclusions
            .iter()
            .filter(|h| (h.behaviour, h.rule, h.consequent) == (behaviour, rule, consequent))
            .map(|h| h.hedge)
            .collect();
        hedges.reverse();
        hedges
    }

    /// A table row's single test (`And` of one `Is`) as a one-row table,
    /// the only form that reads back as such.
    fn one_cell_row(&mut self, rule: &Rule) -> bool {
        let Antecedent::And(parts) = &rule.antecedent else {
            return false;
        };
        let [Antecedent::Is { input, term }] = parts.as_slice() else {
            return false;
        };
        if rule.weight != 1.0 {
            return false;
        }
        let variable = &self.controller.inputs[*input];
        let outputs: Vec<&str> = rule
            .consequents
            .iter()
            .map(|c| self.controller.outputs[c.output].name.as_str())
            .collect();
        let cells: Vec<&str> = rule
            .consequents
            .iter()
            .map(|c| {
                self.controller.outputs[c.output].terms[c.term]
                    .name
                    .as_str()
            })
            .collect();
        let label = if rule.label.starts_with('#') {
            String::new()
        } else if is_label(&rule.label) {
            format!("{}: ", rule.label)
        } else {
            self.problems.push(format!(
                "the rule label `{}` is not a bbfm label",
                rule.label
            ));
            String::new()
        };
        // `@allow` goes on the row (a rule's would make it no row).
        let allow = if rule.allow.is_empty() {
            String::new()
        } else {
            format!("    @allow({})\n", lint_list(&rule.allow))
        };
        let _ = writeln!(
            self.out,
            "  table ({}) => ({}) {{\n{allow}    {label}{} => {}\n  }}",
            variable.name,
            outputs.join(", "),
            variable.terms[*term].name,
            cells.join(" ")
        );
        true
    }

    fn rule(&mut self, behaviour: usize, position: usize, rule: &Rule) {
        let hedged = (0..rule.consequents.len())
            .any(|c| !self.conclusion_hedges(behaviour, position, c).is_empty());
        if !hedged && self.one_cell_row(rule) {
            return;
        }
        let mut line = String::from("  ");
        if !rule.allow.is_empty() {
            let _ = write!(line, "@allow({}) ", lint_list(&rule.allow));
        }
        line.push_str("rule ");
        // `#N` is how an unlabelled rule is named: leave it unlabelled.
        if !rule.label.starts_with('#') {
            if is_label(&rule.label) {
                let _ = write!(line, "{}: ", rule.label);
            } else {
                self.problems.push(format!(
                    "the rule label `{}` is not a bbfm label",
                    rule.label
                ));
            }
        }
        let condition = self.condition(&rule.antecedent);
        let _ = write!(line, "if {condition} then ");
        let conclusions: Vec<String> = rule
            .consequents
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let output = &self.controller.outputs[c.output];
                let hedges: String = self
                    .conclusion_hedges(behaviour, position, k)
                    .iter()
                    .map(|h| format!("{} ", h.name()))
                    .collect();
                format!("{} is {hedges}{}", output.name, output.terms[c.term].name)
            })
            .collect();
        line.push_str(&conclusions.join(", "));
        if rule.weight != 1.0 {
            let weight = self.number(&format!("the weight of rule `{}`", rule.label), rule.weight);
            let _ = write!(line, " with {weight}");
        }
        let _ = writeln!(self.out, "{line}");
    }

    /// An antecedent in the language's precedence: `or` loosest, then `and`,
    /// then `not`, parentheses and tests.
    fn condition(&mut self, antecedent: &Antecedent) -> String {
        match antecedent {
            Antecedent::Or(parts) if parts.is_empty() => {
                self.problems
                    .push("an empty disjunction (always false)".into());
                String::new()
            }
            Antecedent::Or(parts) => parts
                .iter()
                .map(|p| match p {
                    // A nested `or` keeps its brackets: it is its own node.
                    Antecedent::Or(inner) if inner.len() > 1 => {
                        format!("({})", self.condition(p))
                    }
                    _ => self.condition(p),
                })
                .collect::<Vec<_>>()
                .join(" or "),
            Antecedent::And(parts) if parts.is_empty() => self.always_true(),
            Antecedent::And(parts) => parts
                .iter()
                .map(|p| match p {
                    Antecedent::Or(inner) | Antecedent::And(inner) if inner.len() > 1 => {
                        format!("({})", self.condition(p))
                    }
                    _ => self.condition(p),
                })
                .collect::<Vec<_>>()
                .join(" and "),
            Antecedent::Is { .. }
            | Antecedent::OutputIs { .. }
            | Antecedent::Not(_)
            | Antecedent::Hedged(..) => match self.hedged_test(antecedent, &mut Vec::new()) {
                Some(test) => test,
                None => match antecedent {
                    Antecedent::Not(inner) => format!("not ({})", self.condition(inner)),
                    _ => {
                        self.problems.push("a hedge over more than one test".into());
                        String::new()
                    }
                },
            },
        }
    }

    /// `x is not very T` when `antecedent` is a chain of hedges over one test.
    fn hedged_test(
        &self,
        antecedent: &Antecedent,
        hedges: &mut Vec<&'static str>,
    ) -> Option<String> {
        match antecedent {
            Antecedent::Is { input, term } => {
                let variable = &self.controller.inputs[*input];
                Some(test_words(variable, hedges, &variable.terms[*term].name))
            }
            Antecedent::OutputIs { output, term } => {
                let variable = &self.controller.outputs[*output];
                Some(test_words(variable, hedges, &variable.terms[*term].name))
            }
            // `x is very any T`: a hedge over the always-true test.
            Antecedent::And(parts) if parts.is_empty() && !hedges.is_empty() => {
                let variable = self
                    .controller
                    .inputs
                    .iter()
                    .find(|v| !v.terms.is_empty())?;
                hedges.push("any");
                Some(test_words(variable, hedges, &variable.terms[0].name))
            }
            Antecedent::Not(inner) => {
                hedges.push("not");
                self.hedged_test(inner, hedges)
            }
            Antecedent::Hedged(hedge, inner) => {
                hedges.push(hedge.name());
                self.hedged_test(inner, hedges)
            }
            _ => None,
        }
    }

    /// A condition that is always true (an empty conjunction): `x is any T`.
    fn always_true(&mut self) -> String {
        let test = self.controller.inputs.iter().find_map(|v| {
            v.terms
                .first()
                .map(|t| format!("{} is any {}", v.name, t.name))
        });
        test.unwrap_or_else(|| {
            self.problems
                .push("an always-true condition in a controller without input terms".into());
            String::new()
        })
    }

    fn fusion(&mut self, label: Option<&str>, fusion: &Fusion) {
        let label = label.map_or(String::new(), |l| format!("{}: ", self.name("fusion", l)));
        let _ = writeln!(self.out, "\nfusion {label}{} {{", fusion.strategy());
        let outputs = &self.controller.outputs;
        let behaviours = &self.controller.behaviours;
        let all: Vec<usize> = (0..behaviours.len()).collect();
        match fusion {
            Fusion::Lexicographic {
                priority,
                tolerance,
                tiebreaks,
                ..
            } => {
                let order: Vec<&str> = priority
                    .iter()
                    .map(|&b| behaviours[b].name.as_str())
                    .collect();
                // No behaviours, no order: an empty `priority` would read the next word as one.
                if !order.is_empty() {
                    let _ = writeln!(self.out, "  priority {}", order.join(" > "));
                }
                let tolerance = self.number("the tolerance", *tolerance);
                let _ = writeln!(self.out, "  tolerance {tolerance}");
                for (output, tiebreak) in outputs.iter().zip(tiebreaks) {
                    let _ = writeln!(self.out, "  tiebreak {} {}", output.name, tiebreak.name());
                }
            }
            Fusion::Blend {
                behaviours: taking_part,
                contexts,
                combine,
                defuzzifiers,
            } => {
                if *taking_part != all {
                    self.problems
                        .push("a blend of some behaviours only (the language blends all)".into());
                }
                for context in contexts {
                    let condition = self.condition(&context.condition);
                    let _ = writeln!(
                        self.out,
                        "  context {} if {condition}",
                        behaviours[context.behaviour].name
                    );
                }
                let _ = writeln!(self.out, "  combine {}", combine.name());
                for (output, defuzzifier) in outputs.iter().zip(defuzzifiers) {
                    let _ = writeln!(
                        self.out,
                        "  defuzzify {} {}",
                        output.name,
                        defuzzifier.name()
                    );
                }
            }
            Fusion::Aggregate {
                behaviours: taking_part,
                outputs: settings,
                hedged_conclusions,
            } => {
                let _ = hedged_conclusions; // written with their rules
                if *taking_part != all {
                    self.problems.push(
                        "an aggregate of some behaviours only (the language aggregates all)".into(),
                    );
                }
                for (output, setting) in outputs.iter().zip(settings) {
                    let name = &output.name;
                    let _ = writeln!(
                        self.out,
                        "  aggregation {name} {}",
                        setting.aggregation.name()
                    );
                    let _ = writeln!(
                        self.out,
                        "  defuzzify {name} {}",
                        setting.defuzzifier.name()
                    );
                    if !setting.weighted.is_automatic() {
                        let _ = writeln!(self.out, "  weighted {name} {}", setting.weighted.name());
                    }
                    if let Some(threshold) = setting.activation_threshold {
                        let threshold = self.number("an activation threshold", threshold);
                        let _ = writeln!(self.out, "  activation {name} {threshold}");
                    }
                    if setting.tolerance.to_bits() != 0 {
                        let tolerance = self.number("a tolerance", setting.tolerance);
                        let _ = writeln!(self.out, "  tolerance {name} {tolerance}");
                    }
                    if let Some(value) = setting.default {
                        let value = self.number(&format!("the default of `{name}`"), value);
                        let _ = writeln!(self.out, "  default {name} {value}");
                    }
                    if setting.lock_previous {
                        let _ = writeln!(self.out, "  lock {name} previous");
                    }
                    if setting.lock_range {
                        let _ = writeln!(self.out, "  lock {name} range");
                    }
                }
            }
        }
        let _ = writeln!(self.out, "}}");
    }
}

fn test_words(variable: &Variable, hedges: &[&str], term: &str) -> String {
    let mut words = vec![variable.name.as_str(), "is"];
    words.extend(hedges.iter());
    words.push(term);
    words.join(" ")
}

fn lint_list(lints: &[LintName]) -> String {
    lints
        .iter()
        .map(|l| l.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lowered(text: &str) -> Controller {
        let (file, syntax) = crate::syntax::parse(text);
        assert!(syntax.is_empty(), "{syntax:#?}\n{text}");
        let (controller, names) = crate::ir::lower(&file);
        assert!(names.is_empty(), "{names:#?}\n{text}");
        controller
    }

    /// The IR without spans, for comparing what two texts mean.
    fn meaning(controller: &Controller) -> String {
        serde_json::to_string(controller).expect("the IR serialises")
    }

    const IMPORTED_LIKE: &str = "
terms level { low = zshape(0, 0.5)  high = sshape(0.5, 1) }
input a in [0, 1] uses level
input b in [-1, 1] { n = discrete(-1, 1, 0, 0)  p = ramp(0, 1) }
output y in [0, 1] midpoints 1000 { s = triangle(0, 0.25, 0.5)  l = gaussian(0.75, 0.1) }
output z in [0, 2] step 0.01 { s = trapezoid(0, 0.1, 0.5, 1) }
behaviour block {
  conjunction algebraic_product
  disjunction einstein_sum
  implication hamacher_product
  rule if a is very low or b is not somewhat n then y is s with 0.5
  rule r2: if (a is high or b is p) and not (a is low and b is n) then y is l, z is s
  rule 7: if a is any low then z is s
}
fusion aggregate {
  aggregation y bounded_sum
  defuzzify y bisector
  default y 0.5
  lock y previous
  lock z range
}
";

    #[test]
    fn written_text_reads_back_to_the_same_ir() {
        let controller = lowered(IMPORTED_LIKE);
        let text = write(&controller, "header line").expect("expressible");
        assert!(text.starts_with("# header line\n"), "{text}");
        assert_eq!(meaning(&lowered(&text)), meaning(&controller), "{text}");
    }

    #[test]
    fn the_bundled_controller_reads_back_to_the_same_ir() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
        let mut controller = lowered(&std::fs::read_to_string(path).expect("rules"));
        // The text carries the numbers the engine sees, not the file's `param`
        // declarations (they are for `bbfm tune`; an imported engine has none).
        controller.tuning = Default::default();
        let text = write(&controller, "").expect("expressible");
        assert_eq!(meaning(&lowered(&text)), meaning(&controller), "{text}");
    }

    #[test]
    fn nesting_one_cell_rows_signed_zero_and_hedge_named_terms_read_back() {
        let text = "
input x in [0, 1] { very = zshape(0, 1)  low = sshape(0, 1) }
output u in [0, 1] step 0.5 { s = triangle(0, 0.5, 1) }
behaviour a {
  threshold -0.0
  table (x) => (u) {
    1: low => s
  }
  rule if x is low and (x is very and x is low) then u is s
  rule if x is low or (x is very or x is low) then u is s
  rule if x is very any low then u is s
}
behaviour b {
  rule if x is very then u is s
}
fusion lexicographic {
  priority a > b
  tolerance 0
  tiebreak u largest
}
fusion c: blend {
  context a if x is very
  combine sets
  defuzzify u centroid
}
";
        let controller = lowered(text);
        let written = write(&controller, "").expect("expressible");
        assert_eq!(
            meaning(&lowered(&written)),
            meaning(&controller),
            "{written}"
        );
    }

    #[test]
    fn takagi_sugeno_constructs_read_back() {
        let text = "
input x in [0, 1] { low = zshape(0, 1)  high = sshape(0, 1) }
output y in [0, 1] { c = constant(0.25)  l = linear(2, 0.5) }
output z in [0, 1] midpoints 200 { s = triangle(0, 0.5, 1) }
output t in [0, 1] { up = ramp(0, 1) }
behaviour block {
  rule if x is low then y is very c, z is somewhat s
  rule if y is c and x is high then y is l
  rule if x is high then t is up
}
fusion aggregate {
  defuzzify y weighted_average
  weighted y takagi_sugeno
  activation y 0.000001
  tolerance z 0.000001
  defuzzify t weighted_sum
  weighted t tsukamoto
}
";
        let controller = lowered(text);
        let written = write(&controller, "").expect("expressible");
        assert_eq!(
            meaning(&lowered(&written)),
            meaning(&controller),
            "{written}"
        );
        let Fusion::Aggregate {
            hedged_conclusions, ..
        } = &controller.fusion
        else {
            panic!("aggregate")
        };
        assert_eq!(hedged_conclusions.len(), 2);
        assert_eq!(controller.outputs[1].midpoints, Some(200));
        assert_eq!(controller.outputs[0].grid_len(), 0, "weighted: no grid");
    }

    #[test]
    fn what_the_language_cannot_say_is_named() {
        let mut controller = lowered(IMPORTED_LIKE);
        controller.inputs[0].name = "a.b".into();
        controller.outputs[0].terms[0].shape = crate::membership::Shape::Constant {
            value: f64::INFINITY,
        };
        let problems = write(&controller, "").expect_err("not expressible");
        assert!(problems.iter().any(|p| p.contains("`a.b`")), "{problems:?}");
        assert!(problems.iter().any(|p| p.contains("inf")), "{problems:?}");
    }
}
