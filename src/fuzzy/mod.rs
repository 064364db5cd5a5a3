//! The vocabulary of fuzzy logic the language names: every enum of the
//! language (t-norms, s-norms, hedges, defuzzifiers, weighted types, fusion
//! strategies, tie-breaks, combine modes) with its formula, its values and
//! one table of its names in bbfm, fuzzylite, FCL and MATLAB
//! ([`Vocabulary`]), and the shapes' table (`SHAPES`: each shape's name and
//! parameter order in bbfm, fuzzylite, jFuzzyLogic's FCL and MATLAB), which lives with their
//! formulas in `membership` and is re-exported here. A leaf beside
//! `membership`: lowering,
//! diagnostics, the importers and exporters and the engine all read these,
//! and nothing here knows any of them.

mod defuzzifier;
mod fusion;
mod hedge;
mod norm;
mod vocabulary;
mod weighted;

pub use crate::membership::{
    Foreign, SHAPES, ShapeRow, fuzzylite_row, jfuzzylogic_row, matlab_row, shape_row,
};
pub use defuzzifier::{
    Defuzzifier, MAXIMUM_TOLERANCE, fuzzylite_defuzzify, fuzzylite_defuzzify_within,
    fuzzylite_degree, weighted_defuzzify,
};
pub use fusion::{Combine, Strategy, TieBreak};
pub use hedge::Hedge;
pub use norm::{SNorm, TNorm};
pub use vocabulary::{Names, Vocabulary, one_of};
pub use weighted::WeightedType;
