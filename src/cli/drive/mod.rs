//! `bbfm drive RULES --udp ADDR | --ros`: runs a rule file as a robot's
//! controller over the plain UDP protocol (`protocol`), or over ROS through
//! the bridge (`bridge`, which speaks that protocol to us; the robot and its
//! topics from a robot file, `robot_file`), with its safety rules: a report
//! that is malformed, has a NaN or out-of-range reading, or arrives after
//! `--timeout-periods` periods of silence gets a stop command and a message;
//! a rule file saved with errors under `--watch` stops the robot for that
//! period and the last good controller drives on; Ctrl-C sends a stop
//! before exiting. `--record LOG` writes every step (`record`), which
//! `bbfm replay` re-evaluates with another rule file (`replay`). The
//! simulator as a robot is `robot` (`bbfm sim --serve --udp ADDR`).

pub mod bridge;
mod plot;
mod protocol;
mod record;
pub mod replay;
pub mod robot;
pub mod robot_file;

use super::files::load;
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::Engine;
use crate::sim::controller::{Controller, FuzzyController, Memory, Sensed};
use crate::sim::geometry::wrap;
use crate::sim::robot::RobotParams;
use crate::sim::sonar::SonarParams;
use clap::Args;
use protocol::{Command, Report};
use robot_file::RobotFile;
use serde_json::{Value, json};
use std::net::{SocketAddr, UdpSocket};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, SystemTime};

#[derive(Args, Debug)]
pub struct DriveArgs {
    /// The rule file that drives the robot
    rules: PathBuf,
    /// The address to listen on for the robot's reports, e.g. 0.0.0.0:9870
    #[arg(
        long,
        value_name = "ADDR",
        required_unless_present = "ros",
        conflicts_with = "ros"
    )]
    udp: Option<String>,
    /// Drive a ROS 1 robot through the ROS bridge (topics from --robot)
    #[arg(long)]
    ros: bool,
    /// The robot: control_period_s, [robot] and [sonar] as in a scenario, [ros] topics
    #[arg(long, value_name = "ROBOT.toml")]
    robot: Option<PathBuf>,
    /// The control period, s, for reports without `period_s` (default: the
    /// robot file's control_period_s, else 0.1)
    #[arg(long)]
    period: Option<f64>,
    /// Stop the robot after this many periods without a report
    #[arg(long, default_value_t = 5)]
    timeout_periods: u32,
    /// Write every step (inputs, command, behaviours) as JSON lines here
    #[arg(long, value_name = "LOG")]
    record: Option<PathBuf>,
    /// Reload the rule file when it changes, keeping the last good version
    #[arg(long)]
    watch: bool,
}

/// The memory signals, kept as the simulator keeps them (`sim::run`).
#[derive(Default)]
struct Progress {
    memory: Memory,
    best_rho: f64,
    previous_rho: f64,
}

struct Driver {
    controller: FuzzyController,
    behaviours: Vec<String>,
    progress: Progress,
    sonar: SonarParams,
    robot: RobotParams,
}

fn build(path: &Path, robot: &RobotFile) -> Result<Driver, u8> {
    let (_, _, tables) = load(path)?;
    let controller = FuzzyController::new(Engine::new(tables)).map_err(|error| {
        fail!("{}: {error}", path.display());
        INPUT_ERRORS
    })?;
    Ok(Driver {
        behaviours: controller.behaviours(),
        controller,
        progress: Progress::default(),
        sonar: robot.sonar.clone(),
        robot: robot.robot,
    })
}

