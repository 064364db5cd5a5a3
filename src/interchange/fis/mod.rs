//! MATLAB's Fuzzy Logic Toolbox FIS files (`[System]`, `[InputN]`,
//! `[OutputN]` and `[Rules]` sections of `key=value` lines) into the IR.
//!
//! A Mamdani FIS becomes one behaviour (its rule base) under the aggregate
//! fusion, with MATLAB's evaluation: each output set sampled at 101 points
//! from the range's minimum to its maximum, both included (evalfis's
//! `NumSamplePoints`), and the middle of the range when no rule fires. Every
//! construct outside that subset is an error at its place; all of a file's
//! errors come out in one run.
//!
//! A Takagi-Sugeno FIS (`Type='sugeno'`) is the same rule base with
//! `constant` and `linear` outputs (`shapes`, placed by `sugeno`) under
//! bbfm's weighted defuzzifiers, without samples (`output`). MATLAB's
//! Sugeno output is `sum_i w_i z_i / sum_i w_i` (`wtaver`) or
//! `sum_i w_i z_i` (`wtsum`) over the rules i, w_i the rule's firing
//! strength times its weight and z_i its output function at the inputs;
//! ImpMethod and AggMethod play no part. bbfm's weighted defuzzifiers
//! (fuzzylite 8's) first fold the degrees of the rules concluding on a term
//! with the aggregation and then sum over the terms: with UnboundedSum the
//! fold is the plain sum of the rules' w_i, and since z depends only on the
//! term, `sum_t (sum_{i->t} w_i) z_t` is MATLAB's `sum_i w_i z_i`. Nothing
//! fired (every w_i 0) makes both 0/0, NaN, so the default is taken: the
//! middle of the range, as evalfis gives.

// A line fails with one diagnostic at most, rarely: not worth boxing.
#![allow(clippy::result_large_err)]

mod methods;
mod output;
mod rules;
mod shapes;
mod sugeno;
mod text;
mod variable;

use crate::diagnostic::{Diagnostic, Problem, Severity};
use crate::interchange::build;
use crate::ir::{Controller, HedgedConclusion, Operators, Variable};
use crate::source::Span;
use text::{Header, Piece, Section};

/// MATLAB evaluates an output set at this many evenly spaced points, both
/// ends of the range included (evalfis's `NumSamplePoints` default).
pub const SAMPLE_POINTS: usize = 101;

/// What `Type=` says the file is. The types MATLAB has follow MATLAB's
/// evaluation; the two only fuzzylite writes follow fuzzylite's FIS reader
/// (no default value, its resolution).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Mamdani,
    /// Takagi-Sugeno: `constant` and `linear` outputs, `wtaver` or `wtsum`.
    Sugeno,
    /// fuzzylite's Tsukamoto: monotonic output terms, `wtaver` or `wtsum`.
    Tsukamoto,
    /// fuzzylite's hybrid: Mamdani outputs beside Takagi-Sugeno ones (every
    /// term `constant` or `linear`), one `DefuzzMethod` for all (the first
    /// output's): a Takagi-Sugeno output takes the weighted average.
    Hybrid,
}

impl Kind {
    /// Whether `output` is defuzzified by weighting its terms.
    fn weighted(self, output: &Variable) -> bool {
        match self {
            Kind::Mamdani => false,
            Kind::Sugeno | Kind::Tsukamoto => true,
            Kind::Hybrid => output.terms.iter().all(|t| {
                matches!(
                    t.shape,
                    crate::membership::Shape::Constant { .. }
                        | crate::membership::Shape::Linear { .. }
                )
            }),
        }
    }

    /// Whether the type is one only fuzzylite writes.
    fn fuzzylites(self) -> bool {
        matches!(self, Kind::Tsukamoto | Kind::Hybrid)
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Mamdani => "Mamdani",
            Kind::Sugeno => "Takagi-Sugeno",
            Kind::Tsukamoto => "Tsukamoto",
            Kind::Hybrid => "hybrid",
        }
    }
}

