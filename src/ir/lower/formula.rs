//! A function term's formula as written -> `membership::Formula`: the
//! operators and functions looked up in `membership::formula::OPS`, `x` the
//! term's argument, every other name a variable resolved once all are known.

use super::*;
use crate::membership::Formula;
use crate::membership::formula::{Form, OPS, Op, UNRESOLVED};

impl Lowering {
    /// The formula, or `None` after reporting what is wrong with it.
    pub(super) fn formula(&mut self, expr: &ast::FormulaExpr) -> Option<Formula> {
        match &expr.node {
            ast::FormulaNode::Number(value) => Some(Formula::number(*value)),
            ast::FormulaNode::Name(name) if name.text == "x" => Some(Formula::X),
            ast::FormulaNode::Name(name) => {
                self.formula_names.push(name.clone());
                Some(Formula::Variable {
                    name: name.text.clone(),
                    slot: UNRESOLVED,
                })
            }
            ast::FormulaNode::Operator { op, args } => {
                let form = |r: &&crate::membership::formula::OpRow| match r.form {
                    Form::Prefix => args.len() == 1,
                    Form::Infix { .. } => args.len() == 2,
                    Form::Call => false,
                };
                let row = OPS
                    .iter()
                    .filter(form)
                    .find(|r| r.bbfm == op)
                    .expect("grammar: every operator has a row");
                let args = self.formulas(args)?;
                Some(Formula::apply(row.op, args))
            }
            ast::FormulaNode::Call { name, args } => {
                let lowered = self.formulas(args);
                let Some(row) = Op::function(&name.text) else {
                    self.error(
                        Problem::UnknownFormulaFunction {
                            name: name.text.clone(),
                        }
                        .at(name.span),
                    );
                    return None;
                };
                if row.arity != args.len() {
                    self.error(
                        Problem::FormulaArity {
                            function: name.text.clone(),
                            expected: row.arity,
                            found: args.len(),
                        }
                        .at(expr.span),
                    );
                    return None;
                }
                Some(Formula::apply(row.op, lowered?))
            }
        }
    }

    /// Every argument lowered (each reported), or `None` if one failed.
    fn formulas(&mut self, args: &[ast::FormulaExpr]) -> Option<Vec<Formula>> {
        let lowered: Vec<Option<Formula>> = args.iter().map(|a| self.formula(a)).collect();
        lowered.into_iter().collect()
    }

    /// Reports the names formulas read that no variable has, then resolves
    /// every function term's names to slots.
    pub(super) fn resolve_formulas(&mut self, inputs: &mut [Variable], outputs: &mut [Variable]) {
        let known: Vec<String> = inputs
            .iter()
            .chain(outputs.iter())
            .map(|v| v.name.clone())
            .collect();
        for name in std::mem::take(&mut self.formula_names) {
            if !known.contains(&name.text) && !self.is_broken_variable(&name.text) {
                self.error(
                    Problem::UnknownFormulaName {
                        name: name.text.clone(),
                        known: known.clone(),
                    }
                    .at(name.span),
                );
            }
        }
        crate::ir::formula::resolve(inputs, outputs);
    }

    fn is_broken_variable(&self, name: &str) -> bool {
        self.is_broken("input", name) || self.is_broken("output", name)
    }
}
