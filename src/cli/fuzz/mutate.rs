//! A mutator that knows the tokens of each format: it splices words of the
//! format's vocabulary, hostile numbers and structure (deep brackets, long
//! chains, thousands of repeated lines) into seed files, and mixes lines of
//! two seeds. Byte-level noise alone would rarely get past a tokenizer; these
//! edits keep most cases close enough to valid to reach the later stages.

use super::targets::Target;
use crate::rng::Noise;

/// Numbers that have broken numeric code before: NaN, infinities, overflow,
/// zero of either sign, subnormals, huge counts.
const NUMBERS: &[&str] = &[
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "1e308",
    "-1e308",
    "1e400",
    "1e-320",
    "0",
    "-0",
    "0.0",
    "1",
    "-1",
    "0.5",
    "2",
    "255",
    "256",
    "65536",
    "4294967296",
    "18446744073709551616",
    "100000000",
    "-pi",
    "pi",
    "3*pi",
    "1/0",
    "0/0",
    "90deg",
    "1e9",
    "0.000001",
];

/// Words and punctuation of the rule language.
const BBFM: &[&str] = &[
    "terms",
    "input",
    "output",
    "in",
    "uses",
    "step",
    "midpoints",
    "behaviour",
    "threshold",
    "partial",
    "table",
    "rule",
    "if",
    "then",
    "and",
    "or",
    "not",
    "is",
    "with",
    "fusion",
    "lexicographic",
    "blend",
    "aggregate",
    "priority",
    "tolerance",
    "tiebreak",
    "largest",
    "smallest",
    "smallest_magnitude",
    "middle",
    "context",
    "combine",
    "sets",
    "values",
    "defuzzify",
    "centroid",
    "bisector",
    "mean_of_maximum",
    "param",
    "keep",
    "coverage",
    "allow(",
    "@allow(coverage-gap)",
    "@allow(",
    "conjunction",
    "disjunction",
    "implication",
    "algebraic_product",
    "maximum",
    "minimum",
    "very",
    "somewhat",
    "extremely",
    "seldom",
    "any",
    "gaussian(",
    "sigmoid(",
    "triangle(",
    "trapezoid(",
    "discrete(",
    "singleton(",
    "linear(",
    "binary(",
    "constant(",
    "lock",
    "previous",
    "range",
    "default",
    "aggregation",
    "activation",
    "weighted",
    "takagi_sugeno",
    "tsukamoto",
    "weighted_average",
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    ",",
    ":",
    "=>",
    "=",
    "-",
    ">",
    "*",
    "/",
    "#",
    "\n",
    "x",
    "u",
    "omega",
    "d_l",
    "N",
    "M",
    "F",
    "Z",
    "S",
    "L",
];

/// fuzzylite's FLL.
const FLL: &[&str] = &[
    "Engine:",
    "InputVariable:",
    "OutputVariable:",
    "RuleBlock:",
    "enabled:",
    "range:",
    "lock-range:",
    "lock-previous:",
    "term:",
    "aggregation:",
    "defuzzifier:",
    "default:",
    "conjunction:",
    "disjunction:",
    "implication:",
    "activation:",
    "rule:",
    "description:",
    "if",
    "then",
    "and",
    "or",
    "is",
    "not",
    "very",
    "somewhat",
    "extremely",
    "seldom",
    "any",
    "with",
    "true",
    "false",
    "none",
    "Triangle",
    "Trapezoid",
    "Gaussian",
    "Discrete",
    "Ramp",
    "Sigmoid",
    "Linear",
    "Constant",
    "Function",
    "Bell",
    "SShape",
    "ZShape",
    "Rectangle",
    "Centroid",
    "Bisector",
    "WeightedAverage",
    "WeightedSum",
    "Minimum",
    "Maximum",
    "AlgebraicProduct",
    "AlgebraicSum",
    "General",
    "Threshold",
    "Highest",
    "(",
    ")",
    "\n",
    "  ",
    "x",
    "y",
];

/// MATLAB's FIS.
const FIS: &[&str] = &[
    "[System]",
    "[Input1]",
    "[Input2]",
    "[Output1]",
    "[Rules]",
    "Name=",
    "Type=",
    "'mamdani'",
    "'sugeno'",
    "NumInputs=",
    "NumOutputs=",
    "NumRules=",
    "NumMFs=",
    "AndMethod=",
    "OrMethod=",
    "ImpMethod=",
    "AggMethod=",
    "DefuzzMethod=",
    "Range=",
    "MF1=",
    "MF2=",
    "MF3=",
    "'trimf'",
    "'trapmf'",
    "'gaussmf'",
    "'gauss2mf'",
    "'gbellmf'",
    "'sigmf'",
    "'constant'",
    "'linear'",
    "'min'",
    "'max'",
    "'prod'",
    "'centroid'",
    "'bisector'",
    "'wtaver'",
    ",",
    ":",
    "[",
    "]",
    "(",
    ")",
    "'",
    "=",
    "\n",
    "%",
    "-1",
    "0",
    "1",
    "2",
    "3",
];

