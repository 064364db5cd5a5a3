//! `boxes`: an open rectangular room with random boxes and round posts,
//! the start near one end and the goal near the other.

use super::canvas::{border, empty, fill_box, fill_disc, snap_point};
use super::{Draft, between, integer_between};
use crate::rng::Noise;
use crate::sim::geometry::{Point, Vector};

/// The thickness of the room's walls.
pub const WALL_M: f64 = 0.1;
/// Body radius 0.2 m plus a margin: the clearance a route must keep.
pub const HALF_WIDTH_M: f64 = 0.3;
/// No obstacle comes nearer than this to the start or the goal.
pub const KEEP_CLEAR_M: f64 = 0.6;

pub fn draft(rng: &mut Noise) -> Draft {
    let (width, height) = (between(rng, 5.0, 9.0), between(rng, 3.5, 7.0));
    let mut grid = empty(width, height);
    border(&mut grid, WALL_M);
    let start = snap_point(Point::new(
        between(rng, 0.6, 1.1),
        between(rng, 0.6, height - 0.6),
    ));
    let goal = snap_point(Point::new(
        between(rng, width - 1.1, width - 0.6),
        between(rng, 0.6, height - 0.6),
    ));
    let count = integer_between(rng, 4, 14);
    let (mut boxes, mut posts) = (0, 0);
    for _ in 0..count {
        let centre = Point::new(between(rng, 0.0, width), between(rng, 0.0, height));
        if rng.uniform() < 0.5 {
            let half = Vector::new(between(rng, 0.1, 0.6), between(rng, 0.1, 0.6));
            // The box's nearest point to each end must leave the end clear.
            let clear = |p: Point| {
                let d = (p - centre).abs() - half;
                Vector::new(d.x.max(0.0), d.y.max(0.0)).norm() >= KEEP_CLEAR_M
            };
            if clear(start) && clear(goal) {
                fill_box(&mut grid, centre - half, centre + half, true);
                boxes += 1;
            }
        } else {
            let radius = between(rng, 0.1, 0.4);
            if (start - centre).norm() - radius >= KEEP_CLEAR_M
                && (goal - centre).norm() - radius >= KEEP_CLEAR_M
            {
                fill_disc(&mut grid, centre, radius);
                posts += 1;
            }
        }
    }
    let towards = (goal - start).y.atan2((goal - start).x);
    Draft {
        grid,
        start,
        heading: towards + (rng.uniform() - 0.5) * 60f64.to_radians(),
        goal,
        half_width_m: HALF_WIDTH_M,
        description: format!(
            "a {width:.2} m x {height:.2} m room with {boxes} box(es) and {posts} post(s)"
        ),
    }
}
