//! `bbfm drive RULES --udp ADDR`: runs a rule file as a robot's controller
//! over the plain UDP protocol (`protocol`), with its safety rules: a report
//! that is malformed, has a NaN or out-of-range reading, or arrives after
//! `--timeout-periods` periods of silence gets a stop command and a message;
//! a rule file saved with errors under `--watch` stops the robot for that
//! period and the last good controller drives on; Ctrl-C sends a stop
//! before exiting. `--record LOG` writes every step (`record`), which
//! `bbfm replay` re-evaluates with another rule file (`replay`). The
//! simulator as a robot is `robot` (`bbfm sim --serve --udp ADDR`).

mod protocol;
mod record;
pub mod replay;
pub mod robot;

use super::files::load;
use super::{INPUT_ERRORS, OK, USAGE};
use crate::engine::Engine;
use crate::sim::controller::{Controller, FuzzyController, Memory, Sensed};
use crate::sim::geometry::wrap;
use crate::sim::robot::RobotParams;
use crate::sim::sonar::SonarParams;
use clap::Args;
use protocol::{Command, Report};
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
    #[arg(long, value_name = "ADDR")]
    udp: String,
    /// The control period, s, for reports without `period_s`
    #[arg(long, default_value_t = 0.1)]
    period: f64,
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

fn build(path: &Path) -> Result<Driver, u8> {
    let (_, _, tables) = load(path)?;
    let controller = FuzzyController::new(Engine::new(tables)).map_err(|error| {
        fail!("{}: {error}", path.display());
        INPUT_ERRORS
    })?;
    Ok(Driver {
        behaviours: controller.behaviours(),
        controller,
        progress: Progress::default(),
        sonar: SonarParams::default(),
        robot: RobotParams::default(),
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

fn send(socket: &UdpSocket, to: SocketAddr, command: &Command) {
    let _ = socket.send_to(command.to_json().to_string().as_bytes(), to);
}

pub fn run(args: &DriveArgs) -> u8 {
    if !(args.period.is_finite() && args.period > 0.0) {
        fail!("--period must be a positive number of seconds");
        return USAGE;
    }
    let mut driver = match build(&args.rules) {
        Ok(driver) => driver,
        Err(code) => return code,
    };
    let socket = match UdpSocket::bind(&args.udp) {
        Ok(socket) => socket,
        Err(error) => {
            fail!("cannot listen on {}: {error}", args.udp);
            return USAGE;
        }
    };
    let _ = socket.set_read_timeout(Some(Duration::from_secs_f64(args.period)));
    let mut recorder = match &args.record {
        Some(path) => match record::Recorder::create(path, &args.rules, args.period) {
            Ok(r) => Some(r),
            Err(error) => {
                fail!("cannot write {}: {error}", path.display());
                return USAGE;
            }
        },
        None => None,
    };
    let interrupted = Arc::new(AtomicBool::new(false));
    let flag = interrupted.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    errln!(
        "bbfm drive: {} on udp {} (period {} s; stop after {} silent periods)",
        args.rules.display(),
        socket
            .local_addr()
            .map_or(args.udp.clone(), |a| a.to_string()),
        args.period,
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
                send(
                    &socket,
                    to,
                    &Command::stop(last_seq, "the driver was interrupted"),
                );
            }
            errln!("bbfm drive: interrupted; the robot was sent a stop");
            return OK;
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
                        f64::from(silent) * args.period
                    );
                    errln!("bbfm drive: {why}: the robot was sent a stop");
                    send(&socket, to, &Command::stop(last_seq, why));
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
                send(&socket, from, &Command::stop(last_seq, why));
                continue;
            }
        };
        last_seq = report.seq;
        if args.watch && modified(&args.rules) != stamp {
            stamp = modified(&args.rules);
            match build(&args.rules) {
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
                    send(&socket, from, &Command::stop(report.seq, why));
                    continue;
                }
            }
        }
        let period = report.period_s.unwrap_or(args.period);
        let command = driver.decide(&report, period);
        send(&socket, from, &command);
        if let Some(recorder) = &mut recorder {
            let inputs: serde_json::Map<String, serde_json::Value> = driver
                .controller
                .last_inputs()
                .map(|(name, value)| (name.to_string(), serde_json::json!(value)))
                .collect();
            let narrowed: Vec<&str> = driver
                .behaviours
                .iter()
                .enumerate()
                .filter(|(k, _)| command.narrowed & (1 << k) != 0)
                .map(|(_, b)| b.as_str())
                .collect();
            recorder.step(&serde_json::json!({
                "seq": report.seq, "t": report.t, "inputs": inputs,
                "u": command.u, "omega": command.omega, "stop": command.stop, "narrowed": narrowed,
            }));
        }
    }
}
