//! Syntax tree -> IR: resolves every name, reports what does not resolve, and
//! keeps going so that every such error of a file comes out in one run.
//!
//! Something that failed to lower (a term with an unknown shape, a variable
//! whose term set is unknown) is remembered as "poisoned": later references to
//! it are skipped silently instead of producing a cascade of follow-on errors.

use super::*;
use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::{Strategy, Vocabulary, WeightedType};
use crate::membership::ShapeError;
use crate::syntax::ast;
use std::collections::{HashMap, HashSet};

/// At most this many terms in a controller, counting a shared set once per
/// variable that uses it; far beyond any rule base, it bounds memory.
pub const MAX_TERMS: usize = 100_000;

/// Lowers a parsed file to the IR, with one diagnostic per unresolved name.
pub fn lower(file: &ast::File) -> (Controller, Vec<Diagnostic>) {
    let mut lowering = Lowering::default();
    let controller = lowering.file(file);
    (controller, lowering.diagnostics)
}

/// A lowered term set: the terms that lowered and the names of those that did not.
#[derive(Default, Clone)]
struct LoweredTerms {
    terms: Vec<Term>,
    poisoned: HashSet<String>,
}

#[derive(Default)]
struct Lowering {
    diagnostics: Vec<Diagnostic>,
    /// Names of items that did not parse: references to them are not reported.
    broken: HashSet<(String, String)>,
    /// Terms lowered so far (shared sets count once per variable using them).
    terms_total: usize,
    /// The label of the rule being lowered, for messages about its cells.
    current_rule: Option<String>,
    current_behaviour: String,
    /// Per input, then per output: names of terms that failed to lower, or
    /// `None` when the whole term list failed (an unknown term set).
    poisoned_inputs: Vec<Option<HashSet<String>>>,
    poisoned_outputs: Vec<Option<HashSet<String>>>,
    /// Outputs declared with neither `step` nor `midpoints`: an aggregate
    /// fusion samples them at fuzzylite's default, any other is an error.
    gridless_outputs: Vec<(usize, crate::source::Span)>,
    /// Hedged conclusions so far, and those of the rule being lowered
    /// (consequent, hedges in the order they apply).
    hedged_conclusions: Vec<HedgedConclusion>,
    rule_hedges: Vec<(usize, Hedge)>,
    /// Where the file uses what only the aggregate fusion evaluates.
    aggregate_only: Vec<(&'static str, crate::source::Span)>,
    /// Behaviours lowered so far: the index of the one being lowered.
    behaviours_lowered: usize,
    /// The declared parameters (`param`), by name: their index in `tuning`.
    parameter_index: HashMap<String, usize>,
    /// Parameters whose declaration failed: uses of them are not reported.
    poisoned_parameters: HashSet<String>,
    tuning: Tuning,
}

/// fuzzylite's integration resolution, the sampling of an aggregate fusion's
/// output that names neither `step` nor `midpoints`.
pub const DEFAULT_MIDPOINTS: usize = 1000;

/// Where the first definition of each name of one kind was, to report duplicates.
struct Seen<'a> {
    what: &'static str,
    first: HashMap<&'a str, crate::source::Span>,
}

impl<'a> Seen<'a> {
    fn new(what: &'static str) -> Self {
        Seen {
            what,
            first: HashMap::new(),
        }
    }

    /// Records `name`; returns false (and reports) if it was seen before.
    fn insert(&mut self, name: &'a ast::Name, diagnostics: &mut Vec<Diagnostic>) -> bool {
        if let Some(first) = self.first.get(name.text.as_str()) {
            diagnostics.push(
                Problem::Duplicate {
                    what: self.what,
                    name: name.text.clone(),
                }
                .at(name.span)
                .with_note(*first, "first defined here"),
            );
            false
        } else {
            self.first.insert(&name.text, name.span);
            true
        }
    }
}

impl Lowering {
    fn error(&mut self, diagnostic: Diagnostic) {
        self.diagnostics.push(diagnostic);
    }

    /// A number's value, reporting NaN and infinities.
    fn number(&mut self, number: &ast::Number) -> f64 {
        let value = self.resolved(number);
        if !value.is_finite() && number.parameters().next().is_none() {
            self.error(Problem::NotFinite.at(number.span));
        }
        value
    }

    /// A number's value with its parameters' values, recording each use;
    /// NaN (already reported) when a parameter is unknown.
    fn resolved(&mut self, number: &ast::Number) -> f64 {
        let mut unknown = Vec::new();
        let value = number.evaluate(|name| match self.parameter_index.get(&name.text) {
            Some(&index) => {
                let parameter = &mut self.tuning.parameters[index];
                parameter.uses.push(name.span);
                Some(parameter.value)
            }
            None => {
                unknown.push(name.clone());
                None
            }
        });
        for name in unknown {
            if self.poisoned_parameters.contains(&name.text) {
                continue;
            }
            let known = self
                .tuning
                .parameters
                .iter()
                .map(|p| p.name.clone())
                .collect();
            self.error(
                Problem::UnknownParameter {
                    name: name.text.clone(),
                    known,
                }
                .at(name.span),
            );
        }
        value.unwrap_or(f64::NAN)
    }

    /// A parameter's value or bound: a plain number, reported if it names a
    /// parameter.
    fn plain_number(&mut self, number: &ast::Number) -> Option<f64> {
        let names: Vec<ast::Name> = number.parameters().cloned().collect();
        for name in &names {
            self.error(
                Problem::ParameterInDeclaration {
                    name: name.text.clone(),
                }
                .at(name.span),
            );
        }
        if !names.is_empty() {
            return None;
        }
        let value = self.number(number);
        value.is_finite().then_some(value)
    }

