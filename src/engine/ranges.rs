//! A set of grid indices kept as ascending, disjoint inclusive ranges: the
//! remaining set of the fast lexicographic selection. Its buffers are sized
//! when the engine is built, so narrowing it allocates nothing.

#[derive(Debug, Clone, Default)]
pub struct IndexRanges {
    ranges: Vec<(u32, u32)>,
    scratch: Vec<(u32, u32)>,
    points: usize,
}

impl IndexRanges {
    /// Room for `capacity` ranges.
    pub fn with_capacity(capacity: usize) -> IndexRanges {
        IndexRanges {
            ranges: Vec::with_capacity(capacity),
            scratch: Vec::with_capacity(capacity),
            points: 0,
        }
    }

    /// The whole grid `0..points` (`points > 0`).
    pub fn reset(&mut self, points: usize) {
        self.ranges.clear();
        self.ranges.push((0, points as u32 - 1));
        self.points = points;
    }

    /// The number of indices in the set.
    pub fn len(&self) -> usize {
        self.points
    }

    pub fn is_empty(&self) -> bool {
        self.points == 0
    }

    pub fn ranges(&self) -> &[(u32, u32)] {
        &self.ranges
    }

    /// Keeps the indices that lie in at least one of `keep` (inclusive ranges
    /// in any order; reordered and merged in place). With `a` ranges kept
    /// before and `b` in `keep`, at most `a + b - 1` remain.
    pub fn retain_union(&mut self, keep: &mut Vec<(u32, u32)>) {
        keep.sort_unstable();
        let mut merged = 0;
        for k in 0..keep.len() {
            let (lo, hi) = keep[k];
            if merged > 0 && lo <= keep[merged - 1].1.saturating_add(1) {
                keep[merged - 1].1 = keep[merged - 1].1.max(hi);
            } else {
                keep[merged] = (lo, hi);
                merged += 1;
            }
        }
        keep.truncate(merged);
        self.scratch.clear();
        self.points = 0;
        let (mut a, mut b) = (0, 0);
        while a < self.ranges.len() && b < keep.len() {
            let (lo, hi) = (
                self.ranges[a].0.max(keep[b].0),
                self.ranges[a].1.min(keep[b].1),
            );
            if lo <= hi {
                self.scratch.push((lo, hi));
                self.points += (hi - lo) as usize + 1;
            }
            if self.ranges[a].1 < keep[b].1 {
                a += 1;
            } else {
                b += 1;
            }
        }
        std::mem::swap(&mut self.ranges, &mut self.scratch);
    }

    /// The `k`-th smallest index of the set (`k < len`).
    pub fn nth(&self, mut k: usize) -> u32 {
        for &(lo, hi) in &self.ranges {
            let size = (hi - lo) as usize + 1;
            if k < size {
                return lo + k as u32;
            }
            k -= size;
        }
        unreachable!("nth beyond the set")
    }

    pub fn first(&self) -> u32 {
        self.ranges[0].0
    }

    pub fn last(&self) -> u32 {
        self.ranges[self.ranges.len() - 1].1
    }

    /// The largest index below `bound`, if any.
    pub fn last_below(&self, bound: u32) -> Option<u32> {
        let after = self.ranges.partition_point(|&(lo, _)| lo < bound);
        after
            .checked_sub(1)
            .map(|k| self.ranges[k].1.min(bound - 1))
    }

    /// The smallest index at or above `bound`, if any.
    pub fn first_from(&self, bound: u32) -> Option<u32> {
        let after = self.ranges.partition_point(|&(_, hi)| hi < bound);
        self.ranges.get(after).map(|&(lo, _)| lo.max(bound))
    }

    /// Every index, ascending.
    pub fn iter(&self) -> impl Iterator<Item = u32> + '_ {
        self.ranges.iter().flat_map(|&(lo, hi)| lo..=hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(ranges: &[(u32, u32)]) -> IndexRanges {
        let mut s = IndexRanges::with_capacity(8);
        s.reset(100);
        s.retain_union(&mut ranges.to_vec());
        s
    }

    #[test]
    fn retain_union_intersects_with_the_merged_union() {
        let mut s = set(&[(10, 20), (40, 50)]);
        assert_eq!(s.len(), 22);
        // Overlapping and adjacent keeps merge; the result is the intersection.
        s.retain_union(&mut vec![(45, 60), (15, 18), (19, 42)]);
        assert_eq!(s.ranges(), &[(15, 20), (40, 42), (45, 50)]);
        assert_eq!(s.len(), 6 + 3 + 6);
        assert_eq!(s.iter().count(), s.len());
        assert_eq!((s.first(), s.last(), s.nth(6), s.nth(9)), (15, 50, 40, 45));
    }

    #[test]
    fn neighbours_of_a_bound() {
        let s = set(&[(10, 20), (40, 50)]);
        assert_eq!(s.last_below(10), None);
        assert_eq!(s.last_below(15), Some(14));
        assert_eq!(s.last_below(30), Some(20));
        assert_eq!(s.first_from(30), Some(40));
        assert_eq!(s.first_from(45), Some(45));
        assert_eq!(s.first_from(51), None);
    }
}
