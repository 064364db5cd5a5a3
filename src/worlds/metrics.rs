//! The difficulty of a world, after BARN (Perille et al. 2020, "Benchmarking
//! Metric Ground Navigation"), computed on its occupancy grid and the
//! shortest path a robot of the required half-width can follow.
//!
//! "The path" below is that route (`path::shortest`), sampled every cell
//! length along its straight pieces; "free cells" are the free cells of a
//! lattice every `LATTICE_M` (BARN's 0.15 m cell), not every map cell, which
//! keeps the ray metrics cheap on 5 cm maps.

use super::canvas::cell_of;
use super::clearance::Clearance;
use super::path::Route;
use crate::sim::geometry::{Point, Vector};
use crate::sim::world::Grid;

/// Rays of the visibility and dispersion metrics stop here: the sonar's range.
pub const RAY_CAP_M: f64 = 4.0;
/// The number of ray directions, evenly spaced from 0.
pub const RAY_DIRECTIONS: usize = 16;
/// The spacing of the free cells the ray metrics start from.
pub const LATTICE_M: f64 = 0.15;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// The length of the shortest path, in metres.
    pub path_length_m: f64,
    /// The path length over the straight-line distance from start to goal (1 = straight).
    pub tortuosity: f64,
    /// BARN's "distance to closest obstacle": the mean over the path of the
    /// clearance (`Clearance`), in metres. Small means tight squeezes.
    pub closest_obstacle_m: f64,
    /// BARN's "average visibility": the mean over free cells of the mean
    /// length of `RAY_DIRECTIONS` rays to the first occupied cell, each capped
    /// at `RAY_CAP_M`, in metres. Small means a cluttered world.
    pub visibility_m: f64,
    /// BARN's "dispersion": the mean over free cells of the mean number of
    /// changes between free and occupied along the same rays, run through
    /// obstacles to the full `RAY_CAP_M` (outside the map counts as
    /// occupied). Large means many separate obstacles in view.
    pub dispersion: f64,
    /// BARN's "characteristic dimension": the mean over the path of the
    /// narrowest axis-aligned width, the smaller of the horizontal and the
    /// vertical run of free cells through the point, in metres.
    pub characteristic_dimension_m: f64,
}

/// Every metric of a world whose route from `start` to `goal` is `route`.
pub fn measure(grid: &Grid, clearance: &Clearance, route: &Route) -> Metrics {
    let samples = samples_along(grid, &route.waypoints);
    let cells: Vec<(usize, usize)> = samples.iter().filter_map(|p| cell_of(grid, p)).collect();
    let mean = |values: &mut dyn Iterator<Item = f64>| {
        let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
        if n == 0 { 0.0 } else { sum / n as f64 }
    };
    let (first, last) = (
        route.waypoints[0],
        route.waypoints[route.waypoints.len() - 1],
    );
    let straight = (last - first).norm();
    let (visibility_m, dispersion) = rays(grid);
    Metrics {
        path_length_m: route.length_m,
        tortuosity: if straight > 0.0 {
            route.length_m / straight
        } else {
            1.0
        },
        closest_obstacle_m: mean(&mut cells.iter().map(|&(c, r)| clearance.at(c, r))),
        visibility_m,
        dispersion,
        characteristic_dimension_m: mean(
            &mut cells.iter().map(|&(c, r)| narrowest_width(grid, c, r)),
        ),
    }
}

/// Points every cell length along the polyline, both ends included.
fn samples_along(grid: &Grid, waypoints: &[Point]) -> Vec<Point> {
    let mut points = vec![waypoints[0]];
    for pair in waypoints.windows(2) {
        let n = ((pair[1] - pair[0]).norm() / grid.resolution)
            .ceil()
            .max(1.0) as usize;
        points.extend((1..=n).map(|k| pair[0] + (pair[1] - pair[0]) * (k as f64 / n as f64)));
    }
    points
}

fn occupied(grid: &Grid, col: i64, row: i64) -> bool {
    col < 0
        || row < 0
        || col >= grid.width as i64
        || row >= grid.height as i64
        || grid.occupied[row as usize * grid.width + col as usize]
}

