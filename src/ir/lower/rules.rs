//! Stage 3 of lowering: behaviours, their operators, tables, rules and
//! condition expressions, every name resolved.

use super::*;

impl Lowering {
    pub(super) fn behaviour(
        &mut self,
        b: &ast::Behaviour,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Behaviour {
        let mut threshold = 0.0;
        let mut threshold_span = b.name.span;
        let mut threshold_seen = false;
        let mut rules = Vec::new();
        let mut rule_spans: Vec<(String, crate::source::Span)> = Vec::new();
        let mut partial = false;
        let mut allow = Vec::new();
        let mut operators = Operators::default();
        let mut operators_seen = HashSet::new();
        self.current_behaviour = b.name.text.clone();
        for statement in &b.statements {
            match statement {
                ast::BehaviourStatement::Operator {
                    kind,
                    operator,
                    span,
                } => self.operator(kind, operator, *span, &mut operators, &mut operators_seen),
                ast::BehaviourStatement::Partial { span } => {
                    if partial {
                        self.error(Problem::RepeatedSetting { setting: "partial" }.at(*span));
                    }
                    partial = true;
                }
                ast::BehaviourStatement::Allow { lints } => allow.extend(lint_names(lints)),
                ast::BehaviourStatement::Threshold { value, span } => {
                    if threshold_seen {
                        self.error(
                            Problem::RepeatedSetting {
                                setting: "threshold",
                            }
                            .at(*span),
                        );
                    }
                    threshold_seen = true;
                    threshold = self.number(value);
                    threshold_span = value.span;
                }
                ast::BehaviourStatement::Table(table) => {
                    self.table(table, inputs, outputs, &mut rules, &mut rule_spans);
                }
                ast::BehaviourStatement::Rule(rule) => {
                    let label = self.label(&rule.label, rule_spans.len());
                    self.current_rule = Some(format!("{label} of `{}`", self.current_behaviour));
                    if let Some(lowered) = self.rule_statement(rule, label.clone(), inputs, outputs)
                    {
                        for (consequent, hedge) in std::mem::take(&mut self.rule_hedges) {
                            self.hedged_conclusions.push(HedgedConclusion {
                                behaviour: self.behaviours_lowered,
                                rule: rules.len(),
                                consequent,
                                hedge,
                            });
                        }
                        rules.push(lowered);
                    }
                    self.rule_hedges.clear();
                    rule_spans.push((
                        label,
                        rule.label.as_ref().map(|l| l.span).unwrap_or(rule.span),
                    ));
                }
            }
        }
        self.current_rule = None;
        self.duplicate_labels(&rule_spans);
        Behaviour {
            name: b.name.text.clone(),
            threshold,
            operators,
            rules,
            partial,
            allow,
            span: b.name.span,
            threshold_span,
        }
    }

    /// `conjunction NAME` and its kin: sets one operator of the behaviour.
    pub(super) fn operator(
        &mut self,
        kind: &ast::Name,
        operator: &ast::Name,
        span: crate::source::Span,
        operators: &mut Operators,
        seen: &mut HashSet<&'static str>,
    ) {
        // The grammar admits these three words only.
        let setting = match kind.text.as_str() {
            "conjunction" => "conjunction",
            "disjunction" => "disjunction",
            _ => "implication",
        };
        if !self.first_in(seen, setting, setting, span) {
            return;
        }
        let unknown = |known: Vec<&'static str>| {
            move || Problem::UnknownOperator {
                setting,
                name: operator.text.clone(),
                known,
            }
        };
        let tnorms = || unknown(TNorm::bbfm_names().collect());
        match setting {
            "conjunction" => {
                if let Some(t) = self.known(operator, tnorms()) {
                    operators.conjunction = t;
                }
            }
            "disjunction" => {
                if let Some(s) = self.known(operator, unknown(SNorm::bbfm_names().collect())) {
                    operators.disjunction = s;
                }
            }
            _ => {
                if let Some(t) = self.known(operator, tnorms()) {
                    operators.implication = t;
                }
            }
        }
    }

