//! Seeing what a controller decides, and what an edit changed: the sampled
//! input space (`space`), rules as text and the rules that fired at a point
//! (`rules`), points grouped into linguistic cells (`cells`), the comparison
//! of two controllers' decisions (`diff`), the golden decision cases kept
//! beside a rule file (`cases`), and the pictures (`plot`: terms, control
//! surfaces, the fusion of one decision).
//!
//! It runs compiled tables through the engine and reads or writes no file:
//! the CLI gives it tables and text and prints what it returns.

pub mod cases;
pub mod cells;
pub mod diff;
pub mod plot;
pub mod rules;
pub mod space;

#[cfg(test)]
mod tests;
