//! One table of names per enum of the language: what bbfm, fuzzylite, FCL
//! and MATLAB call each value. Parsing, diagnostics, the importers and the
//! exporters all read these tables, so a name is written once.

/// The names of one value in each format. The first FCL name is the one bbfm
/// writes; every listed name is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Names {
    /// The rule language's word (`algebraic_product`).
    pub bbfm: &'static str,
    /// fuzzylite's class name (`AlgebraicProduct`), as FLL writes it.
    pub fuzzylite: &'static str,
    /// IEC 61131-7's and its dialects' abbreviations (`PROD`), read ignoring
    /// case; empty where FCL has none (then the fuzzylite name is written).
    pub fcl: &'static [&'static str],
    /// Further FCL names that are read but never written (jFuzzyLogic's
    /// `DMIN` for `DPROD`, `SUM` for fuzzylite's `UnboundedSum`).
    pub fcl_read: &'static [&'static str],
    /// MATLAB's built-in names (`prod`); empty where MATLAB has none.
    pub matlab: &'static [&'static str],
}

impl Names {
    /// Every name of one value.
    pub const fn new(
        bbfm: &'static str,
        fuzzylite: &'static str,
        fcl: &'static [&'static str],
        fcl_read: &'static [&'static str],
        matlab: &'static [&'static str],
    ) -> Names {
        Names {
            bbfm,
            fuzzylite,
            fcl,
            fcl_read,
            matlab,
        }
    }

    /// A word of the language alone: no other tool names this value (its
    /// foreign names are empty, and no foreign name finds it).
    pub const fn only(bbfm: &'static str) -> Names {
        Names::two(bbfm, "")
    }

    /// Only a language name and fuzzylite's (no FCL or MATLAB spelling).
    pub const fn two(bbfm: &'static str, fuzzylite: &'static str) -> Names {
        Names {
            bbfm,
            fuzzylite,
            fcl: &[],
            fcl_read: &[],
            matlab: &[],
        }
    }
}

/// An enum of the language with its name table.
pub trait Vocabulary: Copy + PartialEq + Sized + 'static {
    /// What one value is called in messages (`t-norm`).
    const WHAT: &'static str;
    /// Every value with its names, in the order messages list them.
    const TABLE: &'static [(Self, Names)];

    fn names(self) -> &'static Names {
        &Self::TABLE
            .iter()
            .find(|(value, _)| *value == self)
            .expect("every value has a row in its TABLE")
            .1
    }

    /// The rule language's word.
    fn name(self) -> &'static str {
        self.names().bbfm
    }

    fn from_name(name: &str) -> Option<Self> {
        Self::TABLE
            .iter()
            .find(|(_, n)| n.bbfm == name)
            .map(|(v, _)| *v)
    }

    fn fuzzylite_name(self) -> &'static str {
        self.names().fuzzylite
    }

    fn from_fuzzylite_name(name: &str) -> Option<Self> {
        Self::TABLE
            .iter()
            .find(|(_, n)| !n.fuzzylite.is_empty() && n.fuzzylite == name)
            .map(|(v, _)| *v)
    }

    /// The FCL name bbfm writes: the first abbreviation, else fuzzylite's
    /// class name (which fuzzylite's FCL importer takes).
    fn fcl_name(self) -> &'static str {
        let names = self.names();
        names.fcl.first().copied().unwrap_or(names.fuzzylite)
    }

    /// An FCL abbreviation (any case), else a fuzzylite class name (exact).
    fn from_fcl_name(name: &str) -> Option<Self> {
        Self::TABLE
            .iter()
            .find(|(_, n)| {
                n.fcl
                    .iter()
                    .chain(n.fcl_read)
                    .any(|f| f.eq_ignore_ascii_case(name))
            })
            .map(|(v, _)| *v)
            .or_else(|| Self::from_fuzzylite_name(name))
    }

    fn from_matlab_name(name: &str) -> Option<Self> {
        Self::TABLE
            .iter()
            .find(|(_, n)| n.matlab.contains(&name))
            .map(|(v, _)| *v)
    }

    /// Every value, in table order.
    fn all() -> impl Iterator<Item = Self> {
        Self::TABLE.iter().map(|(v, _)| *v)
    }

    /// The language's words, in table order.
    fn bbfm_names() -> impl Iterator<Item = &'static str> {
        Self::TABLE.iter().map(|(_, n)| n.bbfm)
    }
}

/// `` `a`, `b` or `c` ``: names for a help line.
pub fn one_of<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    let quoted: Vec<String> = names.into_iter().map(|n| format!("`{n}`")).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_of_joins_with_commas_and_or() {
        assert_eq!(one_of(["a"]), "`a`");
        assert_eq!(one_of(["a", "b", "c"]), "`a`, `b` or `c`");
        assert_eq!(one_of([]), "");
    }
}
