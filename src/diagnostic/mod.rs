//! Diagnostics as data: a code, a span, a message, labels and a help line.
//!
//! Every stage returns its diagnostics instead of stopping at the first one;
//! `render` draws them rustc-style. Which problems exist, and what they say,
//! is decided in one place: [`Problem`].

use crate::fuzzy::{
    Combine, Defuzzifier, Hedge, Strategy, TieBreak, Vocabulary, WeightedType, one_of as quoted,
};
use crate::source::Span;
use serde::Serialize;

pub mod codes;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
    /// A hint: shown, never fails a run.
    Note,
}

/// One finding, ready to render.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Stable code, e.g. `E0102`.
    pub code: &'static str,
    /// Stable kebab-case name, e.g. `unknown-term`.
    pub name: &'static str,
    pub message: String,
    pub span: Span,
    /// What the carets under `span` say.
    pub label: String,
    /// Further places, each with what it is (e.g. the first definition).
    pub notes: Vec<(Span, String)>,
    pub help: Option<String>,
}

impl Diagnostic {
    pub fn with_note(mut self, span: Span, text: impl Into<String>) -> Self {
        self.notes.push((span, text.into()));
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Every problem the front end (syntax, names, checks) can report.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    // Syntax and text.
    Syntax {
        expected: Vec<String>,
        found: String,
    },
    NotUtf8,
    /// A file with no output, or no behaviour with a rule: nothing to
    /// decide (a warning for `check`, an error where a controller is run).
    NotAController {
        missing: &'static str,
    },
    TooDeep {
        limit: usize,
    },
    /// More hedges on one term than `limit` (each nests one level).
    TooManyHedges {
        limit: usize,
    },
    // Names.
    Duplicate {
        what: &'static str,
        name: String,
    },
    UnknownTerm {
        term: String,
        variable: String,
        known: Vec<String>,
        /// The label of the rule it appears in, if any.
        rule: Option<String>,
    },
    TermOfOtherVariable {
        term: String,
        variable: String,
        owner: String,
        rule: Option<String>,
    },
    UnknownVariable {
        name: String,
        role: &'static str,
        known: Vec<String>,
    },
    WrongRole {
        name: String,
        expected: &'static str,
        actual: &'static str,
    },
    UnknownTermSet {
        name: String,
        known: Vec<String>,
    },
    UnknownShape {
        name: String,
    },
    ShapeArity {
        shape: String,
        parameters: Vec<&'static str>,
        found: usize,
    },
    /// An operator name that is not one of the t-norms or s-norms.
    UnknownOperator {
        setting: &'static str,
        name: String,
        known: Vec<&'static str>,
    },
    MidpointsNotACount {
        found: f64,
        limit: usize,
    },
    /// What only the aggregate fusion evaluates, under another fusion.
    NeedsAggregateFusion {
        construct: &'static str,
    },
    /// `not` or `any` before a conclusion's term.
    UnsupportedConclusionHedge {
        hedge: String,
    },
    UnknownWeightedType {
        name: String,
    },
    /// `lock OUTPUT WORD` with a word other than `previous` or `range`.
    UnknownLock {
        name: String,
    },
    /// A shape of `(x, y)` pairs given an odd number of numbers or none.
    ShapePairs {
        shape: String,
        found: usize,
    },
    UnknownBehaviour {
        name: String,
        known: Vec<String>,
    },
    MissingFromPriority {
        behaviour: String,
    },
    UnknownStrategy {
        name: String,
    },
    UnknownTiebreak {
        name: String,
    },
    MissingTiebreak {
        output: String,
    },
    MissingFusion,
    MissingPriority,
    /// A statement of one strategy in a fusion of another (`tiebreak` in a blend).
    NotInStrategy {
        statement: &'static str,
        strategy: Strategy,
    },
    UnknownCombine {
        name: String,
    },
    UnknownDefuzzifier {
        name: String,
        /// Whether the weighted defuzzifiers are accepted here (an aggregate fusion).
        weighted: bool,
    },
    /// Named fusions but no unnamed (default) one.
    MissingDefaultFusion,
    RepeatedColumn {
        name: String,
    },
    RowCells {
        side: &'static str,
        expected: usize,
        found: usize,
    },
    StepOnInput {
        name: String,
    },
    MissingStep {
        name: String,
    },
    RepeatedSetting {
        setting: &'static str,
    },
    /// A number names a parameter that no `param` declares.
    UnknownParameter {
        name: String,
        known: Vec<String>,
    },
    /// A parameter's value or range names a parameter.
    ParameterInDeclaration {
        name: String,
    },
    /// A call in a formula of a function no formula knows.
    UnknownFormulaFunction {
        name: String,
    },
    /// A formula's function given the wrong number of arguments.
    FormulaArity {
        function: String,
        expected: usize,
        found: usize,
    },
    /// A name in a formula that is neither `x` nor a variable.
    UnknownFormulaName {
        name: String,
        known: Vec<String>,
    },
    /// A formula of fuzzylite's (FLL, FIS, FCL) its parser rejects.
    FormulaSyntax {
        why: String,
    },
    /// A division (or remainder) by a divisor known to be 0.
    FormulaDivisionByZero {
        term: String,
    },
    // Numbers.
    NotFinite,
    SigmaNotPositive {
        sigma: f64,
    },
    ZeroSlope,
    ParametersOutOfOrder {
        shape: &'static str,
        order: &'static str,
    },
    EmptyUniverse {
        min: f64,
        max: f64,
    },
    StepNotPositive {
        step: f64,
    },
    TooManyPoints {
        points: f64,
    },
    OutOfUnitRange {
        setting: &'static str,
        value: f64,
    },
    ParameterOutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    /// `param x = v in [min, max]` with min >= max.
    EmptyParameterRange {
        name: String,
        min: f64,
        max: f64,
    },
    // Input data (CSV files of input values).
    BadValue {
        column: String,
        text: String,
    },
    UnknownColumn {
        name: String,
        known: Vec<String>,
    },
    MissingColumns {
        names: Vec<String>,
    },
    RowWidth {
        expected: usize,
        found: usize,
    },
    // Scenario and map files.
    ScenarioSyntax {
        message: String,
    },
    ScenarioInvalid {
        message: String,
        label: String,
        help: String,
    },
    MapInvalid {
        message: String,
        help: String,
    },
    /// `rules/controllers.toml`, the named controllers.
    ControllersInvalid {
        message: String,
        help: String,
    },
    /// An FLL construct bbfm cannot import (yet), named as the file writes it.
    FllUnsupported {
        construct: String,
    },
    /// An FLL term class fuzzylite does not have (a typo, or a custom class).
    FllUnknownTermClass {
        class: String,
    },
    /// A malformed FLL line: what was expected there.
    FllSyntax {
        expected: String,
        found: String,
    },
    /// An FLL rule naming a variable or term the engine does not define.
    FllUnknownName {
        what: &'static str,
        name: String,
    },
    FllDuplicate {
        what: &'static str,
        name: String,
    },
    TooLarge {
        what: String,
        limit: usize,
    },
    /// A construct of MATLAB's FIS format bbfm cannot import (yet), named as
    /// the file writes it.
    FisUnsupported {
        construct: String,
    },
    /// A malformed FIS line: what was expected there.
    FisSyntax {
        expected: String,
        found: String,
    },
    /// A count the FIS file declares (`NumMFs=3`) or a rule's width that
    /// does not match what is there.
    FisCount {
        what: String,
        expected: usize,
        found: usize,
    },
    /// A rule index past the membership functions of its variable.
    FisIndex {
        variable: String,
        index: usize,
        count: usize,
    },
    /// A key or section the FIS file must have.
    FisMissing {
        what: String,
        place: String,
    },
    /// A key, section or name given twice.
    FisDuplicate {
        what: String,
    },
    /// A construct bbfm imports but evaluates differently from MATLAB (a warning).
    FisDiffers {
        construct: String,
        difference: String,
    },
    /// Something MATLAB or fuzzylite reads without complaint though it is
    /// irregular (a padded parameter vector, a `NumRules` that disagrees, a
    /// membership function name given twice), read as that tool reads it (a
    /// warning). `tool` completes "read as ...": `MATLAB's readfis does`.
    FisIrregular {
        construct: String,
        tool: String,
        reading: String,
    },
    /// An FCL construct bbfm cannot import (yet), named as the file writes it.
    FclUnsupported {
        construct: String,
    },
    /// A malformed FCL statement: what was expected there.
    FclSyntax {
        expected: String,
        found: String,
    },
    /// An FCL name (variable, term) that the function block does not declare.
    FclUnknownName {
        what: &'static str,
        name: String,
    },
    /// An FCL variable or term declared twice.
    FclDuplicate {
        what: &'static str,
        name: String,
    },
    /// Two FCL settings of one output that disagree (e.g. `ACCU` in two blocks).
    FclConflict {
        setting: &'static str,
        output: String,
    },
    /// A rule mixing `AND` and `OR` without brackets: fuzzylite and
    /// jFuzzyLogic read it differently (a warning).
    FclMixedAndOr,
    /// A `linear` term on an input: its value is computed from the inputs.
    LinearOnInput {
        term: String,
        /// `linear`, or `function` for a formula reading variables.
        shape: &'static str,
    },
    /// A `linear` term on an output that no weighted defuzzifier of the
    /// aggregate fusion evaluates (`why` says what evaluates it instead).
    LinearNotWeighted {
        term: String,
        why: String,
        shape: &'static str,
    },
    /// A weighted defuzzifier (Takagi-Sugeno, Tsukamoto) outside the
    /// aggregate fusion.
    WeightedOutsideAggregate {
        output: String,
        defuzzifier: &'static str,
        fusion: Strategy,
    },
    /// A weighted output of Automatic type whose rules conclude on terms of
    /// two kinds (pyfuzzylite cannot infer its type).
    MixedWeightedTerms {
        output: String,
        first: String,
        second: String,
    },
    /// A Tsukamoto output concluding on a term that is not monotonic.
    TsukamotoNotMonotonic {
        term: String,
        shape: &'static str,
    },
    /// A `linear` term with a coefficient count other than the inputs'.
    LinearArity {
        term: String,
        inputs: usize,
        found: usize,
    },
}

/// Nesting deeper than this (brackets, `not`s, a chain of hedges) is
/// refused by every reader, so that no input can exhaust the stack of
/// whatever walks a condition (`syntax::MAX_NESTING`).
pub const MAX_NESTING: usize = 64;

/// How deep a formula's tree may be (`x + x + ...` folds one level per
/// operator): deeper ones are errors (E0003 in a rule file, E0519 in
/// fuzzylite's formats), so nothing that walks one recurses far.
pub const MAX_FORMULA_DEPTH: usize = 256;

/// The words of the rule language that begin an item or a statement, or
/// join its parts: a misspelt one (`ouput`, `threshhold`, `use`) gets a
/// did-you-mean in a syntax error.
pub const KEYWORDS: &[&str] = &[
    "param",
    "keep",
    "terms",
    "input",
    "output",
    "behaviour",
    "fusion",
    "uses",
    "step",
    "midpoints",
    "threshold",
    "partial",
    "table",
    "rule",
    "allow",
    "conjunction",
    "disjunction",
    "implication",
    "priority",
    "tolerance",
    "tiebreak",
    "context",
    "combine",
    "defuzzify",
    "aggregation",
    "weighted",
    "activation",
    "default",
    "lock",
    "then",
    "with",
];

/// The words that begin a top-level item: the first seven of `KEYWORDS`.
pub const ITEM_KEYWORDS: &[&str] = KEYWORDS.split_at(7).0;

/// The keyword `word` is probably a misspelling of (not `word` itself).
pub fn misspelt_keyword(word: &str, keywords: &[&'static str]) -> Option<String> {
    if keywords.contains(&word) || word == "behavior" {
        return None;
    }
    crate::suggest::closest(word, keywords.iter().copied())
}

/// fuzzylite's term classes, as FLL names them (`Triangle`, `Function`).
fn fuzzylite_term_classes() -> impl Iterator<Item = &'static str> + Clone {
    crate::membership::SHAPES
        .iter()
        .filter_map(|row| row.fuzzylite.map(|f| f.name))
        .chain(["Function"])
}

/// The maximum number of points of an output grid.
pub const MAX_GRID_POINTS: usize = 1_000_000;

impl Problem {
    /// The code and kebab-case name of this problem.
    pub fn code(&self) -> (&'static str, &'static str) {
        let code = self.code_only();
        (code, codes::name_of(code))
    }

