//! pest pairs -> syntax tree, one function per grammar rule (pest `meta`'s shape).

use super::ast::*;
use super::grammar::Rule;
use super::reparse;
use crate::diagnostic::Diagnostic;
use crate::source::Span;
use pest::iterators::Pair;

pub(super) struct Builder<'t> {
    /// The whole file, for messages about swallowed pieces.
    text: &'t str,
    pub diagnostics: Vec<Diagnostic>,
}

fn span(pair: &Pair<Rule>) -> Span {
    let s = pair.as_span();
    Span::new(s.start(), s.end())
}

fn name(pair: Pair<Rule>) -> Name {
    Name {
        span: span(&pair),
        text: pair.as_str().to_string(),
    }
}

/// The inner pairs that carry meaning (keywords and punctuation dropped).
fn parts(pair: Pair<Rule>) -> Vec<Pair<Rule>> {
    pair.into_inner()
        .filter(|p| {
            !matches!(
                p.as_rule(),
                Rule::lbrace
                    | Rule::rbrace
                    | Rule::lparen
                    | Rule::rparen
                    | Rule::lbrack
                    | Rule::rbrack
                    | Rule::comma
                    | Rule::colon
                    | Rule::equals
                    | Rule::arrow
                    | Rule::greater
                    | Rule::kw_terms
                    | Rule::kw_param
                    | Rule::kw_keep
                    | Rule::kw_coverage
                    | Rule::kw_input
                    | Rule::kw_output
                    | Rule::kw_behaviour
                    | Rule::kw_fusion
                    | Rule::kw_in
                    | Rule::kw_step
                    | Rule::kw_midpoints
                    | Rule::kw_aggregation
                    | Rule::kw_default
                    | Rule::kw_lock
                    | Rule::kw_weighted
                    | Rule::kw_activation
                    | Rule::kw_uses
                    | Rule::kw_threshold
                    | Rule::kw_table
                    | Rule::kw_rule
                    | Rule::kw_if
                    | Rule::kw_then
                    | Rule::kw_and
                    | Rule::kw_or
                    | Rule::kw_is
                    | Rule::kw_with
                    | Rule::kw_priority
                    | Rule::kw_tolerance
                    | Rule::kw_tiebreak
                    | Rule::kw_context
                    | Rule::kw_combine
                    | Rule::kw_defuzzify
                    | Rule::EOI
            )
        })
        .collect()
}

impl<'t> Builder<'t> {
    pub fn new(text: &'t str) -> Self {
        Builder {
            text,
            diagnostics: Vec::new(),
        }
    }

    fn swallowed(&mut self, pair: Pair<Rule>, rule: Rule) {
        let offset = pair.as_span().start();
        self.diagnostics
            .push(reparse(rule, self.text, pair.as_str(), offset));
    }

    pub fn file(&mut self, pair: Pair<Rule>) -> File {
        let mut items = Vec::new();
        let mut broken = Vec::new();
        for part in parts(pair) {
            match part.as_rule() {
                Rule::param_decl => items.push(Item::Parameter(parameter(part))),
                Rule::keep_coverage => {
                    if let Some(degree) = parts(part).into_iter().next().map(number) {
                        items.push(Item::KeepCoverage(degree));
                    }
                }
                Rule::term_set => items.push(Item::TermSet(self.term_set(part))),
                Rule::input_decl => items.push(Item::Variable(self.variable(part, Role::Input))),
                Rule::output_decl => items.push(Item::Variable(self.variable(part, Role::Output))),
                Rule::behaviour => items.push(Item::Behaviour(self.behaviour(part))),
                Rule::fusion => items.push(Item::Fusion(self.fusion(part))),
                Rule::bad_item => {
                    for (offset, piece) in broken_pieces(part.as_str()) {
                        broken.extend(broken_item(piece));
                        let start = part.as_span().start() + offset;
                        self.diagnostics
                            .push(reparse(Rule::item_alone, self.text, piece, start));
                    }
                }
                _ => {}
            }
        }
        File { items, broken }
    }

    fn term_set(&mut self, pair: Pair<Rule>) -> TermSet {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter();
        let set_name = name(inner.next().expect("grammar: term_set has a name"));
        let terms = self.term_block(inner.next().expect("grammar: term_set has a block"));
        TermSet {
            name: set_name,
            terms,
            span: whole,
        }
    }