/// `[System]` as written; resolved once every section is read, because the
/// defuzzification depends on the output ranges.
#[derive(Default)]
struct System<'a> {
    title: Option<Piece<'a>>,
    kind: Option<Piece<'a>>,
    and: Option<Piece<'a>>,
    or: Option<Piece<'a>>,
    imp: Option<Piece<'a>>,
    agg: Option<Piece<'a>>,
    defuzz: Option<Piece<'a>>,
    num_inputs: Option<Piece<'a>>,
    num_outputs: Option<Piece<'a>>,
    num_rules: Option<Piece<'a>>,
}

/// An `[InputN]` or `[OutputN]` section while it is read.
struct Declared<'a> {
    variable: Variable,
    title: Piece<'a>,
    named: bool,
    ranged: bool,
    num_mfs: Option<Piece<'a>>,
    /// Each MF's kind as written (`trimf`), or the whole value if unreadable.
    kinds: Vec<Piece<'a>>,
}

#[derive(Default)]
struct Importer<'a> {
    system: System<'a>,
    inputs: Vec<Declared<'a>>,
    outputs: Vec<Declared<'a>>,
    rules_title: Option<Piece<'a>>,
    rules: Vec<Piece<'a>>,
    diagnostics: Vec<Diagnostic>,
}

/// Reads a FIS file: the IR it could build and every problem found.
pub fn import(text: &str) -> (Controller, Vec<Diagnostic>) {
    let (sections, diagnostics) = text::sections(text);
    let mut importer = Importer {
        diagnostics,
        ..Importer::default()
    };
    for section in sections {
        match section.header {
            Header::System => importer.system(section),
            Header::Input(number) => importer.variable(section, false, number),
            Header::Output(number) => importer.variable(section, true, number),
            Header::Rules => importer.rule_lines(section),
        }
    }
    importer.finish()
}

/// Stores a `[System]` value, reporting a repeated key.
fn set<'a>(
    slot: &mut Option<Piece<'a>>,
    key: Piece,
    value: Piece<'a>,
    errors: &mut Vec<Diagnostic>,
) {
    if slot.is_some() {
        errors.push(duplicate(format!("the key `{}`", key.text), key.span));
    }
    *slot = Some(value);
}

fn duplicate(what: String, span: Span) -> Diagnostic {
    Problem::FisDuplicate { what }.at(span)
}

fn unsupported(construct: String, span: Span) -> Diagnostic {
    Problem::FisUnsupported { construct }.at(span)
}

/// A count such as `NumMFs=3`.
fn count(value: Piece) -> Result<usize, Diagnostic> {
    match text::number(value) {
        Ok(n) if n >= 0.0 && n.fract() == 0.0 && n <= 1e9 => Ok(n as usize),
        _ => Err(value.expected("a whole number")),
    }
}

impl<'a> Importer<'a> {
    fn system(&mut self, section: Section<'a>) {
        if self.system.title.is_some() {
            let what = "the section `[System]`".to_string();
            return self.diagnostics.push(duplicate(what, section.title.span));
        }
        self.system.title = Some(section.title);
        for line in section.lines {
            let (key, value) = match text::key_value(line) {
                Ok(pair) => pair,
                Err(e) => {
                    self.diagnostics.push(e);
                    continue;
                }
            };
            let system = &mut self.system;
            let slot = match key.text {
                // The name and the format version change nothing.
                "Name" | "Version" => continue,
                "Type" => &mut system.kind,
                "AndMethod" => &mut system.and,
                "OrMethod" => &mut system.or,
                "ImpMethod" => &mut system.imp,
                "AggMethod" => &mut system.agg,
                "DefuzzMethod" => &mut system.defuzz,
                "NumInputs" => &mut system.num_inputs,
                "NumOutputs" => &mut system.num_outputs,
                "NumRules" => &mut system.num_rules,
                other => {
                    let construct = format!("the key `{other}` in `[System]`");
                    self.diagnostics.push(unsupported(construct, key.span));
                    continue;
                }
            };
            set(slot, key, value, &mut self.diagnostics);
        }
    }

