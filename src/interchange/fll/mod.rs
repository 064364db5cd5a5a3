//! fuzzylite's FLL (`Engine:`, `InputVariable:`, `OutputVariable:`,
//! `RuleBlock:` sections of `key: value` lines) into the IR. An engine
//! becomes one behaviour per rule block under the aggregate fusion, with
//! each output sampled at fuzzylite's midpoints (pyfuzzylite's conventions;
//! `interchange::profile` switches to fuzzylite C++'s or MATLAB's). A
//! weighted output (WeightedAverage, WeightedSum: Takagi-Sugeno, Tsukamoto)
//! has no grid, and its `aggregation: none` is fuzzylite's UnboundedSum.
//! Outputs may appear in conditions, hedges in conclusions; a term name a
//! variable repeats means its last term. Every construct outside the
//! supported subset is an error at its place; all of a file's errors come
//! out in one run.

mod rules;
mod write;

pub use write::write;

use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::{Defuzzifier, SNorm, TNorm, Vocabulary, WeightedType, one_of};
use crate::interchange::build;
use crate::interchange::fuzzylite_terms::{self, TermError};
use crate::ir::{AggregateOutput, Controller, HedgedConclusion, Operators, Term, Variable};
use crate::source::Span;
use rules::Names;

/// fuzzylite's integration resolution when the file gives none.
pub const DEFAULT_RESOLUTION: usize = 1000;

/// One `key: value` line: the key, the value and where each is.
#[derive(Clone, Copy)]
struct Line<'a> {
    key: &'a str,
    key_span: Span,
    value: &'a str,
    value_start: usize,
}

impl Line<'_> {
    fn value_span(&self) -> Span {
        Span::new(self.value_start, self.value_start + self.value.len())
    }

    /// The whitespace-separated words of the value, each with its span.
    fn words(&self) -> Vec<(&str, Span)> {
        let mut words = Vec::new();
        let mut rest = self.value;
        let mut at = self.value_start;
        while let Some(start) = rest.find(|c: char| !c.is_whitespace()) {
            let tail = &rest[start..];
            let len = tail.find(char::is_whitespace).unwrap_or(tail.len());
            words.push((&tail[..len], Span::new(at + start, at + start + len)));
            at += start + len;
            rest = &tail[len..];
        }
        words
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Section {
    None,
    Engine,
    Input,
    Output,
    Block,
}

/// A rule block while it is read; rules wait until every variable is known.
struct Block<'a> {
    name: String,
    span: Span,
    operators: Operators,
    rules: Vec<Line<'a>>,
    conjunction_none: bool,
    disjunction_none: bool,
    /// Whether the name is made up (`RuleBlock:` without one).
    generated: bool,
}

struct Importer<'a> {
    inputs: Vec<Variable>,
    outputs: Vec<Variable>,
    settings: Vec<AggregateOutput>,
    /// Per output: `aggregation: none` or no aggregation line, which a
    /// weighted output reads as fuzzylite's fallback UnboundedSum.
    no_aggregation: Vec<bool>,
    blocks: Vec<Block<'a>>,
    /// Variables that repeat an earlier one's name (reported): whether an
    /// output, and the index; dropped before the rules are read.
    duplicates: Vec<(bool, usize)>,
    diagnostics: Vec<Diagnostic>,
}

/// Reads an FLL engine: the IR it could build and every problem found.
pub fn import(text: &str) -> (Controller, Vec<Diagnostic>) {
    let mut importer = Importer {
        inputs: Vec::new(),
        outputs: Vec::new(),
        settings: Vec::new(),
        no_aggregation: Vec::new(),
        blocks: Vec::new(),
        duplicates: Vec::new(),
        diagnostics: Vec::new(),
    };
    let mut section = Section::None;
    let mut offset = 0;
    for raw in text.split_inclusive('\n') {
        let start = offset;
        offset += raw.len();
        let content = raw.split('#').next().unwrap_or("").trim_end();
        let indent = content.len() - content.trim_start().len();
        let content = content.trim_start();
        if content.is_empty() {
            continue;
        }
        let key_start = start + indent;
        let Some(colon) = content.find(':') else {
            importer.error(
                Problem::FllSyntax {
                    expected: "`key: value`".into(),
                    found: content.into(),
                },
                Span::new(key_start, key_start + content.len()),
            );
            continue;
        };
        let value = &content[colon + 1..];
        let trimmed = value.trim_start();
        let line = Line {
            key: &content[..colon],
            key_span: Span::new(key_start, key_start + colon),
            value: trimmed.trim_end(),
            value_start: key_start + colon + 1 + (value.len() - trimmed.len()),
        };
        section = importer.line(section, line);
    }
    importer.finish()
}

