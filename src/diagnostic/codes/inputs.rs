//! Inputs (E03xx): the CSV or `--set` inputs of `bbfm eval`.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0301",
        name: "bad-input-value",
        summary: "an input value that is not a number",
        doc: "Each cell of an input CSV and each `--set NAME=VALUE` must be a number; NaN rows are reported, never evaluated.",
    },
    Code {
        code: "E0302",
        name: "unknown-input-column",
        summary: "a CSV column or `--set` that names no input",
        doc: "The header names the controller's inputs; the help suggests the nearest.",
    },
    Code {
        code: "E0303",
        name: "missing-input-columns",
        summary: "inputs the CSV does not give",
        doc: "Every input of the controller needs a column (or a `--set`).",
    },
    Code {
        code: "E0304",
        name: "row-width",
        summary: "a CSV row with another number of cells than the header",
        doc: "Each row has one cell per header column.",
    },
];
