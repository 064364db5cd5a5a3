//! How far the robot can drive along a circular arc before its body touches
//! an obstacle point: the geometry behind MOASM's obstacle avoidance, from
//! the instantaneous centre of curvature (ICC).
//!
//! Robot frame: the body centre at the origin heading +x. An arc of signed
//! curvature `k = omega / u` (> 0 turns left) has its ICC at (0, 1/k). A
//! point p at distance D from the ICC touches the body (radius R) when the
//! centre, on the circle of radius r = |1/k| about the ICC, comes within R
//! of p; by the law of cosines that is where the angle beta between the
//! centre and p, seen from the ICC, satisfies
//!
//! ```text
//! cos(beta) >= (r^2 + D^2 - R^2) / (2 r D)
//! ```
//!
//! The free length is r times the angle swept until the first such beta.
//! A straight arc (k = 0) meets p at x_p - sqrt(R^2 - y_p^2) when |y_p| < R.

use crate::sim::geometry::Point;
use std::f64::consts::{PI, TAU};

/// Arcs are judged up to a quarter circle: beyond it the robot drives
/// sideways or back, where the forward-looking sonars never saw, and an arc
/// that curls up short of an obstacle is not a way past it. A free arc's
/// length is its length up to this sweep, so a tight curl counts as short.
pub const MAX_SWEEP: f64 = PI / 2.0;

/// The free length along the arc of curvature `k` before the body of radius
/// `radius` touches `p`, at most the arc's length up to `MAX_SWEEP`
/// (`f64::INFINITY` for a straight line that never touches it).
/// A point already within `radius` counts with the radius shrunk to just
/// under its distance: moving towards it is blocked at once, moving away is
/// free, so a robot brushing an inflated margin can still leave it.
pub fn free_length_to(k: f64, p: Point, radius: f64) -> f64 {
    let distance = p.coords.norm();
    let radius = radius.min(distance - 1e-6).max(0.0);
    if !k.is_finite() || !distance.is_finite() {
        return if k.is_finite() { f64::INFINITY } else { 0.0 };
    }
    // Mirror right turns onto left ones.
    let (k, y) = if k < 0.0 { (-k, -p.y) } else { (k, p.y) };
    if k < 1e-9 {
        return straight(p.x, y, radius);
    }
    let r = 1.0 / k;
    let (qx, qy) = (p.x, y - r); // p seen from the ICC at (0, r)
    let d = qx.hypot(qy);
    if d < 1e-12 {
        return if r <= radius { 0.0 } else { r * MAX_SWEEP };
    }
    let cos_limit = (r * r + d * d - radius * radius) / (2.0 * r * d);
    let reach = r * MAX_SWEEP;
    if cos_limit > 1.0 {
        return reach; // the swept band (r - R, r + R) misses p
    }
    let half_window = cos_limit.max(-1.0).acos();
    let gamma = qy.atan2(qx);
    let start = -PI / 2.0; // the centre seen from the ICC at the start
    // Counter-clockwise angle from the start to the first contact angle.
    let sweep = (gamma - half_window - start).rem_euclid(TAU);
    r * sweep.min(MAX_SWEEP)
}

fn straight(x: f64, y: f64, radius: f64) -> f64 {
    if y.abs() >= radius {
        return f64::INFINITY;
    }
    let contact = x - (radius * radius - y * y).sqrt();
    if contact >= 0.0 {
        contact
    } else {
        f64::INFINITY
    }
}

/// The free length of the arc of curvature `k` among all `points`.
pub fn free_length(k: f64, points: &[Point], radius: f64) -> f64 {
    points
        .iter()
        .map(|p| free_length_to(k, *p, radius))
        .fold(f64::INFINITY, f64::min)
}

/// The free length of the straight line at `turn` radians from the heading,
/// as a robot turning on the spot by `turn` would face it.
pub fn free_length_turned(turn: f64, points: &[Point], radius: f64) -> f64 {
    let (sin, cos) = turn.sin_cos();
    points
        .iter()
        .map(|p| {
            let turned = Point::new(cos * p.x + sin * p.y, -sin * p.x + cos * p.y);
            free_length_to(0.0, turned, radius)
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_ahead_a_point_is_met_at_its_distance_less_the_radius() {
        let free = free_length_to(0.0, Point::new(2.0, 0.0), 0.25);
        assert!((free - 1.75).abs() < 1e-12);
        assert_eq!(
            free_length_to(0.0, Point::new(2.0, 0.3), 0.25),
            f64::INFINITY
        );
        assert_eq!(
            free_length_to(0.0, Point::new(-2.0, 0.0), 0.25),
            f64::INFINITY
        );
    }

    #[test]
    fn a_left_arc_meets_a_point_on_its_circle_after_the_hand_worked_sweep() {
        // Radius 1 about (0, 1); the point (1, 1) is a quarter circle away,
        // contact R = 0.1 earlier, an angle of 2 asin(0.05) before.
        let free = free_length_to(1.0, Point::new(1.0, 1.0), 0.1);
        let expected = PI / 2.0 - 2.0 * (0.05f64).asin();
        assert!((free - expected).abs() < 1e-9, "{free} vs {expected}");
        // Mirrored: the right arc meets the mirrored point the same way.
        let mirrored = free_length_to(-1.0, Point::new(1.0, -1.0), 0.1);
        assert!((mirrored - expected).abs() < 1e-9);
        // The right arc never meets the point on the left: free for its quarter circle.
        assert_eq!(free_length_to(-1.0, Point::new(1.0, 1.0), 0.1), PI / 2.0);
    }

    #[test]
    fn a_point_inside_the_margin_blocks_moving_towards_it_only() {
        let near = Point::new(0.22, 0.0);
        assert!(free_length_to(0.0, near, 0.25) < 1e-5);
        assert_eq!(
            free_length_to(0.0, Point::new(-0.22, 0.0), 0.25),
            f64::INFINITY
        );
        assert_eq!(free_length_to(f64::NAN, near, 0.25), 0.0);
    }
}
