//! `bbfm diff OLD NEW [--grid N | --csv INPUTS] [--tolerance T]`: where two
//! controllers' decisions differ; exit 0 when equal within the tolerance, 1
//! when not, so it can guard a rule edit in CI.

use super::files::{format_value, load, parse_tolerance, read_source, report};
use super::table_input::Layout;
use super::{INPUT_ERRORS, OK, USAGE};
use crate::compile::Tables;
use crate::inspect::cells;
use crate::inspect::diff::{Diff, Largest, OutputDiff, compare};
use crate::inspect::rules::{Fired, RuleChange};
use crate::inspect::space::{self, Sampling};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(clap::Args, Debug)]
pub struct DiffArgs {
    /// The controller before the edit (a rule file, .fll, .fis or .fcl).
    old: PathBuf,
    /// The controller after the edit; it must read inputs of the same names.
    new: PathBuf,
    /// Points per input of the compared grid, both ends of each universe included
    /// (above 250,000 points in all, 100,000 of them drawn with a fixed seed).
    #[arg(long, value_name = "N", default_value_t = 7, value_parser = clap::value_parser!(u32).range(1..=1000), conflicts_with = "csv")]
    grid: u32,
    /// Compare at the rows of this CSV (a header of input names) instead of a grid.
    #[arg(long, value_name = "INPUTS.csv")]
    csv: Option<PathBuf>,
    /// Decisions closer than this are equal.
    #[arg(long, value_name = "T", default_value_t = 1e-9, value_parser = parse_tolerance)]
    tolerance: f64,
    /// How many cells (regions) to list per output.
    #[arg(long, value_name = "N", default_value_t = 8)]
    cells: usize,
    /// Draw NEW - OLD of the first differing output (or --output) over two inputs
    /// (--x, --y; default: two its largest cell names), the others held at the
    /// largest difference's input; `.svg` or `.png`.
    #[arg(long, value_name = "OUT.svg|png")]
    plot: Option<PathBuf>,
    #[arg(long, value_name = "VAR", requires = "plot")]
    x: Option<String>,
    #[arg(long, value_name = "VAR", requires = "plot")]
    y: Option<String>,
    #[arg(long, value_name = "OUT", requires = "plot")]
    output: Option<String>,
}

pub fn run(args: &DiffArgs) -> u8 {
    let (old, new) = match (load(&args.old), load(&args.new)) {
        (Ok((_, _, old)), Ok((_, _, new))) => (Arc::new(old), Arc::new(new)),
        (Err(code), _) | (_, Err(code)) => return code,
    };
    let (points, sampling) = match &args.csv {
        Some(path) => match rows(&old, path) {
            Ok(rows) => (rows, Sampling::Rows),
            Err(code) => return code,
        },
        None => space::grid(&old, args.grid as usize),
    };
    let diff = match compare(old.clone(), new.clone(), &points, args.tolerance) {
        Ok(diff) => diff,
        Err(mismatch) => {
            fail!(
                "cannot compare `{}` with `{}`: {mismatch}",
                args.old.display(),
                args.new.display()
            );
            return USAGE;
        }
    };
    out!("{}", describe(&old, &diff, &sampling, args));
    if let Some(path) = &args.plot {
        let code = plot_difference(&old, &new, &diff, args, path);
        if code != OK {
            return code;
        }
    }
    if diff.equal() { OK } else { INPUT_ERRORS }
}

