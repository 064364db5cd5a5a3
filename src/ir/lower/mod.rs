//! Syntax tree -> IR: resolves every name, reports what does not resolve, and
//! keeps going so that every such error of a file comes out in one run.
//!
//! Something that failed to lower (a term with an unknown shape, a variable
//! whose term set is unknown) is remembered as "poisoned": later references to
//! it are skipped silently instead of producing a cascade of follow-on errors.
//!
//! One file per stage: `parameters` (numbers and `param`s), `variables`
//! (terms and variables), `rules` (behaviours, tables, expressions),
//! `fusion` (the fusion blocks); this file holds the state and the items.

mod formula;
mod fusion;
mod parameters;
mod rules;
mod variables;

use super::*;
use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::{Strategy, Vocabulary};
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
    /// The variable names formulas read so far, checked once every variable is known.
    formula_names: Vec<ast::Name>,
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

    /// `first_setting` for settings kept in a set: false after reporting
    /// `setting` as repeated when `key` was seen before.
    fn first_in<K: std::hash::Hash + Eq>(
        &mut self,
        seen: &mut HashSet<K>,
        key: K,
        setting: &'static str,
        span: Span,
    ) -> bool {
        let mut repeated = !seen.insert(key);
        self.first_setting(&mut repeated, setting, span)
    }

    /// The value of `V`'s vocabulary that `name` names, or `unknown()`
    /// reported at the name: the one way a word of the language is looked up.
    fn known<V: Vocabulary>(
        &mut self,
        name: &ast::Name,
        unknown: impl FnOnce() -> Problem,
    ) -> Option<V> {
        self.known_where(name, |_: &V| true, unknown)
    }

    /// `known`, accepting only the values `accepted` allows here.
    fn known_where<V: Vocabulary>(
        &mut self,
        name: &ast::Name,
        accepted: impl Fn(&V) -> bool,
        unknown: impl FnOnce() -> Problem,
    ) -> Option<V> {
        let found = V::from_name(&name.text).filter(accepted);
        if found.is_none() {
            self.error(unknown().at(name.span));
        }
        found
    }

    /// The output a per-output fusion setting names, if it is known and the
    /// setting is its first of this kind (else reported, `None`).
    fn first_output_setting(
        &mut self,
        outputs: &[Variable],
        output: &ast::Name,
        seen: &mut [bool],
        setting: &'static str,
        span: Span,
    ) -> Option<usize> {
        let index = self.named_output(outputs, output)?;
        self.first_setting(&mut seen[index], setting, span)
            .then_some(index)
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

        self.resolve_formulas(&mut inputs, &mut outputs);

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
