//! The `bbfm` Python package's native module (`bbfm._bbfm`): controllers,
//! check and lint, simulation, import and export, on the bbfm library. It
//! reads files as the CLI does (`bbfm::cli::files`) and turns diagnostics
//! into `bbfm.Diagnostic` objects (`bbfm/_types.py` defines the Python-side
//! types; this module builds them).

mod controller;
mod diagnostics;
mod functions;

use pyo3::prelude::*;

#[pymodule]
fn _bbfm(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_class::<controller::Controller>()?;
    module.add_function(wrap_pyfunction!(functions::check, module)?)?;
    module.add_function(wrap_pyfunction!(functions::lint, module)?)?;
    module.add_function(wrap_pyfunction!(functions::simulate, module)?)?;
    module.add_function(wrap_pyfunction!(functions::import_engine, module)?)?;
    module.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
