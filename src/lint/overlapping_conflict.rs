use super::context::{Conclusions, NONE, and, covers_values, num, ones};
use super::{Context, Finding, Findings, Level, Lint};

pub const LINT: Lint = Lint {
    code: "L003",
    name: "overlapping-conflict",
    default: Level::Warn,
    summary: "two rules fire together strongly but ask for barely overlapping outputs",
    doc: "What it does: the graded version of `conflicting-rules`. For two conjunction rules of one behaviour whose conditions differ (and neither covers the other), it computes how strongly they can fire together, sup over the inputs of min(H1, H2) (per input, the sup of the min of the two cells' memberships, sampled on 401+ points of the universe; the min over inputs), and how much their consequents overlap, sup over the output grid of min(B1, B2). It reports pairs that fire together above 0.6 (neighbouring terms of a partition cross at about 0.5, so 0.6 means the two conditions overlap more than neighbours do) while their consequents overlap at 0.1 or less, with the input where they both fire and the two conclusions.

Why is this bad? Where both fire, the behaviour's output set has two separate peaks of similar height: the fusion picks one by the tie-break or by a lower priority, and a small change of input flips the command between them. This is how a robot oscillates in front of a symmetric obstacle.

Example:
    3: M N N => M Po
    6: N N M => M No   # both fire at 0.7 where d_l = d_r = 0.6, if N and M overlap that much",
    check,
};

/// How far apart two output terms are, by pair, only for the pairs asked
/// about: a square table of every pair would take a gigabyte for an output
/// of 8,000 terms.
type Apart = std::collections::HashMap<(usize, usize), (f64, f64)>;

fn check(context: &Context, findings: &mut Findings) {
    let settings = context.settings;
    let c = context.controller;
    // The consequents' overlap per output and pair of terms, as needed.
    // By pair of output terms, only the pairs asked about: a square table of
    // every pair would take a gigabyte for an output of 8,000 terms.
    let mut apart_memo: Vec<Apart> = vec![Apart::new(); c.outputs.len()];
    let apart = |memo: &mut Vec<Apart>, output: usize, a: usize, b: usize| {
        *memo[output]
            .entry((a, b))
            .or_insert_with(|| context.fine_outputs[output].overlap(a, b))
    };
    let mut candidates = Vec::new();
    for (b, behaviour) in c.behaviours.iter().enumerate() {
        if findings.allowed_in(b) {
            continue;
        }
        let rows = context.rows(b);
        let heights = Heights::new(context, rows);
        let conclusions = Conclusions::new(context, b);
        // Together is the min over inputs of the heights, times the lighter
        // weight: a pair can only pass where every input's height exceeds the
        // threshold divided by the heaviest weight. The bit sets of the cell
        // values that can pass with each value keep only those candidates.
        let heaviest = rows
            .conjunctions()
            .map(|r| behaviour.rules[r].weight)
            .fold(f64::NEG_INFINITY, f64::max);
        let threshold = settings.overlap / heaviest;
        let prune = heaviest > 0.0 && threshold.is_finite() && threshold > 0.0;
        let passing = |h: f64| !prune || h > threshold * (1.0 - 1e-9);
        let compatible = heights.compatible(rows, passing);
        for later in rows.conjunctions() {
            let v2 = rows.values(later);
            rows.matching(later, &mut candidates, |input, set| {
                and(set, &compatible[input][v2[input] as usize])
            });
            for earlier in ones(&candidates) {
                let (v1, v2) = (rows.values(earlier), rows.values(later));
                if covers_values(v1, v2) || covers_values(v2, v1) {
                    continue; // identical or shadowed: the other lints say it
                }
                let mut together = 1.0f64;
                for (input, (t1, t2)) in v1.iter().zip(v2).enumerate() {
                    if *t1 != 0 || *t2 != 0 {
                        together = together.min(heights.height(input, *t1, *t2));
                    }
                }
                // Each rule's strength is its weight times its condition.
                together *= conclusions.weights[earlier].min(conclusions.weights[later]);
                if together <= settings.overlap {
                    continue;
                }
                if findings.full() && !conclusions.repeats(earlier) && !conclusions.repeats(later) {
                    // Only counted: one finding per output where they part.
                    let (k1, k2) = (conclusions.of(earlier), conclusions.of(later));
                    for (output, (a, b2)) in k1.iter().zip(k2).enumerate() {
                        if *a == NONE || *b2 == NONE || a == b2 {
                            continue;
                        }
                        let (apart, _) = apart(&mut apart_memo, output, *a as usize, *b2 as usize);
                        if apart <= settings.consequent_overlap {
                            findings.count(Some(b), Some(later), Some(earlier));
                        }
                    }
                    continue;
                }
                let (c1, c2) = (
                    rows.cells(earlier).unwrap_or_default(),
                    rows.cells(later).unwrap_or_default(),
                );
                let (r1, r2) = (&behaviour.rules[earlier], &behaviour.rules[later]);
                for k in &r1.consequents {
                    let Some(other) = r2.consequents.iter().find(|o| o.output == k.output) else {
                        continue;
                    };
                    if other.term == k.term {
                        continue;
                    }
                    let (apart, at) = apart(&mut apart_memo, k.output, k.term, other.term);
                    if apart > settings.consequent_overlap {
                        continue;
                    }
                    findings.pair(b, later, earlier, || {
                        let witness: Vec<String> = c1
                            .iter()
                            .zip(c2)
                            .enumerate()
                            .filter_map(|(input, (t1, t2))| {
                                let (_, at) = heights.get(input, *t1, *t2)?;
                                Some(format!("{} = {}", c.inputs[input].name, num(at)))
                            })
                            .collect();
                        let output = &c.outputs[k.output];
                        Finding::new(
                            r2.span,
                            format!(
                                "{} and rule {} both fire at {} (at {}) but ask for `{}` {} and {}, which overlap only {} (at {} = {})",
                                context.rule_name(b, later),
                                r1.label,
                                num(together),
                                witness.join(", "),
                                output.name,
                                output.terms[k.term].name,
                                output.terms[other.term].name,
                                num(apart),
                                output.name,
                                num(at)
                            ),
                            "conflicts with an overlapping rule",
                        )
                        .note(r1.span, format!("rule {}", r1.label))
                        .help("make the conditions overlap less (narrower terms), or the conclusions agree more")
                    });
                }
            }
        }
    }
}

