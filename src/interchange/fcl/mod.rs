//! IEC 61131-7 FCL (Fuzzy Control Language), with the dialects of
//! fuzzylite (`src/imex/FclImporter.cpp`, what its `FclExporter` writes) and
//! jFuzzyLogic (pcingola/jFuzzyLogic, `Fcl.g`, `FunctionBlock.java`,
//! `RuleBlock.java`), into the IR. As with FLL (`interchange::fll`), a
//! function block becomes one behaviour per `RULEBLOCK` under the aggregate
//! fusion, each output sampled at fuzzylite's midpoints. Every construct
//! outside the subset is an error at its place; all of a file's errors come
//! out in one run.
//!
//! # The subset
//! - `FUNCTION_BLOCK [name]` ... `END_FUNCTION_BLOCK` (optional, as in
//!   fuzzylite). A file of several blocks (jFuzzyLogic reads each as a
//!   controller by name) is read one block at a time, picked by name
//!   (`import_block`, the CLI's `--fusion NAME`); without a name the second
//!   block is an error that lists the blocks and says how to pick one.
//! - `VAR_INPUT` / `VAR_OUTPUT`: `name : REAL;`, each optionally followed by
//!   `RANGE := (min .. max);` (jFuzzyLogic).
//! - `FUZZIFY name` ... `END_FUZZIFY`: `TERM t := DEFINITION;`,
//!   `RANGE := (min .. max);` (fuzzylite), `ENABLED : TRUE;`. The term forms
//!   are in `shapes`.
//! - `DEFUZZIFY name` ... `END_DEFUZZIFY`: terms, `RANGE`, `METHOD : COG |
//!   COA | LM | RM | MM | COGS | COGSS` (or fuzzylite's class names
//!   `Centroid`, `Bisector`, `SmallestOfMaximum`, `LargestOfMaximum`,
//!   `MeanOfMaximum`, `WeightedAverage`, `WeightedSum`), `ACCU : ...`
//!   (fuzzylite puts it here), `DEFAULT := value | NC`, `DEFAULT := v | NC`,
//!   `LOCK : PREVIOUS | RANGE`, `ENABLED : TRUE`.
//! - `RULEBLOCK [name]` ... `END_RULEBLOCK`: `AND : ...`, `OR : ...`,
//!   `ACT : ...`, `ACCU : ...` (IEC and jFuzzyLogic put it here: it sets the
//!   aggregation of every output the block concludes on), `ENABLED : TRUE`,
//!   `RULE label : IF ... THEN ... [WITH w];` (`rules`).
//! - Norms and defuzzifiers: `fuzzy::Vocabulary::from_fcl_name` (and `names`
//!   for the METHOD bbfm lacks). Comments: `(* *)`, `/* */`, `//` and fuzzylite's `#`.
//!   Keywords ignore case, names do not. `;` may be left out at the end of
//!   a line, as fuzzylite writes rules.
//!
//! Takagi-Sugeno (and Tsukamoto) outputs: `COGS` is fuzzylite's weighted
//! average, `COGSS` its weighted sum (`FclImporter`), over the concluded
//! terms: constants (a number), fuzzylite's `Linear c1 ... cn [k]`, or
//! monotonic shapes. Such an output is not sampled (no grid), its weighted
//! type is inferred from its terms (FCL cannot name it), and without an
//! `ACCU` (or with `ACCU : NONE`) it sums each term's degrees, fuzzylite's
//! fallback when the aggregation is none: what `interchange::fll` makes of
//! the same engine written with `aggregation: none`.
//!
//! Rules may read an output's degree so far in a condition (`IF power IS
//! low`, fuzzylite's chained engines, as in FLL) and put hedges on a
//! conclusion (`THEN tip IS very high`; not `not` or `any`).
//!
//! fuzzylite's `Function` terms (`TERM f := Function sin(x) / x;`, read by
//! `interchange::fuzzylite_formula`, its tokens joined by spaces).
//!
//! Not supported (each an error naming it): jFuzzyLogic's `COGF`,
//! `SINGLETONS` and `FUNCTION` terms, shape
//! parameters naming variables, a disabled variable or block, a type other
//! than `REAL`, an output without a `RANGE` whose terms bound no universe.
//!
//! # Defaults and what the readers do differently
//! bbfm follows fuzzylite wherever a file is read alike by both; where
//! fuzzylite would fail, it takes IEC's or jFuzzyLogic's reading:
//! - Output resolution: 1000 midpoints of the range, pyfuzzylite's
//!   (`IntegralDefuzzifier.default_resolution`), which is the reference the
//!   conformance tests check. C++ fuzzylite's default is 100
//!   (`IntegralDefuzzifier.cpp`); FCL cannot say a resolution. jFuzzyLogic
//!   sums 1000 points `min + i (max - min) / 1000`, i = 0..999
//!   (`DefuzzifierContinuous.DEFAULT_NUMBER_OF_POINTS`,
//!   `DefuzzifierCenterOfGravity.defuzzify`): left ends, not midpoints, so
//!   its centroids differ from fuzzylite's by up to half a cell.
//! - `AND`/`OR` left out: fuzzylite leaves the operator unset and fails
//!   when a rule needs it. bbfm takes the IEC de Morgan pair of the one
//!   given (`AND : PROD` implies `OR : ASUM`), else `MIN`/`MAX`, as
//!   jFuzzyLogic does. jFuzzyLogic also overrides a given `OR` with the
//!   pair of a later `AND` (and vice versa); bbfm keeps both as written.
//! - `ACT` left out: `MIN` (jFuzzyLogic's default; fuzzylite fails).
//!   `ACCU` left out: `MAX`, as the FLL importer; jFuzzyLogic's default is
//!   `SUM` (unbounded), fuzzylite's none.
//! - `METHOD` left out: `COG` (jFuzzyLogic's default).
//! - A number as a term (`TERM a := 5;`) is fuzzylite's `Constant`, 5
//!   everywhere. jFuzzyLogic reads a singleton at 5.
//! - `DEFAULT := NC`: keep the previous value (IEC: "no change"), no default
//!   otherwise. jFuzzyLogic sets the default to NaN instead and never locks.
//! - An input without `RANGE` is unbounded (fuzzylite: -inf .. inf);
//!   jFuzzyLogic estimates it from the terms, which only matters to its plots.
//! - An output without `RANGE`: fuzzylite cannot defuzzify it; bbfm takes
//!   jFuzzyLogic's universe from the terms (`shapes::estimated_universe`).
//! - A term name a variable repeats: a rule means the last term of the name
//!   (pyfuzzylite's reading of FLL; jFuzzyLogic keeps terms in a map by
//!   name, so the last replaces the first); fuzzylite C++ means the first.
//! - Point lists hold the first and last y outside the points and
//!   interpolate linearly between (IEC, jFuzzyLogic's
//!   `MembershipFunctionPieceWiseLinear`, fuzzylite's `Discrete`).
//! - Precedence: `AND` binds tighter than `OR` (fuzzylite); see `rules`.

