//! MOASM, multiple objective action selection (Pirjanian 2000, the paper's
//! [17]), as the paper runs it: three behaviours, each an objective function
//! over the discretised (u, omega) space, fused by lexicographic selection.
//!
//! THIS IS A RECONSTRUCTION. The paper says only that its objective functions
//! "are defined as in the origin [17]" and that obstacle avoidance is built on
//! the instantaneous centre of curvature (ICC); the functions themselves are
//! not public here. What follows is our reading of that description.
//!
//! # Candidates
//! The paper's controller grids (u in [0, u_max], omega in [-omega_max,
//! omega_max], step 0.01, from `sensed.robot`) sampled every 0.05 (a
//! multiple of 0.01, so every command is on the paper's grid) to keep a step
//! to a few hundred microseconds, and only the commands the wheels can carry
//! out: `u + L/2 |omega| <= wheel_speed_max`.
//!
//! # Avoid obstacles (`avoid_obstacles`)
//! Every sonar reading below the maximum range is an arc of obstacle points
//! across its cone at the measured range (see `obstacles`). For the arc of
//! curvature `k = omega / u`, `F(k)` is the length the body, inflated by
//! `margin_m`, can drive along it before touching one (see `arc`). Stopping takes one control
//! period `T` plus braking at the robot's deceleration limit `a` (none when
//! it has no limit). An arc that cannot stop before its obstacle is blocked;
//! the others are graded by the free length left after stopping and after
//! `look_ahead_s` more of driving, against a reference that shrinks near the
//! target (free road beyond it is worth nothing):
//!
//! ```text
//! s_stop(u)   = u T + u^2 / (2 a)
//! F_ref       = max(min(free_reference_m, rho + margin_m), margin_m)
//! mu_OA(u, w) = -1                                        if F(w/u) <= s_stop(u)
//!             = clamp((F(w/u) - s_stop(u) - u look_ahead_s) / F_ref, 0, 1)  otherwise
//! ```
//!
//! Turning on the spot (u = 0) is never blocked (a round body sweeps nothing
//! new); it is graded by the free straight line it turns to, `F` of the
//! line at heading `omega heading_periods T` (the horizon of the target
//! heading below), so turning away from a wall scores by the room it faces
//! and standing still by the room ahead. An arc's free length is
//! at most its length up to a quarter circle (see `arc::MAX_SWEEP`), so an
//! arc that curls up short of an obstacle is not taken for a way past it.
//! `F` is tabulated at curvatures `tan(psi) / 1 m` for psi evenly
//! spaced in (-90, 90) degrees and read as the smaller of the two
//! neighbours, so the table errs towards blocked.
//!
//! # Maintain target heading (`target_heading`)
//! The heading after `heading_periods` control periods should point at the
//! target (alpha, eq. 2):
//!
//! ```text
//! mu_TH(u, w) = 1 - |wrap(alpha - w heading_periods T)| / pi
//! ```
//!
//! # Move fast forward (`move_fast`)
//! As fast as the robot may go, but slow enough near the target to stop on
//! it (`arrival_time_s` to cover the remaining distance rho):
//!
//! ```text
//! u_pref   = min(u_max, rho / arrival_time_s)
//! mu_MF(u) = 1 - |u - u_pref| / u_max
//! ```
//!
//! # Selection
//! Lexicographic with a tolerance, in the order above (Pirjanian's
//! satisficing): `Y_0` = all candidates, `Y_i = {a in Y_(i-1) : mu_i(a) >=
//! max over Y_(i-1) of mu_i - tol_i}` with tolerances `avoid_tolerance` and
//! `heading_tolerance`, then the largest mu_MF, ties to the smallest |omega|.
//! As `avoid_tolerance` < 1, a blocked command survives only when every
//! command is blocked, which cannot happen: turning on the spot never is.
//! Bit k of `narrowed` says the k-th behaviour discarded candidates.

use super::arc::{free_length, free_length_turned};
use super::obstacles::{finite_or_zero, obstacle_points};
use crate::sim::controller::{Command, Controller, Sensed};
use crate::sim::geometry::{Point, wrap};
use crate::sim::robot::RobotParams;
use std::f64::consts::{FRAC_PI_2, PI};

/// The behaviours, in priority order.
pub const BEHAVIOURS: [&str; 3] = ["avoid_obstacles", "target_heading", "move_fast"];

/// The reconstruction's constants; `Default` is what the comparison runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MoasmParams {
    /// Candidate spacing in u, m/s, and omega, rad/s.
    pub u_step: f64,
    pub omega_step: f64,
    /// Added to the body radius around every obstacle point, m.
    pub margin_m: f64,
    /// The free arc that scores 1, m, and the driving time it must allow for, s.
    pub free_reference_m: f64,
    pub look_ahead_s: f64,
    pub avoid_tolerance: f64,
    /// Control periods ahead at which the heading is judged.
    pub heading_periods: f64,
    pub heading_tolerance: f64,
    pub arrival_time_s: f64,
    /// Curvatures in the free-length table.
    pub curvature_samples: usize,
}