/// The smaller of the horizontal and the vertical free run through a cell, in metres.
pub fn narrowest_width(grid: &Grid, col: usize, row: usize) -> f64 {
    let run = |dc: i64, dr: i64| {
        let (mut c, mut r, mut n) = (col as i64 + dc, row as i64 + dr, 0);
        while !occupied(grid, c, r) {
            n += 1;
            c += dc;
            r += dr;
        }
        n
    };
    if occupied(grid, col as i64, row as i64) {
        return 0.0;
    }
    let across = 1 + run(1, 0) + run(-1, 0);
    let up = 1 + run(0, 1) + run(0, -1);
    across.min(up) as f64 * grid.resolution
}

/// The cells a ray from a cell's centre passes, marched at a cell length to
/// `cap`: (column offset, row offset, distance) at every step that enters a
/// new cell. The same for every origin, since every origin is a centre.
fn march(direction: Vector, resolution: f64, cap: f64) -> Vec<(i64, i64, f64)> {
    let steps = (cap / resolution).round() as usize;
    let mut cells: Vec<(i64, i64, f64)> = Vec::with_capacity(steps);
    for k in 1..=steps {
        let p = Vector::new(0.5, 0.5) + direction * k as f64;
        let cell = (p.x.floor() as i64, p.y.floor() as i64);
        if cells.last().is_none_or(|&(c, r, _)| (c, r) != cell) {
            cells.push((cell.0, cell.1, k as f64 * resolution));
        }
    }
    cells
}

/// One ray marched along `cells` (see `march`) from (col, row), up to `cap`:
/// its length to the first occupied cell (`cap` if none) and its
/// free/occupied changes.
fn ray_from(
    grid: &Grid,
    col: usize,
    row: usize,
    cells: &[(i64, i64, f64)],
    cap: f64,
) -> (f64, usize) {
    let (mut length, mut changes, mut was_occupied) = (cap, 0, false);
    for &(dc, dr, distance) in cells {
        let (c, r) = (col as i64 + dc, row as i64 + dr);
        let outside = c < 0 || r < 0 || c >= grid.width as i64 || r >= grid.height as i64;
        let now = outside || grid.occupied[r as usize * grid.width + c as usize];
        if now != was_occupied {
            if changes == 0 {
                length = distance;
            }
            changes += 1;
            was_occupied = now;
        }
        if outside {
            break; // occupied from here to the cap: no more changes
        }
    }
    (length, changes)
}

/// One ray from the centre of (col, row) in `direction`, up to `cap`.
pub fn ray(grid: &Grid, col: usize, row: usize, direction: Vector, cap: f64) -> (f64, usize) {
    ray_from(grid, col, row, &march(direction, grid.resolution, cap), cap)
}