// A statement fails at most once, so a large error costs nothing worth boxing.
#![allow(clippy::result_large_err)]

mod lex;
mod names;
mod rules;
mod settings;
mod shapes;
mod write;

pub use write::write;

use crate::diagnostic::{Diagnostic, Problem};
use crate::fuzzy::{Defuzzifier, SNorm, TNorm, Vocabulary};
use crate::interchange::build;
use crate::ir::{
    AggregateOutput, Behaviour, Controller, HedgedConclusion, Operators, Rule, Term, Variable,
};
use crate::source::Span;
use lex::{Kind, Statement, Token};
use names::Method;
use settings::syntax;

/// How a file of several function blocks is refused when none is picked:
/// which block is read, and how to read another.
fn second_block(names: &[String]) -> String {
    format!(
        "a second `FUNCTION_BLOCK` in one file (its blocks are {}; bbfm reads one block as a controller: pick one by name with `--fusion NAME`, as a named fusion is picked, e.g. `bbfm eval FILE --fusion {}`)",
        listed(names),
        names.get(1).map_or("NAME", String::as_str)
    )
}

/// The first few block names, quoted, and how many more there are.
fn listed(names: &[String]) -> String {
    const SHOWN: usize = 5;
    let mut text: Vec<String> = names.iter().take(SHOWN).map(|n| format!("`{n}`")).collect();
    if names.len() > SHOWN {
        text.push(format!("and {} more", names.len() - SHOWN));
    }
    text.join(", ")
}

/// The names of the file's function blocks in order (an unnamed one is
/// `""`); a file without `FUNCTION_BLOCK` has none.
pub fn block_names(text: &str) -> Vec<String> {
    let (tokens, _) = lex::tokenize(text);
    lex::statements(&tokens)
        .iter()
        .filter(|s| s.head().is("FUNCTION_BLOCK"))
        .map(|s| {
            s.tokens
                .get(1)
                .map_or(String::new(), |t| t.text.to_string())
        })
        .collect()
}

