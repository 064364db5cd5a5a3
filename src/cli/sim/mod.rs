//! `bbfm sim SCENARIO... --controller RULES [--runs N] [--seed S] [--json]
//! [--out DIR] [--trace] [--watch]`.

mod report;
mod watch;

pub use report::{json, side_by_side, summaries, table, write_out};

use super::controllers::{SimController, resolve};
use super::drive::bridge::{self, Bridge};
use super::drive::robot::{REPLY_TIMEOUT, ROS_REPLY_TIMEOUT, RemoteDriver};
use super::drive::robot_file::RobotFile;
use super::files::{read_source, report as report_diagnostics};
use super::{INPUT_ERRORS, OK, USAGE};
use crate::sim::controller::Controller;
use crate::sim::run::{Run, run_recording};
use crate::sim::scenario::{self, Scenario};
use crate::sim::sweep;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// The most runs one command may ask for per scenario.
pub const MAX_RUNS: usize = 100_000;

#[derive(clap::Args, Debug)]
pub struct SimArgs {
    /// Scenario files (TOML).
    #[arg(required = true)]
    pub scenarios: Vec<PathBuf>,
    /// What drives the robot: a rule file, or a name from rules/controllers.toml
    /// (e.g. `bbfm-no-lm`) or a built-in baseline.
    #[arg(long, default_value = super::bundled::DEFAULT_RULES)]
    pub controller: String,
    /// Runs per scenario (default: the scenario's `runs`).
    #[arg(long)]
    pub runs: Option<usize>,
    /// Base seed: run k uses seed + k (default: the scenario's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Print every run and the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write per-scenario plots (SVG and PNG), traces (CSV), report.md and summary.md here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Per-step CSV trace of every run (to --out, else to stdout), not only the first.
    #[arg(long)]
    pub trace: bool,
    /// Re-read the rule file and the scenarios whenever they change and run again (Ctrl-C stops).
    #[arg(long)]
    pub watch: bool,
    /// Be the robot instead: report to a `bbfm drive` at --udp (or over --ros) each period and carry out its commands
    #[arg(long)]
    pub serve: bool,
    /// The driver's address for --serve, e.g. 127.0.0.1:9870
    #[arg(long, value_name = "ADDR", requires = "serve", conflicts_with = "ros")]
    pub udp: Option<String>,
    /// With --serve: be a ROS 1 robot (sonar, odometry and goal topics; commands on cmd_vel)
    #[arg(long, requires = "serve")]
    pub ros: bool,
    /// With --serve --ros: the [ros] topics of this robot file (the scenario gives the robot)
    #[arg(long, value_name = "ROBOT.toml", requires = "ros")]
    pub robot: Option<PathBuf>,
}

/// Reads a scenario file and the maps it names; reports errors and returns the exit code.
pub fn load_scenario(path: &Path) -> Result<Scenario, u8> {
    let source = read_source(path)?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
    scenario::load(&source, folder, &read).map_err(|failure| {
        report_diagnostics(&failure.file, &failure.diagnostics);
        INPUT_ERRORS
    })
}

/// Every scenario file, or the worst exit code after reporting every failure.
pub fn load_scenarios(paths: &[PathBuf]) -> Result<Vec<Scenario>, u8> {
    let mut scenarios = Vec::new();
    let mut code = OK;
    for path in paths {
        match load_scenario(path) {
            Ok(s) => scenarios.push(s),
            Err(c) => code = code.max(c),
        }
    }
    if code == OK { Ok(scenarios) } else { Err(code) }
}

/// The controller `--controller` names.
pub fn load_controller(spec: &str) -> Result<SimController, u8> {
    resolve(spec).map(|r| r.controller)
}

/// Every run of every scenario (`sim::sweep::run_all`), with a progress bar
/// on a terminal. `record_all` keeps every run's steps (for `--trace`).
pub fn run_all<C: Controller + Clone + Send + Sync>(
    scenarios: &[Scenario],
    controller: &C,
    runs: Option<usize>,
    seed: Option<u64>,
    record_all: bool,
) -> Vec<Vec<(u64, Run)>> {
    let total: usize = scenarios.iter().map(|s| runs.unwrap_or(s.runs)).sum();
    // indicatif draws nothing when stderr is not a terminal (pipes, CI, tests).
    let progress = ProgressBar::new(total as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} ({msg})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let done = |scenario: &Scenario| {
        if progress.message() != scenario.name {
            progress.set_message(scenario.name.clone());
        }
        progress.inc(1);
    };
    let results = sweep::run_all(scenarios, controller, runs, seed, record_all, &done);
    progress.finish_and_clear();
    results
}

pub fn run_cli(args: &SimArgs) -> u8 {
    if args.runs.is_some_and(|r| r == 0 || r > MAX_RUNS) {
        fail!("--runs must be between 1 and 100,000");
        return USAGE;
    }
    if args.watch {
        return watch::run(args);
    }
    if args.serve {
        return serve(args);
    }
    let controller = match load_controller(&args.controller) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let scenarios = match load_scenarios(&args.scenarios) {
        Ok(s) => s,
        Err(code) => return code,
    };
    simulate_and_print(args, &scenarios, &controller)
}

