//! The obstacles of a world and the two questions the simulator asks of them:
//! how far a ray travels before it meets one, and how far a point is from the
//! nearest one.
//!
//! Walls and polygon edges are segments, round obstacles are circles, and a
//! map_server occupancy grid is walked cell by cell along the ray
//! (Amanatides-Woo), so a grid of any size costs only the cells a ray crosses.

use super::geometry::{Circle, Point, Segment, Vector};
use super::index::Index;

/// An occupancy grid: `occupied[row * width + col]`, row 0 at `origin.y`.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub origin: Point,
    pub resolution: f64,
    pub width: usize,
    pub height: usize,
    pub occupied: Vec<bool>,
}

impl Grid {
    fn cell(&self, col: i64, row: i64) -> bool {
        col >= 0
            && row >= 0
            && (col as usize) < self.width
            && (row as usize) < self.height
            && self.occupied[row as usize * self.width + col as usize]
    }

    /// Whether the point lies in an occupied cell.
    fn occupied_at(&self, p: &Point) -> bool {
        let local = (p - self.origin) / self.resolution;
        self.cell(local.x.floor() as i64, local.y.floor() as i64)
    }

    /// Occupied cells with a free (or outside) 4-neighbour, as (lower-left,
    /// upper-right) corners: the nearest occupied point to any free point is on one.
    pub fn boundary_cells(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        let (w, h) = (self.width as i64, self.height as i64);
        (0..h)
            .flat_map(move |row| (0..w).map(move |col| (col, row)))
            .filter(move |&(col, row)| {
                self.cell(col, row)
                    && !(self.cell(col - 1, row)
                        && self.cell(col + 1, row)
                        && self.cell(col, row - 1)
                        && self.cell(col, row + 1))
            })
            .map(move |(col, row)| {
                let lo = self.origin + Vector::new(col as f64, row as f64) * self.resolution;
                (lo, lo + Vector::new(self.resolution, self.resolution))
            })
    }

    /// Distance along a unit ray to the first occupied cell, up to `max`.
    fn ray(&self, origin: &Point, direction: &Vector, max: f64) -> Option<f64> {
        let local = (origin - self.origin) / self.resolution;
        let (mut col, mut row) = (local.x.floor() as i64, local.y.floor() as i64);
        if self.cell(col, row) {
            return Some(0.0);
        }
        let step_col: i64 = if direction.x > 0.0 { 1 } else { -1 };
        let step_row: i64 = if direction.y > 0.0 { 1 } else { -1 };
        let next = |p: f64, cell: i64, step: i64| {
            if step > 0 {
                (cell + 1) as f64 - p
            } else {
                p - cell as f64
            }
        };
        let delta_col = if direction.x != 0.0 {
            1.0 / direction.x.abs()
        } else {
            f64::INFINITY
        };
        let delta_row = if direction.y != 0.0 {
            1.0 / direction.y.abs()
        } else {
            f64::INFINITY
        };
        // An axis the ray does not move along is never crossed (and 0 * inf would be NaN).
        let first = |p: f64, cell: i64, step: i64, delta: f64| {
            if delta.is_finite() {
                next(p, cell, step) * delta
            } else {
                f64::INFINITY
            }
        };
        let mut t_col = first(local.x, col, step_col, delta_col);
        let mut t_row = first(local.y, row, step_row, delta_row);
        let limit = max / self.resolution;
        loop {
            if t_col.min(t_row) > limit {
                return None;
            }
            // Outside the grid and moving away from it: nothing more to meet.
            let (w, h) = (self.width as i64, self.height as i64);
            if (col < 0 && step_col < 0)
                || (col >= w && step_col > 0)
                || (row < 0 && step_row < 0)
                || (row >= h && step_row > 0)
            {
                return None;
            }
            let t = if t_col < t_row {
                col += step_col;
                let t = t_col;
                t_col += delta_col;
                t
            } else {
                row += step_row;
                let t = t_row;
                t_row += delta_row;
                t
            };
            if t > limit {
                return None;
            }
            if self.cell(col, row) {
                return Some(t * self.resolution);
            }
        }
    }
}