/// The output resolution: pyfuzzylite's default, as for FLL.
pub const DEFAULT_RESOLUTION: usize = super::fll::DEFAULT_RESOLUTION;

/// The block being read.
#[derive(Clone, Copy, PartialEq)]
enum Block {
    Top,
    Var {
        output: bool,
    },
    /// The variable's index among inputs or outputs; `None` after an error.
    Fuzzify(Option<usize>),
    Defuzzify(Option<usize>),
    Rules,
}

impl Block {
    fn end_keyword(self) -> &'static str {
        match self {
            Block::Top => "END_FUNCTION_BLOCK",
            Block::Var { .. } => "END_VAR",
            Block::Fuzzify(_) => "END_FUZZIFY",
            Block::Defuzzify(_) => "END_DEFUZZIFY",
            Block::Rules => "END_RULEBLOCK",
        }
    }
}

/// An output's settings while they are read, with where each came from.
struct OutputSettings {
    setting: AggregateOutput,
    /// Where `ACCU` was set for this output, if anywhere.
    aggregation_from: Option<Span>,
    has_range: bool,
    /// Whether a term could not be read (reported), and stands in as a constant.
    unreadable_term: bool,
}

/// A rule block while it is read; rules wait until every variable is known.
struct RuleBlockDraft<'a> {
    name: String,
    span: Span,
    conjunction: Option<TNorm>,
    disjunction: Option<SNorm>,
    implication: Option<TNorm>,
    aggregation: Option<(SNorm, Span)>,
    rules: Vec<Statement<'a>>,
}

struct Importer<'a> {
    inputs: Vec<Variable>,
    outputs: Vec<Variable>,
    settings: Vec<OutputSettings>,
    blocks: Vec<RuleBlockDraft<'a>>,
    /// The hedges of the rules' conclusions (`THEN y IS very high`).
    hedged: Vec<HedgedConclusion>,
    diagnostics: Vec<Diagnostic>,
    block: Block,
    /// Where the open block started, for a missing end keyword.
    block_span: Span,
    function_blocks: usize,
    /// Every block's name, for the error at a second block.
    block_names: Vec<String>,
    ended: bool,
}

/// Reads an FCL function block: the IR it could build and every problem
/// found. A file of several blocks is an error at the second, which says
/// how to pick one (`import_block`).
pub fn import(text: &str) -> (Controller, Vec<Diagnostic>) {
    import_block(text, None)
}

/// `import` of the function block named `wanted` among several (jFuzzyLogic
/// reads every block of a file, each a controller by name); the other
/// blocks are skipped unread. An unknown name is an error that lists them.
pub fn import_block(text: &str, wanted: Option<&str>) -> (Controller, Vec<Diagnostic>) {
    let names = block_names(text);
    let (tokens, unclosed) = lex::tokenize(text);
    let mut importer = Importer {
        inputs: Vec::new(),
        outputs: Vec::new(),
        settings: Vec::new(),
        blocks: Vec::new(),
        hedged: Vec::new(),
        diagnostics: Vec::new(),
        block: Block::Top,
        block_span: Span::default(),
        function_blocks: 0,
        block_names: names.clone(),
        ended: false,
    };
    for lex::UnclosedComment(span) in unclosed {
        importer.diagnostics.push(syntax(
            "the end of the comment",
            "the end of the file",
            span,
        ));
    }
    let mut statements = lex::statements(&tokens);
    if let Some(wanted) = wanted {
        let Some(index) = names.iter().position(|n| n == wanted) else {
            let construct = format!(
                "a function block named `{wanted}` (the file's blocks are {})",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    listed(&names)
                }
            );
            importer.unsupported(construct, Span::new(0, 0));
            return importer.finish();
        };
        // The statements from the chosen block's `FUNCTION_BLOCK` on.
        let mut starts = statements
            .iter()
            .enumerate()
            .filter(|(_, s)| s.head().is("FUNCTION_BLOCK"))
            .map(|(i, _)| i);
        let start = starts.nth(index).expect("a block of that index");
        statements.drain(..start);
    }
    for statement in statements {
        if importer.ended {
            let head = statement.head();
            if wanted.is_some() {
                // The chosen block is read; the ones after it are not.
                break;
            }
            let construct = if head.is("FUNCTION_BLOCK") {
                second_block(&names)
            } else {
                format!("`{}` after `END_FUNCTION_BLOCK`", head.text)
            };
            importer.unsupported(construct, head.span);
            break;
        }
        importer.statement(statement);
    }
    if importer.block != Block::Top && !importer.ended {
        let keyword = importer.block.end_keyword();
        importer.diagnostics.push(syntax(
            &format!("`{keyword}`"),
            "the end of the file",
            importer.block_span,
        ));
    }
    importer.finish()
}

