//! `bbfm export --to c`: one C99 header with the compiled tables as
//! `static const` arrays and a `decide()` that gives the engine's decisions
//! bit for bit.
//!
//! The C is the engine's dense pass (`engine::fusion`, `engine::blend`)
//! written out: the same formulas for the input terms, the same folds for the
//! conditions, the same comparisons for the selection and the defuzzifiers,
//! and every precomputed double (samples, grids, weights, thresholds,
//! tolerances) spelled so that it parses to the same bits. A behaviour's
//! aggregated set is recomputed at each grid point where it is read instead of
//! being stored, so the stack holds only a few small arrays whose size the
//! header states (`PREFIX_STACK_ARRAY_BYTES`): no allocation, no recursion, no
//! variable-length arrays, nothing beyond `<math.h>` and `<stdint.h>`.

use super::c_conditions::{contexts, rule_strengths};
use super::c_literal::{comment_text, is_identifier};
use super::c_tables::ArrayWriter;
use crate::compile::{Condition, Node, Tables};
use crate::fuzzy::{Combine, Defuzzifier, MAXIMUM_TOLERANCE, TieBreak, Vocabulary};
use crate::membership::Shape;
use std::fmt::Write as _;

pub use super::c_literal::identifier_from;

const MIN_MAX: &str = include_str!("runtime/min_max.h");
const COMMON: &str = include_str!("runtime/common.h");
const LEXICOGRAPHIC: &str = include_str!("runtime/lexicographic.h");
const BLEND: &str = include_str!("runtime/blend.h");

/// What the header is called and where it came from.
#[derive(Debug, Clone)]
pub struct Options {
    /// Prefixes every function, array and macro (`bbfm_decide`, `BBFM_N_INPUTS`).
    pub prefix: String,
    /// Named in the header's first comment, e.g. the rule file's path.
    pub source: String,
}

/// A generated header and what it costs on a microcontroller.
#[derive(Debug, Clone)]
pub struct Header {
    pub text: String,
    /// Bytes of the `static const` tables (flash on a microcontroller).
    pub table_bytes: usize,
    /// Bytes of the arrays `decide` keeps on the stack, scalars aside.
    pub stack_array_bytes: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExportError {
    /// The prefix is not a C identifier.
    Prefix(String),
    /// A construct the C runtime does not implement yet.
    Unsupported(String),
}

impl std::fmt::Display for ExportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExportError::Prefix(prefix) => write!(
                f,
                "prefix `{prefix}` is not a C identifier (letters, digits and `_`, not starting with a digit)"
            ),
            ExportError::Unsupported(what) => write!(
                f,
                "the C export does not support {what} yet: it covers the lexicographic and blend fusions with min/max operators, no hedges, and input terms of the shapes gaussian, sigmoid, triangle, trapezoid, zshape, sshape and singleton"
            ),
        }
    }
}

impl std::error::Error for ExportError {}

/// The header for the active fusion of `tables`.
pub fn header(tables: &Tables, options: &Options) -> Result<Header, ExportError> {
    if !is_identifier(&options.prefix) {
        return Err(ExportError::Prefix(options.prefix.clone()));
    }
    supported(tables)?;
    let sizes = Sizes::of(tables);
    let mut arrays = ArrayWriter::default();
    write_tables(tables, &mut arrays);
    let mut body = String::new();
    body.push_str(&macros(tables, &sizes));
    body.push_str(&arrays.text);
    body.push_str(MIN_MAX);
    body.push_str(&rule_strengths(tables));
    body.push_str(COMMON);
    body.push('\n');
    if tables.blend.is_some() {
        body.push_str(&contexts(tables));
        body.push_str(BLEND);
    } else {
        body.push_str(LEXICOGRAPHIC);
    }
    body.push_str(DECIDE);
    let body = body
        .replace("$P", &options.prefix.to_ascii_uppercase())
        .replace("$p", &options.prefix);
    let guard = format!("{}_BBFM_CONTROLLER_H", options.prefix.to_ascii_uppercase());
    let mut text = preamble(tables, options, &sizes, arrays.bytes);
    let _ = write!(
        text,
        "#ifndef {guard}\n#define {guard}\n\n#include <math.h>\n#include <stdint.h>\n\n\
         /* Exact decisions need each multiply and add rounded on its own: GCC\n \
         * does so in ISO C mode (-std=c99), clang when told by this pragma;\n \
         * elsewhere compile with -ffp-contract=off. */\n\
         #if defined(__clang__)\n#pragma STDC FP_CONTRACT OFF\n#endif\n\n{body}\n#endif /* {guard} */\n"
    );
    Ok(Header {
        text,
        table_bytes: arrays.bytes,
        stack_array_bytes: sizes.stack_array_bytes(tables.blend.is_some()),
    })
}

