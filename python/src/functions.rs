//! The package's functions: `check`, `lint`, `simulate`, `import_engine`.

use crate::controller::Controller;
use crate::diagnostics::{diagnostics, read_error, rule_error};
use bbfm::cli::files::read_text;
use bbfm::frontend::Format;
use bbfm::frontend::import::{ImportFailure, rule_file};
use bbfm::interchange::profile::Profile;
use bbfm::sim::controller::FuzzyController;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyList;
use std::path::{Path, PathBuf};

/// Every diagnostic of the front end (syntax, names, value checks) for a file.
#[pyfunction]
pub fn check<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyList>> {
    let source = read_text(&path).map_err(|f| read_error(py, f))?;
    let analysis = bbfm::frontend::analyse_as(&source, Format::of(&source.name));
    diagnostics(py, &source, &analysis.diagnostics)
}

/// The front end's diagnostics, then the linter's findings, as `bbfm lint` gives them.
#[pyfunction]
#[pyo3(signature = (path, allow=Vec::new(), warn=Vec::new(), deny=Vec::new(), max_findings=bbfm::lint::MAX_FINDINGS))]
pub fn lint<'py>(
    py: Python<'py>,
    path: PathBuf,
    allow: Vec<String>,
    warn: Vec<String>,
    deny: Vec<String>,
    max_findings: usize,
) -> PyResult<Bound<'py, PyList>> {
    let options = bbfm::lint::Options::with_levels(&allow, &warn, &deny, Some(max_findings))
        .map_err(PyValueError::new_err)?;
    let source = read_text(&path).map_err(|f| read_error(py, f))?;
    let found = py.detach(|| bbfm::frontend::lint_file(&source, &options));
    diagnostics(py, &source, &found)
}

/// A scenario file and the maps it names, read relative to its folder.
fn scenario(py: Python<'_>, path: &Path) -> PyResult<bbfm::sim::scenario::Scenario> {
    let source = read_text(path).map_err(|f| read_error(py, f))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
    bbfm::sim::scenario::load(&source, folder, &read)
        .map_err(|failure| rule_error(py, &failure.file, &failure.diagnostics))
}

/// Every run of every scenario with the controller, as `bbfm sim --json`
/// gives them: the JSON text (the Python wrapper reads it).
#[pyfunction]
#[pyo3(signature = (scenarios, controller, runs=None, seed=None))]
pub fn simulate(
    py: Python<'_>,
    scenarios: Vec<PathBuf>,
    controller: &Controller,
    runs: Option<usize>,
    seed: Option<u64>,
) -> PyResult<String> {
    if runs.is_some_and(|r| r == 0 || r > 100_000) {
        return Err(PyValueError::new_err("runs must be between 1 and 100,000"));
    }
    let scenarios = scenarios
        .iter()
        .map(|path| scenario(py, path))
        .collect::<PyResult<Vec<_>>>()?;
    let driver = FuzzyController::new(controller.engine())
        .map_err(|e| PyValueError::new_err(format!("{}: {e}", controller.path_text())))?;
    let text = py.detach(|| {
        let results = bbfm::sim::sweep::run_all(&scenarios, &driver, runs, seed, false, &|_| {});
        let summaries = bbfm::sim::sweep::summaries(&scenarios, &results);
        let document = bbfm::sim::sweep::json(&scenarios, &results, &summaries);
        serde_json::to_string(&document)
    });
    text.map_err(|e| PyValueError::new_err(format!("internal: {e}")))
}

/// Another tool's controller file (`.fll`, `.fis`, `.fcl`) as bbfm rule-file text.
#[pyfunction]
#[pyo3(signature = (path, format=None, profile=None))]
pub fn import_engine(
    py: Python<'_>,
    path: PathBuf,
    format: Option<&str>,
    profile: Option<&str>,
) -> PyResult<String> {
    let source = read_text(&path).map_err(|f| read_error(py, f))?;
    let format = match format {
        None => Format::of(&source.name),
        Some(name) => Format::from_name(name).ok_or_else(|| {
            PyValueError::new_err(format!("`{name}` is not a format (fll, fis, fcl or bbfm)"))
        })?,
    };
    let profile = match profile {
        None => None,
        Some(name) => Some(Profile::from_name(name).ok_or_else(|| {
            PyValueError::new_err(format!(
                "`{name}` is not a profile (fuzzylite, pyfuzzylite or matlab)"
            ))
        })?),
    };
    match rule_file(&source, format, profile) {
        Ok(imported) => Ok(imported.text),
        Err(ImportFailure::Diagnostics(all)) => Err(rule_error(py, &source, &all)),
        Err(ImportFailure::NotAnEngine { fusion }) => Err(PyValueError::new_err(format!(
            "{}: a profile sets the conventions of an imported engine (the aggregate fusion); this controller's fusion is {fusion}",
            source.name
        ))),
        Err(ImportFailure::Unwritable(problems)) => Err(PyValueError::new_err(format!(
            "{} cannot be written as a bbfm rule file: {}",
            source.name,
            problems.join("; ")
        ))),
        Err(ImportFailure::DoesNotReadBack(difference)) => Err(PyRuntimeError::new_err(format!(
            "internal: the rule file written for {} does not read back ({difference})",
            source.name
        ))),
    }
}
