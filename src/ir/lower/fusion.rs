//! Stage 4 of lowering: the fusion blocks (lexicographic, blend, aggregate),
//! the strategy parsed once into `Strategy` so an unknown one is one error.

use super::*;

impl Lowering {
    pub(super) fn fusion(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Fusion {
        match Strategy::from_name(&fusion.strategy.text) {
            Some(Strategy::Lexicographic) => self.lexicographic(fusion, behaviours, outputs, true),
            Some(Strategy::Blend) => self.blend(fusion, behaviours, inputs, outputs),
            Some(Strategy::Aggregate) => self.aggregate(fusion, behaviours, outputs),
            None => {
                self.error(
                    Problem::UnknownStrategy {
                        name: fusion.strategy.text.clone(),
                    }
                    .at(fusion.strategy.span),
                );
                // Lowered as lexicographic so that its names are still checked;
                // nothing a strategy would require or refuse is reported on top
                // (one error, no cascade).
                self.lexicographic(fusion, behaviours, outputs, false)
            }
        }
    }

    /// A statement that does not belong to `strategy`, reported when `report`.
    pub(super) fn not_in_strategy(
        &mut self,
        statement: &ast::FusionStatement,
        strategy: Strategy,
        report: bool,
    ) {
        if report {
            self.error(
                Problem::NotInStrategy {
                    statement: statement.keyword(),
                    strategy,
                }
                .at(statement.span()),
            );
        }
    }

    pub(super) fn lexicographic(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        outputs: &[Variable],
        known_strategy: bool,
    ) -> Fusion {
        let mut priority: Option<Vec<usize>> = None;
        let mut tolerance = 0.0;
        let mut tolerance_span = fusion.strategy.span;
        let mut tolerance_seen = false;
        let mut tiebreaks: Vec<Option<TieBreak>> = vec![None; outputs.len()];
        let mut tiebreak_seen: Vec<bool> = vec![false; outputs.len()];
        for statement in &fusion.statements {
            match statement {
                ast::FusionStatement::Priority { order, span } => {
                    if priority.is_some() {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "priority",
                            }
                            .at(*span),
                        );
                        continue;
                    }
                    priority = Some(self.priority(order, *span, behaviours));
                }
                ast::FusionStatement::Tolerance {
                    output: Some(_),
                    span,
                    ..
                } => {
                    if known_strategy {
                        self.error(
                            Problem::NotInStrategy {
                                statement: "tolerance OUTPUT",
                                strategy: Strategy::Lexicographic,
                            }
                            .at(*span),
                        );
                    }
                }
                ast::FusionStatement::Tolerance { value, span, .. } => {
                    if tolerance_seen {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "tolerance",
                            }
                            .at(*span),
                        );
                    }
                    tolerance_seen = true;
                    tolerance = self.number(value);
                    tolerance_span = value.span;
                }
                ast::FusionStatement::Tiebreak { output, rule, span } => {
                    let seen = &mut tiebreak_seen;
                    let Some(index) =
                        self.first_output_setting(outputs, output, seen, "tiebreak", *span)
                    else {
                        continue;
                    };
                    let unknown = || Problem::UnknownTiebreak {
                        name: rule.text.clone(),
                    };
                    if let Some(t) = self.known(rule, unknown) {
                        tiebreaks[index] = Some(t);
                    }
                }
                other => self.not_in_strategy(other, Strategy::Lexicographic, known_strategy),
            }
        }
        let priority = priority.unwrap_or_else(|| {
            if known_strategy && !behaviours.is_empty() {
                self.error(Problem::MissingPriority.at(fusion.strategy.span));
            }
            (0..behaviours.len()).collect()
        });
        for (index, output) in outputs.iter().enumerate() {
            if known_strategy && !tiebreak_seen[index] {
                self.error(
                    Problem::MissingTiebreak {
                        output: output.name.clone(),
                    }
                    .at(fusion.strategy.span),
                );
            }
        }
        Fusion::Lexicographic {
            priority,
            tolerance,
            tiebreaks: tiebreaks
                .into_iter()
                .map(|t| t.unwrap_or(TieBreak::Largest))
                .collect(),
            tolerance_span,
        }
    }

    pub(super) fn blend(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Fusion {
        let mut contexts: Vec<Context> = Vec::new();
        let mut combine = None;
        let mut defuzzifiers: Vec<Option<Defuzzifier>> = vec![None; outputs.len()];
        let mut defuzzify_seen = vec![false; outputs.len()];
        let mut context_seen: HashSet<&str> = HashSet::new();
        for statement in &fusion.statements {
            match statement {
                ast::FusionStatement::Context {
                    behaviour,
                    condition,
                    span,
                } => {
                    let index = behaviours.iter().position(|b| b.name == behaviour.text);
                    if !context_seen.insert(&behaviour.text) {
                        self.error(Problem::RepeatedSetting { setting: "context" }.at(*span));
                        continue;
                    }
                    self.current_rule = None;
                    let condition = self.expr(condition, inputs, outputs);
                    let Some(index) = index else {
                        if !self.is_broken("behaviour", &behaviour.text) {
                            self.error(
                                Problem::UnknownBehaviour {
                                    name: behaviour.text.clone(),
                                    known: behaviours.iter().map(|b| b.name.clone()).collect(),
                                }
                                .at(behaviour.span),
                            );
                        }
                        continue;
                    };
                    if let Some(condition) = condition {
                        contexts.push(Context {
                            behaviour: index,
                            condition,
                            span: *span,
                        });
                    }
                }
                ast::FusionStatement::Combine { mode, span } => {
                    if combine.is_some() {
                        self.error(Problem::RepeatedSetting { setting: "combine" }.at(*span));
                        continue;
                    }
                    let unknown = || Problem::UnknownCombine {
                        name: mode.text.clone(),
                    };
                    combine = Some(self.known(mode, unknown).unwrap_or_default());
                }
                ast::FusionStatement::Defuzzify {
                    output,
                    method,
                    span,
                } => {
                    let seen = &mut defuzzify_seen;
                    let Some(index) =
                        self.first_output_setting(outputs, output, seen, "defuzzify", *span)
                    else {
                        continue;
                    };
                    // The blend's defuzzifiers sample a set: not the weighted ones.
                    let unknown = || Problem::UnknownDefuzzifier {
                        name: method.text.clone(),
                        weighted: false,
                    };
                    let sampled = |d: &Defuzzifier| !d.is_weighted();
                    if let Some(d) = self.known_where(method, sampled, unknown) {
                        defuzzifiers[index] = Some(d);
                    }
                }
                other => self.not_in_strategy(other, Strategy::Blend, true),
            }
        }
        Fusion::Blend {
            behaviours: (0..behaviours.len()).collect(),
            contexts,
            combine: combine.unwrap_or_default(),
            defuzzifiers: defuzzifiers
                .into_iter()
                .map(Option::unwrap_or_default)
                .collect(),
        }
    }

    pub(super) fn aggregate(
        &mut self,
        fusion: &ast::Fusion,
        behaviours: &[Behaviour],
        outputs: &[Variable],
    ) -> Fusion {
        let mut settings = vec![AggregateOutput::default(); outputs.len()];
        // Per output, the settings given so far (each at most once).
        let mut seen: Vec<HashSet<&'static str>> = vec![HashSet::new(); outputs.len()];
        for statement in &fusion.statements {
            let (output, setting) = match statement {
                ast::FusionStatement::Aggregation { output, .. } => (output, "aggregation"),
                ast::FusionStatement::Defuzzify { output, .. } => (output, "defuzzify"),
                ast::FusionStatement::Default { output, .. } => (output, "default"),
                ast::FusionStatement::Weighted { output, .. } => (output, "weighted"),
                ast::FusionStatement::Activation { output, .. } => (output, "activation"),
                ast::FusionStatement::Tolerance {
                    output: Some(output),
                    ..
                } => (output, "tolerance"),
                ast::FusionStatement::Lock { output, what, .. } => match what.text.as_str() {
                    "previous" => (output, "lock previous"),
                    "range" => (output, "lock range"),
                    _ => {
                        self.error(
                            Problem::UnknownLock {
                                name: what.text.clone(),
                            }
                            .at(what.span),
                        );
                        continue;
                    }
                },
                other => {
                    self.not_in_strategy(other, Strategy::Aggregate, true);
                    continue;
                }
            };
            let Some(index) = self.named_output(outputs, output) else {
                continue;
            };
            if !self.first_in(&mut seen[index], setting, setting, statement.span()) {
                continue;
            }
            match statement {
                ast::FusionStatement::Aggregation { norm, .. } => {
                    let unknown = || Problem::UnknownOperator {
                        setting: "aggregation",
                        name: norm.text.clone(),
                        known: SNorm::bbfm_names().collect(),
                    };
                    if let Some(s) = self.known(norm, unknown) {
                        settings[index].aggregation = s;
                    }
                }
                ast::FusionStatement::Defuzzify { method, .. } => {
                    let unknown = || Problem::UnknownDefuzzifier {
                        name: method.text.clone(),
                        weighted: true,
                    };
                    if let Some(d) = self.known(method, unknown) {
                        settings[index].defuzzifier = d;
                    }
                }
                ast::FusionStatement::Default { value, .. } => {
                    settings[index].default = Some(self.number(value))
                }
                ast::FusionStatement::Weighted { kind, .. } => {
                    let unknown = || Problem::UnknownWeightedType {
                        name: kind.text.clone(),
                    };
                    if let Some(w) = self.known(kind, unknown) {
                        settings[index].weighted = w;
                    }
                }
                ast::FusionStatement::Activation { value, .. } => {
                    settings[index].activation_threshold = Some(self.number(value))
                }
                ast::FusionStatement::Tolerance { value, .. } => {
                    settings[index].tolerance = self.number(value)
                }
                _ if setting == "lock previous" => settings[index].lock_previous = true,
                _ => settings[index].lock_range = true,
            }
        }
        Fusion::Aggregate {
            behaviours: (0..behaviours.len()).collect(),
            outputs: settings,
            hedged_conclusions: Vec::new(),
        }
    }

    pub(super) fn priority(
        &mut self,
        order: &[ast::Name],
        span: crate::source::Span,
        behaviours: &[Behaviour],
    ) -> Vec<usize> {
        let mut seen = Seen::new("priority entry");
        let mut ranked = Vec::new();
        let index: HashMap<&str, usize> = behaviours
            .iter()
            .enumerate()
            .map(|(i, b)| (b.name.as_str(), i))
            .collect();
        for name in order {
            if !seen.insert(name, &mut self.diagnostics) {
                continue;
            }
            match index.get(name.text.as_str()).copied() {
                Some(index) => ranked.push(index),
                None if self.is_broken("behaviour", &name.text) => {}
                None => self.error(
                    Problem::UnknownBehaviour {
                        name: name.text.clone(),
                        known: behaviours.iter().map(|b| b.name.clone()).collect(),
                    }
                    .at(name.span),
                ),
            }
        }
        let ranked_set: HashSet<usize> = ranked.iter().copied().collect();
        let named: HashSet<&str> = order.iter().map(|n| n.text.as_str()).collect();
        for (index, behaviour) in behaviours.iter().enumerate() {
            if !ranked_set.contains(&index) && !named.contains(behaviour.name.as_str()) {
                self.error(
                    Problem::MissingFromPriority {
                        behaviour: behaviour.name.clone(),
                    }
                    .at(span),
                );
            }
        }
        ranked
    }
}
