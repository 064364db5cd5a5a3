//! The findings an error of the front end explains, left out of `bbfm lint`
//! on a file with errors. A rule with an error is dropped from the IR, so the
//! terms, variables and parameters only it used look unused (L008, L009,
//! L018) and a behaviour that lost rules may look constant, uncovered or
//! dead (L005, L007, L014, L015, L017), and the controller as a whole
//! uncovered (L006). Each lint left out this way is
//! counted in one note, so nothing disappears silently.

use super::{LINTS, thousands};
use crate::diagnostic::{Diagnostic, Severity};
use crate::ir::Controller;

/// Lints about what the rules use: any dropped rule may have used it.
const USAGE: &[&str] = &["L008", "L009", "L018"];

/// Lints about all behaviours together: explained by an error inside any.
const CONTROLLER: &[&str] = &["L006"];

/// Lints about one behaviour's rules: explained by an error inside that behaviour.
const BEHAVIOUR: &[&str] = &["L005", "L007", "L014", "L015", "L017"];

/// `findings` without those that `errors` explain, and one note per lint left out.
pub fn without_explained(
    controller: &Controller,
    errors: &[Diagnostic],
    findings: Vec<Diagnostic>,
) -> Vec<Diagnostic> {
    if errors.is_empty() {
        return findings;
    }
    // A behaviour's span is its name; its block runs to the next behaviour's.
    let mut starts: Vec<usize> = controller.behaviours.iter().map(|b| b.span.start).collect();
    starts.sort_unstable();
    let region = |at: usize| starts.iter().rposition(|&s| s <= at);
    let broken: Vec<usize> = errors.iter().filter_map(|e| region(e.span.start)).collect();
    let explained = |finding: &Diagnostic| {
        USAGE.contains(&finding.code)
            || (CONTROLLER.contains(&finding.code) && !broken.is_empty())
            || (BEHAVIOUR.contains(&finding.code)
                && region(finding.span.start).is_some_and(|r| broken.contains(&r)))
    };
    let mut kept = Vec::new();
    let mut left_out: Vec<(&'static str, usize, Diagnostic)> = Vec::new();
    for finding in findings {
        if !explained(&finding) {
            kept.push(finding);
            continue;
        }
        // The "and N more" note of a lint counts findings too.
        let count = if finding.severity == Severity::Note {
            finding
                .message
                .split_whitespace()
                .nth(1)
                .and_then(|n| n.replace(',', "").parse().ok())
                .unwrap_or(0)
        } else {
            1
        };
        match left_out
            .iter_mut()
            .find(|(code, _, _)| *code == finding.code)
        {
            Some((_, n, _)) => *n += count,
            None => left_out.push((finding.code, count, finding)),
        }
    }
    for (code, count, first) in left_out {
        let name = LINTS.iter().find(|l| l.code == code).map_or("", |l| l.name);
        kept.push(Diagnostic {
            severity: Severity::Note,
            code,
            name,
            message: format!(
                "{} {code} {name} findings not shown: they may follow from the errors above",
                thousands(count)
            ),
            span: first.span,
            label: "the first of them".into(),
            notes: Vec::new(),
            help: Some(
                "a rule with an error is left out of the controller; fix the errors and lint again"
                    .into(),
            ),
        });
    }
    kept
}
