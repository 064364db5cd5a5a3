//! One run: sense, decide, drive, until the robot reaches the target, hits
//! something, runs out of time or stops making progress.
//!
//! The controller sees the pose from the (optionally noisy) wheel encoders,
//! as the paper's robot does. A run is `reached` when that estimate is within
//! the tolerance of the target, because that is where a real robot stops;
//! the target error is the true distance, so it includes the odometry drift
//! (as the real robot's 0.05-0.08 m of Table 6 do). Collisions, progress and
//! every metric are judged on the true pose. Each control period is driven in sub-steps no longer than a
//! quarter of the body radius, so no wall is tunnelled through at full speed.

use super::controller::{Controller, Memory, Sensed};
use super::geometry::wrap;
use super::robot::Pose;
use super::scenario::Scenario;
use crate::rng::Noise;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    Reached,
    Collision,
    Timeout,
    Stuck,
}

/// One control step, for traces and plots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Step {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub u: f64,
    pub omega: f64,
    pub d_l: f64,
    pub d_f: f64,
    pub d_r: f64,
    pub rho: f64,
    pub alpha: f64,
    pub clearance: f64,
    /// Bit k set when the k-th behaviour in priority order narrowed a set.
    pub narrowed: u64,
}

/// What one run did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Run {
    pub outcome: Outcome,
    pub distance_m: f64,
    pub time_s: f64,
    /// Mean |theta_i - theta_(i-1)| per control step, degrees (the paper's smoothness).
    pub smoothness_deg: f64,
    pub target_error_m: f64,
    pub u_avg: f64,
    pub min_clearance_m: f64,
    /// Per behaviour (by name), the share of steps in which it narrowed a set.
    pub narrowed_share: Vec<(String, f64)>,
    #[serde(skip)]
    pub steps: Vec<Step>,
}

/// Runs `scenario` once with noise seed `seed`, keeping every step.
pub fn run(scenario: &Scenario, controller: &mut impl Controller, seed: u64) -> Run {
    run_recording(scenario, controller, seed, true)
}

/// Runs `scenario` once; `record` keeps every step in `Run::steps` (for
/// traces and plots), else only the metrics are kept and memory stays flat.
pub fn run_recording(
    scenario: &Scenario,
    controller: &mut impl Controller,
    seed: u64,
    record: bool,
) -> Run {
    let mut rng = Noise::new(seed);
    controller.reset();
    let robot = scenario.robot;
    let dt = scenario.control_period_s;
    let max_steps = (scenario.time_limit_s / dt).ceil() as usize;
    let stuck_steps = (scenario.stuck_time_s / dt).ceil().max(1.0) as usize;
    let mut truth = scenario.start;
    let mut believed = scenario.start;
    let rho_of = |pose: &Pose| (scenario.goal - pose.position).norm();
    let mut previous_rho = rho_of(&believed);
    // The controller's memory of its progress, from the pose it believes
    // (encoders); `best_rho` below is the judge's, on the true pose.
    let mut memory = Memory::default();
    let mut remembered_best_rho = previous_rho;
    let mut command = (0.0, 0.0);
    let behaviours = controller.behaviours();
    let mut narrowed = vec![0usize; behaviours.len()];
    let (mut distance, mut turned, mut u_sum) = (0.0, 0.0, 0.0);
    let mut min_clearance = f64::INFINITY;
    let (mut best_rho, mut best_at) = (rho_of(&truth), 0usize);
    let mut steps = Vec::new();
    let mut outcome = Outcome::Timeout;
    let mut taken = 0;
    for step in 0..max_steps {
        let clearance = scenario.world.clearance(&truth.position, 10.0) - robot.body_radius_m;
        min_clearance = min_clearance.min(clearance);
        if rho_of(&believed) <= scenario.tolerance_m {
            outcome = Outcome::Reached;
            break;
        }
        if step >= best_at.saturating_add(stuck_steps) {
            outcome = Outcome::Stuck;
            break;
        }
        let readings = scenario.sonar.read(
            &scenario.world,
            &truth,
            robot.body_radius_m,
            &scenario.sonar_noise,
            &mut rng,
        );
        let rho = rho_of(&believed);
        let to_goal = scenario.goal - believed.position;
        let alpha = wrap(to_goal.y.atan2(to_goal.x) - believed.theta);
        let progress = if step == 0 { 0.0 } else { rho - previous_rho };
        previous_rho = rho;
        if step > 0 {
            memory = memory.next(rho, &mut remembered_best_rho, dt);
        }
        let decision = controller.decide(&Sensed {
            readings: &readings,
            alpha,
            rho,
            e_d: progress,
            memory,
            sonar: &scenario.sonar,
            robot: &robot,
            control_period_s: dt,
            pose: believed,
            goal: scenario.goal,
        });
        for (k, count) in narrowed.iter_mut().enumerate().take(64) {
            if decision.narrowed & (1 << k) != 0 {
                *count += 1;
            }
        }
        let asked = (decision.u, decision.omega);
        command = robot.feasible(asked, command, dt);
        let (u, omega) = command;
        if record {
            steps.push(Step {
                t: step as f64 * dt,
                x: truth.position.x,
                y: truth.position.y,
                theta: truth.theta,
                u,
                omega,
                d_l: readings.left,
                d_f: readings.front,
                d_r: readings.right,
                rho,
                alpha,
                clearance,
                narrowed: decision.narrowed,
            });
        }
        // Drive the period in short sub-steps, checking for contact after each.
        let substeps = ((u * dt) / (robot.body_radius_m / 4.0)).ceil().max(1.0) as usize;
        let h = dt / substeps as f64;
        let mut hit = false;
        for _ in 0..substeps {
            let next = truth.advanced(u, omega, h);
            // The turn actually made, not a difference of wrapped headings,
            // so a period that turns more than pi is not under-counted.
            turned += (omega * h).abs();
            distance += (next.position - truth.position).norm();
            truth = next;
            if !scenario
                .world
                .clear_of(&truth.position, robot.body_radius_m)
            {
                hit = true;
                break;
            }
        }
        u_sum += u;
        taken = step + 1;
        let (nu, nomega) = if scenario.odometry_noise > 0.0 {
            (
                u * (1.0 + scenario.odometry_noise * rng.normal()),
                omega * (1.0 + scenario.odometry_noise * rng.normal()),
            )
        } else {
            (u, omega)
        };
        believed = believed.advanced(nu, nomega, dt);
        if scenario.odometry_noise == 0.0 {
            believed = truth; // exact encoders: the sub-stepped truth is the reference
        }
        if hit {
            outcome = Outcome::Collision;
            min_clearance = min_clearance
                .min(scenario.world.clearance(&truth.position, 10.0) - robot.body_radius_m);
            break;
        }
        let rho_now = rho_of(&truth);
        if rho_now < best_rho - 0.05 {
            (best_rho, best_at) = (rho_now, step + 1);
        }
    }
    // Arrived during the last period of the time limit.
    if outcome == Outcome::Timeout && rho_of(&believed) <= scenario.tolerance_m {
        outcome = Outcome::Reached;
    }
    let steps_f = taken.max(1) as f64;
    Run {
        outcome,
        distance_m: distance,
        time_s: taken as f64 * dt,
        smoothness_deg: (turned / steps_f).to_degrees(),
        target_error_m: rho_of(&truth),
        u_avg: u_sum / steps_f,
        min_clearance_m: min_clearance,
        narrowed_share: behaviours
            .into_iter()
            .zip(&narrowed)
            .map(|(name, &n)| (name, n as f64 / steps_f))
            .collect(),
        steps,
    }
}
