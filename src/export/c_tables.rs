//! The compiled tables as `static const` C arrays, with their sizes.

use super::c_literal::{double, index_type};
use std::fmt::Write as _;

/// Arrays written so far and the bytes they take.
#[derive(Default)]
pub struct ArrayWriter {
    pub text: String,
    pub bytes: usize,
}

impl ArrayWriter {
    /// `static const double $p_NAME[N] = {...};`
    pub fn doubles(&mut self, name: &str, why: &str, values: &[f64]) {
        let literals: Vec<String> = values.iter().map(|&v| double(v)).collect();
        self.array("double", 8, name, why, &literals, 4);
    }

    /// An array of indices or counts in the smallest unsigned type that holds them.
    pub fn indices(&mut self, name: &str, why: &str, values: &[usize]) {
        let (ctype, size) = index_type(values.iter().copied().max().unwrap_or(0));
        let literals: Vec<String> = values.iter().map(usize::to_string).collect();
        self.array(ctype, size, name, why, &literals, 16);
    }

    /// `static const double $p_NAME = VALUE;`
    pub fn scalar(&mut self, name: &str, why: &str, value: f64) {
        let _ = writeln!(
            self.text,
            "/* {why} */\nstatic const double $p_{name} = {};\n",
            double(value)
        );
        self.bytes += 8;
    }

    fn array(
        &mut self,
        ctype: &str,
        size: usize,
        name: &str,
        why: &str,
        literals: &[String],
        per_line: usize,
    ) {
        // C has no empty arrays: an empty table gets one unused 0.
        let zero = ["0".to_string()];
        let literals = if literals.is_empty() {
            &zero[..]
        } else {
            literals
        };
        let _ = writeln!(
            self.text,
            "/* {why} */\nstatic const {ctype} $p_{name}[{}] = {{",
            literals.len()
        );
        for line in literals.chunks(per_line) {
            let _ = writeln!(self.text, "    {},", line.join(", "));
        }
        self.text.push_str("};\n\n");
        self.bytes += size * literals.len();
    }
}
