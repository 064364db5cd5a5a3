//! `bbfm ir FILE` and `bbfm tables FILE`: JSON dumps at the stage boundaries.

use super::OK;
use super::files::load;
use std::path::Path;

pub fn ir(path: &Path) -> u8 {
    match load(path) {
        Ok((_, controller, _)) => print_json(&controller),
        Err(code) => code,
    }
}

pub fn tables(path: &Path) -> u8 {
    match load(path) {
        Ok((_, _, tables)) => print_json(&tables),
        Err(code) => code,
    }
}

fn print_json(value: &impl serde::Serialize) -> u8 {
    match serde_json::to_string_pretty(value) {
        Ok(text) => {
            outln!("{text}");
            OK
        }
        Err(error) => {
            fail!("cannot serialise: {error}");
            super::USAGE
        }
    }
}
