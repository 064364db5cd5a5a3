//! Walking products of sampled input universes, shared by the coverage and
//! dead-rule lints; and grouping uncovered points by the terms that dominate
//! there, with one witness each.

use super::context::{Context, Sampled, num};

/// Calls `visit` at every point of the product of `samples` over `inputs`
/// (above `MAX_WALK` points, at `RANDOM_SAMPLES` seeded random ones), with
/// the sample index per listed input and the flat membership vector (entries
/// of other inputs are 0); the walk stops when `visit` returns `false`.
pub fn walk(
    context: &Context,
    inputs: &[usize],
    samples: &[Sampled],
    mut visit: impl FnMut(&[usize], &[f64]) -> bool,
) {
    let tables = context.tables;
    let mut memberships = vec![0.0; tables.input_terms.len()];
    let mut index = vec![0usize; inputs.len()];
    if inputs.iter().any(|&i| samples[i].points.is_empty()) {
        return;
    }
    let set = |index: &[usize], memberships: &mut [f64]| {
        for (slot, &input) in inputs.iter().enumerate() {
            let first = tables.inputs[input].first_term;
            for (t, m) in samples[input].memberships.iter().enumerate() {
                memberships[first + t] = m[index[slot]];
            }
        }
    };
    // A grid too large to walk (expressions over many inputs) is sampled.
    if let Sampling::Random(count) = Sampling::of(inputs, samples) {
        let mut rng = crate::rng::Noise::new(0x5EED);
        for _ in 0..count {
            for (slot, &input) in inputs.iter().enumerate() {
                index[slot] = (rng.next_u64() % samples[input].points.len() as u64) as usize;
            }
            set(&index, &mut memberships);
            if !visit(&index, &memberships) {
                return;
            }
        }
        return;
    }
    loop {
        set(&index, &mut memberships);
        if !visit(&index, &memberships) {
            return;
        }
        // Odometer increment.
        let mut slot = 0;
        loop {
            if slot == inputs.len() {
                return;
            }
            index[slot] += 1;
            if index[slot] < samples[inputs[slot]].points.len() {
                break;
            }
            index[slot] = 0;
            slot += 1;
        }
    }
}

/// The highest strength rule `r` of behaviour `b` can reach. For a
/// conjunction of cells it is exact up to sampling: the weight times the
/// minimum over its cells of each term's maximum on the fine grid. For an
/// expression it is the maximum over the coarse product grid of its inputs,
/// whose walk ends where the rule reaches its weight (a truth is at most 1).
pub fn strongest_possible(context: &Context, b: usize, r: usize) -> f64 {
    let rule = &context.controller.behaviours[b].rules[r];
    if let Some(cells) = context.cells(rule) {
        return cells
            .iter()
            .enumerate()
            .filter_map(|(input, cell)| cell.map(|t| context.fine_inputs[input].peak(t).0))
            .fold(1.0, f64::min)
            * rule.weight;
    }
    let mut used = vec![false; context.controller.inputs.len()];
    super::context::mark_inputs(&rule.antecedent, &mut used);
    let inputs: Vec<usize> = (0..used.len()).filter(|&i| used[i]).collect();
    let condition = &context.tables.behaviours[b].rules[r].condition;
    let mut best = 0.0f64;
    walk(
        context,
        &inputs,
        &context.coarse_inputs,
        |_, memberships| {
            best = best.max(rule.weight * condition.truth(memberships));
            best < rule.weight
        },
    );
    best
}

/// A rule that covers a point when its strength there is at least `at_least`
/// and above `above`.
#[derive(Clone, Copy)]
pub struct Covering {
    pub behaviour: usize,
    pub rule: usize,
    pub at_least: f64,
    pub above: f64,
}

