//! The vocabulary of fuzzy logic the language names: every enum of the
//! language (t-norms, s-norms, hedges, defuzzifiers, weighted types, fusion
//! strategies, tie-breaks, combine modes) with its formula, its values and
//! one table of its names in bbfm, fuzzylite, FCL and MATLAB
//! ([`Vocabulary`]). The shapes' table (`membership::SHAPES`: each shape's
//! name and parameter order in bbfm, fuzzylite, jFuzzyLogic's FCL and
//! MATLAB) lives with their formulas in `membership`. A leaf beside
//! `membership`: lowering,
//! diagnostics, the importers and exporters and the engine all read these,
//! and nothing here knows any of them.

mod defuzzifier;
mod fusion;
mod hedge;
mod norm;
mod vocabulary;
mod weighted;

pub use defuzzifier::{
    Defuzzifier, MAXIMUM_TOLERANCE, fuzzylite_defuzzify, fuzzylite_defuzzify_within,
    fuzzylite_degree, weighted_defuzzify,
};
pub use fusion::{Combine, Strategy, TieBreak};
pub use hedge::Hedge;
pub use norm::{SNorm, TNorm};
pub use vocabulary::{Names, Vocabulary, one_of};
pub use weighted::WeightedType;

#[cfg(test)]
mod tests {
    use super::*;

    /// Each enum's `ALL` (what the engine and the C export count on) lists
    /// the rows of its name table, in table order.
    #[test]
    fn every_all_list_is_its_table() {
        assert!(TNorm::all().eq(TNorm::ALL));
        assert!(SNorm::all().eq(SNorm::ALL));
        assert!(Hedge::all().eq(Hedge::ALL));
        assert!(TieBreak::all().eq(TieBreak::ALL));
        assert!(Combine::all().eq(Combine::ALL));
        assert!(WeightedType::all().eq(WeightedType::ALL));
        let blend_and_weighted = Defuzzifier::ALL.into_iter().chain(Defuzzifier::WEIGHTED);
        assert!(Defuzzifier::all().eq(blend_and_weighted));
        assert_eq!(Strategy::all().count(), 3);
    }

    /// A word only the language has is found by no foreign name.
    #[test]
    fn language_only_words_have_no_foreign_name() {
        assert_eq!(TieBreak::from_fuzzylite_name(""), None);
        assert_eq!(TieBreak::from_fcl_name(""), None);
        assert_eq!(Strategy::from_fuzzylite_name(""), None);
        assert_eq!(TieBreak::from_name("largest"), Some(TieBreak::Largest));
    }
}