/// A cell value as an index: 0 = don't care, `t + 1` = term `t`.
fn value(cell: Option<usize>) -> usize {
    cell.map_or(0, |t| t + 1)
}

/// Per input, how strongly two cells can hold together, and where: a term
/// against a don't care is the term's peak, two terms their overlap;
/// computed once for the values the rules use. The table is square in the
/// values used, not in the terms: an input of 8,000 terms that the rows use
/// two of takes nine entries, not 64 million.
struct Heights {
    /// `table[input][slot(v1) * used[input].len() + slot(v2)]`; NaN where not computed.
    table: Vec<Vec<(f64, f64)>>,
    values: Vec<usize>,
    used: Vec<Vec<usize>>,
    /// `slot[input][value]`: the value's place in `used[input]` (`usize::MAX`: unused).
    slot: Vec<Vec<usize>>,
}

impl Heights {
    fn new(context: &Context, rows: &super::context::Rows) -> Heights {
        let mut table = Vec::new();
        let mut used = Vec::new();
        let mut sizes = Vec::new();
        let mut slot = Vec::new();
        for (input, samples) in context.fine_inputs.iter().enumerate().take(rows.width()) {
            let values = samples.memberships.len() + 1;
            let present: Vec<usize> = (0..values)
                .filter(|&v| {
                    let cell = v.checked_sub(1);
                    rows.having(input, cell).iter().any(|w| *w != 0)
                })
                .collect();
            let n = present.len();
            let mut places = vec![usize::MAX; values];
            for (k, &v) in present.iter().enumerate() {
                places[v] = k;
            }
            let mut t = vec![(f64::NAN, 0.0); n * n];
            for (k1, &v1) in present.iter().enumerate() {
                for (k2, &v2) in present.iter().enumerate() {
                    t[k1 * n + k2] = match (v1.checked_sub(1), v2.checked_sub(1)) {
                        (None, None) => (f64::NAN, 0.0),
                        (Some(t), None) | (None, Some(t)) => samples.peak(t),
                        (Some(a), Some(b)) => samples.overlap(a, b),
                    };
                }
            }
            table.push(t);
            used.push(present);
            sizes.push(values);
            slot.push(places);
        }
        Heights {
            table,
            values: sizes,
            used,
            slot,
        }
    }

    /// The height for two cell values (0 = don't care), not both don't cares.
    fn height(&self, input: usize, v1: u32, v2: u32) -> f64 {
        self.entry(input, v1 as usize, v2 as usize).0
    }

    /// The entry of two values the rows use (a value no row uses has none).
    fn entry(&self, input: usize, v1: usize, v2: usize) -> (f64, f64) {
        let (slots, n) = (&self.slot[input], self.used[input].len());
        match (slots[v1], slots[v2]) {
            (k1, k2) if k1 < n && k2 < n => self.table[input][k1 * n + k2],
            _ => (f64::NAN, 0.0),
        }
    }

    /// The height and where it is reached; `None` for two don't cares.
    fn get(&self, input: usize, t1: Option<usize>, t2: Option<usize>) -> Option<(f64, f64)> {
        if t1.is_none() && t2.is_none() {
            return None;
        }
        Some(self.entry(input, value(t1), value(t2)))
    }

    /// `compatible[input][v2]`: the rules whose cell for `input` can pass
    /// against `v2`, as a bit set.
    fn compatible(
        &self,
        rows: &super::context::Rows,
        passing: impl Fn(f64) -> bool,
    ) -> Vec<Vec<Vec<u64>>> {
        let words = rows.words();
        (0..self.table.len())
            .map(|input| {
                (0..self.values[input])
                    .map(|v2| {
                        if self.slot[input][v2] == usize::MAX {
                            return Vec::new(); // no row has this value
                        }
                        let mut set = vec![0u64; words];
                        for &v1 in &self.used[input] {
                            let pass = match self.get(input, v1.checked_sub(1), v2.checked_sub(1)) {
                                None => true,
                                Some((h, _)) => h.is_nan() || passing(h),
                            };
                            if pass {
                                for (s, w) in
                                    set.iter_mut().zip(rows.having(input, v1.checked_sub(1)))
                                {
                                    *s |= *w;
                                }
                            }
                        }
                        set
                    })
                    .collect()
            })
            .collect()
    }
}