impl<'a> Importer<'a> {
    fn error(&mut self, diagnostic: Diagnostic) {
        self.diagnostics.push(diagnostic);
    }

    fn unsupported(&mut self, construct: String, span: Span) {
        self.error(Problem::FclUnsupported { construct }.at(span));
    }

    fn report<T>(&mut self, result: Result<T, Diagnostic>) -> Option<T> {
        result.map_err(|d| self.diagnostics.push(d)).ok()
    }

    fn statement(&mut self, statement: Statement<'a>) {
        let head = statement.head();
        let opens = [
            "VAR_INPUT",
            "VAR_OUTPUT",
            "FUZZIFY",
            "DEFUZZIFY",
            "RULEBLOCK",
        ];
        if let Some(open) = opens.iter().find(|k| head.is(k)) {
            if self.block != Block::Top {
                // A missing end keyword: report it, then read the new block.
                let keyword = self.block.end_keyword();
                self.error(syntax(&format!("`{keyword}`"), &head.found(), head.span));
            }
            self.block_span = statement.span();
            self.block = self.open(open, &statement);
            return;
        }
        if head.is("FUNCTION_BLOCK") {
            self.function_blocks += 1;
            // Once: the error says how to read any of the others.
            if self.function_blocks == 2 {
                let names = self.block_names.clone();
                self.unsupported(second_block(&names), head.span);
            }
            return;
        }
        if head.is("END_FUNCTION_BLOCK") {
            if self.block != Block::Top {
                let keyword = self.block.end_keyword();
                self.error(syntax(&format!("`{keyword}`"), &head.found(), head.span));
            }
            self.ended = true;
            return;
        }
        if head.text.to_ascii_uppercase().starts_with("END_") && head.kind == Kind::Word {
            let expected = self.block.end_keyword();
            if self.block == Block::Top || !head.is(expected) {
                let expected = match self.block {
                    Block::Top => "a block (`VAR_INPUT`, `FUZZIFY`, ...)".to_string(),
                    block => format!("`{}`", block.end_keyword()),
                };
                self.error(syntax(&expected, &head.found(), head.span));
            }
            self.block = Block::Top;
            return;
        }
        match self.block {
            Block::Top => self.error(syntax(
                "a block (`VAR_INPUT`, `FUZZIFY`, ...)",
                &head.found(),
                head.span,
            )),
            Block::Var { output } => self.declaration(output, &statement),
            Block::Fuzzify(input) => self.fuzzify_line(input, &statement),
            Block::Defuzzify(output) => self.defuzzify_line(output, &statement),
            Block::Rules => self.rule_block_line(statement),
        }
    }

    /// Opens a block; the block state to read its contents in.
    fn open(&mut self, keyword: &str, statement: &Statement<'a>) -> Block {
        let name = statement.tokens.get(1).copied();
        match keyword {
            "VAR_INPUT" => Block::Var { output: false },
            "VAR_OUTPUT" => Block::Var { output: true },
            "RULEBLOCK" => {
                let name = match name {
                    Some(name) => name.text.to_string(),
                    None => format!("block{}", self.blocks.len() + 1),
                };
                if let Some(first) = self.blocks.iter().find(|b| b.name == name) {
                    let first = first.span;
                    self.error(
                        Problem::FclDuplicate {
                            what: "rule block",
                            name: name.clone(),
                        }
                        .at(statement.span())
                        .with_note(first, "first declared here"),
                    );
                }
                self.blocks.push(RuleBlockDraft {
                    name,
                    span: statement.span(),
                    conjunction: None,
                    disjunction: None,
                    implication: None,
                    aggregation: None,
                    rules: Vec::new(),
                });
                Block::Rules
            }
            _ => {
                let output = keyword == "DEFUZZIFY";
                let Some(name) = name else {
                    self.error(syntax(
                        "a variable name",
                        "the end of the line",
                        statement.span(),
                    ));
                    return if output {
                        Block::Defuzzify(None)
                    } else {
                        Block::Fuzzify(None)
                    };
                };
                let index = self.variable_of(name, output);
                if output {
                    Block::Defuzzify(index)
                } else {
                    Block::Fuzzify(index)
                }
            }
        }
    }

