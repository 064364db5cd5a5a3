//! The shortest path a robot of a given half-width can follow: A* over the
//! cells with that much clearance (8-connected), then pulled taut between
//! cells that see each other, so its length is close to the true shortest
//! path's and not the staircase of the cells.

use super::canvas::{cell_of, centre};
use super::clearance::Clearance;
use crate::sim::geometry::Point;
use crate::sim::world::Grid;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// A path from the start to the goal, every point of it with the clearance asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// The start, the corners, the goal.
    pub waypoints: Vec<Point>,
    pub length_m: f64,
}

/// Whether a robot of half-width `half_width` may stand in a cell.
fn passable(clearance: &Clearance, col: usize, row: usize, half_width: f64) -> bool {
    clearance.at(col, row) >= half_width
}

#[derive(PartialEq)]
struct Open {
    estimate: f64,
    cell: usize,
}

impl Eq for Open {}

impl Ord for Open {
    /// Smallest estimate first (the heap is a max-heap); the cell breaks ties,
    /// so the path found does not depend on the heap's internals.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .estimate
            .total_cmp(&self.estimate)
            .then(other.cell.cmp(&self.cell))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The shortest path from `start` to `goal` through cells with clearance of
/// at least `half_width`, or `None` when there is none (or either end lacks it).
pub fn shortest(
    grid: &Grid,
    clearance: &Clearance,
    start: Point,
    goal: Point,
    half_width: f64,
) -> Option<Route> {
    let (sc, sr) = cell_of(grid, &start)?;
    let (gc, gr) = cell_of(grid, &goal)?;
    if !passable(clearance, sc, sr, half_width) || !passable(clearance, gc, gr, half_width) {
        return None;
    }
    let w = grid.width;
    let (from, to) = (sr * w + sc, gr * w + gc);
    let octile = |cell: usize| {
        let (dx, dy) = (
            (cell % w).abs_diff(gc) as f64,
            (cell / w).abs_diff(gr) as f64,
        );
        dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
    };
    let mut cost = vec![f64::INFINITY; grid.occupied.len()];
    let mut came_from = vec![usize::MAX; grid.occupied.len()];
    let mut heap = BinaryHeap::new();
    cost[from] = 0.0;
    heap.push(Open {
        estimate: octile(from),
        cell: from,
    });
    while let Some(Open { estimate, cell }) = heap.pop() {
        if cell == to {
            break;
        }
        if estimate > cost[cell] + octile(cell) + 1e-9 {
            continue; // a stale entry
        }
        let (col, row) = ((cell % w) as i64, (cell / w) as i64);
        for (dc, dr) in [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ] {
            let (c, r) = (col + dc, row + dr);
            if c < 0 || r < 0 || c >= w as i64 || r >= grid.height as i64 {
                continue;
            }
            let (c, r) = (c as usize, r as usize);
            // A diagonal step needs both cells it squeezes between.
            if !passable(clearance, c, r, half_width)
                || (dc != 0
                    && dr != 0
                    && !(passable(clearance, c, row as usize, half_width)
                        && passable(clearance, col as usize, r, half_width)))
            {
                continue;
            }
            let next = r * w + c;
            let step = if dc != 0 && dr != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            let through = cost[cell] + step;
            if through < cost[next] {
                cost[next] = through;
                came_from[next] = cell;
                heap.push(Open {
                    estimate: through + octile(next),
                    cell: next,
                });
            }
        }
    }
    if !cost[to].is_finite() {
        return None;
    }
    let mut cells = vec![to];
    while let Some(&last) = cells.last()
        && last != from
    {
        cells.push(came_from[last]);
    }
    cells.reverse();
    let mut points: Vec<Point> = cells.iter().map(|&i| centre(grid, i % w, i / w)).collect();
    // The true ends, not the centres of their cells.
    points[0] = start;
    *points.last_mut().expect("at least the goal") = goal;
    let waypoints = pulled_taut(grid, clearance, &points, half_width);
    let length_m = waypoints.windows(2).map(|p| (p[1] - p[0]).norm()).sum();
    Some(Route {
        waypoints,
        length_m,
    })
}

/// Whether every point of the segment from `a` to `b` (sampled at a quarter
/// cell) lies in a cell with the clearance.
pub fn sees(grid: &Grid, clearance: &Clearance, a: Point, b: Point, half_width: f64) -> bool {
    let samples = ((b - a).norm() / (grid.resolution / 4.0)).ceil().max(1.0) as usize;
    (0..=samples).all(|k| {
        let p = a + (b - a) * (k as f64 / samples as f64);
        cell_of(grid, &p).is_some_and(|(c, r)| passable(clearance, c, r, half_width))
    })
}

/// Greedy string pulling: from each kept point, the farthest next point of
/// the cell path it sees in one straight run.
fn pulled_taut(
    grid: &Grid,
    clearance: &Clearance,
    points: &[Point],
    half_width: f64,
) -> Vec<Point> {
    let mut kept = vec![points[0]];
    let mut at = 0;
    while at + 1 < points.len() {
        let mut next = at + 1;
        while next + 1 < points.len()
            && sees(grid, clearance, points[at], points[next + 1], half_width)
        {
            next += 1;
        }
        kept.push(points[next]);
        at = next;
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::worlds::canvas::{border, empty, fill_box};

    #[test]
    fn the_path_goes_round_a_wall_and_is_pulled_taut() {
        let mut grid = empty(4.0, 3.0);
        border(&mut grid, 0.1);
        // A wall from the bottom up to y = 2, at x in [1.9, 2.1].
        fill_box(&mut grid, Point::new(1.9, 0.0), Point::new(2.1, 2.0), true);
        let clearance = Clearance::of(&grid);
        let (start, goal) = (Point::new(0.525, 0.525), Point::new(3.475, 0.525));
        let route = shortest(&grid, &clearance, start, goal, 0.3).expect("a way over the wall");
        assert!(
            route.waypoints.iter().any(|p| p.y > 2.2),
            "{:?}",
            route.waypoints
        );
        // Taut: a handful of corners, far shorter than a cell staircase would need.
        assert!(route.waypoints.len() < 8, "{:?}", route.waypoints);
        assert!(route.length_m > 2.0 * (2.3 - 0.525) + 0.4 && route.length_m < 7.0);
        // Closing the gap above the wall leaves no way.
        fill_box(&mut grid, Point::new(1.9, 2.0), Point::new(2.1, 3.0), true);
        let closed = Clearance::of(&grid);
        assert_eq!(shortest(&grid, &closed, start, goal, 0.3), None);
    }
}