impl<'a> Importer<'a> {
    /// How many variables of `key`'s kind are read so far.
    fn len(&self, key: &str) -> usize {
        if key == "OutputVariable" {
            self.outputs.len()
        } else {
            self.inputs.len()
        }
    }

    fn error(&mut self, problem: Problem, span: Span) {
        self.diagnostics.push(problem.at(span));
    }

    fn unsupported(&mut self, construct: String, span: Span) {
        self.error(Problem::FllUnsupported { construct }, span);
    }

    fn expected(&mut self, expected: &str, line: &Line) {
        self.error(
            Problem::FllSyntax {
                expected: expected.into(),
                found: line.value.into(),
            },
            line.value_span(),
        );
    }

    /// Reads one line in `section`; returns the section after it.
    fn line(&mut self, section: Section, line: Line<'a>) -> Section {
        match line.key {
            "Engine" => return Section::Engine,
            "InputVariable" | "OutputVariable" => {
                let first = self
                    .inputs
                    .iter()
                    .chain(&self.outputs)
                    .find(|v| v.name == line.value);
                if let Some(first) = first {
                    let first = first.span;
                    self.diagnostics.push(
                        Problem::FllDuplicate {
                            what: "variable",
                            name: line.value.into(),
                        }
                        .at(line.value_span())
                        .with_note(first, "first declared here"),
                    );
                    // Read its section for its own errors, then drop it.
                    self.duplicates
                        .push((line.key == "OutputVariable", self.len(line.key)));
                }
                let variable = Variable {
                    name: line.value.to_string(),
                    min: 0.0,
                    max: 1.0,
                    step: None,
                    term_set: None,
                    midpoints: None,
                    left_ends: None,
                    terms: Vec::new(),
                    span: line.value_span(),
                    universe_span: line.value_span(),
                    step_span: line.value_span(),
                };
                if line.key == "InputVariable" {
                    self.inputs.push(variable);
                    return Section::Input;
                }
                self.outputs.push(Variable {
                    step: Some(1.0 / DEFAULT_RESOLUTION as f64),
                    midpoints: Some(DEFAULT_RESOLUTION),
                    ..variable
                });
                self.settings.push(AggregateOutput {
                    aggregation: SNorm::Maximum,
                    defuzzifier: Defuzzifier::Centroid,
                    weighted: WeightedType::Automatic,
                    activation_threshold: None,
                    tolerance: 0.0,
                    resolution: None,
                    default: None,
                    lock_previous: false,
                    lock_range: false,
                });
                // pyfuzzylite's OutputVariable has no aggregation until a line gives one.
                self.no_aggregation.push(true);
                return Section::Output;
            }
            "RuleBlock" => {
                let explicit = |b: &&Block| !b.generated && b.name == line.value;
                if let Some(first) = self.blocks.iter().find(explicit) {
                    let first = first.span;
                    self.diagnostics.push(
                        Problem::FllDuplicate {
                            what: "rule block",
                            name: line.value.into(),
                        }
                        .at(line.value_span())
                        .with_note(first, "first declared here"),
                    );
                }
                self.blocks.push(Block {
                    name: match line.value {
                        "" => format!("block{}", self.blocks.len() + 1),
                        name => name.to_string(),
                    },
                    span: line.key_span,
                    operators: Operators::default(),
                    rules: Vec::new(),
                    conjunction_none: true,
                    disjunction_none: true,
                    generated: line.value.is_empty(),
                });
                return Section::Block;
            }
            "description" => return section,
            _ => {}
        }
        match (section, line.key) {
            (Section::Input | Section::Output, _) => self.variable_line(section, line),
            (Section::Block, _) => self.block_line(line),
            (Section::Engine, key) | (Section::None, key) => self.unsupported(
                format!("`{key}` outside a variable or rule block"),
                line.key_span,
            ),
        }
        section
    }

