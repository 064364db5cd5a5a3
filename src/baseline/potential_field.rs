//! The artificial potential field (Khatib 1986) on the sonar readings: the
//! classic a user knows, and the paper's example of superposition.
//!
//! Forces in the robot's frame (x forward, y to the left), in units where
//! the full attraction is 1:
//!
//! ```text
//! F_att   = min(1, rho / attraction_saturation_m) (cos alpha, sin alpha)
//! F_rep,i = -eta (1/d_i - 1/d0) / d_i^2 (cos a_i, sin a_i)    for d_i < d0
//! F       = F_att + sum_i F_rep,i
//! ```
//!
//! The attraction is the gradient of a quadratic well near the target
//! (proportional to rho) and of a cone further out (constant magnitude), so
//! the robot slows down as it arrives. Each repulsion is the gradient of
//! Khatib's `eta/2 (1/d - 1/d0)^2`, with d_i sensor i's reading (the distance
//! from the body edge, at least `min_distance_m`) and a_i its axis; readings
//! at or beyond the influence distance d0 push nothing.
//!
//! The force becomes a command with a proportional heading law; the speed
//! follows the forward component, so it drops when the force points aside
//! (turning) or when repulsion cancels attraction (near obstacles), and the
//! turn fades with the force, so a balanced field stops the robot instead of
//! spinning it on the sign of a rounding error:
//!
//! ```text
//! phi   = atan2(F_y, F_x)
//! u     = clamp(speed_gain F_x, 0, u_max)
//! omega = clamp(heading_gain phi min(1, |F| / turn_force), -omega_max, omega_max)
//! ```

use super::obstacles::{echoes, finite_or_zero};
use crate::sim::controller::{Command, Controller, Sensed};

/// The behaviours: bit 0 when a repulsion acted, bit 1 when the attraction did.
pub const BEHAVIOURS: [&str; 2] = ["repulsion", "attraction"];

/// The field's gains; `Default` is what the comparison runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PotentialFieldParams {
    /// eta, m^2 (a force of 1 is the full attraction).
    pub repulsion_gain: f64,
    /// d0, m.
    pub influence_m: f64,
    /// The closest a reading counts as, m, so the repulsion stays finite.
    pub min_distance_m: f64,
    pub attraction_saturation_m: f64,
    /// m/s per unit of forward force.
    pub speed_gain: f64,
    /// rad/s per rad of force direction.
    pub heading_gain: f64,
    /// Below this force the turn fades out.
    pub turn_force: f64,
}

