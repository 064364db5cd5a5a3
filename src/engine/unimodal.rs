//! Output terms whose samples rise to one peak and then fall (Gaussians,
//! triangles, trapezoids, shoulders, singletons, rising or falling sigmoids).
//! For such a term the plateau `{j : min(H, mu(j)) >= c}` is one index range,
//! and its maximum over a range sits at the peak or at the end nearest to it,
//! so the fast path needs a binary search instead of a pass over the grid.
//!
//! Precision: the table keeps one f32 per sample, only as a guide, to halve
//! its size. Rounding f64 to f32 is monotone, so `f32(mu) < f32(c)` proves
//! `mu < c` and `f32(mu) > f32(c)` proves `mu > c`; the samples that round to
//! the same f32 as `c` are decided on their exact f64 value, recomputed from
//! the shape. Every answer is the f64 answer of the dense path.

use crate::membership::Shape;

#[derive(Debug, Clone, PartialEq)]
pub struct UnimodalTerm {
    guide: Vec<f32>,
    exact: Exact,
    /// The first index of the largest sample.
    peak: usize,
    top: f64,
    /// Where the searches of `at_least` start and end: for `k` in
    /// `0..=BUCKETS` and `b = k / BUCKETS`, `rise_at[k]` is how many guides of
    /// the rising side are below `b`, `fall_at[k]` how many of the falling
    /// side (from the peak) are above it. A cutoff between two bounds is then
    /// searched for among the few guides between their two answers.
    rise_at: Vec<u32>,
    fall_at: Vec<u32>,
}

/// Buckets of the cutoffs in [0, 1) for the searches of `at_least`.
const BUCKETS: usize = 32;

/// The bucket `k` with `k / BUCKETS <= c < (k + 1) / BUCKETS`, if `c` is in
/// [0, 1) (the scaling by a power of two is exact).
fn bucket(c: f32) -> Option<usize> {
    let scaled = c * BUCKETS as f32;
    (scaled >= 0.0 && scaled < BUCKETS as f32).then_some(scaled as usize)
}

/// The bucket bounds `k / BUCKETS`, exact in f32.
fn bucket_bound(k: usize) -> f32 {
    k as f32 / BUCKETS as f32
}

/// Where the exact f64 value of a sample comes from.
#[derive(Debug, Clone, PartialEq)]
enum Exact {
    /// Every sample is an f32 already (a singleton's 0 and 1).
    Guide,
    /// Sample `j` is `shape.membership(min + j * step)`, as the compiler sampled it.
    Shape { shape: Shape, min: f64, step: f64 },
}

impl UnimodalTerm {
    /// The table for a term sampled on the grid `min + j * step`, or `None`
    /// when the samples are not unimodal (or contain NaN), or when they cannot
    /// be recomputed bit for bit from the shape.
    pub fn new(samples: &[f64], shape: Shape, min: f64, step: f64) -> Option<UnimodalTerm> {
        if samples.is_empty() || samples.iter().any(|s| s.is_nan()) {
            return None;
        }
        let top = samples.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let peak = samples.iter().position(|&s| s == top)?;
        let rises = samples[..=peak].windows(2).all(|w| w[0] <= w[1]);
        let falls = samples[peak..].windows(2).all(|w| w[0] >= w[1]);
        if !(rises && falls) {
            return None;
        }
        let exact = if samples.iter().all(|&s| s as f32 as f64 == s) {
            Exact::Guide
        } else {
            Exact::Shape { shape, min, step }
        };
        let guide: Vec<f32> = samples.iter().map(|&s| s as f32).collect();
        let (rise, fall) = (&guide[..=peak], &guide[peak..]);
        let rise_at = (0..=BUCKETS)
            .map(|k| rise.partition_point(|&g| g < bucket_bound(k)) as u32)
            .collect();
        let fall_at = (0..=BUCKETS)
            .map(|k| fall.partition_point(|&g| g > bucket_bound(k)) as u32)
            .collect();
        let term = UnimodalTerm {
            guide,
            exact,
            peak,
            top,
            rise_at,
            fall_at,
        };
        let recomputed = samples.iter().enumerate().all(|(j, &s)| term.value(j) == s);
        recomputed.then_some(term)
    }

    /// The largest sample.
    pub fn top(&self) -> f64 {
        self.top
    }

    /// The exact sample at grid index `j`.
    pub fn value(&self, j: usize) -> f64 {
        match &self.exact {
            Exact::Guide => self.guide[j] as f64,
            Exact::Shape { shape, min, step } => shape.membership(min + j as f64 * step),
        }
    }

