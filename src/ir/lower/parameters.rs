//! Stage 1 of lowering: the `param` declarations (tunable numbers) and
//! every number of the file resolved to its value.

use super::*;

impl Lowering {
    /// A number's value, reporting NaN and infinities.
    pub(super) fn number(&mut self, number: &ast::Number) -> f64 {
        let value = self.resolved(number);
        if !value.is_finite() && number.parameters().next().is_none() {
            self.error(Problem::NotFinite.at(number.span));
        }
        value
    }

    /// A number's value with its parameters' values, recording each use;
    /// NaN (already reported) when a parameter is unknown.
    pub(super) fn resolved(&mut self, number: &ast::Number) -> f64 {
        let mut unknown = Vec::new();
        let value = number.evaluate(|name| match self.parameter_index.get(&name.text) {
            Some(&index) => {
                let parameter = &mut self.tuning.parameters[index];
                parameter.uses.push(name.span);
                Some(parameter.value)
            }
            None => {
                unknown.push(name.clone());
                None
            }
        });
        for name in unknown {
            if self.poisoned_parameters.contains(&name.text) {
                continue;
            }
            let known = self
                .tuning
                .parameters
                .iter()
                .map(|p| p.name.clone())
                .collect();
            self.error(
                Problem::UnknownParameter {
                    name: name.text.clone(),
                    known,
                }
                .at(name.span),
            );
        }
        value.unwrap_or(f64::NAN)
    }

    /// A parameter's value or bound: a plain number, reported if it names a
    /// parameter.
    pub(super) fn plain_number(&mut self, number: &ast::Number) -> Option<f64> {
        let names: Vec<ast::Name> = number.parameters().cloned().collect();
        for name in &names {
            self.error(
                Problem::ParameterInDeclaration {
                    name: name.text.clone(),
                }
                .at(name.span),
            );
        }
        if !names.is_empty() {
            return None;
        }
        let value = self.number(number);
        value.is_finite().then_some(value)
    }

    /// Every `param` and `keep coverage` of the file, before anything uses them.
    pub(super) fn parameters(&mut self, file: &ast::File) {
        let mut names = Seen::new("parameter");
        for item in &file.items {
            match item {
                ast::Item::Parameter(declared) => {
                    if !names.insert(&declared.name, &mut self.diagnostics) {
                        continue;
                    }
                    let value = self.plain_number(&declared.value);
                    let min = self.plain_number(&declared.min);
                    let max = self.plain_number(&declared.max);
                    let (Some(value), Some(min), Some(max)) = (value, min, max) else {
                        self.poisoned_parameters.insert(declared.name.text.clone());
                        continue;
                    };
                    self.parameter_index
                        .insert(declared.name.text.clone(), self.tuning.parameters.len());
                    self.tuning.parameters.push(Parameter {
                        name: declared.name.text.clone(),
                        value,
                        min,
                        max,
                        span: declared.name.span,
                        value_span: declared.value.span,
                        range_span: declared.range_span,
                        min_span: declared.min.span,
                        max_span: declared.max.span,
                        uses: Vec::new(),
                    });
                }
                ast::Item::KeepCoverage(degree) => {
                    if self.tuning.keep_coverage.is_some() {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "keep coverage",
                            }
                            .at(degree.span),
                        );
                        continue;
                    }
                    self.tuning.keep_coverage = self.plain_number(degree);
                    self.tuning.keep_coverage_span = degree.span;
                }
                _ => {}
            }
        }
    }
}