    fn term_block(&mut self, pair: Pair<Rule>) -> Vec<TermDef> {
        let mut terms = Vec::new();
        for part in parts(pair) {
            match part.as_rule() {
                Rule::term_def => terms.push(self.term_def(part)),
                Rule::bad_term_def => self.swallowed(part, Rule::term_def_alone),
                _ => {}
            }
        }
        terms
    }

    fn term_def(&mut self, pair: Pair<Rule>) -> TermDef {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter();
        let term_name = name(inner.next().expect("grammar: term_def has a name"));
        let shape = inner.next().expect("grammar: term_def has a shape");
        let shape_span = span(&shape);
        if shape.as_rule() == Rule::function_shape {
            let mut pieces = shape.into_inner();
            let keyword = pieces
                .next()
                .expect("grammar: function_shape has its keyword");
            let formula_pair = pieces
                .find(|p| p.as_rule() == Rule::formula)
                .expect("grammar: function_shape has a formula");
            let expr = formula(formula_pair);
            let formula = if expr.depth > MAX_FORMULA_DEPTH {
                self.diagnostics.push(
                    crate::diagnostic::Problem::TooDeep {
                        limit: MAX_FORMULA_DEPTH,
                    }
                    .at(expr.span),
                );
                None
            } else {
                Some(expr)
            };
            return TermDef {
                name: term_name,
                args_span: Span::new(span(&keyword).end, shape_span.end),
                shape: name(keyword),
                args: Vec::new(),
                formula,
                span: whole,
            };
        }
        let mut shape_parts = parts(shape).into_iter();
        let shape_name = name(shape_parts.next().expect("grammar: shape has a name"));
        let args: Vec<Number> = shape_parts.map(number).collect();
        TermDef {
            name: term_name,
            args_span: Span::new(shape_name.span.end, shape_span.end),
            shape: shape_name,
            args,
            formula: None,
            span: whole,
        }
    }

    fn variable(&mut self, pair: Pair<Rule>, role: Role) -> Variable {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter();
        let var_name = name(inner.next().expect("grammar: variable has a name"));
        let universe = inner.next().expect("grammar: variable has a universe");
        let universe_span = span(&universe);
        let mut bounds = parts(universe).into_iter().map(number);
        let min = bounds.next().expect("grammar: universe has a min");
        let max = bounds.next().expect("grammar: universe has a max");
        let mut step = None;
        let mut midpoints = None;
        let mut terms = TermSource::Inline(Vec::new());
        for part in inner {
            match part.as_rule() {
                Rule::step_clause => step = parts(part).into_iter().next().map(number),
                Rule::midpoints_clause => midpoints = parts(part).into_iter().next().map(number),
                Rule::uses_clause => {
                    if let Some(set) = parts(part).into_iter().next() {
                        terms = TermSource::Uses(name(set));
                    }
                }
                Rule::term_block => terms = TermSource::Inline(self.term_block(part)),
                _ => {}
            }
        }
        Variable {
            role,
            name: var_name,
            min,
            max,
            universe_span,
            step,
            midpoints,
            terms,
            span: whole,
        }
    }

    fn behaviour(&mut self, pair: Pair<Rule>) -> Behaviour {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter();
        let behaviour_name = name(inner.next().expect("grammar: behaviour has a name"));
        let mut statements = Vec::new();
        for part in inner {
            match part.as_rule() {
                Rule::threshold_stmt => {
                    let stmt_span = span(&part);
                    if let Some(value) = parts(part).into_iter().next().map(number) {
                        statements.push(BehaviourStatement::Threshold {
                            value,
                            span: stmt_span,
                        });
                    }
                }
                Rule::partial_stmt => {
                    statements.push(BehaviourStatement::Partial { span: span(&part) })
                }
                Rule::allow_stmt => statements.push(BehaviourStatement::Allow {
                    lints: lint_names(part),
                }),
                Rule::operator_stmt => {
                    let stmt_span = span(&part);
                    let mut pieces = part.into_inner();
                    if let (Some(kind), Some(operator)) = (pieces.next(), pieces.next()) {
                        statements.push(BehaviourStatement::Operator {
                            kind: name(kind),
                            operator: name(operator),
                            span: stmt_span,
                        });
                    }
                }
                Rule::table => statements.push(BehaviourStatement::Table(self.table(part))),
                Rule::rule_stmt => {
                    statements.push(BehaviourStatement::Rule(self.rule_statement(part)))
                }
                Rule::bad_behaviour_stmt => self.swallowed(part, Rule::behaviour_stmt_alone),
                _ => {}
            }
        }
        Behaviour {
            name: behaviour_name,
            statements,
            span: whole,
        }
    }

