//! Membership functions: the shapes a linguistic term can take, and their values.
//!
//! This is pure math, shared by the IR (as data), the compiler (to sample output
//! terms) and the engine (to fuzzify inputs). It knows nothing of text or files.

use serde::{Deserialize, Serialize};

pub mod formula;

pub use formula::Formula;

/// The shape of a linguistic term's membership function.
///
/// Parameters are in the units of the variable's universe. The formulas follow
/// the paper (eqs. 5-8) for `Gaussian` and `Sigmoid`, and fuzzylite for the rest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum Shape {
    /// `exp(-(x - center)^2 / (2 sigma^2))` (eqs. 5, 6).
    Gaussian { center: f64, sigma: f64 },
    /// `1 / (1 + exp(-slope (x - inflection)))` (eqs. 7, 8): rising for a
    /// positive slope, falling for a negative one.
    Sigmoid { slope: f64, inflection: f64 },
    /// 0 outside `[a, c]`, 1 at `b`, linear in between.
    Triangle { a: f64, b: f64, c: f64 },
    /// 0 outside `[a, d]`, 1 on `[b, c]`, linear in between.
    Trapezoid { a: f64, b: f64, c: f64, d: f64 },
    /// Left shoulder: 1 up to `start`, 0 from `end`, a smooth quadratic spline between.
    ZShape { start: f64, end: f64 },
    /// Right shoulder: 0 up to `start`, 1 from `end`, a smooth quadratic spline between.
    SShape { start: f64, end: f64 },
    /// 1 at `at` and 0 elsewhere; on an output grid, 1 at the nearest grid point.
    Singleton { at: f64 },
    /// 1 on `[min(start, end), max(start, end)]`, 0 elsewhere (fuzzylite's Rectangle).
    Rectangle { start: f64, end: f64 },
    /// A Gaussian rising to 1 at `center_a`, 1 up to `center_b`, a Gaussian falling after.
    GaussianProduct {
        center_a: f64,
        sigma_a: f64,
        center_b: f64,
        sigma_b: f64,
    },
    /// `1 / (1 + |(x - center) / width|^(2 slope))`.
    Bell { center: f64, width: f64, slope: f64 },
    /// `|sigmoid(left, rising) - sigmoid(right, falling)|`.
    SigmoidDifference {
        left: f64,
        rising: f64,
        falling: f64,
        right: f64,
    },
    /// `sigmoid(left, rising) * sigmoid(right, falling)`.
    SigmoidProduct {
        left: f64,
        rising: f64,
        falling: f64,
        right: f64,
    },
    /// An S shape from `a` to `b` times a Z shape from `c` to `d`.
    PiShape { a: f64, b: f64, c: f64, d: f64 },
    /// Linear from 0 at `start` to 1 at `end` (either direction), flat beyond.
    Ramp { start: f64, end: f64 },
    /// `(1 + cos(2 pi (x - center) / width)) / 2` within `width / 2` of `center`, 0 elsewhere.
    Cosine { center: f64, width: f64 },
    /// Rises (or falls) like `(end - inflection) / (2 end - inflection - x)` to 1 at `end`.
    Concave { inflection: f64, end: f64 },
    /// `exp(-|10 (x - center) / width|)`.
    Spike { center: f64, width: f64 },
    /// 1 from `start` towards `direction` (inclusive), 0 on the other side.
    Binary { start: f64, direction: f64 },
    /// `value` everywhere.
    Constant { value: f64 },
    /// Points `(x, y)` in ascending `x`, joined by straight lines; the first
    /// `y` before the first point and the last `y` after the last (fuzzylite's
    /// Discrete, `numpy.interp`; IEC 61131-7's point lists).
    Discrete { points: Vec<(f64, f64)> },
    /// The upper half of an ellipse over `[min(start, end), max(start, end)]`:
    /// `sqrt(r^2 - (x - c)^2) / r` with `c` the middle and `r` the half width
    /// (fuzzylite's SemiEllipse).
    SemiEllipse { start: f64, end: f64 },
    /// A quarter circle from 0 at `start` to 1 at `end`, 1 beyond `end`, 0
    /// before `start` (fuzzylite's Arc; falling when `end < start`).
    Arc { start: f64, end: f64 },
    /// Not a membership function: a Takagi-Sugeno consequent whose value is
    /// `coefficients . v + constant` for the input values `v`, in input order
    /// (fuzzylite's Linear). It does not depend on x, so `membership` is NaN
    /// for it: the checker allows it only on an output of the aggregate
    /// fusion that a weighted defuzzifier evaluates with `linear_value`, and
    /// the compiler never samples such an output.
    Linear {
        coefficients: Vec<f64>,
        constant: f64,
    },
    /// A formula (fuzzylite's Function): of x alone a membership function
    /// like any other; reading a variable's value, a Takagi-Sugeno
    /// consequent that, like `Linear`, only a weighted defuzzifier evaluates
    /// (`weighted_value`), with x its degree.
    Function { formula: Formula },
}

/// Why a shape could not be built from a name and its arguments.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeError {
    Unknown,
    Arity {
        expected: usize,
    },
    /// A shape of `(x, y)` pairs given an odd number or none.
    Pairs,
}