    /// The declared variable `name` of the role, or an error.
    fn variable_of(&mut self, name: Token, output: bool) -> Option<usize> {
        let (own, other) = if output {
            (&self.outputs, &self.inputs)
        } else {
            (&self.inputs, &self.outputs)
        };
        if let Some(index) = own.iter().position(|v| v.name == name.text) {
            return Some(index);
        }
        let what = if output {
            "output variable"
        } else {
            "input variable"
        };
        let diagnostic = Problem::FclUnknownName {
            what,
            name: name.text.into(),
        }
        .at(name.span);
        let diagnostic = match other.iter().find(|v| v.name == name.text) {
            Some(v) => diagnostic.with_note(v.span, "declared with the other role here"),
            None => diagnostic,
        };
        self.error(diagnostic);
        None
    }

    /// `name : REAL` or `RANGE := (a .. b)` in `VAR_INPUT`/`VAR_OUTPUT`.
    fn declaration(&mut self, output: bool, statement: &Statement<'a>) {
        let head = statement.head();
        if head.is("RANGE") {
            let Some((min, max)) = self.report(settings::range(statement)) else {
                return;
            };
            let last = if output {
                self.outputs.last_mut()
            } else {
                self.inputs.last_mut()
            };
            match last {
                Some(variable) => set_range(variable, min, max, statement.span()),
                None => self.error(syntax(
                    "a variable before `RANGE`",
                    &head.found(),
                    head.span,
                )),
            }
            if output && let Some(settings) = self.settings.last_mut() {
                settings.has_range = true;
            }
            return;
        }
        if head.kind != Kind::Word {
            return self.error(syntax("a variable name", &head.found(), head.span));
        }
        let Some(kind) = self.report(settings::keyed_word(statement, "a type")) else {
            return;
        };
        if !kind.is("REAL") {
            self.unsupported(format!("the type `{}`", kind.text), kind.span);
        }
        let existing = self
            .inputs
            .iter()
            .chain(&self.outputs)
            .find(|v| v.name == head.text);
        if let Some(first) = existing {
            let first = first.span;
            return self.error(
                Problem::FclDuplicate {
                    what: "variable",
                    name: head.text.into(),
                }
                .at(head.span)
                .with_note(first, "first declared here"),
            );
        }
        let variable = Variable {
            name: head.text.to_string(),
            // fuzzylite's unbounded default; an output must give its range.
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            step: None,
            term_set: None,
            midpoints: None,
            left_ends: None,
            terms: Vec::new(),
            span: head.span,
            universe_span: head.span,
            step_span: head.span,
        };
        if output {
            self.outputs.push(variable);
            self.settings.push(OutputSettings {
                setting: AggregateOutput {
                    aggregation: SNorm::Maximum,
                    defuzzifier: Defuzzifier::Centroid,
                    default: None,
                    lock_previous: false,
                    lock_range: false,
                    ..AggregateOutput::default()
                },
                aggregation_from: None,
                has_range: false,
                unreadable_term: false,
            });
        } else {
            self.inputs.push(variable);
        }
    }

    /// The lines both `FUZZIFY` and `DEFUZZIFY` take; false when not one of them.
    fn variable_line(&mut self, output: bool, index: Option<usize>, statement: &Statement) -> bool {
        let head = statement.head();
        if head.is("TERM") {
            self.term(output, index, statement);
        } else if head.is("RANGE") {
            if let Some((min, max)) = self.report(settings::range(statement))
                && let Some(index) = index
            {
                let variable = if output {
                    self.settings[index].has_range = true;
                    &mut self.outputs[index]
                } else {
                    &mut self.inputs[index]
                };
                set_range(variable, min, max, statement.span());
            }
        } else if head.is("ENABLED") {
            self.enabled(statement);
        } else {
            return false;
        }
        true
    }

    fn enabled(&mut self, statement: &Statement) {
        if self.report(settings::enabled(statement)) == Some(false) {
            self.unsupported("a disabled variable or rule block".into(), statement.span());
        }
    }

    fn fuzzify_line(&mut self, input: Option<usize>, statement: &Statement) {
        if !self.variable_line(false, input, statement) {
            let head = statement.head();
            self.unsupported(format!("`{}` in `FUZZIFY`", head.text), head.span);
        }
    }

