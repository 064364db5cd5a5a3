//! What every lint needs: the IR, the compiled tables, the settings, and
//! each input's universe sampled on a fine grid and on a coarse one.
//!
//! The fine grid (per variable, `FINE_INTERVALS` equal steps plus every
//! term's landmarks) serves lints about single variables; the coarse grid
//! (`COARSE_INTERVALS` equal steps plus landmarks plus both sides of every
//! point of the fine grid where the dominant term changes) is the one whose
//! product the coverage lints walk. Landmarks are the points where a term changes
//! character: a Gaussian's centre and centre +- 1 and 2 sigma, a sigmoid's
//! inflection and inflection +- 2/|slope|, the corners of triangles and
//! trapezoids, both ends and the middle of S and Z shapes, a singleton's point.

use crate::compile::Tables;
use crate::ir::{Antecedent, Controller, Rule, Variable};
use crate::membership::Shape;

/// Equal steps of the fine per-variable grid.
pub const FINE_INTERVALS: usize = 400;
/// Equal steps of the coarse grid used for products of inputs.
pub const COARSE_INTERVALS: usize = 8;

/// Numbers the lints compare against, with their defaults.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// A rule "fires" when its strength exceeds this.
    pub epsilon: f64,
    /// Graded conflict: conditions overlap more than this...
    pub overlap: f64,
    /// ... while the consequents overlap at most this much.
    pub consequent_overlap: f64,
    /// Two terms are nearly identical when they never differ by more than this.
    pub near_identical: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            epsilon: 0.01,
            overlap: 0.6,
            consequent_overlap: 0.1,
            near_identical: 0.05,
        }
    }
}

/// One variable's universe sampled, with every term's membership at each point.
#[derive(Debug, Clone)]
pub struct Sampled {
    pub points: Vec<f64>,
    /// `memberships[term][k]`.
    pub memberships: Vec<Vec<f64>>,
    /// The term with the highest membership at each sample (the first on ties).
    dominant: Vec<usize>,
}

impl Sampled {
    fn new(variable: &Variable, intervals: usize) -> Sampled {
        let mut points: Vec<f64> = (0..=intervals)
            .map(|k| variable.min + (variable.max - variable.min) * k as f64 / intervals as f64)
            .collect();
        for term in &variable.terms {
            points.extend(
                landmarks(&term.shape)
                    .into_iter()
                    .filter(|p| (variable.min..=variable.max).contains(p)),
            );
        }
        points.sort_by(f64::total_cmp);
        points.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        Sampled::at(variable, points)
    }

    /// The points where the dominant term changes, on both sides: where
    /// neighbouring terms cross, the weakest places of a partition.
    pub fn crossings(&self) -> Vec<f64> {
        (1..self.points.len())
            .filter(|&k| self.dominant(k) != self.dominant(k - 1))
            .flat_map(|k| [self.points[k - 1], self.points[k]])
            .collect()
    }

    /// A variable sampled at the given points.
    pub fn at(variable: &Variable, points: Vec<f64>) -> Sampled {
        let memberships: Vec<Vec<f64>> = variable
            .terms
            .iter()
            .map(|t| {
                // A linear term is no function of x: it dominates nowhere.
                if t.shape.depends_on_inputs() {
                    return vec![0.0; points.len()];
                }
                points.iter().map(|&x| t.shape.membership(x)).collect()
            })
            .collect();
        let dominant = (0..points.len())
            .map(|k| {
                let mut best = 0;
                for t in 1..memberships.len() {
                    if memberships[t][k] > memberships[best][k] {
                        best = t;
                    }
                }
                best
            })
            .collect();
        Sampled {
            points,
            memberships,
            dominant,
        }
    }

    /// The term with the highest membership at sample `k` (the first on ties).
    pub fn dominant(&self, k: usize) -> usize {
        self.dominant.get(k).copied().unwrap_or(0)
    }

    /// sup over the samples of min(term a, term b), and where it is reached.
    pub fn overlap(&self, a: usize, b: usize) -> (f64, f64) {
        let mut best = (0.0, self.points.first().copied().unwrap_or(0.0));
        for (k, &x) in self.points.iter().enumerate() {
            let m = self.memberships[a][k].min(self.memberships[b][k]);
            if m > best.0 {
                best = (m, x);
            }
        }
        best
    }

