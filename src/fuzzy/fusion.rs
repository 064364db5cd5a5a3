//! The words of a `fusion` block: its strategy, the lexicographic
//! tie-breaks and the blend's combine modes.

use super::vocabulary::{Names, Vocabulary};

/// How the behaviours' sets become one command (`fusion STRATEGY { ... }`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// The paper's eqs. 14-17.
    Lexicographic,
    /// Context-dependent blending, the paper's Figure 4.
    Blend,
    /// A plain fuzzylite engine, as imported files run.
    Aggregate,
}

impl Vocabulary for Strategy {
    const WHAT: &'static str = "fusion strategy";
    const TABLE: &'static [(Strategy, Names)] = &[
        (Strategy::Lexicographic, Names::only("lexicographic")),
        (Strategy::Blend, Names::only("blend")),
        (Strategy::Aggregate, Names::only("aggregate")),
    ];
}

impl std::fmt::Display for Strategy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Strategy {
    /// What the strategy is, for help lines.
    pub fn summary(self) -> &'static str {
        match self {
            Strategy::Lexicographic => "eqs. 14-17 of the paper",
            Strategy::Blend => "context-dependent blending, Figure 4",
            Strategy::Aggregate => "a plain fuzzylite engine, as imported files run",
        }
    }

    /// What a fusion block of this strategy takes, as a help line.
    pub fn settings(self) -> &'static str {
        match self {
            Strategy::Lexicographic => {
                "a lexicographic fusion takes `priority`, `tolerance` and `tiebreak`"
            }
            Strategy::Blend => "a blend fusion takes `context`, `combine` and `defuzzify`",
            Strategy::Aggregate => {
                "an aggregate fusion takes, per output, `aggregation`, `defuzzify`, `weighted`, `activation`, `tolerance`, `default` and `lock`"
            }
        }
    }
}

/// How one value is picked from the set left after every behaviour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TieBreak {
    Largest,
    Smallest,
    /// Smallest |y|; between +v and -v the smaller value, -v.
    SmallestMagnitude,
    /// The median element of the set (the lower one of an even count).
    Middle,
}

impl Vocabulary for TieBreak {
    const WHAT: &'static str = "tie-break";
    const TABLE: &'static [(TieBreak, Names)] = &[
        (TieBreak::Largest, Names::only("largest")),
        (TieBreak::Smallest, Names::only("smallest")),
        (
            TieBreak::SmallestMagnitude,
            Names::only("smallest_magnitude"),
        ),
        (TieBreak::Middle, Names::only("middle")),
    ];
}

impl TieBreak {
    pub const ALL: [TieBreak; 4] = [
        TieBreak::Largest,
        TieBreak::Smallest,
        TieBreak::SmallestMagnitude,
        TieBreak::Middle,
    ];
}

/// How a blend combines the weighted behaviours' sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Combine {
    /// Combine the weighted sets by max-min, then defuzzify.
    #[default]
    Sets,
    /// Defuzzify each behaviour's set, then take the weighted mean.
    Values,
}

impl Vocabulary for Combine {
    const WHAT: &'static str = "combine mode";
    const TABLE: &'static [(Combine, Names)] = &[
        (Combine::Sets, Names::only("sets")),
        (Combine::Values, Names::only("values")),
    ];
}

impl Combine {
    pub const ALL: [Combine; 2] = [Combine::Sets, Combine::Values];

    pub fn summary(self) -> &'static str {
        match self {
            Combine::Sets => "combine, then defuzzify",
            Combine::Values => "defuzzify, then combine",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_word_reads_back() {
        for s in Strategy::all() {
            assert_eq!(Strategy::from_name(s.name()), Some(s));
        }
        for t in TieBreak::ALL {
            assert_eq!(TieBreak::from_name(t.name()), Some(t));
        }
        assert_eq!(TieBreak::TABLE.len(), TieBreak::ALL.len());
        assert_eq!(Combine::TABLE.len(), Combine::ALL.len());
    }
}