    fn defuzzify_line(&mut self, output: Option<usize>, statement: &Statement) {
        if self.variable_line(true, output, statement) {
            return;
        }
        let head = statement.head();
        if head.is("METHOD") {
            let Some(word) = self.report(settings::keyed_word(statement, "a method")) else {
                return;
            };
            match names::method(word.text) {
                Method::Known(method) => {
                    if let Some(s) = self.settings_of(output) {
                        s.setting.defuzzifier = method;
                    }
                }
                Method::Unsupported => {
                    self.unsupported(format!("the defuzzifier `{}`", word.text), word.span)
                }
                Method::Unknown => self.error(syntax(
                    "a defuzzifier (`COG`, `COA`, `LM`, `RM`, `MM`)",
                    &word.found(),
                    word.span,
                )),
            }
        } else if head.is("ACCU") {
            let Some(s) = self.accumulation(statement) else {
                return;
            };
            let span = statement.span();
            if let Some(settings) = self.settings_of(output) {
                settings.setting.aggregation = s;
                settings.aggregation_from = Some(span);
            }
        } else if head.is("DEFAULT") {
            let Some((value, keep)) = self.report(settings::default(statement)) else {
                return;
            };
            if let Some(s) = self.settings_of(output) {
                s.setting.default = (!value.is_nan()).then_some(value);
                // As fuzzylite: `| NC` adds to a lock set by `LOCK`, never clears it.
                s.setting.lock_previous |= keep;
            }
        } else if head.is("LOCK") {
            let Some((previous, range)) = self.report(settings::lock(statement)) else {
                return;
            };
            if let Some(s) = self.settings_of(output) {
                s.setting.lock_previous = previous;
                s.setting.lock_range = range;
            }
        } else {
            self.unsupported(format!("`{}` in `DEFUZZIFY`", head.text), head.span);
        }
    }

    fn settings_of(&mut self, output: Option<usize>) -> Option<&mut OutputSettings> {
        output.map(|i| &mut self.settings[i])
    }

    /// `ACCU : NAME`: its s-norm, `None` after an error or for `NONE`.
    fn accumulation(&mut self, statement: &Statement) -> Option<SNorm> {
        let word = self.report(settings::keyed_word(statement, "an accumulation"))?;
        if word.is("NONE") {
            return None;
        }
        let s = SNorm::from_fcl_name(word.text);
        if s.is_none() {
            self.unsupported(format!("the accumulation `{}`", word.text), word.span);
        }
        s
    }

    fn term(&mut self, output: bool, index: Option<usize>, statement: &Statement) {
        let Some(name) = self.report(settings::token(statement, 1, "a term name")) else {
            return;
        };
        if name.kind != Kind::Word {
            return self.error(syntax("a term name", &name.found(), name.span));
        }
        if self.report(settings::symbol(statement, 2, ":=")).is_none() {
            return;
        }
        let definition = &statement.tokens[3..];
        let whole = match (definition.first(), definition.last()) {
            (Some(first), Some(last)) => Span::new(first.span.start, last.span.end),
            _ => Span::new(statement.span().end, statement.span().end),
        };
        let Some(index) = index else {
            self.report(shapes::parse(definition, whole, self.inputs.len()));
            return;
        };
        // A term that cannot be read stays as a stand-in, so the rules naming
        // it add no "unknown term" errors to the one that says why.
        let parsed = match self.report(shapes::parse(definition, whole, self.inputs.len())) {
            Some(parsed) => parsed,
            None => {
                if output {
                    self.settings[index].unreadable_term = true;
                }
                shapes::ParsedShape {
                    shape: crate::membership::Shape::Constant { value: 0.0 },
                    param_spans: Vec::new(),
                }
            }
        };
        let variable = if output {
            &mut self.outputs[index]
        } else {
            &mut self.inputs[index]
        };
        // A repeated term name is kept: a rule means the last term of the
        // name (see the module notes).
        variable.terms.push(Term {
            name: name.text.to_string(),
            shape: parsed.shape,
            span: name.span,
            args_span: whole,
            param_spans: parsed.param_spans,
        });
    }

