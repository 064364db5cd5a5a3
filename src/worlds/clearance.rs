//! How much room every cell of a grid has: the Euclidean distance transform
//! (Felzenszwalb and Huttenlocher's two separable passes), in metres.

use crate::sim::world::Grid;

/// Per cell, the distance in metres from its centre to the nearest occupied
/// cell: the distance between the two centres less half a cell, so exact for
/// a neighbour straight across (the distance to its near face) and at most
/// 0.21 of a cell generous diagonally. Occupied cells have 0; a grid without
/// an occupied cell has `f64::INFINITY` everywhere.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    pub width: usize,
    pub height: usize,
    metres: Vec<f64>,
}

/// Stands in for "no occupied cell": large enough to lose every minimum,
/// small enough that the parabola intersections stay finite.
const FAR: f64 = 1e12;

impl Clearance {
    pub fn of(grid: &Grid) -> Clearance {
        let (w, h) = (grid.width, grid.height);
        let mut squared: Vec<f64> = grid
            .occupied
            .iter()
            .map(|&o| if o { 0.0 } else { FAR })
            .collect();
        let mut scratch = Scratch::new(w.max(h));
        let mut line = vec![0.0; w.max(h)];
        for col in 0..w {
            for row in 0..h {
                line[row] = squared[row * w + col];
            }
            scratch.transform(&mut line[..h]);
            for row in 0..h {
                squared[row * w + col] = line[row];
            }
        }
        for row in 0..h {
            scratch.transform(&mut squared[row * w..(row + 1) * w]);
        }
        let metres = squared
            .iter()
            .zip(&grid.occupied)
            .map(|(&d2, &occupied)| {
                if occupied {
                    0.0
                } else if d2 >= FAR / 2.0 {
                    f64::INFINITY
                } else {
                    ((d2.sqrt() - 0.5) * grid.resolution).max(0.0)
                }
            })
            .collect();
        Clearance {
            width: w,
            height: h,
            metres,
        }
    }

    /// The clearance of a cell in metres.
    pub fn at(&self, col: usize, row: usize) -> f64 {
        self.metres[row * self.width + col]
    }
}

/// The buffers of the one-dimensional transform, reused across lines.
struct Scratch {
    vertices: Vec<usize>,
    bounds: Vec<f64>,
    output: Vec<f64>,
}

impl Scratch {
    fn new(n: usize) -> Scratch {
        Scratch {
            vertices: vec![0; n],
            bounds: vec![0.0; n + 1],
            output: vec![0.0; n],
        }
    }

    /// Replaces `f` by its lower envelope of parabolas: min_q (p - q)^2 + f(q).
    fn transform(&mut self, f: &mut [f64]) {
        let n = f.len();
        if n == 0 {
            return;
        }
        let (v, z) = (&mut self.vertices, &mut self.bounds);
        let intersection = |q: usize, p: usize, f: &[f64]| {
            let (q2, p2) = ((q * q) as f64, (p * p) as f64);
            ((f[q] + q2) - (f[p] + p2)) / (2.0 * q as f64 - 2.0 * p as f64)
        };
        let mut k = 0;
        v[0] = 0;
        z[0] = f64::NEG_INFINITY;
        z[1] = f64::INFINITY;
        for q in 1..n {
            let mut s = intersection(q, v[k], f);
            while s <= z[k] {
                k -= 1;
                s = intersection(q, v[k], f);
            }
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
        }
        k = 0;
        for (p, out) in self.output[..n].iter_mut().enumerate() {
            while z[k + 1] < p as f64 {
                k += 1;
            }
            let d = p as f64 - v[k] as f64;
            *out = d * d + f[v[k]];
        }
        f.copy_from_slice(&self.output[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Noise;
    use crate::sim::geometry::Point;

    #[test]
    fn the_transform_is_the_brute_force_distance() {
        let mut rng = Noise::new(3);
        let (w, h) = (23, 17);
        let grid = Grid {
            origin: Point::origin(),
            resolution: 0.1,
            width: w,
            height: h,
            occupied: (0..w * h).map(|_| rng.uniform() < 0.05).collect(),
        };
        let clearance = Clearance::of(&grid);
        for row in 0..h {
            for col in 0..w {
                let nearest = (0..w * h)
                    .filter(|&i| grid.occupied[i])
                    .map(|i| {
                        let (c, r) = ((i % w) as f64, (i / w) as f64);
                        ((c - col as f64).powi(2) + (r - row as f64).powi(2)).sqrt()
                    })
                    .fold(f64::INFINITY, f64::min);
                let expected = if nearest == 0.0 {
                    0.0
                } else {
                    ((nearest - 0.5) * 0.1).max(0.0)
                };
                assert!(
                    (clearance.at(col, row) - expected).abs() < 1e-9,
                    "({col}, {row})"
                );
            }
        }
    }

    #[test]
    fn an_empty_grid_has_unbounded_room() {
        let grid = Grid {
            origin: Point::origin(),
            resolution: 0.1,
            width: 3,
            height: 2,
            occupied: vec![false; 6],
        };
        assert_eq!(Clearance::of(&grid).at(1, 1), f64::INFINITY);
    }
}
