//! Where each name of a rule file is defined and used, from the syntax
//! tree: variables, term sets, terms (owned by a variable or by the set it
//! uses), behaviours and parameters.

use crate::source::Span;
use crate::syntax::ast::{
    BehaviourStatement, Cell, Expr, File, FusionStatement, Item, Name, Number, TermDef, TermSource,
};
use std::collections::HashMap;

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Symbol {
    Variable(String),
    TermSet(String),
    /// A term of `owner`: a variable's inline terms or a term set's.
    Term {
        owner: String,
        name: String,
    },
    Behaviour(String),
    Parameter(String),
    /// A rule's label (a table row's or a `rule`'s).
    Rule {
        behaviour: String,
        label: String,
    },
}

#[derive(Debug, Clone)]
pub struct Occurrence {
    pub span: Span,
    pub symbol: Symbol,
    pub definition: bool,
}

#[derive(Debug, Clone, Default)]
pub struct Symbols {
    pub occurrences: Vec<Occurrence>,
    /// Each variable's term owner: itself, or the term set it uses.
    pub term_owner: HashMap<String, String>,
}

impl Symbols {
    pub fn of(file: &File) -> Symbols {
        let mut symbols = Symbols::default();
        for item in &file.items {
            if let Item::Variable(v) = item {
                let owner = match &v.terms {
                    TermSource::Uses(set) => set.text.clone(),
                    TermSource::Inline(_) => v.name.text.clone(),
                };
                symbols.term_owner.insert(v.name.text.clone(), owner);
            }
        }
        for item in &file.items {
            symbols.item(item);
        }
        symbols.occurrences.sort_by_key(|o| o.span.start);
        symbols
    }

    /// The occurrence whose name covers a byte offset.
    pub fn at(&self, offset: usize) -> Option<&Occurrence> {
        self.occurrences
            .iter()
            .find(|o| o.span.start <= offset && offset <= o.span.end)
    }

    pub fn definition(&self, symbol: &Symbol) -> Option<&Occurrence> {
        self.occurrences
            .iter()
            .find(|o| o.definition && o.symbol == *symbol)
    }

    pub fn references<'a>(&'a self, symbol: &'a Symbol) -> impl Iterator<Item = &'a Occurrence> {
        self.occurrences.iter().filter(move |o| o.symbol == *symbol)
    }

    /// The terms a variable can be tested against, by name.
    pub fn terms_of(&self, variable: &str) -> Vec<&str> {
        let Some(owner) = self.term_owner.get(variable) else {
            return Vec::new();
        };
        self.occurrences
            .iter()
            .filter_map(|o| match &o.symbol {
                Symbol::Term { owner: o2, name } if o.definition && o2 == owner => {
                    Some(name.as_str())
                }
                _ => None,
            })
            .collect()
    }

    fn push(&mut self, name: &Name, symbol: Symbol, definition: bool) {
        self.occurrences.push(Occurrence {
            span: name.span,
            symbol,
            definition,
        });
    }

    fn variable(&mut self, name: &Name) {
        self.push(name, Symbol::Variable(name.text.clone()), false);
    }

    fn term_of(&mut self, variable: &Name, term: &Name) {
        self.variable(variable);
        if let Some(owner) = self.term_owner.get(&variable.text).cloned() {
            let symbol = Symbol::Term {
                owner,
                name: term.text.clone(),
            };
            self.push(term, symbol, false);
        }
    }