    /// Every `param` and `keep coverage` of the file, before anything uses them.
    fn parameters(&mut self, file: &ast::File) {
        let mut names = Seen::new("parameter");
        for item in &file.items {
            match item {
                ast::Item::Parameter(declared) => {
                    if !names.insert(&declared.name, &mut self.diagnostics) {
                        continue;
                    }
                    let value = self.plain_number(&declared.value);
                    let min = self.plain_number(&declared.min);
                    let max = self.plain_number(&declared.max);
                    let (Some(value), Some(min), Some(max)) = (value, min, max) else {
                        self.poisoned_parameters.insert(declared.name.text.clone());
                        continue;
                    };
                    self.parameter_index
                        .insert(declared.name.text.clone(), self.tuning.parameters.len());
                    self.tuning.parameters.push(Parameter {
                        name: declared.name.text.clone(),
                        value,
                        min,
                        max,
                        span: declared.name.span,
                        value_span: declared.value.span,
                        range_span: declared.range_span,
                        min_span: declared.min.span,
                        max_span: declared.max.span,
                        uses: Vec::new(),
                    });
                }
                ast::Item::KeepCoverage(degree) => {
                    if self.tuning.keep_coverage.is_some() {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "keep coverage",
                            }
                            .at(degree.span),
                        );
                        continue;
                    }
                    self.tuning.keep_coverage = self.plain_number(degree);
                    self.tuning.keep_coverage_span = degree.span;
                }
                _ => {}
            }
        }
    }

    fn is_broken(&self, keyword: &str, name: &str) -> bool {
        self.broken
            .contains(&(keyword.to_string(), name.to_string()))
    }

    /// Marks a per-output setting as given; a second one is reported and
    /// `false` (the first one stands, for every per-output setting alike).
    fn first_setting(&mut self, seen: &mut bool, setting: &'static str, span: Span) -> bool {
        if *seen {
            self.error(Problem::RepeatedSetting { setting }.at(span));
            return false;
        }
        *seen = true;
        true
    }

    /// The index of the output a fusion statement names, or `None` after
    /// reporting it as unknown (unless its declaration already failed).
    fn named_output(&mut self, outputs: &[Variable], output: &ast::Name) -> Option<usize> {
        let index = outputs.iter().position(|v| v.name == output.text);
        if index.is_none() && !self.is_broken("output", &output.text) {
            self.error(
                Problem::UnknownVariable {
                    name: output.text.clone(),
                    role: "output",
                    known: outputs.iter().map(|v| v.name.clone()).collect(),
                }
                .at(output.span),
            );
        }
        index
    }

    fn file(&mut self, file: &ast::File) -> Controller {
        self.broken = file
            .broken
            .iter()
            .map(|b| (b.keyword.clone(), b.name.clone()))
            .collect();
        let broken_fusion = file.broken.iter().any(|b| b.keyword == "fusion");
        self.parameters(file);
        let mut set_names = Seen::new("term set");
        let mut term_sets: HashMap<&str, LoweredTerms> = HashMap::new();
        for item in &file.items {
            if let ast::Item::TermSet(set) = item
                && set_names.insert(&set.name, &mut self.diagnostics)
            {
                let lowered = self.terms(&set.terms);
                term_sets.insert(&set.name.text, lowered);
            }
        }

        let mut variable_names = Seen::new("variable");
        let mut inputs = Vec::new();
        let mut outputs = Vec::new();
        for item in &file.items {
            let ast::Item::Variable(decl) = item else {
                continue;
            };
            if !variable_names.insert(&decl.name, &mut self.diagnostics) {
                continue;
            }
            let (variable, poisoned) = self.variable(decl, &term_sets);
            match decl.role {
                ast::Role::Input => {
                    inputs.push(variable);
                    self.poisoned_inputs.push(poisoned);
                }
                ast::Role::Output => {
                    outputs.push(variable);
                    self.poisoned_outputs.push(poisoned);
                }
            }
        }

        let mut behaviour_names = Seen::new("behaviour");
        let mut behaviours = Vec::new();
        let mut behaviour_spans = Vec::new();
        for item in &file.items {
            let ast::Item::Behaviour(b) = item else {
                continue;
            };
            if behaviour_names.insert(&b.name, &mut self.diagnostics) {
                behaviours.push(self.behaviour(b, &inputs, &outputs));
                behaviour_spans.push(b.name.span);
                self.behaviours_lowered += 1;
            }
        }

        let (defaults, named): (Vec<&ast::Fusion>, Vec<&ast::Fusion>) = file
            .items
            .iter()
            .filter_map(|item| match item {
                ast::Item::Fusion(f) => Some(f),
                _ => None,
            })
            .partition(|f| f.label.is_none());
        for extra in defaults.iter().skip(1) {
            self.error(
                Problem::Duplicate {
                    what: "fusion block",
                    name: extra.strategy.text.clone(),
                }
                .at(extra.strategy.span)
                .with_note(defaults[0].strategy.span, "first defined here"),
            );
        }
        let fusion = match defaults.first() {
            Some(f) => self.fusion(f, &behaviours, &inputs, &outputs),
            None => {
                match named.first().and_then(|f| f.label.as_ref()) {
                    Some(label) if !broken_fusion => {
                        self.error(Problem::MissingDefaultFusion.at(label.span))
                    }
                    None if !broken_fusion => {
                        if let Some(first) = behaviour_spans.first() {
                            self.error(Problem::MissingFusion.at(*first));
                        }
                    }
                    _ => {}
                }
                Fusion::Lexicographic {
                    priority: (0..behaviours.len()).collect(),
                    tolerance: 0.0,
                    tiebreaks: vec![TieBreak::Largest; outputs.len()],
                    tolerance_span: Default::default(),
                }
            }
        };
        let mut fusion_names = Seen::new("fusion");
        let mut alternatives = Vec::new();
        for f in named {
            let label = f.label.as_ref().expect("partitioned on the label");
            let fusion = self.fusion(f, &behaviours, &inputs, &outputs);
            if fusion_names.insert(label, &mut self.diagnostics) {
                alternatives.push(NamedFusion {
                    name: label.text.clone(),
                    fusion,
                    span: label.span,
                });
            }
        }
        let mut fusion = fusion;
        self.aggregate_grids(&mut fusion, &mut outputs);

        Controller {
            version: IR_VERSION,
            inputs,
            outputs,
            behaviours,
            fusion,
            alternatives,
            selected: None,
            tuning: std::mem::take(&mut self.tuning),
        }
    }

    fn terms(&mut self, defs: &[ast::TermDef]) -> LoweredTerms {
        let mut names = Seen::new("term");
        let mut lowered = LoweredTerms::default();
        for def in defs {
            if !names.insert(&def.name, &mut self.diagnostics) {
                continue;
            }
            let args: Vec<f64> = def
                .args
                .iter()
                .enumerate()
                .map(|(i, a)| {
                    // An infinity is a literal: no parameter evaluates to one.
                    let infinite = a.evaluate(|_| None).filter(|v| v.is_infinite());
                    if let Some(value) = infinite
                        && crate::membership::infinity_allowed(&def.shape.text, i)
                    {
                        value
                    } else {
                        self.number(a)
                    }
                })
                .collect();
            match Shape::from_call(&def.shape.text, &args) {
                Ok(shape) => lowered.terms.push(Term {
                    name: def.name.text.clone(),
                    shape,
                    span: def.name.span,
                    args_span: def.args_span,
                    param_spans: def.args.iter().map(|a| a.span).collect(),
                }),
                Err(ShapeError::Unknown) => {
                    self.error(
                        Problem::UnknownShape {
                            name: def.shape.text.clone(),
                        }
                        .at(def.shape.span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
                Err(ShapeError::Pairs) => {
                    self.error(
                        Problem::ShapePairs {
                            shape: def.shape.text.clone(),
                            found: args.len(),
                        }
                        .at(def.args_span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
                Err(ShapeError::Arity { .. }) => {
                    let parameters = crate::membership::SHAPES
                        .iter()
                        .find(|(n, _)| *n == def.shape.text)
                        .map(|(_, p)| p.to_vec())
                        .unwrap_or_default();
                    self.error(
                        Problem::ShapeArity {
                            shape: def.shape.text.clone(),
                            parameters,
                            found: args.len(),
                        }
                        .at(def.args_span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
            }
        }
        lowered
    }

    fn variable(
        &mut self,
        decl: &ast::Variable,
        term_sets: &HashMap<&str, LoweredTerms>,
    ) -> (Variable, Option<HashSet<String>>) {
        let min = self.number(&decl.min);
        let max = self.number(&decl.max);
        let midpoints = decl.midpoints.as_ref().and_then(|m| self.midpoints(m));
        let step = match midpoints {
            Some(cells) => Some((max - min) / cells as f64),
            None => decl.step.as_ref().map(|s| self.number(s)),
        };
        match (decl.role, &decl.step) {
            (ast::Role::Output, None) if decl.midpoints.is_some() => {}
            (ast::Role::Input, Some(s)) => self.error(
                Problem::StepOnInput {
                    name: decl.name.text.clone(),
                }
                .at(s.span),
            ),
            (ast::Role::Output, None) => self
                .gridless_outputs
                .push((self.poisoned_outputs.len(), decl.universe_span)),
            _ => {}
        }
        let (term_set, lowered) = match &decl.terms {
            ast::TermSource::Uses(set) => match term_sets.get(set.text.as_str()) {
                Some(lowered) => (Some(set.text.clone()), Some(lowered.clone())),
                None if self.is_broken("terms", &set.text) => (None, None),
                None => {
                    let mut known = term_sets.keys().map(|k| k.to_string()).collect::<Vec<_>>();
                    known.sort();
                    self.error(
                        Problem::UnknownTermSet {
                            name: set.text.clone(),
                            known,
                        }
                        .at(set.span),
                    );
                    (None, None)
                }
            },
            ast::TermSource::Inline(defs) => (None, Some(self.terms(defs))),
        };
        let (terms, poisoned) = match lowered {
            Some(l) if self.terms_total + l.terms.len() > MAX_TERMS => {
                self.error(
                    Problem::TooLarge {
                        what: "terms".into(),
                        limit: MAX_TERMS,
                    }
                    .at(decl.name.span),
                );
                (Vec::new(), None)
            }
            Some(l) => (l.terms, Some(l.poisoned)),
            None => (Vec::new(), None),
        };
        self.terms_total += terms.len();
        let variable = Variable {
            midpoints,
            name: decl.name.text.clone(),
            min,
            max,
            step: if decl.role == ast::Role::Output {
                step
            } else {
                None
            },
            term_set,
            terms,
            span: decl.name.span,
            universe_span: decl.universe_span,
            step_span: decl
                .step
                .as_ref()
                .or(decl.midpoints.as_ref())
                .map(|s| s.span)
                .unwrap_or(decl.universe_span),
        };
        (variable, poisoned)
    }

    /// The outputs' grids once the fusion is known: an aggregate fusion
    /// samples an output without `step` or `midpoints` at fuzzylite's default
    /// (none for a weighted output), records a written `midpoints N` as the
    /// file's resolution, and takes the hedged conclusions; any other fusion
    /// needs a grid and none of what only the aggregate fusion evaluates.
    fn aggregate_grids(&mut self, fusion: &mut Fusion, outputs: &mut [Variable]) {
        let gridless = std::mem::take(&mut self.gridless_outputs);
        let Fusion::Aggregate {
            outputs: settings,
            hedged_conclusions,
            ..
        } = fusion
        else {
            for (index, span) in gridless {
                self.error(
                    Problem::MissingStep {
                        name: outputs[index].name.clone(),
                    }
                    .at(span),
                );
            }
            for (construct, span) in std::mem::take(&mut self.aggregate_only) {
                self.error(Problem::NeedsAggregateFusion { construct }.at(span));
            }
            return;
        };
        *hedged_conclusions = std::mem::take(&mut self.hedged_conclusions);
        for (output, setting) in outputs.iter_mut().zip(settings.iter_mut()) {
            if output.midpoints.is_some() {
                setting.resolution = output.midpoints;
            }
        }
        for (index, _) in gridless {
            let (output, setting) = (&mut outputs[index], &settings[index]);
            if !setting.defuzzifier.is_weighted() {
                output.midpoints = Some(DEFAULT_MIDPOINTS);
                output.step = Some((output.max - output.min) / DEFAULT_MIDPOINTS as f64);
            }
        }
    }

    /// `midpoints N`: a whole number of cells from 1 to the grid limit.
    fn midpoints(&mut self, written: &ast::Number) -> Option<usize> {
        let n = self.number(written);
        let limit = crate::diagnostic::MAX_GRID_POINTS;
        if n.fract() == 0.0 && (1.0..=limit as f64).contains(&n) {
            return Some(n as usize);
        }
        if n.is_finite() {
            self.error(Problem::MidpointsNotACount { found: n, limit }.at(written.span));
        }
        None
    }

    fn behaviour(
        &mut self,
        b: &ast::Behaviour,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Behaviour {
        let mut threshold = 0.0;
        let mut threshold_span = b.name.span;
        let mut threshold_seen = false;
        let mut rules = Vec::new();
        let mut rule_spans: Vec<(String, crate::source::Span)> = Vec::new();
        let mut partial = false;
        let mut allow = Vec::new();
        let mut operators = Operators::default();
        let mut operators_seen = [false; 3];
        self.current_behaviour = b.name.text.clone();
        for statement in &b.statements {
            match statement {
                ast::BehaviourStatement::Operator {
                    kind,
                    operator,
                    span,
                } => self.operator(kind, operator, *span, &mut operators, &mut operators_seen),
                ast::BehaviourStatement::Partial { span } => {
                    if partial {
                        self.error(Problem::RepeatedSetting { setting: "partial" }.at(*span));
                    }
                    partial = true;
                }
                ast::BehaviourStatement::Allow { lints } => allow.extend(lint_names(lints)),
                ast::BehaviourStatement::Threshold { value, span } => {
                    if threshold_seen {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "threshold",
                            }
                            .at(*span),
                        );
                    }
                    threshold_seen = true;
                    threshold = self.number(value);
                    threshold_span = value.span;
                }
                ast::BehaviourStatement::Table(table) => {
                    self.table(table, inputs, outputs, &mut rules, &mut rule_spans);
                }
                ast::BehaviourStatement::Rule(rule) => {
                    let label = self.label(&rule.label, rule_spans.len());
                    self.current_rule = Some(format!("{label} of `{}`", self.current_behaviour));
                    if let Some(lowered) = self.rule_statement(rule, label.clone(), inputs, outputs)
                    {
                        for (consequent, hedge) in std::mem::take(&mut self.rule_hedges) {
                            self.hedged_conclusions.push(HedgedConclusion {
                                behaviour: self.behaviours_lowered,
                                rule: rules.len(),
                                consequent,
                                hedge,
                            });
                        }
                        rules.push(lowered);
                    }
                    self.rule_hedges.clear();
                    rule_spans.push((
                        label,
                        rule.label.as_ref().map(|l| l.span).unwrap_or(rule.span),
                    ));
                }
            }
        }
        self.current_rule = None;
        self.duplicate_labels(&rule_spans);
        Behaviour {
            name: b.name.text.clone(),
            threshold,
            operators,
            rules,
            partial,
            allow,
            span: b.name.span,
            threshold_span,
        }
    }

    /// `conjunction NAME` and its kin: sets one operator of the behaviour.
    fn operator(
        &mut self,
        kind: &ast::Name,
        operator: &ast::Name,
        span: crate::source::Span,
        operators: &mut Operators,
        seen: &mut [bool; 3],
    ) {
        let (slot, setting) = match kind.text.as_str() {
            "conjunction" => (0, "conjunction"),
            "disjunction" => (1, "disjunction"),
            _ => (2, "implication"),
        };
        if !self.first_setting(&mut seen[slot], setting, span) {
            return;
        }
        let name = operator.text.as_str();
        let known: Vec<&'static str> = if slot == 1 {
            SNorm::ALL.iter().map(|s| s.name()).collect()
        } else {
            TNorm::ALL.iter().map(|t| t.name()).collect()
        };
        let found = match slot {
            0 => TNorm::from_name(name).map(|t| operators.conjunction = t),
            1 => SNorm::from_name(name).map(|s| operators.disjunction = s),
            _ => TNorm::from_name(name).map(|t| operators.implication = t),
        };
        if found.is_none() {
            self.error(
                Problem::UnknownOperator {
                    setting,
                    name: name.to_string(),
                    known,
                }
                .at(operator.span),
            );
        }
    }

    /// A rule's label: as written, or `#N` for the N-th rule of the behaviour.
    fn label(&self, written: &Option<ast::Name>, position: usize) -> String {
        written
            .as_ref()
            .map(|l| l.text.clone())
            .unwrap_or_else(|| format!("#{}", position + 1))
    }

    fn duplicate_labels(&mut self, labels: &[(String, crate::source::Span)]) {
        let mut first: HashMap<&str, crate::source::Span> = HashMap::new();
        for (label, span) in labels {
            if let Some(earlier) = first.get(label.as_str()) {
                self.error(
                    Problem::Duplicate {
                        what: "rule label",
                        name: label.clone(),
                    }
                    .at(*span)
                    .with_note(*earlier, "first defined here"),
                );
            } else {
                first.insert(label, *span);
            }
        }
    }

    /// Resolves a table's columns: `Some(index)` per column that resolved.
    fn columns(
        &mut self,
        names: &[ast::Name],
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Vec<Option<usize>> {
        let (own, other, role_word, other_word) = match role {
            ast::Role::Input => (inputs, outputs, "input", "output"),
            ast::Role::Output => (outputs, inputs, "output", "input"),
        };
        let mut seen = HashSet::new();
        names
            .iter()
            .map(|name| {
                if !seen.insert(name.text.as_str()) {
                    self.error(
                        Problem::RepeatedColumn {
                            name: name.text.clone(),
                        }
                        .at(name.span),
                    );
                    return None;
                }
                if let Some(index) = own.iter().position(|v| v.name == name.text) {
                    return Some(index);
                }
                if self.is_broken("input", &name.text) || self.is_broken("output", &name.text) {
                    return None;
                }
                if other.iter().any(|v| v.name == name.text) {
                    self.error(
                        Problem::WrongRole {
                            name: name.text.clone(),
                            expected: role_word,
                            actual: other_word,
                        }
                        .at(name.span),
                    );
                } else {
                    self.error(
                        Problem::UnknownVariable {
                            name: name.text.clone(),
                            role: role_word,
                            // Variables already in this table are not what was meant.
                            known: own
                                .iter()
                                .filter(|v| !names.iter().any(|n| n.text == v.name))
                                .map(|v| v.name.clone())
                                .collect(),
                        }
                        .at(name.span),
                    );
                }
                None
            })
            .collect()
    }

    fn table(
        &mut self,
        table: &ast::Table,
        inputs: &[Variable],
        outputs: &[Variable],
        rules: &mut Vec<Rule>,
        labels: &mut Vec<(String, crate::source::Span)>,
    ) {
        let input_columns = self.columns(&table.inputs, ast::Role::Input, inputs, outputs);
        let output_columns = self.columns(&table.outputs, ast::Role::Output, inputs, outputs);
        for row in &table.rows {
            let label = self.label(&row.label, labels.len());
            self.current_rule = Some(format!("{label} of `{}`", self.current_behaviour));
            labels.push((
                label.clone(),
                row.label.as_ref().map(|l| l.span).unwrap_or(row.span),
            ));
            let mut ok = true;
            for (side, cells, columns, side_span) in [
                (
                    "condition",
                    &row.conditions,
                    &input_columns,
                    row.conditions_span,
                ),
                (
                    "conclusion",
                    &row.conclusions,
                    &output_columns,
                    row.conclusions_span,
                ),
            ] {
                if cells.len() != columns.len() {
                    self.error(
                        Problem::RowCells {
                            side,
                            expected: columns.len(),
                            found: cells.len(),
                        }
                        .at(side_span),
                    );
                    ok = false;
                }
            }
            if !ok {
                continue;
            }
            let mut conditions = Vec::new();
            for (cell, column) in row.conditions.iter().zip(&input_columns) {
                match (cell, column) {
                    (ast::Cell::Term(term), Some(input)) => {
                        match self.term_ref(term, *input, ast::Role::Input, inputs, outputs) {
                            Some(t) => conditions.push(Antecedent::Is {
                                input: *input,
                                term: t,
                            }),
                            None => ok = false,
                        }
                    }
                    (ast::Cell::Term(_), None) => ok = false,
                    (ast::Cell::DontCare(_), _) => {}
                }
            }
            let mut consequents = Vec::new();
            for (cell, column) in row.conclusions.iter().zip(&output_columns) {
                match (cell, column) {
                    (ast::Cell::Term(term), Some(output)) => {
                        // A conclusion that does not resolve is dropped but
                        // the rule is kept: the file has an error and is never
                        // compiled for use, but the linter still sees the rule.
                        if let Some(t) =
                            self.term_ref(term, *output, ast::Role::Output, inputs, outputs)
                        {
                            consequents.push(Consequent {
                                output: *output,
                                term: t,
                            });
                        }
                    }
                    (ast::Cell::Term(_), None) | (ast::Cell::DontCare(_), _) => {}
                }
            }
            if ok {
                rules.push(Rule {
                    label,
                    antecedent: Antecedent::And(conditions),
                    consequents,
                    weight: 1.0,
                    allow: lint_names(&row.allow),
                    span: row.span,
                    weight_span: row.span,
                });
            }
        }
    }

    /// Resolves `term` as a term of variable `index` of the given role.
    fn term_ref(
        &mut self,
        term: &ast::Name,
        index: usize,
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<usize> {
        let (variable, poisoned) = match role {
            ast::Role::Input => (&inputs[index], &self.poisoned_inputs[index]),
            ast::Role::Output => (&outputs[index], &self.poisoned_outputs[index]),
        };
        if let Some(t) = variable.term_index(&term.text) {
            return Some(t);
        }
        match poisoned {
            // The variable's terms already failed to lower: stay quiet.
            None => return None,
            Some(names) if names.contains(&term.text) => return None,
            Some(_) => {}
        }
        // Only a variable of the same role is a plausible owner: a term of
        // another input in a condition suggests a misplaced column, while an
        // input's term in a conclusion is just an unknown term.
        let same_role = match role {
            ast::Role::Input => inputs,
            ast::Role::Output => outputs,
        };
        let owner = same_role
            .iter()
            .find(|v| v.name != variable.name && v.term_index(&term.text).is_some());
        let near_miss =
            crate::suggest::closest(&term.text, variable.terms.iter().map(|t| t.name.as_str()));
        let problem = match owner {
            Some(owner) if near_miss.is_none() => Problem::TermOfOtherVariable {
                term: term.text.clone(),
                variable: variable.name.clone(),
                owner: owner.name.clone(),
                rule: self.current_rule.clone(),
            },
            _ => Problem::UnknownTerm {
                term: term.text.clone(),
                variable: variable.name.clone(),
                known: variable.terms.iter().map(|t| t.name.clone()).collect(),
                rule: self.current_rule.clone(),
            },
        };
        self.error(problem.at(term.span));
        None
    }

    fn variable_ref(
        &mut self,
        name: &ast::Name,
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<usize> {
        self.columns(std::slice::from_ref(name), role, inputs, outputs)[0]
    }

    fn rule_statement(
        &mut self,
        rule: &ast::RuleStatement,
        label: String,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<Rule> {
        let antecedent = self.expr(&rule.antecedent, inputs, outputs);
        let mut consequents = Vec::new();
        let mut ok = antecedent.is_some();
        let mut seen = HashSet::new();
        for conclusion in &rule.consequents {
            let (variable, term) = (&conclusion.variable, &conclusion.term);
            // Written left to right, applied right to left.
            for hedge in conclusion.hedges.iter().rev() {
                self.aggregate_only
                    .push(("a hedged conclusion", hedge.span));
                match Hedge::from_name(&hedge.text) {
                    Some(h) => self.rule_hedges.push((consequents.len(), h)),
                    None => self.error(
                        Problem::UnsupportedConclusionHedge {
                            hedge: hedge.text.clone(),
                        }
                        .at(hedge.span),
                    ),
                }
            }
            let Some(output) = self.variable_ref(variable, ast::Role::Output, inputs, outputs)
            else {
                ok = false;
                continue;
            };
            if !seen.insert(output) {
                self.error(
                    Problem::RepeatedColumn {
                        name: variable.text.clone(),
                    }
                    .at(variable.span),
                );
                ok = false;
                continue;
            }
            match self.term_ref(term, output, ast::Role::Output, inputs, outputs) {
                Some(t) => consequents.push(Consequent { output, term: t }),
                None => ok = false,
            }
        }
        let weight = rule.weight.as_ref().map(|w| self.number(w)).unwrap_or(1.0);
        ok.then(|| Rule {
            label,
            antecedent: antecedent.expect("checked above"),
            consequents,
            weight,
            allow: lint_names(&rule.allow),
            span: rule.span,
            weight_span: rule.weight.as_ref().map(|w| w.span).unwrap_or(rule.span),
        })
    }

    fn expr(
        &mut self,
        expr: &ast::Expr,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<Antecedent> {
        match expr {
            ast::Expr::Is {
                variable,
                hedges,
                term,
            } => {
                // An output in a condition reads the degree its term has so
                // far (fuzzylite's chained engines; the aggregate fusion only).
                let test = match outputs.iter().position(|o| o.name == variable.text) {
                    Some(output) if !inputs.iter().any(|i| i.name == variable.text) => {
                        self.aggregate_only
                            .push(("an output variable in a condition", variable.span));
                        let term =
                            self.term_ref(term, output, ast::Role::Output, inputs, outputs)?;
                        Antecedent::OutputIs { output, term }
                    }
                    _ => {
                        let input =
                            self.variable_ref(variable, ast::Role::Input, inputs, outputs)?;
                        let term = self.term_ref(term, input, ast::Role::Input, inputs, outputs)?;
                        Antecedent::Is { input, term }
                    }
                };
                // The hedge nearest the term applies first.
                Some(hedges.iter().rev().fold(test, |inner, hedge| {
                    match hedge.text.as_str() {
                        "not" => Antecedent::Not(Box::new(inner)),
                        // `any` is true whatever the input: an empty conjunction.
                        "any" => Antecedent::And(Vec::new()),
                        // The grammar admits no other word here.
                        word => match Hedge::from_name(word) {
                            Some(h) => Antecedent::Hedged(h, Box::new(inner)),
                            None => inner,
                        },
                    }
                }))
            }
            ast::Expr::Not(inner) => Some(Antecedent::Not(Box::new(
                self.expr(inner, inputs, outputs)?,
            ))),
            ast::Expr::And(parts) | ast::Expr::Or(parts) => {
                // Lower every part so that every error is reported, then combine.
                let lowered: Vec<Option<Antecedent>> = parts
                    .iter()
                    .map(|p| self.expr(p, inputs, outputs))
                    .collect();
                let parts: Option<Vec<Antecedent>> = lowered.into_iter().collect();
                let parts = parts?;
                Some(if matches!(expr, ast::Expr::And(_)) {
                    Antecedent::And(parts)
                } else {
                    Antecedent::Or(parts)
                })
            }
        }
    }

    fn fusion(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Fusion {
        match Strategy::from_name(&fusion.strategy.text) {
            Some(Strategy::Lexicographic) => self.lexicographic(fusion, behaviours, outputs, true),
            Some(Strategy::Blend) => self.blend(fusion, behaviours, inputs, outputs),
            Some(Strategy::Aggregate) => self.aggregate(fusion, behaviours, outputs),
            None => {
                self.error(
                    Problem::UnknownStrategy {
                        name: fusion.strategy.text.clone(),
                    }
                    .at(fusion.strategy.span),
                );
                // Lowered as lexicographic so that its names are still checked;
                // nothing a strategy would require or refuse is reported on top
                // (one error, no cascade).
                self.lexicographic(fusion, behaviours, outputs, false)
            }
        }
    }

    /// A statement that does not belong to `strategy`, reported when `report`.
    fn not_in_strategy(
        &mut self,
        statement: &ast::FusionStatement,
        strategy: Strategy,
        report: bool,
    ) {
        if report {
            self.error(
                Problem::NotInStrategy {
                    statement: statement.keyword(),
                    strategy,
                }
                .at(statement.span()),
            );
        }
    }

    fn lexicographic(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        outputs: &[Variable],
        known_strategy: bool,
    ) -> Fusion {
        let mut priority: Option<Vec<usize>> = None;
        let mut tolerance = 0.0;
        let mut tolerance_span = fusion.strategy.span;
        let mut tolerance_seen = false;
        let mut tiebreaks: Vec<Option<TieBreak>> = vec![None; outputs.len()];
        let mut tiebreak_seen: Vec<bool> = vec![false; outputs.len()];
        for statement in &fusion.statements {
            match statement {
                ast::FusionStatement::Priority { order, span } => {
                    if priority.is_some() {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "priority",
                            }
                            .at(*span),
                        );
                        continue;
                    }
                    priority = Some(self.priority(order, *span, behaviours));
                }
                ast::FusionStatement::Tolerance {
                    output: Some(_),
                    span,
                    ..
                } => {
                    if known_strategy {
                        self.error(
                            Problem::NotInStrategy {
                                statement: "tolerance OUTPUT",
                                strategy: Strategy::Lexicographic,
                            }
                            .at(*span),
                        );
                    }
                }
                ast::FusionStatement::Tolerance { value, span, .. } => {
                    if tolerance_seen {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "tolerance",
                            }
                            .at(*span),
                        );
                    }
                    tolerance_seen = true;
                    tolerance = self.number(value);
                    tolerance_span = value.span;
                }
                ast::FusionStatement::Tiebreak { output, rule, span } => {
                    let Some(index) = self.named_output(outputs, output) else {
                        continue;
                    };
                    if !self.first_setting(&mut tiebreak_seen[index], "tiebreak", *span) {
                        continue;
                    }
                    match TieBreak::from_name(&rule.text) {
                        Some(t) => tiebreaks[index] = Some(t),
                        None => self.error(
                            Problem::UnknownTiebreak {
                                name: rule.text.clone(),
                            }
                            .at(rule.span),
                        ),
                    }
                }
                other => self.not_in_strategy(other, Strategy::Lexicographic, known_strategy),
            }
        }
        let priority = priority.unwrap_or_else(|| {
            if known_strategy && !behaviours.is_empty() {
                self.error(Problem::MissingPriority.at(fusion.strategy.span));
            }
            (0..behaviours.len()).collect()
        });
        for (index, output) in outputs.iter().enumerate() {
            if known_strategy && !tiebreak_seen[index] {
                self.error(
                    Problem::MissingTiebreak {
                        output: output.name.clone(),
                    }
                    .at(fusion.strategy.span),
                );
            }
        }
        Fusion::Lexicographic {
            priority,
            tolerance,
            tiebreaks: tiebreaks
                .into_iter()
                .map(|t| t.unwrap_or(TieBreak::Largest))
                .collect(),
            tolerance_span,
        }
    }

    fn blend(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Fusion {
        let mut contexts: Vec<Context> = Vec::new();
        let mut combine = None;
        let mut defuzzifiers: Vec<Option<Defuzzifier>> = vec![None; outputs.len()];
        let mut defuzzify_seen = vec![false; outputs.len()];
        let mut context_seen: HashSet<&str> = HashSet::new();
        for statement in &fusion.statements {
            match statement {
                ast::FusionStatement::Context {
                    behaviour,
                    condition,
                    span,
                } => {
                    let index = behaviours.iter().position(|b| b.name == behaviour.text);
                    if !context_seen.insert(&behaviour.text) {
                        self.error(Problem::RepeatedSetting { setting: "context" }.at(*span));
                        continue;
                    }
                    self.current_rule = None;
                    let condition = self.expr(condition, inputs, outputs);
                    let Some(index) = index else {
                        if !self.is_broken("behaviour", &behaviour.text) {
                            self.error(
                                Problem::UnknownBehaviour {
                                    name: behaviour.text.clone(),
                                    known: behaviours.iter().map(|b| b.name.clone()).collect(),
                                }
                                .at(behaviour.span),
                            );
                        }
                        continue;
                    };
                    if let Some(condition) = condition {
                        contexts.push(Context {
                            behaviour: index,
                            condition,
                            span: *span,
                        });
                    }
                }
                ast::FusionStatement::Combine { mode, span } => {
                    if combine.is_some() {
                        self.error(Problem::RepeatedSetting { setting: "combine" }.at(*span));
                        continue;
                    }
                    combine = Some(Combine::from_name(&mode.text).unwrap_or_else(|| {
                        self.error(
                            Problem::UnknownCombine {
                                name: mode.text.clone(),
                            }
                            .at(mode.span),
                        );
                        Combine::default()
                    }));
                }
                ast::FusionStatement::Defuzzify {
                    output,
                    method,
                    span,
                } => {
                    let Some(index) = self.named_output(outputs, output) else {
                        continue;
                    };
                    if !self.first_setting(&mut defuzzify_seen[index], "defuzzify", *span) {
                        continue;
                    }
                    // The blend's defuzzifiers sample a set: not the weighted ones.
                    let blend_defuzzifier =
                        Defuzzifier::from_name(&method.text).filter(|d| !d.is_weighted());
                    match blend_defuzzifier {
                        Some(d) => defuzzifiers[index] = Some(d),
                        None => self.error(
                            Problem::UnknownDefuzzifier {
                                name: method.text.clone(),
                                weighted: false,
                            }
                            .at(method.span),
                        ),
                    }
                }
                other => self.not_in_strategy(other, Strategy::Blend, true),
            }
        }
        Fusion::Blend {
            behaviours: (0..behaviours.len()).collect(),
            contexts,
            combine: combine.unwrap_or_default(),
            defuzzifiers: defuzzifiers
                .into_iter()
                .map(Option::unwrap_or_default)
                .collect(),
        }
    }

    fn aggregate(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        outputs: &[Variable],
    ) -> Fusion {
        let mut settings = vec![AggregateOutput::default(); outputs.len()];
        // Per output: aggregation, defuzzify, default, lock previous, lock range.
        let mut seen = vec![[false; 8]; outputs.len()];
        for statement in &fusion.statements {
            let (output, slot, setting) = match statement {
                ast::FusionStatement::Aggregation { output, .. } => (output, 0, "aggregation"),
                ast::FusionStatement::Defuzzify { output, .. } => (output, 1, "defuzzify"),
                ast::FusionStatement::Default { output, .. } => (output, 2, "default"),
                ast::FusionStatement::Weighted { output, .. } => (output, 5, "weighted"),
                ast::FusionStatement::Activation { output, .. } => (output, 6, "activation"),
                ast::FusionStatement::Tolerance {
                    output: Some(output),
                    ..
                } => (output, 7, "tolerance"),
                ast::FusionStatement::Lock { output, what, .. } => match what.text.as_str() {
                    "previous" => (output, 3, "lock previous"),
                    "range" => (output, 4, "lock range"),
                    _ => {
                        self.error(
                            Problem::UnknownLock {
                                name: what.text.clone(),
                            }
                            .at(what.span),
                        );
                        continue;
                    }
                },
                other => {
                    self.not_in_strategy(other, Strategy::Aggregate, true);
                    continue;
                }
            };
            let Some(index) = self.named_output(outputs, output) else {
                continue;
            };
            if !self.first_setting(&mut seen[index][slot], setting, statement.span()) {
                continue;
            }
            let out = &mut settings[index];
            match statement {
                ast::FusionStatement::Aggregation { norm, .. } => {
                    match SNorm::from_name(&norm.text) {
                        Some(s) => out.aggregation = s,
                        None => self.error(
                            Problem::UnknownOperator {
                                setting: "aggregation",
                                name: norm.text.clone(),
                                known: SNorm::ALL.iter().map(|s| s.name()).collect(),
                            }
                            .at(norm.span),
                        ),
                    }
                }
                ast::FusionStatement::Defuzzify { method, .. } => {
                    match Defuzzifier::from_name(&method.text) {
                        Some(d) => out.defuzzifier = d,
                        None => self.error(
                            Problem::UnknownDefuzzifier {
                                name: method.text.clone(),
                                weighted: true,
                            }
                            .at(method.span),
                        ),
                    }
                }
                ast::FusionStatement::Default { value, .. } => {
                    out.default = Some(self.number(value))
                }
                ast::FusionStatement::Weighted { kind, .. } => {
                    match WeightedType::from_name(&kind.text) {
                        Some(w) => out.weighted = w,
                        None => self.error(
                            Problem::UnknownWeightedType {
                                name: kind.text.clone(),
                            }
                            .at(kind.span),
                        ),
                    }
                }
                ast::FusionStatement::Activation { value, .. } => {
                    out.activation_threshold = Some(self.number(value))
                }
                ast::FusionStatement::Tolerance { value, .. } => out.tolerance = self.number(value),
                _ if slot == 3 => out.lock_previous = true,
                _ => out.lock_range = true,
            }
        }
        Fusion::Aggregate {
            behaviours: (0..behaviours.len()).collect(),
            outputs: settings,
            hedged_conclusions: Vec::new(),
        }
    }

    fn priority(
        &mut self,
        order: &[ast::Name],
        span: crate::source::Span,
        behaviours: &[Behaviour],
    ) -> Vec<usize> {
        let mut seen = Seen::new("priority entry");
        let mut ranked = Vec::new();
        let index: HashMap<&str, usize> = behaviours
            .iter()
            .enumerate()
            .map(|(i, b)| (b.name.as_str(), i))
            .collect();
        for name in order {
            if !seen.insert(name, &mut self.diagnostics) {
                continue;
            }
            match index.get(name.text.as_str()).copied() {
                Some(index) => ranked.push(index),
                None if self.is_broken("behaviour", &name.text) => {}
                None => self.error(
                    Problem::UnknownBehaviour {
                        name: name.text.clone(),
                        known: behaviours.iter().map(|b| b.name.clone()).collect(),
                    }
                    .at(name.span),
                ),
            }
        }
        let ranked_set: HashSet<usize> = ranked.iter().copied().collect();
        let named: HashSet<&str> = order.iter().map(|n| n.text.as_str()).collect();
        for (index, behaviour) in behaviours.iter().enumerate() {
            if !ranked_set.contains(&index) && !named.contains(behaviour.name.as_str()) {
                self.error(
                    Problem::MissingFromPriority {
                        behaviour: behaviour.name.clone(),
                    }
                    .at(span),
                );
            }
        }
        ranked
    }
}

fn lint_names(names: &[ast::Name]) -> Vec<LintName> {
    names
        .iter()
        .map(|n| LintName {
            name: n.text.clone(),
            span: n.span,
        })
        .collect()
}
