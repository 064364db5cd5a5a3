//! The min and max of the hot folds without `f64::min`'s and `f64::max`'s
//! NaN handling, which costs a compare and three bit operations per step.
//!
//! Every fold here starts from a number (1 for an and, 0 for a max), and a
//! step keeps `acc` unless `x` is strictly smaller (larger), so `acc` never
//! becomes NaN: a NaN `x` is skipped, as `f64::min(acc, x)` skips it. On equal
//! values `acc` is kept, which is the operand `f64::min` and `f64::max` give
//! on x86-64 (`minsd`/`maxsd` return their second operand); only the sign of
//! a zero could tell them apart, and `f64::min` leaves that unspecified.

/// `acc.min(x)` for a non-NaN `acc`.
#[inline(always)]
pub fn lower(acc: f64, x: f64) -> f64 {
    if x < acc { x } else { acc }
}

/// `acc.max(x)` for a non-NaN `acc`.
#[inline(always)]
pub fn higher(acc: f64, x: f64) -> f64 {
    if x > acc { x } else { acc }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_from_a_number_equal_the_std_folds_bit_for_bit() {
        let values = [
            0.0,
            1.0,
            0.25,
            f64::NAN,
            0.5,
            1e-300,
            f64::MIN_POSITIVE,
            0.75,
            f64::INFINITY,
            0.3,
            0.25,
        ];
        // Every window of the values, folded from 1 (and) and 0 (max).
        for start in 0..values.len() {
            for end in start..=values.len() {
                let window = &values[start..end];
                let std_min = window.iter().copied().fold(1.0, f64::min);
                let std_max = window.iter().copied().fold(0.0, f64::max);
                assert_eq!(
                    window.iter().copied().fold(1.0, lower).to_bits(),
                    std_min.to_bits()
                );
                assert_eq!(
                    window.iter().copied().fold(0.0, higher).to_bits(),
                    std_max.to_bits()
                );
            }
        }
    }
}
