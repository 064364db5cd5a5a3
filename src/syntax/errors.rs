//! Turns pest's failures into `Problem::Syntax` diagnostics that name tokens,
//! never grammar rules.

use super::grammar::Rule;
use crate::diagnostic::{Diagnostic, Problem};
use crate::source::Span;
use pest::error::{Error, ErrorVariant, InputLocation};

/// A diagnostic for a failed parse of a piece of `file` that starts at byte
/// `offset`; what was found is read from the whole file, so that the end of a
/// re-parsed piece shows as the token that follows it.
pub(crate) fn syntax_diagnostic(error: &Error<Rule>, file: &str, offset: usize) -> Diagnostic {
    let position = match error.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((start, _)) => start,
    };
    let mut expected: Vec<String> = match &error.variant {
        ErrorVariant::ParsingError { positives, .. } => positives
            .iter()
            .map(|rule| phrase(*rule).to_string())
            .filter(|p| !p.is_empty())
            .collect(),
        ErrorVariant::CustomError { message } => vec![message.clone()],
    };
    expected.sort();
    expected.dedup();
    // After a number, "`*` or `/`" and "`deg`" are always possible continuations;
    // naming them hides what is actually missing.
    let continuation = |e: &String| e == "`*` or `/`" || e == "`deg`";
    if expected.iter().any(|e| !continuation(e)) {
        expected.retain(|e| !continuation(e));
    }
    let start = offset + position;
    if let Some(better) = missing_piece(file, start) {
        return better;
    }
    let (found, width) = found_at(file, start);
    Problem::Syntax { expected, found }.at(Span::new(start, start + width))
}

/// The words of the line before `position`, last first.
fn words_before(file: &str, position: usize) -> Vec<&str> {
    let line_start = file[..position].rfind('\n').map_or(0, |i| i + 1);
    let line = file[line_start..position].split('#').next().unwrap_or("");
    line.split_whitespace().rev().collect()
}

/// Two mistakes whose first failure names the wrong token: a conclusion
/// after another without a comma (`then u is S omega is Z` fails at
/// `omega`), and a connective with no condition after it (`if d_r is C and
/// then u is S` reads `then` as a variable and fails at `u`).
fn missing_piece(file: &str, position: usize) -> Option<Diagnostic> {
    let file_at = file.get(position..)?;
    let next: String = file_at
        .trim_start_matches([' ', '\t'])
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    let before = words_before(file, position);
    // `if x is A and then ...`: `then` was taken for a variable.
    if let [then, connective, ..] = before.as_slice()
        && *then == "then"
        && ["and", "or", "not", "if"].contains(connective)
    {
        let at = file[..position].rfind("then")?;
        return Some(
            Problem::Syntax {
                expected: vec![format!(
                    "a condition `VARIABLE is TERM` after `{connective}`"
                )],
                found: "`then`".into(),
            }
            .at(Span::new(at, at + 4)),
        );
    }
    // `... then u is S omega is Z`: a conclusion just ended, another starts.
    let after_next = file_at.trim_start_matches([' ', '\t'])[next.len()..].trim_start();
    // Reversed words: the last `is` comes after the last `then` (a conclusion
    // of this rule), with a term after it.
    let last = |word: &str| before.iter().position(|w| *w == word);
    let conclusion_ended =
        matches!((last("is"), last("then")), (Some(is), Some(then)) if is > 0 && is < then);
    if !next.is_empty() && after_next.starts_with("is ") && conclusion_ended {
        let at = position + (file_at.len() - file_at.trim_start_matches([' ', '\t']).len());
        return Some(
            Problem::Syntax {
                expected: vec!["`,` between two conclusions (`then u is S, omega is Z`)".into()],
                found: format!("`{next}`"),
            }
            .at(Span::new(at, at + next.len())),
        );
    }
    None
}

/// What is at `position` of the file, in words, and how many bytes to underline.
/// Spaces are skipped; at a line end, so are further blank and comment lines
/// when the line itself is complete ("found `fusion`" for a missing `}`).
pub(crate) fn found_at(file: &str, position: usize) -> (String, usize) {
    let rest = file.get(position..).unwrap_or("");
    let skipped = rest.len() - rest.trim_start_matches([' ', '\t']).len();
    let rest = &rest[skipped..];
    let Some(first) = rest.chars().next() else {
        return ("end of file".into(), 0);
    };
    if first == '\n' || first == '\r' {
        return ("end of line".into(), 0);
    }
    if first.is_alphanumeric() || first == '_' || first == '.' {
        let word: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '.')
            .take(40)
            .collect();
        return (format!("`{word}`"), word.len());
    }
    (format!("`{}`", first.escape_debug()), first.len_utf8())
}

