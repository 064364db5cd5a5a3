//! Drawing on an occupancy grid in metres: rectangles, discs, the border,
//! and quarter turns of a finished draft. Every generator draws with these,
//! so a map's cells mean the same in every kind.

use crate::sim::geometry::Point;
use crate::sim::world::Grid;

/// The resolution of every generated map: 5 cm cells, as the bundled maps
/// (`scenarios/maps/office1.yaml`), fine enough that a 0.75 m passage is 15 cells.
pub const RESOLUTION_M: f64 = 0.05;

/// A free grid of `width_m` x `height_m` (rounded to whole cells), origin at (0, 0).
pub fn empty(width_m: f64, height_m: f64) -> Grid {
    let width = (width_m / RESOLUTION_M).round().max(1.0) as usize;
    let height = (height_m / RESOLUTION_M).round().max(1.0) as usize;
    Grid {
        origin: Point::origin(),
        resolution: RESOLUTION_M,
        width,
        height,
        occupied: vec![false; width * height],
    }
}

/// `v` moved to the centre of its map cell, so that coordinates written with
/// three decimals are exact and the start and goal cells are the ones checked.
pub fn snap(v: f64) -> f64 {
    ((v / RESOLUTION_M).floor() + 0.5) * RESOLUTION_M
}

/// A point moved to the centre of its map cell (see `snap`).
pub fn snap_point(p: Point) -> Point {
    Point::new(snap(p.x), snap(p.y))
}

/// The centre of a cell.
pub fn centre(grid: &Grid, col: usize, row: usize) -> Point {
    grid.origin + nalgebra::Vector2::new(col as f64 + 0.5, row as f64 + 0.5) * grid.resolution
}

/// The cell a point lies in, if it lies in the grid.
pub fn cell_of(grid: &Grid, p: &Point) -> Option<(usize, usize)> {
    let local = (p - grid.origin) / grid.resolution;
    let (col, row) = (local.x.floor(), local.y.floor());
    (col >= 0.0 && row >= 0.0 && (col as usize) < grid.width && (row as usize) < grid.height)
        .then_some((col as usize, row as usize))
}

/// Sets every cell whose centre lies in the axis-aligned box [min, max].
pub fn fill_box(grid: &mut Grid, min: Point, max: Point, occupied: bool) {
    let (lo, hi) = (
        Point::new(min.x.min(max.x), min.y.min(max.y)),
        Point::new(min.x.max(max.x), min.y.max(max.y)),
    );
    let index =
        |v: f64, origin: f64| ((v - origin) / grid.resolution - 0.5).ceil().max(0.0) as usize;
    let last = |v: f64, origin: f64, n: usize| {
        let i = ((v - origin) / grid.resolution - 0.5).floor();
        if i < 0.0 {
            None
        } else {
            Some((i as usize).min(n - 1))
        }
    };
    let (Some(col_hi), Some(row_hi)) = (
        last(hi.x, grid.origin.x, grid.width),
        last(hi.y, grid.origin.y, grid.height),
    ) else {
        return;
    };
    for row in index(lo.y, grid.origin.y)..=row_hi {
        for col in index(lo.x, grid.origin.x)..=col_hi {
            grid.occupied[row * grid.width + col] = occupied;
        }
    }
}

/// Occupies every cell whose centre lies within `radius` of `center`.
pub fn fill_disc(grid: &mut Grid, center: Point, radius: f64) {
    let r = nalgebra::Vector2::new(radius, radius);
    let (lo, hi) = (center - r, center + r);
    for row in 0..grid.height {
        for col in 0..grid.width {
            let c = centre(grid, col, row);
            if c.x >= lo.x
                && c.x <= hi.x
                && c.y >= lo.y
                && c.y <= hi.y
                && (c - center).norm() <= radius
            {
                grid.occupied[row * grid.width + col] = true;
            }
        }
    }
}

/// Occupies a band of `thickness_m` along the four edges: the enclosing walls.
pub fn border(grid: &mut Grid, thickness_m: f64) {
    let cells = (thickness_m / grid.resolution).round().max(1.0) as usize;
    let (w, h) = (grid.width, grid.height);
    for row in 0..h {
        for col in 0..w {
            if col < cells || row < cells || col + cells >= w || row + cells >= h {
                grid.occupied[row * w + col] = true;
            }
        }
    }
}

/// The fraction of cells occupied.
pub fn occupied_fraction(grid: &Grid) -> f64 {
    grid.occupied.iter().filter(|&&o| o).count() as f64 / grid.occupied.len().max(1) as f64
}

/// The grid turned a quarter turn anticlockwise about its origin corner, and
/// the map from old points to new ones (the grid stays in the positive quadrant).
pub fn turn_quarter(grid: &Grid) -> (Grid, impl Fn(Point) -> Point + use<>) {
    let (w, h) = (grid.width, grid.height);
    let mut occupied = vec![false; w * h];
    for row in 0..h {
        for col in 0..w {
            // (col, row) -> (h - 1 - row, col) in a grid h wide.
            occupied[col * h + (h - 1 - row)] = grid.occupied[row * w + col];
        }
    }
    let height_m = h as f64 * grid.resolution;
    let origin = grid.origin;
    let turned = Grid {
        origin,
        resolution: grid.resolution,
        width: h,
        height: w,
        occupied,
    };
    let point = move |p: Point| {
        let local = p - origin;
        origin + nalgebra::Vector2::new(height_m - local.y, local.x)
    };
    (turned, point)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_cover_the_cells_whose_centres_they_contain() {
        let mut g = empty(1.0, 0.5);
        assert_eq!((g.width, g.height), (20, 10));
        fill_box(&mut g, Point::new(0.1, 0.1), Point::new(0.3, 0.2), true);
        // Centres 0.125, 0.175, 0.225, 0.275 in x; 0.125, 0.175 in y.
        assert_eq!(occupied_fraction(&g) * 200.0, 8.0);
        assert!(g.occupied[2 * 20 + 2] && !g.occupied[2 * 20 + 6]);
    }

    #[test]
    fn a_quarter_turn_moves_cells_and_points_alike() {
        let mut g = empty(1.0, 0.5);
        let p = Point::new(0.825, 0.125); // cell (16, 2)
        g.occupied[2 * 20 + 16] = true;
        let (t, turn) = turn_quarter(&g);
        assert_eq!((t.width, t.height), (10, 20));
        let q = turn(p);
        let (col, row) = cell_of(&t, &q).expect("inside");
        assert!(t.occupied[row * t.width + col]);
        assert_eq!(t.occupied.iter().filter(|&&o| o).count(), 1);
    }
}
