//! Other tools' controller formats read into the IR, and the IR written out
//! as text (rule language, FLL, FCL). Each importer returns the IR it could
//! build and a diagnostic for every construct it could not, with its place
//! in the file; it never panics on user input.
//!
//! One folder per format (`fll`, `fcl`, `fis`): its `mod.rs` is the reader,
//! beside it the files of each job (`rules`, `shapes`, `write`, ...). What
//! several formats share sits here: `build`, the IR every reader builds
//! (one behaviour per rule block under the aggregate fusion), and
//! `fuzzylite_terms`, fuzzylite's term names and parameter orders, which FLL
//! and FCL read and write alike; `fuzzylite_formula`, fuzzylite's `Function`
//! formulas as its parser reads them; `refusal`, what the FLL and FCL writers
//! cannot write and what of the controller it is about.

pub mod bbfm_text;
mod build;
pub mod fcl;
pub mod fis;
pub mod fll;
mod fuzzylite_formula;
mod fuzzylite_terms;
pub mod profile;
pub mod refusal;