    /// This problem's code; its name and documentation are in `codes`.
    fn code_only(&self) -> &'static str {
        use Problem::*;
        match self {
            Syntax { .. } => "E0001",
            NotUtf8 => "E0002",
            NotAController { .. } => "E0142",
            TooDeep { .. } => "E0003",
            TooManyHedges { .. } => "E0004",
            Duplicate { .. } => "E0101",
            UnknownTerm { .. } => "E0102",
            TermOfOtherVariable { .. } => "E0103",
            UnknownVariable { .. } => "E0104",
            WrongRole { .. } => "E0105",
            UnknownTermSet { .. } => "E0106",
            UnknownShape { .. } => "E0107",
            ShapeArity { .. } => "E0108",
            ShapePairs { .. } => "E0125",
            UnknownOperator { .. } => "E0130",
            MidpointsNotACount { .. } => "E0131",
            NeedsAggregateFusion { .. } => "E0133",
            UnsupportedConclusionHedge { .. } => "E0134",
            UnknownWeightedType { .. } => "E0135",
            UnknownLock { .. } => "E0132",
            UnknownBehaviour { .. } => "E0109",
            MissingFromPriority { .. } => "E0110",
            UnknownStrategy { .. } => "E0111",
            UnknownTiebreak { .. } => "E0112",
            MissingTiebreak { .. } => "E0113",
            MissingFusion => "E0114",
            MissingPriority => "E0115",
            NotInStrategy { .. } => "E0121",
            UnknownCombine { .. } => "E0122",
            UnknownDefuzzifier { .. } => "E0123",
            MissingDefaultFusion => "E0124",
            RepeatedColumn { .. } => "E0116",
            RowCells { .. } => "E0117",
            StepOnInput { .. } => "E0118",
            MissingStep { .. } => "E0119",
            RepeatedSetting { .. } => "E0120",
            UnknownParameter { .. } => "E0140",
            ParameterInDeclaration { .. } => "E0141",
            UnknownFormulaFunction { .. } => "E0143",
            FormulaArity { .. } => "E0144",
            UnknownFormulaName { .. } => "E0145",
            FormulaSyntax { .. } => "E0519",
            FormulaDivisionByZero { .. } => "E0218",
            ParameterOutOfRange { .. } => "E0216",
            EmptyParameterRange { .. } => "E0217",
            NotFinite => "E0201",
            SigmaNotPositive { .. } => "E0202",
            ZeroSlope => "E0203",
            ParametersOutOfOrder { .. } => "E0204",
            EmptyUniverse { .. } => "E0205",
            StepNotPositive { .. } => "E0206",
            TooManyPoints { .. } => "E0207",
            OutOfUnitRange { .. } => "E0208",
            BadValue { .. } => "E0301",
            UnknownColumn { .. } => "E0302",
            MissingColumns { .. } => "E0303",
            RowWidth { .. } => "E0304",
            ScenarioSyntax { .. } => "E0401",
            ScenarioInvalid { .. } => "E0402",
            MapInvalid { .. } => "E0403",
            ControllersInvalid { .. } => "E0404",
            TooLarge { .. } => "E0209",
            FllUnsupported { .. } | FllUnknownTermClass { .. } => "E0501",
            FllSyntax { .. } => "E0502",
            FllUnknownName { .. } => "E0503",
            FllDuplicate { .. } => "E0504",
            FisUnsupported { .. } => "E0511",
            FisSyntax { .. } => "E0512",
            FisCount { .. } => "E0513",
            FisIndex { .. } => "E0514",
            FisMissing { .. } => "E0515",
            FisDuplicate { .. } => "E0516",
            FisDiffers { .. } => "E0517",
            FisIrregular { .. } => "E0518",
            FclUnsupported { .. } => "E0531",
            FclSyntax { .. } => "E0532",
            FclUnknownName { .. } => "E0533",
            FclDuplicate { .. } => "E0534",
            FclConflict { .. } => "E0535",
            FclMixedAndOr => "E0536",
            LinearOnInput { .. } => "E0210",
            LinearNotWeighted { .. } => "E0211",
            WeightedOutsideAggregate { .. } => "E0212",
            MixedWeightedTerms { .. } => "E0213",
            TsukamotoNotMonotonic { .. } => "E0214",
            LinearArity { .. } => "E0215",
        }
    }

