//! Plane geometry for the simulator: segments and circles, ray casts and
//! distances. Points and vectors are nalgebra's.

use nalgebra::{Point2, Vector2};

pub type Point = Point2<f64>;
pub type Vector = Vector2<f64>;

/// A wall segment from `a` to `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub a: Point,
    pub b: Point,
}

/// A round obstacle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    pub center: Point,
    pub radius: f64,
}

/// 2-D cross product (z of the 3-D one).
fn cross(u: &Vector, v: &Vector) -> f64 {
    u.x * v.y - u.y * v.x
}

impl Segment {
    pub fn new(a: Point, b: Point) -> Self {
        Segment { a, b }
    }

    /// The distance along the ray `origin + t * direction` (unit direction)
    /// at which it meets the segment, if it does at t >= 0.
    pub fn ray(&self, origin: &Point, direction: &Vector) -> Option<f64> {
        let edge = self.b - self.a;
        let denominator = cross(direction, &edge);
        let to_a = self.a - origin;
        if denominator.abs() < 1e-15 {
            return None; // parallel (a collinear wall is met at its end by the other walls)
        }
        let t = cross(&to_a, &edge) / denominator;
        let s = cross(&to_a, direction) / denominator;
        (t >= 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
    }

    /// The shortest distance from `p` to the segment.
    pub fn distance(&self, p: &Point) -> f64 {
        let edge = self.b - self.a;
        let length2 = edge.norm_squared();
        let s = if length2 == 0.0 {
            0.0
        } else {
            ((p - self.a).dot(&edge) / length2).clamp(0.0, 1.0)
        };
        (p - (self.a + edge * s)).norm()
    }
}

impl Circle {
    /// The distance along a unit ray at which it enters the circle, if it does at t >= 0.
    /// A ray starting inside meets it at 0.
    pub fn ray(&self, origin: &Point, direction: &Vector) -> Option<f64> {
        let to_center = self.center - origin;
        let along = to_center.dot(direction);
        let off2 = to_center.norm_squared() - along * along;
        let r2 = self.radius * self.radius;
        if to_center.norm_squared() <= r2 {
            return Some(0.0);
        }
        if off2 > r2 || along < 0.0 {
            return None;
        }
        Some(along - (r2 - off2).sqrt())
    }

    /// The distance from `p` to the circle's edge (0 inside).
    pub fn distance(&self, p: &Point) -> f64 {
        ((p - self.center).norm() - self.radius).max(0.0)
    }
}

/// A unit vector at `angle` radians from the x axis.
pub fn heading(angle: f64) -> Vector {
    Vector::new(angle.cos(), angle.sin())
}

/// An angle wrapped into [-pi, pi].
pub fn wrap(angle: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let wrapped = (angle + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI;
    if wrapped == -std::f64::consts::PI && angle > 0.0 {
        std::f64::consts::PI
    } else {
        wrapped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_meet_segments_at_hand_worked_distances() {
        let wall = Segment::new(Point::new(2.0, -1.0), Point::new(2.0, 1.0));
        assert_eq!(wall.ray(&Point::origin(), &heading(0.0)), Some(2.0));
        // 45 degrees up: meets x = 2 at y = 2, beyond the wall's end.
        assert_eq!(
            wall.ray(&Point::origin(), &heading(std::f64::consts::FRAC_PI_4)),
            None
        );
        let t = wall.ray(&Point::origin(), &heading(0.4)).expect("hits");
        assert!((t - 2.0 / 0.4f64.cos()).abs() < 1e-12);
        assert_eq!(
            wall.ray(&Point::origin(), &heading(std::f64::consts::PI)),
            None
        );
    }

    #[test]
    fn rays_meet_circles_at_their_near_side() {
        let post = Circle {
            center: Point::new(3.0, 0.0),
            radius: 0.5,
        };
        assert!((post.ray(&Point::origin(), &heading(0.0)).expect("hits") - 2.5).abs() < 1e-12);
        assert_eq!(post.ray(&Point::origin(), &heading(1.0)), None);
        assert_eq!(post.ray(&Point::new(3.0, 0.1), &heading(0.0)), Some(0.0));
    }

    #[test]
    fn distances_to_segments_and_circles() {
        let wall = Segment::new(Point::new(0.0, 0.0), Point::new(2.0, 0.0));
        assert_eq!(wall.distance(&Point::new(1.0, 0.5)), 0.5);
        assert!((wall.distance(&Point::new(3.0, 1.0)) - 2f64.sqrt()).abs() < 1e-12);
        let post = Circle {
            center: Point::origin(),
            radius: 1.0,
        };
        assert_eq!(post.distance(&Point::new(3.0, 0.0)), 2.0);
    }

    #[test]
    fn angles_wrap_into_minus_pi_pi() {
        assert!(
            (wrap(3.0 * std::f64::consts::PI / 2.0) + std::f64::consts::FRAC_PI_2).abs() < 1e-12
        );
        assert!(
            (wrap(-3.0 * std::f64::consts::PI / 2.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12
        );
        assert_eq!(wrap(std::f64::consts::PI), std::f64::consts::PI);
        assert!((wrap(0.3) - 0.3).abs() < 1e-15);
    }
}
