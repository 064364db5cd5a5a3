//! A tuned rule file: the original text with only the parameters' values
//! replaced, every other byte (comments, layout, the rest of each number)
//! kept.
//!
//! A value is written with `SIGNIFICANT_DIGITS` significant digits in the
//! unit it was written in (`35deg` stays in degrees), and stays inside its
//! range: a value whose rounding would leave the range is written as the
//! bound, in the bound's own text. A value equal to the original keeps the
//! original text.

use crate::ir::Parameter;

/// Significant digits of a rewritten value.
pub const SIGNIFICANT_DIGITS: usize = 4;

/// `text` with parameter `k`'s value written as `values[k]`.
pub fn rewrite(text: &str, parameters: &[Parameter], values: &[f64]) -> String {
    let mut edits: Vec<(usize, usize, String)> = parameters
        .iter()
        .zip(values)
        .filter(|(p, v)| p.value != **v)
        .map(|(p, &v)| {
            let written = written(text, p, v);
            (p.value_span.start, p.value_span.end, written)
        })
        .collect();
    edits.sort_by_key(|(start, _, _)| std::cmp::Reverse(*start));
    let mut out = text.to_string();
    for (start, end, replacement) in edits {
        out.replace_range(start..end, &replacement);
    }
    out
}

/// The text of `value` for parameter `p`, in the unit of its written value.
fn written(text: &str, p: &Parameter, value: f64) -> String {
    let original = &text[p.value_span.start..p.value_span.end];
    let degrees = original.trim_end().ends_with("deg");
    let (shown, read_back) = if degrees {
        let shown = significant(value.to_degrees(), SIGNIFICANT_DIGITS);
        let back = shown.parse::<f64>().unwrap_or(f64::NAN) * (std::f64::consts::PI / 180.0);
        (format!("{shown}deg"), back)
    } else {
        let shown = significant(value, SIGNIFICANT_DIGITS);
        let back = shown.parse::<f64>().unwrap_or(f64::NAN);
        (shown, back)
    };
    if read_back < p.min || value <= p.min {
        text[p.min_span.start..p.min_span.end].to_string()
    } else if read_back > p.max || value >= p.max {
        text[p.max_span.start..p.max_span.end].to_string()
    } else {
        shown
    }
}

/// `value` rounded to `digits` significant digits, without trailing zeros.
pub fn significant(value: f64, digits: usize) -> String {
    if value == 0.0 || !value.is_finite() {
        return "0".into();
    }
    let exponent = value.abs().log10().floor() as i64;
    let decimals = (digits as i64 - 1 - exponent).max(0) as usize;
    let text = format!("{value:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::parse;

    fn parameters(text: &str) -> Vec<Parameter> {
        let (file, errors) = parse(text);
        assert!(errors.is_empty(), "{errors:#?}");
        crate::ir::lower(&file).0.tuning.parameters
    }

    #[test]
    fn rounds_to_four_significant_digits() {
        assert_eq!(significant(0.712_345, 4), "0.7123");
        assert_eq!(significant(-12.3456, 4), "-12.35");
        assert_eq!(significant(1234.56, 4), "1235");
        assert_eq!(significant(0.5, 4), "0.5");
        assert_eq!(significant(0.000_123_46, 4), "0.0001235");
        assert_eq!(significant(-0.000_000_01, 2), "-0.00000001");
    }

    #[test]
    fn only_the_values_change_in_their_own_units_and_inside_the_ranges() {
        let text = "param a = 0.7 in [0.5, 0.9]  # near\n\
                    param turn = 35deg in [20deg, 50deg]\n\
                    param b = 1 in [0, 2]\n\
                    param c = 0.5 in [0.25, 0.75]\n";
        let p = parameters(text);
        let values = [0.612_345, 41.234_56f64.to_radians(), 1.0, 0.749_999_9];
        let out = rewrite(text, &p, &values);
        assert_eq!(
            out,
            "param a = 0.6123 in [0.5, 0.9]  # near\n\
             param turn = 41.23deg in [20deg, 50deg]\n\
             param b = 1 in [0, 2]\n\
             param c = 0.75 in [0.25, 0.75]\n"
        );
        // At a bound, the bound as written.
        let out = rewrite(text, &p, &[0.9, 20f64.to_radians(), 0.0, 0.25]);
        assert!(out.starts_with("param a = 0.9 in"), "{out}");
        assert!(out.contains("turn = 20deg in"), "{out}");
        let reread = parameters(&out);
        for (q, p) in reread.iter().zip(&p) {
            assert!((p.min..=p.max).contains(&q.value), "{q:?}");
        }
    }
}
