//! `obstacle-field`: BARN's cellular-automaton obstacle fields (Perille et
//! al. 2020). A 30 x 30 field of 0.15 m cells (4.5 m square) filled at random
//! and smoothed, across the whole width between the side walls, with an empty
//! start area before it and a goal area beyond it, all inside walls: the
//! robot has to go through the field, not round it.

use super::Draft;
use super::canvas::{border, empty, fill_box, snap};
use crate::rng::Noise;
use crate::sim::geometry::Point;

/// BARN's field: cells per side and their size.
pub const FIELD_CELLS: usize = 30;
pub const CELL_M: f64 = 0.15;
/// The thickness of the enclosing walls.
pub const WALL_M: f64 = 0.15;
/// The depth of the start area before the field and of the goal area beyond it.
pub const AREA_M: f64 = 1.2;
/// Half of BARN's narrowest passage, 0.75 m: the clearance a route must keep.
pub const HALF_WIDTH_M: f64 = 0.375;
/// The fill ratio is drawn uniformly from this range, per draft. The cave
/// rule thins a field (0.35 keeps about 0.05 after a few iterations, 0.5
/// about 0.4), so the range starts where something is left; drafts that come
/// out impassable are drawn again, which thins the dense end further.
pub const FILL: (f64, f64) = (0.35, 0.50);
/// Smoothing iterations, drawn uniformly from this range (inclusive).
pub const SMOOTHING: (u64, u64) = (1, 4);

/// One smoothing step of the automaton, the cave rule: a cell becomes
/// occupied with at least 5 of its 8 neighbours occupied and stays occupied
/// with at least 4. Outside the field counts as free, so the field does not
/// grow into its walls. It joins clutter into blobs and clears what is thin;
/// blobs leave wider gaps than scattered cells of the same total, so fields
/// can be dense and still passable.
pub fn smooth(field: &[bool], n: usize) -> Vec<bool> {
    let at = |c: i64, r: i64| {
        c >= 0 && r >= 0 && c < n as i64 && r < n as i64 && field[r as usize * n + c as usize]
    };
    (0..n * n)
        .map(|i| {
            let (c, r) = ((i % n) as i64, (i / n) as i64);
            let neighbours = (-1..=1)
                .flat_map(|dr| (-1..=1).map(move |dc| (dc, dr)))
                .filter(|&(dc, dr)| (dc, dr) != (0, 0) && at(c + dc, r + dr))
                .count();
            neighbours >= 5 || (field[i] && neighbours >= 4)
        })
        .collect()
}

pub fn draft(rng: &mut Noise) -> Draft {
    let fill = FILL.0 + (FILL.1 - FILL.0) * rng.uniform();
    let iterations = SMOOTHING.0 + rng.next_u64() % (SMOOTHING.1 - SMOOTHING.0 + 1);
    let n = FIELD_CELLS;
    let mut field: Vec<bool> = (0..n * n).map(|_| rng.uniform() < fill).collect();
    for _ in 0..iterations {
        field = smooth(&field, n);
    }
    let side = n as f64 * CELL_M;
    let mut grid = empty(side + 2.0 * WALL_M, side + 2.0 * (WALL_M + AREA_M));
    border(&mut grid, WALL_M);
    let field_origin = Point::new(WALL_M, WALL_M + AREA_M);
    for (i, _) in field.iter().enumerate().filter(|(_, o)| **o) {
        let lo = field_origin + nalgebra::Vector2::new((i % n) as f64, (i / n) as f64) * CELL_M;
        fill_box(
            &mut grid,
            lo,
            lo + nalgebra::Vector2::new(CELL_M, CELL_M),
            true,
        );
    }
    // Across anywhere the walls leave room; 0.5-0.8 m before and beyond the field.
    let mut across = || snap(WALL_M + HALF_WIDTH_M + (side - 2.0 * HALF_WIDTH_M) * rng.uniform());
    let (start_x, goal_x) = (across(), across());
    let start = Point::new(start_x, snap(field_origin.y - 0.5 - 0.3 * rng.uniform()));
    let goal = Point::new(
        goal_x,
        snap(field_origin.y + side + 0.5 + 0.3 * rng.uniform()),
    );
    let heading = std::f64::consts::FRAC_PI_2 + (rng.uniform() - 0.5) * 60f64.to_radians();
    let smoothed_fill = field.iter().filter(|&&o| o).count() as f64 / (n * n) as f64;
    Draft {
        grid,
        start,
        heading,
        goal,
        half_width_m: HALF_WIDTH_M,
        description: format!(
            "fill ratio {fill:.3}, {iterations} smoothing iteration(s), {smoothed_fill:.3} of the field occupied after"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothing_fills_pockets_and_clears_thin_lines() {
        let n = 5;
        let mut field = vec![false; n * n];
        // A 3 x 3 ring with its centre free, and a line of three apart.
        for (c, r) in [
            (1, 1),
            (2, 1),
            (3, 1),
            (1, 2),
            (3, 2),
            (1, 3),
            (2, 3),
            (3, 3),
        ] {
            field[r * n + c] = true;
        }
        let next = smooth(&field, n);
        assert!(next[2 * n + 2], "the centre has 8 occupied neighbours");
        assert!(next[2 * n + 1], "an edge of the ring has 4 and stays");
        assert!(!next[n + 1], "a corner of the ring has 2 and goes");
        let mut line = vec![false; n * n];
        for c in 1..4 {
            line[2 * n + c] = true;
        }
        assert!(
            smooth(&line, n).iter().all(|&o| !o),
            "a thin line is cleared"
        );
    }
}
