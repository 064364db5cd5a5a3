//! `bbfm replay LOG --controller NEW.bbfm`: re-evaluates every step of a
//! drive log with another rule file and reports where the decisions
//! differ: counts, the largest differences with their step and the rules
//! that fired in each controller. Open loop: each step gets the inputs the
//! robot saw then (memory signals and `X_prev` included), not what the new
//! controller would have made of the run. A `.bag` written by `bbfm drive
//! --ros --record` is read through the ROS bridge (its /bbfm/log topic);
//! `--plot` draws both command streams (`plot`).

use super::super::files::load;
use super::super::{INPUT_ERRORS, OK, USAGE};
use super::plot::{Sample, Streams};
use super::record;
use crate::engine::{Engine, Trace};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// A log written by `bbfm drive --record` (JSON lines, or the `.bag` of `--ros`)
    log: PathBuf,
    /// The rule file to re-evaluate every step with
    #[arg(long)]
    controller: PathBuf,
    /// Differences up to this are equal
    #[arg(long, default_value_t = 1e-9)]
    tolerance: f64,
    /// How many of the largest differences to show
    #[arg(long, default_value_t = 5)]
    show: usize,
    /// Draw u and omega over time, recorded and re-evaluated (.svg or .png)
    #[arg(long, value_name = "OUT.svg|png")]
    plot: Option<PathBuf>,
}

fn engine(path: &Path) -> Result<Engine, u8> {
    load(path).map(|(_, _, tables)| Engine::new(tables))
}

/// The values of an engine's inputs from a step, by name.
fn values(engine: &Engine, step: &record::Step) -> Result<Vec<f64>, String> {
    engine
        .tables()
        .inputs
        .iter()
        .map(|input| {
            step.inputs
                .iter()
                .find(|(name, _)| *name == input.name)
                .map(|(_, v)| *v)
                .ok_or_else(|| format!("the log has no input `{}` (step {})", input.name, step.seq))
        })
        .collect()
}

/// The strongest rule of each active behaviour.
fn fired(trace: &Trace) -> String {
    trace
        .behaviours
        .iter()
        .filter(|b| b.active)
        .filter_map(|b| {
            let best = b
                .rules
                .iter()
                .max_by(|x, y| x.strength.total_cmp(&y.strength))?;
            Some(format!(
                "{} rule {} ({:.2})",
                b.name, best.label, best.strength
            ))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn is_bag(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("bag"))
}

pub fn run(args: &ReplayArgs) -> u8 {
    let format = match args.plot.as_deref().map(super::super::plot::format_of) {
        Some(Err(code)) => return code,
        Some(Ok(format)) => Some(format),
        None => None,
    };
    let text = if is_bag(&args.log) {
        match super::bridge::bag_log(&args.log) {
            Ok(text) => text,
            Err(why) => {
                fail!("{}: {why}", args.log.display());
                return INPUT_ERRORS;
            }
        }
    } else {
        match std::fs::read_to_string(&args.log) {
            Ok(text) => text,
            Err(error) => {
                fail!("cannot read {}: {error}", args.log.display());
                return USAGE;
            }
        }
    };
    let (header, steps) = match record::read(&text) {
        Ok(log) => log,
        Err(why) => {
            fail!("{}: {why}", args.log.display());
            return INPUT_ERRORS;
        }
    };
    let mut new = match engine(&args.controller) {
        Ok(e) => e,
        Err(code) => return code,
    };
    // The controller that drove, for its side of the explanations.
    let mut old = header["rules"]
        .as_str()
        .and_then(|p| engine(Path::new(p)).ok());
    let mut differences = Vec::new();
    let (mut u_differ, mut omega_differ, mut compared) = (0, 0, 0);
    // The plot's clock: the log's steps end to end, one period apart.
    let period = header["period_s"].as_f64().unwrap_or(0.1);
    let clock = |k: usize| k as f64 * period;
    let recorded: Vec<Sample> = steps
        .iter()
        .enumerate()
        .map(|(k, s)| (clock(k), s.u, s.omega))
        .collect();
    let mut decided: Vec<Sample> = Vec::new();
    for (k, step) in steps.iter().enumerate() {
        if step.stop.is_some() {
            continue;
        }
        let inputs = match values(&new, step) {
            Ok(v) => v,
            Err(why) => {
                fail!(
                    "{}: {why}; the new controller reads inputs the drive did not record",
                    args.log.display()
                );
                return INPUT_ERRORS;
            }
        };
        let outputs = &new.tables().outputs;
        let at = |name: &str| outputs.iter().position(|o| o.name == name);
        let (Some(ui), Some(wi)) = (at("u"), at("omega")) else {
            fail!(
                "{} has no outputs `u` and `omega`",
                args.controller.display()
            );
            return INPUT_ERRORS;
        };
        let Ok(decision) = new.decide(&inputs) else {
            continue;
        };
        let (du, dw) = (
            (decision[ui] - step.u).abs(),
            (decision[wi] - step.omega).abs(),
        );
        let (nu, nw) = (decision[ui], decision[wi]);
        decided.push((clock(k), nu, nw));
        compared += 1;
        u_differ += usize::from(du > args.tolerance);
        omega_differ += usize::from(dw > args.tolerance);
        if du > args.tolerance || dw > args.tolerance {
            differences.push((du.max(dw), step, inputs, nu, nw));
        }
    }
    outln!(
        "{} steps compared: u differs in {u_differ}, omega in {omega_differ} (tolerance {})",
        compared,
        args.tolerance
    );
    differences.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (_, step, inputs, nu, nw) in differences.iter().take(args.show) {
        outln!(
            "step {} (t = {:.2} s): recorded u {:.3}, omega {:.3}; {} gives u {nu:.3}, omega {nw:.3}",
            step.seq,
            step.t,
            step.u,
            step.omega,
            args.controller.display()
        );
        if let Ok(trace) = new.decide_traced(inputs) {
            outln!(
                "  fired in {}: {}",
                args.controller.display(),
                fired(&trace)
            );
        }
        if let Some(old) = &mut old
            && let Ok(trace) = old.decide_traced(inputs)
        {
            outln!("  fired in the recorded controller: {}", fired(&trace));
        }
    }
    if let (Some(path), Some(format)) = (&args.plot, format) {
        let streams = Streams {
            title: format!(
                "{}: recorded (blue) and {} (red)",
                args.log.display(),
                args.controller.display()
            ),
            recorded,
            new: decided,
            new_name: args.controller.display().to_string(),
        };
        let code = super::super::plot::write_picture(&streams, path, format);
        if code != OK {
            return code;
        }
    }
    if differences.is_empty() {
        OK
    } else {
        INPUT_ERRORS
    }
}