/// Calls `gap` with the sample index per listed input at every point of the
/// product grid that no rule in `rules` covers.
///
/// When every rule is a conjunction of cells (table rows), a rule's strength
/// w * min(cells) passes a level exactly when every cell passes level / w, so
/// coverage is a question of bits: per input sample, the set of rules whose
/// cell passes there; a point is covered when some rule passes on every
/// input. The walk carries the set of rules still alive down the inputs, so a
/// point costs one AND. Expressions fall back to evaluating each rule.
pub fn uncovered(
    context: &Context,
    rules: &[Covering],
    inputs: &[usize],
    samples: &[Sampled],
    mut gap: impl FnMut(&[usize]),
) {
    let controller = context.controller;
    let cells: Option<Vec<Vec<Option<usize>>>> = rules
        .iter()
        .map(|c| context.cells(&controller.behaviours[c.behaviour].rules[c.rule]))
        .collect();
    let Some(cells) = cells else {
        walk(context, inputs, samples, |index, memberships| {
            let covered = rules.iter().any(|c| {
                let rule = &context.tables.behaviours[c.behaviour].rules[c.rule];
                let h = rule.weight * rule.condition.truth(memberships);
                h >= c.at_least && h > c.above
            });
            if !covered {
                gap(index);
            }
            true
        });
        return;
    };
    let words = rules.len().div_ceil(64).max(1);
    // masks[slot][k]: the rules whose cell on inputs[slot] passes at sample k.
    let masks: Vec<Vec<Vec<u64>>> = inputs
        .iter()
        .map(|&input| {
            (0..samples[input].points.len())
                .map(|k| {
                    let mut bits = vec![0u64; words];
                    for (r, c) in rules.iter().enumerate() {
                        let weight = controller.behaviours[c.behaviour].rules[c.rule].weight;
                        let passes = match cells[r][input] {
                            _ if weight <= 0.0 => false,
                            None => weight >= c.at_least && weight > c.above,
                            Some(t) => {
                                let m = weight * samples[input].memberships[t][k].min(1.0);
                                m >= c.at_least && m > c.above
                            }
                        };
                        if passes {
                            bits[r / 64] |= 1 << (r % 64);
                        }
                    }
                    bits
                })
                .collect()
        })
        .collect();
    // Rules reading an input outside `inputs` cannot be judged here; callers pass all they read.
    let mut alive = vec![vec![u64::MAX; words]; inputs.len() + 1];
    let mut index = vec![0usize; inputs.len()];
    if let Sampling::Random(count) = Sampling::of(inputs, samples) {
        let mut rng = crate::rng::Noise::new(0x5EED);
        for _ in 0..count {
            let mut bits = vec![u64::MAX; words];
            for (slot, mask) in masks.iter().enumerate() {
                index[slot] = (rng.next_u64() % mask.len() as u64) as usize;
                bits.iter_mut()
                    .zip(&mask[index[slot]])
                    .for_each(|(b, m)| *b &= m);
            }
            if bits.iter().all(|w| *w == 0) {
                gap(&index);
            }
        }
        return;
    }
    descend(&masks, 0, &mut alive, &mut index, &mut gap);
}

/// Product grids above this many points are sampled at random (seeded), not walked.
pub const MAX_WALK: f64 = 4_000_000.0;

/// How many points a random sample of a larger grid draws. Far fewer than
/// `MAX_WALK`: a walk is exhaustive, a sample is evidence either way, and the
/// lints sample once per rule and per behaviour, so a 10-input controller
/// (`rules/bbfm-plus.bbfm`: grids of 1e10 points) is linted in seconds, not
/// in many minutes.
pub const RANDOM_SAMPLES: usize = 100_000;

/// Whether a product grid is walked whole or sampled.
#[derive(Clone, Copy, PartialEq)]
pub enum Sampling {
    Whole,
    Random(usize),
}

impl Sampling {
    pub fn of(inputs: &[usize], samples: &[Sampled]) -> Sampling {
        let total: f64 = inputs
            .iter()
            .map(|&i| samples[i].points.len() as f64)
            .product();
        if total > MAX_WALK {
            Sampling::Random(RANDOM_SAMPLES)
        } else {
            Sampling::Whole
        }
    }
}

fn descend(
    masks: &[Vec<Vec<u64>>],
    slot: usize,
    alive: &mut [Vec<u64>],
    index: &mut [usize],
    gap: &mut impl FnMut(&[usize]),
) {
    if slot == masks.len() {
        if alive[slot].iter().all(|w| *w == 0) {
            gap(index);
        }
        return;
    }
    for k in 0..masks[slot].len() {
        let (above, below) = alive.split_at_mut(slot + 1);
        for (w, (a, m)) in below[0]
            .iter_mut()
            .zip(above[slot].iter().zip(&masks[slot][k]))
        {
            *w = a & m;
        }
        index[slot] = k;
        descend(masks, slot + 1, alive, index, gap);
    }
}

/// Uncovered points grouped by combination of dominant terms (one per input,
/// `None` where every term of that input is uncovered alike), with a witness.
pub struct Gaps {
    inputs: Vec<usize>,
    /// (combination, witness values, number of uncovered samples)
    found: Vec<(Vec<Option<usize>>, Vec<f64>, usize)>,
    /// Combination code (mixed radix over the inputs' term counts) -> index in `found`.
    seen: std::collections::HashMap<u64, usize>,
}

