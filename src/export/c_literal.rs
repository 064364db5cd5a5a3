//! C spellings of numbers and names.

/// A C double constant with the same bits as `value`: Rust's `{:e}` is the
/// shortest decimal that round-trips, and C compilers round decimal
/// constants correctly, so the C constant is the same double.
pub fn double(value: f64) -> String {
    if value.is_nan() {
        "NAN".to_string()
    } else if value.is_infinite() {
        if value > 0.0 { "HUGE_VAL" } else { "-HUGE_VAL" }.to_string()
    } else {
        format!("{value:e}")
    }
}

/// The smallest unsigned C type that holds every value up to `max`, with its size.
pub fn index_type(max: usize) -> (&'static str, usize) {
    if max <= u8::MAX as usize {
        ("uint8_t", 1)
    } else if max <= u16::MAX as usize {
        ("uint16_t", 2)
    } else {
        ("uint32_t", 4)
    }
}

/// Whether `name` is a C identifier (ASCII letters, digits and `_`, not
/// starting with a digit), so that it can prefix the header's names.
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A C identifier made from a file stem: other characters become `_`, and a
/// leading digit (or an empty stem) gets a `c_` in front.
pub fn identifier_from(stem: &str) -> String {
    let mut name: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if !name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        name.insert_str(0, "c_");
    }
    name
}

/// Text for inside a C comment: a `*/` would end it early.
pub fn comment_text(text: &str) -> String {
    text.replace("*/", "* /")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_round_trip() {
        for value in [0.01, -0.5, 1e-9, 0.1 + 0.2, f64::MIN_POSITIVE, -0.0, 4.3] {
            let text = double(value);
            assert_eq!(text.parse::<f64>().map(f64::to_bits), Ok(value.to_bits()));
        }
        assert_eq!(double(f64::NEG_INFINITY), "-HUGE_VAL");
    }

    #[test]
    fn identifiers_from_stems() {
        assert_eq!(identifier_from("bbfm"), "bbfm");
        assert_eq!(identifier_from("my-robot.v2"), "my_robot_v2");
        assert_eq!(identifier_from("2wheels"), "c_2wheels");
        assert_eq!(identifier_from(""), "c_");
        assert!(is_identifier("_x9") && !is_identifier("9x") && !is_identifier("a-b"));
    }
}