    fn variable_line(&mut self, section: Section, line: Line<'a>) {
        let output = section == Section::Output;
        let variable = if output {
            self.outputs.last_mut()
        } else {
            self.inputs.last_mut()
        }
        .expect("a section has its variable");
        match line.key {
            "enabled" => self.enabled(&line),
            "range" => match numbers(&line)[..] {
                [Some((min, min_span)), Some((max, max_span))] => {
                    // An input may be unbounded (fuzzylite's default, `-inf inf`,
                    // what an FCL input without `RANGE` is); an output may not.
                    let finite = [(min, min_span), (max, max_span)]
                        .into_iter()
                        .filter_map(|(v, span)| build::finite(v, span, !output).err())
                        .collect::<Vec<_>>();
                    if !finite.is_empty() {
                        self.diagnostics.extend(finite);
                        return;
                    }
                    variable.min = min;
                    variable.max = max;
                    variable.universe_span = line.value_span();
                    if output {
                        let cells = variable.midpoints.unwrap_or(DEFAULT_RESOLUTION);
                        variable.step = Some((max - min) / cells as f64);
                    }
                }
                _ => self.expected("two numbers", &line),
            },
            "lock-range" => match (boolean(&line), output) {
                (Some(lock), true) => {
                    self.settings.last_mut().expect("an output").lock_range = lock
                }
                // Inputs are clamped to their range by bbfm's engine in any case.
                (Some(_), false) => {}
                (None, _) => self.expected("`true` or `false`", &line),
            },
            "term" => self.term(output, &line),
            "aggregation" if output => match SNorm::from_fuzzylite_name(line.value) {
                Some(s) => {
                    self.settings.last_mut().expect("an output").aggregation = s;
                    *self.no_aggregation.last_mut().expect("an output") = false;
                }
                None if line.value == "none" => {
                    *self.no_aggregation.last_mut().expect("an output") = true
                }
                None => self.unsupported(
                    format!("the aggregation `{}`", line.value),
                    line.value_span(),
                ),
            },
            "defuzzifier" if output => self.defuzzifier(&line),
            "default" if output => match line.value.parse::<f64>() {
                Ok(value) => {
                    self.settings.last_mut().expect("an output").default =
                        (!value.is_nan()).then_some(value)
                }
                Err(_) => self.expected("a number", &line),
            },
            "lock-previous" if output => match boolean(&line) {
                Some(lock) => self.settings.last_mut().expect("an output").lock_previous = lock,
                None => self.expected("`true` or `false`", &line),
            },
            key => self.unsupported(format!("`{key}` in a variable"), line.key_span),
        }
    }

    fn enabled(&mut self, line: &Line) {
        match boolean(line) {
            Some(true) => {}
            Some(false) => self.unsupported(
                "a disabled variable or rule block".into(),
                line.value_span(),
            ),
            None => self.expected("`true` or `false`", line),
        }
    }

    fn term(&mut self, output: bool, line: &Line) {
        let words = line.words();
        let (Some(&(name, name_span)), Some(&(kind, kind_span))) = (words.first(), words.get(1))
        else {
            self.expected("a term name and shape", line);
            return;
        };
        // A function term's parameters are a formula, not numbers.
        if kind == "Function" {
            let start = kind_span.end - line.value_start;
            let formula = &line.value[start..];
            let span = Span::new(kind_span.end, line.value_span().end);
            return match build::function_term(formula, span) {
                Ok(shape) => self.push_term(output, name, name_span, shape, span, Vec::new()),
                Err(diagnostic) => self.diagnostics.push(diagnostic),
            };
        }
        if kind != "Linear" && fuzzylite_terms::shape(kind, &[]) == Err(TermError::Unsupported) {
            let class = kind.to_string();
            return self.error(Problem::FllUnknownTermClass { class }, kind_span);
        }
        let mut parameters = Vec::new();
        for (index, &(word, span)) in words[2..].iter().enumerate() {
            match word.parse::<f64>() {
                Ok(value) => {
                    // fuzzylite writes Binary's direction as `inf` or `-inf`.
                    let infinity =
                        kind == "Binary" && crate::membership::infinity_allowed("binary", index);
                    match build::finite(value, span, infinity) {
                        Ok(value) => parameters.push(value),
                        Err(diagnostic) => {
                            self.diagnostics.push(diagnostic);
                            return;
                        }
                    }
                }
                Err(_) => {
                    self.error(
                        Problem::FllSyntax {
                            expected: "a number".into(),
                            found: word.into(),
                        },
                        span,
                    );
                    return;
                }
            }
        }
        let shape = match kind {
            "Linear" => fuzzylite_terms::linear(&parameters, self.inputs.len()),
            _ => fuzzylite_terms::shape(kind, &parameters),
        };
        let shape = match shape {
            Ok(shape) => shape,
            Err(TermError::Unsupported) => {
                return self.unsupported(format!("the term shape `{kind}`"), kind_span);
            }
            Err(TermError::Height) => {
                return self.unsupported("a term height other than 1".into(), line.value_span());
            }
            Err(TermError::Arity(arity)) => {
                return self.error(
                    Problem::FllSyntax {
                        expected: format!("{arity} parameters for `{kind}`"),
                        found: words[2..].iter().map(|w| w.0).collect::<Vec<_>>().join(" "),
                    },
                    line.value_span(),
                );
            }
        };
        let param_spans = words[2..].iter().map(|w| w.1).collect();
        self.push_term(
            output,
            name,
            name_span,
            shape,
            line.value_span(),
            param_spans,
        );
    }