impl Gaps {
    pub fn new(inputs: &[usize]) -> Self {
        Gaps {
            inputs: inputs.to_vec(),
            found: Vec::new(),
            seen: std::collections::HashMap::new(),
        }
    }

    /// Records the uncovered point with sample `index[slot]` of each input.
    pub fn add(&mut self, samples: &[Sampled], index: &[usize]) {
        let mut code = 0u64;
        for (&i, &k) in self.inputs.iter().zip(index) {
            code =
                code * samples[i].memberships.len().max(1) as u64 + samples[i].dominant(k) as u64;
        }
        match self.seen.get(&code) {
            Some(&at) => self.found[at].2 += 1,
            None => {
                let combination = self
                    .inputs
                    .iter()
                    .zip(index)
                    .map(|(&i, &k)| Some(samples[i].dominant(k)))
                    .collect();
                let witness = self
                    .inputs
                    .iter()
                    .zip(index)
                    .map(|(&i, &k)| samples[i].points[k])
                    .collect();
                self.seen.insert(code, self.found.len());
                self.found.push((combination, witness, 1));
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        self.found.is_empty()
    }

    /// Merges combinations that differ in one input only and together cover
    /// all of its terms into one with `None` ("any") there, until nothing merges.
    pub fn merged(mut self, context: &Context) -> Vec<(Vec<Option<usize>>, Vec<f64>, usize)> {
        // Merging is quadratic in the gaps; past this many, report them as found.
        if self.found.len() > 2_000 {
            return self.found;
        }
        loop {
            let mut merged_any = false;
            for slot in 0..self.inputs.len() {
                let terms = context.controller.inputs[self.inputs[slot]].terms.len();
                let mut groups: Vec<(Vec<Option<usize>>, Vec<usize>)> = Vec::new();
                for (k, (c, _, _)) in self.found.iter().enumerate() {
                    if c[slot].is_none() {
                        continue;
                    }
                    let mut key = c.clone();
                    key[slot] = None;
                    match groups.iter_mut().find(|(g, _)| *g == key) {
                        Some((_, members)) => members.push(k),
                        None => groups.push((key, vec![k])),
                    }
                }
                for (key, members) in groups {
                    if members.len() == terms && terms > 1 {
                        let count = members.iter().map(|&m| self.found[m].2).sum();
                        let witness = self.found[members[0]].1.clone();
                        let mut keep: Vec<_> = self
                            .found
                            .iter()
                            .enumerate()
                            .filter(|(k, _)| !members.contains(k))
                            .map(|(_, f)| f.clone())
                            .collect();
                        keep.push((key, witness, count));
                        self.found = keep;
                        merged_any = true;
                        break;
                    }
                }
                if merged_any {
                    break;
                }
            }
            if !merged_any {
                return self.found;
            }
        }
    }

    /// `d_l is F, d_f is F, alpha is any` for a combination.
    pub fn describe(context: &Context, inputs: &[usize], combination: &[Option<usize>]) -> String {
        inputs
            .iter()
            .zip(combination)
            .map(|(&i, t)| {
                let v = &context.controller.inputs[i];
                match t {
                    Some(t) => format!("{} is {}", v.name, v.terms[*t].name),
                    None => format!("{} is any", v.name),
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// `d_l = 4, d_f = 4` for a witness.
    pub fn witness(context: &Context, inputs: &[usize], values: &[f64]) -> String {
        inputs
            .iter()
            .zip(values)
            .map(|(&i, &x)| format!("{} = {}", context.controller.inputs[i].name, num(x)))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The grid of a coverage walk, for messages: `9 points of d_l, 13 of alpha`.
pub fn describe_grid(context: &Context, inputs: &[usize], samples: &[Sampled]) -> String {
    let parts: Vec<String> = inputs
        .iter()
        .map(|&i| {
            format!(
                "{} {}",
                samples[i].points.len(),
                context.controller.inputs[i].name
            )
        })
        .collect();
    let total: f64 = inputs
        .iter()
        .map(|&i| samples[i].points.len() as f64)
        .product();
    match Sampling::of(inputs, samples) {
        Sampling::Whole => format!("{total} points: {}", parts.join(" x ")),
        Sampling::Random(n) => format!(
            "{n} points drawn at random (seeded) from {total:.3e}: {}",
            parts.join(" x ")
        ),
    }
}
