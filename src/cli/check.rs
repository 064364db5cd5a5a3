//! `bbfm check FILE...`.

use super::files::{read_source, report};
use super::{INPUT_ERRORS, OK};
use std::path::PathBuf;

pub fn run(files: &[PathBuf]) -> u8 {
    let mut code = OK;
    for path in files {
        let source = match read_source(path) {
            Ok(source) => source,
            Err(c) => {
                // max: an unreadable file (2) outranks input errors (1).
                code = code.max(c);
                continue;
            }
        };
        let analysis =
            crate::frontend::analyse_as(&source, crate::frontend::Format::of(&source.name));
        report(&source, &analysis.diagnostics);
        if analysis.has_errors() {
            code = code.max(INPUT_ERRORS);
        } else {
            let c = &analysis.controller;
            let rules: usize = c.behaviours.iter().map(|b| b.rules.len()).sum();
            outln!(
                "{}: ok ({} inputs, {} outputs, {} behaviours, {} rules)",
                source.name,
                c.inputs.len(),
                c.outputs.len(),
                c.behaviours.len(),
                rules
            );
        }
    }
    code
}
