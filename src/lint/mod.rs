//! Stage 3b: the linter. Finds what is wrong with a rule base before it runs:
//! rules that duplicate, contradict or shadow each other, gaps in coverage,
//! dead rules, unused or malformed terms, behaviours that can never matter.
//!
//! Each lint lives in its own file with its documentation (What it does / Why
//! is this bad? / Example), a stable code and a kebab-case name; [`LINTS`]
//! lists them all. A lint reads the IR and the compiled tables through a
//! [`Context`] and returns findings; this module applies levels, `allow`
//! attributes and command-line overrides, and turns findings into diagnostics.

mod behaviour_never_narrows;
mod conflicting_rules;
mod constant_behaviour;
mod constant_context;
pub mod context;
mod controller_coverage_gap;
mod coverage;
mod coverage_gap;
mod dead_rule;
mod discontinuous_rules;
mod duplicate_rules;
mod explained;
mod near_duplicate_terms;
mod overlapping_conflict;
mod shadowed_rule;
mod term_outside_universe;
mod term_set_gap;
mod terms_out_of_order;
mod unused_parameter;
mod unused_term;
mod unused_variable;
mod weak_coverage;

pub use context::{Context, Settings};
pub use explained::without_explained;

use crate::compile::Tables;
use crate::diagnostic::{Diagnostic, Severity};
use crate::ir::Controller;
use crate::source::Span;

/// How a lint's findings are reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Level {
    /// Not reported.
    Allow,
    /// Reported as a note; never fails a run.
    Hint,
    Warn,
    /// Reported as an error.
    Deny,
}

/// A lint: its identity, its documentation and its check.
pub struct Lint {
    pub code: &'static str,
    pub name: &'static str,
    pub default: Level,
    /// One line for listings.
    pub summary: &'static str,
    /// What it does / Why is this bad? / Example, for `bbfm explain`.
    pub doc: &'static str,
    /// Pushes what it finds into the sink, which silences allowed findings
    /// and keeps at most [`MAX_FINDINGS`] of them.
    pub check: fn(&Context, &mut Findings),
}

/// One thing a lint found.
#[derive(Debug, Clone)]
pub struct Finding {
    pub span: Span,
    pub message: String,
    pub label: String,
    pub help: Option<String>,
    pub notes: Vec<(Span, String)>,
    /// The behaviour (and rule) it is about, for `allow` attributes.
    pub behaviour: Option<usize>,
    pub rule: Option<usize>,
    /// The other rule of a pair (a conflict, a shadowing): an `@allow` on
    /// either rule silences the finding.
    pub partner: Option<usize>,
}

impl Finding {
    pub fn new(span: Span, message: impl Into<String>, label: impl Into<String>) -> Self {
        Finding {
            span,
            message: message.into(),
            label: label.into(),
            help: None,
            notes: Vec::new(),
            behaviour: None,
            rule: None,
            partner: None,
        }
    }

    pub fn help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    pub fn note(mut self, span: Span, text: impl Into<String>) -> Self {
        self.notes.push((span, text.into()));
        self
    }

    pub fn about(mut self, behaviour: usize, rule: Option<usize>) -> Self {
        self.behaviour = Some(behaviour);
        self.rule = rule;
        self
    }

    /// About two rules of one behaviour; allowing the lint on either silences it.
    pub fn about_pair(mut self, behaviour: usize, rule: usize, partner: usize) -> Self {
        self.behaviour = Some(behaviour);
        self.rule = Some(rule);
        self.partner = Some(partner);
        self
    }
}

/// At most this many findings of one lint are reported per file (after
/// `allow` attributes); the rest are counted and reported as one note,
/// "and 499,400 more L012 findings like these", placed after the last one shown.
pub const MAX_FINDINGS: usize = 100;

/// Where a lint puts its findings: silences those an `allow` attribute names,
/// keeps the first [`Findings::limit`] in the order the lint finds them and
/// counts the rest. Lints that can find very many check [`Findings::full`]
/// (or use [`Findings::pair`]) so as not to build the text of findings that are
/// only counted.
pub struct Findings<'c, 'a> {
    lint: &'c Lint,
    context: &'c Context<'a>,
    limit: usize,
    kept: Vec<Finding>,
    more: usize,
}

impl<'c, 'a> Findings<'c, 'a> {
    pub fn new(lint: &'c Lint, context: &'c Context<'a>, limit: usize) -> Self {
        Findings {
            lint,
            context,
            limit,
            kept: Vec::new(),
            more: 0,
        }
    }