impl Default for PotentialFieldParams {
    fn default() -> Self {
        PotentialFieldParams {
            repulsion_gain: 0.1,
            influence_m: 1.0,
            min_distance_m: 0.05,
            attraction_saturation_m: 0.5,
            speed_gain: 1.3,
            heading_gain: 3.0,
            turn_force: 0.2,
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct PotentialField {
    params: PotentialFieldParams,
}

impl PotentialField {
    pub fn new(params: PotentialFieldParams) -> PotentialField {
        PotentialField { params }
    }

    pub fn params(&self) -> &PotentialFieldParams {
        &self.params
    }

    /// The total force in the robot's frame, and which behaviours acted.
    pub fn force(&self, sensed: &Sensed) -> ((f64, f64), u64) {
        let p = &self.params;
        let alpha = finite_or_zero(sensed.alpha);
        let rho = finite_or_zero(sensed.rho).max(0.0);
        let pull = if p.attraction_saturation_m > 0.0 {
            (rho / p.attraction_saturation_m).min(1.0)
        } else {
            1.0
        };
        let (mut fx, mut fy) = (pull * alpha.cos(), pull * alpha.sin());
        let mut acted = if pull > 0.0 { 1 << 1 } else { 0 };
        for echo in echoes(sensed) {
            let d = echo.range.max(p.min_distance_m);
            let within = d < p.influence_m; // false for NaN
            if !within {
                continue;
            }
            let push = p.repulsion_gain * (1.0 / d - 1.0 / p.influence_m) / (d * d);
            if push.is_finite() && push > 0.0 {
                fx -= push * echo.axis.cos();
                fy -= push * echo.axis.sin();
                acted |= 1;
            }
        }
        ((fx, fy), acted)
    }
}

impl Controller for PotentialField {
    fn behaviours(&self) -> Vec<String> {
        BEHAVIOURS.iter().map(|b| b.to_string()).collect()
    }

    fn decide(&mut self, sensed: &Sensed) -> Command {
        let p = &self.params;
        let ((fx, fy), narrowed) = self.force(sensed);
        let u_max = finite_or_zero(sensed.robot.u_max).max(0.0);
        let omega_max = finite_or_zero(sensed.robot.omega_max).abs();
        let magnitude = fx.hypot(fy);
        let phi = fy.atan2(fx);
        let fade = if p.turn_force > 0.0 {
            (magnitude / p.turn_force).min(1.0)
        } else {
            1.0
        };
        let u = finite_or_zero(p.speed_gain * fx).clamp(0.0, u_max);
        let omega = finite_or_zero(p.heading_gain * phi * fade).clamp(-omega_max, omega_max);
        Command { u, omega, narrowed }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baseline::situation::Situation;

    #[test]
    fn open_space_drives_at_the_target() {
        let s = Situation::new([4.0; 8], 0.3, 5.0);
        let c = PotentialField::default().decide(&s.sensed());
        assert!((c.u - 1.3 * 0.3f64.cos()).abs() < 1e-9, "{c:?}");
        assert!((c.omega - 0.9).abs() < 1e-9, "{c:?}");
        assert_eq!(c.narrowed, 0b10);
    }

    #[test]
    fn a_single_near_wall_turns_it_away() {
        // A wall along the left, read 0.4 m off by sensor 8 (80 deg), further
        // by the sensors nearer the heading; the target straight ahead.
        let s = Situation::new([4.0, 4.0, 4.0, 4.0, 4.0, 0.8, 0.5, 0.4], 0.0, 5.0);
        let c = PotentialField::default().decide(&s.sensed());
        assert!(c.omega < -0.1 && c.u > 0.0, "{c:?}");
        assert_eq!(c.narrowed, 0b11);
    }

    #[test]
    fn a_symmetric_u_balances_attraction_and_repulsion_to_a_standstill() {
        // The target straight ahead behind the U's back wall, the arms at the
        // sides; the readings are symmetric, so F_y = 0. With the back wall
        // at d from the front sensors (axes +-11.43 deg) and the arms far
        // enough to push nothing forward, F_x = 1 - 2 eta (1/d - 1/d0) cos(11.43 deg) / d^2.
        let (eta, d0) = (0.1, 1.0);
        let axis = (160.0f64 / 14.0).to_radians();
        let residual = |d: f64| 1.0 - 2.0 * eta * (1.0 / d - 1.0 / d0) * axis.cos() / (d * d);
        // Bisect for the balance point: the robot stalls there.
        let (mut near, mut far) = (0.1, 0.99);
        for _ in 0..60 {
            let mid = 0.5 * (near + far);
            if residual(mid) < 0.0 {
                near = mid
            } else {
                far = mid
            }
        }
        let d = 0.5 * (near + far);
        let s = Situation::new([1.5, 2.0, 4.0, d, d, 4.0, 2.0, 1.5], 0.0, 3.0);
        let c = PotentialField::default().decide(&s.sensed());
        assert!(c.u < 1e-6 && c.omega.abs() < 1e-9, "{c:?} at d = {d}");
        // A little further out it creeps forward, a little nearer it stops.
        let s = Situation::new([1.5, 2.0, 4.0, d + 0.05, d + 0.05, 4.0, 2.0, 1.5], 0.0, 3.0);
        assert!(PotentialField::default().decide(&s.sensed()).u > 0.0);
    }
}
