//! Inputs (E03xx): the CSV or `--set` inputs of `bbfm eval`.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0301",
        name: "bad-input-value",
        summary: "an input value that is not a number",
        doc: "Each cell of an input CSV and each `--set NAME=VALUE` must be a number; NaN rows are reported, never evaluated.\n\nExample: a CSV row `1,1,1,0,abc,0`.",
    },
    Code {
        code: "E0302",
        name: "unknown-input-column",
        summary: "a CSV column or `--set` that names no input",
        doc: "The header names the controller's inputs; the help suggests the nearest.\n\nExample: a header `d_l,d_f,d_x,...` for a controller without `d_x`.",
    },
    Code {
        code: "E0303",
        name: "missing-input-columns",
        summary: "inputs the CSV does not give",
        doc: "Every input of the controller needs a column (or a `--set`).\n\nExample: a header `d_l,d_f,d_r,alpha,rho` for a controller that also reads `e_d`.",
    },
    Code {
        code: "E0304",
        name: "row-width",
        summary: "a CSV row with another number of cells than the header",
        doc: "Each row has one cell per header column.\n\nExample: a header of six columns and a row of five cells.",
    },
];