    /// Whether an `allow` attribute silences a finding about these.
    fn silenced(
        &self,
        behaviour: Option<usize>,
        rule: Option<usize>,
        partner: Option<usize>,
    ) -> bool {
        behaviour.is_some_and(|b| {
            self.context.allowed(self.lint, b, rule)
                || partner.is_some_and(|p| self.context.allowed(self.lint, b, Some(p)))
        })
    }

    /// Whether the lint is allowed for the whole of a behaviour: it need not look there.
    pub fn allowed_in(&self, behaviour: usize) -> bool {
        self.context.allowed(self.lint, behaviour, None)
    }

    /// Whether no more findings are shown: the next ones are only counted.
    pub fn full(&self) -> bool {
        self.kept.len() >= self.limit
    }

    pub fn push(&mut self, finding: Finding) {
        if self.silenced(finding.behaviour, finding.rule, finding.partner) {
            return;
        }
        if self.full() {
            self.more += 1;
        } else {
            self.kept.push(finding);
        }
    }

    /// Counts a finding that is not shown (the sink is full) unless it is silenced.
    pub fn count(&mut self, behaviour: Option<usize>, rule: Option<usize>, partner: Option<usize>) {
        if !self.silenced(behaviour, rule, partner) {
            self.more += 1;
        }
    }

    /// A finding about two rules of a behaviour (see [`Finding::about_pair`]),
    /// built only if it is shown.
    pub fn pair(
        &mut self,
        behaviour: usize,
        rule: usize,
        partner: usize,
        make: impl FnOnce() -> Finding,
    ) {
        if self.silenced(Some(behaviour), Some(rule), Some(partner)) {
            return;
        }
        if self.full() {
            self.more += 1;
        } else {
            self.kept.push(make().about_pair(behaviour, rule, partner));
        }
    }

    /// The findings shown and how many more there were.
    pub fn finish(self) -> (Vec<Finding>, usize) {
        (self.kept, self.more)
    }
}

/// Every lint, in code order.
pub const LINTS: &[Lint] = &[
    duplicate_rules::LINT,
    conflicting_rules::LINT,
    overlapping_conflict::LINT,
    shadowed_rule::LINT,
    coverage_gap::LINT,
    controller_coverage_gap::LINT,
    dead_rule::LINT,
    unused_term::LINT,
    unused_variable::LINT,
    term_set_gap::LINT,
    term_outside_universe::LINT,
    near_duplicate_terms::LINT,
    terms_out_of_order::LINT,
    constant_behaviour::LINT,
    behaviour_never_narrows::LINT,
    discontinuous_rules::LINT,
    constant_context::LINT,
    unused_parameter::LINT,
    weak_coverage::LINT,
];

/// The pseudo-lint for `allow(...)` naming no lint.
pub const UNKNOWN_LINT: Lint = Lint {
    code: "L000",
    name: "unknown-lint",
    default: Level::Warn,
    summary: "an allow attribute names no lint",
    doc: "What it does: reports `allow(...)` and `@allow(...)` entries that name no lint.\n\nWhy is this bad? A misspelt lint name silences nothing, so the warning it was meant to silence comes back and the attribute misleads the reader.\n\nExample: `@allow(conflicting-rule)` (missing the final `s`).",
    check: unknown_lints,
};

/// A lint by code (`L002`) or name (`conflicting-rules`).
pub fn find(code_or_name: &str) -> Option<&'static Lint> {
    LINTS
        .iter()
        .chain(std::iter::once(&UNKNOWN_LINT))
        .find(|l| l.code.eq_ignore_ascii_case(code_or_name) || l.name == code_or_name)
}

/// Levels from the command line over the defaults; for one lint the last
/// override wins (`bbfm lint` adds `--allow`, then `--warn`, then `--deny`).
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub overrides: Vec<(&'static str, Level)>,
    /// `--deny warnings`: warnings become errors.
    pub deny_warnings: bool,
    pub settings: Settings,
    /// Findings shown per lint and file; `None` is [`MAX_FINDINGS`].
    pub max_findings: Option<usize>,
}

