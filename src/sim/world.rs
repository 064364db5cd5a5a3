//! The obstacles of a world and the two questions the simulator asks of them:
//! how far a ray travels before it meets one, and how far a point is from the
//! nearest one.
//!
//! Walls and polygon edges are segments, round obstacles are circles, and a
//! map_server occupancy grid is walked cell by cell along the ray
//! (Amanatides-Woo), so a grid of any size costs only the cells a ray crosses.

use super::geometry::{Circle, Point, Segment, Vector};
pub use super::grid::Grid;
use super::grid::OpenSpace;
use super::index::Index;

/// Everything a robot can bump into, with a spatial index built once, so
/// that queries cost O(log n) in the number of obstacles.
#[derive(Debug, Clone, Default)]
pub struct World {
    segments: Vec<Segment>,
    circles: Vec<Circle>,
    grids: Vec<Grid>,
    index: Index,
    /// Per grid, the open space its rays jump through.
    open: Vec<OpenSpace>,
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
        let open = grids.iter().map(OpenSpace::of).collect();
        World {
            segments,
            circles,
            grids,
            index,
            open,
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
            .zip(&self.open)
            .filter_map(|(g, open)| g.ray_skipping(open, origin, direction, max));
        shapes.into_iter().chain(grids).fold(max, f64::min)
    }

    /// Whether nothing is within `radius` of `p`: the collision test, with a
    /// quick answer in a grid's open space before the exact query.
    pub fn clear_of(&self, p: &Point, radius: f64) -> bool {
        let grids_clear = self
            .grids
            .iter()
            .zip(&self.open)
            .all(|(g, open)| g.room_at(open, p) >= radius);
        if grids_clear
            && self
                .index
                .shapes_only_distance(p)
                .is_none_or(|d| d >= radius)
        {
            return true;
        }
        self.clearance(p, radius) >= radius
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