    fn rule_block_line(&mut self, statement: Statement<'a>) {
        let head = statement.head();
        if head.is("RULE") {
            self.blocks
                .last_mut()
                .expect("a rule block")
                .rules
                .push(statement);
            return;
        }
        if head.is("ENABLED") {
            return self.enabled(&statement);
        }
        if head.is("ACCU") {
            let s = self.accumulation(&statement);
            let block = self.blocks.last_mut().expect("a rule block");
            block.aggregation = s.map(|s| (s, statement.span()));
            return;
        }
        let is_and = head.is("AND");
        if !(is_and || head.is("OR") || head.is("ACT")) {
            return self.unsupported(format!("`{}` in `RULEBLOCK`", head.text), head.span);
        }
        let Some(word) = self.report(settings::keyed_word(&statement, "an operator")) else {
            return;
        };
        if word.is("NONE") {
            return;
        }
        let block = self.blocks.last_mut().expect("a rule block");
        let known = if head.is("OR") {
            SNorm::from_fcl_name(word.text).map(|s| block.disjunction = Some(s))
        } else {
            TNorm::from_fcl_name(word.text).map(|t| match is_and {
                true => block.conjunction = Some(t),
                false => block.implication = Some(t),
            })
        };
        if known.is_none() {
            let what = match head.text.to_ascii_uppercase().as_str() {
                "AND" => "conjunction",
                "OR" => "disjunction",
                _ => "activation",
            };
            self.unsupported(format!("the {what} `{}`", word.text), word.span);
        }
    }

    fn finish(mut self) -> (Controller, Vec<Diagnostic>) {
        for (variable, settings) in self.outputs.iter_mut().zip(&self.settings) {
            if !settings.has_range {
                // jFuzzyLogic takes the universe from the terms.
                // (A term that could not be read has been reported, and its
                // stand-in would estimate nothing of use.)
                let estimated = shapes::estimated_universe(&variable.terms)
                    .filter(|_| !settings.unreadable_term);
                match estimated {
                    Some(universe) => (variable.min, variable.max) = universe,
                    None if settings.unreadable_term => (variable.min, variable.max) = (0.0, 1.0),
                    None => {
                        self.diagnostics.push(
                            Problem::FclUnsupported {
                                construct: "an output without a `RANGE` whose terms do not bound a universe (jFuzzyLogic's estimate needs each term's support)".into(),
                            }
                            .at(variable.span),
                        );
                        // A placeholder universe keeps the later stages quiet.
                        (variable.min, variable.max) = (0.0, 1.0);
                    }
                }
            }
            if settings.setting.defuzzifier.is_weighted() {
                // No set, so no grid (as `interchange::fll`).
                continue;
            }
            variable.midpoints = Some(DEFAULT_RESOLUTION);
            variable.step = Some((variable.max - variable.min) / DEFAULT_RESOLUTION as f64);
        }
        let blocks = std::mem::take(&mut self.blocks);
        let behaviours: Vec<Behaviour> = blocks
            .iter()
            .enumerate()
            .map(|(i, b)| self.behaviour(i, b))
            .collect();
        for (block, behaviour) in blocks.iter().zip(&behaviours) {
            let Some((aggregation, span)) = block.aggregation else {
                continue;
            };
            for (output, settings) in self.settings.iter_mut().enumerate() {
                if !behaviour.concludes_on(output) {
                    continue;
                }
                if let Some(first) = settings.aggregation_from
                    && settings.setting.aggregation != aggregation
                {
                    self.diagnostics.push(
                        Problem::FclConflict {
                            setting: "ACCU",
                            output: self.outputs[output].name.clone(),
                        }
                        .at(span)
                        .with_note(first, "set here first"),
                    );
                    continue;
                }
                settings.setting.aggregation = aggregation;
                settings.aggregation_from = Some(span);
            }
        }
        for settings in &mut self.settings {
            if settings.setting.defuzzifier.is_weighted() && settings.aggregation_from.is_none() {
                settings.setting.aggregation = SNorm::UnboundedSum;
            }
        }
        let unknown = build::unknown_formula_names(&self.inputs, &self.outputs);
        self.diagnostics.extend(unknown);
        let controller = build::controller(
            self.inputs,
            self.outputs,
            behaviours,
            self.settings.into_iter().map(|s| s.setting).collect(),
            self.hedged,
        );
        (controller, self.diagnostics)
    }