    fn push_term(
        &mut self,
        output: bool,
        name: &str,
        name_span: Span,
        shape: crate::membership::Shape,
        args_span: Span,
        param_spans: Vec<Span>,
    ) {
        let variable = if output {
            self.outputs.last_mut()
        } else {
            self.inputs.last_mut()
        }
        .expect("a section has its variable");
        variable.terms.push(Term {
            name: name.to_string(),
            shape,
            span: name_span,
            args_span,
            param_spans,
        });
    }

    fn defuzzifier(&mut self, line: &Line) {
        let words = line.words();
        let Some(&(name, span)) = words.first() else {
            return self.expected("a defuzzifier", line);
        };
        let method = match Defuzzifier::from_fuzzylite_name(name) {
            Some(weighted) if weighted.is_weighted() => {
                return self.weighted_defuzzifier(weighted, &words[1..]);
            }
            Some(method) => method,
            None => return self.unsupported(format!("the defuzzifier `{name}`"), span),
        };
        let resolution = match words.get(1) {
            None => DEFAULT_RESOLUTION,
            Some(&(word, span)) => match word.parse::<usize>() {
                Ok(r) if (1..=crate::diagnostic::MAX_GRID_POINTS).contains(&r) => {
                    self.settings.last_mut().expect("an output").resolution = Some(r);
                    r
                }
                _ => {
                    return self.error(
                        Problem::FllSyntax {
                            expected: "a resolution (a positive whole number)".into(),
                            found: word.into(),
                        },
                        span,
                    );
                }
            },
        };
        self.settings.last_mut().expect("an output").defuzzifier = method;
        let variable = self.outputs.last_mut().expect("an output");
        variable.midpoints = Some(resolution);
        variable.step = Some((variable.max - variable.min) / resolution as f64);
    }

    /// `defuzzifier: WeightedAverage|WeightedSum [Automatic|TakagiSugeno|Tsukamoto]`.
    fn weighted_defuzzifier(&mut self, method: Defuzzifier, rest: &[(&str, Span)]) {
        let weighted = match rest {
            [] => WeightedType::Automatic,
            [(word, span), ..] => match (WeightedType::from_fuzzylite_name(word), rest.len()) {
                (Some(weighted), 1) => weighted,
                _ => {
                    return self.error(
                        Problem::FllSyntax {
                            expected: one_of(WeightedType::all().map(Vocabulary::fuzzylite_name)),
                            found: (*word).into(),
                        },
                        *span,
                    );
                }
            },
        };
        let setting = self.settings.last_mut().expect("an output");
        setting.defuzzifier = method;
        setting.weighted = weighted;
    }

    fn block_line(&mut self, line: Line<'a>) {
        let block = self.blocks.last_mut().expect("a rule block");
        match line.key {
            "enabled" => self.enabled(&line),
            "conjunction" | "implication" => {
                match (TNorm::from_fuzzylite_name(line.value), line.value) {
                    (Some(t), _) if line.key == "conjunction" => {
                        block.operators.conjunction = t;
                        block.conjunction_none = false;
                    }
                    (Some(t), _) => block.operators.implication = t,
                    (None, "none") => {}
                    (None, name) => {
                        self.unsupported(format!("the {} `{name}`", line.key), line.value_span())
                    }
                }
            }
            "disjunction" => match SNorm::from_fuzzylite_name(line.value) {
                Some(s) => {
                    block.operators.disjunction = s;
                    block.disjunction_none = false;
                }
                None if line.value == "none" => {}
                None => self.unsupported(
                    format!("the disjunction `{}`", line.value),
                    line.value_span(),
                ),
            },
            "activation" => {
                if line.value != "General" {
                    self.unsupported(
                        format!("the activation `{}`", line.value),
                        line.value_span(),
                    );
                }
            }
            "rule" => block.rules.push(line),
            key => self.unsupported(format!("`{key}` in a rule block"), line.key_span),
        }
    }