/// The array dimensions the C code needs (C has no empty arrays, so each is at least 1).
struct Sizes {
    terms: usize,
    rules: usize,
    behaviours: usize,
    max_groups: usize,
    grid_max: usize,
}

impl Sizes {
    fn of(tables: &Tables) -> Sizes {
        let groups = tables
            .behaviours
            .iter()
            .flat_map(|b| &b.outputs)
            .map(|o| o.groups.len());
        Sizes {
            terms: tables.input_terms.len().max(1),
            rules: tables
                .behaviours
                .iter()
                .map(|b| b.rules.len())
                .sum::<usize>()
                .max(1),
            behaviours: tables.behaviours.len().max(1),
            max_groups: groups.max().unwrap_or(0).max(1),
            grid_max: tables
                .outputs
                .iter()
                .map(|o| o.grid.len())
                .max()
                .unwrap_or(0),
        }
    }

    fn remaining_bytes(&self) -> usize {
        self.grid_max.div_ceil(8).max(1)
    }

    /// `decide`'s memberships, strengths and active flags, plus the fusion's
    /// heights and either the remaining-set bits or the blend weights.
    fn stack_array_bytes(&self, blend: bool) -> usize {
        let fusion = if blend {
            8 * self.behaviours
        } else {
            self.remaining_bytes()
        };
        8 * self.terms
            + 8 * self.rules
            + self.behaviours
            + 8 * self.behaviours * self.max_groups
            + fusion
    }
}

fn preamble(tables: &Tables, options: &Options, sizes: &Sizes, table_bytes: usize) -> String {
    let fusion = match &tables.blend {
        None => crate::fuzzy::Strategy::Lexicographic.to_string(),
        Some(blend) => format!("blend, combine {}", blend.combine.name()),
    };
    let p = &options.prefix;
    let mut text = format!(
        "/* Generated by bbfm {} (`bbfm export --to c`) from {}; do not edit.\n *\n \
         * Fusion: {fusion}. Usage:\n \
         *     double in[{P}_N_INPUTS], out[{P}_N_OUTPUTS];\n \
         *     if ({p}_decide(in, out) != {P}_OK) ... an input was NaN; out is unchanged\n \
         * Inputs outside their universes are clamped, as the engine does.\n \
         * Tables: {table_bytes} bytes of static const data. Stack: {} bytes of arrays in\n \
         * {p}_decide, plus scalars; no allocation, no recursion, no VLAs.\n \
         * Everything is static: each translation unit that includes this header\n \
         * gets its own copy of the tables.\n *\n",
        env!("CARGO_PKG_VERSION"),
        comment_text(&options.source),
        sizes.stack_array_bytes(tables.blend.is_some()),
        P = p.to_ascii_uppercase(),
    );
    for (i, input) in tables.inputs.iter().enumerate() {
        let _ = writeln!(
            text,
            " * in[{i}]  = {} in [{}, {}]",
            comment_text(&input.name),
            input.min,
            input.max
        );
    }
    for (o, output) in tables.outputs.iter().enumerate() {
        let _ = writeln!(
            text,
            " * out[{o}] = {} on {} grid points from {}",
            comment_text(&output.name),
            output.grid.len(),
            output.min
        );
    }
    text.push_str(" */\n\n");
    text
}

