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
            None => SNorm::Maximum,
            Some(Ok(name)) if name.text.is_empty() => SNorm::Maximum,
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
            // fuzzylite writes `''` for an output without a defuzzifier.
            Some(Ok(name)) if name.text.is_empty() => None,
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
            let weighted_output = kind.weighted(output);
            let defuzzifier = match defuzz {
                None => fallback(weighted_output),
                Some(name) if kind == Kind::Hybrid && weighted_output => {
                    self.hybrid_weighted(name, output)
                }
                Some(name) => self.defuzzifier(kind, weighted_output, name, output, &mut warned),
            };
            let weighted = match kind {
                Kind::Sugeno => WeightedType::TakagiSugeno,
                Kind::Tsukamoto => WeightedType::Tsukamoto,
                Kind::Hybrid if weighted_output => WeightedType::TakagiSugeno,
                Kind::Mamdani | Kind::Hybrid => WeightedType::Automatic,
            };
            settings.push(AggregateOutput {
                // MATLAB ignores AggMethod for a weighted output; the plain
                // sum of the rules' strengths per term gives its weighted
                // average and sum. fuzzylite's reader takes AggMethod.
                aggregation: if weighted_output && !kind.fuzzylites() {
                    SNorm::UnboundedSum
                } else {
                    aggregation
                },
                defuzzifier,
                weighted,
                // evalfis: "no rules fired ... output set to its mean range
                // value"; fuzzylite's reader leaves NaN.
                default: (!kind.fuzzylites()).then_some((output.min + output.max) / 2.0),
                lock_previous: false,
                lock_range: false,
                ..AggregateOutput::default()
            });
        }
        settings
    }

    /// A hybrid FIS's one `DefuzzMethod` (its first output's) on an output
    /// whose terms are all `constant` or `linear`: the weighted average,
    /// unless it says `wtsum`, with a warning where it names an integral one.
    fn hybrid_weighted(&mut self, name: Piece, output: &Variable) -> Defuzzifier {
        match methods::defuzz(name.text, output.min, output.max) {
            Defuzz::Sugeno if name.text == "wtsum" => Defuzzifier::WeightedSum,
            Defuzz::Sugeno => Defuzzifier::WeightedAverage,
            _ => {
                let mut warning = Problem::FisIrregular {
                    construct: format!(
                        "`DefuzzMethod='{}'` in a hybrid FIS whose output `{}` is Takagi-Sugeno",
                        name.text, output.name
                    ),
                    tool: "fuzzylite's hybrid engines do".into(),
                    reading: format!(
                        "a FIS has one DefuzzMethod, which fuzzylite's exporter takes from the first output; `{}` (all `constant` or `linear`) takes the weighted average (`wtaver`)",
                        output.name
                    ),
                }
                .at(name.span);
                warning.severity = Severity::Warning;
                self.diagnostics.push(warning);
                Defuzzifier::WeightedAverage
            }
        }
    }

    fn defuzzifier(
        &mut self,
        kind: Kind,
        weighted_output: bool,
        name: Piece,
        output: &Variable,
        warned: &mut bool,
    ) -> Defuzzifier {
        let construct = match methods::defuzz(name.text, output.min, output.max) {
            Defuzz::Sugeno if weighted_output => {
                return match name.text {
                    "wtsum" => Defuzzifier::WeightedSum,
                    _ => Defuzzifier::WeightedAverage,
                };
            }
            Defuzz::Exact(_) | Defuzz::Differs(..) | Defuzz::Unsupported(_) if weighted_output => {
                format!(
                    "the Mamdani `DefuzzMethod='{}'` in a {} FIS",
                    name.text,
                    kind.name()
                )
            }
            Defuzz::Exact(d) => return d,
            Defuzz::Differs(d, difference) => {
                if !std::mem::replace(warned, true) && !kind.fuzzylites() {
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
                "the Takagi-Sugeno `DefuzzMethod='{}'` in a {} FIS",
                name.text,
                kind.name()
            ),
            Defuzz::Unsupported(why) => format!(
                "`DefuzzMethod='{}'` on output `{}`, {why}",
                name.text, output.name
            ),
            Defuzz::Unknown => {
                self.diagnostics.push(custom("DefuzzMethod", name));
                return fallback(weighted_output);
            }
        };
        self.diagnostics.push(unsupported(construct, name.span));
        fallback(weighted_output)
    }
}

/// The defuzzifier after an error, or where none is named: one the
/// output's terms suit, so that the checks add nothing.
fn fallback(weighted_output: bool) -> Defuzzifier {
    if weighted_output {
        Defuzzifier::WeightedAverage
    } else {
        Defuzzifier::Centroid
    }
}
