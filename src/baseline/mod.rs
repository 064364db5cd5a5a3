//! The comparison's hand-written baselines: controllers that are not rule
//! files, seeing exactly the `Sensed` the fuzzy controller sees and driving
//! the same robot. MOASM (a reconstruction, see `moasm`) and the artificial
//! potential field (see `potential_field`).
//!
//! They know the simulator's controller interface and geometry and nothing
//! of rule files, the engine or the CLI.

mod arc;
pub mod moasm;
mod obstacles;
pub mod potential_field;

use crate::sim::controller::{Command, Controller, Sensed};
pub use moasm::{Moasm, MoasmParams};
pub use potential_field::{PotentialField, PotentialFieldParams};

/// The names a user selects a baseline by (e.g. `--controller moasm`).
pub const NAMES: [&str; 2] = ["moasm", "potential-field"];

/// A baseline controller, chosen by name.
#[derive(Debug, Clone)]
pub enum Baseline {
    /// Boxed: it carries its candidate grid and buffers.
    Moasm(Box<Moasm>),
    PotentialField(PotentialField),
}

impl Baseline {
    /// The baseline called `name` (one of `NAMES`) with its default constants.
    pub fn by_name(name: &str) -> Option<Baseline> {
        match name {
            "moasm" => Some(Baseline::Moasm(Box::default())),
            "potential-field" => Some(Baseline::PotentialField(PotentialField::default())),
            _ => None,
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Baseline::Moasm(_) => NAMES[0],
            Baseline::PotentialField(_) => NAMES[1],
        }
    }
}

impl Controller for Baseline {
    fn behaviours(&self) -> Vec<String> {
        match self {
            Baseline::Moasm(c) => c.behaviours(),
            Baseline::PotentialField(c) => c.behaviours(),
        }
    }

    fn decide(&mut self, sensed: &Sensed) -> Command {
        match self {
            Baseline::Moasm(c) => c.decide(sensed),
            Baseline::PotentialField(c) => c.decide(sensed),
        }
    }
}

/// Hand-made situations for the baselines' unit tests.
#[cfg(test)]
pub(crate) mod situation {
    use crate::sim::controller::Sensed;
    use crate::sim::robot::RobotParams;
    use crate::sim::sonar::{Readings, SonarParams};

    /// What a controller needs to be asked: sensors 1 (right) to 8 (left).
    pub struct Situation {
        pub readings: Readings,
        pub sonar: SonarParams,
        pub robot: RobotParams,
        pub alpha: f64,
        pub rho: f64,
    }

    impl Situation {
        pub fn new(sensors: [f64; 8], alpha: f64, rho: f64) -> Situation {
            let min = |r: std::ops::Range<usize>| sensors[r].iter().copied().fold(4.0, f64::min);
            Situation {
                readings: Readings {
                    sensors: sensors.to_vec(),
                    right: min(0..3),
                    front: min(3..5),
                    left: min(5..8),
                },
                sonar: SonarParams::default(),
                robot: RobotParams::default(),
                alpha,
                rho,
            }
        }

        pub fn sensed(&self) -> Sensed<'_> {
            Sensed {
                readings: &self.readings,
                alpha: self.alpha,
                rho: self.rho,
                e_d: 0.0,
                memory: Default::default(),
                sonar: &self.sonar,
                robot: &self.robot,
                control_period_s: 0.1,
                pose: Default::default(),
                goal: Default::default(),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::situation::Situation;
    use super::*;

    #[test]
    fn baselines_are_found_by_their_names_only() {
        for name in NAMES {
            assert_eq!(Baseline::by_name(name).map(|b| b.name()), Some(name));
        }
        assert!(Baseline::by_name("bbfm").is_none());
    }

    #[test]
    fn broken_inputs_give_a_finite_command() {
        let mut s = Situation::new(
            [f64::NAN, -1.0, f64::INFINITY, 0.0, 1.0, 2.0, 3.0, 4.0],
            f64::NAN,
            f64::NAN,
        );
        for name in NAMES {
            let mut baseline = Baseline::by_name(name).expect("known");
            let c = baseline.decide(&s.sensed());
            assert!(c.u.is_finite() && c.omega.is_finite(), "{name}: {c:?}");
        }
        s.robot.u_max = f64::NAN;
        s.robot.omega_max = f64::INFINITY;
        s.sonar.range_m = f64::NAN;
        s.sonar.angles_deg[2] = f64::NAN;
        for name in NAMES {
            let c = Baseline::by_name(name).expect("known").decide(&s.sensed());
            assert!(c.u.is_finite() && c.omega.is_finite(), "{name}: {c:?}");
        }
    }
}
