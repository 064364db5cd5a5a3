//! A map_server map and the same obstacles as wall segments give the same
//! sonar readings: the bundled office map, its cell boundaries written out as
//! `[[wall]]` entries of a second scenario, read at many poses.

use super::common::root;
use bbfm::rng::Noise;
use bbfm::sim::geometry::Point;
use bbfm::sim::robot::Pose;
use bbfm::sim::scenario::{Scenario, load};
use bbfm::sim::sonar::SonarNoise;
use bbfm::sim::world::Grid;
use std::fmt::Write as _;
use std::path::Path;

fn scenario(text: &str) -> Scenario {
    let file = bbfm::source::SourceFile::new("test.toml", text);
    let read = |p: &Path| std::fs::read(root().join(p)).map_err(|e| e.to_string());
    load(&file, Path::new("scenarios"), &read)
        .unwrap_or_else(|f| panic!("{}", bbfm::render::render(&f.file, &f.diagnostics)))
}

/// Every boundary between an occupied and a free cell (or the map's edge),
/// merged into maximal straight runs, as `[[wall]]` tables.
fn boundary_walls(grid: &Grid) -> String {
    let occupied = |col: i64, row: i64| {
        col >= 0
            && row >= 0
            && (col as usize) < grid.width
            && (row as usize) < grid.height
            && grid.occupied[row as usize * grid.width + col as usize]
    };
    let (w, h) = (grid.width as i64, grid.height as i64);
    let at = |col: i64, row: i64| {
        (
            grid.origin.x + col as f64 * grid.resolution,
            grid.origin.y + row as f64 * grid.resolution,
        )
    };
    let mut walls = String::new();
    let mut wall = |a: (f64, f64), b: (f64, f64)| {
        let _ = writeln!(
            walls,
            "[[wall]]\nfrom = [{}, {}]\nto = [{}, {}]\n",
            a.0, a.1, b.0, b.1
        );
    };
    // Horizontal lines y = row: between cells (col, row - 1) and (col, row).
    for row in 0..=h {
        let mut run: Option<i64> = None;
        for col in 0..=w {
            let edge = col < w && occupied(col, row - 1) != occupied(col, row);
            match (edge, run) {
                (true, None) => run = Some(col),
                (false, Some(start)) => {
                    wall(at(start, row), at(col, row));
                    run = None;
                }
                _ => {}
            }
        }
    }
    // Vertical lines x = col.
    for col in 0..=w {
        let mut run: Option<i64> = None;
        for row in 0..=h {
            let edge = row < h && occupied(col - 1, row) != occupied(col, row);
            match (edge, run) {
                (true, None) => run = Some(row),
                (false, Some(start)) => {
                    wall(at(col, start), at(col, row));
                    run = None;
                }
                _ => {}
            }
        }
    }
    walls
}

#[test]
fn a_map_and_its_polygons_read_the_same() {
    let head = "start = { x = 0, y = 0, theta_deg = 90 }\ngoal = { x = 1.9, y = 2.5 }\n";
    let mapped = scenario(&format!("{head}map = \"maps/office1.yaml\"\n"));
    let grid = &mapped.world.grids()[0];
    let walls = boundary_walls(grid);
    let drawn = scenario(&format!("{head}{walls}"));
    assert!(drawn.world.grids().is_empty() && drawn.world.segments().len() > 20);

    let (lo, hi) = mapped.world.bounds().expect("the map has bounds");
    let body = mapped.robot.body_radius_m;
    let mut rng = Noise::new(7);
    let (mut compared, mut max_difference) = (0, 0.0f64);
    let mut uniform = |a: f64, b: f64| a + (b - a) * rng.uniform();
    while compared < 500 {
        let position = Point::new(uniform(lo.x, hi.x), uniform(lo.y, hi.y));
        // Only poses where the robot fits, and there both worlds agree on the
        // clearance too (inside a wall the segments cannot know they are inside).
        let clear_grid = mapped.world.clearance(&position, 10.0);
        if clear_grid <= body {
            continue;
        }
        let clear_walls = drawn.world.clearance(&position, 10.0);
        assert!(
            (clear_grid - clear_walls).abs() < 1e-9,
            "{position}: clearance {clear_grid} vs {clear_walls}"
        );
        let pose = Pose {
            position,
            theta: uniform(-3.2, 3.2),
        };
        let mut quiet = Noise::new(0);
        let a = mapped.sonar.read(
            &mapped.world,
            &pose,
            body,
            &SonarNoise::default(),
            &mut quiet,
        );
        let b = drawn.sonar.read(
            &drawn.world,
            &pose,
            body,
            &SonarNoise::default(),
            &mut quiet,
        );
        for (x, y) in a.sensors.iter().zip(&b.sensors) {
            max_difference = max_difference.max((x - y).abs());
        }
        compared += 1;
    }
    assert!(
        max_difference < 1e-9,
        "largest difference {max_difference} m"
    );
}
