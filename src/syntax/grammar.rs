//! The pest parser generated from `grammar/bbfm.pest`: the only place that names pest's grammar.

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/bbfm.pest"]
pub(crate) struct BbfmParser;
