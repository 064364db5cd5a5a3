//! The score of a controller on a set of worlds (lower is better): the mean,
//! over every run of every world, of
//!
//! ```text
//! cost = 100                                   if the run collides
//!      | 10 + 10 min(1, rho_end / rho_start)   if it times out or gets stuck
//!      | 0                                     if it reaches the target
//!      + time_s / time_limit_s + min(1, smoothness_deg / 90)
//! ```
//!
//! so a collision costs more than any failure to arrive, a failure more than
//! any arrival (at most 2), and among arrivals a faster, smoother one is
//! better. rho is the true distance to the target at the start and the end.

use crate::sim::run::{Outcome, Run};
use crate::sim::scenario::Scenario;

pub const COLLISION_COST: f64 = 100.0;
pub const NOT_REACHED_COST: f64 = 10.0;

/// The cost of one run in `scenario`.
pub fn run_cost(scenario: &Scenario, run: &Run) -> f64 {
    let start = (scenario.goal - scenario.start.position).norm().max(1e-9);
    let outcome = match run.outcome {
        Outcome::Collision => COLLISION_COST,
        Outcome::Timeout | Outcome::Stuck => {
            NOT_REACHED_COST + NOT_REACHED_COST * (run.target_error_m / start).min(1.0)
        }
        Outcome::Reached => 0.0,
    };
    outcome + run.time_s / scenario.time_limit_s + (run.smoothness_deg / 90.0).min(1.0)
}

/// The runs of one controller in one world: their summed cost and outcomes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tally {
    pub runs: usize,
    pub cost: f64,
    pub reached: usize,
    pub collision: usize,
    pub timeout: usize,
    pub stuck: usize,
}

impl Tally {
    pub fn add(&mut self, scenario: &Scenario, run: &Run) {
        self.runs += 1;
        self.cost += run_cost(scenario, run);
        match run.outcome {
            Outcome::Reached => self.reached += 1,
            Outcome::Collision => self.collision += 1,
            Outcome::Timeout => self.timeout += 1,
            Outcome::Stuck => self.stuck += 1,
        }
    }

    /// The tallies of several worlds, added in the order given.
    pub fn sum<'a>(tallies: impl IntoIterator<Item = &'a Tally>) -> Tally {
        tallies.into_iter().fold(Tally::default(), |a, b| Tally {
            runs: a.runs + b.runs,
            cost: a.cost + b.cost,
            reached: a.reached + b.reached,
            collision: a.collision + b.collision,
            timeout: a.timeout + b.timeout,
            stuck: a.stuck + b.stuck,
        })
    }

    /// The score: the mean cost per run.
    pub fn score(&self) -> f64 {
        self.cost / self.runs.max(1) as f64
    }
}