    /// Where a term sits: the middle of the samples where it reaches its
    /// maximum (a shoulder's plateau, a bell's centre).
    pub fn position(&self, term: usize) -> f64 {
        let (top, _) = self.peak(term);
        let at_top: Vec<f64> = self
            .points
            .iter()
            .zip(&self.memberships[term])
            .filter(|(_, m)| **m >= top - 1e-9)
            .map(|(x, _)| *x)
            .collect();
        match (at_top.first(), at_top.last()) {
            (Some(a), Some(b)) => 0.5 * (a + b),
            _ => 0.0,
        }
    }

    /// The terms ordered by position, as term indices.
    pub fn order(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.memberships.len()).collect();
        order.sort_by(|a, b| self.position(*a).total_cmp(&self.position(*b)));
        order
    }

    /// sup of a term over the samples, and where it is reached.
    pub fn peak(&self, term: usize) -> (f64, f64) {
        let mut best = (f64::NEG_INFINITY, 0.0);
        for (k, &x) in self.points.iter().enumerate() {
            if self.memberships[term][k] > best.0 {
                best = (self.memberships[term][k], x);
            }
        }
        best
    }
}

/// Points where a shape changes character.
pub fn landmarks(shape: &Shape) -> Vec<f64> {
    match *shape {
        Shape::Gaussian { center, sigma } => (-2..=2).map(|k| center + k as f64 * sigma).collect(),
        Shape::Sigmoid { slope, inflection } => {
            let w = 2.0 / slope.abs();
            vec![inflection - w, inflection, inflection + w]
        }
        Shape::Triangle { a, b, c } => vec![a, 0.5 * (a + b), b, 0.5 * (b + c), c],
        Shape::Trapezoid { a, b, c, d } => vec![a, 0.5 * (a + b), b, c, 0.5 * (c + d), d],
        Shape::ZShape { start, end } | Shape::SShape { start, end } => {
            vec![start, 0.5 * (start + end), end]
        }
        Shape::Singleton { at } => vec![at],
        Shape::Discrete { ref points } => points.iter().map(|&(x, _)| x).collect(),
        // Coefficients, not places on the universe.
        Shape::Linear { .. } => Vec::new(),
        // The other shapes' breakpoints are their parameters.
        ref shape => shape.parameters(),
    }
}

/// The lint's view of a controller.
pub struct Context<'a> {
    pub controller: &'a Controller,
    pub tables: &'a Tables,
    pub settings: Settings,
    pub fine_inputs: Vec<Sampled>,
    pub fine_outputs: Vec<Sampled>,
    pub coarse_inputs: Vec<Sampled>,
    rows: Vec<std::sync::OnceLock<Rows>>,
    /// Per behaviour, the highest strength each rule can reach (three lints
    /// ask; an expression rule's costs a walk of its inputs' product grid).
    strongest: Vec<std::sync::OnceLock<Vec<f64>>>,
    /// Per behaviour, whether it or one of its rules has an `allow` attribute.
    has_allow: Vec<bool>,
}

impl<'a> Context<'a> {
    pub fn new(controller: &'a Controller, tables: &'a Tables, settings: Settings) -> Self {
        Context {
            controller,
            tables,
            settings,
            fine_inputs: controller
                .inputs
                .iter()
                .map(|v| Sampled::new(v, FINE_INTERVALS))
                .collect(),
            fine_outputs: controller
                .outputs
                .iter()
                .map(|v| Sampled::new(v, FINE_INTERVALS))
                .collect(),
            coarse_inputs: controller
                .inputs
                .iter()
                .map(|v| {
                    // The coarse grid also samples where terms cross, found on the fine grid.
                    let mut points = Sampled::new(v, COARSE_INTERVALS).points;
                    points.extend(Sampled::new(v, FINE_INTERVALS).crossings());
                    points.sort_by(f64::total_cmp);
                    points.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
                    Sampled::at(v, points)
                })
                .collect(),
            rows: controller
                .behaviours
                .iter()
                .map(|_| std::sync::OnceLock::new())
                .collect(),
            strongest: controller
                .behaviours
                .iter()
                .map(|_| std::sync::OnceLock::new())
                .collect(),
            has_allow: controller
                .behaviours
                .iter()
                .map(|b| !b.allow.is_empty() || b.rules.iter().any(|r| !r.allow.is_empty()))
                .collect(),
        }
    }

    /// Every variable, inputs then outputs, with its fine samples.
    pub fn sampled_variables(&self) -> impl Iterator<Item = (&'a Variable, &Sampled)> {
        let c = self.controller;
        c.inputs
            .iter()
            .zip(&self.fine_inputs)
            .chain(c.outputs.iter().zip(&self.fine_outputs))
    }