/// One shape of the vocabulary: its name and parameters in the language,
/// and its name and parameter order in fuzzylite (FLL, and FCL in
/// fuzzylite's dialect), jFuzzyLogic's FCL and MATLAB's FIS. Every reader
/// and writer of a term reads this one table (the other enums' name tables
/// are `fuzzy`'s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShapeRow {
    /// The language's name (`gaussian`).
    pub bbfm: &'static str,
    /// The parameters in the language's order (`Shape::parameters`).
    pub parameters: &'static [&'static str],
    /// fuzzylite's class (`Gaussian`); `None` where fuzzylite has none.
    pub fuzzylite: Option<Foreign>,
    /// MATLAB's function (`gaussmf`); `None` where MATLAB has none.
    pub matlab: Option<Foreign>,
    /// jFuzzyLogic's FCL keyword (`trian`, read ignoring case); `None` where
    /// it has none or where its function is not a reordering of the shape's
    /// parameters (its `cosine` and `dsigm`, which the FCL reader converts).
    pub jfuzzylogic: Option<Foreign>,
    /// The function fuzzylite's FIS exporter writes for a fuzzylite term
    /// MATLAB lacks (`rampmf`), in fuzzylite's parameter order; the terms
    /// MATLAB has it writes by MATLAB's name and order (`matlab`).
    pub fuzzylite_fis: Option<Foreign>,
}

/// A shape's name in another tool and the order it writes the parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Foreign {
    pub name: &'static str,
    /// For each parameter as that tool writes it, the index of the same
    /// parameter in the language's order; empty for the shapes of any
    /// length (discrete points, linear coefficients), written as they are.
    pub order: &'static [usize],
}

impl Foreign {
    /// Parameters written in this tool's order, put in the language's.
    pub fn to_bbfm(&self, written: &[f64]) -> Vec<f64> {
        if self.order.is_empty() {
            return written.to_vec();
        }
        let mut ours = vec![0.0; self.order.len()];
        for (&index, &value) in self.order.iter().zip(written) {
            ours[index] = value;
        }
        ours
    }

    /// The language's parameters in this tool's order.
    pub fn from_bbfm(&self, ours: &[f64]) -> Vec<f64> {
        if self.order.is_empty() {
            return ours.to_vec();
        }
        self.order.iter().map(|&index| ours[index]).collect()
    }

    /// For each parameter in the language's order, its position as written.
    pub fn written_positions(&self, count: usize) -> Vec<usize> {
        if self.order.is_empty() {
            return (0..count).collect();
        }
        let mut positions = vec![0; self.order.len()];
        for (written, &index) in self.order.iter().enumerate() {
            positions[index] = written;
        }
        positions
    }
}