impl Default for MoasmParams {
    fn default() -> Self {
        MoasmParams {
            u_step: 0.05,
            omega_step: 0.05,
            margin_m: 0.05,
            free_reference_m: 1.5,
            look_ahead_s: 0.5,
            avoid_tolerance: 0.3,
            heading_periods: 3.0,
            heading_tolerance: 0.03,
            arrival_time_s: 0.4,
            curvature_samples: 121,
        }
    }
}

/// One command of the grid, with where its curvature falls in the table.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Candidate {
    u: f64,
    omega: f64,
    below: usize,
    above: usize,
}

/// The MOASM controller. It keeps its grid and buffers between steps so a
/// step does not allocate; the grid is rebuilt when the robot changes.
#[derive(Debug, Clone)]
pub struct Moasm {
    params: MoasmParams,
    grid_for: Option<RobotParams>,
    candidates: Vec<Candidate>,
    curvatures: Vec<f64>,
    free: Vec<f64>,
    /// Per candidate turning on the spot, the free straight line it turns to.
    spin_free: Vec<f64>,
    points: Vec<Point>,
    score: Vec<f64>,
    alive: Vec<bool>,
}

impl Default for Moasm {
    fn default() -> Self {
        Moasm::new(MoasmParams::default())
    }
}

/// At most this many candidates per axis, whatever the robot file says.
const MAX_PER_AXIS: f64 = 2000.0;

impl Moasm {
    pub fn new(params: MoasmParams) -> Moasm {
        Moasm {
            params,
            grid_for: None,
            candidates: Vec::new(),
            curvatures: Vec::new(),
            free: Vec::new(),
            spin_free: Vec::new(),
            points: Vec::new(),
            score: Vec::new(),
            alive: Vec::new(),
        }
    }

    pub fn params(&self) -> &MoasmParams {
        &self.params
    }

    fn build_grid(&mut self, robot: &RobotParams) {
        let samples = self.params.curvature_samples.clamp(3, 10_000);
        let step_psi = PI / (samples - 1) as f64;
        // The ends (+-90 degrees) are turning on the spot, handled apart.
        self.curvatures = (0..samples)
            .map(|n| (-FRAC_PI_2 + step_psi * n as f64).tan())
            .collect();
        self.free = vec![f64::INFINITY; samples];
        let steps = |max: f64, step: f64| {
            let step = if step.is_finite() && step > 0.0 {
                step
            } else {
                0.05
            };
            let count = (finite_or_zero(max).max(0.0) / step + 1e-9).floor();
            (count.min(MAX_PER_AXIS) as i64, step)
        };
        let (nu, du) = steps(robot.u_max, self.params.u_step);
        let (nw, dw) = steps(robot.omega_max, self.params.omega_step);
        let half_base = 0.5 * finite_or_zero(robot.wheel_base_m).abs();
        let rim = robot.wheel_speed_max;
        self.candidates.clear();
        for i in 0..=nu {
            for j in -nw..=nw {
                let (u, omega) = (i as f64 * du, j as f64 * dw);
                let carried_out =
                    !(rim.is_finite() && rim > 0.0) || u + half_base * omega.abs() <= rim + 1e-9;
                if !carried_out && (i, j) != (0, 0) {
                    continue;
                }
                let position = if u > 0.0 {
                    (omega.atan2(u) + FRAC_PI_2) / step_psi
                } else {
                    0.0 // turning on the spot is graded apart
                };
                let below = (position.floor().max(0.0) as usize).min(samples - 1);
                let above = (position.ceil().max(0.0) as usize).min(samples - 1);
                self.candidates.push(Candidate {
                    u,
                    omega,
                    below,
                    above,
                });
            }
        }
        self.score = vec![0.0; self.candidates.len()];
        self.spin_free = vec![0.0; self.candidates.len()];
        self.alive = vec![true; self.candidates.len()];
        self.grid_for = Some(*robot);
    }

    /// Keeps the alive candidates whose score is within `tolerance` of the
    /// best; returns whether any was discarded. Never empties the set.
    fn keep_best(&mut self, tolerance: f64) -> bool {
        let best = self
            .score
            .iter()
            .zip(&self.alive)
            .filter(|(_, alive)| **alive)
            .map(|(s, _)| *s)
            .fold(f64::NEG_INFINITY, f64::max);
        if !best.is_finite() {
            return false;
        }
        let mut discarded = false;
        for (alive, score) in self.alive.iter_mut().zip(&self.score) {
            let near_best = *score >= best - tolerance; // false for NaN
            if *alive && !near_best {
                *alive = false;
                discarded = true;
            }
        }
        discarded
    }
}

impl Controller for Moasm {
    fn behaviours(&self) -> Vec<String> {
        BEHAVIOURS.iter().map(|b| b.to_string()).collect()
    }