    /// A rule's name for messages: `rule 11 of `obstacle_avoidance``.
    pub fn rule_name(&self, behaviour: usize, rule: usize) -> String {
        format!(
            "rule {} of `{}`",
            self.controller.behaviours[behaviour].rules[rule].label,
            self.controller.behaviours[behaviour].name
        )
    }

    /// A rule's condition as cells, one per input (`None` = don't care), when
    /// it is a plain conjunction with at most one term per input.
    pub fn cells(&self, rule: &Rule) -> Option<Vec<Option<usize>>> {
        let pairs = rule.antecedent.as_conjunction()?;
        let mut cells = vec![None; self.controller.inputs.len()];
        for (input, term) in pairs {
            if cells[input].replace(term).is_some() {
                return None;
            }
        }
        Some(cells)
    }

    /// A behaviour's plain conjunction rules as cells, indexed so the table
    /// lints find the pairs they compare without visiting every pair (built
    /// once, on first use).
    pub fn rows(&self, behaviour: usize) -> &Rows {
        self.rows[behaviour].get_or_init(|| Rows::new(self, behaviour))
    }

    /// The highest strength rule `rule` of `behaviour` can reach (see
    /// [`super::coverage::strongest_possible`]), computed once per lint run.
    pub fn strongest(&self, behaviour: usize, rule: usize) -> f64 {
        self.strongest[behaviour].get_or_init(|| {
            (0..self.controller.behaviours[behaviour].rules.len())
                .map(|r| super::coverage::strongest_possible(self, behaviour, r))
                .collect()
        })[rule]
    }

    /// A rule's conclusion term per output (`None` where it says nothing).
    pub fn conclusions(&self, rule: &Rule) -> Vec<Option<usize>> {
        let mut out = vec![None; self.controller.outputs.len()];
        for c in &rule.consequents {
            out[c.output] = Some(c.term);
        }
        out
    }

    /// For each output both rules conclude on with different terms:
    /// "`omega` Po vs LNo".
    pub fn differing_conclusions(&self, a: &Rule, b: &Rule) -> Vec<String> {
        self.conclusions(a)
            .into_iter()
            .zip(self.conclusions(b))
            .enumerate()
            .filter_map(|(o, pair)| match pair {
                (Some(x), Some(y)) if x != y => {
                    let v = &self.controller.outputs[o];
                    Some(format!(
                        "`{}` {} vs {}",
                        v.name, v.terms[x].name, v.terms[y].name
                    ))
                }
                _ => None,
            })
            .collect()
    }

