//! A spatial index over a world's obstacles, so that a ray cast or a
//! clearance query costs O(log n) in the number of obstacles instead of
//! O(n): R*-trees (rstar) of bounding boxes. Segments and circles answer rays
//! and distances; the boundary cells of occupancy grids (occupied cells with
//! a free neighbour, where the nearest occupied point always lies) answer
//! distances, while rays through grids keep their exact cell walk (DDA),
//! whose cost does not depend on the size of the map.

use super::geometry::{Circle, Point, Segment, Vector};
use super::grid::Grid;
use rstar::{AABB, PointDistance, RTree, RTreeObject, SelectionFunction};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    Segment(Segment),
    Circle(Circle),
    /// An axis-aligned square cell: lower-left and upper-right corners.
    Cell(Point, Point),
}

#[derive(Debug, Clone, PartialEq)]
struct Item {
    shape: Shape,
    envelope: AABB<[f64; 2]>,
}

impl Item {
    fn new(shape: Shape) -> Item {
        let (lo, hi) = match shape {
            Shape::Segment(s) => (
                [s.a.x.min(s.b.x), s.a.y.min(s.b.y)],
                [s.a.x.max(s.b.x), s.a.y.max(s.b.y)],
            ),
            Shape::Circle(c) => (
                [c.center.x - c.radius, c.center.y - c.radius],
                [c.center.x + c.radius, c.center.y + c.radius],
            ),
            Shape::Cell(lo, hi) => ([lo.x, lo.y], [hi.x, hi.y]),
        };
        Item {
            shape,
            envelope: AABB::from_corners(lo, hi),
        }
    }

    fn distance(&self, p: &Point) -> f64 {
        match &self.shape {
            Shape::Segment(s) => s.distance(p),
            Shape::Circle(c) => c.distance(p),
            Shape::Cell(lo, hi) => {
                let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
                let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
                (dx * dx + dy * dy).sqrt()
            }
        }
    }

    fn ray(&self, origin: &Point, direction: &Vector) -> Option<f64> {
        match &self.shape {
            Shape::Segment(s) => s.ray(origin, direction),
            Shape::Circle(c) => c.ray(origin, direction),
            Shape::Cell(..) => None, // grids are walked cell by cell instead
        }
    }
}

impl RTreeObject for Item {
    type Envelope = AABB<[f64; 2]>;
    fn envelope(&self) -> Self::Envelope {
        self.envelope
    }
}

impl PointDistance for Item {
    fn distance_2(&self, point: &[f64; 2]) -> f64 {
        let d = self.distance(&Point::new(point[0], point[1]));
        d * d
    }
}

/// Selects the boxes a ray from `origin` crosses within `max` (slab test).
struct Crossed {
    origin: Point,
    inverse: Vector,
    max: f64,
}

impl Crossed {
    fn hits(&self, envelope: &AABB<[f64; 2]>) -> bool {
        let (lo, hi) = (envelope.lower(), envelope.upper());
        let (mut near, mut far) = (0.0f64, self.max);
        for axis in 0..2 {
            let (o, inv) = (self.origin[axis], self.inverse[axis]);
            if inv.is_infinite() {
                // Parallel to this axis: inside the slab or never in it.
                if o < lo[axis] || o > hi[axis] {
                    return false;
                }
                continue;
            }
            let (t0, t1) = ((lo[axis] - o) * inv, (hi[axis] - o) * inv);
            near = near.max(t0.min(t1));
            far = far.min(t0.max(t1));
        }
        // A small slack keeps rays that graze a box edge (rounding) in.
        near <= far + 1e-9
    }
}

impl SelectionFunction<Item> for Crossed {
    fn should_unpack_parent(&self, envelope: &AABB<[f64; 2]>) -> bool {
        self.hits(envelope)
    }
    fn should_unpack_leaf(&self, leaf: &Item) -> bool {
        self.hits(&leaf.envelope)
    }
}

#[derive(Debug, Clone, Default)]
pub struct Index {
    /// Below `SCAN_LIMIT` shapes a plain scan beats walking the tree.
    few: Vec<Item>,
    shapes: RTree<Item>,
    cells: RTree<Item>,
}

/// Measured on the bundled worlds (a few dozen segments): scanning them is
/// about twice as fast as the tree's traversal; the tree wins beyond ~100.
const SCAN_LIMIT: usize = 64;

