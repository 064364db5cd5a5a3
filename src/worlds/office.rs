//! `office`: a straight corridor (1.0-2.0 m wide) through a building with a
//! row of rooms on each side, every room with a door (0.8-1.1 m) onto the
//! corridor and some with a door to the next room; the start and the goal are
//! in different rooms.

use super::canvas::{border, empty, fill_box, snap_point};
use super::{Draft, between, integer_between};
use crate::rng::Noise;
use crate::sim::geometry::Point;

/// The thickness of every wall.
pub const WALL_M: f64 = 0.1;
/// Body radius 0.2 m plus a margin: the clearance a route must keep.
pub const HALF_WIDTH_M: f64 = 0.3;
/// The narrowest room along the corridor.
pub const ROOM_MIN_M: f64 = 2.0;

/// A room's inside: (min, max) corners.
type Room = (Point, Point);

/// Splits [from, to] into `n` pieces at least `min` long, at random.
fn split(rng: &mut Noise, from: f64, to: f64, n: usize, min: f64) -> Vec<f64> {
    let slack = (to - from - n as f64 * min).max(0.0);
    let mut cuts: Vec<f64> = (0..n - 1).map(|_| rng.uniform() * slack).collect();
    cuts.sort_by(f64::total_cmp);
    let mut edges = vec![from];
    edges.extend(
        cuts.iter()
            .enumerate()
            .map(|(i, c)| from + (i + 1) as f64 * min + c),
    );
    edges.push(to);
    edges
}

pub fn draft(rng: &mut Noise) -> Draft {
    let rooms_per_side = integer_between(rng, 2, 4) as usize;
    let width = rooms_per_side as f64 * between(rng, ROOM_MIN_M + 0.3, 4.0) + 2.0 * WALL_M;
    let corridor = between(rng, 1.0, 2.0);
    let (below, above) = (between(rng, 2.2, 4.0), between(rng, 2.2, 4.0));
    let height = below + corridor + above + 4.0 * WALL_M;
    let mut grid = empty(width, height);
    border(&mut grid, WALL_M);
    // The corridor's walls run the whole width.
    let corridor_low = WALL_M + below + WALL_M; // its floor, above the lower wall
    let corridor_high = corridor_low + corridor;
    fill_box(
        &mut grid,
        Point::new(0.0, corridor_low - WALL_M),
        Point::new(width, corridor_low),
        true,
    );
    fill_box(
        &mut grid,
        Point::new(0.0, corridor_high),
        Point::new(width, corridor_high + WALL_M),
        true,
    );
    let mut rooms: Vec<Room> = Vec::new();
    let mut doors = 0;
    for (low, high, wall_low, wall_high) in [
        (
            WALL_M,
            corridor_low - WALL_M,
            corridor_low - WALL_M,
            corridor_low,
        ),
        (
            corridor_high + WALL_M,
            height - WALL_M,
            corridor_high,
            corridor_high + WALL_M,
        ),
    ] {
        let edges = split(rng, WALL_M, width - WALL_M, rooms_per_side, ROOM_MIN_M);
        for (i, pair) in edges.windows(2).enumerate() {
            let (x0, x1) = (pair[0], pair[1]);
            // The partition on the room's right, but for the last room (the border).
            let right = if i + 1 < rooms_per_side {
                x1 - WALL_M
            } else {
                x1
            };
            if i + 1 < rooms_per_side {
                fill_box(
                    &mut grid,
                    Point::new(right, low),
                    Point::new(x1, high),
                    true,
                );
            }
            let door = between(rng, 0.8, 1.1);
            let centre = between(rng, x0 + 0.3 + door / 2.0, right - 0.3 - door / 2.0);
            fill_box(
                &mut grid,
                Point::new(centre - door / 2.0, wall_low),
                Point::new(centre + door / 2.0, wall_high),
                false,
            );
            doors += 1;
            if i + 1 < rooms_per_side && rng.uniform() < 0.3 {
                let door = between(rng, 0.8, 1.0);
                let centre = between(rng, low + 0.3 + door / 2.0, high - 0.3 - door / 2.0);
                fill_box(
                    &mut grid,
                    Point::new(right, centre - door / 2.0),
                    Point::new(x1, centre + door / 2.0),
                    false,
                );
                doors += 1;
            }
            rooms.push((Point::new(x0, low), Point::new(right, high)));
        }
    }
    let from = integer_between(rng, 0, rooms.len() as u64 - 1) as usize;
    let to = (from + 1 + integer_between(rng, 0, rooms.len() as u64 - 2) as usize) % rooms.len();
    let mut inside = |(lo, hi): Room| {
        let m = 0.45;
        snap_point(Point::new(
            between(rng, lo.x + m, hi.x - m),
            between(rng, lo.y + m, hi.y - m),
        ))
    };
    let (start, goal) = (inside(rooms[from]), inside(rooms[to]));
    Draft {
        grid,
        start,
        heading: between(rng, -std::f64::consts::PI, std::f64::consts::PI),
        goal,
        half_width_m: HALF_WIDTH_M,
        description: format!(
            "{} rooms, a corridor {corridor:.2} m wide, {doors} door(s), from room {} to room {}",
            rooms.len(),
            from + 1,
            to + 1
        ),
    }
}