    /// A rule block as a behaviour, its rules parsed now that every variable is known.
    fn behaviour(&mut self, index: usize, block: &RuleBlockDraft) -> Behaviour {
        let operators = Operators {
            conjunction: block
                .conjunction
                .or(block.disjunction.and_then(SNorm::dual))
                .unwrap_or_default(),
            disjunction: block
                .disjunction
                .or(block.conjunction.map(TNorm::dual))
                .unwrap_or_default(),
            implication: block.implication.unwrap_or_default(),
            aggregation: SNorm::default(),
        };
        let mut rules = Vec::new();
        for statement in &block.rules {
            let Some((label, body)) = self.report(rule_label(statement)) else {
                continue;
            };
            let end = Span::new(statement.span().end, statement.span().end);
            match rules::parse(body, end, &self.inputs, &self.outputs) {
                Ok(parsed) => {
                    self.diagnostics.extend(parsed.warning);
                    // A label names one rule of its block (bbfm's rule
                    // language refuses a repeated one too).
                    let first = label
                        .as_ref()
                        .and_then(|l| rules.iter().find(|r: &&Rule| &r.label == l));
                    if let (Some(first), Some(label)) = (first, &label) {
                        let diagnostic = Problem::FclDuplicate {
                            what: "rule label",
                            name: label.clone(),
                        }
                        .at(statement.tokens[1].span)
                        .with_note(first.span, "first declared here");
                        self.diagnostics.push(diagnostic);
                        continue;
                    }
                    let label = label.unwrap_or_else(|| format!("#{}", rules.len() + 1));
                    for (consequent, hedges) in parsed.conclusion_hedges.iter().enumerate() {
                        self.hedged
                            .extend(hedges.iter().map(|&hedge| HedgedConclusion {
                                behaviour: index,
                                rule: rules.len(),
                                consequent,
                                hedge,
                            }));
                    }
                    rules.push(parsed.rule.labelled(label, statement.span()));
                }
                Err(diagnostic) => self.diagnostics.push(diagnostic),
            }
        }
        build::behaviour(block.name.clone(), operators, rules, block.span)
    }
}

/// `RULE label : body`, `RULE : body` or `RULE body` (fuzzylite): the label
/// as written and the body's tokens.
fn rule_label<'s, 'a>(
    statement: &'s Statement<'a>,
) -> Result<(Option<String>, &'s [Token<'a>]), Diagnostic> {
    let tokens = &statement.tokens;
    match (tokens.get(1), tokens.get(2)) {
        (Some(colon), _) if colon.is_symbol(":") => Ok((None, &tokens[2..])),
        (Some(label), Some(colon))
            if colon.is_symbol(":") && matches!(label.kind, Kind::Word | Kind::Number) =>
        {
            Ok((Some(label.text.to_string()), &tokens[3..]))
        }
        (Some(first), _) if first.is("IF") => Ok((None, &tokens[1..])),
        (Some(other), _) => Err(syntax("a rule name and `:`", &other.found(), other.span)),
        (None, _) => Err(syntax(
            "a rule",
            "the end of the statement",
            statement.span(),
        )),
    }
}

fn set_range(variable: &mut Variable, min: f64, max: f64, span: Span) {
    variable.min = min;
    variable.max = max;
    variable.universe_span = span;
    variable.step_span = span;
}

#[cfg(test)]
mod tests;

/// The universe jFuzzyLogic samples for each output (in the controller's
/// order) where it is not the range bbfm read: an output whose only `RANGE`
/// is in its `VAR_OUTPUT` declaration. jFuzzyLogic drops every variable
/// declaration (`FunctionBlock.fclTreeVariables`: the `else` that would add
/// the variable belongs to the inner `if (debug)`), so such an output is
/// created by its `DEFUZZIFY` block without a range and samples the
/// estimate from its terms (`shapes::estimated_universe`). `--profile
/// jfuzzylogic` applies these (`profile::apply_universes`).
pub fn jfuzzylogic_universes(text: &str, controller: &Controller) -> Vec<Option<(f64, f64)>> {
    let (tokens, _) = lex::tokenize(text);
    let (mut declared, mut defuzzified) = (Vec::new(), Vec::new());
    let (mut in_outputs, mut current, mut in_defuzzify): (bool, Option<String>, Option<String>) =
        (false, None, None);
    for statement in lex::statements(&tokens) {
        let head = statement.head();
        if head.is("VAR_OUTPUT") {
            in_outputs = true;
        } else if head.is("END_VAR") {
            in_outputs = false;
        } else if head.is("DEFUZZIFY") {
            in_defuzzify = statement.tokens.get(1).map(|t| t.text.to_string());
        } else if head.is("END_DEFUZZIFY") {
            in_defuzzify = None;
        } else if head.is("RANGE") {
            if let Some(name) = &in_defuzzify {
                defuzzified.push(name.clone());
            } else if in_outputs && let Some(name) = &current {
                declared.push(name.clone());
            }
        } else if in_outputs && head.kind == Kind::Word {
            current = Some(head.text.to_string());
        }
    }
    controller
        .outputs
        .iter()
        .map(|output| {
            let dropped = declared.contains(&output.name) && !defuzzified.contains(&output.name);
            dropped
                .then(|| shapes::estimated_universe(&output.terms))
                .flatten()
        })
        .collect()
}
