//! bbfm: a rule language and controller compiler for behaviour-based fuzzy
//! navigation (BBFM: fuzzy behaviours fused by lexicographic multi-objective
//! optimisation, without defuzzification).
//!
//! Data flows one way; see ARCHITECTURE.md:
//! `source` -> `syntax` -> `ir` -> `check` -> `compile` -> `engine`, with
//! `frontend` chaining the stages and `cli` the only place that touches files.

pub mod baseline;
pub mod check;
pub mod cli;
pub mod compile;
pub mod diagnostic;
pub mod engine;
pub mod export;
pub mod format;
pub mod frontend;
pub mod fuzzy;
pub mod inspect;
pub mod interchange;
pub mod ir;
pub mod lint;
pub mod membership;
pub mod reference;
pub mod render;
pub mod rng;
pub mod sim;
pub mod source;
pub mod suggest;
pub mod syntax;
pub mod tune;
pub mod worlds;
