//! The points of an input space a comparison visits: a regular grid of N
//! points per input (both ends included), or, when that product is too large
//! to walk, a seeded random draw from the same grid.

use crate::compile::Tables;

/// Grids above this many points are sampled, not walked.
pub const MAX_GRID_POINTS: f64 = 250_000.0;

/// How many points a sampled grid draws.
pub const RANDOM_POINTS: usize = 100_000;

/// The values of each input a grid of `per_input` points takes: evenly spaced
/// over the universe, both ends included (one point: the middle).
pub fn axis(min: f64, max: f64, per_input: usize) -> Vec<f64> {
    match per_input {
        0 => Vec::new(),
        1 => vec![(min + max) / 2.0],
        n => (0..n)
            .map(|k| min + (max - min) * k as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// Where the points of a comparison come from, for its report.
#[derive(Debug, Clone, PartialEq)]
pub enum Sampling {
    /// Every point of the grid.
    Grid { per_input: usize },
    /// `count` points drawn (seeded) from a grid too large to walk.
    Drawn { per_input: usize, count: usize },
    /// The rows of a table the user gave.
    Rows,
}

/// The grid of `per_input` points over every input of `tables`, in input
/// order: all of it, or `RANDOM_POINTS` of it drawn with a fixed seed.
pub fn grid(tables: &Tables, per_input: usize) -> (Vec<Vec<f64>>, Sampling) {
    let axes: Vec<Vec<f64>> = tables
        .inputs
        .iter()
        .map(|i| axis(i.min, i.max, per_input))
        .collect();
    let total: f64 = axes.iter().map(|a| a.len() as f64).product();
    if axes.iter().any(Vec::is_empty) {
        return (Vec::new(), Sampling::Grid { per_input });
    }
    if total > MAX_GRID_POINTS {
        let mut rng = crate::rng::Noise::new(0x5EED);
        let points = (0..RANDOM_POINTS)
            .map(|_| {
                axes.iter()
                    .map(|a| a[(rng.next_u64() % a.len() as u64) as usize])
                    .collect()
            })
            .collect();
        let sampling = Sampling::Drawn {
            per_input,
            count: RANDOM_POINTS,
        };
        return (points, sampling);
    }
    let mut points = Vec::with_capacity(total as usize);
    let mut index = vec![0usize; axes.len()];
    loop {
        points.push(index.iter().zip(&axes).map(|(&k, a)| a[k]).collect());
        // Odometer increment, the last input fastest.
        let mut slot = axes.len();
        loop {
            if slot == 0 {
                return (points, Sampling::Grid { per_input });
            }
            slot -= 1;
            index[slot] += 1;
            if index[slot] < axes[slot].len() {
                break;
            }
            index[slot] = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::axis;

    #[test]
    fn an_axis_includes_both_ends() {
        assert_eq!(axis(0.0, 4.0, 5), vec![0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(axis(-1.0, 1.0, 1), vec![0.0]);
        assert!(axis(0.0, 1.0, 0).is_empty());
    }
}
