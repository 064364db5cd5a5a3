//! `u-trap` and `e-trap`: a U-shaped trap (an E with two pockets) between
//! the start and the goal, open towards the start, on a field with a few
//! random posts. The straight line from the start to the goal runs into a
//! pocket, so a controller that heads for the goal walks into the trap and
//! has to back out and go round it: the local-minimum test.

use super::canvas::{border, empty, fill_box, fill_disc, snap};
use super::{Draft, between, integer_between};
use crate::rng::Noise;
use crate::sim::geometry::Point;

pub const WALL_M: f64 = 0.1;
/// The thickness of the trap's walls.
pub const TRAP_WALL_M: f64 = 0.15;
/// Body radius 0.2 m plus a margin: the clearance a route must keep.
pub const HALF_WIDTH_M: f64 = 0.3;
/// The room left between the trap and the field's walls, for the way round.
pub const WAY_ROUND_M: f64 = 1.0;

/// The trap's shape: pockets side by side across the start-goal line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    U,
    E,
}

impl Shape {
    fn pockets(self) -> usize {
        match self {
            Shape::U => 1,
            Shape::E => 2,
        }
    }
}

pub fn draft(rng: &mut Noise, shape: Shape) -> Draft {
    let pockets = shape.pockets() as f64;
    // Each pocket is 1.0-2.2 m wide inside (a robot fits and turns), 1.0-2.5 m deep.
    let pocket = between(rng, 1.0, 2.2);
    let depth = between(rng, 1.0, 2.5);
    let inner = pocket * pockets + TRAP_WALL_M * (pockets - 1.0);
    let outer = inner + 2.0 * TRAP_WALL_M;
    let height = outer + 2.0 * (WAY_ROUND_M + WALL_M) + between(rng, 0.0, 2.5);
    let before = between(rng, 1.5, 3.0); // from the start to the trap's mouth
    let beyond = between(rng, 1.0, 2.5); // from the trap's back to the goal
    let start_x = between(rng, 0.6, 1.0);
    let back_x = start_x + before + depth; // the inner face of the back wall
    let width = back_x + TRAP_WALL_M + beyond + 0.6;
    let mut grid = empty(width, height);
    border(&mut grid, WALL_M);
    // The trap's lower outer edge, leaving the way round on both sides.
    let low =
        WALL_M + WAY_ROUND_M + between(rng, 0.0, height - outer - 2.0 * (WAY_ROUND_M + WALL_M));
    let mouth_x = back_x - depth;
    // The back wall, the two outer arms, and for an E the arm between the pockets.
    fill_box(
        &mut grid,
        Point::new(back_x, low),
        Point::new(back_x + TRAP_WALL_M, low + outer),
        true,
    );
    for arm_y in [low, low + outer - TRAP_WALL_M] {
        fill_box(
            &mut grid,
            Point::new(mouth_x, arm_y),
            Point::new(back_x, arm_y + TRAP_WALL_M),
            true,
        );
    }
    let mut middle_arm = None;
    if shape == Shape::E {
        let y = low + TRAP_WALL_M + pocket;
        // The middle arm is shorter than the outer ones: two pockets, one mouth.
        let x = mouth_x + depth * between(rng, 0.1, 0.5);
        fill_box(
            &mut grid,
            Point::new(x, y),
            Point::new(back_x, y + TRAP_WALL_M),
            true,
        );
        middle_arm = Some(y);
    }
    // The pocket the straight line runs into, and a line that stays inside it
    // from the mouth to the back wall: start and goal heights chosen so.
    let chosen = integer_between(rng, 0, shape.pockets() as u64 - 1) as f64;
    let pocket_low = low + TRAP_WALL_M + chosen * (pocket + TRAP_WALL_M);
    let margin = (pocket / 2.0 - 0.3).max(0.05);
    let aim = pocket_low + pocket / 2.0 + between(rng, -margin, margin) * 0.5;
    let start_y = (aim + between(rng, -0.5, 0.5)).clamp(WALL_M + 0.5, height - WALL_M - 0.5);
    let slope = (aim - start_y) / (back_x - start_x);
    let goal_x = back_x + TRAP_WALL_M + beyond;
    let goal_y = (start_y + slope * (goal_x - start_x)).clamp(WALL_M + 0.5, height - WALL_M - 0.5);
    let (start, goal) = (
        Point::new(snap(start_x), snap(start_y)),
        Point::new(snap(goal_x), snap(goal_y)),
    );
    // A few posts away from the trap, the start and the goal.
    let keep_out = (
        Point::new(mouth_x - 0.8, low - 0.8),
        Point::new(back_x + TRAP_WALL_M + 0.8, low + outer + 0.8),
    );
    let mut posts = 0;
    for _ in 0..integer_between(rng, 1, 5) {
        let centre = Point::new(between(rng, 0.0, width), between(rng, 0.0, height));
        let radius = between(rng, 0.1, 0.3);
        let in_keep_out = centre.x + radius > keep_out.0.x
            && centre.x - radius < keep_out.1.x
            && centre.y + radius > keep_out.0.y
            && centre.y - radius < keep_out.1.y;
        if !in_keep_out
            && (centre - start).norm() > radius + 0.7
            && (centre - goal).norm() > radius + 0.7
        {
            fill_disc(&mut grid, centre, radius);
            posts += 1;
        }
    }
    let towards = (goal - start).y.atan2((goal - start).x);
    let what = match (shape, middle_arm) {
        (Shape::E, Some(_)) => format!(
            "an E-shaped trap, two pockets {pocket:.2} m wide, {depth:.2} m deep; the line enters pocket {}",
            chosen as usize + 1
        ),
        _ => format!("a U-shaped trap {pocket:.2} m wide, {depth:.2} m deep"),
    };
    Draft {
        grid,
        start,
        heading: towards + (rng.uniform() - 0.5) * 40f64.to_radians(),
        goal,
        half_width_m: HALF_WIDTH_M,
        description: format!(
            "{what}, {before:.2} m from the start, in a {width:.2} m x {height:.2} m field with {posts} post(s)"
        ),
    }
}
