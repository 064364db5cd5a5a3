//! A function term's names resolved to the slots its formula reads: the
//! inputs in order, then the outputs (`membership::formula`). Shared by the
//! rule language's lowering and the importers, which build the IR directly.

use super::Variable;
use crate::membership::formula::UNRESOLVED;
use crate::membership::{Formula, Shape};

/// The slot of variable `name`: its index among the inputs, or the number of
/// inputs plus its index among the outputs.
pub fn slot(inputs: &[Variable], outputs: &[Variable], name: &str) -> Option<usize> {
    inputs
        .iter()
        .chain(outputs)
        .position(|variable| variable.name == name)
}

/// Sets every function term's variable slots by name (an unknown name keeps
/// `UNRESOLVED`, which reads NaN; its reader reports it).
pub fn resolve(inputs: &mut [Variable], outputs: &mut [Variable]) {
    let names: Vec<String> = inputs
        .iter()
        .chain(outputs.iter())
        .map(|v| v.name.clone())
        .collect();
    for variable in inputs.iter_mut().chain(outputs.iter_mut()) {
        for term in &mut variable.terms {
            if let Shape::Function { formula } = &mut term.shape {
                formula.variables_mut(&mut |name, slot| {
                    *slot = names.iter().position(|n| n == name).unwrap_or(UNRESOLVED);
                });
            }
        }
    }
}

/// The names a formula reads that no variable has.
pub fn unknown_names(formula: &Formula, names: &[&str]) -> Vec<String> {
    let mut unknown = Vec::new();
    formula.visit(&mut |node| {
        if let Formula::Variable { name, .. } = node
            && !names.contains(&name.as_str())
        {
            unknown.push(name.clone());
        }
    });
    unknown
}
