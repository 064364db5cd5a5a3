use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L018",
    name: "unused-parameter",
    default: Level::Warn,
    summary: "a tunable parameter that no number uses",
    doc: "What it does: reports a `param` that no number of the file names.

Why is this bad? `bbfm tune` would spend evaluations on a value that changes nothing, and the declaration suggests to a reader that some term depends on it; usually a number was meant to name it and still holds a literal.

Example:
    param near_at = 0.7 in [0.5, 0.9]
    terms distance { N = sigmoid(-10, 0.7)  ... }   # meant `sigmoid(-10, near_at)`",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let found = context
        .controller
        .tuning
        .parameters
        .iter()
        .filter(|p| p.uses.is_empty())
        .map(|p| {
            Finding::new(
                p.span,
                format!("parameter `{}` is used by no number", p.name),
                "unused",
            )
            .help(format!(
                "write `{}` where the number it tunes stands, or remove the declaration",
                p.name
            ))
        })
        .collect::<Vec<_>>();
    found.into_iter().for_each(|f| findings.push(f));
}