/// Everything a robot can bump into, with a spatial index built once, so
/// that queries cost O(log n) in the number of obstacles.
#[derive(Debug, Clone, Default)]
pub struct World {
    segments: Vec<Segment>,
    circles: Vec<Circle>,
    grids: Vec<Grid>,
    index: Index,
}

impl PartialEq for World {
    /// Worlds are equal when their obstacles are (the index follows from them).
    fn eq(&self, other: &World) -> bool {
        self.segments == other.segments
            && self.circles == other.circles
            && self.grids == other.grids
    }
}

impl World {
    pub fn new(segments: Vec<Segment>, circles: Vec<Circle>, grids: Vec<Grid>) -> World {
        let index = Index::new(&segments, &circles, &grids);
        World {
            segments,
            circles,
            grids,
            index,
        }
    }

    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    pub fn circles(&self) -> &[Circle] {
        &self.circles
    }

    pub fn grids(&self) -> &[Grid] {
        &self.grids
    }

    /// Distance along a unit ray to the nearest obstacle, capped at `max`.
    pub fn ray(&self, origin: &Point, direction: &Vector, max: f64) -> f64 {
        let shapes = self.index.ray(origin, direction, max);
        let grids = self
            .grids
            .iter()
            .filter_map(|g| g.ray(origin, direction, max));
        shapes.into_iter().chain(grids).fold(max, f64::min)
    }

    /// Distance from `p` to the nearest obstacle (0 inside a grid's occupied
    /// cell), capped at `max`.
    pub fn clearance(&self, p: &Point, max: f64) -> f64 {
        if self.grids.iter().any(|g| g.occupied_at(p)) {
            return 0.0;
        }
        self.index.distance(p).map_or(max, |d| d.min(max))
    }

    /// The bounding box of every obstacle, for plots: (min, max).
    pub fn bounds(&self) -> Option<(Point, Point)> {
        let mut points: Vec<Point> = self.segments.iter().flat_map(|s| [s.a, s.b]).collect();
        for c in &self.circles {
            points.push(c.center - Vector::new(c.radius, c.radius));
            points.push(c.center + Vector::new(c.radius, c.radius));
        }
        for g in &self.grids {
            points.push(g.origin);
            points.push(g.origin + Vector::new(g.width as f64, g.height as f64) * g.resolution);
        }
        let first = *points.first()?;
        Some(points.iter().fold((first, first), |(lo, hi), p| {
            (
                Point::new(lo.x.min(p.x), lo.y.min(p.y)),
                Point::new(hi.x.max(p.x), hi.y.max(p.y)),
            )
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::heading;

    fn grid_with_wall_at_col(col: usize) -> Grid {
        let (width, height) = (40, 20);
        let mut occupied = vec![false; width * height];
        for row in 0..height {
            occupied[row * width + col] = true;
        }
        Grid {
            origin: Point::new(-1.0, -1.0),
            resolution: 0.1,
            width,
            height,
            occupied,
        }
    }

    #[test]
    fn a_grid_wall_and_the_same_wall_as_a_segment_read_alike() {
        // Column 30 covers x in [2.0, 2.1): its near face is the line x = 2.
        let grid = World::new(vec![], vec![], vec![grid_with_wall_at_col(30)]);
        let segment = World::new(
            vec![Segment::new(Point::new(2.0, -1.0), Point::new(2.0, 1.0))],
            vec![],
            vec![],
        );
        for angle in [-0.4, -0.1, 0.0, 0.2, 0.45] {
            let a = grid.ray(&Point::origin(), &heading(angle), 4.0);
            let b = segment.ray(&Point::origin(), &heading(angle), 4.0);
            assert!((a - b).abs() < 1e-9, "{angle}: {a} vs {b}");
        }
        assert!((grid.clearance(&Point::new(1.5, 0.0), 4.0) - 0.5).abs() < 1e-9);
        assert_eq!(
            grid.ray(&Point::origin(), &heading(std::f64::consts::PI), 4.0),
            4.0
        );
    }
}
