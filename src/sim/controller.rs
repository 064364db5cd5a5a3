//! What drives the robot: anything that turns what the robot senses into a
//! command. The fuzzy controller of a rule file is one; the baselines of the
//! comparison are others. All see exactly the same signals.

use super::geometry::Point;
use super::robot::{Pose, RobotParams};
use super::sonar::{Readings, SonarParams};
use crate::engine::Engine;

/// What the robot knows at one control step.
#[derive(Debug, Clone, Copy)]
pub struct Sensed<'a> {
    pub readings: &'a Readings,
    /// eq. 2: the target's bearing from the heading, in [-pi, pi], > 0 to the left.
    pub alpha: f64,
    /// eq. 1: distance to the target, m.
    pub rho: f64,
    /// eq. 3: the change of rho over the last control period, m (0 at the first step).
    pub e_d: f64,
    /// What the robot remembers of its own run (the memory signals).
    pub memory: Memory,
    /// The sonar layout, for controllers that reason about single sensors.
    pub sonar: &'a SonarParams,
    pub robot: &'a RobotParams,
    pub control_period_s: f64,
    /// Where the robot believes it is (encoders) and the target, from which
    /// alpha and rho are computed: what a robot reports to a remote driver.
    pub pose: Pose,
    pub goal: Point,
}

/// Signals that carry memory of the run, so that a rule file can detect a
/// trap (no progress for a while) without anything of the controller being
/// written in Rust. (A controller's own previous decisions, `X_prev`, are
/// kept by `FuzzyController`.)
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Memory {
    /// Seconds since the distance to the target last fell below its best so
    /// far by `PROGRESS_STEP_M` (0 at the start): the time without progress.
    pub stall_s: f64,
    /// How much farther the target is now than at that best, m (>= 0).
    pub rho_gap: f64,
}

/// The least improvement of rho that counts as progress for `Memory::stall_s`:
/// sonar-noise-sized wobbles of rho are not progress.
pub const PROGRESS_STEP_M: f64 = 0.05;

impl Memory {
    /// The memory after one more control period of `dt`, at the end of
    /// which the robot sees the target at `rho`.
    pub fn next(self, rho: f64, best_rho: &mut f64, dt: f64) -> Memory {
        let stall_s = if rho < *best_rho - PROGRESS_STEP_M {
            *best_rho = rho;
            0.0
        } else {
            self.stall_s + dt
        };
        Memory {
            stall_s,
            rho_gap: (rho - *best_rho).max(0.0),
        }
    }
}

/// A command, and for the statistics which of the controller's behaviours
/// (bit k: the k-th of `behaviours()`) shaped it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    pub u: f64,
    pub omega: f64,
    pub narrowed: u64,
}

pub trait Controller {
    /// The names of the behaviours whose share of steps a run reports.
    fn behaviours(&self) -> Vec<String>;
    fn decide(&mut self, sensed: &Sensed) -> Command;
    /// Forgets everything remembered from an earlier run (called before each
    /// run, so a run depends only on its scenario and seed).
    fn reset(&mut self) {}
}

/// The signals the simulator offers a rule file, by input name.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Signal {
    Left,
    Front,
    Right,
    Alpha,
    Rho,
    Progress,
    Stall,
    RhoGap,
    /// `X_prev`: the controller's own previous decision of its output X.
    PreviousOutput(usize),
    Sensor(usize),
}

/// How long a `_hold` input remembers a near reading: it falls with the
/// reading at once and rises by at most this much per second. A thin
/// obstacle seen in one period and lost in the sonar gaps in the next still
/// counts for a few periods.
pub const HOLD_RISE_M_PER_S: f64 = 0.5;

/// An input's signal, and whether it is the held (`_hold`) version.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Binding {
    signal: Signal,
    held: bool,
}

impl Binding {
    fn plain(signal: Signal) -> Binding {
        Binding {
            signal,
            held: false,
        }
    }
}

/// The sonar signals, the ones a `_hold` input can hold.
fn sonar_signal(name: &str) -> Option<Signal> {
    match name {
        "d_l" => Some(Signal::Left),
        "d_f" => Some(Signal::Front),
        "d_r" => Some(Signal::Right),
        _ => name
            .strip_prefix("d_")
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|n| *n >= 1)
            .map(|n| Signal::Sensor(n - 1)),
    }
}

/// The signal an input name binds to (besides `X_prev` and `_hold`).
fn signal(name: &str) -> Option<Signal> {
    match name {
        "alpha" => Some(Signal::Alpha),
        "rho" => Some(Signal::Rho),
        "e_d" => Some(Signal::Progress),
        "stall_s" => Some(Signal::Stall),
        "rho_gap" => Some(Signal::RhoGap),
        _ => sonar_signal(name),
    }
}

/// The input names the simulator provides.
pub const SIGNALS: &str = "d_l, d_f, d_r (sonar groups, eq. 4), alpha (eq. 2), rho (eq. 1), e_d (eq. 3), d_1 ... d_8 (single sensors), and the memory signals stall_s, rho_gap, X_prev (the previous decision of any output X) and S_hold (a sonar signal S held: it falls at once, rises at most 0.5 m/s)";

/// Why a controller cannot drive the simulated robot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BindError {
    /// An input named after no signal of the simulator.
    NoSignal(String),
    /// `u` or `omega` missing from the outputs.
    NoOutput(String),
}

