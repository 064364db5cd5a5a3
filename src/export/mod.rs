//! Exporting a compiled controller to other languages.
//!
//! An exporter reads `Tables` (and the shapes of `membership`) and returns
//! text; it reads and writes no files (the CLI does) and imports nothing but
//! `compile` and `membership`, so what it emits is exactly what the engine runs.

pub mod c;
mod c_conditions;
mod c_literal;
mod c_tables;