fn macros(tables: &Tables, sizes: &Sizes) -> String {
    let mut text = String::new();
    let counts = [
        ("N_INPUTS", tables.inputs.len()),
        ("N_OUTPUTS", tables.outputs.len()),
        ("N_TERMS", tables.input_terms.len()),
        ("N_BEHAVIOURS", tables.behaviours.len()),
        ("N_PRIORITY", tables.priority.len()),
        (
            "STACK_ARRAY_BYTES",
            sizes.stack_array_bytes(tables.blend.is_some()),
        ),
    ];
    for (name, value) in counts {
        let _ = writeln!(text, "#define $P_{name} {value}");
    }
    text.push_str("\n/* decide's results. */\n#define $P_OK 0\n#define $P_NAN_INPUT (-1)\n\n");
    text.push_str("/* Indices into in[] and out[]. */\n");
    for (i, input) in tables.inputs.iter().enumerate() {
        let _ = writeln!(text, "#define $P_IN_{} {i}", input.name);
    }
    for (o, output) in tables.outputs.iter().enumerate() {
        let _ = writeln!(text, "#define $P_OUT_{} {o}", output.name);
    }
    text.push_str("\n/* Internal: array dimensions (at least 1) and the codes in the tables. */\n");
    let internal = [
        ("TERM_SLOTS", sizes.terms),
        ("RULE_SLOTS", sizes.rules),
        ("BEHAVIOUR_SLOTS", sizes.behaviours),
        ("MAX_GROUPS", sizes.max_groups),
        ("HEIGHT_SLOTS", sizes.behaviours * sizes.max_groups),
        ("REMAINING_BYTES", sizes.remaining_bytes()),
        (
            "COMBINE_SETS",
            usize::from(
                tables
                    .blend
                    .as_ref()
                    .is_some_and(|b| b.combine == Combine::Sets),
            ),
        ),
    ];
    for (name, value) in internal {
        let _ = writeln!(text, "#define $P_{name} {value}");
    }
    for (name, code) in SHAPE_CODES {
        let _ = writeln!(text, "#define $P_SHAPE_{name} {code}");
    }
    for tiebreak in TieBreak::ALL {
        let _ = writeln!(
            text,
            "#define $P_TIEBREAK_{} {}",
            tiebreak_name(tiebreak),
            tiebreak_code(tiebreak)
        );
    }
    for (code, method) in Defuzzifier::ALL.iter().enumerate() {
        let _ = writeln!(
            text,
            "#define $P_DEFUZZIFY_{} {code}",
            method.name().to_ascii_uppercase()
        );
    }
    text.push('\n');
    text
}

const SHAPE_CODES: [(&str, usize); 7] = [
    ("GAUSSIAN", 0),
    ("SIGMOID", 1),
    ("TRIANGLE", 2),
    ("TRAPEZOID", 3),
    ("ZSHAPE", 4),
    ("SSHAPE", 5),
    ("SINGLETON", 6),
];

/// The C runtime's code for an input term's shape; `None` for the shapes it
/// does not implement (output terms are sampled, so their shape never matters).
fn shape_code(shape: &Shape) -> Option<usize> {
    match shape {
        Shape::Gaussian { .. } => Some(0),
        Shape::Sigmoid { .. } => Some(1),
        Shape::Triangle { .. } => Some(2),
        Shape::Trapezoid { .. } => Some(3),
        Shape::ZShape { .. } => Some(4),
        Shape::SShape { .. } => Some(5),
        Shape::Singleton { .. } => Some(6),
        _ => None,
    }
}

/// Refuses what the C runtime cannot reproduce exactly, naming it.
fn supported(tables: &Tables) -> Result<(), ExportError> {
    let unsupported = |what: &str| Err(ExportError::Unsupported(what.to_string()));
    if let Some(settings) = &tables.aggregate {
        // Name what an imported engine needs that the runtime lacks, the
        // most specific first.
        for (output, setting) in tables.outputs.iter().zip(settings) {
            if setting.defuzzifier.is_weighted() {
                return unsupported(&format!(
                    "the weighted defuzzifier `{}` of output `{}` (Takagi-Sugeno or Tsukamoto)",
                    setting.defuzzifier.name(),
                    output.name
                ));
            }
        }
        let reads_outputs = tables
            .behaviours
            .iter()
            .any(|b| b.rules.iter().any(|r| r.reads_outputs));
        if reads_outputs {
            return unsupported("an output variable in a rule's condition");
        }
    }
    // A formula would need fuzzylite's operations in C: refused by name.
    for input in &tables.inputs {
        let terms = &tables.input_terms[input.first_term..][..input.term_names.len()];
        for (name, shape) in input.term_names.iter().zip(terms) {
            if matches!(shape, Shape::Function { .. }) {
                return unsupported(&format!("the function term `{}.{name}`", input.name));
            }
        }
    }
    for output in &tables.outputs {
        for (name, shape) in output.term_names.iter().zip(&output.shapes) {
            if matches!(shape, Shape::Function { .. }) {
                return unsupported(&format!("the function term `{}.{name}`", output.name));
            }
            if shape.depends_on_inputs() {
                return unsupported(&format!("the linear term `{}.{name}`", output.name));
            }
        }
    }
    if tables.aggregate.is_some() {
        return unsupported("the aggregate fusion of an imported fuzzylite engine");
    }
    if tables
        .behaviours
        .iter()
        .any(|b| b.operators != Default::default())
    {
        return unsupported("operators other than minimum and maximum");
    }
    if let Some(shape) = tables.input_terms.iter().find(|s| shape_code(s).is_none()) {
        return Err(ExportError::Unsupported(format!(
            "the input term shape {shape:?}"
        )));
    }
    let hedged = |c: &Condition| matches!(c, Condition::Expression(node) if node_has_hedge(node));
    let in_rules = tables
        .behaviours
        .iter()
        .any(|b| b.rules.iter().any(|r| hedged(&r.condition)));
    let in_contexts = tables
        .blend
        .as_ref()
        .is_some_and(|blend| blend.contexts.iter().flatten().any(hedged));
    if in_rules || in_contexts {
        return unsupported("hedges (very, somewhat, extremely, seldom)");
    }
    Ok(())
}

