//! `bbfm.Controller`: a compiled rule file (or imported engine) with its
//! decisions one at a time, over NumPy arrays, traced, and its export.

use crate::diagnostics::load_error;
use bbfm::compile::Tables;
use bbfm::engine::Engine;
use bbfm::engine::batch::{self, BatchError, Column, NanRows};
use bbfm::interchange::profile::Profile;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// A controller loaded from a `.bbfm` rule file or an imported `.fll`,
/// `.fis` or `.fcl` engine, checked and compiled.
#[pyclass(module = "bbfm._bbfm")]
pub struct Controller {
    path: String,
    ir: bbfm::ir::Controller,
    /// A fresh engine: `decide_many` decides on a copy of it, as one run of
    /// `bbfm eval --csv` does.
    fresh: Engine,
    /// The engine `decide` and `trace` use, whose state (an imported
    /// engine's lock-previous outputs) carries from call to call.
    live: Engine,
}

impl Controller {
    /// A fresh engine of the controller.
    pub fn engine(&self) -> Engine {
        self.fresh.clone()
    }

    pub fn path_text(&self) -> &str {
        &self.path
    }

    fn tables(&self) -> &Tables {
        self.fresh.tables()
    }

    /// The input vector from keyword arguments, in input order; every input
    /// is needed and no other name is taken.
    fn input_vector(&self, given: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
        let tables = self.tables();
        let mut values = vec![f64::NAN; tables.inputs.len()];
        let mut seen = vec![false; tables.inputs.len()];
        if let Some(given) = given {
            for (key, value) in given.iter() {
                let name: String = key.extract()?;
                let Some(index) = tables.inputs.iter().position(|i| i.name == name) else {
                    return Err(PyKeyError::new_err(unknown_input(tables, &name)));
                };
                values[index] = value.extract::<f64>().map_err(|_| {
                    PyTypeError::new_err(format!("input `{name}` must be a number"))
                })?;
                seen[index] = true;
            }
        }
        let missing: Vec<&str> = tables
            .inputs
            .iter()
            .zip(&seen)
            .filter(|(_, s)| !**s)
            .map(|(i, _)| i.name.as_str())
            .collect();
        if !missing.is_empty() {
            return Err(PyKeyError::new_err(format!(
                "no value for {}",
                missing.join(", ")
            )));
        }
        Ok(values)
    }

    fn outputs_dict<'py>(&self, py: Python<'py>, values: &[f64]) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (output, value) in self.tables().outputs.iter().zip(values) {
            dict.set_item(output.name.as_str(), *value)?;
        }
        Ok(dict)
    }
}

fn unknown_input(tables: &Tables, name: &str) -> String {
    let names: Vec<&str> = tables.inputs.iter().map(|i| i.name.as_str()).collect();
    match bbfm::suggest::closest(name, names.iter().copied()) {
        Some(near) => format!("`{name}` is not an input; did you mean `{near}`?"),
        None => format!(
            "`{name}` is not an input; the inputs are {}",
            names.join(", ")
        ),
    }
}

fn nan_error(py: Python<'_>, tables: &Tables, cells: &[batch::NanCell]) -> PyErr {
    let made = (|| -> PyResult<PyErr> {
        let list = PyList::empty(py);
        for cell in cells {
            list.append((cell.row, tables.inputs[cell.input].name.as_str()))?;
        }
        let shown: Vec<String> = cells
            .iter()
            .take(5)
            .map(|c| format!("row {} `{}`", c.row, tables.inputs[c.input].name))
            .collect();
        let more = if cells.len() > 5 {
            format!(" and {} more", cells.len() - 5)
        } else {
            String::new()
        };
        let message = format!(
            "{} NaN input value(s), nothing decided: {}{more} (nan=\"propagate\" gives those rows NaN outputs)",
            cells.len(),
            shown.join(", ")
        );
        let class = py.import("bbfm._types")?.getattr("InputError")?;
        Ok(PyErr::from_value(class.call1((message, list))?))
    })();
    made.unwrap_or_else(|e| e)
}

/// A rule file's text with its `param` values replaced as `bbfm tune`
/// writes them (`tune::rewrite`: 4 significant digits, kept in range).
fn with_parameters(
    py: Python<'_>,
    source: bbfm::source::SourceFile,
    values: &std::collections::BTreeMap<String, f64>,
) -> PyResult<bbfm::source::SourceFile> {
    let analysis = bbfm::frontend::analyse(&source);
    if analysis.has_errors() {
        return Err(crate::diagnostics::rule_error(
            py,
            &source,
            &analysis.diagnostics,
        ));
    }
    let parameters = &analysis.controller.tuning.parameters;
    let mut chosen: Vec<f64> = parameters.iter().map(|p| p.value).collect();
    for (name, value) in values {
        let Some(k) = parameters.iter().position(|p| &p.name == name) else {
            let names: Vec<&str> = parameters.iter().map(|p| p.name.as_str()).collect();
            return Err(PyKeyError::new_err(format!(
                "`{name}` is not a parameter of {}; its parameters are {}",
                source.name,
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            )));
        };
        if !value.is_finite() {
            return Err(PyValueError::new_err(format!(
                "parameter `{name}` must be finite"
            )));
        }
        chosen[k] = *value;
    }
    let text = bbfm::tune::rewrite::rewrite(&source.text, parameters, &chosen);
    Ok(bbfm::source::SourceFile::new(source.name, text))
}