/// IEC 61131-7 FCL.
const FCL: &[&str] = &[
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "END_VAR",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "ACCU",
    "ACT",
    "AND",
    "OR",
    "NOT",
    "IF",
    "THEN",
    "IS",
    "WITH",
    "RULE",
    "REAL",
    "COG",
    "COGS",
    "COA",
    "MM",
    "LM",
    "RM",
    "MAX",
    "MIN",
    "PROD",
    "ASUM",
    "BSUM",
    "NC",
    "LOCK",
    "trian",
    "trape",
    "gauss",
    "sigm",
    "singleton",
    ":=",
    ":",
    ";",
    "(",
    ")",
    ",",
    "..",
    "\n",
    "x",
    "y",
];

/// Scenario TOML.
const TOML: &[&str] = &[
    "start",
    "goal",
    "time_limit_s",
    "tolerance_m",
    "runs",
    "seed",
    "control_period_s",
    "stuck_time_s",
    "map",
    "[[circle]]",
    "[[wall]]",
    "[[rectangle]]",
    "[[polygon]]",
    "center",
    "radius",
    "from",
    "to",
    "min",
    "max",
    "points",
    "[robot]",
    "[sonar]",
    "[paper.bbfm]",
    "x",
    "y",
    "theta_deg",
    "=",
    "{",
    "}",
    "[",
    "]",
    ",",
    "\"",
    "\"maps/office1.yaml\"",
    "\n",
    "#",
];

/// map_server YAML.
const YAML: &[&str] = &[
    "image:",
    "resolution:",
    "origin:",
    "negate:",
    "occupied_thresh:",
    "free_thresh:",
    "mode:",
    "office1.pgm",
    "[",
    "]",
    ",",
    ":",
    "\n",
    "#",
    "\"",
    "trinary",
];

/// PGM headers.
const PGM: &[&str] = &[
    "P5", "P2", "\n", " ", "#", "255", "65535", "0", "1", "100000",
];

/// CSV and fuzzylite `.fld` tables.
const TABLE: &[&str] = &[
    "d_l", "d_f", "d_r", "alpha", "rho", "e_d", "u", "omega", ",", " ", "\n", "#", "\"",
];

fn vocabulary(target: Target) -> &'static [&'static str] {
    match target {
        Target::Bbfm => BBFM,
        Target::Fll => FLL,
        Target::Fis => FIS,
        Target::Fcl => FCL,
        Target::Scenario => TOML,
        Target::MapYaml => YAML,
        Target::MapPgm => PGM,
        Target::Csv | Target::Fld => TABLE,
    }
}

/// The largest case the mutator makes: large enough for scale (thousands of
/// lines), small enough that a case stays a case.
pub const MAX_CASE_BYTES: usize = 1 << 20;

pub struct Mutator {
    rng: Noise,
}