/// Every shape the language accepts (discrete takes one pair or more,
/// `discrete(x1, y1, x2, y2, ...)`; linear one coefficient per input in
/// input order, then the constant, `linear(c1, ..., cn, c0)`, fuzzylite's
/// order).
pub const SHAPES: &[ShapeRow] = &[
    ShapeRow {
        bbfm: "gaussian",
        parameters: &["center", "sigma"],
        fuzzylite: Some(Foreign {
            name: "Gaussian",
            order: &[0, 1],
        }),
        matlab: Some(Foreign {
            name: "gaussmf",
            order: &[1, 0],
        }),
        jfuzzylogic: Some(Foreign {
            name: "gauss",
            order: &[0, 1],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "sigmoid",
        parameters: &["slope", "inflection"],
        fuzzylite: Some(Foreign {
            name: "Sigmoid",
            order: &[1, 0],
        }),
        matlab: Some(Foreign {
            name: "sigmf",
            order: &[0, 1],
        }),
        jfuzzylogic: Some(Foreign {
            name: "sigm",
            order: &[0, 1],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "triangle",
        parameters: &["a", "b", "c"],
        fuzzylite: Some(Foreign {
            name: "Triangle",
            order: &[0, 1, 2],
        }),
        matlab: Some(Foreign {
            name: "trimf",
            order: &[0, 1, 2],
        }),
        jfuzzylogic: Some(Foreign {
            name: "trian",
            order: &[0, 1, 2],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "trapezoid",
        parameters: &["a", "b", "c", "d"],
        fuzzylite: Some(Foreign {
            name: "Trapezoid",
            order: &[0, 1, 2, 3],
        }),
        matlab: Some(Foreign {
            name: "trapmf",
            order: &[0, 1, 2, 3],
        }),
        jfuzzylogic: Some(Foreign {
            name: "trape",
            order: &[0, 1, 2, 3],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "zshape",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "ZShape",
            order: &[0, 1],
        }),
        matlab: Some(Foreign {
            name: "zmf",
            order: &[0, 1],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "sshape",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "SShape",
            order: &[0, 1],
        }),
        matlab: Some(Foreign {
            name: "smf",
            order: &[0, 1],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "singleton",
        parameters: &["at"],
        fuzzylite: None,
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "rectangle",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "Rectangle",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "rectmf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "gaussian_product",
        parameters: &["center_a", "sigma_a", "center_b", "sigma_b"],
        fuzzylite: Some(Foreign {
            name: "GaussianProduct",
            order: &[0, 1, 2, 3],
        }),
        matlab: Some(Foreign {
            name: "gauss2mf",
            order: &[1, 0, 3, 2],
        }),
        jfuzzylogic: Some(Foreign {
            name: "gauss2",
            order: &[0, 1, 2, 3],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "bell",
        parameters: &["center", "width", "slope"],
        fuzzylite: Some(Foreign {
            name: "Bell",
            order: &[0, 1, 2],
        }),
        matlab: Some(Foreign {
            name: "gbellmf",
            order: &[1, 2, 0],
        }),
        jfuzzylogic: Some(Foreign {
            name: "gbell",
            order: &[1, 2, 0],
        }),
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "sigmoid_difference",
        parameters: &["left", "rising", "falling", "right"],
        fuzzylite: Some(Foreign {
            name: "SigmoidDifference",
            order: &[0, 1, 2, 3],
        }),
        matlab: Some(Foreign {
            name: "dsigmf",
            order: &[1, 0, 2, 3],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "sigmoid_product",
        parameters: &["left", "rising", "falling", "right"],
        fuzzylite: Some(Foreign {
            name: "SigmoidProduct",
            order: &[0, 1, 2, 3],
        }),
        matlab: Some(Foreign {
            name: "psigmf",
            order: &[1, 0, 2, 3],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "pishape",
        parameters: &["a", "b", "c", "d"],
        fuzzylite: Some(Foreign {
            name: "PiShape",
            order: &[0, 1, 2, 3],
        }),
        matlab: Some(Foreign {
            name: "pimf",
            order: &[0, 1, 2, 3],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "ramp",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "Ramp",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "rampmf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "cosine",
        parameters: &["center", "width"],
        fuzzylite: Some(Foreign {
            name: "Cosine",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "cosinemf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "concave",
        parameters: &["inflection", "end"],
        fuzzylite: Some(Foreign {
            name: "Concave",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "concavemf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "spike",
        parameters: &["center", "width"],
        fuzzylite: Some(Foreign {
            name: "Spike",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "spikemf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "binary",
        parameters: &["start", "direction"],
        fuzzylite: Some(Foreign {
            name: "Binary",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "binarymf",
            order: &[0, 1],
        }),
    },
    ShapeRow {
        bbfm: "constant",
        parameters: &["value"],
        fuzzylite: Some(Foreign {
            name: "Constant",
            order: &[0],
        }),
        matlab: Some(Foreign {
            name: "constant",
            order: &[0],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "discrete",
        parameters: &["x1", "y1"],
        fuzzylite: Some(Foreign {
            name: "Discrete",
            order: &[],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: Some(Foreign {
            name: "discretemf",
            order: &[],
        }),
    },
    ShapeRow {
        bbfm: "semi_ellipse",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "SemiEllipse",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "arc",
        parameters: &["start", "end"],
        fuzzylite: Some(Foreign {
            name: "Arc",
            order: &[0, 1],
        }),
        matlab: None,
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
    ShapeRow {
        bbfm: "linear",
        parameters: &["c1", "c0"],
        fuzzylite: Some(Foreign {
            name: "Linear",
            order: &[],
        }),
        matlab: Some(Foreign {
            name: "linear",
            order: &[],
        }),
        jfuzzylogic: None,
        fuzzylite_fis: None,
    },
];

/// The row of the language's shape `name`.
pub fn shape_row(name: &str) -> Option<&'static ShapeRow> {
    SHAPES.iter().find(|row| row.bbfm == name)
}

/// The row of fuzzylite's class `class`.
pub fn fuzzylite_row(class: &str) -> Option<&'static ShapeRow> {
    SHAPES
        .iter()
        .find(|row| row.fuzzylite.is_some_and(|f| f.name == class))
}

/// The row of jFuzzyLogic's FCL shape keyword `keyword` (any case).
pub fn jfuzzylogic_row(keyword: &str) -> Option<&'static ShapeRow> {
    SHAPES.iter().find(|row| {
        row.jfuzzylogic
            .is_some_and(|j| j.name.eq_ignore_ascii_case(keyword))
    })
}

/// The row of MATLAB's membership function `name`.
pub fn matlab_row(name: &str) -> Option<&'static ShapeRow> {
    SHAPES
        .iter()
        .find(|row| row.matlab.is_some_and(|m| m.name == name))
}

/// The row of a FIS membership function `name`, MATLAB's or one of
/// fuzzylite's extensions, and its name and order there.
pub fn fis_row(name: &str) -> Option<(&'static ShapeRow, Foreign)> {
    SHAPES.iter().find_map(|row| {
        [row.matlab, row.fuzzylite_fis]
            .into_iter()
            .flatten()
            .find(|f| f.name == name)
            .map(|f| (row, f))
    })
}

/// Whether parameter `index` of shape `name` may be infinite: binary's
/// direction, which only its side of `start` matters for (fuzzylite writes
/// `inf` and `-inf`).
pub fn infinity_allowed(name: &str, index: usize) -> bool {
    name == "binary" && index == 1
}

impl Shape {
    /// Builds a shape from its language name (`gaussian`) and arguments.
    pub fn from_call(name: &str, args: &[f64]) -> Result<Shape, ShapeError> {
        if name == "discrete" {
            if args.is_empty() || !args.len().is_multiple_of(2) {
                return Err(ShapeError::Pairs);
            }
            let points = args.chunks_exact(2).map(|p| (p[0], p[1])).collect();
            return Ok(Shape::Discrete { points });
        }
        if name == "linear" {
            let Some((&constant, coefficients)) = args.split_last() else {
                return Err(ShapeError::Arity { expected: 1 });
            };
            return Ok(Shape::Linear {
                coefficients: coefficients.to_vec(),
                constant,
            });
        }
        let params = shape_row(name)
            .map(|row| row.parameters.len())
            .ok_or(ShapeError::Unknown)?;
        if args.len() != params {
            return Err(ShapeError::Arity { expected: params });
        }
        Ok(match (name, args) {
            ("gaussian", &[center, sigma]) => Shape::Gaussian { center, sigma },
            ("sigmoid", &[slope, inflection]) => Shape::Sigmoid { slope, inflection },
            ("triangle", &[a, b, c]) => Shape::Triangle { a, b, c },
            ("trapezoid", &[a, b, c, d]) => Shape::Trapezoid { a, b, c, d },
            ("zshape", &[start, end]) => Shape::ZShape { start, end },
            ("sshape", &[start, end]) => Shape::SShape { start, end },
            ("singleton", &[at]) => Shape::Singleton { at },
            ("rectangle", &[start, end]) => Shape::Rectangle { start, end },
            ("gaussian_product", &[center_a, sigma_a, center_b, sigma_b]) => {
                Shape::GaussianProduct {
                    center_a,
                    sigma_a,
                    center_b,
                    sigma_b,
                }
            }
            ("bell", &[center, width, slope]) => Shape::Bell {
                center,
                width,
                slope,
            },
            ("sigmoid_difference", &[left, rising, falling, right]) => Shape::SigmoidDifference {
                left,
                rising,
                falling,
                right,
            },
            ("sigmoid_product", &[left, rising, falling, right]) => Shape::SigmoidProduct {
                left,
                rising,
                falling,
                right,
            },
            ("pishape", &[a, b, c, d]) => Shape::PiShape { a, b, c, d },
            ("ramp", &[start, end]) => Shape::Ramp { start, end },
            ("cosine", &[center, width]) => Shape::Cosine { center, width },
            ("concave", &[inflection, end]) => Shape::Concave { inflection, end },
            ("spike", &[center, width]) => Shape::Spike { center, width },
            ("binary", &[start, direction]) => Shape::Binary { start, direction },
            ("constant", &[value]) => Shape::Constant { value },
            ("semi_ellipse", &[start, end]) => Shape::SemiEllipse { start, end },
            ("arc", &[start, end]) => Shape::Arc { start, end },
            _ => return Err(ShapeError::Unknown),
        })
    }

    /// The language name of this shape.
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Gaussian { .. } => "gaussian",
            Shape::Sigmoid { .. } => "sigmoid",
            Shape::Triangle { .. } => "triangle",
            Shape::Trapezoid { .. } => "trapezoid",
            Shape::ZShape { .. } => "zshape",
            Shape::SShape { .. } => "sshape",
            Shape::Singleton { .. } => "singleton",
            Shape::Rectangle { .. } => "rectangle",
            Shape::GaussianProduct { .. } => "gaussian_product",
            Shape::Bell { .. } => "bell",
            Shape::SigmoidDifference { .. } => "sigmoid_difference",
            Shape::SigmoidProduct { .. } => "sigmoid_product",
            Shape::PiShape { .. } => "pishape",
            Shape::Ramp { .. } => "ramp",
            Shape::Cosine { .. } => "cosine",
            Shape::Concave { .. } => "concave",
            Shape::Spike { .. } => "spike",
            Shape::Binary { .. } => "binary",
            Shape::Constant { .. } => "constant",
            Shape::Discrete { .. } => "discrete",
            Shape::SemiEllipse { .. } => "semi_ellipse",
            Shape::Arc { .. } => "arc",
            Shape::Linear { .. } => "linear",
            Shape::Function { .. } => "function",
        }
    }

    /// The parameters in declaration order.
    pub fn parameters(&self) -> Vec<f64> {
        match *self {
            Shape::Gaussian { center, sigma } => vec![center, sigma],
            Shape::Sigmoid { slope, inflection } => vec![slope, inflection],
            Shape::Triangle { a, b, c } => vec![a, b, c],
            Shape::Trapezoid { a, b, c, d } => vec![a, b, c, d],
            Shape::ZShape { start, end } | Shape::SShape { start, end } => vec![start, end],
            Shape::Singleton { at } => vec![at],
            Shape::Rectangle { start, end } | Shape::Ramp { start, end } => vec![start, end],
            Shape::GaussianProduct {
                center_a,
                sigma_a,
                center_b,
                sigma_b,
            } => vec![center_a, sigma_a, center_b, sigma_b],
            Shape::Bell {
                center,
                width,
                slope,
            } => vec![center, width, slope],
            Shape::SigmoidDifference {
                left,
                rising,
                falling,
                right,
            }
            | Shape::SigmoidProduct {
                left,
                rising,
                falling,
                right,
            } => vec![left, rising, falling, right],
            Shape::PiShape { a, b, c, d } => vec![a, b, c, d],
            Shape::Cosine { center, width } | Shape::Spike { center, width } => {
                vec![center, width]
            }
            Shape::Concave { inflection, end } => vec![inflection, end],
            Shape::Binary { start, direction } => vec![start, direction],
            Shape::Constant { value } => vec![value],
            Shape::Discrete { ref points } => points.iter().flat_map(|&(x, y)| [x, y]).collect(),
            Shape::SemiEllipse { start, end } | Shape::Arc { start, end } => vec![start, end],
            Shape::Linear {
                ref coefficients,
                constant,
            } => coefficients.iter().copied().chain([constant]).collect(),
            Shape::Function { .. } => Vec::new(),
        }
    }

    /// Whether the term's value depends on the inputs rather than on x (a
    /// `Linear`): it is then no membership function and is never sampled.
    pub fn depends_on_inputs(&self) -> bool {
        match self {
            Shape::Linear { .. } => true,
            Shape::Function { formula } => formula.reads_variables(),
            _ => false,
        }
    }

    /// A Takagi-Sugeno consequent's value at degree `w`: `linear_value` on
    /// the inputs, a function's formula at x = w with `values` (the inputs
    /// in order, then the outputs' values so far), else the membership of w.
    pub fn weighted_value(&self, w: f64, inputs: &[f64], values: &[f64]) -> f64 {
        match self {
            Shape::Function { formula } => formula.evaluate(w, values),
            shape => shape
                .linear_value(inputs)
                .unwrap_or_else(|| shape.membership(w)),
        }
    }

    /// A Takagi-Sugeno consequent's value for the input values `inputs` (in
    /// input order): `Linear`'s `c . v + k`, a `Constant`'s value; `None` for
    /// every other shape. A coefficient without an input counts as 0.
    pub fn linear_value(&self, inputs: &[f64]) -> Option<f64> {
        match self {
            Shape::Linear {
                coefficients,
                constant,
            } => {
                let sum: f64 = coefficients.iter().zip(inputs).map(|(c, v)| c * v).sum();
                Some(sum + constant)
            }
            Shape::Constant { value } => Some(*value),
            _ => None,
        }
    }

    /// Whether fuzzylite counts the shape as monotonic, the shapes a
    /// Tsukamoto output may conclude on (`Term.is_monotonic` in pyfuzzylite 8).
    pub fn is_monotonic(&self) -> bool {
        matches!(
            self,
            Shape::Arc { .. }
                | Shape::Concave { .. }
                | Shape::Ramp { .. }
                | Shape::Sigmoid { .. }
                | Shape::SShape { .. }
                | Shape::ZShape { .. }
        )
    }

    /// fuzzylite's Tsukamoto value of a monotonic shape: the x where its
    /// membership is `y` (pyfuzzylite 8's `tsukamoto(y)` with height 1,
    /// operation for operation, so a degree of 0 gives what numpy gives, an
    /// infinity for a sigmoid or a concave); `None` for other shapes.
    pub fn tsukamoto(&self, y: f64) -> Option<f64> {
        Some(match *self {
            Shape::Ramp { start, end } => start + (end - start) * y,
            Shape::Sigmoid { slope, inflection } => inflection + (1.0 / y - 1.0).ln() / -slope,
            Shape::SShape { start, end } if y <= 0.5 => start + (end - start) * (y / 2.0).sqrt(),
            Shape::SShape { start, end } => end - (end - start) * ((1.0 - y) / 2.0).sqrt(),
            Shape::ZShape { start, end } if y <= 0.5 => end - (end - start) * (y / 2.0).sqrt(),
            Shape::ZShape { start, end } => start + (end - start) * ((1.0 - y) / 2.0).sqrt(),
            Shape::Concave { inflection, end } => (inflection - end) / y + 2.0 * end - inflection,
            Shape::Arc { start, end } => {
                let r = end - start;
                let c = start + r;
                let sign = if start < end { -1.0 } else { 1.0 };
                c + sign * (r * r - (y * r).powi(2)).sqrt()
            }
            _ => return None,
        })
    }

    /// The membership degree of `x`, in `[0, 1]` for every finite `x` and valid shape.
    pub fn membership(&self, x: f64) -> f64 {
        match *self {
            Shape::Gaussian { center, sigma } => {
                let z = (x - center) / sigma;
                (-0.5 * z * z).exp()
            }
            // exp overflows to infinity far on the falling side, giving exactly 0.
            Shape::Sigmoid { slope, inflection } => 1.0 / (1.0 + (-slope * (x - inflection)).exp()),
            Shape::Triangle { a, b, c } => {
                if x < a || x > c {
                    0.0
                } else if x == b {
                    1.0
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Shape::Trapezoid { a, b, c, d } => {
                if x < a || x > d {
                    0.0
                } else if x < b {
                    (x - a) / (b - a)
                } else if x <= c {
                    1.0
                } else {
                    (d - x) / (d - c)
                }
            }
            Shape::ZShape { start, end } => 1.0 - s_curve(x, start, end),
            Shape::SShape { start, end } => s_curve(x, start, end),
            Shape::Singleton { at } => {
                if x == at {
                    1.0
                } else {
                    0.0
                }
            }
            Shape::Discrete { ref points } => interpolate(points, x),
            // Not a function of x: NaN marks any misuse (see `Shape::Linear`).
            Shape::Linear { .. } => f64::NAN,
            // A variable read here has no value: NaN, as for `Linear`.
            Shape::Function { ref formula } => formula.evaluate(x, &[]),
            ref shape => fuzzylite_membership(shape, x),
        }
    }
}

/// The shapes that came from fuzzylite, with its formulas as written in
/// pyfuzzylite 8 (`fuzzylite/term.py`), so imported engines give its numbers.
fn fuzzylite_membership(shape: &Shape, x: f64) -> f64 {
    let sigmoid = |inflection: f64, slope: f64| 1.0 / (1.0 + (-slope * (x - inflection)).exp());
    let gaussian = |center: f64, sigma: f64| (-(x - center).powi(2) / (2.0 * sigma * sigma)).exp();
    match *shape {
        Shape::Rectangle { start, end } => {
            let inside = (start.min(end)..=start.max(end)).contains(&x);
            if inside { 1.0 } else { 0.0 }
        }
        Shape::GaussianProduct {
            center_a,
            sigma_a,
            center_b,
            sigma_b,
        } => {
            let a = if x < center_a {
                gaussian(center_a, sigma_a)
            } else {
                1.0
            };
            let b = if x > center_b {
                gaussian(center_b, sigma_b)
            } else {
                1.0
            };
            a * b
        }
        Shape::Bell {
            center,
            width,
            slope,
        } => 1.0 / (1.0 + ((x - center) / width).abs().powf(2.0 * slope)),
        Shape::SigmoidDifference {
            left,
            rising,
            falling,
            right,
        } => (sigmoid(left, rising) - sigmoid(right, falling)).abs(),
        Shape::SigmoidProduct {
            left,
            rising,
            falling,
            right,
        } => sigmoid(left, rising) * sigmoid(right, falling),
        Shape::PiShape { a, b, c, d } => s_curve(x, a, b) * z_curve(x, c, d),
        Shape::Ramp { start, end } => {
            if start < end {
                if x >= end {
                    1.0
                } else if x > start {
                    (x - start) / (end - start)
                } else {
                    0.0
                }
            } else if start > end {
                if x <= end {
                    1.0
                } else if x < start {
                    (start - x) / (start - end)
                } else {
                    0.0
                }
            } else {
                f64::NAN
            }
        }
        Shape::Cosine { center, width } => {
            let within = x >= center - 0.5 * width && x <= center + 0.5 * width;
            if x.is_finite() && within {
                0.5 * (1.0 + (2.0 / width * std::f64::consts::PI * (x - center)).cos())
            } else {
                0.0
            }
        }
        Shape::Concave { inflection, end } => {
            if inflection <= end && x < end {
                (end - inflection) / (2.0 * end - inflection - x)
            } else if inflection >= end && x > end {
                (inflection - end) / (inflection - 2.0 * end + x)
            } else {
                1.0
            }
        }
        Shape::Spike { center, width } => (-(10.0 / width * (x - center)).abs()).exp(),
        Shape::Binary { start, direction } => {
            let right = direction > start && x >= start;
            let left = direction < start && x <= start;
            if right || left { 1.0 } else { 0.0 }
        }
        Shape::Constant { value } => value,
        Shape::SemiEllipse { start, end } => {
            if x.is_nan() {
                return f64::NAN;
            }
            let (s, e) = (start.min(end), start.max(end));
            let r = (e - s) / 2.0;
            let c = s + r;
            if x >= s && x <= e {
                // At the ends rounding can take r^2 - (x - c)^2 a hair below 0.
                (r * r - (x - c).powi(2)).max(0.0).sqrt() / r
            } else {
                0.0
            }
        }
        Shape::Arc { start, end } => {
            if x.is_nan() {
                return f64::NAN;
            }
            let r = end - start;
            let c = start + r;
            let (left, right) = (start > end, start < end);
            if (left && c <= x && x <= start) || (right && start <= x && x <= c) {
                (r * r - (x - c).powi(2)).max(0.0).sqrt() / r.abs()
            } else if (left && x < end) || (right && x > end) {
                1.0
            } else {
                0.0
            }
        }
        _ => unreachable!("the paper's shapes are evaluated by `Shape::membership`"),
    }
}

/// `numpy.interp(x, xs, ys)` as pyfuzzylite's Discrete calls it: the first
/// `y` before the first point, the last from the last point on, the later
/// point's `y` at a repeated `x` (a vertical step), linear in between.
fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let (Some(&(first_x, first_y)), Some(&(last_x, last_y))) = (points.first(), points.last())
    else {
        return 0.0;
    };
    if x.is_nan() {
        return f64::NAN;
    }
    if x < first_x {
        return first_y;
    }
    if x >= last_x || points.len() < 2 {
        return last_y;
    }
    // The last point at or left of x; x < last_x, so one follows it (a NaN
    // point, which `check` reports, leaves no such point: take the first).
    let j = (points.partition_point(|&(px, _)| px <= x).max(1) - 1).min(points.len() - 2);
    let ((x0, y0), (x1, y1)) = (points[j], points[j + 1]);
    if x == x0 {
        return y0;
    }
    let slope = (y1 - y0) / (x1 - x0);
    let y = slope * (x - x0) + y0;
    if y.is_nan() {
        let y = slope * (x - x1) + y1;
        if y.is_nan() && y0 == y1 { y0 } else { y }
    } else {
        y
    }
}

/// fuzzylite's ZShape, which splits at the midpoint on the other side of the
/// S shape's comparison.
fn z_curve(x: f64, start: f64, end: f64) -> f64 {
    if x <= start {
        1.0
    } else if x < 0.5 * (start + end) {
        let t = (x - start) / (end - start);
        1.0 - 2.0 * t * t
    } else if x < end {
        let t = (x - end) / (end - start);
        2.0 * t * t
    } else {
        0.0
    }
}

/// The rising quadratic spline from 0 at `start` to 1 at `end` (fuzzylite's SShape).
fn s_curve(x: f64, start: f64, end: f64) -> f64 {
    if x <= start {
        0.0
    } else if x >= end {
        1.0
    } else if x <= 0.5 * (start + end) {
        let t = (x - start) / (end - start);
        2.0 * t * t
    } else {
        let t = (x - end) / (end - start);
        1.0 - 2.0 * t * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn a_nan_discrete_point_gives_no_panic() {
        for points in [
            vec![(f64::NAN, 0.0), (1.0, 1.0)],
            vec![(f64::NAN, 0.5)],
            vec![(0.0, 0.0), (f64::NAN, 1.0), (1.0, 1.0)],
        ] {
            let shape = Shape::Discrete { points };
            for x in [-1.0, 0.0, 0.5, 1.0, 2.0] {
                let _ = shape.membership(x);
            }
        }
    }

    #[test]
    fn gaussian_matches_hand_values() {
        let g = Shape::Gaussian {
            center: 1.0,
            sigma: 0.5,
        };
        assert_eq!(g.membership(1.0), 1.0);
        // One sigma away: exp(-1/2).
        assert!(close(g.membership(1.5), 0.606_530_659_712_633_4));
        // Two sigma away: exp(-2).
        assert!(close(g.membership(0.0), 0.135_335_283_236_612_7));
    }

    #[test]
    fn sigmoid_matches_hand_values() {
        let s = Shape::Sigmoid {
            slope: 2.0,
            inflection: 1.0,
        };
        assert_eq!(s.membership(1.0), 0.5);
        // 1 / (1 + e^-2)
        assert!(close(s.membership(2.0), 0.880_797_077_977_882_3));
        let falling = Shape::Sigmoid {
            slope: -2.0,
            inflection: 1.0,
        };
        assert!(close(falling.membership(2.0), 0.119_202_922_022_117_7));
        // Far out on the falling side exp overflows; the value must still be 0, not NaN.
        assert_eq!(falling.membership(1e6), 0.0);
        assert_eq!(s.membership(1e6), 1.0);
    }

    #[test]
    fn triangle_and_trapezoid_are_piecewise_linear() {
        let t = Shape::Triangle {
            a: 0.0,
            b: 1.0,
            c: 3.0,
        };
        assert_eq!(t.membership(-0.1), 0.0);
        assert_eq!(t.membership(0.5), 0.5);
        assert_eq!(t.membership(1.0), 1.0);
        assert_eq!(t.membership(2.0), 0.5);
        assert_eq!(t.membership(3.0), 0.0);
        // A shoulder triangle (a == b) peaks at its left edge.
        let shoulder = Shape::Triangle {
            a: 0.0,
            b: 0.0,
            c: 2.0,
        };
        assert_eq!(shoulder.membership(0.0), 1.0);
        assert_eq!(shoulder.membership(1.0), 0.5);
        let z = Shape::Trapezoid {
            a: 0.0,
            b: 1.0,
            c: 2.0,
            d: 4.0,
        };
        assert_eq!(z.membership(0.25), 0.25);
        assert_eq!(z.membership(1.5), 1.0);
        assert_eq!(z.membership(3.0), 0.5);
        assert_eq!(z.membership(4.5), 0.0);
        let open_right = Shape::Trapezoid {
            a: 0.0,
            b: 1.0,
            c: 4.0,
            d: 4.0,
        };
        assert_eq!(open_right.membership(4.0), 1.0);
    }

    #[test]
    fn z_and_s_shapes_are_smooth_shoulders() {
        let s = Shape::SShape {
            start: 0.0,
            end: 2.0,
        };
        assert_eq!(s.membership(-1.0), 0.0);
        assert!(close(s.membership(0.5), 0.125)); // 2 (0.25)^2
        assert_eq!(s.membership(1.0), 0.5);
        assert!(close(s.membership(1.5), 0.875)); // 1 - 2 (0.25)^2
        assert_eq!(s.membership(2.0), 1.0);
        let z = Shape::ZShape {
            start: 0.0,
            end: 2.0,
        };
        assert!(close(z.membership(0.5), 0.875));
        assert_eq!(z.membership(3.0), 0.0);
        assert_eq!(z.membership(-3.0), 1.0);
    }

    #[test]
    fn singleton_is_one_only_at_its_point() {
        let s = Shape::Singleton { at: 0.5 };
        assert_eq!(s.membership(0.5), 1.0);
        assert_eq!(s.membership(0.5000001), 0.0);
    }

    #[test]
    fn from_call_checks_name_and_arity() {
        assert_eq!(
            Shape::from_call("gaussian", &[0.0, 1.0]),
            Ok(Shape::Gaussian {
                center: 0.0,
                sigma: 1.0
            })
        );
        assert_eq!(
            Shape::from_call("gaussian", &[0.0]),
            Err(ShapeError::Arity { expected: 2 })
        );
        assert_eq!(
            Shape::from_call("gauss", &[0.0, 1.0]),
            Err(ShapeError::Unknown)
        );
        for row in SHAPES {
            let args = vec![0.5; row.parameters.len()];
            let shape = Shape::from_call(row.bbfm, &args).expect("every listed shape builds");
            assert_eq!(shape.name(), row.bbfm);
            assert_eq!(shape.parameters(), args);
        }
    }

    #[test]
    fn foreign_orders_are_permutations_that_read_back() {
        for row in SHAPES {
            for foreign in [
                row.fuzzylite,
                row.matlab,
                row.jfuzzylogic,
                row.fuzzylite_fis,
            ]
            .into_iter()
            .flatten()
            {
                if foreign.order.is_empty() {
                    continue;
                }
                let mut sorted = foreign.order.to_vec();
                sorted.sort_unstable();
                let n = row.parameters.len();
                assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "{}", foreign.name);
                let ours: Vec<f64> = (0..n).map(|i| i as f64).collect();
                assert_eq!(foreign.to_bbfm(&foreign.from_bbfm(&ours)), ours);
                let written = foreign.from_bbfm(&ours);
                let positions = foreign.written_positions(n);
                let back: Vec<f64> = positions.iter().map(|&p| written[p]).collect();
                assert_eq!(back, ours, "{}", foreign.name);
            }
            assert_eq!(shape_row(row.bbfm), Some(row));
        }
        assert_eq!(matlab_row("gbellmf").map(|r| r.bbfm), Some("bell"));
        assert_eq!(fuzzylite_row("Sigmoid").map(|r| r.bbfm), Some("sigmoid"));
    }

    fn discrete(xy: &[f64]) -> Shape {
        Shape::from_call("discrete", xy).expect("pairs")
    }

    #[test]
    fn discrete_interpolates_between_points_and_holds_the_ends() {
        let d = discrete(&[0.0, 0.2, 1.0, 1.0, 3.0, 0.0]);
        assert_eq!(d.membership(-5.0), 0.2);
        assert_eq!(d.membership(0.0), 0.2);
        assert!(close(d.membership(0.5), 0.6));
        assert_eq!(d.membership(1.0), 1.0);
        assert!(close(d.membership(2.5), 0.25));
        assert_eq!(d.membership(3.0), 0.0);
        assert_eq!(d.membership(9.0), 0.0);
        assert!(d.membership(f64::NAN).is_nan());
        assert_eq!(d.parameters(), vec![0.0, 0.2, 1.0, 1.0, 3.0, 0.0]);
    }

    #[test]
    fn discrete_takes_the_later_point_at_a_vertical_step_as_numpy_does() {
        // numpy.interp([1.0], [0, 1, 1, 2], [0, 0, 1, 1]) == [1.0].
        let step = discrete(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 2.0, 1.0]);
        assert_eq!(step.membership(1.0), 1.0);
        assert_eq!(step.membership(0.999), 0.0);
        assert_eq!(discrete(&[0.5, 0.7]).membership(0.0), 0.7);
    }

    #[test]
    fn discrete_needs_whole_pairs() {
        assert_eq!(Shape::from_call("discrete", &[]), Err(ShapeError::Pairs));
        assert_eq!(
            Shape::from_call("discrete", &[0.0, 1.0, 2.0]),
            Err(ShapeError::Pairs)
        );
    }

    #[test]
    fn semi_ellipse_is_the_upper_half_of_an_ellipse() {
        // Centre 1, radius 1: sqrt(1 - (x - 1)^2).
        let e = Shape::SemiEllipse {
            start: 0.0,
            end: 2.0,
        };
        assert_eq!(e.membership(1.0), 1.0);
        assert!(close(e.membership(0.5), 0.75f64.sqrt()));
        assert!(close(e.membership(1.5), 0.75f64.sqrt()));
        assert_eq!(e.membership(0.0), 0.0);
        assert_eq!(e.membership(2.0), 0.0);
        assert_eq!(e.membership(-0.1), 0.0);
        assert_eq!(e.membership(2.1), 0.0);
        // The ends in either order are the same ellipse.
        let reversed = Shape::SemiEllipse {
            start: 2.0,
            end: 0.0,
        };
        assert_eq!(reversed.membership(0.5), e.membership(0.5));
        assert!(e.membership(f64::NAN).is_nan());
    }

    #[test]
    fn arc_is_a_quarter_circle_up_to_its_end() {
        // Rising from 0 at 0 to 1 at 2, centre 2, radius 2: sqrt(4 - (x - 2)^2) / 2.
        let rising = Shape::Arc {
            start: 0.0,
            end: 2.0,
        };
        assert_eq!(rising.membership(-1.0), 0.0);
        assert_eq!(rising.membership(0.0), 0.0);
        assert!(close(rising.membership(1.0), 3f64.sqrt() / 2.0));
        assert_eq!(rising.membership(2.0), 1.0);
        assert_eq!(rising.membership(3.0), 1.0);
        let falling = Shape::Arc {
            start: 2.0,
            end: 0.0,
        };
        assert_eq!(falling.membership(-1.0), 1.0);
        assert!(close(falling.membership(1.0), 3f64.sqrt() / 2.0));
        assert_eq!(falling.membership(2.5), 0.0);
        // Tsukamoto inverts it: the x where it reaches 3^0.5 / 2 is 1.
        assert!(close(rising.tsukamoto(3f64.sqrt() / 2.0).unwrap(), 1.0));
        assert!(close(falling.tsukamoto(3f64.sqrt() / 2.0).unwrap(), 1.0));
    }

    #[test]
    fn tsukamoto_inverts_the_monotonic_shapes() {
        let ramp = Shape::Ramp {
            start: 0.0,
            end: 0.25,
        };
        assert_eq!(ramp.tsukamoto(0.5), Some(0.125));
        let sigmoid = Shape::Sigmoid {
            slope: 30.0,
            inflection: 0.13,
        };
        let x = sigmoid.tsukamoto(0.8).unwrap();
        assert!(close(sigmoid.membership(x), 0.8));
        for (start, end) in [(0.0, 0.25), (0.7, 1.0)] {
            let s = Shape::SShape { start, end };
            let z = Shape::ZShape { start, end };
            for y in [0.2, 0.5, 0.9] {
                assert!(close(s.membership(s.tsukamoto(y).unwrap()), y));
                assert!(close(z.membership(z.tsukamoto(y).unwrap()), y));
            }
        }
        let concave = Shape::Concave {
            inflection: 0.24,
            end: 0.25,
        };
        assert!(close(
            concave.membership(concave.tsukamoto(0.5).unwrap()),
            0.5
        ));
        // A degree of 0 has no finite x on a sigmoid, as numpy says: infinity.
        assert!(sigmoid.tsukamoto(0.0).unwrap().is_infinite());
        let triangle = Shape::Triangle {
            a: 0.0,
            b: 0.5,
            c: 1.0,
        };
        assert_eq!(triangle.tsukamoto(0.5), None);
        assert!(!triangle.is_monotonic() && concave.is_monotonic());
    }

    #[test]
    fn linear_is_a_value_of_the_inputs_not_a_membership() {
        let linear = Shape::from_call("linear", &[2.0, -1.0, 0.5]).expect("numbers");
        assert_eq!(
            linear,
            Shape::Linear {
                coefficients: vec![2.0, -1.0],
                constant: 0.5
            }
        );
        assert_eq!(linear.linear_value(&[1.0, 3.0]), Some(-0.5));
        assert!(linear.membership(0.3).is_nan());
        assert!(linear.depends_on_inputs());
        assert_eq!(Shape::Constant { value: 0.4 }.linear_value(&[]), Some(0.4));
        assert_eq!(
            Shape::from_call("linear", &[]),
            Err(ShapeError::Arity { expected: 1 })
        );
        assert_eq!(linear.parameters(), vec![2.0, -1.0, 0.5]);
    }
}