    fn table(&mut self, pair: Pair<Rule>) -> Table {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter();
        let columns = |p: Pair<Rule>| parts(p).into_iter().map(name).collect::<Vec<_>>();
        let inputs = columns(inner.next().expect("grammar: table has input columns"));
        let outputs = columns(inner.next().expect("grammar: table has output columns"));
        let mut rows = Vec::new();
        let mut pending_allow = Vec::new();
        for part in inner {
            match part.as_rule() {
                Rule::allow_attribute => pending_allow.extend(lint_names(part)),
                Rule::row => {
                    let mut row = row(part);
                    row.allow = std::mem::take(&mut pending_allow);
                    rows.push(row);
                }
                Rule::bad_row => self.swallowed(part, Rule::row_alone),
                _ => {}
            }
        }
        Table {
            inputs,
            outputs,
            rows,
            span: whole,
        }
    }

    fn rule_statement(&mut self, pair: Pair<Rule>) -> RuleStatement {
        let whole = span(&pair);
        let mut label = None;
        let mut antecedent = None;
        let mut consequents = Vec::new();
        let mut weight = None;
        let mut allow = Vec::new();
        for part in parts(pair) {
            match part.as_rule() {
                Rule::allow_attribute => allow = lint_names(part),
                Rule::row_label => label = Some(name(part)),
                Rule::expr => antecedent = Some(expr(part)),
                Rule::consequent => {
                    let mut hedges = Vec::new();
                    let mut names = Vec::new();
                    for piece in parts(part) {
                        match piece.as_rule() {
                            Rule::hedge => hedges.push(name(piece)),
                            _ => names.push(name(piece)),
                        }
                    }
                    let mut names = names.into_iter();
                    if let (Some(variable), Some(term)) = (names.next(), names.next()) {
                        consequents.push(Conclusion {
                            variable,
                            hedges,
                            term,
                        });
                    }
                }
                Rule::weight_clause => weight = parts(part).into_iter().next().map(number),
                _ => {}
            }
        }
        RuleStatement {
            allow,
            label,
            antecedent: antecedent.unwrap_or(Expr::And(Vec::new())),
            consequents,
            weight,
            span: whole,
        }
    }