    /// A rule's label: as written, or `#N` for the N-th rule of the behaviour.
    pub(super) fn label(&self, written: &Option<ast::Name>, position: usize) -> String {
        written
            .as_ref()
            .map(|l| l.text.clone())
            .unwrap_or_else(|| format!("#{}", position + 1))
    }

    pub(super) fn duplicate_labels(&mut self, labels: &[(String, crate::source::Span)]) {
        let mut first: HashMap<&str, crate::source::Span> = HashMap::new();
        for (label, span) in labels {
            if let Some(earlier) = first.get(label.as_str()) {
                self.error(
                    Problem::Duplicate {
                        what: "rule label",
                        name: label.clone(),
                    }
                    .at(*span)
                    .with_note(*earlier, "first defined here"),
                );
            } else {
                first.insert(label, *span);
            }
        }
    }

    /// Resolves a table's columns: `Some(index)` per column that resolved.
    pub(super) fn columns(
        &mut self,
        names: &[ast::Name],
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Vec<Option<usize>> {
        let (own, other, role_word, other_word) = match role {
            ast::Role::Input => (inputs, outputs, "input", "output"),
            ast::Role::Output => (outputs, inputs, "output", "input"),
        };
        let mut seen = HashSet::new();
        names
            .iter()
            .map(|name| {
                if !seen.insert(name.text.as_str()) {
                    self.error(
                        Problem::RepeatedColumn {
                            name: name.text.clone(),
                        }
                        .at(name.span),
                    );
                    return None;
                }
                if let Some(index) = own.iter().position(|v| v.name == name.text) {
                    return Some(index);
                }
                if self.is_broken("input", &name.text) || self.is_broken("output", &name.text) {
                    return None;
                }
                if other.iter().any(|v| v.name == name.text) {
                    self.error(
                        Problem::WrongRole {
                            name: name.text.clone(),
                            expected: role_word,
                            actual: other_word,
                        }
                        .at(name.span),
                    );
                } else {
                    self.error(
                        Problem::UnknownVariable {
                            name: name.text.clone(),
                            role: role_word,
                            // Variables already in this table are not what was meant.
                            known: own
                                .iter()
                                .filter(|v| !names.iter().any(|n| n.text == v.name))
                                .map(|v| v.name.clone())
                                .collect(),
                        }
                        .at(name.span),
                    );
                }
                None
            })
            .collect()
    }

    pub(super) fn table(
        &mut self,
        table: &ast::Table,
        inputs: &[Variable],
        outputs: &[Variable],
        rules: &mut Vec<Rule>,
        labels: &mut Vec<(String, crate::source::Span)>,
    ) {
        let input_columns = self.columns(&table.inputs, ast::Role::Input, inputs, outputs);
        let output_columns = self.columns(&table.outputs, ast::Role::Output, inputs, outputs);
        for row in &table.rows {
            let label = self.label(&row.label, labels.len());
            self.current_rule = Some(format!("{label} of `{}`", self.current_behaviour));
            labels.push((
                label.clone(),
                row.label.as_ref().map(|l| l.span).unwrap_or(row.span),
            ));
            let mut ok = true;
            for (side, cells, columns, side_span) in [
                (
                    "condition",
                    &row.conditions,
                    &input_columns,
                    row.conditions_span,
                ),
                (
                    "conclusion",
                    &row.conclusions,
                    &output_columns,
                    row.conclusions_span,
                ),
            ] {
                if cells.len() != columns.len() {
                    self.error(
                        Problem::RowCells {
                            side,
                            expected: columns.len(),
                            found: cells.len(),
                        }
                        .at(side_span),
                    );
                    ok = false;
                }
            }
            if !ok {
                continue;
            }
            let mut conditions = Vec::new();
            for (cell, column) in row.conditions.iter().zip(&input_columns) {
                match (cell, column) {
                    (ast::Cell::Term(term), Some(input)) => {
                        match self.term_ref(term, *input, ast::Role::Input, inputs, outputs) {
                            Some(t) => conditions.push(Antecedent::Is {
                                input: *input,
                                term: t,
                            }),
                            None => ok = false,
                        }
                    }
                    (ast::Cell::Term(_), None) => ok = false,
                    (ast::Cell::DontCare(_), _) => {}
                }
            }
            let mut consequents = Vec::new();
            for (cell, column) in row.conclusions.iter().zip(&output_columns) {
                match (cell, column) {
                    (ast::Cell::Term(term), Some(output)) => {
                        // A conclusion that does not resolve is dropped but
                        // the rule is kept: the file has an error and is never
                        // compiled for use, but the linter still sees the rule.
                        if let Some(t) =
                            self.term_ref(term, *output, ast::Role::Output, inputs, outputs)
                        {
                            consequents.push(Consequent {
                                output: *output,
                                term: t,
                            });
                        }
                    }
                    (ast::Cell::Term(_), None) | (ast::Cell::DontCare(_), _) => {}
                }
            }
            if ok {
                rules.push(Rule {
                    label,
                    antecedent: Antecedent::And(conditions),
                    consequents,
                    weight: 1.0,
                    allow: lint_names(&row.allow),
                    span: row.span,
                    weight_span: row.span,
                });
            }
        }
    }

    /// Resolves `term` as a term of variable `index` of the given role.
    pub(super) fn term_ref(
        &mut self,
        term: &ast::Name,
        index: usize,
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<usize> {
        let (variable, poisoned) = match role {
            ast::Role::Input => (&inputs[index], &self.poisoned_inputs[index]),
            ast::Role::Output => (&outputs[index], &self.poisoned_outputs[index]),
        };
        if let Some(t) = variable.term_index(&term.text) {
            return Some(t);
        }
        match poisoned {
            // The variable's terms already failed to lower: stay quiet.
            None => return None,
            Some(names) if names.contains(&term.text) => return None,
            Some(_) => {}
        }
        // Only a variable of the same role is a plausible owner: a term of
        // another input in a condition suggests a misplaced column, while an
        // input's term in a conclusion is just an unknown term.
        let same_role = match role {
            ast::Role::Input => inputs,
            ast::Role::Output => outputs,
        };
        let owner = same_role
            .iter()
            .find(|v| v.name != variable.name && v.term_index(&term.text).is_some());
        let near_miss =
            crate::suggest::closest(&term.text, variable.terms.iter().map(|t| t.name.as_str()));
        let problem = match owner {
            Some(owner) if near_miss.is_none() => Problem::TermOfOtherVariable {
                term: term.text.clone(),
                variable: variable.name.clone(),
                owner: owner.name.clone(),
                rule: self.current_rule.clone(),
            },
            _ => Problem::UnknownTerm {
                term: term.text.clone(),
                variable: variable.name.clone(),
                known: variable.terms.iter().map(|t| t.name.clone()).collect(),
                rule: self.current_rule.clone(),
            },
        };
        self.error(problem.at(term.span));
        None
    }

    pub(super) fn variable_ref(
        &mut self,
        name: &ast::Name,
        role: ast::Role,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<usize> {
        self.columns(std::slice::from_ref(name), role, inputs, outputs)[0]
    }

    pub(super) fn rule_statement(
        &mut self,
        rule: &ast::RuleStatement,
        label: String,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<Rule> {
        let antecedent = self.expr(&rule.antecedent, inputs, outputs);
        let mut consequents = Vec::new();
        let mut ok = antecedent.is_some();
        let mut seen = HashSet::new();
        for conclusion in &rule.consequents {
            let (variable, term) = (&conclusion.variable, &conclusion.term);
            // Written left to right, applied right to left.
            if let Some(extra) = conclusion.hedges.get(crate::syntax::MAX_NESTING) {
                let limit = crate::syntax::MAX_NESTING;
                self.error(Problem::TooManyHedges { limit }.at(extra.span));
                ok = false;
                continue;
            }
            for hedge in conclusion.hedges.iter().rev() {
                self.aggregate_only
                    .push(("a hedged conclusion", hedge.span));
                let unsupported = || Problem::UnsupportedConclusionHedge {
                    hedge: hedge.text.clone(),
                };
                if let Some(h) = self.known::<Hedge>(hedge, unsupported) {
                    self.rule_hedges.push((consequents.len(), h));
                }
            }
            let Some(output) = self.variable_ref(variable, ast::Role::Output, inputs, outputs)
            else {
                ok = false;
                continue;
            };
            if !seen.insert(output) {
                self.error(
                    Problem::RepeatedColumn {
                        name: variable.text.clone(),
                    }
                    .at(variable.span),
                );
                ok = false;
                continue;
            }
            match self.term_ref(term, output, ast::Role::Output, inputs, outputs) {
                Some(t) => consequents.push(Consequent { output, term: t }),
                None => ok = false,
            }
        }
        let weight = rule.weight.as_ref().map(|w| self.number(w)).unwrap_or(1.0);
        if !ok
            && let Some(w) = &rule.weight
            && weight.is_finite()
            && !(0.0..=1.0).contains(&weight)
        {
            // The rule is dropped, so `check` never sees its weight: say it now,
            // in the same run as the errors that dropped it.
            self.error(
                Problem::OutOfUnitRange {
                    setting: "weight",
                    value: weight,
                }
                .at(w.span),
            );
        }
        ok.then(|| Rule {
            label,
            antecedent: antecedent.expect("checked above"),
            consequents,
            weight,
            allow: lint_names(&rule.allow),
            span: rule.span,
            weight_span: rule.weight.as_ref().map(|w| w.span).unwrap_or(rule.span),
        })
    }

    pub(super) fn expr(
        &mut self,
        expr: &ast::Expr,
        inputs: &[Variable],
        outputs: &[Variable],
    ) -> Option<Antecedent> {
        match expr {
            ast::Expr::Is {
                variable,
                hedges,
                term,
            } => {
                // An output in a condition reads the degree its term has so
                // far (fuzzylite's chained engines; the aggregate fusion only).
                let test = match outputs.iter().position(|o| o.name == variable.text) {
                    Some(output) if !inputs.iter().any(|i| i.name == variable.text) => {
                        self.aggregate_only
                            .push(("an output variable in a condition", variable.span));
                        let term =
                            self.term_ref(term, output, ast::Role::Output, inputs, outputs)?;
                        Antecedent::OutputIs { output, term }
                    }
                    _ => {
                        let input =
                            self.variable_ref(variable, ast::Role::Input, inputs, outputs)?;
                        let term = self.term_ref(term, input, ast::Role::Input, inputs, outputs)?;
                        Antecedent::Is { input, term }
                    }
                };
                // Each hedge nests one level: refuse a chain that could
                // exhaust the stack of whatever walks the condition.
                if let Some(extra) = hedges.get(crate::syntax::MAX_NESTING) {
                    let limit = crate::syntax::MAX_NESTING;
                    self.error(Problem::TooManyHedges { limit }.at(extra.span));
                    return None;
                }
                // The hedge nearest the term applies first.
                Some(hedges.iter().rev().fold(test, |inner, hedge| {
                    match hedge.text.as_str() {
                        "not" => Antecedent::Not(Box::new(inner)),
                        // `any` is true whatever the input: an empty conjunction.
                        "any" => Antecedent::And(Vec::new()),
                        // The grammar admits no other word here.
                        word => match Hedge::from_name(word) {
                            Some(h) => Antecedent::Hedged(h, Box::new(inner)),
                            None => inner,
                        },
                    }
                }))
            }
            ast::Expr::Not(inner) => Some(Antecedent::Not(Box::new(
                self.expr(inner, inputs, outputs)?,
            ))),
            ast::Expr::And(parts) | ast::Expr::Or(parts) => {
                // Lower every part so that every error is reported, then combine.
                let lowered: Vec<Option<Antecedent>> = parts
                    .iter()
                    .map(|p| self.expr(p, inputs, outputs))
                    .collect();
                let parts: Option<Vec<Antecedent>> = lowered.into_iter().collect();
                let parts = parts?;
                Some(if matches!(expr, ast::Expr::And(_)) {
                    Antecedent::And(parts)
                } else {
                    Antecedent::Or(parts)
                })
            }
        }
    }
}
