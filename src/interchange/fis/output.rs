//! What an output needs beyond its terms: a Mamdani output's samples and
//! aggregation, the defuzzification (a Takagi-Sugeno output's weighted one,
//! see the notes of `fis`) and the value when nothing fires.

use super::methods::{self, Defuzz};
use super::text::{self, Piece};
use super::{Importer, Kind, SAMPLE_POINTS, custom, unsupported};
use crate::diagnostic::{Problem, Severity};
use crate::fuzzy::{Defuzzifier, SNorm, WeightedType};
use crate::ir::{AggregateOutput, Variable};

impl<'a> Importer<'a> {
    /// MATLAB's samples: `min, min + step, ..., max`, 101 points. The step is
    /// nudged by a few ulps where rounding would drop or add a point.
    pub(super) fn sample_like_matlab(&mut self, output: &mut Variable) {
        let sampleable =
            output.min < output.max && output.min.is_finite() && output.max.is_finite();
        if !sampleable {
            // The empty universe is reported by `check`; any step will do.
            output.step = Some(1.0);
            return;
        }
        let mut step = (output.max - output.min) / (SAMPLE_POINTS - 1) as f64;
        for _ in 0..64 {
            output.step = Some(step);
            match output.grid_len().cmp(&SAMPLE_POINTS) {
                std::cmp::Ordering::Equal => return,
                std::cmp::Ordering::Less => step = step.next_down(),
                std::cmp::Ordering::Greater => step = step.next_up(),
            }
        }
        let construct = format!(
            "the range of `{}`, too narrow for its magnitude to sample at {SAMPLE_POINTS} points",
            output.name
        );
        self.diagnostics
            .push(unsupported(construct, output.universe_span));
    }

    /// Each output's aggregation and defuzzification.
    pub(super) fn outputs_settings(
        &mut self,
        kind: Kind,
        defuzz: Option<Piece<'a>>,
        outputs: &[Variable],
    ) -> Vec<AggregateOutput> {
        let aggregation = match self.system.agg.map(text::name) {
            // MATLAB ignores AggMethod here; the plain sum of the rules'
            // strengths per term gives its weighted average and sum.
            _ if kind == Kind::Sugeno => SNorm::UnboundedSum,
            None => SNorm::Maximum,
            Some(Ok(name)) => methods::agg_method(name.text).unwrap_or_else(|| {
                self.diagnostics.push(custom("AggMethod", name));
                SNorm::Maximum
            }),
            Some(Err(e)) => {
                self.diagnostics.push(e);
                SNorm::Maximum
            }
        };
        let defuzz = match defuzz.map(text::name) {
            Some(Ok(name)) => Some(name),
            Some(Err(e)) => {
                self.diagnostics.push(e);
                None
            }
            None => None,
        };
        let mut warned = false;
        let mut settings = Vec::new();
        for output in outputs {
            let defuzzifier = match (defuzz, kind) {
                (None, Kind::Mamdani) => Defuzzifier::Centroid,
                (None, Kind::Sugeno) => Defuzzifier::WeightedAverage,
                (Some(name), _) => self.defuzzifier(kind, name, output, &mut warned),
            };
            let weighted = match kind {
                Kind::Sugeno => WeightedType::TakagiSugeno,
                Kind::Mamdani => WeightedType::Automatic,
            };
            settings.push(AggregateOutput {
                aggregation,
                defuzzifier,
                weighted,
                // evalfis: "no rules fired ... output set to its mean range value".
                default: Some((output.min + output.max) / 2.0),
                lock_previous: false,
                lock_range: false,
                ..AggregateOutput::default()
            });
        }
        settings
    }

    fn defuzzifier(
        &mut self,
        kind: Kind,
        name: Piece,
        output: &Variable,
        warned: &mut bool,
    ) -> Defuzzifier {
        let construct = match methods::defuzz(name.text, output.min, output.max) {
            Defuzz::Sugeno if kind == Kind::Sugeno => {
                return match name.text {
                    "wtsum" => Defuzzifier::WeightedSum,
                    _ => Defuzzifier::WeightedAverage,
                };
            }
            Defuzz::Exact(_) | Defuzz::Differs(..) | Defuzz::Unsupported(_)
                if kind == Kind::Sugeno =>
            {
                format!(
                    "the Mamdani `DefuzzMethod='{}'` in a Takagi-Sugeno FIS",
                    name.text
                )
            }
            Defuzz::Exact(d) => return d,
            Defuzz::Differs(d, difference) => {
                if !std::mem::replace(warned, true) {
                    let mut warning = Problem::FisDiffers {
                        construct: format!("`DefuzzMethod='{}'`", name.text),
                        difference: difference.into(),
                    }
                    .at(name.span);
                    warning.severity = Severity::Warning;
                    self.diagnostics.push(warning);
                }
                return d;
            }
            Defuzz::Sugeno => format!(
                "the Takagi-Sugeno `DefuzzMethod='{}'` in a Mamdani FIS",
                name.text
            ),
            Defuzz::Unsupported(why) => format!(
                "`DefuzzMethod='{}'` on output `{}`, {why}",
                name.text, output.name
            ),
            Defuzz::Unknown => {
                self.diagnostics.push(custom("DefuzzMethod", name));
                return fallback(kind);
            }
        };
        self.diagnostics.push(unsupported(construct, name.span));
        fallback(kind)
    }
}

/// The defuzzifier after an error: one the outputs' terms suit, so that
/// the checks add nothing.
fn fallback(kind: Kind) -> Defuzzifier {
    match kind {
        Kind::Mamdani => Defuzzifier::Centroid,
        Kind::Sugeno => Defuzzifier::WeightedAverage,
    }
}