    /// `d_l is N, d_f is -` style text of cells.
    pub fn describe_cells(&self, cells: &[Option<usize>]) -> String {
        cells
            .iter()
            .enumerate()
            .filter_map(|(i, c)| {
                c.map(|t| {
                    format!(
                        "{} is {}",
                        self.controller.inputs[i].name, self.controller.inputs[i].terms[t].name
                    )
                })
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The inputs a behaviour's rules read, in input order.
    pub fn inputs_of(&self, behaviour: usize) -> Vec<usize> {
        let mut used = vec![false; self.controller.inputs.len()];
        for rule in &self.controller.behaviours[behaviour].rules {
            mark_inputs(&rule.antecedent, &mut used);
        }
        (0..used.len()).filter(|&i| used[i]).collect()
    }

    /// Whether a lint is silenced for a behaviour (and optionally one of its rules).
    pub fn allowed(&self, lint: &super::Lint, behaviour: usize, rule: Option<usize>) -> bool {
        if !self.has_allow[behaviour] {
            return false;
        }
        let b = &self.controller.behaviours[behaviour];
        let matches = |names: &[crate::ir::LintName]| {
            names
                .iter()
                .any(|n| n.name == lint.name || n.name.eq_ignore_ascii_case(lint.code))
        };
        matches(&b.allow) || rule.is_some_and(|r| matches(&b.rules[r].allow))
    }
}

/// A behaviour's rules as cells (`None` = don't care), for the rules that
/// are plain conjunctions, with two indexes: the rules with the same cells
/// (classes), and per input and cell value the set of rules having it (a
/// bit set), so that "every earlier rule equal or don't care in each input"
/// is a few word-wise ANDs. Memory is linear in the rules (times the terms).
pub struct Rows {
    width: usize,
    /// `width` cells per rule; only meaningful where `conjunction`.
    cells: Vec<Option<usize>>,
    /// The same as values: 0 = don't care, `t + 1` = term `t`.
    values: Vec<u32>,
    conjunction: Vec<bool>,
    /// Per rule, its class of identical cells (`usize::MAX`: not a conjunction).
    class: Vec<usize>,
    /// Per class, its rules in order.
    members: Vec<Vec<usize>>,
    by_cells: std::collections::HashMap<Vec<Option<usize>>, usize>,
    /// `bits[input][value]`, value 0 = don't care, `t + 1` = term `t`.
    bits: Vec<Vec<Vec<u64>>>,
    /// The conjunction rules.
    all: Vec<u64>,
}

impl Rows {
    fn new(context: &Context, behaviour: usize) -> Rows {
        let rules = &context.controller.behaviours[behaviour].rules;
        let width = context.controller.inputs.len();
        let words = rules.len().div_ceil(64);
        let mut rows = Rows {
            width,
            cells: Vec::with_capacity(rules.len() * width),
            values: Vec::with_capacity(rules.len() * width),
            conjunction: Vec::with_capacity(rules.len()),
            class: Vec::with_capacity(rules.len()),
            members: Vec::new(),
            by_cells: std::collections::HashMap::new(),
            bits: context
                .controller
                .inputs
                .iter()
                .map(|v| vec![vec![0; words]; v.terms.len() + 1])
                .collect(),
            all: vec![0; words],
        };
        for (r, rule) in rules.iter().enumerate() {
            match context.cells(rule) {
                Some(cells) => {
                    for (input, cell) in cells.iter().enumerate() {
                        let value = cell.map_or(0, |t| t + 1);
                        rows.bits[input][value][r / 64] |= 1 << (r % 64);
                    }
                    rows.all[r / 64] |= 1 << (r % 64);
                    let next = rows.members.len();
                    let class = *rows.by_cells.entry(cells.clone()).or_insert(next);
                    if class == next {
                        rows.members.push(Vec::new());
                    }
                    rows.members[class].push(r);
                    rows.class.push(class);
                    rows.values
                        .extend(cells.iter().map(|c| c.map_or(0, |t| t as u32 + 1)));
                    rows.cells.extend(cells);
                    rows.conjunction.push(true);
                }
                None => {
                    rows.cells.extend(std::iter::repeat_n(None, width));
                    rows.values.extend(std::iter::repeat_n(0, width));
                    rows.conjunction.push(false);
                    rows.class.push(usize::MAX);
                }
            }
        }
        rows
    }

    /// A rule's cells, if it is a plain conjunction.
    pub fn cells(&self, rule: usize) -> Option<&[Option<usize>]> {
        self.conjunction[rule].then(|| &self.cells[rule * self.width..(rule + 1) * self.width])
    }

    /// A rule's cells as values: 0 = don't care, `t + 1` = term `t`.
    pub fn values(&self, rule: usize) -> &[u32] {
        &self.values[rule * self.width..(rule + 1) * self.width]
    }

    /// The conjunction rules, in order.
    pub fn conjunctions(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.conjunction.len()).filter(|&r| self.conjunction[r])
    }

    /// The rules with exactly these cells, in order.
    pub fn with_cells(&self, cells: &[Option<usize>]) -> &[usize] {
        self.by_cells
            .get(cells)
            .map_or(&[], |&class| self.members[class].as_slice())
    }

    /// The rules with the same cells as `rule` (itself included), in order.
    pub fn same_as(&self, rule: usize) -> &[usize] {
        match self.class.get(rule) {
            Some(&class) if class != usize::MAX => &self.members[class],
            _ => &[],
        }
    }

    /// The rules whose cell for `input` is `value`, as a bit set.
    pub fn having(&self, input: usize, value: Option<usize>) -> &[u64] {
        &self.bits[input][value.map_or(0, |t| t + 1)]
    }

    pub fn width(&self) -> usize {
        self.width
    }

    /// Words of a bit set over the rules.
    pub fn words(&self) -> usize {
        self.all.len()
    }

    /// Leaves in `set` the conjunction rules below `below` that `mask`
    /// keeps for every input: `mask(input, set)` ANDs `set` with a bit set
    /// over the rules (such as [`Rows::having`]). Read it with [`ones`].
    pub fn matching(
        &self,
        below: usize,
        set: &mut Vec<u64>,
        mut mask: impl FnMut(usize, &mut [u64]),
    ) {
        let words = below.div_ceil(64);
        set.clear();
        set.extend_from_slice(&self.all[..words]);
        if !below.is_multiple_of(64) {
            set[words - 1] &= (1u64 << (below % 64)) - 1;
        }
        for input in 0..self.width {
            if set.iter().all(|w| *w == 0) {
                break;
            }
            mask(input, &mut set[..]);
        }
    }
}

/// The members of a bit set, ascending.
pub fn ones(set: &[u64]) -> impl Iterator<Item = usize> + '_ {
    set.iter().enumerate().flat_map(|(k, &word)| {
        let mut word = word;
        std::iter::from_fn(move || {
            (word != 0).then(|| {
                let bit = word.trailing_zeros() as usize;
                word &= word - 1;
                k * 64 + bit
            })
        })
    })
}

/// `target &= set` word by word (over `target`'s length).
pub fn and(target: &mut [u64], set: &[u64]) {
    for (t, s) in target.iter_mut().zip(set) {
        *t &= *s;
    }
}

/// `target &= a | b` word by word.
pub fn and_either(target: &mut [u64], a: &[u64], b: &[u64]) {
    for ((t, x), y) in target.iter_mut().zip(a).zip(b) {
        *t &= *x | *y;
    }
}

/// No conclusion for an output, in [`Conclusions`].
pub const NONE: u32 = u32::MAX;

/// Every rule's conclusion term per output ([`Context::conclusions`]),
/// flat, with its weight: what the pair lints compare, in a few arrays.
pub struct Conclusions {
    outputs: usize,
    terms: Vec<u32>,
    /// Whether a rule concludes on an output more than once.
    repeated: Vec<bool>,
    pub weights: Vec<f64>,
}

impl Conclusions {
    pub fn new(context: &Context, behaviour: usize) -> Conclusions {
        let rules = &context.controller.behaviours[behaviour].rules;
        let outputs = context.controller.outputs.len();
        let mut terms = Vec::with_capacity(rules.len() * outputs);
        let mut repeated = Vec::with_capacity(rules.len());
        for rule in rules {
            let start = terms.len();
            terms.extend(std::iter::repeat_n(NONE, outputs));
            let mut again = false;
            for c in &rule.consequents {
                again |= terms[start + c.output] != NONE;
                terms[start + c.output] = c.term as u32;
            }
            repeated.push(again);
        }
        Conclusions {
            outputs,
            terms,
            repeated,
            weights: rules.iter().map(|r| r.weight).collect(),
        }
    }

