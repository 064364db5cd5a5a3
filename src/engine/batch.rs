//! Many decisions in one call: the one batch path of `bbfm eval --csv` and
//! the Python package's `decide_many`. Inputs arrive as strided columns (a
//! row-major table or separate arrays alike), outputs leave as one
//! contiguous column per output, and nothing is allocated per row.

use super::Engine;

/// One input's values: row `r` is `values[r * stride]`.
#[derive(Debug, Clone, Copy)]
pub struct Column<'a> {
    pub values: &'a [f64],
    pub stride: usize,
}

impl<'a> Column<'a> {
    /// A column of its own, one value per row.
    pub fn contiguous(values: &'a [f64]) -> Column<'a> {
        Column { values, stride: 1 }
    }

    /// Column `index` of a row-major table `width` values wide.
    pub fn of_table(table: &'a [f64], width: usize, index: usize) -> Column<'a> {
        Column {
            values: table.get(index..).unwrap_or(&[]),
            stride: width,
        }
    }

    /// How many whole rows the column holds.
    fn rows(&self) -> usize {
        match (self.values.len(), self.stride) {
            (0, _) => 0,
            (len, 0) => len,
            (len, stride) => (len - 1) / stride + 1,
        }
    }

    fn at(&self, row: usize) -> f64 {
        self.values[row * self.stride]
    }
}

/// What to do with a row that has a NaN input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NanRows {
    /// Decide nothing and name every NaN cell, as `bbfm eval --csv` does.
    Refuse,
    /// Give that row NaN outputs and decide the others.
    Propagate,
}

/// A NaN input value: its row and the input's index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NanCell {
    pub row: usize,
    pub input: usize,
}

/// Why a batch was not decided.
#[derive(Debug, Clone, PartialEq)]
pub enum BatchError {
    /// Not one column per input of the controller.
    WrongCount { expected: usize, found: usize },
    /// A column shorter than the batch (`rows`), or an output buffer of the wrong size.
    WrongLength {
        what: String,
        expected: usize,
        found: usize,
    },
    /// Every NaN input cell, in row order (under `NanRows::Refuse`).
    NotANumber(Vec<NanCell>),
}

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BatchError::WrongCount { expected, found } => {
                write!(f, "expected {expected} input columns, found {found}")
            }
            BatchError::WrongLength {
                what,
                expected,
                found,
            } => write!(f, "{what} has {found} values, expected {expected}"),
            BatchError::NotANumber(cells) => {
                write!(f, "{} NaN input value(s)", cells.len())
            }
        }
    }
}

impl std::error::Error for BatchError {}

/// Decides `rows` rows, in order, on `engine` (whose state carries from row
/// to row, as one engine deciding a CSV file does). `inputs` holds one column
/// per input in the controller's input order; output `o` of row `r` goes to
/// `outputs[o * rows + r]`.
pub fn decide(
    engine: &mut Engine,
    inputs: &[Column],
    rows: usize,
    nan_rows: NanRows,
    outputs: &mut [f64],
) -> Result<(), BatchError> {
    let tables = engine.tables();
    let (input_count, output_count) = (tables.inputs.len(), tables.outputs.len());
    if inputs.len() != input_count {
        return Err(BatchError::WrongCount {
            expected: input_count,
            found: inputs.len(),
        });
    }
    for (column, input) in inputs.iter().zip(&tables.inputs) {
        if column.rows() < rows {
            return Err(BatchError::WrongLength {
                what: format!("input `{}`", input.name),
                expected: rows,
                found: column.rows(),
            });
        }
    }
    if outputs.len() != rows * output_count {
        return Err(BatchError::WrongLength {
            what: "the output buffer".into(),
            expected: rows * output_count,
            found: outputs.len(),
        });
    }
    if nan_rows == NanRows::Refuse {
        let cells = nan_cells(inputs, rows);
        if !cells.is_empty() {
            return Err(BatchError::NotANumber(cells));
        }
    }
    // Up to 16 inputs on the stack; a wider controller gets one buffer per batch.
    let mut small = [0.0f64; 16];
    let mut wide = Vec::new();
    let row_values: &mut [f64] = if input_count <= small.len() {
        &mut small[..input_count]
    } else {
        wide.resize(input_count, 0.0);
        &mut wide
    };
    for row in 0..rows {
        for (value, column) in row_values.iter_mut().zip(inputs) {
            *value = column.at(row);
        }
        match engine.decide(row_values) {
            Ok(decision) => {
                for (o, &value) in decision.iter().enumerate() {
                    outputs[o * rows + row] = value;
                }
            }
            // Only a NaN input fails a decision here (the count was checked).
            Err(_) => {
                for o in 0..output_count {
                    outputs[o * rows + row] = f64::NAN;
                }
            }
        }
    }
    Ok(())
}