    /// The largest sample over the ascending, disjoint inclusive `ranges`
    /// (non-empty): the peak if a range holds it, else the nearer end of the
    /// closest range on either side.
    pub fn max_over(&self, ranges: &[(u32, u32)]) -> f64 {
        let peak = self.peak as u32;
        let after = ranges.partition_point(|&(_, hi)| hi < peak);
        match ranges.get(after) {
            Some(&(lo, _)) if lo <= peak => self.top,
            right => {
                let left = after
                    .checked_sub(1)
                    .map(|k| self.value(ranges[k].1 as usize));
                let right = right.map(|&(lo, _)| self.value(lo as usize));
                left.into_iter()
                    .chain(right)
                    .fold(f64::NEG_INFINITY, f64::max)
            }
        }
    }

    /// The indices whose sample is at least `c`, as an inclusive range, or
    /// `None` when there are none.
    pub fn at_least(&self, c: f64) -> Option<(u32, u32)> {
        if self.top < c {
            return None;
        }
        let guide_c = c as f32;
        // Rising side: non-decreasing, so the samples below c come first.
        let rise = &self.guide[..=self.peak];
        let sure_below = match bucket(guide_c) {
            Some(k) => {
                let (lo, hi) = (self.rise_at[k] as usize, self.rise_at[k + 1] as usize);
                lo + rise[lo..hi].partition_point(|&g| g < guide_c)
            }
            None => rise.partition_point(|&g| g < guide_c),
        };
        let unsure_end = sure_below + prefix(&rise[sure_below..], |&g| g <= guide_c);
        let first = sure_below + partition(sure_below..unsure_end, |j| self.value(j) < c);
        // Falling side: non-increasing, so the samples at least c come first.
        let fall = &self.guide[self.peak..];
        let sure_above = match bucket(guide_c) {
            Some(k) => {
                let (lo, hi) = (self.fall_at[k + 1] as usize, self.fall_at[k] as usize);
                lo + fall[lo..hi].partition_point(|&g| g > guide_c)
            }
            None => fall.partition_point(|&g| g > guide_c),
        };
        let unsure_end = sure_above + prefix(&fall[sure_above..], |&g| g >= guide_c);
        let kept = sure_above
            + partition(self.peak + sure_above..self.peak + unsure_end, |j| {
                self.value(j) >= c
            });
        // The peak itself is at least c, so both sides keep at least it.
        Some((first as u32, (self.peak + kept - 1) as u32))
    }

    /// Heap bytes of the table, for the memory budget.
    pub fn heap_bytes(&self) -> usize {
        self.guide.capacity() * std::mem::size_of::<f32>()
            + (self.rise_at.capacity() + self.fall_at.capacity()) * std::mem::size_of::<u32>()
    }
}

/// How many items at the start of `items` satisfy `pred`, which holds on a
/// prefix: a few steps of linear scan first, since the run of guide values
/// equal to the cutoff's is usually empty or one or two long.
fn prefix(items: &[f32], pred: impl Fn(&f32) -> bool) -> usize {
    match items.iter().take(4).position(|g| !pred(g)) {
        Some(n) => n,
        None => 4.min(items.len()) + items[4.min(items.len())..].partition_point(pred),
    }
}