fn node_has_hedge(node: &Node) -> bool {
    match node {
        Node::Term(_) | Node::Output(_) => false,
        Node::Hedged(..) => true,
        Node::Not(inner) => node_has_hedge(inner),
        Node::And(parts) | Node::Or(parts) => parts.iter().any(node_has_hedge),
    }
}

fn tiebreak_name(tiebreak: TieBreak) -> &'static str {
    match tiebreak {
        TieBreak::Largest => "LARGEST",
        TieBreak::Smallest => "SMALLEST",
        TieBreak::SmallestMagnitude => "SMALLEST_MAGNITUDE",
        TieBreak::Middle => "MIDDLE",
    }
}

fn tiebreak_code(tiebreak: TieBreak) -> usize {
    TieBreak::ALL
        .iter()
        .position(|t| *t == tiebreak)
        .unwrap_or(0)
}

fn write_tables(tables: &Tables, out: &mut ArrayWriter) {
    let inputs = &tables.inputs;
    let mins: Vec<f64> = inputs.iter().map(|i| i.min).collect();
    let maxs: Vec<f64> = inputs.iter().map(|i| i.max).collect();
    out.doubles(
        "input_min",
        "Each input's universe: clamped to [min, max].",
        &mins,
    );
    out.doubles("input_max", "The upper ends of the universes.", &maxs);
    let mut first_terms: Vec<usize> = inputs.iter().map(|i| i.first_term).collect();
    first_terms.push(tables.input_terms.len());
    out.indices(
        "input_first_term",
        "Input i's terms are m[first[i]] .. m[first[i + 1] - 1].",
        &first_terms,
    );
    // `supported` has refused every shape without a code.
    let shapes: Vec<usize> = tables
        .input_terms
        .iter()
        .map(|s| shape_code(s).unwrap_or(0))
        .collect();
    out.indices(
        "term_shape",
        "Each input term's shape ($P_SHAPE_*).",
        &shapes,
    );
    let params: Vec<f64> = tables
        .input_terms
        .iter()
        .flat_map(|shape| {
            let mut p = shape.parameters();
            p.resize(4, 0.0);
            p
        })
        .collect();
    out.doubles(
        "term_param",
        "Four parameters per input term, in declaration order, padded with 0.",
        &params,
    );

    let rules = tables.behaviours.iter().flat_map(|b| &b.rules);
    let weights: Vec<f64> = rules.map(|r| r.weight).collect();
    out.doubles(
        "rule_weight",
        "Each rule's weight, behaviour by behaviour.",
        &weights,
    );
    let mut first_rule = vec![0];
    for b in &tables.behaviours {
        first_rule.push(first_rule[first_rule.len() - 1] + b.rules.len());
    }
    out.indices(
        "behaviour_first_rule",
        "Behaviour b's rules are s[first[b]] .. s[first[b + 1] - 1].",
        &first_rule,
    );
    let thresholds: Vec<f64> = tables.behaviours.iter().map(|b| b.threshold).collect();
    out.doubles(
        "behaviour_threshold",
        "A behaviour is active when its strongest rule reaches its threshold.",
        &thresholds,
    );
    out.indices(
        "priority",
        "The behaviours that take part in the fusion (lexicographic: most important first).",
        &tables.priority,
    );
    write_groups(tables, &first_rule, out);
    write_outputs(tables, out);
    out.scalar(
        "tolerance",
        "The lexicographic tolerance.",
        tables.tolerance,
    );
    if let Some(blend) = &tables.blend {
        let codes: Vec<usize> = blend
            .defuzzifiers
            .iter()
            .map(|d| Defuzzifier::ALL.iter().position(|m| m == d).unwrap_or(0))
            .collect();
        out.indices(
            "defuzzifier",
            "Each output's defuzzifier ($P_DEFUZZIFY_*).",
            &codes,
        );
        out.scalar(
            "maximum_tolerance",
            "A grid point is a maximiser when within this of the set's height.",
            MAXIMUM_TOLERANCE,
        );
    }
}