    fn fusion(&mut self, pair: Pair<Rule>) -> Fusion {
        let whole = span(&pair);
        let mut inner = parts(pair).into_iter().peekable();
        let label = inner
            .next_if(|p| p.as_rule() == Rule::fusion_label)
            .and_then(|p| parts(p).into_iter().next().map(name));
        let strategy = name(inner.next().expect("grammar: fusion has a strategy"));
        let mut statements = Vec::new();
        for part in inner {
            let stmt_span = span(&part);
            match part.as_rule() {
                Rule::priority_stmt => statements.push(FusionStatement::Priority {
                    order: parts(part).into_iter().map(name).collect(),
                    span: stmt_span,
                }),
                Rule::tolerance_stmt => {
                    let mut output = None;
                    let mut value = None;
                    for piece in parts(part) {
                        match piece.as_rule() {
                            Rule::name => output = Some(name(piece)),
                            _ => value = Some(number(piece)),
                        }
                    }
                    if let Some(value) = value {
                        statements.push(FusionStatement::Tolerance {
                            output,
                            value,
                            span: stmt_span,
                        });
                    }
                }
                Rule::weighted_stmt => {
                    let mut pieces = parts(part).into_iter().map(name);
                    if let (Some(output), Some(kind)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Weighted {
                            output,
                            kind,
                            span: stmt_span,
                        });
                    }
                }
                Rule::activation_stmt => {
                    let mut pieces = parts(part).into_iter();
                    if let (Some(output), Some(value)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Activation {
                            output: name(output),
                            value: number(value),
                            span: stmt_span,
                        });
                    }
                }
                Rule::tiebreak_stmt => {
                    let mut pieces = parts(part).into_iter().map(name);
                    if let (Some(output), Some(rule)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Tiebreak {
                            output,
                            rule,
                            span: stmt_span,
                        });
                    }
                }
                Rule::context_stmt => {
                    // The statement ends at its last token, not at the
                    // whitespace and comments the last `or` attempt skipped.
                    let end = part.clone().into_inner().flatten().last();
                    let stmt_span = Span::new(
                        stmt_span.start,
                        end.map_or(stmt_span.end, |p| p.as_span().end()),
                    );
                    let mut pieces = parts(part).into_iter();
                    if let (Some(behaviour), Some(condition)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Context {
                            behaviour: name(behaviour),
                            condition: expr(condition),
                            span: stmt_span,
                        });
                    }
                }
                Rule::combine_stmt => {
                    if let Some(mode) = parts(part).into_iter().next().map(name) {
                        statements.push(FusionStatement::Combine {
                            mode,
                            span: stmt_span,
                        });
                    }
                }
                Rule::defuzzify_stmt => {
                    let mut pieces = parts(part).into_iter().map(name);
                    if let (Some(output), Some(method)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Defuzzify {
                            output,
                            method,
                            span: stmt_span,
                        });
                    }
                }
                Rule::aggregation_stmt | Rule::lock_stmt => {
                    let lock = part.as_rule() == Rule::lock_stmt;
                    let mut pieces = parts(part).into_iter().map(name);
                    if let (Some(output), Some(word)) = (pieces.next(), pieces.next()) {
                        statements.push(if lock {
                            FusionStatement::Lock {
                                output,
                                what: word,
                                span: stmt_span,
                            }
                        } else {
                            FusionStatement::Aggregation {
                                output,
                                norm: word,
                                span: stmt_span,
                            }
                        });
                    }
                }
                Rule::default_stmt => {
                    let mut pieces = parts(part).into_iter();
                    if let (Some(output), Some(value)) = (pieces.next(), pieces.next()) {
                        statements.push(FusionStatement::Default {
                            output: name(output),
                            value: number(value),
                            span: stmt_span,
                        });
                    }
                }
                Rule::bad_fusion_stmt => self.swallowed(part, Rule::fusion_stmt_alone),
                _ => {}
            }
        }
        Fusion {
            label,
            strategy,
            statements,
            span: whole,
        }
    }
}

/// The lint names of an `allow(...)` statement or `@allow(...)` attribute.
fn lint_names(pair: Pair<Rule>) -> Vec<Name> {
    pair.into_inner()
        .flatten()
        .filter(|p| p.as_rule() == Rule::lint_name)
        .map(name)
        .collect()
}

/// The keyword and name a broken item starts with, if it starts like an item.
/// A broken item split where a line starts with a misspelt item keyword
/// (`ouput u in ...`): the grammar's recovery swallows every line up to the
/// next item keyword, which would hide that line's own error.
fn broken_pieces(text: &str) -> Vec<(usize, &str)> {
    let mut starts = vec![0];
    let mut at = 0;
    for line in text.split_inclusive('\n') {
        let word: String = line
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if at > 0
            && !word.is_empty()
            && crate::diagnostic::misspelt_keyword(&word, crate::diagnostic::ITEM_KEYWORDS)
                .is_some()
        {
            starts.push(at);
        }
        at += line.len();
    }
    starts.push(text.len());
    starts
        .windows(2)
        .map(|w| (w[0], text[w[0]..w[1]].trim_end()))
        .filter(|(_, piece)| !piece.is_empty())
        .collect()
}

fn broken_item(text: &str) -> Option<BrokenItem> {
    let mut words = text
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty());
    let keyword = words.next()?;
    let keyword = match keyword {
        "behavior" => "behaviour",
        "param" | "terms" | "input" | "output" | "behaviour" | "fusion" => keyword,
        _ => return None,
    };
    Some(BrokenItem {
        keyword: keyword.to_string(),
        name: words.next().unwrap_or("").to_string(),
    })
}

