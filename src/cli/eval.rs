//! `bbfm eval FILE --set NAME=VALUE ... [--json] [--trace]` and
//! `bbfm eval FILE --csv INPUTS.csv`.

use super::files::{ExactWriter, format_value, load_with, parse_profile, read_source, report};
use super::table_input::Layout;
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::batch::{self, Column, NanRows};
use crate::engine::{BlendTrace, Engine, StageOutcome, Trace};
use crate::fuzzy::{Combine, Vocabulary};

use crate::interchange::profile::Profile;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct EvalArgs {
    /// The rule file.
    file: PathBuf,
    /// An input value, e.g. `--set d_f=0.4`; every input needs one.
    #[arg(long = "set", value_name = "NAME=VALUE", conflicts_with = "csv")]
    set: Vec<String>,
    /// Evaluate every row of a CSV file whose header names the inputs; prints a CSV of inputs and outputs.
    #[arg(long, value_name = "INPUTS.csv", conflicts_with_all = ["json", "trace"])]
    csv: Option<PathBuf>,
    /// Print JSON: `{"outputs": {...}}`, plus `"trace"` with --trace.
    #[arg(long)]
    json: bool,
    /// Show rule strengths, behaviour sets and every fusion stage.
    #[arg(long)]
    trace: bool,
    /// Decide with the file's named fusion NAME (`fusion NAME: ...`) instead of its default.
    #[arg(long, value_name = "NAME")]
    fusion: Option<String>,
    /// An imported engine under another tool's conventions: fuzzylite (C++), pyfuzzylite, matlab.
    #[arg(long, value_name = "TOOL", value_parser = parse_profile)]
    profile: Option<Profile>,
    /// Draw the decision (the fusion viewer): per behaviour its fired rules' clipped sets and
    /// its aggregated set, the lexicographic stages, the chosen value; `.svg` or `.png`.
    #[arg(long, value_name = "OUT.svg|png", conflicts_with = "csv")]
    plot: Option<PathBuf>,
}

pub fn run(args: &EvalArgs) -> u8 {
    let (_, _, tables) = match load_with(&args.file, args.fusion.as_deref(), args.profile) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let mut engine = Engine::new(tables);
    match &args.csv {
        Some(path) => run_csv(&mut engine, path),
        None => run_one(&mut engine, args),
    }
}

/// The input vector from `--set` arguments, or a usage error.
fn inputs_from_sets(engine: &Engine, sets: &[String]) -> Result<Vec<f64>, String> {
    let values = super::sets::parse_sets(engine.tables(), sets)?;
    let missing: Vec<&str> = engine
        .tables()
        .inputs
        .iter()
        .zip(&values)
        .filter(|(_, v)| v.is_none())
        .map(|(i, _)| i.name.as_str())
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "no value for {}; add {}",
            missing.join(", "),
            missing
                .iter()
                .map(|m| format!("--set {m}=VALUE"))
                .collect::<Vec<_>>()
                .join(" ")
        ));
    }
    Ok(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
}

fn run_one(engine: &mut Engine, args: &EvalArgs) -> u8 {
    let inputs = match inputs_from_sets(engine, &args.set) {
        Ok(inputs) => inputs,
        Err(message) => {
            fail!("{message}");
            return USAGE;
        }
    };
    let trace = match engine.decide_traced(&inputs) {
        Ok(trace) => trace,
        Err(error) => {
            fail!("{error}");
            return INPUT_ERRORS;
        }
    };
    if !args.trace {
        let given: Vec<Option<f64>> = inputs.iter().map(|&v| Some(v)).collect();
        if let Some(notice) = super::sets::clamping_notice(engine.tables(), &given) {
            errln!("{notice}");
        }
    }
    if let Some(path) = &args.plot {
        let format = match super::plot::format_of(path) {
            Ok(format) => format,
            Err(code) => return code,
        };
        let view = crate::inspect::plot::fusion::FusionView::new(engine.tables(), &trace);
        let code = super::plot::write_picture(&view, path, format);
        if code != OK {
            return code;
        }
    }
    if args.json {
        let outputs: serde_json::Map<String, serde_json::Value> = trace
            .outputs
            .iter()
            .map(|o| (o.name.clone(), serde_json::json!(o.value)))
            .collect();
        let mut document = serde_json::json!({ "outputs": outputs });
        if args.trace {
            document["trace"] = serde_json::to_value(&trace).unwrap_or_default();
        }
        outln!(
            "{}",
            serde_json::to_string_pretty(&document).unwrap_or_default()
        );
    } else {
        if args.trace {
            out!("{}", describe(engine.tables(), &trace));
        }
        for output in &trace.outputs {
            outln!("{} = {}", output.name, format_value(output.value));
        }
    }
    OK
}