impl Index {
    pub fn new(segments: &[Segment], circles: &[Circle], grids: &[Grid]) -> Index {
        let shapes: Vec<Item> = segments
            .iter()
            .map(|s| Item::new(Shape::Segment(*s)))
            .chain(circles.iter().map(|c| Item::new(Shape::Circle(*c))))
            .collect();
        let few = if shapes.len() <= SCAN_LIMIT {
            shapes.clone()
        } else {
            Vec::new()
        };
        let cells = grids
            .iter()
            .flat_map(|g| {
                g.boundary_cells()
                    .map(|(lo, hi)| Item::new(Shape::Cell(lo, hi)))
            })
            .collect();
        Index {
            few,
            shapes: RTree::bulk_load(shapes),
            cells: RTree::bulk_load(cells),
        }
    }

    /// The nearest distance along a unit ray to a segment or circle, if within `max`.
    pub fn ray(&self, origin: &Point, direction: &Vector, max: f64) -> Option<f64> {
        if !self.few.is_empty() {
            return self
                .few
                .iter()
                .filter_map(|item| item.ray(origin, direction))
                .filter(|t| *t <= max)
                .min_by(f64::total_cmp);
        }
        let select = Crossed {
            origin: *origin,
            inverse: Vector::new(1.0 / direction.x, 1.0 / direction.y),
            max,
        };
        self.shapes
            .locate_with_selection_function(select)
            .filter_map(|item| item.ray(origin, direction))
            .filter(|t| *t <= max)
            .min_by(f64::total_cmp)
    }

    /// The distance from `p` to the nearest segment or circle, if any.
    pub fn shapes_only_distance(&self, p: &Point) -> Option<f64> {
        if self.few.is_empty() {
            self.shapes
                .nearest_neighbor([p.x, p.y])
                .map(|i| i.distance(p))
        } else {
            self.few
                .iter()
                .map(|i| i.distance(p))
                .min_by(f64::total_cmp)
        }
    }

    /// The distance from `p` to the nearest obstacle (grid cells included), if any.
    pub fn distance(&self, p: &Point) -> Option<f64> {
        let at = [p.x, p.y];
        let shapes = if self.few.is_empty() {
            self.shapes.nearest_neighbor(at).map(|i| i.distance(p))
        } else {
            self.few
                .iter()
                .map(|i| i.distance(p))
                .min_by(f64::total_cmp)
        };
        let cells = self.cells.nearest_neighbor(at).map(|i| i.distance(p));
        match (shapes, cells) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Noise;
    use crate::sim::geometry::heading;

    /// Random segments and circles: the index answers exactly as a scan of all of them.
    #[test]
    fn the_index_agrees_with_a_linear_scan() {
        let mut rng = Noise::new(3);
        let mut r = |a: f64, b: f64| a + (b - a) * rng.uniform();
        let segments: Vec<Segment> = (0..300)
            .map(|_| {
                let a = Point::new(r(-10.0, 10.0), r(-10.0, 10.0));
                Segment::new(a, a + Vector::new(r(-1.0, 1.0), r(-1.0, 1.0)))
            })
            .collect();
        let circles: Vec<Circle> = (0..100)
            .map(|_| Circle {
                center: Point::new(r(-10.0, 10.0), r(-10.0, 10.0)),
                radius: r(0.05, 0.5),
            })
            .collect();
        let index = Index::new(&segments, &circles, &[]);
        assert!(index.few.is_empty(), "the tree is under test");
        for _ in 0..2000 {
            let p = Point::new(r(-11.0, 11.0), r(-11.0, 11.0));
            let d = heading(r(-3.2, 3.2));
            let scan_ray = segments
                .iter()
                .filter_map(|s| s.ray(&p, &d))
                .chain(circles.iter().filter_map(|c| c.ray(&p, &d)))
                .filter(|t| *t <= 4.0)
                .min_by(f64::total_cmp);
            assert_eq!(index.ray(&p, &d, 4.0), scan_ray, "ray from {p} along {d}");
            let scan_distance = segments
                .iter()
                .map(|s| s.distance(&p))
                .chain(circles.iter().map(|c| c.distance(&p)))
                .fold(f64::INFINITY, f64::min);
            let indexed = index.distance(&p).expect("obstacles exist");
            assert!(
                (indexed - scan_distance).abs() < 1e-12,
                "{p}: {indexed} vs {scan_distance}"
            );
        }
        // Axis-parallel rays take the slab test's parallel branch.
        for d in [Vector::new(1.0, 0.0), Vector::new(0.0, -1.0)] {
            let p = Point::new(0.3, 0.2);
            let scan = segments
                .iter()
                .filter_map(|s| s.ray(&p, &d))
                .chain(circles.iter().filter_map(|c| c.ray(&p, &d)))
                .filter(|t| *t <= 20.0)
                .min_by(f64::total_cmp);
            assert_eq!(index.ray(&p, &d, 20.0), scan);
        }
    }
}