/// Every NaN cell of the batch, row by row.
fn nan_cells(inputs: &[Column], rows: usize) -> Vec<NanCell> {
    let mut cells = Vec::new();
    for row in 0..rows {
        for (input, column) in inputs.iter().enumerate() {
            if column.at(row).is_nan() {
                cells.push(NanCell { row, input });
            }
        }
    }
    cells
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceFile;

    fn engine() -> Engine {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
        let text = std::fs::read_to_string(path).expect("rules/bbfm.bbfm");
        let (_, tables) =
            crate::frontend::build(&SourceFile::new("bbfm.bbfm", text)).expect("compiles");
        Engine::new(tables)
    }

    /// d_l, d_f, d_r, alpha, rho, e_d, row-major.
    const TABLE: [f64; 18] = [
        4.0, 0.6, 1.2, 0.5, 6.0, -0.05, //
        0.3, 0.4, 4.0, 0.0, 5.0, -0.05, //
        4.0, 4.0, 4.0, 2.0, 3.0, 0.1,
    ];

    #[test]
    fn a_batch_decides_each_row_as_one_decision_does() {
        let mut batch_engine = engine();
        let columns: Vec<Column> = (0..6).map(|i| Column::of_table(&TABLE, 6, i)).collect();
        let mut out = vec![0.0; 6];
        decide(&mut batch_engine, &columns, 3, NanRows::Refuse, &mut out).expect("decides");
        let mut one = engine();
        for (r, row) in TABLE.chunks(6).enumerate() {
            let decision = one.decide(row).expect("decides").to_vec();
            assert_eq!(out[r].to_bits(), decision[0].to_bits());
            assert_eq!(out[3 + r].to_bits(), decision[1].to_bits());
        }
    }

    #[test]
    fn nan_cells_are_all_named_or_give_nan_rows() {
        let mut table = TABLE;
        table[1] = f64::NAN;
        table[15] = f64::NAN;
        let columns: Vec<Column> = (0..6).map(|i| Column::of_table(&table, 6, i)).collect();
        let mut out = vec![0.0; 6];
        let refused = decide(&mut engine(), &columns, 3, NanRows::Refuse, &mut out);
        assert_eq!(
            refused,
            Err(BatchError::NotANumber(vec![
                NanCell { row: 0, input: 1 },
                NanCell { row: 2, input: 3 }
            ]))
        );
        decide(&mut engine(), &columns, 3, NanRows::Propagate, &mut out).expect("decides");
        assert!(out[0].is_nan() && out[3].is_nan() && out[2].is_nan() && out[5].is_nan());
        assert!(!out[1].is_nan() && !out[4].is_nan());
    }

    #[test]
    fn short_columns_and_wrong_counts_are_errors() {
        let short = [1.0, 2.0];
        let columns = vec![Column::contiguous(&short); 6];
        let mut out = vec![0.0; 6];
        assert!(matches!(
            decide(&mut engine(), &columns, 3, NanRows::Refuse, &mut out),
            Err(BatchError::WrongLength { .. })
        ));
        assert!(matches!(
            decide(&mut engine(), &columns[..5], 2, NanRows::Refuse, &mut out),
            Err(BatchError::WrongCount {
                expected: 6,
                found: 5
            })
        ));
        let mut small = vec![0.0; 3];
        assert!(matches!(
            decide(&mut engine(), &columns, 2, NanRows::Refuse, &mut small),
            Err(BatchError::WrongLength { .. })
        ));
    }
}