    /// The headline, the caret label and the help line.
    fn texts(&self) -> (String, String, Option<String>) {
        use Problem::*;
        match self {
            Syntax { expected, found } => {
                let word = found.trim_matches('`');
                let typo = misspelt_keyword(word, KEYWORDS)
                    .filter(|_| found.starts_with('`'))
                    .map(|near| format!("did you mean `{near}`?"));
                let unclosed = expected
                    .iter()
                    .any(|e| e == "`}`")
                    .then(|| "if the block ends here, its closing `}` is missing".to_string());
                (
                    format!("expected {}, found {found}", one_of(expected)),
                    format!("expected {}", one_of(expected)),
                    typo.or(unclosed),
                )
            }
            NotUtf8 => (
                "the file is not UTF-8 text".into(),
                "this byte is not valid UTF-8".into(),
                Some("rule files are plain UTF-8 text; is this the right file?".into()),
            ),
            TooManyHedges { limit } => (
                format!("more than {limit} hedges on one term"),
                "one hedge too many".into(),
                Some(format!(
                    "each hedge nests the condition one level deeper: keep at most {limit}"
                )),
            ),
            NotAController { missing } => (
                format!("the file is not a controller: it has {missing}"),
                "nothing here decides a command".into(),
                Some("a controller needs at least one output and one behaviour with a rule; `bbfm eval`, `sim` and `export` refuse this file".into()),
            ),
            TooDeep { limit } => (
                format!("brackets or `not`s nested more than {limit} deep"),
                "too deep".into(),
                Some("split the expression into simpler rules".into()),
            ),
            Duplicate { what, name } => (
                format!("the {what} `{name}` is defined more than once"),
                "defined again here".into(),
                Some(format!(
                    "rename or remove one of the two definitions of `{name}`"
                )),
            ),
            UnknownTerm {
                term,
                variable,
                known,
                rule,
            } => (
                format!("unknown term `{term}` for `{variable}`{}", in_rule(rule)),
                format!("`{variable}` has no term `{term}`"),
                Some(
                    match crate::suggest::closest(term, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!("the terms of `{variable}` are {}", list(known)),
                    },
                ),
            ),
            TermOfOtherVariable {
                term,
                variable,
                owner,
                rule,
            } => (
                format!(
                    "term `{term}` belongs to `{owner}`, not to `{variable}`{}",
                    in_rule(rule)
                ),
                format!("not a term of `{variable}`"),
                Some(format!(
                    "use a term of `{variable}` here, or move this cell to the `{owner}` column"
                )),
            ),
            UnknownVariable { name, role, known } => (
                format!("unknown {role} variable `{name}`"),
                "not declared".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None if known.is_empty() => {
                            format!("declare it with `{role} {name} in [min, max] ...`")
                        }
                        None => format!("the {role} variables are {}", list(known)),
                    },
                ),
            ),
            WrongRole {
                name,
                expected,
                actual,
            } => (
                format!("`{name}` is an {actual} variable, but an {expected} is needed here"),
                format!("an {actual}"),
                Some(format!(
                    "conditions read inputs and conclusions set outputs; declare `{name}` as an {expected} or move it"
                )),
            ),
            UnknownTermSet { name, known } => (
                format!("unknown term set `{name}`"),
                "no `terms` block has this name".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!("declare it with `terms {name} {{ ... }}`"),
                    },
                ),
            ),
            UnknownShape { name } => (
                format!("unknown shape `{name}`"),
                "not a membership function".into(),
                Some(
                    match crate::suggest::closest(
                        name,
                        crate::membership::SHAPES.iter().map(|row| row.bbfm),
                    ) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!(
                            "the shapes are {}",
                            list(
                                &crate::membership::SHAPES
                                    .iter()
                                    .map(|row| row.bbfm.to_string())
                                    .collect::<Vec<_>>()
                            )
                        ),
                    },
                ),
            ),
            ShapeArity {
                shape,
                parameters,
                found,
            } => (
                format!(
                    "`{shape}` takes {} parameter{}, found {found}",
                    parameters.len(),
                    if parameters.len() == 1 { "" } else { "s" }
                ),
                format!("{found} given"),
                Some(format!("write `{shape}({})`", parameters.join(", "))),
            ),
            UnknownOperator {
                setting,
                name,
                known,
            } => (
                format!("unknown {setting} operator `{name}`"),
                "not an operator".into(),
                Some(match crate::suggest::closest(name, known.iter().copied()) {
                    Some(near) => format!("did you mean `{near}`?"),
                    None => format!("the operators are {}", list(&known.iter().map(|k| k.to_string()).collect::<Vec<_>>())),
                }),
            ),
            MidpointsNotACount { found, limit } => (
                format!("`midpoints` needs a whole number of cells, found {found}"),
                "not a count".into(),
                Some(format!("write a whole number from 1 to {limit}")),
            ),
            NeedsAggregateFusion { construct } => (
                format!("{construct} needs the aggregate fusion"),
                "only an aggregate fusion evaluates this".into(),
                Some("this is a fuzzylite engine's construct: use `fusion aggregate { ... }`, or write the rule without it".into()),
            ),
            UnsupportedConclusionHedge { hedge } => (
                format!("`{hedge}` cannot qualify a conclusion"),
                "not a conclusion hedge".into(),
                Some(format!("a conclusion takes {}", quoted(Hedge::bbfm_names()))),
            ),
            UnknownWeightedType { name } => (
                format!("unknown weighted type `{name}`"),
                "not a type".into(),
                Some(did_you_mean(name, WeightedType::bbfm_names()).unwrap_or_else(|| {
                    format!("write {}", quoted(WeightedType::bbfm_names()))
                })),
            ),
            UnknownLock { name } => (
                format!("unknown lock `{name}`"),
                "not a lock".into(),
                Some("write `lock OUTPUT previous` or `lock OUTPUT range`".into()),
            ),
            ShapePairs { shape, found } => (
                format!("`{shape}` takes (x, y) pairs, found {found} number{}", if *found == 1 { "" } else { "s" }),
                if found % 2 == 1 { "one number short of a pair".into() } else { "no points".into() },
                Some(format!("write `{shape}(x1, y1, x2, y2, ...)` with x ascending")),
            ),
            UnknownBehaviour { name, known } => (
                format!("unknown behaviour `{name}`"),
                "no behaviour has this name".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!("the behaviours are {}", list(known)),
                    },
                ),
            ),
            MissingFromPriority { behaviour } => (
                format!("behaviour `{behaviour}` is missing from the priority order"),
                "every behaviour must have a rank".into(),
                Some(format!("add `{behaviour}` to the `priority` line")),
            ),
            UnknownStrategy { name } => (
                format!("unknown fusion strategy `{name}`"),
                "not a fusion strategy".into(),
                Some(match crate::suggest::closest(name, Strategy::bbfm_names()) {
                    Some(near) => format!("did you mean `{near}`?"),
                    None => format!(
                        "the strategies are {}",
                        one_of_described(Strategy::all().map(|s| (s.name(), s.summary())))
                    ),
                }),
            ),
            UnknownTiebreak { name } => (
                format!("unknown tie-break `{name}`"),
                "not a tie-break".into(),
                Some(
                    did_you_mean(name, TieBreak::bbfm_names()).unwrap_or_else(|| {
                        format!("the tie-breaks are {}", listed(TieBreak::bbfm_names()))
                    }),
                ),
            ),
            MissingTiebreak { output } => (
                format!("no tie-break for output `{output}`"),
                "in this fusion block".into(),
                Some(format!("add e.g. `tiebreak {output} largest`")),
            ),
            MissingFusion => (
                "the file has behaviours but no `fusion` block".into(),
                "this behaviour's output is never fused".into(),
                Some("add `fusion lexicographic { priority ...  tiebreak ... }`".into()),
            ),
            MissingPriority => (
                "the fusion block has no `priority` order".into(),
                "needs `priority a > b > ...`".into(),
                Some("list every behaviour, most important first".into()),
            ),
            NotInStrategy {
                statement,
                strategy,
            } => (
                format!("`{statement}` does not belong in a `{strategy}` fusion"),
                format!("not a setting of `{strategy}`"),
                Some(strategy.settings().to_string()),
            ),
            UnknownCombine { name } => (
                format!("unknown combine mode `{name}`"),
                "not a combine mode".into(),
                Some(
                    match crate::suggest::closest(name, Combine::bbfm_names()) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => one_of_described(Combine::all().map(|c| (c.name(), c.summary()))),
                    },
                ),
            ),
            UnknownDefuzzifier { name, weighted } => (
                format!("unknown defuzzifier `{name}`"),
                "not a defuzzifier".into(),
                Some({
                    let known: Vec<&str> = Defuzzifier::all()
                        .filter(|d| *weighted || !d.is_weighted())
                        .map(Defuzzifier::name)
                        .collect();
                    let known = known.into_iter();
                    did_you_mean(name, known.clone()).unwrap_or_else(|| {
                        format!("the defuzzifiers are {}", listed(known))
                    })
                }),
            ),
            MissingDefaultFusion => (
                "the file has named fusions but no default `fusion` block".into(),
                "a named alternative".into(),
                Some("add an unnamed `fusion lexicographic { ... }` (or `fusion blend { ... }`): the fusion used unless another is selected".into()),
            ),
            RepeatedColumn { name } => (
                format!("`{name}` appears twice among the columns"),
                "repeated".into(),
                Some("each variable gets one column".into()),
            ),
            RowCells {
                side,
                expected,
                found,
            } => (
                format!(
                    "this row has {found} {side} cell{}, the table has {expected} {side} column{}",
                    if *found == 1 { "" } else { "s" },
                    if *expected == 1 { "" } else { "s" }
                ),
                format!("{found} cell{}", if *found == 1 { "" } else { "s" }),
                Some(format!("write one term or `-` per {side} column")),
            ),
            StepOnInput { name } => (
                format!("input `{name}` has a step"),
                "inputs are continuous".into(),
                Some("remove the step, or declare the variable as an `output`".into()),
            ),
            MissingStep { name } => (
                format!("output `{name}` has no step"),
                "the engine needs a discrete domain".into(),
                Some("add e.g. `step 0.01` after the universe".into()),
            ),
            RepeatedSetting { setting } => (
                format!("`{setting}` is set more than once"),
                "set again here".into(),
                Some("keep one".into()),
            ),
            UnknownFormulaFunction { name } => (
                format!("unknown function `{name}` in a formula"),
                "not a function of formulas".into(),
                Some(
                    match crate::suggest::closest(
                        name,
                        crate::membership::formula::Op::function_names(),
                    ) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!(
                            "the functions are {}",
                            crate::membership::formula::Op::function_names()
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    },
                ),
            ),
            FormulaArity { function, expected, found } => (
                format!(
                    "`{function}` takes {expected} argument{}, found {found}",
                    if *expected == 1 { "" } else { "s" }
                ),
                format!("expected {expected}"),
                None,
            ),
            UnknownFormulaName { name, known } => (
                format!("unknown name `{name}` in a formula"),
                "neither `x` nor a variable".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => "a formula reads `x` (the term's argument) and the variables by name".into(),
                    },
                ),
            ),
            FormulaSyntax { why } => (
                format!("a formula fuzzylite cannot read: {why}"),
                "here".into(),
                Some("fuzzylite's formulas: numbers, names, `+ - * / % ^`, `~` and `!` before an operand, `and`, `or` and its functions with brackets (`sin(x)`, `lt(x, 1)`)".into()),
            ),
            FormulaDivisionByZero { term } => (
                format!("the function term `{term}` divides by zero"),
                "this divisor is always 0".into(),
                Some("the term would be infinite or NaN wherever this part is evaluated".into()),
            ),
            UnknownParameter { name, known } => (
                format!("unknown parameter `{name}`"),
                "no `param` declares this name".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!(
                            "declare it with `param {name} = VALUE in [MIN, MAX]`, or write a number"
                        ),
                    },
                ),
            ),
            ParameterInDeclaration { name } => (
                format!("a parameter's value and range are plain numbers, but this names `{name}`"),
                "a parameter".into(),
                Some("write the number itself here; parameters are used in terms, universes and settings".into()),
            ),
            ParameterOutOfRange {
                name,
                value,
                min,
                max,
            } => (
                format!(
                    "parameter `{name}` is {}, outside its range [{}, {}]",
                    short(*value),
                    short(*min),
                    short(*max)
                ),
                "outside the range".into(),
                Some(format!(
                    "give `{name}` a value from {} to {}, or widen the range",
                    short(*min),
                    short(*max)
                )),
            ),
            EmptyParameterRange { name, min, max } => (
                format!(
                    "the range [{}, {}] of parameter `{name}` is empty",
                    short(*min),
                    short(*max)
                ),
                "min must be below max".into(),
                Some("write `[MIN, MAX]` with MIN < MAX".into()),
            ),
            NotFinite => (
                "this number is not finite".into(),
                "NaN or infinite".into(),
                Some("write a finite number".into()),
            ),
            SigmaNotPositive { sigma } => (
                format!("gaussian sigma must be positive, found {sigma}"),
                "sigma".into(),
                Some("sigma is the width of the bell: use a value above 0".into()),
            ),
            ZeroSlope => (
                "sigmoid slope is 0, so the term is 0.5 everywhere".into(),
                "slope".into(),
                Some("a positive slope rises, a negative one falls".into()),
            ),
            ParametersOutOfOrder { shape, order } => (
                format!("the parameters of `{shape}` are out of order"),
                format!("needs {order}"),
                Some(format!("reorder the parameters so that {order}")),
            ),
            EmptyUniverse { min, max } => (
                format!("the universe [{min}, {max}] is empty"),
                "min must be below max".into(),
                Some("write `[min, max]` with min < max".into()),
            ),
            StepNotPositive { step } => (
                format!("step must be positive, found {step}"),
                "step".into(),
                Some("use e.g. `step 0.01`".into()),
            ),
            TooManyPoints { points } => (
                format!("this step gives {points:.0} grid points, more than {MAX_GRID_POINTS}"),
                "step too small".into(),
                Some("use a larger step".into()),
            ),
            OutOfUnitRange { setting, value } => (
                format!("`{setting}` must lie in [0, 1], found {value}"),
                "out of range".into(),
                Some(format!("{setting} is a membership degree")),
            ),
            BadValue { column, text } => (
                format!("`{text}` is not a number (column `{column}`)"),
                if text.eq_ignore_ascii_case("nan") {
                    "NaN is not a valid input".into()
                } else {
                    "not a number".into()
                },
                Some("write a decimal number such as `0.5` or `-1e-3`".into()),
            ),
            UnknownColumn { name, known } => (
                format!("`{name}` is not an input of the controller"),
                "unknown column".into(),
                Some(
                    match crate::suggest::closest(name, known.iter().map(String::as_str)) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!("the inputs are {}", list(known)),
                    },
                ),
            ),
            MissingColumns { names } => (
                format!(
                    "no column for input{} {}",
                    if names.len() == 1 { "" } else { "s" },
                    list(names)
                ),
                "in this header".into(),
                Some("add one column per input; the header names the inputs".into()),
            ),
            ScenarioSyntax { message } => (
                message
                    .lines()
                    .next()
                    .unwrap_or("malformed scenario")
                    .trim()
                    .to_string(),
                "here".into(),
                Some("see scenarios/README.md for the keys a scenario takes".into()),
            ),
            ScenarioInvalid {
                message,
                label,
                help,
            } => (message.clone(), label.clone(), Some(help.clone())),
            MapInvalid { message, help } => (message.clone(), "here".into(), Some(help.clone())),
            ControllersInvalid { message, help } => (
                message
                    .lines()
                    .next()
                    .unwrap_or("malformed")
                    .trim()
                    .to_string(),
                "here".into(),
                Some(help.clone()),
            ),
            FllUnsupported { construct } => (
                format!("bbfm cannot import {construct} yet"),
                "not supported".into(),
                Some("the FLL subset bbfm reads is listed in README's section `fuzzylite engines (FLL)`".into()),
            ),
            FllUnknownTermClass { class } => (
                format!("bbfm cannot import the term shape `{class}` yet"),
                "not a term class of fuzzylite's".into(),
                Some(
                    match crate::suggest::closest(class, fuzzylite_term_classes()) {
                        Some(near) => format!("did you mean `{near}`?"),
                        None => format!(
                            "fuzzylite's term classes are {}",
                            fuzzylite_term_classes().collect::<Vec<_>>().join(", ")
                        ),
                    },
                ),
            ),
            FllSyntax { expected, found } => (
                format!("expected {expected}, found `{found}`"),
                format!("expected {expected}"),
                None,
            ),
            FllUnknownName { what, name } => (
                format!("unknown {what} `{name}`"),
                format!("no {what} of this name"),
                None,
            ),
            FllDuplicate { what, name } => (
                format!("the {what} `{name}` is declared more than once"),
                "declared again here".into(),
                Some(format!("rename or remove one of the declarations of `{name}`")),
            ),
            TooLarge { what, limit } => (
                format!("the controller has too many {what}: more than {limit}"),
                "the limit is reached here".into(),
                Some("split the controller, or use coarser output steps".into()),
            ),
            RowWidth { expected, found } => (
                format!("this row has {found} fields, the header has {expected}"),
                "here".into(),
                Some("give one value per header column".into()),
            ),
            FisUnsupported { construct } => (
                format!("bbfm cannot import {construct} yet"),
                "not supported".into(),
                Some(
                    "bbfm reads Mamdani, Sugeno, Tsukamoto and hybrid FIS files with MATLAB's built-in membership functions and methods and fuzzylite's extensions"
                        .into(),
                ),
            ),
            FisSyntax { expected, found } => (
                format!("expected {expected}, found `{found}`"),
                format!("expected {expected}"),
                None,
            ),
            FisCount {
                what,
                expected,
                found,
            } => (
                format!("expected {expected} {what}, found {found}"),
                format!("found {found}"),
                None,
            ),
            FisIndex {
                variable,
                index,
                count,
            } => (
                format!(
                    "membership function {index} of {variable} does not exist: it has {count}"
                ),
                format!("1 to {count}, 0 for none"),
                None,
            ),
            FisMissing { what, place } => (
                format!("{place} has no {what}"),
                format!("{what} missing"),
                None,
            ),
            FisDuplicate { what } => (
                format!("{what} is given twice"),
                "again here".into(),
                None,
            ),
            FisDiffers {
                construct,
                difference,
            } => (
                format!("bbfm evaluates {construct} differently from MATLAB"),
                "not MATLAB's numbers".into(),
                Some(difference.clone()),
            ),
            FisIrregular {
                construct,
                tool,
                reading,
            } => (
                format!("{construct}: bbfm reads it as {tool}"),
                format!("read as {tool}"),
                Some(reading.clone()),
            ),
            FclUnsupported { construct } => (
                format!("bbfm cannot import {construct} yet"),
                "not supported".into(),
                Some("the FCL subset bbfm reads is listed in the docs of `src/interchange/fcl/mod.rs`".into()),
            ),
            FclSyntax { expected, found } => (
                format!("expected {expected}, found {found}"),
                format!("expected {expected}"),
                None,
            ),
            FclUnknownName { what, name } => (
                format!("unknown {what} `{name}`"),
                format!("no {what} of this name is declared"),
                None,
            ),
            FclDuplicate { what, name } => (
                format!("the {what} `{name}` is declared more than once"),
                "declared again here".into(),
                Some(format!("rename or remove one of the declarations of `{name}`")),
            ),
            FclConflict { setting, output } => (
                format!("`{setting}` of the output `{output}` is set twice, differently"),
                "disagrees with an earlier setting".into(),
                Some(format!("give `{setting}` of `{output}` once")),
            ),
            FclMixedAndOr => (
                "`AND` and `OR` mixed without brackets".into(),
                "`AND` binds tighter here".into(),
                Some("bbfm and fuzzylite bind `AND` tighter than `OR`, jFuzzyLogic reads left to right: add brackets".into()),
            ),
            LinearOnInput { term, shape: "linear" } => (
                format!("the input term `{term}` is `linear`, a value computed from the inputs"),
                "not a membership function".into(),
                Some("`linear(c1, ..., cn, c0)` is a Takagi-Sugeno conclusion: put it on an output with a weighted defuzzifier".into()),
            ),
            LinearOnInput { term, .. } => (
                format!("the input term `{term}` is a `function` reading variables, a value computed from them"),
                "not a membership function".into(),
                Some("a formula that reads variables is a Takagi-Sugeno conclusion: put it on an output with a weighted defuzzifier, or read only `x`".into()),
            ),
            LinearNotWeighted { term, why, shape: "linear" } => (
                format!("the output term `{term}` is `linear`, but {why}"),
                "no weighted defuzzifier evaluates this term".into(),
                Some("a `linear` term is a Takagi-Sugeno conclusion: only an imported engine's aggregate fusion with WeightedAverage or WeightedSum (not Tsukamoto) evaluates it".into()),
            ),
            LinearNotWeighted { term, why, .. } => (
                format!("the output term `{term}` is a `function` reading variables, but {why}"),
                "no weighted defuzzifier evaluates this term".into(),
                Some("a formula that reads variables is a Takagi-Sugeno conclusion: only an imported engine's aggregate fusion with WeightedAverage or WeightedSum evaluates it; a formula of `x` alone is a membership function anywhere".into()),
            ),
            WeightedOutsideAggregate { output, defuzzifier, fusion } => (
                format!("output `{output}` is defuzzified by `{defuzzifier}` in a {fusion} fusion"),
                "here".into(),
                Some("weighted defuzzifiers need no set and belong to an imported engine's aggregate fusion; use centroid, bisector or a maximum".into()),
            ),
            MixedWeightedTerms { output, first, second } => (
                format!("the rules on output `{output}` conclude on {first} and {second} terms, so its weighted defuzzifier's type cannot be inferred"),
                "Automatic type".into(),
                Some("name the type (`WeightedAverage TakagiSugeno` or `Tsukamoto`) or conclude on one kind of term".into()),
            ),
            TsukamotoNotMonotonic { term, shape } => (
                format!("the Tsukamoto output term `{term}` is a `{shape}`, which is not monotonic"),
                "no x for a degree".into(),
                Some("Tsukamoto terms are ramp, sigmoid, sshape, zshape, concave or arc".into()),
            ),
            LinearArity { term, inputs, found } => (
                format!("the linear term `{term}` has {found} coefficient{}, the controller has {inputs} input{}", if *found == 1 { "" } else { "s" }, if *inputs == 1 { "" } else { "s" }),
                format!("expected {} numbers", inputs + 1),
                Some("write `linear(c1, ..., cn, c0)`: one coefficient per input, in input order, then the constant".into()),
            ),
        }
    }

    /// This problem as an error at `span`.
    pub fn at(self, span: Span) -> Diagnostic {
        let (code, name) = self.code();
        let (message, label, help) = self.texts();
        Diagnostic {
            severity: Severity::Error,
            code,
            name,
            message,
            span,
            label,
            notes: Vec::new(),
            help,
        }
    }
}