    fn rule_lines(&mut self, section: Section<'a>) {
        if self.rules_title.is_some() {
            let what = "the section `[Rules]`".to_string();
            return self.diagnostics.push(duplicate(what, section.title.span));
        }
        self.rules_title = Some(section.title);
        self.rules = section.lines;
    }

    fn finish(mut self) -> (Controller, Vec<Diagnostic>) {
        let kind = self.kind();
        self.counts();
        let operators = self.operators();
        let defuzzifier = self.system.defuzz;
        let mut inputs = Vec::new();
        for mut declared in std::mem::take(&mut self.inputs) {
            self.place_terms(kind, &mut declared, false, 0);
            inputs.push(self.resolve(declared));
        }
        let mut outputs = Vec::new();
        for mut declared in std::mem::take(&mut self.outputs) {
            self.place_terms(kind, &mut declared, true, inputs.len());
            let mut output = self.resolve(declared);
            // A weighted output has no set to sample (see the module notes).
            if !kind.weighted(&output) {
                if kind.fuzzylites() {
                    sample_like_fuzzylite(&mut output);
                } else {
                    self.sample_like_matlab(&mut output);
                }
            }
            outputs.push(output);
        }
        self.distinct_names(&inputs, &outputs);
        let settings = self.outputs_settings(kind, defuzzifier, &outputs);
        let variables = rules::Variables {
            inputs: &inputs,
            outputs: &outputs,
        };
        let (mut rules, mut hedged) = (Vec::new(), Vec::new());
        for line in &self.rules {
            match rules::parse(*line, &variables) {
                Ok(parsed) => {
                    for (consequent, hedges) in parsed.conclusion_hedges.iter().enumerate() {
                        hedged.extend(hedges.iter().map(|&hedge| HedgedConclusion {
                            behaviour: 0,
                            rule: rules.len(),
                            consequent,
                            hedge,
                        }));
                    }
                    let label = format!("#{}", rules.len() + 1);
                    rules.push(parsed.rule.labelled(label, line.span));
                }
                Err(errors) => self.diagnostics.extend(errors),
            }
        }
        let span = self.rules_title.map(|t| t.span).unwrap_or_default();
        let behaviour = build::behaviour("rules".into(), operators, rules, span);
        let unknown = build::unknown_formula_names(&inputs, &outputs);
        self.diagnostics.extend(unknown);
        let controller = build::controller(inputs, outputs, vec![behaviour], settings, hedged);
        (controller, self.diagnostics)
    }

    fn kind(&mut self) -> Kind {
        let Some(title) = self.system.title else {
            self.diagnostics.push(
                Problem::FisMissing {
                    what: "`[System]` section".into(),
                    place: "the file".into(),
                }
                .at(Span::new(0, 0)),
            );
            return Kind::Mamdani;
        };
        let Some(value) = self.system.kind else {
            self.diagnostics.push(missing("`Type`", title));
            return Kind::Mamdani;
        };
        match text::name(value) {
            Ok(name) if name.text == "mamdani" => Kind::Mamdani,
            Ok(name) if name.text == "sugeno" => Kind::Sugeno,
            Ok(name) if name.text == "tsukamoto" => Kind::Tsukamoto,
            Ok(name) if name.text == "hybrid" => Kind::Hybrid,
            Ok(name) => {
                let construct = format!("the FIS type `{}`", name.text);
                self.diagnostics.push(unsupported(construct, name.span));
                Kind::Mamdani
            }
            Err(e) => {
                self.diagnostics.push(e);
                Kind::Mamdani
            }
        }
    }

    /// `NumInputs`, `NumOutputs`, `NumRules` and each `NumMFs` against what follows.
    fn counts(&mut self) {
        let declared = [
            (
                self.system.num_inputs,
                self.inputs.len(),
                "`[Input]` sections",
            ),
            (
                self.system.num_outputs,
                self.outputs.len(),
                "`[Output]` sections",
            ),
        ];
        self.rule_count();
        let variables = self.inputs.iter().chain(&self.outputs);
        let mfs = variables.map(|d| {
            let what = "membership functions";
            (d.num_mfs, d.variable.terms.len(), what)
        });
        let mut errors = Vec::new();
        for (value, found, what) in declared.into_iter().chain(mfs) {
            let Some(value) = value else { continue };
            match count(value) {
                Ok(expected) if expected != found => errors.push(
                    Problem::FisCount {
                        what: what.into(),
                        expected,
                        found,
                    }
                    .at(value.span),
                ),
                Ok(_) => {}
                Err(e) => errors.push(e),
            }
        }
        self.diagnostics.extend(errors);
    }

