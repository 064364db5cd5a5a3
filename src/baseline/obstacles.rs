//! What the sonars saw, as the baselines use it: each reading made safe
//! (NaN, infinite or out-of-range values read as the maximum range, i.e.
//! nothing seen) and turned into obstacle points in the robot's frame
//! (x forward, y to the left, origin at the body centre).

use crate::sim::controller::Sensed;
use crate::sim::geometry::{Point, heading};

/// Points per sensor spread across its cone: a sonar only says that
/// something is at that range somewhere in the cone, so the baselines assume
/// the whole arc across it is occupied.
pub const POINTS_PER_CONE: usize = 5;

/// One sensor's reading with its geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Echo {
    /// The sensor axis relative to the heading, radians.
    pub axis: f64,
    /// The distance from the sensor (on the body edge) to the echo, m.
    pub range: f64,
    /// False when the sensor read its maximum range: nothing seen.
    pub seen: bool,
}

/// A reading as a usable number: anything but a finite value in
/// [0, max range] reads as the maximum range, so a broken sensor is blind
/// rather than a crash or a phantom wall.
pub fn sane_range(reading: f64, max_range: f64) -> f64 {
    let max_range = if max_range.is_finite() && max_range > 0.0 {
        max_range
    } else {
        0.0
    };
    if reading.is_finite() {
        reading.clamp(0.0, max_range)
    } else {
        max_range
    }
}

/// Every sensor that has both an axis and a reading, as an echo.
pub fn echoes<'a>(sensed: &'a Sensed) -> impl Iterator<Item = Echo> + 'a {
    let max_range = sensed.sonar.range_m;
    sensed
        .sonar
        .angles_deg
        .iter()
        .zip(&sensed.readings.sensors)
        .filter(|(angle, _)| angle.is_finite())
        .map(move |(angle, &reading)| {
            let range = sane_range(reading, max_range);
            Echo {
                axis: angle.to_radians(),
                range,
                seen: range < sane_range(max_range, max_range) - 1e-9,
            }
        })
}

/// The obstacle points of every echo that saw something, written into `out`
/// (cleared first; reused so a control step does not allocate). Between two
/// neighbouring cones (sensors given in angle order) the ring is blind; the
/// gap is filled at the nearer of the two readings when either saw
/// something, so a corner poking into it is not taken for free space.
pub fn obstacle_points(sensed: &Sensed, out: &mut Vec<Point>) {
    out.clear();
    let body = finite_or_zero(sensed.robot.body_radius_m).max(0.0);
    let half_cone = finite_or_zero(sensed.sonar.cone_deg).to_radians().abs() / 2.0;
    let mut previous: Option<Echo> = None;
    for echo in echoes(sensed) {
        if let Some(before) = previous {
            let gap = (echo.axis - half_cone) - (before.axis + half_cone);
            if (before.seen || echo.seen) && gap > 0.0 && gap < std::f64::consts::FRAC_PI_2 {
                let range = before.range.min(echo.range);
                for k in 1..POINTS_PER_CONE - 1 {
                    let angle =
                        before.axis + half_cone + gap * k as f64 / (POINTS_PER_CONE - 1) as f64;
                    out.push(Point::origin() + heading(angle) * (body + range));
                }
            }
        }
        previous = Some(echo);
        if !echo.seen {
            continue;
        }
        let mount = Point::origin() + heading(echo.axis) * body;
        for k in 0..POINTS_PER_CONE {
            let offset = -half_cone + 2.0 * half_cone * k as f64 / (POINTS_PER_CONE - 1) as f64;
            out.push(mount + heading(echo.axis + offset) * echo.range);
        }
    }
}

pub fn finite_or_zero(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broken_readings_read_as_nothing_seen() {
        assert_eq!(sane_range(f64::NAN, 4.0), 4.0);
        assert_eq!(sane_range(f64::INFINITY, 4.0), 4.0);
        assert_eq!(sane_range(-1.0, 4.0), 0.0);
        assert_eq!(sane_range(9.0, 4.0), 4.0);
        assert_eq!(sane_range(1.5, 4.0), 1.5);
        assert_eq!(sane_range(1.5, f64::NAN), 0.0);
    }
}