fn row(pair: Pair<Rule>) -> Row {
    let whole = span(&pair);
    let mut label = None;
    let mut sides = Vec::new();
    for part in parts(pair) {
        match part.as_rule() {
            Rule::row_label => label = Some(name(part)),
            Rule::cells => {
                let side_span = span(&part);
                let cells: Vec<Cell> = parts(part)
                    .into_iter()
                    .map(|cell| {
                        let inner = cell
                            .into_inner()
                            .next()
                            .expect("grammar: a cell has content");
                        match inner.as_rule() {
                            Rule::dont_care => Cell::DontCare(span(&inner)),
                            _ => Cell::Term(name(inner)),
                        }
                    })
                    .collect();
                sides.push((cells, side_span));
            }
            _ => {}
        }
    }
    let mut sides = sides.into_iter();
    let (conditions, conditions_span) = sides.next().unwrap_or_default();
    let (conclusions, conclusions_span) = sides.next().unwrap_or_default();
    Row {
        allow: Vec::new(),
        label,
        conditions,
        conclusions,
        conditions_span,
        conclusions_span,
        span: whole,
    }
}

fn expr(pair: Pair<Rule>) -> Expr {
    let mut disjuncts: Vec<Expr> = parts(pair).into_iter().map(conjunction).collect();
    if disjuncts.len() == 1 {
        disjuncts.pop().expect("one disjunct")
    } else {
        Expr::Or(disjuncts)
    }
}

fn conjunction(pair: Pair<Rule>) -> Expr {
    let mut conjuncts: Vec<Expr> = parts(pair).into_iter().map(negation).collect();
    if conjuncts.len() == 1 {
        conjuncts.pop().expect("one conjunct")
    } else {
        Expr::And(conjuncts)
    }
}

fn negation(pair: Pair<Rule>) -> Expr {
    let mut inner = pair
        .into_inner()
        .filter(|p| !matches!(p.as_rule(), Rule::lparen | Rule::rparen));
    let first = inner.next().expect("grammar: negation has content");
    match first.as_rule() {
        Rule::kw_not => Expr::Not(Box::new(negation(
            inner.next().expect("grammar: not has an operand"),
        ))),
        Rule::expr => expr(first),
        _ => is_test(first),
    }
}

fn is_test(pair: Pair<Rule>) -> Expr {
    let mut variable = None;
    let mut term = None;
    let mut hedges = Vec::new();
    for part in parts(pair) {
        match part.as_rule() {
            Rule::hedge => hedges.push(name(part)),
            Rule::name if variable.is_none() => variable = Some(name(part)),
            Rule::name => term = Some(name(part)),
            _ => {}
        }
    }
    Expr::Is {
        variable: variable.expect("grammar: is_test has a variable"),
        hedges,
        term: term.expect("grammar: is_test has a term"),
    }
}

/// `param NAME = VALUE in [MIN, MAX]`.
fn parameter(pair: Pair<Rule>) -> Parameter {
    let whole = span(&pair);
    let mut inner = parts(pair).into_iter();
    let param_name = name(inner.next().expect("grammar: param has a name"));
    let value = number(inner.next().expect("grammar: param has a value"));
    let range = inner.next().expect("grammar: param has a range");
    let range_span = span(&range);
    let mut bounds = parts(range).into_iter().map(number);
    let min = bounds.next().expect("grammar: a range has a min");
    let max = bounds.next().expect("grammar: a range has a max");
    Parameter {
        name: param_name,
        value,
        min,
        max,
        range_span,
        span: whole,
    }
}