    fn finish(mut self) -> (Controller, Vec<Diagnostic>) {
        // A made-up name gives way to every other block's.
        for b in 0..self.blocks.len() {
            while self.blocks[b].generated
                && (0..self.blocks.len())
                    .any(|o| o != b && self.blocks[o].name == self.blocks[b].name)
            {
                self.blocks[b].name.push('_');
            }
        }
        for &(output, index) in self.duplicates.iter().rev() {
            if output {
                self.outputs.remove(index);
                self.settings.remove(index);
                self.no_aggregation.remove(index);
            } else {
                self.inputs.remove(index);
            }
        }
        let names = Names {
            inputs: &self.inputs,
            outputs: &self.outputs,
        };
        let mut behaviours = Vec::new();
        let mut hedged_conclusions = Vec::new();
        for block in &self.blocks {
            let mut rules = Vec::new();
            for line in &block.rules {
                match rules::parse(line.value, line.value_start, &names) {
                    Ok(parsed) => {
                        if needs(&parsed.rule.antecedent, true) && block.conjunction_none
                            || needs(&parsed.rule.antecedent, false) && block.disjunction_none
                        {
                            self.diagnostics.push(
                                Problem::FllUnsupported {
                                    construct: "`and` or `or` in a block whose operator is `none`"
                                        .into(),
                                }
                                .at(line.value_span()),
                            );
                        }
                        for (consequent, hedges) in parsed.conclusion_hedges.iter().enumerate() {
                            for &hedge in hedges {
                                hedged_conclusions.push(HedgedConclusion {
                                    behaviour: behaviours.len(),
                                    rule: rules.len(),
                                    consequent,
                                    hedge,
                                });
                            }
                        }
                        let label = format!("#{}", rules.len() + 1);
                        rules.push(parsed.rule.labelled(label, line.value_span()));
                    }
                    Err(diagnostic) => self.diagnostics.push(diagnostic),
                }
            }
            behaviours.push(build::behaviour(
                block.name.clone(),
                block.operators,
                rules,
                block.span,
            ));
        }
        for ((setting, none), output) in self
            .settings
            .iter_mut()
            .zip(&self.no_aggregation)
            .zip(&mut self.outputs)
        {
            if setting.defuzzifier.is_weighted() {
                if *none {
                    setting.aggregation = SNorm::UnboundedSum;
                }
                // No set, so no grid: the range may even be one point.
                output.step = None;
                output.midpoints = None;
            }
        }
        let unknown = build::unknown_formula_names(&self.inputs, &self.outputs);
        self.diagnostics.extend(unknown);
        let controller = build::controller(
            self.inputs,
            self.outputs,
            behaviours,
            self.settings,
            hedged_conclusions,
        );
        (controller, self.diagnostics)
    }
}

/// Whether the condition combines parts with `and` (or with `or`).
fn needs(antecedent: &crate::ir::Antecedent, and: bool) -> bool {
    use crate::ir::Antecedent::*;
    match antecedent {
        Is { .. } | OutputIs { .. } => false,
        Not(inner) | Hedged(_, inner) => needs(inner, and),
        And(parts) => (and && parts.len() > 1) || parts.iter().any(|p| needs(p, and)),
        Or(parts) => (!and && parts.len() > 1) || parts.iter().any(|p| needs(p, and)),
    }
}

fn numbers(line: &Line) -> Vec<Option<(f64, Span)>> {
    line.words()
        .iter()
        .map(|&(w, span)| w.parse().ok().map(|v| (v, span)))
        .collect()
}

fn boolean(line: &Line) -> Option<bool> {
    match line.value {
        "true" => Some(true),
        "false" => Some(false),
        _ => None,
    }
}

#[cfg(test)]
mod tests;