fn phrase(rule: Rule) -> &'static str {
    use Rule::*;
    match rule {
        EOI => "end of file",
        lbrace | term_block => "`{`",
        rbrace => "`}`",
        lparen => "`(`",
        rparen => "`)`",
        lbrack | universe => "`[`",
        rbrack => "`]`",
        comma => "`,`",
        colon => "`:`",
        equals => "`=`",
        arrow => "`=>`",
        greater => "`>`",
        name | ident => "a name",
        number | factor | float | minus | kw_pi | kw_inf | param_ref | reserved => "a number",
        kw_param | param_decl => "`param`",
        param_range => "`[`",
        kw_keep | keep_coverage => "`keep`",
        kw_coverage => "`coverage`",
        degrees => "`deg`",
        mul_op => "`*` or `/`",
        kw_terms => "`terms`",
        kw_input => "`input`",
        kw_output => "`output`",
        kw_behaviour => "`behaviour`",
        kw_fusion => "`fusion`",
        kw_in => "`in`",
        kw_step | step_clause => "`step`",
        kw_midpoints | midpoints_clause => "`midpoints`",
        operator_stmt | operator_kind => "an operator (`conjunction`, ...)",
        hedge => "a hedge (`not`, `very`, `somewhat`, `extremely`, `seldom`, `any`)",
        kw_aggregation | aggregation_stmt => "`aggregation`",
        kw_default | default_stmt => "`default`",
        kw_lock | lock_stmt => "`lock`",
        kw_weighted | weighted_stmt => "`weighted`",
        kw_activation | activation_stmt => "`activation`",
        kw_uses | uses_clause => "`uses`",
        kw_threshold | threshold_stmt => "`threshold`",
        kw_table | table => "`table`",
        kw_rule | rule_stmt => "`rule`",
        kw_if => "`if`",
        kw_then => "`then`",
        kw_and => "`and`",
        kw_or => "`or`",
        kw_not => "`not`",
        kw_is => "`is`",
        kw_with | weight_clause => "`with`",
        kw_partial | partial_stmt => "`partial`",
        kw_allow | allow_stmt => "`allow`",
        allow_attribute => "`@allow(...)`",
        lint_list | lint_list_inline => "`(`",
        lint_name => "a lint name",
        kw_priority | priority_stmt => "`priority`",
        kw_tolerance | tolerance_stmt => "`tolerance`",
        kw_tiebreak | tiebreak_stmt => "`tiebreak`",
        kw_context | context_stmt => "`context`",
        kw_combine | combine_stmt => "`combine`",
        kw_defuzzify | defuzzify_stmt => "`defuzzify`",
        fusion_label => "a fusion name `NAME:`",
        item_keyword | term_set | input_decl | output_decl | behaviour | fusion => {
            "an item (`param`, `terms`, `input`, `output`, `behaviour` or `fusion`)"
        }
        term_def => "a term definition `NAME = shape(...)`",
        shape => "a shape",
        columns => "`(`",
        row | cells => "a row `cells => cells`",
        cell => "a term (or `-`)",
        dont_care => "`-`",
        row_label => "a rule label",
        expr | conjunction | negation | is_test => "a condition `VARIABLE is TERM`",
        consequent => "a conclusion `VARIABLE is TERM`",
        // The catch-alls fail only where a real statement could not start
        // either; the statements themselves are already among the positives.
        bad_behaviour_stmt | bad_fusion_stmt | bad_term_def | bad_row => "",
        item_alone => "an item (`param`, `terms`, `input`, `output`, `behaviour` or `fusion`)",
        term_def_alone => "a term definition `NAME = shape(...)`",
        behaviour_stmt_alone => {
            "`threshold`, `table`, `rule` or an operator (`conjunction NAME` on one line)"
        }
        row_alone => "a row `cells => cells`",
        fusion_stmt_alone => {
            "a fusion statement (`priority`, `tolerance`, `tiebreak`, `context`, `combine`, `defuzzify`, `aggregation`, `weighted`, `activation`, `default` or `lock`, each with its words on one line)"
        }
        // Silent rules and entry points never reach an error report; a phrase anyway.
        _ => "a statement",
    }
}
