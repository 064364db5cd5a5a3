//! The obstacles of a world and the two questions the simulator asks of them:
//! how far a ray travels before it meets one, and how far a point is from the
//! nearest one.
//!
//! Walls and polygon edges are segments, round obstacles are circles, and a
//! map_server occupancy grid is walked cell by cell along the ray
//! (Amanatides-Woo), so a grid of any size costs only the cells a ray crosses.

use super::geometry::{Circle, Point, Segment, Vector};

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

    /// Distance from `p` to the nearest occupied cell within `radius` (else `radius`).
    fn distance(&self, p: &Point, radius: f64) -> f64 {
        let local = (p - self.origin) / self.resolution;
        let reach = (radius / self.resolution).ceil() as i64 + 1;
        let (c0, r0) = (local.x.floor() as i64, local.y.floor() as i64);
        let mut best = radius;
        for row in r0 - reach..=r0 + reach {
            for col in c0 - reach..=c0 + reach {
                if !self.cell(col, row) {
                    continue;
                }
                // Distance from p to the cell square.
                let dx = (col as f64 - local.x)
                    .max(local.x - (col + 1) as f64)
                    .max(0.0);
                let dy = (row as f64 - local.y)
                    .max(local.y - (row + 1) as f64)
                    .max(0.0);
                best = best.min((dx * dx + dy * dy).sqrt() * self.resolution);
            }
        }
        best
    }
}

/// Everything a robot can bump into.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct World {
    pub segments: Vec<Segment>,
    pub circles: Vec<Circle>,
    pub grids: Vec<Grid>,
}

impl World {
    /// Distance along a unit ray to the nearest obstacle, capped at `max`.
    pub fn ray(&self, origin: &Point, direction: &Vector, max: f64) -> f64 {
        let segments = self
            .segments
            .iter()
            .filter_map(|s| s.ray(origin, direction));
        let circles = self.circles.iter().filter_map(|c| c.ray(origin, direction));
        let grids = self
            .grids
            .iter()
            .filter_map(|g| g.ray(origin, direction, max));
        segments.chain(circles).chain(grids).fold(max, f64::min)
    }

    /// Distance from `p` to the nearest obstacle, capped at `max`.
    pub fn clearance(&self, p: &Point, max: f64) -> f64 {
        let segments = self.segments.iter().map(|s| s.distance(p));
        let circles = self.circles.iter().map(|c| c.distance(p));
        let grids = self.grids.iter().map(|g| g.distance(p, max));
        segments.chain(circles).chain(grids).fold(max, f64::min)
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
        let grid = World {
            grids: vec![grid_with_wall_at_col(30)],
            ..World::default()
        };
        let segment = World {
            segments: vec![Segment::new(Point::new(2.0, -1.0), Point::new(2.0, 1.0))],
            ..World::default()
        };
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