/// (average visibility, dispersion) over the free cells of the lattice.
fn rays(grid: &Grid) -> (f64, f64) {
    let stride = ((LATTICE_M / grid.resolution).round() as usize).max(1);
    let marches: Vec<Vec<(i64, i64, f64)>> = (0..RAY_DIRECTIONS)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / RAY_DIRECTIONS as f64;
            march(Vector::new(a.cos(), a.sin()), grid.resolution, RAY_CAP_M)
        })
        .collect();
    let (mut visibility, mut dispersion, mut cells) = (0.0, 0.0, 0usize);
    for row in (stride / 2..grid.height).step_by(stride) {
        for col in (stride / 2..grid.width).step_by(stride) {
            if grid.occupied[row * grid.width + col] {
                continue;
            }
            let (mut length, mut changes) = (0.0, 0);
            for cells in &marches {
                let (l, c) = ray_from(grid, col, row, cells, RAY_CAP_M);
                length += l;
                changes += c;
            }
            visibility += length / RAY_DIRECTIONS as f64;
            dispersion += changes as f64 / RAY_DIRECTIONS as f64;
            cells += 1;
        }
    }
    if cells == 0 {
        return (0.0, 0.0);
    }
    (visibility / cells as f64, dispersion / cells as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::worlds::canvas::{border, centre, empty};
    use crate::worlds::path::shortest;

    /// An empty 3 m x 2 m room inside a 0.1 m wall.
    fn room() -> Grid {
        let mut grid = empty(3.2, 2.2);
        border(&mut grid, 0.1);
        grid
    }

    #[test]
    fn a_straight_run_across_an_empty_room() {
        let grid = room();
        let clearance = Clearance::of(&grid);
        let (start, goal) = (Point::new(0.525, 1.125), Point::new(2.675, 1.125));
        let route = shortest(&grid, &clearance, start, goal, 0.3).expect("open room");
        assert_eq!(route.waypoints, vec![start, goal]);
        let m = measure(&grid, &clearance, &route);
        assert!((m.tortuosity - 1.0).abs() < 1e-12, "{m:?}");
        assert!((m.path_length_m - 2.15).abs() < 1e-12);
        // The row y = 1.125 is 0.975 m below the top wall's face (y = 2.1) and
        // more above the bottom one's; near the ends the side walls are nearer.
        let samples = 44; // 2.15 m in 0.05 m steps, both ends
        let expected = (0..samples)
            .map(|k| {
                let x = 0.525 + 0.05 * k as f64;
                0.975f64.min(x - 0.1).min(3.1 - x)
            })
            .sum::<f64>()
            / samples as f64;
        assert!(
            (m.closest_obstacle_m - expected).abs() < 1e-9,
            "{m:?} vs {expected}"
        );
        // Every run across the room is 2 m high (the narrower way), 3 m wide.
        assert!((m.characteristic_dimension_m - 2.0).abs() < 1e-9, "{m:?}");
        // One change per ray: into the wall, then wall and outside to the cap.
        assert!((m.dispersion - 1.0).abs() < 1e-12, "{m:?}");
    }

    #[test]
    fn visibility_in_an_empty_room_is_the_distance_to_its_walls() {
        let grid = room();
        let (lo, hi) = (Point::new(0.1, 0.1), Point::new(3.1, 2.1));
        // From a point inside a box, a ray leaves through the nearer of the two
        // faces it is heading for: the analytic mean over the same lattice.
        let (mut sum, mut n) = (0.0, 0);
        for row in (1..grid.height).step_by(3) {
            for col in (1..grid.width).step_by(3) {
                if grid.occupied[row * grid.width + col] {
                    continue;
                }
                let p = centre(&grid, col, row);
                for k in 0..RAY_DIRECTIONS {
                    let a = std::f64::consts::TAU * k as f64 / RAY_DIRECTIONS as f64;
                    let (dx, dy) = (a.cos(), a.sin());
                    let tx = if dx > 1e-12 {
                        (hi.x - p.x) / dx
                    } else if dx < -1e-12 {
                        (lo.x - p.x) / dx
                    } else {
                        f64::INFINITY
                    };
                    let ty = if dy > 1e-12 {
                        (hi.y - p.y) / dy
                    } else if dy < -1e-12 {
                        (lo.y - p.y) / dy
                    } else {
                        f64::INFINITY
                    };
                    sum += tx.min(ty).min(RAY_CAP_M);
                }
                n += 1;
            }
        }
        let analytic = sum / (n * RAY_DIRECTIONS) as f64;
        let (visibility, _) = rays(&grid);
        // The march lands in the wall within one step of its face.
        assert!(
            visibility >= analytic - 1e-9 && visibility <= analytic + grid.resolution,
            "{visibility} vs {analytic}"
        );
    }

    #[test]
    fn a_ray_counts_each_obstacle_it_crosses_twice() {
        let mut grid = empty(5.0, 1.0);
        for x in [1.0, 2.0, 3.0] {
            crate::worlds::canvas::fill_box(
                &mut grid,
                Point::new(x, 0.0),
                Point::new(x + 0.2, 1.0),
                true,
            );
        }
        let (length, changes) = ray(&grid, 0, 10, Vector::new(1.0, 0.0), 4.0);
        // The first sample inside the post at x = 1.0 is 1.0 m out (the face is 0.975 m).
        assert!((length - 1.0).abs() < 1e-9, "{length}");
        // In and out of three posts; the map reaches past the cap.
        assert_eq!(changes, 6);
    }
}