    /// MATLAB's readfis reads every line of `[Rules]`, whatever `NumRules`
    /// says (fuzzylite ignores it too); a count that disagrees is a warning.
    fn rule_count(&mut self) {
        let Some(value) = self.system.num_rules else {
            return;
        };
        let listed = self.rules.len();
        match count(value) {
            Ok(declared) if declared != listed => {
                let mut warning = Problem::FisIrregular {
                    construct: format!(
                        "`NumRules={declared}`, but `[Rules]` lists {listed} rule{}",
                        if listed == 1 { "" } else { "s" }
                    ),
                    tool: "MATLAB's readfis does".into(),
                    reading: format!(
                        "readfis reads every rule line and ignores NumRules: bbfm reads the {listed} listed; write `NumRules={listed}`"
                    ),
                }
                .at(value.span);
                warning.severity = Severity::Warning;
                self.diagnostics.push(warning);
            }
            Ok(_) => {}
            Err(e) => self.diagnostics.push(e),
        }
    }

    /// The rule base's operators; a method left out is MATLAB's default.
    fn operators(&mut self) -> Operators {
        let mut operators = Operators::default();
        let methods = [
            (self.system.and, "AndMethod"),
            (self.system.or, "OrMethod"),
            (self.system.imp, "ImpMethod"),
        ];
        for (value, key) in methods {
            let Some(value) = value else { continue };
            let name = match text::name(value) {
                // fuzzylite writes `''` for a norm the engine lacks: the default.
                Ok(name) if name.text.is_empty() => continue,
                Ok(name) => name,
                Err(e) => {
                    self.diagnostics.push(e);
                    continue;
                }
            };
            let known = match key {
                "AndMethod" => methods::tnorm(name.text).map(|t| operators.conjunction = t),
                "OrMethod" => methods::or_method(name.text).map(|s| operators.disjunction = s),
                _ => methods::tnorm(name.text).map(|t| operators.implication = t),
            };
            if known.is_none() {
                self.diagnostics.push(custom(key, name));
            }
        }
        operators
    }

    /// A variable with its name and range checked.
    fn resolve(&mut self, declared: Declared<'a>) -> Variable {
        if !declared.named {
            self.diagnostics.push(missing("`Name`", declared.title));
        }
        if !declared.ranged {
            self.diagnostics.push(missing("`Range`", declared.title));
        }
        declared.variable
    }

    fn distinct_names(&mut self, inputs: &[Variable], outputs: &[Variable]) {
        let all: Vec<&Variable> = inputs.iter().chain(outputs).collect();
        for (i, variable) in all.iter().enumerate() {
            if all[..i].iter().any(|v| v.name == variable.name) {
                let what = format!("the variable name `{}`", variable.name);
                self.diagnostics.push(duplicate(what, variable.span));
            }
        }
    }
}

/// fuzzylite's sampling of an output (FLL's default resolution, as an
/// imported FLL engine has it), for the types only fuzzylite writes.
fn sample_like_fuzzylite(output: &mut Variable) {
    let cells = crate::interchange::fll::DEFAULT_RESOLUTION;
    output.midpoints = Some(cells);
    output.step = Some((output.max - output.min) / cells as f64);
}

fn missing(what: &str, title: Piece) -> Diagnostic {
    Problem::FisMissing {
        what: what.into(),
        place: format!("`{}`", title.text),
    }
    .at(title.span)
}

fn custom(key: &str, name: Piece) -> Diagnostic {
    unsupported(
        format!(
            "the {key} `{}` (neither one of MATLAB's built-in methods nor one of fuzzylite's)",
            name.text
        ),
        name.span,
    )
}

#[cfg(test)]
mod tests;
