use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};
use crate::membership::Shape;

pub const LINT: Lint = Lint {
    code: "L011",
    name: "term-outside-universe",
    default: Level::Warn,
    summary: "a term whose peak lies outside its variable's universe, or that never reaches 0.5 inside it",
    doc: "What it does: reports a term whose peak (a Gaussian's centre, a triangle's apex, a trapezoid's plateau, a singleton's point) lies outside the universe of its variable, or whose membership never reaches 0.5 anywhere inside the universe.

Why is this bad? Inputs are clamped to the universe and outputs are sampled on it, so the part of a term outside it never counts: a rule using the term fires weakly at best, and an output term is only ever asked for at its tail.

Example:
    input d in [0, 4] { F = gaussian(5, 0.5) }   # peaks at 5, outside [0, 4]",
    check,
};

/// Where a shape has membership 1, if it is a point or an interval.
fn peak(shape: &Shape) -> Option<(f64, f64)> {
    match *shape {
        Shape::Gaussian { center, .. } => Some((center, center)),
        Shape::Triangle { b, .. } => Some((b, b)),
        Shape::Trapezoid { b, c, .. } => Some((b, c)),
        Shape::Singleton { at } => Some((at, at)),
        Shape::Rectangle { start, end } => Some((start.min(end), start.max(end))),
        Shape::GaussianProduct {
            center_a, center_b, ..
        } => Some((center_a, center_b)),
        Shape::Bell { center, .. } | Shape::Cosine { center, .. } | Shape::Spike { center, .. } => {
            Some((center, center))
        }
        Shape::PiShape { b, c, .. } => Some((b, c)),
        _ => None,
    }
}

fn check(context: &Context, findings: &mut Findings) {
    for (variable, samples) in context.sampled_variables() {
        for (t, term) in variable.terms.iter().enumerate() {
            let outside = peak(&term.shape).filter(|(a, b)| *b < variable.min || *a > variable.max);
            let (top, at) = samples.peak(t);
            let message = if let Some((a, b)) = outside {
                let place = if a == b {
                    format!("at {}", num(a))
                } else {
                    format!("on [{}, {}]", num(a), num(b))
                };
                format!(
                    "term `{}` of `{}` peaks {place}, outside the universe [{}, {}]",
                    term.name,
                    variable.name,
                    num(variable.min),
                    num(variable.max)
                )
            } else if top < 0.5 {
                format!(
                    "term `{}` of `{}` never reaches 0.5 inside the universe [{}, {}]: at most {} (at {})",
                    term.name,
                    variable.name,
                    num(variable.min),
                    num(variable.max),
                    num(top),
                    num(at)
                )
            } else {
                continue;
            };
            findings.push(
                Finding::new(term.span, message, "outside the universe")
                    .help("move the term inside the universe, or widen the universe"),
            );
        }
    }
}