impl std::fmt::Display for BindError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BindError::NoSignal(name) => write!(
                f,
                "the simulator has no signal `{name}` for the controller's input; it provides {SIGNALS}"
            ),
            BindError::NoOutput(name) => write!(
                f,
                "the controller has no output `{name}`; the simulator drives the robot with outputs `u` (m/s) and `omega` (rad/s)"
            ),
        }
    }
}

impl std::error::Error for BindError {}

/// A compiled rule file bound to the simulator's signals by input name;
/// its outputs must be `u` and `omega`.
#[derive(Debug, Clone)]
pub struct FuzzyController {
    engine: Engine,
    inputs: Vec<Binding>,
    values: Vec<f64>,
    /// Per `_hold` input, its held value (infinite before the first reading).
    held: Vec<f64>,
    /// The last decision of every output (for `X_prev` inputs), and what it
    /// is before the first decision: 0, or the universe's end nearest to 0.
    previous: Vec<f64>,
    initial: Vec<f64>,
    u: usize,
    omega: usize,
}

impl FuzzyController {
    pub fn new(engine: Engine) -> Result<FuzzyController, BindError> {
        let tables = engine.tables();
        let previous_output = |name: &str| {
            let output = name.strip_suffix("_prev")?;
            tables.outputs.iter().position(|o| o.name == output)
        };
        let inputs = tables
            .inputs
            .iter()
            .map(|input| {
                let name = input.name.as_str();
                if let Some(k) = previous_output(name) {
                    return Ok(Binding::plain(Signal::PreviousOutput(k)));
                }
                if let Some(sonar) = name.strip_suffix("_hold").and_then(sonar_signal) {
                    return Ok(Binding {
                        signal: sonar,
                        held: true,
                    });
                }
                signal(name)
                    .map(Binding::plain)
                    .ok_or_else(|| BindError::NoSignal(name.to_string()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let output = |name: &str| {
            tables
                .outputs
                .iter()
                .position(|o| o.name == name)
                .ok_or_else(|| BindError::NoOutput(name.to_string()))
        };
        let (u, omega) = (output("u")?, output("omega")?);
        let initial: Vec<f64> = tables
            .outputs
            .iter()
            .map(|o| crate::engine::clamp(0.0, o.min, o.max))
            .collect();
        Ok(FuzzyController {
            values: vec![0.0; inputs.len()],
            held: vec![f64::INFINITY; inputs.len()],
            previous: initial.clone(),
            initial,
            inputs,
            u,
            omega,
            engine,
        })
    }
}

impl FuzzyController {
    /// The input values of the last decision, by name (for drive logs).
    pub fn last_inputs(&self) -> impl Iterator<Item = (&str, f64)> {
        self.engine
            .tables()
            .inputs
            .iter()
            .map(|i| i.name.as_str())
            .zip(self.values.iter().copied())
    }
}

impl Controller for FuzzyController {
    fn behaviours(&self) -> Vec<String> {
        let tables = self.engine.tables();
        tables
            .priority
            .iter()
            .map(|&b| tables.behaviours[b].name.clone())
            .collect()
    }

    fn decide(&mut self, sensed: &Sensed) -> Command {
        let readings = sensed.readings;
        let rise = HOLD_RISE_M_PER_S * sensed.control_period_s;
        for ((value, binding), held) in self.values.iter_mut().zip(&self.inputs).zip(&mut self.held)
        {
            let reading = match binding.signal {
                Signal::Left => readings.left,
                Signal::Front => readings.front,
                Signal::Right => readings.right,
                Signal::Alpha => sensed.alpha,
                Signal::Rho => sensed.rho,
                Signal::Progress => sensed.e_d,
                Signal::Stall => sensed.memory.stall_s,
                Signal::RhoGap => sensed.memory.rho_gap,
                Signal::PreviousOutput(k) => self.previous[k],
                Signal::Sensor(i) => readings
                    .sensors
                    .get(i)
                    .copied()
                    .unwrap_or(sensed.sonar.range_m),
            };
            *value = if binding.held {
                *held = reading.min(*held + rise);
                *held
            } else {
                reading
            };
        }
        let (u, omega) = match self.engine.decide(&self.values) {
            Ok(decision) => {
                self.previous.copy_from_slice(decision);
                (decision[self.u], decision[self.omega])
            }
            Err(_) => {
                return Command {
                    u: 0.0,
                    omega: 0.0,
                    narrowed: 0,
                };
            } // never NaN here; stop rather than guess
        };
        let narrowed = (0..self.engine.tables().priority.len().min(64))
            .filter(|&k| self.engine.narrowed_any(k))
            .fold(0u64, |bits, k| bits | 1 << k);
        Command { u, omega, narrowed }
    }

    fn reset(&mut self) {
        self.previous.copy_from_slice(&self.initial);
        self.held.fill(f64::INFINITY);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stall_counts_the_time_since_the_target_last_came_5_cm_nearer() {
        let mut best = 3.0;
        let mut memory = Memory::default();
        let mut stalls = Vec::new();
        for rho in [2.99, 2.96, 2.94, 3.2, 3.5, 2.9, 2.8] {
            memory = memory.next(rho, &mut best, 0.5);
            stalls.push(memory.stall_s);
        }
        // 2.94 is the first rho below 3.0 - 0.05; then 2.9 is not below
        // 2.94 - 0.05, 2.8 is.
        assert_eq!(stalls, [0.5, 1.0, 0.0, 0.5, 1.0, 1.5, 0.0]);
        assert_eq!(best, 2.8);
        assert_eq!(memory.rho_gap, 0.0);
        let memory = memory.next(3.3, &mut best, 0.5);
        assert!((memory.rho_gap - 0.5).abs() < 1e-12);
    }
}
