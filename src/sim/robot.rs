//! The paper's differential-drive robot: pose, wheel-speed saturation,
//! optional acceleration limits, and exact integration along the arc.
//!
//! The paper gives "R = 0.085 m, the wheel diameter". We read 0.085 m as the
//! wheel RADIUS: a 17 cm wheel is what a 0.265 m wheel base carries, and the
//! radius is what the kinematics use. It only matters for the wheel-speed
//! limit, which we state in m/s at the rim instead (see `RobotParams`).

use super::geometry::{Point, wrap};
use serde::Deserialize;

/// Robot parameters; defaults are the paper's (section 3).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParams {
    pub wheel_radius_m: f64,
    pub wheel_base_m: f64,
    /// Our choice: the paper gives none. A 0.4 m round body, about the size
    /// of a Sputnik-class robot and larger than the wheel base.
    pub body_radius_m: f64,
    pub u_max: f64,
    pub omega_max: f64,
    /// The fastest a wheel rim can move. The paper's limits (u <= 1.3 m/s,
    /// |omega| <= 4.3 rad/s) cannot both hold at full speed on both wheels;
    /// we take 1.3 m/s, the straight-line top speed, as the rim limit too.
    pub wheel_speed_max: f64,
    /// Optional limits on the change of u and omega per second (0 = none).
    pub u_accel_max: f64,
    pub omega_accel_max: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams {
            wheel_radius_m: 0.085,
            wheel_base_m: 0.265,
            body_radius_m: 0.2,
            u_max: 1.3,
            omega_max: 4.3,
            wheel_speed_max: 1.3,
            u_accel_max: 0.0,
            omega_accel_max: 0.0,
        }
    }
}

/// Position and heading.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    pub position: Point,
    pub theta: f64,
}

impl RobotParams {
    /// The command the wheels can carry out: clamped to the u and omega
    /// limits, changed by at most the acceleration limits over `dt`, then
    /// scaled so no rim exceeds `wheel_speed_max` (scaling both wheels keeps
    /// the curvature, so the robot follows the arc it was asked for, slower).
    pub fn feasible(
        &self,
        (u, omega): (f64, f64),
        (u0, omega0): (f64, f64),
        dt: f64,
    ) -> (f64, f64) {
        let mut u = u.clamp(0.0, self.u_max);
        let mut omega = omega.clamp(-self.omega_max, self.omega_max);
        if self.u_accel_max > 0.0 {
            u = u.clamp(u0 - self.u_accel_max * dt, u0 + self.u_accel_max * dt);
        }
        if self.omega_accel_max > 0.0 {
            omega = omega.clamp(
                omega0 - self.omega_accel_max * dt,
                omega0 + self.omega_accel_max * dt,
            );
        }
        let half = 0.5 * self.wheel_base_m * omega;
        let fastest = (u + half.abs()).max((u - half.abs()).abs());
        if fastest > self.wheel_speed_max {
            let scale = self.wheel_speed_max / fastest;
            u *= scale;
            omega *= scale;
        }
        (u, omega)
    }
}

impl Pose {
    /// The pose after driving `u`, `omega` for `dt`, exactly along the arc.
    pub fn advanced(&self, u: f64, omega: f64, dt: f64) -> Pose {
        let theta = self.theta + omega * dt;
        let (dx, dy) = if omega.abs() < 1e-12 {
            (u * dt * self.theta.cos(), u * dt * self.theta.sin())
        } else {
            let r = u / omega;
            (
                r * (theta.sin() - self.theta.sin()),
                -r * (theta.cos() - self.theta.cos()),
            )
        };
        Pose {
            position: Point::new(self.position.x + dx, self.position.y + dy),
            theta: wrap(theta),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_line_and_full_circle_match_closed_forms() {
        let start = Pose {
            position: Point::origin(),
            theta: 0.5,
        };
        let p = start.advanced(1.0, 0.0, 2.0);
        assert!(
            (p.position.x - 2.0 * 0.5f64.cos()).abs() < 1e-12
                && (p.position.y - 2.0 * 0.5f64.sin()).abs() < 1e-12
        );
        // omega = 1 rad/s for 2 pi seconds: back where it started, in 1 or 100 steps.
        let mut q = Pose {
            position: Point::origin(),
            theta: 0.0,
        };
        for _ in 0..100 {
            q = q.advanced(0.5, 1.0, std::f64::consts::TAU / 100.0);
        }
        assert!(
            q.position.coords.norm() < 1e-9 && q.theta.abs() < 1e-9,
            "{q:?}"
        );
        // A quarter circle of radius 0.5 from the origin heading +x ends at (0.5, 0.5).
        let quarter = Pose {
            position: Point::origin(),
            theta: 0.0,
        }
        .advanced(0.5, 1.0, std::f64::consts::FRAC_PI_2);
        assert!(
            (quarter.position.x - 0.5).abs() < 1e-12 && (quarter.position.y - 0.5).abs() < 1e-12
        );
    }

    #[test]
    fn wheel_saturation_keeps_the_curvature() {
        let robot = RobotParams::default();
        let (u, omega) = robot.feasible((1.3, 4.3), (0.0, 0.0), 0.1);
        assert!((u / omega - 1.3 / 4.3).abs() < 1e-12);
        assert!((u + 0.5 * robot.wheel_base_m * omega - 1.3).abs() < 1e-12);
        assert_eq!(robot.feasible((2.0, 0.0), (0.0, 0.0), 0.1), (1.3, 0.0));
        let limited = RobotParams {
            u_accel_max: 1.0,
            ..robot
        };
        assert_eq!(limited.feasible((1.3, 0.0), (0.5, 0.0), 0.1).0, 0.6);
    }
}
