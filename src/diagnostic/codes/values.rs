//! Values (E02xx): a number, shape or setting that is out of range.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0201",
        name: "number-not-finite",
        summary: "a number that is infinite or NaN",
        doc: "Overflowing literals, divisions by zero and the like give no usable number. Write a finite number.\n\nExample: `gaussian(0, 1/0)`.",
    },
    Code {
        code: "E0202",
        name: "sigma-not-positive",
        summary: "a Gaussian with sigma <= 0",
        doc: "A Gaussian's width must be positive: `gaussian(mean, sigma)` with sigma > 0.\n\nExample: `gaussian(0, 0)`: give sigma > 0, e.g. `gaussian(0, 0.3)`.",
    },
    Code {
        code: "E0203",
        name: "zero-slope",
        summary: "a sigmoid with slope 0",
        doc: "A sigmoid of slope 0 is the constant 0.5, not a term; give it a slope (negative falls, positive rises).\n\nExample: `sigmoid(0, 0.5)`: write e.g. `sigmoid(8, 0.5)`.",
    },
    Code {
        code: "E0204",
        name: "parameters-out-of-order",
        summary: "a shape's parameters in the wrong order",
        doc: "Triangles, trapezoids and discrete points need ascending x: `triangle(a, b, c)` with a <= b <= c.\n\nExample: `triangle(1, 0.5, 2)`: write `triangle(0.5, 1, 2)`.",
    },
    Code {
        code: "E0205",
        name: "empty-universe",
        summary: "a universe whose min is not below its max",
        doc: "`in [min, max]` needs min < max.\n\nExample: `input d_f in [4, 0]`: write `[0, 4]`.",
    },
    Code {
        code: "E0206",
        name: "step-not-positive",
        summary: "an output step <= 0",
        doc: "`step S` needs S > 0.\n\nExample: `output u in [0, 1.3] step 0`.",
    },
    Code {
        code: "E0207",
        name: "too-many-grid-points",
        summary: "an output grid of more than 1,000,000 points",
        doc: "The fusion visits every grid point; coarsen the step or narrow the universe.\n\nExample: `output u in [0, 1000] step 0.0001` (10 million points).",
    },
    Code {
        code: "E0208",
        name: "setting-out-of-range",
        summary: "a threshold, tolerance, weight or degree outside its range",
        doc: "Thresholds, weights and discrete degrees lie in [0, 1]; tolerances are >= 0.\n\nExample: `threshold 1.5`: write a value in [0, 1].",
    },
    Code {
        code: "E0209",
        name: "controller-too-large",
        summary: "a controller larger than the engine's limits",
        doc: "The compiled tables would exceed what the engine indexes (terms, rules or grid points); split the controller or coarsen its grids.\n\nExample: an output of 23 terms on a grid of 909,000 points (21 million sampled memberships).",
    },
    Code {
        code: "E0210",
        name: "linear-term-on-input",
        summary: "a `linear` term on an input",
        doc: "A linear term's value is computed from the inputs, so it can only be an output term of a Takagi-Sugeno engine.\n\nExample: `input x in [0, 1] { A = linear(1, 0) }`.",
    },
    Code {
        code: "E0211",
        name: "linear-term-not-weighted",
        summary: "a `linear` term no weighted defuzzifier evaluates",
        doc: "Linear terms are evaluated only by `weighted_average` or `weighted_sum` in an aggregate fusion.\n\nExample: `output y in [0, 1] step 0.1 { A = linear(1, 0) }` under `fusion lexicographic`.",
    },
    Code {
        code: "E0212",
        name: "weighted-defuzzifier-outside-aggregate",
        summary: "a weighted defuzzifier outside an aggregate fusion",
        doc: "`weighted_average` and `weighted_sum` need no sampled set and exist only in `fusion aggregate`.\n\nExample: `defuzzify y weighted_average` read from an IR file under a blend fusion.",
    },
    Code {
        code: "E0213",
        name: "mixed-weighted-terms",
        summary: "an automatic weighted output concluding on terms of two kinds",
        doc: "pyfuzzylite cannot infer the type of an output whose rules conclude on both Takagi-Sugeno and Tsukamoto terms; set `weighted OUTPUT takagi_sugeno` or `tsukamoto`.\n\nExample: an output whose rules conclude on `constant(1)` and on `ramp(0, 1)`.",
    },
    Code {
        code: "E0214",
        name: "tsukamoto-term-not-monotonic",
        summary: "a Tsukamoto output term that is not monotonic",
        doc: "Tsukamoto needs the x where a term reaches a degree: ramp, sigmoid, sshape, zshape, concave or arc.\n\nExample: `weighted y tsukamoto` with a rule concluding on `triangle(0, 0.5, 1)`.",
    },
    Code {
        code: "E0215",
        name: "linear-arity",
        summary: "a `linear` term with the wrong number of coefficients",
        doc: "`linear(c1, ..., cn, c0)`: one coefficient per input, in input order, then the constant.\n\nExample: `linear(1, 2)` in a controller of two inputs: write `linear(1, 2, 0)`.",
    },
    Code {
        code: "E0216",
        name: "parameter-out-of-range",
        summary: "a `param` whose value lies outside its range",
        doc: "`param NAME = V in [A, B]` needs A <= V <= B.\n\nExample: `param peak = 2 in [0, 1]`.",
    },
    Code {
        code: "E0217",
        name: "empty-parameter-range",
        summary: "a `param` range whose low end is above its high end",
        doc: "`in [A, B]` needs A <= B.\n\nExample: `param peak = 0.5 in [1, 0]`: write `in [0, 1]`.",
    },
    Code {
        code: "E0218",
        name: "formula-division-by-zero",
        summary: "a function term dividing by a divisor that is always 0",
        doc: "A `/`, `%` or `fmod` whose divisor is made of numbers alone and is 0 gives an infinity or NaN wherever it is evaluated. Divisors that read `x` or a variable are not judged (`sin(x) / x` is NaN at 0 only).\n\nExample: `function(x / (1 - 1))`.",
    },
];
