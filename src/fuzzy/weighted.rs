//! How a weighted defuzzifier (Takagi-Sugeno, Tsukamoto) evaluates the
//! terms it concludes on: fuzzylite's `WeightedDefuzzifier.Type`.

use super::vocabulary::{Names, Vocabulary};
use crate::membership::Shape;
use serde::{Deserialize, Serialize};

/// How a weighted defuzzifier evaluates its terms (fuzzylite's
/// `WeightedDefuzzifier.Type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum WeightedType {
    /// Inferred from the terms the rules conclude on (`infer_type`).
    #[default]
    Automatic,
    /// `z = mu(w)`: a Constant's or Linear's value, another shape at x = w.
    TakagiSugeno,
    /// `z = tsukamoto(w)`, the x where the monotonic term reaches w.
    Tsukamoto,
}

impl WeightedType {
    pub fn is_automatic(&self) -> bool {
        *self == WeightedType::Automatic
    }

    /// The kind of one concluded term as pyfuzzylite's `infer_type` sees it:
    /// Constant, Linear and Function are Takagi-Sugeno, monotonic shapes Tsukamoto,
    /// the rest Automatic (evaluated as `mu(w)`).
    pub fn of(shape: &Shape) -> WeightedType {
        match shape {
            Shape::Constant { .. } | Shape::Linear { .. } | Shape::Function { .. } => {
                WeightedType::TakagiSugeno
            }
            shape if shape.is_monotonic() => WeightedType::Tsukamoto,
            _ => WeightedType::Automatic,
        }
    }

    /// The type an Automatic output takes from its concluded terms: the one
    /// kind they share; `Err` with two differing kinds when they mix
    /// (pyfuzzylite raises a TypeError); Automatic for none.
    pub fn infer<'a>(
        shapes: impl IntoIterator<Item = &'a Shape>,
    ) -> Result<WeightedType, (WeightedType, WeightedType)> {
        let mut found = None;
        for shape in shapes {
            let kind = WeightedType::of(shape);
            match found {
                None => found = Some(kind),
                Some(first) if first != kind => return Err((first, kind)),
                Some(_) => {}
            }
        }
        Ok(found.unwrap_or(WeightedType::Automatic))
    }

    pub const ALL: [WeightedType; 3] = [
        WeightedType::Automatic,
        WeightedType::TakagiSugeno,
        WeightedType::Tsukamoto,
    ];
}

impl Vocabulary for WeightedType {
    const WHAT: &'static str = "weighted type";
    const TABLE: &'static [(WeightedType, Names)] = &[
        (
            WeightedType::Automatic,
            Names::two("automatic", "Automatic"),
        ),
        (
            WeightedType::TakagiSugeno,
            Names::two("takagi_sugeno", "TakagiSugeno"),
        ),
        (
            WeightedType::Tsukamoto,
            Names::two("tsukamoto", "Tsukamoto"),
        ),
    ];
}