/// `factor (* | /) factor ...`, kept as written; `deg` converts to radians.
/// A formula rule (`formula`, `f_and`, ... `f_atom`) as a tree: binary
/// levels fold left to right, `^` to the right, a negated literal into one.
fn formula(pair: Pair<Rule>) -> FormulaExpr {
    let whole = span(&pair);
    let rule = pair.as_rule();
    let text = pair.as_str();
    let mut inner: Vec<Pair<Rule>> = pair
        .into_inner()
        .filter(|p| !matches!(p.as_rule(), Rule::lparen | Rule::rparen | Rule::comma))
        .collect();
    match rule {
        Rule::formula | Rule::f_and | Rule::f_sum | Rule::f_product => {
            let mut pieces = inner.into_iter();
            let mut left = formula(pieces.next().expect("grammar: an operand"));
            while let (Some(op), Some(right)) = (pieces.next(), pieces.next()) {
                let right = formula(right);
                let span = Span::new(left.span.start, right.span.end);
                let depth = deeper(&[&left, &right]);
                if depth > MAX_FORMULA_DEPTH {
                    // Cut short: the rest is not built (a deep tree would
                    // overflow whatever walks it, dropping it included).
                    return too_deep(Span::new(left.span.start, whole.end));
                }
                left = FormulaExpr {
                    node: FormulaNode::Operator {
                        op: op.as_str().to_string(),
                        args: vec![left, right],
                    },
                    span,
                    depth,
                };
            }
            left
        }
        Rule::f_unary if inner.len() == 2 => {
            let operand = formula(inner.pop().expect("grammar: an operand"));
            let op = inner.pop().expect("grammar: an operator");
            let depth = deeper(&[&operand]);
            let node = match (op.as_rule(), &operand.node) {
                (Rule::minus, FormulaNode::Number(v)) => FormulaNode::Number(-v),
                _ => FormulaNode::Operator {
                    op: op.as_str().to_string(),
                    args: vec![operand],
                },
            };
            FormulaExpr {
                node,
                span: whole,
                depth,
            }
        }
        Rule::f_power if inner.len() == 3 => {
            let right = formula(inner.pop().expect("grammar: an exponent"));
            let op = inner.pop().expect("grammar: `^`");
            let left = formula(inner.pop().expect("grammar: a base"));
            FormulaExpr {
                depth: deeper(&[&left, &right]),
                node: FormulaNode::Operator {
                    op: op.as_str().to_string(),
                    args: vec![left, right],
                },
                span: whole,
            }
        }
        Rule::f_unary | Rule::f_power | Rule::f_atom => {
            formula(inner.pop().expect("grammar: one part"))
        }
        Rule::f_call => {
            let mut pieces = inner.into_iter();
            let callee = name(pieces.next().expect("grammar: a function name"));
            let args: Vec<FormulaExpr> = pieces.map(formula).collect();
            FormulaExpr {
                depth: deeper(&args.iter().collect::<Vec<_>>()),
                node: FormulaNode::Call { name: callee, args },
                span: whole,
            }
        }
        // The grammar only admits decimal literals, which Rust parses (to inf if huge).
        Rule::float => FormulaExpr {
            node: FormulaNode::Number(text.parse().unwrap_or(f64::NAN)),
            span: whole,
            depth: 1,
        },
        Rule::kw_pi => FormulaExpr {
            node: FormulaNode::Number(std::f64::consts::PI),
            span: whole,
            depth: 1,
        },
        Rule::name => FormulaExpr {
            node: FormulaNode::Name(Name {
                text: text.to_string(),
                span: whole,
            }),
            span: whole,
            depth: 1,
        },
        _ => unreachable!("grammar: no other rule in a formula"),
    }
}

/// One more than the deepest of `children` (saturating: `usize::MAX` stays).
fn deeper(children: &[&FormulaExpr]) -> usize {
    children
        .iter()
        .map(|c| c.depth)
        .max()
        .unwrap_or(0)
        .saturating_add(1)
}

/// What stands for a formula cut short at `MAX_FORMULA_DEPTH`.
fn too_deep(span: Span) -> FormulaExpr {
    FormulaExpr {
        node: FormulaNode::Number(f64::NAN),
        span,
        depth: usize::MAX,
    }
}

fn number(pair: Pair<Rule>) -> Number {
    let whole = span(&pair);
    let mut factors = Vec::new();
    let mut divides = false;
    for part in pair.into_inner() {
        match part.as_rule() {
            Rule::mul_op => divides = part.as_str() == "/",
            Rule::factor => factors.push(Factor {
                divides,
                value: factor(part),
            }),
            _ => {}
        }
    }
    Number {
        factors,
        span: whole,
    }
}

fn factor(pair: Pair<Rule>) -> FactorValue {
    let mut sign = 1.0;
    let mut magnitude = f64::NAN;
    let mut scale = 1.0;
    for part in pair.into_inner() {
        match part.as_rule() {
            Rule::minus => sign = -1.0,
            // The grammar only admits decimal literals, which Rust parses (to inf if huge).
            Rule::float => magnitude = part.as_str().parse().unwrap_or(f64::NAN),
            Rule::kw_pi => magnitude = std::f64::consts::PI,
            Rule::kw_inf => magnitude = f64::INFINITY,
            Rule::degrees => scale = std::f64::consts::PI / 180.0,
            Rule::param_ref => {
                return FactorValue::Parameter {
                    name: name(part),
                    negated: sign < 0.0,
                };
            }
            _ => {}
        }
    }
    FactorValue::Literal(sign * magnitude * scale)
}