impl Options {
    /// Options with `allow`, `warn` and `deny` lints (codes or names; `deny`
    /// may say `warnings`, turning every warning into an error), later lists
    /// winning; or a message naming an unknown lint (with a did-you-mean).
    pub fn with_levels(
        allow: &[String],
        warn: &[String],
        deny: &[String],
        max_findings: Option<usize>,
    ) -> Result<Options, String> {
        let mut options = Options {
            max_findings,
            ..Options::default()
        };
        for (codes, level) in [
            (allow, Level::Allow),
            (warn, Level::Warn),
            (deny, Level::Deny),
        ] {
            for code in codes {
                if level == Level::Deny && code == "warnings" {
                    options.deny_warnings = true;
                    continue;
                }
                let lint = find(code).ok_or_else(|| {
                    match crate::suggest::closest(code, LINTS.iter().map(|l| l.name)) {
                        Some(near) => format!("`{code}` is not a lint; did you mean `{near}`?"),
                        None => format!(
                            "`{code}` is not a lint; `bbfm explain L001` ... `L019` describe them"
                        ),
                    }
                })?;
                options.overrides.push((lint.code, level));
            }
        }
        Ok(options)
    }

    fn level(&self, lint: &Lint) -> Level {
        let level = self
            .overrides
            .iter()
            .rev()
            .find(|(code, _)| *code == lint.code)
            .map(|(_, level)| *level)
            .unwrap_or(lint.default);
        if self.deny_warnings && level == Level::Warn {
            Level::Deny
        } else {
            level
        }
    }
}

/// The lints that run under these options, in code order (then L000): an
/// allowed lint does not run at all.
pub fn enabled(options: &Options) -> impl Iterator<Item = (&'static Lint, Level)> + '_ {
    LINTS
        .iter()
        .chain(std::iter::once(&UNKNOWN_LINT))
        .map(|lint| (lint, options.level(lint)))
        .filter(|(_, level)| *level != Level::Allow)
}

/// Runs every lint that is not allowed and returns its findings as
/// diagnostics: at most [`Options::max_findings`] per lint, then one note
/// counting the rest.
pub fn lint(controller: &Controller, tables: &Tables, options: &Options) -> Vec<Diagnostic> {
    let context = Context::new(controller, tables, options.settings);
    let limit = options.max_findings.unwrap_or(MAX_FINDINGS);
    let mut diagnostics = Vec::new();
    for (lint, level) in enabled(options) {
        let mut findings = Findings::new(lint, &context, limit);
        (lint.check)(&context, &mut findings);
        let (kept, more) = findings.finish();
        let last = kept.iter().map(|f| f.span).max_by_key(|s| (s.start, s.end));
        diagnostics.extend(kept.into_iter().map(|f| to_diagnostic(lint, level, f)));
        if more > 0 {
            diagnostics.push(omitted(lint, limit, more, last.unwrap_or_default()));
        }
    }
    crate::diagnostic::sort(&mut diagnostics);
    diagnostics
}

/// The note saying how many findings of a lint were left out, at the last one shown.
fn omitted(lint: &Lint, shown: usize, more: usize, span: Span) -> Diagnostic {
    Diagnostic {
        severity: Severity::Note,
        code: lint.code,
        name: lint.name,
        message: format!(
            "and {} more {} findings like these",
            thousands(more),
            lint.code
        ),
        span,
        label: format!(
            "{} {} findings are shown, the last here; {} more are not",
            thousands(shown),
            lint.code,
            thousands(more)
        ),
        notes: Vec::new(),
        help: Some(format!(
            "fix the ones shown and lint again, or silence the lint with `--allow {}`",
            lint.code
        )),
    }
}

/// `499,400`.
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

fn to_diagnostic(lint: &Lint, level: Level, finding: Finding) -> Diagnostic {
    Diagnostic {
        severity: match level {
            Level::Deny => Severity::Error,
            Level::Warn => Severity::Warning,
            Level::Hint | Level::Allow => Severity::Note,
        },
        code: lint.code,
        name: lint.name,
        message: finding.message,
        span: finding.span,
        label: finding.label,
        notes: finding.notes,
        help: finding.help,
    }
}

fn unknown_lints(context: &Context, findings: &mut Findings) {
    let known = || LINTS.iter().map(|l| l.name);
    for (b, behaviour) in context.controller.behaviours.iter().enumerate() {
        let names = behaviour
            .allow
            .iter()
            .chain(behaviour.rules.iter().flat_map(|r| &r.allow));
        for name in names {
            if find(&name.name).is_none() {
                let help = match crate::suggest::closest(&name.name, known()) {
                    Some(near) => format!("did you mean `{near}`?"),
                    None => "`bbfm explain CODE` lists what each lint does; `bbfm lint --help` lists the codes".into(),
                };
                findings.push(
                    Finding::new(
                        name.span,
                        format!("`{}` is not a lint", name.name),
                        "unknown lint",
                    )
                    .help(help)
                    .about(b, None),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests;
