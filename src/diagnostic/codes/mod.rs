//! The registry of error codes: one row per code (code, name, one-line
//! summary, and the longer text `bbfm explain CODE` prints), as the lints
//! have theirs. Families live in their own files; `Problem::code` names the
//! code of each problem and takes the name from here.

mod inputs;
mod interchange;
mod names;
mod scenarios;
mod syntax;
mod values;

/// One error code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Code {
    /// `E0102`.
    pub code: &'static str,
    /// `unknown-term`.
    pub name: &'static str,
    /// One line for listings.
    pub summary: &'static str,
    /// What it means, how to fix it, an example.
    pub doc: &'static str,
}

/// The families, in code order.
const FAMILIES: &[&[Code]] = &[
    syntax::CODES,
    names::CODES,
    values::CODES,
    inputs::CODES,
    scenarios::CODES,
    interchange::CODES,
];

/// Every code, in code order.
pub fn all() -> impl Iterator<Item = &'static Code> {
    FAMILIES.iter().flat_map(|family| family.iter())
}

/// The code with this code (`E0102`, any case) or name (`unknown-term`).
pub fn find(code_or_name: &str) -> Option<&'static Code> {
    all().find(|c| c.code.eq_ignore_ascii_case(code_or_name) || c.name == code_or_name)
}

/// The name of `code`; every code `Problem::code` gives has a row (a test
/// checks it).
pub fn name_of(code: &str) -> &'static str {
    find(code).map_or("unregistered", |c| c.name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_unique_in_order_and_documented() {
        let codes: Vec<&Code> = all().collect();
        for pair in codes.windows(2) {
            assert!(
                pair[0].code < pair[1].code,
                "{} before {}",
                pair[0].code,
                pair[1].code
            );
        }
        for code in &codes {
            assert!(
                code.code.starts_with('E') && code.code.len() == 5,
                "{}",
                code.code
            );
            assert!(
                !code.summary.is_empty() && !code.doc.is_empty(),
                "{}",
                code.code
            );
            assert!(
                code.doc.contains("Example: "),
                "{} has no example",
                code.code
            );
            assert_eq!(find(code.name), Some(*code));
            assert_eq!(find(&code.code.to_lowercase()), Some(*code));
        }
    }

    #[test]
    fn every_code_the_problems_give_has_a_row() {
        let source = include_str!("../mod.rs");
        let mut given = 0;
        for (i, _) in source.match_indices("=> \"E") {
            let code = &source[i + 4..i + 9];
            assert!(find(code).is_some(), "{code} has no row in the registry");
            given += 1;
        }
        assert_eq!(
            given,
            all().count(),
            "a registered code that no problem gives"
        );
    }
}
