//! bbfm's diagnostics as `bbfm.Diagnostic` objects, and the errors the
//! package raises: `bbfm.RuleError` (a file with errors, carrying its
//! diagnostics), `OSError` (a file that cannot be read), `ValueError`
//! (an argument that does not apply).

use bbfm::cli::files::{LoadFailure, ReadFailure};
use bbfm::diagnostic::{Diagnostic, Severity};
use bbfm::source::SourceFile;
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn types(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("bbfm._types")
}

fn severity(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Note => "note",
    }
}

/// One `bbfm.Diagnostic`: where it is (1-based line and column), what it
/// says, and its rustc-style text.
pub fn diagnostic<'py>(
    py: Python<'py>,
    file: &SourceFile,
    d: &Diagnostic,
) -> PyResult<Bound<'py, PyAny>> {
    let (line, column) = file.line_col(d.span.start);
    let (end_line, end_column) = file.line_col(d.span.end);
    let notes = PyList::empty(py);
    for (span, text) in &d.notes {
        let (line, column) = file.line_col(span.start);
        notes.append((text.as_str(), line, column))?;
    }
    let fields = PyDict::new(py);
    fields.set_item("code", d.code)?;
    fields.set_item("name", d.name)?;
    fields.set_item("severity", severity(d.severity))?;
    fields.set_item("message", d.message.as_str())?;
    fields.set_item("file", file.name.as_str())?;
    fields.set_item("line", line)?;
    fields.set_item("column", column)?;
    fields.set_item("end_line", end_line)?;
    fields.set_item("end_column", end_column)?;
    fields.set_item("label", d.label.as_str())?;
    fields.set_item("help", d.help.as_deref())?;
    fields.set_item("notes", notes)?;
    let rendered = bbfm::render::render(file, std::slice::from_ref(d));
    fields.set_item("rendered", rendered)?;
    types(py)?.getattr("Diagnostic")?.call((), Some(&fields))
}

/// Every diagnostic of a file, in order.
pub fn diagnostics<'py>(
    py: Python<'py>,
    file: &SourceFile,
    all: &[Diagnostic],
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for d in all {
        list.append(diagnostic(py, file, d)?)?;
    }
    Ok(list)
}

/// `bbfm.RuleError` for a file's diagnostics: the message is the first
/// error's `file:line:col: error[CODE]: message` and how many there are.
pub fn rule_error(py: Python<'_>, file: &SourceFile, all: &[Diagnostic]) -> PyErr {
    let made = (|| -> PyResult<PyErr> {
        let first = all.iter().find(|d| d.is_error()).or(all.first());
        let mut message = match first {
            Some(d) => {
                let (line, column) = file.line_col(d.span.start);
                format!(
                    "{}:{line}:{column}: {}[{}]: {}",
                    file.name,
                    severity(d.severity),
                    d.code,
                    d.message
                )
            }
            None => format!("{}: has errors", file.name),
        };
        let errors = all.iter().filter(|d| d.is_error()).count();
        if errors > 1 {
            message.push_str(&format!(" (and {} more errors)", errors - 1));
        }
        let class = types(py)?.getattr("RuleError")?;
        let error = class.call1((message, diagnostics(py, file, all)?))?;
        Ok(PyErr::from_value(error))
    })();
    made.unwrap_or_else(|e| e)
}

/// A file that could not be read: `OSError`, or `RuleError` for one that is not UTF-8.
pub fn read_error(py: Python<'_>, failure: ReadFailure) -> PyErr {
    match failure {
        ReadFailure::Unreadable(message) => PyOSError::new_err(message),
        ReadFailure::NotUtf8(file, all) => rule_error(py, &file, &all),
    }
}

/// A controller that could not be loaded.
pub fn load_error(py: Python<'_>, failure: LoadFailure) -> PyErr {
    match failure {
        LoadFailure::Unreadable(message) => PyOSError::new_err(message),
        LoadFailure::Usage(message) => PyValueError::new_err(message),
        LoadFailure::Diagnostics(file, all) => rule_error(py, &file, &all),
    }
}