/// A readable account of a traced decision.
/// Two values for text output, with every digit it takes to show that they
/// differ when they do: a strength of 0.2999999999999999 is below a
/// threshold of 0.3, and printing both as `0.3` would hide why.
fn told_apart(a: f64, b: f64) -> (String, String) {
    let (short_a, short_b) = (format_value(a), format_value(b));
    if short_a == short_b && a != b {
        (format!("{a}"), format!("{b}"))
    } else {
        (short_a, short_b)
    }
}

pub(super) fn describe(tables: &crate::compile::Tables, trace: &Trace) -> String {
    let mut out = String::from("inputs:\n");
    for input in &trace.inputs {
        let note = if input.clamped {
            format!(
                "  (given {}, clamped to the universe)",
                format_value(input.given)
            )
        } else {
            String::new()
        };
        let _ = writeln!(out, "  {} = {}{note}", input.name, format_value(input.used));
    }
    for behaviour in &trace.behaviours {
        let state = if behaviour.active {
            "active"
        } else {
            "inactive"
        };
        let (strongest, threshold) = told_apart(behaviour.strongest, behaviour.threshold);
        let _ = writeln!(
            out,
            "behaviour {}: {state} (strongest rule {strongest}, threshold {threshold})",
            behaviour.name,
        );
        let firing: Vec<String> = behaviour
            .rules
            .iter()
            .filter(|r| r.strength >= 1e-3)
            .map(|r| {
                format!(
                    "{}={}",
                    r.label,
                    format_value((r.strength * 1e4).round() / 1e4)
                )
            })
            .collect();
        let quiet = behaviour.rules.len() - firing.len();
        let _ = writeln!(
            out,
            "  rules firing >= 0.001: {} ({quiet} below)",
            if firing.is_empty() {
                "none".into()
            } else {
                firing.join(" ")
            }
        );
    }
    for output in &trace.outputs {
        let _ = writeln!(out, "fusion of {}:", output.name);
        if let Some(blend) = &output.blend {
            write_blend(&mut out, trace, blend, output.value);
            continue;
        }
        for stage in &output.stages {
            let name = &trace.behaviours[stage.behaviour].name;
            let what = match stage.outcome {
                StageOutcome::Narrowed { max } => {
                    format!("narrowed to its maximum {}", format_value(max))
                }
                StageOutcome::KeptAll { max } => {
                    format!("at its maximum {} everywhere: kept all", format_value(max))
                }
                StageOutcome::ZeroOnRemaining => "zero on the remaining set: unchanged".into(),
                StageOutcome::NotTakingPart => "not taking part".into(),
                StageOutcome::AlreadyUnique => "one value already left".into(),
            };
            let intervals: Vec<String> = stage
                .remaining
                .iter()
                .take(6)
                .map(|[a, b]| {
                    if a == b {
                        format_value(*a)
                    } else {
                        format!("[{}, {}]", format_value(*a), format_value(*b))
                    }
                })
                .collect();
            let more = if stage.remaining.len() > 6 {
                " ..."
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "  {name}: {what}; {} points left: {}{more}",
                stage.remaining_points,
                intervals.join(" ")
            );
        }
        // The words of the language, not the Rust names: an imported engine
        // defuzzifies, a lexicographic fusion breaks a tie.
        let how = match &tables.aggregate {
            Some(settings) => settings
                .iter()
                .zip(&tables.outputs)
                .find(|(_, o)| o.name == output.name)
                .map_or("defuzzified".to_string(), |(s, _)| {
                    format!("defuzzified ({})", s.defuzzifier.name())
                }),
            None => format!("tie-break {}", output.tiebreak.name()),
        };
        let _ = writeln!(out, "  {how}: {}", format_value(output.value));
    }
    out
}

/// A blend's weights, each behaviour's part and the value, for `--trace`.
fn write_blend(out: &mut String, trace: &Trace, blend: &BlendTrace, value: f64) {
    for share in &blend.shares {
        let name = &trace.behaviours[share.behaviour].name;
        let context = match share.context {
            Some(truth) => format!("context {}", format_value(truth)),
            None => "no context".into(),
        };
        let part = match (share.contributed, share.value) {
            (false, _) => "does not contribute".to_string(),
            (true, Some(v)) => format!("contributes {}", format_value(v)),
            (true, None) => "contributes its set, clipped at its weight".to_string(),
        };
        let _ = writeln!(
            out,
            "  {name}: {context}, weight {}: {part}",
            format_value(share.weight)
        );
    }
    let how = match blend.combine {
        Combine::Sets => {
            let height = blend.combined.iter().flatten().cloned().fold(0.0, f64::max);
            format!(
                "max-min of the weighted sets (height {}), then {}",
                format_value(height),
                blend.defuzzifier.name()
            )
        }
        Combine::Values => format!(
            "{} of each set, then the weighted mean",
            blend.defuzzifier.name()
        ),
    };
    if blend.nothing_fired {
        let _ = writeln!(
            out,
            "  {how}: nothing fired, the grid point nearest to 0: {}",
            format_value(value)
        );
    } else {
        let _ = writeln!(out, "  {how}: {}", format_value(value));
    }
}

