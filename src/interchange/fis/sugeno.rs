//! Where MATLAB allows each kind of membership function: `linear` only on a
//! Takagi-Sugeno output, with one coefficient per input; a Takagi-Sugeno
//! output only `constant` and `linear` (sugfis). The kind is known only once
//! every section is read, so `finish` asks here.

use super::variable::padding_warning;
use super::{Declared, Importer, Kind, unsupported};
use crate::diagnostic::Problem;
use crate::ir::Term;
use crate::membership::Shape;
use crate::source::Span;

impl<'a> Importer<'a> {
    /// Refuses each term out of place. A refused term becomes `Constant 0`,
    /// so that the checks report nothing more about it and the rules'
    /// indices still count it.
    pub(super) fn place_terms(
        &mut self,
        kind: Kind,
        declared: &mut Declared<'a>,
        output: bool,
        inputs: usize,
    ) {
        let variable = &mut declared.variable;
        for (term, written) in variable.terms.iter_mut().zip(&declared.kinds) {
            let refusal = match (&term.shape, output, kind) {
                (Shape::Linear { coefficients, .. }, true, Kind::Sugeno | Kind::Hybrid) => {
                    if coefficients.len() > inputs {
                        self.unpad_linear(term, inputs);
                        continue;
                    }
                    if coefficients.len() == inputs {
                        continue;
                    }
                    self.diagnostics.push(
                        Problem::FisCount {
                            what: "parameters for `linear` (one per input, then the constant)"
                                .into(),
                            expected: inputs + 1,
                            found: coefficients.len() + 1,
                        }
                        .at(term.args_span),
                    );
                    term.shape = Shape::Constant { value: 0.0 };
                    continue;
                }
                (Shape::Linear { .. }, false, _) => format!(
                    "a `linear` membership function on the input `{}` (only Takagi-Sugeno outputs have them)",
                    variable.name
                ),
                (Shape::Linear { .. }, true, Kind::Mamdani | Kind::Tsukamoto) => format!(
                    "a `linear` membership function on the output `{}` of a {} FIS",
                    variable.name,
                    kind.name()
                ),
                // fuzzylite's Function: a Takagi-Sugeno consequent, or a
                // membership function of x alone (the checker judges where).
                (Shape::Constant { .. } | Shape::Function { .. }, _, _)
                | (_, false, _)
                | (_, true, Kind::Mamdani | Kind::Tsukamoto | Kind::Hybrid) => {
                    continue;
                }
                (_, true, Kind::Sugeno) => format!(
                    "the `{}` membership function `{}` on a Takagi-Sugeno output (MATLAB's are `constant` or `linear`)",
                    written.text, term.name
                ),
            };
            self.diagnostics.push(unsupported(refusal, written.span));
            term.shape = Shape::Constant { value: 0.0 };
        }
    }

    /// A `linear` longer than one coefficient per input and the constant:
    /// zeros padded to the file's longest vector, read as readfis does.
    fn unpad_linear(&mut self, term: &mut Term, inputs: usize) {
        let Shape::Linear {
            coefficients,
            constant,
        } = &term.shape
        else {
            return;
        };
        let mut values = coefficients.clone();
        values.push(*constant);
        let dropped: Vec<(f64, Span)> = values
            .split_off(inputs + 1)
            .into_iter()
            .zip(term.param_spans.iter().skip(inputs + 1).copied())
            .collect();
        self.diagnostics
            .extend(padding_warning("linear", inputs + 1, &dropped));
        term.param_spans.truncate(inputs + 1);
        let constant = values.pop().unwrap_or_default();
        term.shape = Shape::Linear {
            coefficients: values,
            constant,
        };
    }
}
