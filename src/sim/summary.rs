//! Mean and standard deviation of each metric over the runs of a scenario.

use super::run::{Outcome, Run};
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stat {
    pub mean: f64,
    pub std: f64,
}

impl Stat {
    fn of(values: &[f64]) -> Stat {
        if values.is_empty() {
            return Stat {
                mean: f64::NAN,
                std: f64::NAN,
            };
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let variance = if values.len() > 1 {
            values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
        } else {
            0.0
        };
        Stat {
            mean,
            std: variance.sqrt(),
        }
    }
}

/// One scenario's summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub runs: usize,
    pub success_rate: f64,
    /// e.g. `12 reached, 3 stuck`.
    pub outcomes: String,
    pub distance_m: Stat,
    pub time_s: Stat,
    pub smoothness_deg: Stat,
    pub target_error_m: Stat,
    pub u_avg: Stat,
    pub min_clearance_m: Stat,
}

pub fn summarise(scenario: &str, runs: &[Run]) -> Summary {
    let metric = |f: fn(&Run) -> f64| Stat::of(&runs.iter().map(f).collect::<Vec<_>>());
    Summary {
        scenario: scenario.to_string(),
        runs: runs.len(),
        success_rate: runs
            .iter()
            .filter(|r| r.outcome == Outcome::Reached)
            .count() as f64
            / runs.len().max(1) as f64,
        outcomes: [
            Outcome::Reached,
            Outcome::Collision,
            Outcome::Timeout,
            Outcome::Stuck,
        ]
        .iter()
        .map(|o| (o, runs.iter().filter(|r| r.outcome == *o).count()))
        .filter(|(_, n)| *n > 0)
        .map(|(o, n)| format!("{n} {}", format!("{o:?}").to_lowercase()))
        .collect::<Vec<_>>()
        .join(", "),
        distance_m: metric(|r| r.distance_m),
        time_s: metric(|r| r.time_s),
        smoothness_deg: metric(|r| r.smoothness_deg),
        target_error_m: metric(|r| r.target_error_m),
        u_avg: metric(|r| r.u_avg),
        min_clearance_m: metric(|r| r.min_clearance_m),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sample_standard_deviation() {
        let s = Stat::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(s.mean, 2.5);
        assert!((s.std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(Stat::of(&[7.0]).std, 0.0);
    }
}
