//! Stage 2 of lowering: term sets, terms and variables (universes, grids).

use super::*;

impl Lowering {
    pub(super) fn terms(&mut self, defs: &[ast::TermDef]) -> LoweredTerms {
        let mut names = Seen::new("term");
        let mut lowered = LoweredTerms::default();
        for def in defs {
            if !names.insert(&def.name, &mut self.diagnostics) {
                continue;
            }
            if let Some(expr) = &def.formula {
                match self.formula(expr) {
                    Some(formula) => lowered.terms.push(Term {
                        name: def.name.text.clone(),
                        shape: Shape::Function { formula },
                        span: def.name.span,
                        args_span: def.args_span,
                        param_spans: Vec::new(),
                    }),
                    None => {
                        lowered.poisoned.insert(def.name.text.clone());
                    }
                }
                continue;
            }
            if def.shape.text == "function" && def.args.is_empty() {
                // A formula cut short (too deep), reported by the parser.
                lowered.poisoned.insert(def.name.text.clone());
                continue;
            }
            let args: Vec<f64> = def
                .args
                .iter()
                .enumerate()
                .map(|(i, a)| {
                    // An infinity is a literal: no parameter evaluates to one.
                    let infinite = a.evaluate(|_| None).filter(|v| v.is_infinite());
                    if let Some(value) = infinite
                        && crate::membership::infinity_allowed(&def.shape.text, i)
                    {
                        value
                    } else {
                        self.number(a)
                    }
                })
                .collect();
            match Shape::from_call(&def.shape.text, &args) {
                Ok(shape) => lowered.terms.push(Term {
                    name: def.name.text.clone(),
                    shape,
                    span: def.name.span,
                    args_span: def.args_span,
                    param_spans: def.args.iter().map(|a| a.span).collect(),
                }),
                Err(ShapeError::Unknown) => {
                    self.error(
                        Problem::UnknownShape {
                            name: def.shape.text.clone(),
                        }
                        .at(def.shape.span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
                Err(ShapeError::Pairs) => {
                    self.error(
                        Problem::ShapePairs {
                            shape: def.shape.text.clone(),
                            found: args.len(),
                        }
                        .at(def.args_span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
                Err(ShapeError::Arity { .. }) => {
                    let parameters = crate::membership::shape_row(&def.shape.text)
                        .map(|row| row.parameters.to_vec())
                        .unwrap_or_default();
                    self.error(
                        Problem::ShapeArity {
                            shape: def.shape.text.clone(),
                            parameters,
                            found: args.len(),
                        }
                        .at(def.args_span),
                    );
                    lowered.poisoned.insert(def.name.text.clone());
                }
            }
        }
        lowered
    }

    pub(super) fn variable(
        &mut self,
        decl: &ast::Variable,
        term_sets: &HashMap<&str, LoweredTerms>,
    ) -> (Variable, Option<HashSet<String>>) {
        let min = self.number(&decl.min);
        let max = self.number(&decl.max);
        let midpoints = decl.midpoints.as_ref().and_then(|m| self.midpoints(m));
        let step = match midpoints {
            Some(cells) => Some((max - min) / cells as f64),
            None => decl.step.as_ref().map(|s| self.number(s)),
        };
        match (decl.role, &decl.step) {
            (ast::Role::Output, None) if decl.midpoints.is_some() => {}
            (ast::Role::Input, Some(s)) => self.error(
                Problem::StepOnInput {
                    name: decl.name.text.clone(),
                }
                .at(s.span),
            ),
            (ast::Role::Output, None) => self
                .gridless_outputs
                .push((self.poisoned_outputs.len(), decl.universe_span)),
            _ => {}
        }
        let (term_set, lowered) = match &decl.terms {
            ast::TermSource::Uses(set) => match term_sets.get(set.text.as_str()) {
                Some(lowered) => (Some(set.text.clone()), Some(lowered.clone())),
                None if self.is_broken("terms", &set.text) => (None, None),
                None => {
                    let mut known = term_sets.keys().map(|k| k.to_string()).collect::<Vec<_>>();
                    known.sort();
                    self.error(
                        Problem::UnknownTermSet {
                            name: set.text.clone(),
                            known,
                        }
                        .at(set.span),
                    );
                    (None, None)
                }
            },
            ast::TermSource::Inline(defs) => (None, Some(self.terms(defs))),
        };
        let (terms, poisoned) = match lowered {
            Some(l) if self.terms_total + l.terms.len() > MAX_TERMS => {
                self.error(
                    Problem::TooLarge {
                        what: "terms".into(),
                        limit: MAX_TERMS,
                    }
                    .at(decl.name.span),
                );
                (Vec::new(), None)
            }
            Some(l) => (l.terms, Some(l.poisoned)),
            None => (Vec::new(), None),
        };
        self.terms_total += terms.len();
        let variable = Variable {
            midpoints,
            left_ends: None,
            name: decl.name.text.clone(),
            min,
            max,
            step: if decl.role == ast::Role::Output {
                step
            } else {
                None
            },
            term_set,
            terms,
            span: decl.name.span,
            universe_span: decl.universe_span,
            step_span: decl
                .step
                .as_ref()
                .or(decl.midpoints.as_ref())
                .map(|s| s.span)
                .unwrap_or(decl.universe_span),
        };
        (variable, poisoned)
    }

    /// The outputs' grids once the fusion is known: an aggregate fusion
    /// samples an output without `step` or `midpoints` at fuzzylite's default
    /// (none for a weighted output), records a written `midpoints N` as the
    /// file's resolution, and takes the hedged conclusions; any other fusion
    /// needs a grid and none of what only the aggregate fusion evaluates.
    pub(super) fn aggregate_grids(&mut self, fusion: &mut Fusion, outputs: &mut [Variable]) {
        let gridless = std::mem::take(&mut self.gridless_outputs);
        let Fusion::Aggregate {
            outputs: settings,
            hedged_conclusions,
            ..
        } = fusion
        else {
            for (index, span) in gridless {
                self.error(
                    Problem::MissingStep {
                        name: outputs[index].name.clone(),
                    }
                    .at(span),
                );
            }
            for (construct, span) in std::mem::take(&mut self.aggregate_only) {
                self.error(Problem::NeedsAggregateFusion { construct }.at(span));
            }
            return;
        };
        *hedged_conclusions = std::mem::take(&mut self.hedged_conclusions);
        for (output, setting) in outputs.iter_mut().zip(settings.iter_mut()) {
            if output.midpoints.is_some() {
                setting.resolution = output.midpoints;
            }
        }
        for (index, _) in gridless {
            let (output, setting) = (&mut outputs[index], &settings[index]);
            if !setting.defuzzifier.is_weighted() {
                output.midpoints = Some(DEFAULT_MIDPOINTS);
                output.step = Some((output.max - output.min) / DEFAULT_MIDPOINTS as f64);
            }
        }
    }

    /// `midpoints N`: a whole number of cells from 1 to the grid limit.
    pub(super) fn midpoints(&mut self, written: &ast::Number) -> Option<usize> {
        let n = self.number(written);
        let limit = crate::diagnostic::MAX_GRID_POINTS;
        if n.fract() == 0.0 && (1.0..=limit as f64).contains(&n) {
            return Some(n as usize);
        }
        if n.is_finite() {
            self.error(Problem::MidpointsNotACount { found: n, limit }.at(written.span));
        }
        None
    }
}
