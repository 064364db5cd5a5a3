//! What an FCL `METHOD` name means. The names of norms and defuzzifiers
//! themselves (IEC 61131-7's, fuzzylite's class names, jFuzzyLogic's
//! aliases) are the vocabulary's (`fuzzy::Vocabulary::from_fcl_name`); this
//! adds the one defuzzifier FCL names that bbfm lacks.

use crate::fuzzy::{Defuzzifier, Vocabulary};

/// What a `METHOD` name means: a defuzzifier bbfm has, or one it lacks.
pub enum Method {
    Known(Defuzzifier),
    /// jFuzzyLogic's `COGF`: named in the error.
    Unsupported,
    Unknown,
}

pub fn method(name: &str) -> Method {
    if name.eq_ignore_ascii_case("COGF") {
        return Method::Unsupported;
    }
    match Defuzzifier::from_fcl_name(name) {
        Some(d) => Method::Known(d),
        None => Method::Unknown,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::{SNorm, TNorm};

    #[test]
    fn every_name_bbfm_writes_reads_back() {
        for t in TNorm::ALL {
            assert_eq!(TNorm::from_fcl_name(t.fcl_name()), Some(t));
            let s = t.dual();
            assert_eq!(s.dual(), Some(t));
            assert_eq!(SNorm::from_fcl_name(s.fcl_name()), Some(s));
        }
        for s in [SNorm::NormalizedSum, SNorm::UnboundedSum] {
            assert_eq!(SNorm::from_fcl_name(s.fcl_name()), Some(s));
        }
        for d in Defuzzifier::all() {
            assert!(matches!(method(d.fcl_name()), Method::Known(m) if m == d));
        }
        assert!(matches!(method("cogf"), Method::Unsupported));
        assert_eq!(TNorm::from_fcl_name("prod"), Some(TNorm::AlgebraicProduct));
        assert_eq!(TNorm::from_fcl_name("algebraicproduct"), None);
    }
}