impl Driver {
    fn decide(&mut self, report: &Report, period: f64) -> Command {
        if report.seq == 0 {
            // A new run: forget the last one.
            self.controller.reset();
        }
        let to_goal = report.goal - report.pose.position;
        let rho = to_goal.norm();
        let alpha = wrap(to_goal.y.atan2(to_goal.x) - report.pose.theta);
        let p = &mut self.progress;
        let e_d = if report.seq == 0 {
            *p = Progress {
                memory: Memory::default(),
                best_rho: rho,
                previous_rho: rho,
            };
            0.0
        } else {
            let e_d = rho - p.previous_rho;
            p.previous_rho = rho;
            p.memory = p.memory.next(rho, &mut p.best_rho, period);
            e_d
        };
        let readings = self.sonar.readings_of(report.sonar.clone());
        let decision = self.controller.decide(&Sensed {
            readings: &readings,
            alpha,
            rho,
            e_d,
            memory: self.progress.memory,
            sonar: &self.sonar,
            robot: &self.robot,
            control_period_s: period,
            pose: report.pose,
            goal: report.goal,
        });
        Command {
            seq: report.seq,
            u: decision.u,
            omega: decision.omega,
            stop: None,
            narrowed: decision.narrowed,
        }
    }
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

fn send(socket: &UdpSocket, to: SocketAddr, command: &Command, log: Option<&Value>) {
    let mut json = command.to_json();
    if let Some(log) = log {
        // For the ROS bridge's bag (`bbfm replay` reads it back).
        json["log"] = log.clone();
    }
    let _ = socket.send_to(json.to_string().as_bytes(), to);
}

/// Where the robot's reports come from: a UDP address, or the ROS bridge.
struct Link {
    socket: UdpSocket,
    bridge: Option<bridge::Bridge>,
    banner: String,
}

fn open_link(args: &DriveArgs, robot: &RobotFile, period: f64) -> Result<Link, u8> {
    let address = args.udp.as_deref().unwrap_or("127.0.0.1:0");
    let socket = UdpSocket::bind(address).map_err(|error| {
        fail!("cannot listen on {address}: {error}");
        USAGE
    })?;
    let local = socket
        .local_addr()
        .map_or(address.to_string(), |a| a.to_string());
    if !args.ros {
        return Ok(Link {
            socket,
            bridge: None,
            banner: format!("udp {local}"),
        });
    }
    let mut config = bridge::config(robot, period, args.timeout_periods, &local);
    if let Some(path) = &args.record {
        config["bag"] = json!(bag_path(path).display().to_string());
        config["log_header"] = record::header(&args.rules, period);
    }
    let (bridge, stdout) = bridge::Bridge::start("driver", &config).map_err(|why| {
        fail!("{why}");
        USAGE
    })?;
    bridge::drain(stdout);
    let topics = &robot.ros;
    let sensors = match &topics.scan {
        Some(scan) => scan.clone(),
        None => format!(
            "{} ... {}",
            topics.ranges.first().map_or("", String::as_str),
            topics.ranges.last().map_or("", String::as_str)
        ),
    };
    Ok(Link {
        socket,
        bridge: Some(bridge),
        banner: format!(
            "ros ({sensors}, {}, {} -> {}; sync {}; bridge at udp {local})",
            topics.odom,
            topics.goal,
            topics.cmd_vel,
            match topics.sync {
                robot_file::Sync::Period => "period",
                robot_file::Sync::Stamps => "stamps",
            }
        ),
    })
}

/// The bag `--record LOG` writes beside the log with `--ros`.
pub fn bag_path(log: &Path) -> PathBuf {
    log.with_extension("bag")
}

pub fn run(args: &DriveArgs) -> u8 {
    let robot = match &args.robot {
        Some(path) => match RobotFile::load(path) {
            Ok(robot) => robot,
            Err(code) => return code,
        },
        None => RobotFile::default(),
    };
    let period = args.period.or(robot.control_period_s).unwrap_or(0.1);
    if !(period.is_finite() && period > 0.0) {
        fail!("--period must be a positive number of seconds");
        return USAGE;
    }
    let mut driver = match build(&args.rules, &robot) {
        Ok(driver) => driver,
        Err(code) => return code,
    };
    let mut recorder = match &args.record {
        Some(path) => match record::Recorder::create(path, &args.rules, period) {
            Ok(r) => Some(r),
            Err(error) => {
                fail!("cannot write {}: {error}", path.display());
                return USAGE;
            }
        },
        None => None,
    };
    let Link {
        socket,
        mut bridge,
        banner,
    } = match open_link(args, &robot, period) {
        Ok(link) => link,
        Err(code) => return code,
    };
    let _ = socket.set_read_timeout(Some(Duration::from_secs_f64(period)));
    let interrupted = Arc::new(AtomicBool::new(false));
    let flag = interrupted.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    errln!(
        "bbfm drive: {} on {banner} (period {period} s; stop after {} silent periods)",
        args.rules.display(),
        args.timeout_periods
    );
    let mut peer: Option<SocketAddr> = None;
    let mut silent = 0u32;
    let mut last_seq = 0u64;
    let mut stamp = modified(&args.rules);
    let mut buffer = vec![0u8; 65536];
    loop {
        if interrupted.load(Ordering::SeqCst) {
            if let Some(to) = peer {
                let stop = Command::stop(last_seq, "the driver was interrupted");
                send(&socket, to, &stop, None);
            }
            errln!("bbfm drive: interrupted; the robot was sent a stop");
            // Dropping the bridge lets it publish the stop and close its bag.
            drop(bridge);
            return OK;
        }
        if let Some(why) = bridge.as_mut().and_then(bridge::Bridge::ended) {
            fail!("{why}; bbfm drive cannot reach the robot");
            return USAGE;
        }
        let (n, from) = match socket.recv_from(&mut buffer) {
            Ok(got) => got,
            Err(_) => {
                silent += 1;
                if silent == args.timeout_periods
                    && let Some(to) = peer
                {
                    let why = format!(
                        "no sensor report for {} periods ({:.1} s)",
                        silent,
                        f64::from(silent) * period
                    );
                    errln!("bbfm drive: {why}: the robot was sent a stop");
                    send(&socket, to, &Command::stop(last_seq, why), None);
                }
                continue;
            }
        };
        silent = 0;
        peer = Some(from);
        let report = match protocol::parse_report(
            &buffer[..n],
            driver.sonar.angles_deg.len(),
            driver.sonar.range_m,
        ) {
            Ok(report) => report,
            Err(why) => {
                errln!("bbfm drive: a report from {from}: {why}: the robot was sent a stop");
                send(&socket, from, &Command::stop(last_seq, why), None);
                continue;
            }
        };
        last_seq = report.seq;
        if args.watch && modified(&args.rules) != stamp {
            stamp = modified(&args.rules);
            match build(&args.rules, &robot) {
                Ok(new) => {
                    driver = new;
                    errln!("bbfm drive: reloaded {}", args.rules.display());
                }
                Err(_) => {
                    let why = format!(
                        "{} has errors; keeping the last good version",
                        args.rules.display()
                    );
                    errln!("bbfm drive: {why}: the robot was sent a stop for this period");
                    send(&socket, from, &Command::stop(report.seq, why), None);
                    continue;
                }
            }
        }
        let period = report.period_s.unwrap_or(period);
        let command = driver.decide(&report, period);
        let line = recorder
            .as_ref()
            .map(|_| driver.log_line(&report, &command));
        let for_bag = line.as_ref().filter(|_| bridge.is_some());
        send(&socket, from, &command, for_bag);
        if let (Some(recorder), Some(line)) = (&mut recorder, &line) {
            recorder.step(line);
        }
    }
}

impl Driver {
    /// One step of the drive log: the inputs, the command, the behaviours that shaped it.
    fn log_line(&self, report: &Report, command: &Command) -> Value {
        let inputs: serde_json::Map<String, Value> = self
            .controller
            .last_inputs()
            .map(|(name, value)| (name.to_string(), json!(value)))
            .collect();
        let narrowed: Vec<&str> = self
            .behaviours
            .iter()
            .enumerate()
            .filter(|(k, _)| command.narrowed & (1 << k) != 0)
            .map(|(_, b)| b.as_str())
            .collect();
        json!({
            "seq": report.seq, "t": report.t, "inputs": inputs,
            "u": command.u, "omega": command.omega, "stop": command.stop, "narrowed": narrowed,
        })
    }
}
