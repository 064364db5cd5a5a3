use super::context::num;
use super::{Context, Finding, Findings, Level, Lint};
use crate::ir::Fusion;

pub const LINT: Lint = Lint {
    code: "L015",
    name: "behaviour-never-narrows",
    default: Level::Warn,
    summary: "a behaviour that can never be active, or never narrow the fusion set",
    doc: "What it does: computes the strongest any rule of a behaviour can fire (as `dead-rule` does) and the highest its output sets can reach (that strength, capped by the consequent term's maximum on the grid). Reports a behaviour whose threshold is above its strongest possible rule (never active), and one whose highest possible membership is within the fusion tolerance of 0 (the lexicographic stage keeps every point within the tolerance of its maximum, so it keeps everything). Under a blend fusion only the first applies: there is no tolerance, and every non-zero set takes part.

Why is this bad? Such a behaviour has no effect on any decision: its rules are written, checked and evaluated for nothing, and the priority order suggests a role it does not play.

Example:
    behaviour b { threshold 0.9  table (x) => (u) { A => S } }   # A never exceeds 0.6",
    check,
};

fn check(context: &Context, findings: &mut Findings) {
    let c = context.controller;
    // Narrowing is a lexicographic notion; a blend fusion has no tolerance.
    let tolerance = match &c.fusion {
        Fusion::Lexicographic { tolerance, .. } => Some(*tolerance),
        Fusion::Blend { .. } | Fusion::Aggregate { .. } => None,
    };
    for (b, behaviour) in c.behaviours.iter().enumerate() {
        if behaviour.rules.is_empty() {
            continue;
        }
        let mut strongest = 0.0f64;
        let mut highest = 0.0f64;
        for (r, rule) in behaviour.rules.iter().enumerate() {
            let h = context.strongest(b, r);
            strongest = strongest.max(h);
            for k in &rule.consequents {
                let samples = &context.tables.outputs[k.output].samples[k.term];
                let top = samples.iter().cloned().fold(0.0, f64::max);
                highest = highest.max(h.min(top));
            }
        }
        if strongest < behaviour.threshold {
            findings.push(
                Finding::new(
                    behaviour.threshold_span,
                    format!(
                        "`{}` is never active: its threshold {} is above the strongest any of its rules can fire, {}",
                        behaviour.name,
                        num(behaviour.threshold),
                        num(strongest)
                    ),
                    "threshold too high",
                )
                .help("lower the threshold or check the rules' terms")
                .about(b, None),
            );
        } else if let Some(tolerance) = tolerance
            && highest <= tolerance
        {
            findings.push(
                Finding::new(
                    behaviour.span,
                    format!(
                        "`{}` can never narrow the fusion set: its sets reach at most {}, within the tolerance {}",
                        behaviour.name,
                        num(highest),
                        num(tolerance)
                    ),
                    "never narrows",
                )
                .help("lower the fusion tolerance")
                .about(b, None),
            );
        }
    }
}