    /// A rule's conclusion per output (the last one where it repeats one).
    pub fn of(&self, rule: usize) -> &[u32] {
        &self.terms[rule * self.outputs..(rule + 1) * self.outputs]
    }

    /// Whether the rule concludes on some output more than once.
    pub fn repeats(&self, rule: usize) -> bool {
        self.repeated[rule]
    }
}

/// Whether two rules' conclusions (see [`Conclusions`]) name different
/// terms for some output both conclude on.
pub fn conflict(a: &[u32], b: &[u32]) -> bool {
    a.iter()
        .zip(b)
        .any(|(x, y)| *x != NONE && *y != NONE && x != y)
}

/// [`covers`] on cell values (0 = don't care).
pub fn covers_values(general: &[u32], specific: &[u32]) -> bool {
    general.iter().zip(specific).all(|(g, s)| *g == 0 || g == s)
}

/// Whether `general` covers `specific`: equal where `general` has a term.
pub fn covers(general: &[Option<usize>], specific: &[Option<usize>]) -> bool {
    general
        .iter()
        .zip(specific)
        .all(|(g, s)| g.is_none() || g == s)
}

pub fn mark_inputs(antecedent: &Antecedent, used: &mut [bool]) {
    match antecedent {
        Antecedent::Is { input, .. } => used[*input] = true,
        Antecedent::OutputIs { .. } => {}
        Antecedent::Not(inner) | Antecedent::Hedged(_, inner) => mark_inputs(inner, used),
        Antecedent::And(parts) | Antecedent::Or(parts) => {
            parts.iter().for_each(|p| mark_inputs(p, used))
        }
    }
}

/// The conditions of every blend context, in the default fusion and the
/// named ones: they read input terms as rules do.
pub fn context_conditions(controller: &Controller) -> impl Iterator<Item = &Antecedent> {
    std::iter::once(&controller.fusion)
        .chain(controller.alternatives.iter().map(|a| &a.fusion))
        .flat_map(|fusion| match fusion {
            crate::ir::Fusion::Blend { contexts, .. } => contexts.as_slice(),
            crate::ir::Fusion::Lexicographic { .. } | crate::ir::Fusion::Aggregate { .. } => &[],
        })
        .map(|context| &context.condition)
}

/// Formats a value for messages: up to 4 decimals.
pub fn num(x: f64) -> String {
    let text = format!("{x:.4}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}
