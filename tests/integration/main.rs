//! The integration tests: one binary, one module per concern.

mod architecture;
mod baselines;
mod blend;
mod cli;
mod common;
mod compare;
mod conformance;
mod defuzzifiers;
mod export_c;
mod fast_path;
mod fcl;
mod fis;
mod fixtures;
mod fll_export;
mod fuzzylite_examples;
mod lint;
mod memory;
mod properties;
mod readme;
mod rules;
mod sim;
mod sim_cli;
mod sim_map;
mod takagi_sugeno;
mod tune;
mod worlds;