/// How long `--serve --ros` waits for a driver to subscribe.
const ROS_DRIVER_WAIT: std::time::Duration = std::time::Duration::from_secs(120);

/// `--serve --ros`: the ROS bridge's robot side, and its UDP address.
fn ros_robot(args: &SimArgs, scenario: &Scenario) -> Result<(Bridge, String), u8> {
    let mut robot = match &args.robot {
        Some(path) => RobotFile::load(path)?,
        None => RobotFile::default(),
    };
    robot.sonar = scenario.sonar.clone();
    robot.robot = scenario.robot;
    if robot.ros.scan.is_none() && robot.ros.ranges.len() != robot.sonar.angles_deg.len() {
        robot.ros.ranges = RobotFile::default_ranges(robot.sonar.angles_deg.len());
    }
    let mut config = bridge::config(&robot, scenario.control_period_s, 0, "127.0.0.1:0");
    let wait = ROS_REPLY_TIMEOUT.saturating_sub(std::time::Duration::from_secs(1));
    config["reply_timeout_s"] = serde_json::json!(wait.as_secs_f64());
    let (bridge, stdout) = Bridge::start("robot", &config).map_err(|why| {
        fail!("{why}");
        USAGE
    })?;
    match bridge::ready(stdout, ROS_DRIVER_WAIT) {
        Ok(address) => Ok((bridge, address)),
        Err(why) => {
            fail!("{why}");
            Err(USAGE)
        }
    }
}

/// `--serve`: every run in turn, driven by the `bbfm drive` at `--udp`, or over ROS.
fn serve(args: &SimArgs) -> u8 {
    let scenarios = match load_scenarios(&args.scenarios) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let (_bridge, driver) = match (&args.udp, args.ros, scenarios.first()) {
        (Some(udp), _, _) => (None, udp.clone()),
        (None, true, Some(first)) => match ros_robot(args, first) {
            Ok((bridge, address)) => (Some(bridge), address),
            Err(code) => return code,
        },
        _ => {
            fail!("--serve needs --udp ADDR or --ros");
            return USAGE;
        }
    };
    let driver = driver.as_str();
    let timeout = if args.ros {
        ROS_REPLY_TIMEOUT
    } else {
        REPLY_TIMEOUT
    };
    let mut remote = match RemoteDriver::connect(driver, timeout) {
        Ok(remote) => remote,
        Err(error) => {
            fail!("cannot reach the driver at {driver}: {error}");
            return USAGE;
        }
    };
    let results: Vec<Vec<(u64, Run)>> = scenarios
        .iter()
        .map(|scenario| {
            let base = args.seed.unwrap_or(scenario.seed);
            (0..args.runs.unwrap_or(scenario.runs) as u64)
                .map(|k| {
                    let seed = base.wrapping_add(k);
                    (seed, run_recording(scenario, &mut remote, seed, true))
                })
                .collect()
        })
        .collect();
    if remote.missed > 0 {
        errln!(
            "{} period(s) without a command from the driver: the robot stopped in them",
            remote.missed
        );
    }
    match print_results(args, &scenarios, &results) {
        Ok(_) => OK,
        Err(code) => code,
    }
}

/// Runs, writes `--out`, prints the table or the JSON; returns the exit code.
fn simulate_and_print<C: Controller + Clone + Send + Sync>(
    args: &SimArgs,
    scenarios: &[Scenario],
    controller: &C,
) -> u8 {
    match simulate_and_summarise(args, scenarios, controller) {
        Ok(_) => OK,
        Err(code) => code,
    }
}

/// `simulate_and_print` that also returns the per-scenario summaries (for `--watch`).
fn simulate_and_summarise<C: Controller + Clone + Send + Sync>(
    args: &SimArgs,
    scenarios: &[Scenario],
    controller: &C,
) -> Result<Vec<crate::sim::summary::Summary>, u8> {
    let results = run_all(scenarios, controller, args.runs, args.seed, args.trace);
    print_results(args, scenarios, &results)
}

fn print_results(
    args: &SimArgs,
    scenarios: &[Scenario],
    results: &[Vec<(u64, Run)>],
) -> Result<Vec<crate::sim::summary::Summary>, u8> {
    let results = results.to_vec();
    let summaries = summaries(scenarios, &results);
    if let Some(dir) = &args.out
        && let Err(error) = write_out(dir, scenarios, &results, &summaries, args.trace)
    {
        fail!("cannot write `{}`: {error}", dir.display());
        return Err(USAGE);
    }
    if args.trace && args.out.is_none() {
        out!("{}", report::traces_csv(scenarios, &results));
    } else if args.json {
        outln!("{}", json(scenarios, &results, &summaries));
    } else {
        out!("{}", table(&summaries));
    }
    Ok(summaries)
}