/// How many indices at the start of `range` satisfy `pred`, which must hold
/// on a prefix of it (a binary search on exact values, usually over 0-2 indices).
fn partition(range: std::ops::Range<usize>, pred: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (range.start, range.end);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if pred(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo - range.start
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid -1 .. 1 step 0.01, as the compiler builds it.
    const MIN: f64 = -1.0;
    const STEP: f64 = 0.01;
    const POINTS: usize = 201;

    fn sampled(shape: &Shape) -> Vec<f64> {
        (0..POINTS)
            .map(|j| shape.membership(MIN + j as f64 * STEP))
            .collect()
    }

    fn shapes() -> Vec<Shape> {
        vec![
            Shape::Gaussian {
                center: 0.1,
                sigma: 0.05,
            },
            Shape::Gaussian {
                center: -3.0,
                sigma: 0.5,
            },
            Shape::Sigmoid {
                slope: 12.0,
                inflection: 0.3,
            },
            Shape::Sigmoid {
                slope: -7.0,
                inflection: -0.2,
            },
            Shape::Triangle {
                a: -0.5,
                b: 0.0,
                c: 0.25,
            },
            Shape::Trapezoid {
                a: -0.8,
                b: -0.2,
                c: 0.2,
                d: 0.9,
            },
            Shape::SShape {
                start: -0.3,
                end: 0.4,
            },
        ]
    }

    /// Every sample value, its f64 neighbours, and values that round to the
    /// same f32 as a sample: the cutoffs where the f32 guide is unsure.
    fn cutoffs(samples: &[f64]) -> Vec<f64> {
        let mut cutoffs = vec![1e-300, 0.5, 1.0, 1.5];
        // The bounds of the search buckets and their neighbours.
        for k in 1..=BUCKETS {
            let bound = bucket_bound(k) as f64;
            let bits = bound.to_bits();
            cutoffs.extend([bound, f64::from_bits(bits - 1), f64::from_bits(bits + 1)]);
        }
        for &s in samples.iter().filter(|&&s| s > 0.0) {
            let bits = s.to_bits();
            let near_f32 = s as f32 as f64;
            cutoffs.extend([
                s,
                f64::from_bits(bits - 1),
                f64::from_bits(bits + 1),
                near_f32,
            ]);
            cutoffs.extend([near_f32 * (1.0 + 1e-9), near_f32 * (1.0 - 1e-9)]);
        }
        cutoffs
    }

    #[test]
    fn at_least_is_the_dense_plateau_for_every_cutoff() {
        for shape in shapes() {
            let samples = sampled(&shape);
            let term = UnimodalTerm::new(&samples, shape.clone(), MIN, STEP).expect("unimodal");
            assert!(matches!(term.exact, Exact::Shape { .. }), "{shape:?}");
            for c in cutoffs(&samples) {
                let dense: Vec<usize> = (0..POINTS).filter(|&j| samples[j] >= c).collect();
                let expected = dense
                    .first()
                    .map(|&lo| (lo as u32, *dense.last().unwrap() as u32));
                assert_eq!(term.at_least(c), expected, "{shape:?} at {c:e}");
            }
        }
    }

    #[test]
    fn max_over_ranges_is_the_dense_maximum() {
        let rangesets: &[&[(u32, u32)]] = &[
            &[(0, 200)],
            &[(0, 10)],
            &[(190, 200)],
            &[(3, 9), (40, 60), (150, 160)],
            &[(95, 96)],
            &[(100, 100), (120, 130)],
        ];
        for shape in shapes() {
            let samples = sampled(&shape);
            let term = UnimodalTerm::new(&samples, shape.clone(), MIN, STEP).expect("unimodal");
            for ranges in rangesets {
                let dense = ranges
                    .iter()
                    .flat_map(|&(lo, hi)| lo..=hi)
                    .map(|j| samples[j as usize])
                    .fold(f64::NEG_INFINITY, f64::max);
                assert_eq!(term.max_over(ranges), dense, "{shape:?} on {ranges:?}");
            }
        }
    }

    #[test]
    fn singletons_are_exact_in_the_guide() {
        let mut samples = vec![0.0; POINTS];
        samples[37] = 1.0;
        // The shape is not consulted: a singleton's samples are 0 and 1.
        let term =
            UnimodalTerm::new(&samples, Shape::Singleton { at: 0.0 }, MIN, STEP).expect("unimodal");
        assert_eq!(term.exact, Exact::Guide);
        assert_eq!(term.at_least(1.0 - 1e-12), Some((37, 37)));
        assert_eq!(term.max_over(&[(0, 36), (38, 200)]), 0.0);
    }

    #[test]
    fn other_samples_are_refused() {
        let shape = Shape::Gaussian {
            center: 0.0,
            sigma: 0.3,
        };
        // Two bumps: the plateau of a cutoff need not be one range.
        let mut two_bumps = sampled(&shape);
        let bumps = sampled(&Shape::Gaussian {
            center: 0.8,
            sigma: 0.05,
        });
        for (s, b) in two_bumps.iter_mut().zip(&bumps) {
            *s = s.max(*b);
        }
        assert_eq!(
            UnimodalTerm::new(&two_bumps, shape.clone(), MIN, STEP),
            None
        );
        // Samples the shape does not reproduce (here: another grid).
        assert_eq!(
            UnimodalTerm::new(&sampled(&shape), shape.clone(), MIN, 0.02),
            None
        );
        let mut nan = sampled(&shape);
        nan[3] = f64::NAN;
        assert_eq!(UnimodalTerm::new(&nan, shape, MIN, STEP), None);
    }
}