fn run_csv(engine: &mut Engine, path: &Path) -> u8 {
    let source = match read_source(path) {
        Ok(source) => source,
        Err(code) => return code,
    };
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    let written = decide_table(engine, &source, Layout::of(path), &mut out);
    let _ = std::io::Write::flush(&mut out);
    match written {
        Ok(()) => OK,
        Err(TableFailure::Diagnostics(diagnostics)) => {
            report(&source, &diagnostics);
            INPUT_ERRORS
        }
        Err(TableFailure::Batch(error)) => {
            fail!("{}: {error}", source.name);
            INPUT_ERRORS
        }
        // A closed pipe (`| head`) is not an error of the input.
        Err(TableFailure::Write(_)) => OK,
    }
}

/// Why a table was not decided.
#[derive(Debug)]
pub enum TableFailure {
    /// The table's errors (every bad cell, with its line and column).
    Diagnostics(Vec<crate::diagnostic::Diagnostic>),
    Batch(batch::BatchError),
    Write(std::io::Error),
}

/// `bbfm eval --csv`: one decision per row of a CSV (or `.fld`) table,
/// written as a table of inputs and outputs. The inputs are written as the
/// file gives them and the outputs as the shortest text that reads back to
/// the same bits, so the output equals `engine::batch` on the same rows
/// exactly (the Python package's `decide_many`).
pub fn decide_table(
    engine: &mut Engine,
    source: &crate::source::SourceFile,
    layout: Layout,
    out: &mut impl std::io::Write,
) -> Result<(), TableFailure> {
    let names: Vec<String> = engine
        .tables()
        .inputs
        .iter()
        .map(|i| i.name.clone())
        .collect();
    let outputs: Vec<String> = engine
        .tables()
        .outputs
        .iter()
        .map(|o| o.name.clone())
        .collect();
    let table = super::table_input::parse(source, &names, &outputs, layout)
        .map_err(TableFailure::Diagnostics)?;
    let columns: Vec<Column> = (0..table.width)
        .map(|i| Column::of_table(&table.values, table.width, i))
        .collect();
    let mut decided = vec![0.0; table.rows * outputs.len()];
    // The parser refuses NaN cells, so no row is left undecided.
    batch::decide(engine, &columns, table.rows, NanRows::Refuse, &mut decided)
        .map_err(TableFailure::Batch)?;
    let separator = layout.separator().as_bytes();
    let header: Vec<&str> = table
        .columns
        .iter()
        .map(|&c| names[c].as_str())
        .chain(outputs.iter().map(String::as_str))
        .collect();
    let mut line: Vec<u8> = header.join(layout.separator()).into_bytes();
    line.push(b'\n');
    let mut number = ExactWriter::new();
    for r in 0..table.rows {
        table.echo(source, layout, r, &mut line);
        for o in 0..outputs.len() {
            line.extend_from_slice(separator);
            match decided[o * table.rows + r] {
                // fuzzylite writes an output that nothing fired as `nan`.
                v if v.is_nan() && layout == Layout::Fld => line.extend_from_slice(b"nan"),
                v => number.write(&mut line, v),
            }
        }
        line.push(b'\n');
        if line.len() >= 1 << 15 {
            out.write_all(&line).map_err(TableFailure::Write)?;
            line.clear();
        }
    }
    out.write_all(&line).map_err(TableFailure::Write)
}

#[cfg(test)]
mod tests {
    use super::told_apart;

    #[test]
    fn values_that_round_alike_but_differ_show_every_digit() {
        let just_below = 0.1 + 0.2 - 0.0000000000000001;
        assert_ne!(just_below, 0.3);
        let (a, b) = told_apart(just_below, 0.3);
        assert_ne!(a, b);
        assert_eq!(b, "0.3");
        assert_eq!(
            told_apart(0.25, 0.3),
            ("0.25".to_string(), "0.3".to_string())
        );
        assert_eq!(told_apart(0.3, 0.3), ("0.3".to_string(), "0.3".to_string()));
    }
}