/// `--plot`: NEW - OLD of one output over two inputs, the others held at
/// the largest difference's input (or the middle of the universes).
fn plot_difference(
    old: &Arc<Tables>,
    new: &Arc<Tables>,
    diff: &Diff,
    args: &DiffArgs,
    path: &std::path::Path,
) -> u8 {
    let format = match super::plot::format_of(path) {
        Ok(format) => format,
        Err(code) => return code,
    };
    let chosen = match &args.output {
        Some(name) => diff.outputs.iter().find(|o| &o.name == name),
        None => diff
            .outputs
            .iter()
            .find(|o| o.differing > 0)
            .or(diff.outputs.first()),
    };
    let Some(chosen) = chosen else {
        fail!(
            "`--output {}` is not an output both controllers have",
            args.output.as_deref().unwrap_or("")
        );
        return USAGE;
    };
    let named = |name: &Option<String>| -> Result<Option<usize>, u8> {
        match name {
            None => Ok(None),
            Some(n) => match old.inputs.iter().position(|i| &i.name == n) {
                Some(i) => Ok(Some(i)),
                None => {
                    fail!("`{n}` is not an input of the controllers");
                    Err(USAGE)
                }
            },
        }
    };
    let (x, y) = match (named(&args.x), named(&args.y)) {
        (Ok(x), Ok(y)) => (x, y),
        (Err(code), _) | (_, Err(code)) => return code,
    };
    // By default the inputs the largest cell names, then the first ones.
    let mut axes: Vec<usize> = x.into_iter().chain(y).collect();
    let suggested = chosen
        .cells
        .first()
        .map(|c| {
            c.terms
                .iter()
                .enumerate()
                .filter(|(_, t)| t.is_some())
                .map(|(i, _)| i)
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
    for i in suggested.into_iter().chain(0..old.inputs.len()) {
        if axes.len() < 2 && !axes.contains(&i) {
            axes.push(i);
        }
    }
    if axes.len() < 2 || axes[0] == axes[1] {
        fail!("a difference surface needs two different inputs");
        return USAGE;
    }
    let held: Vec<f64> = match &chosen.largest {
        Some(largest) => largest.at.clone(),
        None => old.inputs.iter().map(|i| (i.min + i.max) / 2.0).collect(),
    };
    let (o, n) = (
        old.outputs
            .iter()
            .position(|x| x.name == chosen.name)
            .unwrap_or(0),
        new.outputs
            .iter()
            .position(|x| x.name == chosen.name)
            .unwrap_or(0),
    );
    let map: Vec<usize> = old
        .inputs
        .iter()
        .map(|i| {
            new.inputs
                .iter()
                .position(|j| j.name == i.name)
                .unwrap_or(0)
        })
        .collect();
    let mut old_engine = crate::engine::Engine::new(old.clone());
    let mut new_engine = crate::engine::Engine::new(new.clone());
    let mut reordered = vec![0.0; map.len()];
    let request = crate::inspect::plot::surface::Request {
        x: axes[0],
        y: axes[1],
        output: o,
        held: &held,
        points: 81,
    };
    let what = format!("{} in NEW - in OLD", chosen.name);
    let surface = crate::inspect::plot::surface::Surface::sample(old, &request, &what, |point| {
        for (i, &k) in map.iter().enumerate() {
            reordered[k] = point[i];
        }
        let a = old_engine.decide(point).map_or(f64::NAN, |d| d[o]);
        let b = new_engine.decide(&reordered).map_or(f64::NAN, |d| d[n]);
        b - a
    });
    super::plot::write_picture(&surface, path, format)
}

/// The rows of an input CSV in `tables`' input order.
fn rows(tables: &Tables, path: &std::path::Path) -> Result<Vec<Vec<f64>>, u8> {
    let source = read_source(path)?;
    let names: Vec<String> = tables.inputs.iter().map(|i| i.name.clone()).collect();
    let outputs: Vec<String> = tables.outputs.iter().map(|o| o.name.clone()).collect();
    match super::table_input::parse(&source, &names, &outputs, Layout::of(path)) {
        Ok(table) => Ok(table.rows().map(<[f64]>::to_vec).collect()),
        Err(diagnostics) => {
            report(&source, &diagnostics);
            Err(INPUT_ERRORS)
        }
    }
}

/// `d_l = 0, d_f = 4`.
fn point_text(tables: &Tables, values: &[f64]) -> String {
    tables
        .inputs
        .iter()
        .zip(values)
        .map(|(i, v)| format!("{} = {}", i.name, format_value(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn value_text(value: f64) -> String {
    if value.is_nan() {
        "NaN (nothing fired)".into()
    } else {
        format_value(value)
    }
}

/// The report of a comparison, as printed.
fn describe(old: &Tables, diff: &Diff, sampling: &Sampling, args: &DiffArgs) -> String {
    let mut out = String::new();
    let how = match sampling {
        Sampling::Grid { per_input } => format!("a grid of {per_input} points per input"),
        Sampling::Drawn { per_input, count } => format!(
            "{count} points drawn (seed fixed) from a grid of {per_input} per input, too large to walk"
        ),
        Sampling::Rows => format!(
            "the rows of {}",
            args.csv
                .as_ref()
                .map_or(String::new(), |p| p.display().to_string())
        ),
    };
    let _ = writeln!(
        out,
        "OLD {}\nNEW {}\n{} inputs compared ({how}), tolerance {:e}",
        args.old.display(),
        args.new.display(),
        diff.points,
        args.tolerance
    );
    for (name, a, b) in &diff.universes {
        let _ = writeln!(
            out,
            "note: {name}'s universe is [{}, {}] in OLD and [{}, {}] in NEW; the points are OLD's, NEW clamps them",
            format_value(a[0]),
            format_value(a[1]),
            format_value(b[0]),
            format_value(b[1])
        );
    }
    for name in &diff.only_old {
        let _ = writeln!(out, "output {name}: only in OLD");
    }
    for name in &diff.only_new {
        let _ = writeln!(out, "output {name}: only in NEW");
    }
    if !diff.rule_changes.is_empty() {
        let _ = writeln!(out, "rules that differ ({}):", diff.rule_changes.len());
        for change in &diff.rule_changes {
            let _ = writeln!(out, "  {}", change_text(change));
        }
    }
    for output in &diff.outputs {
        write_output(&mut out, old, diff, output, args.cells);
    }
    let verdict = if diff.equal() {
        "equal: every decision within the tolerance"
    } else {
        "different"
    };
    let _ = writeln!(out, "{verdict}");
    out
}

fn change_text(change: &RuleChange) -> String {
    match change {
        RuleChange::Added(r) => format!("{}: only in NEW: {}", r.name(), r.sentence()),
        RuleChange::Removed(r) => format!("{}: only in OLD: {}", r.name(), r.sentence()),
        RuleChange::Changed { old, new } => format!(
            "{}: changed\n    OLD {}\n    NEW {}",
            old.name(),
            old.sentence(),
            new.sentence()
        ),
    }
}

fn write_output(
    out: &mut String,
    old: &Tables,
    diff: &Diff,
    output: &OutputDiff,
    cells_shown: usize,
) {
    if output.differing == 0 {
        let _ = writeln!(out, "{}: equal at all {} inputs", output.name, diff.points);
        return;
    }
    let share = 100.0 * output.differing as f64 / diff.points.max(1) as f64;
    let _ = writeln!(
        out,
        "{}: differs at {} of {} inputs ({share:.1} %)",
        output.name, output.differing, diff.points
    );
    if let Some(largest) = &output.largest {
        write_largest(out, old, diff, largest);
    }
    let _ = writeln!(out, "  where (each input's strongest term, in OLD):");
    for cell in output.cells.iter().take(cells_shown) {
        let _ = writeln!(
            out,
            "    {}: {} inputs, e.g. {}",
            cells::describe(old, cell),
            cell.count,
            point_text(old, &cell.witness)
        );
    }
    if output.cells.len() > cells_shown {
        let rest: usize = output.cells[cells_shown..].iter().map(|c| c.count).sum();
        let _ = writeln!(
            out,
            "    and {} more cells with {rest} inputs (--cells N lists more)",
            output.cells.len() - cells_shown
        );
    }
}

fn write_largest(out: &mut String, old: &Tables, diff: &Diff, largest: &Largest) {
    let _ = writeln!(
        out,
        "  largest difference {}: OLD {}, NEW {}\n    at {}",
        if largest.difference.is_infinite() {
            "(one is NaN)".to_string()
        } else {
            format_value(largest.difference)
        },
        value_text(largest.old),
        value_text(largest.new),
        point_text(old, &largest.at)
    );
    let changed: Vec<String> = diff.rule_changes.iter().map(RuleChange::name).collect();
    for (side, fired) in [("OLD", &largest.old_fired), ("NEW", &largest.new_fired)] {
        let _ = writeln!(
            out,
            "    rules that fired in {side}:{}",
            if fired.is_empty() { " none" } else { "" }
        );
        for f in fired.iter().take(6) {
            let _ = writeln!(out, "      {}", fired_text(f, &changed));
        }
        if fired.len() > 6 {
            let _ = writeln!(out, "      and {} more", fired.len() - 6);
        }
    }
}

/// `obstacle_avoidance 5 at 0.82: if ... then ...`, marked when the rule is one that differs.
fn fired_text(fired: &Fired, changed: &[String]) -> String {
    let name = fired.rule.name();
    let mark = if changed.contains(&name) {
        " (differs)"
    } else {
        ""
    };
    let inactive = if fired.active {
        ""
    } else {
        " (behaviour inactive)"
    };
    format!(
        "{name} at {}{mark}{inactive}: {}",
        format_value((fired.strength * 1e4).round() / 1e4),
        fired.rule.sentence()
    )
}