/// `numpy.ascontiguousarray(value, dtype=float64)`, one-dimensional.
fn float_array<'py>(
    numpy: &Bound<'py, PyModule>,
    value: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let kwargs = PyDict::new(value.py());
    kwargs.set_item("dtype", "float64")?;
    let array = numpy.call_method("ascontiguousarray", (value,), Some(&kwargs))?;
    let ndim: usize = array.getattr("ndim")?.extract()?;
    if ndim != 1 {
        return Err(PyValueError::new_err(format!(
            "an input column must be one-dimensional, not {ndim}-dimensional"
        )));
    }
    Ok(array.cast_into::<PyArray1<f64>>()?)
}

#[pymethods]
impl Controller {
    /// Loads, checks and compiles a controller file.
    #[staticmethod]
    #[pyo3(signature = (path, fusion=None, profile=None, params=None))]
    fn load(
        py: Python<'_>,
        path: PathBuf,
        fusion: Option<&str>,
        profile: Option<&str>,
        params: Option<std::collections::BTreeMap<String, f64>>,
    ) -> PyResult<Controller> {
        let profile = match profile {
            None => None,
            Some(name) => Some(Profile::from_name(name).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "`{name}` is not a profile (fuzzylite, pyfuzzylite or matlab)"
                ))
            })?),
        };
        let source = bbfm::cli::files::read_text(&path)
            .map_err(|failure| crate::diagnostics::read_error(py, failure))?;
        let source = match params {
            Some(values) => with_parameters(py, source, &values)?,
            None => source,
        };
        let (_, ir, tables) = bbfm::cli::files::load_text(source, &path, fusion, profile)
            .map_err(|failure| load_error(py, failure))?;
        let engine = Engine::new(tables);
        Ok(Controller {
            path: path.display().to_string(),
            ir,
            live: engine.clone(),
            fresh: engine,
        })
    }

    /// The file it was loaded from.
    #[getter]
    fn path(&self) -> &str {
        &self.path
    }

    /// Every input: `{"name", "universe": (min, max), "terms": [...]}`, in input order.
    #[getter]
    fn inputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for input in &self.tables().inputs {
            let dict = PyDict::new(py);
            dict.set_item("name", input.name.as_str())?;
            dict.set_item("universe", (input.min, input.max))?;
            dict.set_item("terms", input.term_names.clone())?;
            list.append(dict)?;
        }
        Ok(list)
    }

    /// Every output: `{"name", "universe", "step", "points", "terms"}`.
    #[getter]
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for output in &self.tables().outputs {
            let dict = PyDict::new(py);
            dict.set_item("name", output.name.as_str())?;
            dict.set_item("universe", (output.min, output.max))?;
            dict.set_item("step", output.step)?;
            dict.set_item("points", output.grid.len())?;
            dict.set_item("terms", output.term_names.clone())?;
            list.append(dict)?;
        }
        Ok(list)
    }

    /// Every behaviour in the file's order: `{"name", "priority", "threshold",
    /// "rules", "outputs"}`; priority 0 is the fusion's first.
    #[getter]
    fn behaviours<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let tables = self.tables();
        let list = PyList::empty(py);
        for (index, behaviour) in tables.behaviours.iter().enumerate() {
            let dict = PyDict::new(py);
            dict.set_item("name", behaviour.name.as_str())?;
            dict.set_item("priority", tables.priority.iter().position(|&b| b == index))?;
            dict.set_item("threshold", behaviour.threshold)?;
            dict.set_item("rules", behaviour.rules.len())?;
            let outputs: Vec<&str> = behaviour
                .outputs
                .iter()
                .map(|o| tables.outputs[o.output].name.as_str())
                .collect();
            dict.set_item("outputs", outputs)?;
            list.append(dict)?;
        }
        Ok(list)
    }

    /// One decision: `decide(d_l=4.0, d_f=0.6, ...)` -> `{"u": ..., "omega": ...}`.
    #[pyo3(signature = (**inputs))]
    fn decide<'py>(
        &mut self,
        py: Python<'py>,
        inputs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let values = self.input_vector(inputs)?;
        let decided = self
            .live
            .decide(&values)
            .map(<[f64]>::to_vec)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        self.outputs_dict(py, &decided)
    }

    /// Decisions for many rows on the batch path of `bbfm eval --csv`.
    ///
    /// `data` is a mapping of every input name to a 1-D array (a dict, a pandas
    /// DataFrame), or a 2-D array of rows with `columns` naming its columns.
    /// Returns each output's 1-D float64 array. The rows are decided in order
    /// on a fresh engine with the GIL released, bit for bit what `bbfm eval
    /// --csv` gives for the same rows. A NaN input (`nan="raise"`) raises
    /// `bbfm.InputError` naming every NaN cell and decides nothing, as the CLI
    /// refuses a table with a bad cell; `nan="propagate"` gives those rows NaN
    /// outputs instead.
    #[pyo3(signature = (data, columns=None, nan="raise"))]
    fn decide_many<'py>(
        &self,
        py: Python<'py>,
        data: &Bound<'py, PyAny>,
        columns: Option<Vec<String>>,
        nan: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let nan_rows = match nan {
            "raise" => NanRows::Refuse,
            "propagate" => NanRows::Propagate,
            other => {
                return Err(PyValueError::new_err(format!(
                    "nan must be \"raise\" or \"propagate\", not {other:?}"
                )));
            }
        };
        let numpy = py.import("numpy")?;
        let tables = self.tables();
        let arrays: Vec<Bound<'py, PyArray1<f64>>>;
        let table: Option<Bound<'py, PyAny>>;
        let mut width = 0;
        let mut positions = Vec::new();
        match columns {
            Some(names) => {
                // A 2-D array, one column per name.
                let kwargs = PyDict::new(py);
                kwargs.set_item("dtype", "float64")?;
                let array = numpy.call_method("ascontiguousarray", (data,), Some(&kwargs))?;
                let shape: Vec<usize> = array.getattr("shape")?.extract()?;
                if shape.len() != 2 || shape[1] != names.len() {
                    return Err(PyValueError::new_err(format!(
                        "a table of shape {shape:?} with {} column names; expected (rows, {})",
                        names.len(),
                        names.len()
                    )));
                }
                for name in &names {
                    if !tables.inputs.iter().any(|i| &i.name == name) {
                        return Err(PyKeyError::new_err(unknown_input(tables, name)));
                    }
                }
                for input in &tables.inputs {
                    let found: Vec<usize> = (0..names.len())
                        .filter(|&k| names[k] == input.name)
                        .collect();
                    match found.as_slice() {
                        [k] => positions.push(*k),
                        [] => {
                            return Err(PyKeyError::new_err(format!(
                                "no column for input `{}`",
                                input.name
                            )));
                        }
                        _ => {
                            return Err(PyValueError::new_err(format!(
                                "two columns named `{}`",
                                input.name
                            )));
                        }
                    }
                }
                width = names.len();
                let flat = array.call_method1("reshape", (-1,))?;
                table = Some(flat);
                arrays = Vec::new();
            }
            None => {
                // A mapping of names to 1-D arrays (a dict, a pandas DataFrame).
                if data.hasattr("ndim")? && !data.hasattr("columns")? {
                    return Err(PyTypeError::new_err(
                        "a 2-D array needs columns=[names], in its column order",
                    ));
                }
                let mut found = Vec::new();
                for input in &tables.inputs {
                    let column = data.get_item(input.name.as_str()).map_err(|_| {
                        PyKeyError::new_err(format!("no column for input `{}`", input.name))
                    })?;
                    found.push(float_array(&numpy, &column)?);
                }
                arrays = found;
                table = None;
            }
        }
        let table_array = match &table {
            Some(t) => Some(t.cast::<PyArray1<f64>>()?.readonly()),
            None => None,
        };
        let readonly: Vec<PyReadonlyArray1<f64>> = arrays.iter().map(|a| a.readonly()).collect();
        let (rows, views): (usize, Vec<Column>) = match &table_array {
            Some(flat) => {
                let values = flat.as_slice()?;
                let rows = values.len().checked_div(width).unwrap_or(0);
                let views = positions
                    .iter()
                    .map(|&k| Column::of_table(values, width, k))
                    .collect();
                (rows, views)
            }
            None => {
                let rows = readonly.first().map_or(0, |a| a.len());
                if let Some((input, a)) = tables
                    .inputs
                    .iter()
                    .zip(&readonly)
                    .find(|(_, a)| a.len() != rows)
                {
                    return Err(PyValueError::new_err(format!(
                        "column `{}` has {} values, `{}` has {rows}",
                        input.name,
                        a.len(),
                        tables.inputs[0].name
                    )));
                }
                let views = readonly
                    .iter()
                    .map(|a| a.as_slice().map(Column::contiguous))
                    .collect::<Result<Vec<_>, _>>()?;
                (rows, views)
            }
        };
        let mut engine = self.engine();
        let mut out = vec![0.0; rows * tables.outputs.len()];
        let result = py.detach(|| batch::decide(&mut engine, &views, rows, nan_rows, &mut out));
        match result {
            Ok(()) => {}
            Err(BatchError::NotANumber(cells)) => return Err(nan_error(py, tables, &cells)),
            Err(other) => return Err(PyValueError::new_err(other.to_string())),
        }
        let decided = PyArray1::from_vec(py, out).reshape([tables.outputs.len(), rows])?;
        let dict = PyDict::new(py);
        for (o, output) in tables.outputs.iter().enumerate() {
            dict.set_item(output.name.as_str(), decided.get_item(o)?)?;
        }
        Ok(dict)
    }

    /// One decision with everything that led to it, as plain Python data.
    #[pyo3(signature = (**inputs))]
    fn trace<'py>(
        &mut self,
        py: Python<'py>,
        inputs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let values = self.input_vector(inputs)?;
        let trace = self
            .live
            .decide_traced(&values)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let text = serde_json::to_string(&trace)
            .map_err(|e| PyValueError::new_err(format!("internal: {e}")))?;
        py.import("json")?.call_method1("loads", (text,))
    }

    /// The membership of each `xs` in `variable`'s `term`.
    fn membership<'py>(
        &self,
        py: Python<'py>,
        variable: &str,
        term: &str,
        xs: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let tables = self.tables();
        let shape = if let Some(input) = tables.inputs.iter().find(|i| i.name == variable) {
            let t = input
                .term_names
                .iter()
                .position(|n| n == term)
                .ok_or_else(|| {
                    PyKeyError::new_err(format!(
                        "`{term}` is not a term of `{variable}`; its terms are {}",
                        input.term_names.join(", ")
                    ))
                })?;
            &tables.input_terms[input.first_term + t]
        } else if let Some(output) = tables.outputs.iter().find(|o| o.name == variable) {
            let t = output
                .term_names
                .iter()
                .position(|n| n == term)
                .ok_or_else(|| {
                    PyKeyError::new_err(format!(
                        "`{term}` is not a term of `{variable}`; its terms are {}",
                        output.term_names.join(", ")
                    ))
                })?;
            &output.shapes[t]
        } else {
            let names: Vec<&str> = tables
                .inputs
                .iter()
                .map(|i| i.name.as_str())
                .chain(tables.outputs.iter().map(|o| o.name.as_str()))
                .collect();
            return Err(PyKeyError::new_err(format!(
                "`{variable}` is not a variable; the variables are {}",
                names.join(", ")
            )));
        };
        let numpy = py.import("numpy")?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("dtype", "float64")?;
        let xs = numpy.call_method("ascontiguousarray", (xs,), Some(&kwargs))?;
        let flat = xs.call_method1("reshape", (-1,))?;
        let flat = flat.cast::<PyArray1<f64>>()?.readonly();
        let values: Vec<f64> = flat
            .as_slice()?
            .iter()
            .map(|&x| shape.membership(x))
            .collect();
        // The shape of `xs`: a number gives a 0-d array, a grid a grid.
        PyArray1::from_vec(py, values).call_method1("reshape", (xs.getattr("shape")?,))
    }

    /// The controller as another format's text: "fll", "fcl" or "c".
    #[pyo3(signature = (format, prefix=None))]
    fn export(&self, format: &str, prefix: Option<String>) -> PyResult<String> {
        let refused = |what: &str, problems: Vec<String>| {
            PyValueError::new_err(format!(
                "{} cannot be written as {what}: {}",
                self.path,
                problems.join("; ")
            ))
        };
        match format.to_ascii_lowercase().as_str() {
            "fll" => bbfm::interchange::fll::write(&self.ir)
                .map_err(|p| refused("FLL", p.iter().map(ToString::to_string).collect())),
            "fcl" => bbfm::interchange::fcl::write(&self.ir)
                .map_err(|p| refused("FCL", p.iter().map(ToString::to_string).collect())),
            "c" => {
                let stem = std::path::Path::new(&self.path)
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let options = bbfm::export::c::Options {
                    prefix: prefix.unwrap_or_else(|| bbfm::export::c::identifier_from(&stem)),
                    source: self.path.clone(),
                };
                bbfm::export::c::header(self.tables(), &options)
                    .map(|h| h.text)
                    .map_err(|e| PyValueError::new_err(e.to_string()))
            }
            other => Err(PyValueError::new_err(format!(
                "`{other}` is not an export format (fll, fcl or c)"
            ))),
        }
    }

    fn __repr__(&self) -> String {
        let tables = self.tables();
        format!(
            "Controller({:?}: {} inputs, {} outputs, {} behaviours)",
            self.path,
            tables.inputs.len(),
            tables.outputs.len(),
            tables.behaviours.len()
        )
    }
}