/// Rules grouped by consequent term, per behaviour and output.
fn write_groups(tables: &Tables, first_rule: &[usize], out: &mut ArrayWriter) {
    let outputs = tables.outputs.len();
    let (mut first_group, mut terms, mut group_first_rule, mut group_rules) =
        (vec![0], Vec::new(), vec![0], Vec::new());
    for (b, behaviour) in tables.behaviours.iter().enumerate() {
        for o in 0..outputs {
            for rules in behaviour.outputs.iter().filter(|r| r.output == o) {
                for group in &rules.groups {
                    terms.push(group.term);
                    group_rules.extend(group.rules.iter().map(|r| first_rule[b] + r));
                    group_first_rule.push(group_rules.len());
                }
            }
            first_group.push(terms.len());
        }
    }
    out.indices(
        "first_group",
        "Behaviour b's groups on output o: first[b * N_OUTPUTS + o] .. first[b * N_OUTPUTS + o + 1] - 1.",
        &first_group,
    );
    out.indices("group_term", "Each group's output term.", &terms);
    out.indices(
        "group_first_rule",
        "Group g's rules are group_rule[first[g]] .. group_rule[first[g + 1] - 1].",
        &group_first_rule,
    );
    out.indices(
        "group_rule",
        "Rule indices (into s[]) of the groups.",
        &group_rules,
    );
}

/// Output grids, sampled terms, resolutions and tie-breaks.
fn write_outputs(tables: &Tables, out: &mut ArrayWriter) {
    let outputs = &tables.outputs;
    let lens: Vec<usize> = outputs.iter().map(|o| o.grid.len()).collect();
    let mut grid_start = Vec::new();
    let mut sample_start = Vec::new();
    let (mut grids, mut samples) = (Vec::new(), Vec::new());
    for output in outputs {
        grid_start.push(grids.len());
        grids.extend(&output.grid);
        sample_start.push(samples.len());
        for term in &output.samples {
            samples.extend(term);
        }
    }
    out.indices("grid_len", "Grid points per output.", &lens);
    out.indices(
        "grid_start",
        "Where each output's grid starts in grid[].",
        &grid_start,
    );
    out.doubles("grid", "The output grids, min + j * step.", &grids);
    out.indices(
        "sample_start",
        "Where each output's samples start: term t at j is samples[start + t * len + j].",
        &sample_start,
    );
    out.doubles(
        "samples",
        "Every output term sampled on its grid.",
        &samples,
    );
    let resolutions: Vec<f64> = outputs.iter().map(|o| o.resolution).collect();
    out.doubles(
        "resolution",
        "The smallest difference of |y| the smallest-magnitude tie-break counts.",
        &resolutions,
    );
    let tiebreaks: Vec<usize> = outputs.iter().map(|o| tiebreak_code(o.tiebreak)).collect();
    out.indices(
        "tiebreak_of",
        "Each output's tie-break ($P_TIEBREAK_*).",
        &tiebreaks,
    );
}

const DECIDE: &str = "
/* One decision: out[o] for every output from in[i] for every input.
 * Returns $P_OK, or $P_NAN_INPUT (out unchanged) when an input is NaN. */
static inline int $p_decide(const double in[$P_N_INPUTS], double out[$P_N_OUTPUTS])
{
    double m[$P_TERM_SLOTS];
    double s[$P_RULE_SLOTS];
    unsigned char active[$P_BEHAVIOUR_SLOTS];
    if ($p_fire(in, m, s, active) != $P_OK) return $P_NAN_INPUT;
    $p_fuse(m, s, active, out);
    return $P_OK;
}
";
