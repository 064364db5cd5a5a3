//! What a writer (`fll::write`, `fcl::write`) cannot write: one refusal
//! per construct its format has no words for, with the part of the
//! controller it is about, so a caller can point at it.

use std::fmt;

/// The part of the controller a refusal is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum About {
    /// A variable (input or output), by name.
    Variable(String),
    /// A term of a variable.
    Term { variable: String, term: String },
    /// A behaviour (a rule block), by name.
    Behaviour(String),
    /// A rule of a behaviour, by its label.
    Rule { behaviour: String, rule: String },
    /// A named alternative fusion.
    Alternative(String),
}

/// One construct a format cannot express.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// What it is about; `None` for the controller as a whole (its fusion).
    pub about: Option<About>,
    /// What cannot be written, in the writer's words, naming its place.
    pub message: String,
}

impl Refusal {
    pub fn new(about: Option<About>, message: String) -> Refusal {
        Refusal { about, message }
    }
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl About {
    pub fn variable(name: &str) -> About {
        About::Variable(name.to_string())
    }

    pub fn term(variable: &str, term: &str) -> About {
        About::Term {
            variable: variable.to_string(),
            term: term.to_string(),
        }
    }

    pub fn behaviour(name: &str) -> About {
        About::Behaviour(name.to_string())
    }

    pub fn rule(behaviour: &str, rule: &str) -> About {
        About::Rule {
            behaviour: behaviour.to_string(),
            rule: rule.to_string(),
        }
    }
}