    fn decide(&mut self, sensed: &Sensed) -> Command {
        if self.grid_for.as_ref() != Some(sensed.robot) {
            self.build_grid(sensed.robot);
        }
        let p = self.params;
        let period = if sensed.control_period_s.is_finite() && sensed.control_period_s > 0.0 {
            sensed.control_period_s
        } else {
            0.1
        };
        let alpha = finite_or_zero(sensed.alpha);
        let rho = finite_or_zero(sensed.rho).max(0.0);
        let robot = sensed.robot;

        // Avoid obstacles: the free length of every tabulated curvature.
        let mut points = std::mem::take(&mut self.points);
        obstacle_points(sensed, &mut points);
        let radius = finite_or_zero(robot.body_radius_m).max(0.0) + p.margin_m;
        let last = self.free.len() - 1;
        for n in 1..last {
            self.free[n] = free_length(self.curvatures[n], &points, radius);
        }
        for (free, c) in self.spin_free.iter_mut().zip(&self.candidates) {
            *free = if c.u > 0.0 {
                0.0
            } else {
                free_length_turned(c.omega * p.heading_periods * period, &points, radius)
            };
        }
        self.points = points;
        let decel = finite_or_zero(robot.u_accel_max);
        let reference = p
            .free_reference_m
            .min(rho + p.margin_m)
            .max(p.margin_m.max(1e-3));
        for ((score, c), spin) in self
            .score
            .iter_mut()
            .zip(&self.candidates)
            .zip(&self.spin_free)
        {
            let free = if c.u > 0.0 {
                self.free[c.below].min(self.free[c.above])
            } else {
                *spin
            };
            let brake = if decel > 0.0 {
                c.u * c.u / (2.0 * decel)
            } else {
                0.0
            };
            let stop = c.u * period + brake;
            *score = if c.u > 0.0 && free <= stop {
                -1.0
            } else {
                ((free - stop - c.u * p.look_ahead_s) / reference).clamp(0.0, 1.0)
            };
        }
        self.alive.iter_mut().for_each(|a| *a = true);
        let mut narrowed = 0u64;
        if self.keep_best(p.avoid_tolerance) {
            narrowed |= 1;
        }

        // Maintain target heading.
        let horizon = p.heading_periods * period;
        for (score, c) in self.score.iter_mut().zip(&self.candidates) {
            *score = 1.0 - wrap(alpha - c.omega * horizon).abs() / PI;
        }
        if self.keep_best(p.heading_tolerance) {
            narrowed |= 1 << 1;
        }

        // Move fast forward, then the smallest turn among equals.
        let u_max = finite_or_zero(robot.u_max).max(0.0);
        let u_pref = if p.arrival_time_s > 0.0 {
            u_max.min(rho / p.arrival_time_s)
        } else {
            u_max
        };
        let mut chosen: Option<(usize, f64)> = None;
        let mut alive_count = 0usize;
        for (index, c) in self.candidates.iter().enumerate() {
            if !self.alive[index] {
                continue;
            }
            alive_count += 1;
            let score = 1.0 - (c.u - u_pref).abs() / u_max.max(1e-9);
            let better = match chosen {
                None => true,
                Some((best, best_score)) => {
                    score > best_score + 1e-12
                        || (score >= best_score - 1e-12
                            && c.omega.abs() < self.candidates[best].omega.abs())
                }
            };
            if better {
                chosen = Some((index, score));
            }
        }
        if alive_count > 1 {
            narrowed |= 1 << 2;
        }
        match chosen {
            Some((index, _)) => Command {
                u: self.candidates[index].u,
                omega: self.candidates[index].omega,
                narrowed,
            },
            None => Command {
                u: 0.0,
                omega: 0.0,
                narrowed,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baseline::situation::Situation;

    #[test]
    fn open_space_with_the_target_ahead_goes_straight_at_full_speed() {
        let s = Situation::new([4.0; 8], 0.0, 5.0);
        let c = Moasm::default().decide(&s.sensed());
        assert_eq!((c.u, c.omega), (1.3, 0.0));
        assert_eq!(c.narrowed & 1, 0, "nothing to avoid: {c:?}");
    }

    #[test]
    fn a_wall_ahead_left_turns_it_right_onto_the_free_arc() {
        // Sensors 5-8 (front-left to left) see a wall 0.5 m off; the right is free.
        let s = Situation::new([4.0, 4.0, 4.0, 4.0, 0.5, 0.5, 0.5, 0.5], 0.0, 5.0);
        let c = Moasm::default().decide(&s.sensed());
        assert!(c.omega < 0.0 && c.u > 0.0, "{c:?}");
        assert_ne!(c.narrowed & 1, 0);
        // Mirrored: turns left.
        let s = Situation::new([0.5, 0.5, 0.5, 0.5, 4.0, 4.0, 4.0, 4.0], 0.0, 5.0);
        let c = Moasm::default().decide(&s.sensed());
        assert!(c.omega > 0.0 && c.u > 0.0, "{c:?}");
    }

    #[test]
    fn it_slows_down_to_stop_on_the_target() {
        let s = Situation::new([4.0; 8], 0.0, 0.1);
        let c = Moasm::default().decide(&s.sensed());
        assert!((c.u - 0.25).abs() < 1e-9 && c.omega == 0.0, "{c:?}");
    }
}