    fn numbers<'a>(&mut self, numbers: impl IntoIterator<Item = &'a Number>) {
        for number in numbers {
            for name in number.parameters() {
                self.push(name, Symbol::Parameter(name.text.clone()), false);
            }
        }
    }

    fn term_defs(&mut self, owner: &str, terms: &[TermDef]) {
        for term in terms {
            let symbol = Symbol::Term {
                owner: owner.to_string(),
                name: term.name.text.clone(),
            };
            self.push(&term.name, symbol, true);
            self.numbers(&term.args);
        }
    }

    fn item(&mut self, item: &Item) {
        match item {
            Item::Parameter(p) => self.push(&p.name, Symbol::Parameter(p.name.text.clone()), true),
            Item::KeepCoverage(_) => {}
            Item::TermSet(set) => {
                self.push(&set.name, Symbol::TermSet(set.name.text.clone()), true);
                self.term_defs(&set.name.text, &set.terms);
            }
            Item::Variable(v) => {
                self.push(&v.name, Symbol::Variable(v.name.text.clone()), true);
                self.numbers([&v.min, &v.max].into_iter().chain(&v.step));
                match &v.terms {
                    TermSource::Uses(set) => {
                        self.push(set, Symbol::TermSet(set.text.clone()), false)
                    }
                    TermSource::Inline(terms) => self.term_defs(&v.name.text, terms),
                }
            }
            Item::Behaviour(b) => {
                self.push(&b.name, Symbol::Behaviour(b.name.text.clone()), true);
                for statement in &b.statements {
                    self.rule_labels(&b.name.text, statement);
                    self.behaviour_statement(statement);
                }
            }
            Item::Fusion(f) => {
                for statement in &f.statements {
                    self.fusion_statement(statement);
                }
            }
        }
    }

    fn rule_labels(&mut self, behaviour: &str, statement: &BehaviourStatement) {
        let labels: Vec<&Name> = match statement {
            BehaviourStatement::Table(table) => {
                table.rows.iter().filter_map(|r| r.label.as_ref()).collect()
            }
            BehaviourStatement::Rule(rule) => rule.label.iter().collect(),
            _ => Vec::new(),
        };
        for label in labels {
            let symbol = Symbol::Rule {
                behaviour: behaviour.to_string(),
                label: label.text.clone(),
            };
            self.push(label, symbol, true);
        }
    }

    fn behaviour_statement(&mut self, statement: &BehaviourStatement) {
        match statement {
            BehaviourStatement::Threshold { value, .. } => self.numbers([value]),
            BehaviourStatement::Table(table) => {
                for name in table.inputs.iter().chain(&table.outputs) {
                    self.variable(name);
                }
                for row in &table.rows {
                    let cells = row
                        .conditions
                        .iter()
                        .zip(&table.inputs)
                        .chain(row.conclusions.iter().zip(&table.outputs));
                    for (cell, column) in cells {
                        if let Cell::Term(term) = cell
                            && let Some(owner) = self.term_owner.get(&column.text).cloned()
                        {
                            let symbol = Symbol::Term {
                                owner,
                                name: term.text.clone(),
                            };
                            self.push(term, symbol, false);
                        }
                    }
                }
            }
            BehaviourStatement::Rule(rule) => {
                self.expr(&rule.antecedent);
                for conclusion in &rule.consequents {
                    self.term_of(&conclusion.variable, &conclusion.term);
                }
                self.numbers(&rule.weight);
            }
            BehaviourStatement::Partial { .. }
            | BehaviourStatement::Allow { .. }
            | BehaviourStatement::Operator { .. } => {}
        }
    }

    fn expr(&mut self, expr: &Expr) {
        match expr {
            Expr::Is { variable, term, .. } => self.term_of(variable, term),
            Expr::Not(inner) => self.expr(inner),
            Expr::And(parts) | Expr::Or(parts) => parts.iter().for_each(|p| self.expr(p)),
        }
    }

    fn fusion_statement(&mut self, statement: &FusionStatement) {
        match statement {
            FusionStatement::Priority { order, .. } => {
                for name in order {
                    self.push(name, Symbol::Behaviour(name.text.clone()), false);
                }
            }
            FusionStatement::Context {
                behaviour,
                condition,
                ..
            } => {
                self.push(behaviour, Symbol::Behaviour(behaviour.text.clone()), false);
                self.expr(condition);
            }
            FusionStatement::Tiebreak { output, .. }
            | FusionStatement::Defuzzify { output, .. }
            | FusionStatement::Aggregation { output, .. }
            | FusionStatement::Lock { output, .. }
            | FusionStatement::Weighted { output, .. } => self.variable(output),
            FusionStatement::Default { output, value, .. }
            | FusionStatement::Activation { output, value, .. } => {
                self.variable(output);
                self.numbers([value]);
            }
            FusionStatement::Tolerance { output, value, .. } => {
                if let Some(output) = output {
                    self.variable(output);
                }
                self.numbers([value]);
            }
            FusionStatement::Combine { .. } => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_and_tests_refer_to_the_terms_of_their_variables_set() {
        let text = "param w = 0.3 in [0.1, 1]\nterms d { N = gaussian(0, w) F = gaussian(1, 0.3) }\ninput a in [0, 1] uses d\noutput u in [0, 1] step 0.1 { S = gaussian(0, 0.2) }\nbehaviour b {\n  table (a) => (u) {\n    1: N => S\n  }\n  rule 2: if a is F then u is S\n}\nfusion lexicographic { priority b }\n";
        let symbols = Symbols::of(&crate::syntax::parse(text).0);
        let n = Symbol::Term {
            owner: "d".into(),
            name: "N".into(),
        };
        let uses: Vec<_> = symbols
            .references(&n)
            .map(|o| (o.span.start, o.definition))
            .collect();
        assert_eq!(
            uses,
            [
                (text.find("N =").unwrap(), true),
                (text.find("N =>").unwrap(), false)
            ]
        );
        assert_eq!(symbols.terms_of("a"), ["N", "F"]);
        assert_eq!(symbols.terms_of("u"), ["S"]);
        let w = Symbol::Parameter("w".into());
        assert_eq!(symbols.references(&w).count(), 2);
        let b = Symbol::Behaviour("b".into());
        assert_eq!(symbols.references(&b).count(), 2);
    }
}