/// A value for a message: at most six decimals, trailing zeros dropped
/// (a range in degrees arrives in radians).
fn short(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}

fn in_rule(rule: &Option<String>) -> String {
    rule.as_ref()
        .map(|r| format!(" in rule {r}"))
        .unwrap_or_default()
}

fn one_of(items: &[String]) -> String {
    match items {
        [] => "something else".into(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

fn list(items: &[String]) -> String {
    let quoted: Vec<String> = items.iter().map(|i| format!("`{i}`")).collect();
    if quoted.is_empty() {
        "none".into()
    } else {
        quoted.join(", ")
    }
}

/// Sorts diagnostics by position so output is stable and reads top to bottom,
/// and drops repeats (a shared term set is checked once per variable using it).
pub fn sort(diagnostics: &mut Vec<Diagnostic>) {
    diagnostics.sort_by_key(|d| (d.span.start, d.span.end, d.code));
    diagnostics.dedup_by(|a, b| a.code == b.code && a.span == b.span && a.message == b.message);
}

/// Whether any of these is an error.
pub fn has_errors(diagnostics: &[Diagnostic]) -> bool {
    diagnostics.iter().any(Diagnostic::is_error)
}

/// "did you mean `x`?" for the name of `known` nearest to `name`, if any is near.
fn did_you_mean<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<String> {
    crate::suggest::closest(name, known).map(|near| format!("did you mean `{near}`?"))
}

/// `` `a`, `b`, `c` ``: every known name.
fn listed<'a>(names: impl Iterator<Item = &'a str>) -> String {
    list(&names.map(str::to_string).collect::<Vec<_>>())
}

/// `` `a` (what a is), `b` (...) or `c` (...) `` for a help line.
fn one_of_described<'a>(names: impl Iterator<Item = (&'a str, &'a str)>) -> String {
    let described: Vec<String> = names.map(|(n, what)| format!("`{n}` ({what})")).collect();
    one_of(&described)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_item_keywords_are_the_words_that_begin_an_item() {
        assert_eq!(
            super::ITEM_KEYWORDS,
            [
                "param",
                "keep",
                "terms",
                "input",
                "output",
                "behaviour",
                "fusion"
            ]
        );
    }
}
