//! The front end as one call: text -> syntax -> IR -> check -> tables.
//!
//! Every stage runs even when an earlier one found errors, so that all the
//! diagnostics of a file come out in one run; tables are only built from an
//! IR without errors.

use crate::check::check;
use crate::compile::{Tables, compile};
use crate::diagnostic::{self, Diagnostic};
use crate::ir::{Controller, lower};
use crate::source::SourceFile;
use crate::syntax::parse;

/// What the front end made of a file.
#[derive(Debug)]
pub struct Analysis {
    pub controller: Controller,
    /// Sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl Analysis {
    pub fn has_errors(&self) -> bool {
        diagnostic::has_errors(&self.diagnostics)
    }
}

/// Parses, lowers and checks a file, collecting every diagnostic.
pub fn analyse(source: &SourceFile) -> Analysis {
    let (file, mut diagnostics) = parse(&source.text);
    let (controller, names) = lower(&file);
    diagnostics.extend(names);
    diagnostics.extend(check(&controller));
    diagnostic::sort(&mut diagnostics);
    Analysis {
        controller,
        diagnostics,
    }
}

/// The checked IR and its tables, or every diagnostic if there is an error.
pub fn build(source: &SourceFile) -> Result<(Controller, Tables), Vec<Diagnostic>> {
    let analysis = analyse(source);
    if analysis.has_errors() {
        return Err(analysis.diagnostics);
    }
    let tables = compile(&analysis.controller);
    Ok((analysis.controller, tables))
}
