//! What drives the robot: anything that turns what the robot senses into a
//! command. The fuzzy controller of a rule file is one; the baselines of the
//! comparison are others. All see exactly the same signals.

use super::robot::RobotParams;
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
    /// The sonar layout, for controllers that reason about single sensors.
    pub sonar: &'a SonarParams,
    pub robot: &'a RobotParams,
    pub control_period_s: f64,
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
    Sensor(usize),
}

/// The input names the simulator provides.
pub const SIGNALS: &str = "d_l, d_f, d_r (sonar groups, eq. 4), alpha (eq. 2), rho (eq. 1), e_d (eq. 3), d_1 ... d_8 (single sensors)";

/// A compiled rule file bound to the simulator's signals by input name;
/// its outputs must be `u` and `omega`.
#[derive(Debug, Clone)]
pub struct FuzzyController {
    engine: Engine,
    inputs: Vec<Signal>,
    values: Vec<f64>,
    u: usize,
    omega: usize,
}

impl FuzzyController {
    pub fn new(engine: Engine) -> Result<FuzzyController, String> {
        let tables = engine.tables();
        let inputs = tables
            .inputs
            .iter()
            .map(|input| match input.name.as_str() {
                "d_l" => Ok(Signal::Left),
                "d_f" => Ok(Signal::Front),
                "d_r" => Ok(Signal::Right),
                "alpha" => Ok(Signal::Alpha),
                "rho" => Ok(Signal::Rho),
                "e_d" => Ok(Signal::Progress),
                name => name
                    .strip_prefix("d_")
                    .and_then(|n| n.parse::<usize>().ok())
                    .filter(|n| *n >= 1)
                    .map(|n| Signal::Sensor(n - 1))
                    .ok_or_else(|| format!("the simulator has no signal `{name}` for the controller's input; it provides {SIGNALS}")),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let output = |name: &str| {
            tables
                .outputs
                .iter()
                .position(|o| o.name == name)
                .ok_or_else(|| format!("the controller has no output `{name}`; the simulator drives the robot with outputs `u` (m/s) and `omega` (rad/s)"))
        };
        let (u, omega) = (output("u")?, output("omega")?);
        Ok(FuzzyController {
            values: vec![0.0; inputs.len()],
            inputs,
            u,
            omega,
            engine,
        })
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
        for (value, signal) in self.values.iter_mut().zip(&self.inputs) {
            *value = match signal {
                Signal::Left => readings.left,
                Signal::Front => readings.front,
                Signal::Right => readings.right,
                Signal::Alpha => sensed.alpha,
                Signal::Rho => sensed.rho,
                Signal::Progress => sensed.e_d,
                Signal::Sensor(i) => readings
                    .sensors
                    .get(*i)
                    .copied()
                    .unwrap_or(sensed.sonar.range_m),
            };
        }
        let (u, omega) = match self.engine.decide(&self.values) {
            Ok(decision) => (decision[self.u], decision[self.omega]),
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
}
