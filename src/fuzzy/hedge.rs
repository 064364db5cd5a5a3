//! The hedges of a condition's truth (`very fast`), fuzzylite's formulas
//! (`fuzzylite/hedge.py`). `not` is `Antecedent::Not` and `any` an empty
//! conjunction, so neither is here.

use super::vocabulary::{Names, Vocabulary};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hedge {
    Very,
    Somewhat,
    Extremely,
    Seldom,
}

impl Vocabulary for Hedge {
    const WHAT: &'static str = "hedge";
    // FLL and FCL write the language's word; fuzzylite's class names are
    // for messages. FCL reads them ignoring case.
    const TABLE: &'static [(Hedge, Names)] = &[
        (Hedge::Very, Names::two("very", "Very")),
        (Hedge::Somewhat, Names::two("somewhat", "Somewhat")),
        (Hedge::Extremely, Names::two("extremely", "Extremely")),
        (Hedge::Seldom, Names::two("seldom", "Seldom")),
    ];
}

impl Hedge {
    pub const ALL: [Hedge; 4] = [
        Hedge::Very,
        Hedge::Somewhat,
        Hedge::Extremely,
        Hedge::Seldom,
    ];

    pub fn apply(self, x: f64) -> f64 {
        match self {
            Hedge::Very => x * x,
            Hedge::Somewhat => x.sqrt(),
            Hedge::Extremely if x <= 0.5 => 2.0 * x * x,
            Hedge::Extremely => 1.0 - 2.0 * (1.0 - x) * (1.0 - x),
            Hedge::Seldom if x <= 0.5 => (0.5 * x).sqrt(),
            Hedge::Seldom => 1.0 - (0.5 * (1.0 - x)).sqrt(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hedges_match_fuzzylite_hand_values() {
        assert_eq!(Hedge::Very.apply(0.5), 0.25);
        assert_eq!(Hedge::Extremely.apply(0.25), 0.125);
        assert_eq!(Hedge::Seldom.apply(0.5), 0.5);
        for h in Hedge::ALL {
            assert_eq!(Hedge::from_name(h.name()), Some(h));
        }
    }
}