impl Mutator {
    pub fn new(seed: u64) -> Mutator {
        Mutator {
            rng: Noise::new(seed),
        }
    }

    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.rng.next_u64() % n as u64) as usize
        }
    }

    fn pick<'a>(&mut self, words: &[&'a str]) -> &'a str {
        words[self.below(words.len())]
    }

    /// How often a piece is repeated: mostly a few times, sometimes enough to test scale.
    fn count(&mut self) -> usize {
        match self.below(8) {
            0 => 1000 + self.below(9000),
            1 => 100 + self.below(900),
            _ => 2 + self.below(10),
        }
    }

    /// A mutant of `seed` (`other` is a second seed of the same target to splice from).
    pub fn mutate(&mut self, target: Target, seed: &[u8], other: &[u8]) -> Vec<u8> {
        let mut case = seed.to_vec();
        let edits = 1 + self.below(4);
        for _ in 0..edits {
            self.edit(target, &mut case, other);
            if case.len() > MAX_CASE_BYTES {
                case.truncate(MAX_CASE_BYTES);
            }
        }
        case
    }

    /// Where tokens start and end: boundaries between word characters and the rest.
    fn boundaries(case: &[u8]) -> Vec<usize> {
        let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b == b'.';
        let mut at = vec![0];
        for i in 1..case.len() {
            if word(case[i]) != word(case[i - 1]) || !word(case[i]) {
                at.push(i);
            }
        }
        at.push(case.len());
        at
    }

    fn lines(case: &[u8]) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut start = 0;
        for (i, &b) in case.iter().enumerate() {
            if b == b'\n' {
                out.push((start, i + 1));
                start = i + 1;
            }
        }
        if start < case.len() {
            out.push((start, case.len()));
        }
        out
    }

    fn edit(&mut self, target: Target, case: &mut Vec<u8>, other: &[u8]) {
        let cuts = Self::boundaries(case);
        let at = cuts[self.below(cuts.len())];
        let next = cuts.iter().copied().find(|&c| c > at).unwrap_or(case.len());
        match self.below(12) {
            // A word of the format, between two tokens, spaced or not.
            0 | 1 => {
                let word = self.pick(vocabulary(target));
                let spaced = if self.below(2) == 0 {
                    format!(" {word} ")
                } else {
                    word.to_string()
                };
                case.splice(at..at, spaced.into_bytes());
            }
            // A token replaced by a word of the format or a hostile number.
            2 | 3 => {
                let word = if self.below(2) == 0 {
                    self.pick(NUMBERS)
                } else {
                    self.pick(vocabulary(target))
                };
                case.splice(at..next, word.bytes());
            }
            // A number replaced by a hostile one.
            4 => {
                let numbers: Vec<usize> = cuts
                    .iter()
                    .copied()
                    .filter(|&c| c < case.len() && case[c].is_ascii_digit())
                    .collect();
                if !numbers.is_empty() {
                    let start = numbers[self.below(numbers.len())];
                    let end = case[start..]
                        .iter()
                        .position(|b| !(b.is_ascii_digit() || *b == b'.' || *b == b'e'))
                        .map_or(case.len(), |p| start + p);
                    let word = self.pick(NUMBERS);
                    case.splice(start..end, word.bytes());
                }
            }
            // A span of tokens deleted.
            5 => {
                let end = cuts[self.below(cuts.len())].max(at);
                let end = end.min(at + 1 + self.below(64));
                case.drain(at..end.min(case.len()));
            }
            // A line repeated (scale: thousands of rows, terms, rules).
            6 => {
                let lines = Self::lines(case);
                if !lines.is_empty() {
                    let (s, e) = lines[self.below(lines.len())];
                    let line = case[s..e].to_vec();
                    let times = self.count().min(MAX_CASE_BYTES / line.len().max(1));
                    let repeated: Vec<u8> = line
                        .iter()
                        .copied()
                        .cycle()
                        .take(line.len() * times)
                        .collect();
                    case.splice(e..e, repeated);
                }
            }
            // A token repeated (chains of hedges, `not`s, brackets).
            7 => {
                let token = case[at..next].to_vec();
                let times = self.count().min(MAX_CASE_BYTES / (token.len() + 1));
                let mut repeated = Vec::new();
                for _ in 0..times {
                    repeated.extend_from_slice(&token);
                    repeated.push(b' ');
                }
                case.splice(at..at, repeated);
            }
            // A span wrapped in deep brackets.
            8 => {
                let depth = self.count();
                let (open, close) = match self.below(3) {
                    0 => ("(", ")"),
                    1 => ("[", "]"),
                    _ => ("{", "}"),
                };
                case.splice(next..next, close.repeat(depth).into_bytes());
                case.splice(at..at, open.repeat(depth).into_bytes());
            }
            // Lines of another seed spliced in.
            9 => {
                let lines = Self::lines(other);
                if !lines.is_empty() {
                    let first = self.below(lines.len());
                    let last = (first + 1 + self.below(20)).min(lines.len());
                    let piece = other[lines[first].0..lines[last - 1].1].to_vec();
                    let here = Self::lines(case);
                    let into = here
                        .get(self.below(here.len() + 1))
                        .map_or(case.len(), |l| l.0);
                    case.splice(into..into, piece);
                }
            }
            // Two lines swapped, or the file cut short.
            10 => {
                if self.below(2) == 0 {
                    case.truncate(at);
                } else {
                    let lines = Self::lines(case);
                    if lines.len() >= 2 {
                        let a = lines[self.below(lines.len())];
                        let b = lines[self.below(lines.len())];
                        let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
                        if a.1 <= b.0 {
                            let mut out = case[..a.0].to_vec();
                            out.extend_from_slice(&case[b.0..b.1]);
                            out.extend_from_slice(&case[a.1..b.0]);
                            out.extend_from_slice(&case[a.0..a.1]);
                            out.extend_from_slice(&case[b.1..]);
                            *case = out;
                        }
                    }
                }
            }
            // A random byte: control characters, non-ASCII, invalid UTF-8.
            _ => {
                let byte = match self.below(4) {
                    0 => 0xFF,
                    1 => 0xC3,
                    2 => b"\0\t\r\x0b\x7f"[self.below(5)],
                    _ => (self.rng.next_u64() & 0xFF) as u8,
                };
                if !case.is_empty() && self.below(2) == 0 {
                    let i = self.below(case.len());
                    case[i] = byte;
                } else {
                    case.insert(at.min(case.len()), byte);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutants_differ_from_their_seed_and_stay_under_the_size_limit() {
        let seed = b"input x in [0, 1] { A = gaussian(0, 1) }\n".to_vec();
        let mut mutator = Mutator::new(7);
        let mut changed = 0;
        for _ in 0..2000 {
            let case = mutator.mutate(Target::Bbfm, &seed, b"output u in [0, 1] step 0.1 {}\n");
            assert!(case.len() <= MAX_CASE_BYTES);
            changed += usize::from(case != seed);
        }
        assert!(changed > 1800, "only {changed} of 2000 mutants changed");
    }

    #[test]
    fn the_same_seed_makes_the_same_mutants() {
        let seed = b"a = 1\nb = 2\n";
        let run = |s| {
            let mut m = Mutator::new(s);
            (0..50)
                .map(|_| m.mutate(Target::Scenario, seed, seed))
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }
}
