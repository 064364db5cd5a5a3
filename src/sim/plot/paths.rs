//! The world with every run's path, the start, the target and the sonar cones
//! of the first run at a few moments (like the paper's Figures 10-13).

use super::{Drawing, FONT, failed};
use crate::sim::geometry::{Point, heading};
use crate::sim::run::{Outcome, Run};
use crate::sim::scenario::Scenario;
use crate::sim::world::Grid;
use plotters::coord::Shift;
use plotters::prelude::*;

const COLOURS: [RGBColor; 9] = [
    BLUE,
    RED,
    GREEN,
    MAGENTA,
    CYAN,
    RGBColor(200, 120, 0),
    RGBColor(120, 60, 20),
    RGBColor(128, 128, 0),
    RGBColor(90, 90, 90),
];
const CONE: RGBColor = RGBColor(150, 150, 150);
/// Margin around the drawn world, m.
const PAD: f64 = 0.3;
/// At most this many grid blocks per side are drawn; finer maps are merged
/// into blocks that are occupied when any of their cells is.
const MAX_BLOCKS: usize = 400;

/// One scenario's paths: every run in its own colour, or, with several
/// groups (one per controller), one colour per group and a legend.
pub struct Paths<'a> {
    pub scenario: &'a Scenario,
    pub groups: Vec<(String, Vec<&'a Run>)>,
}

impl<'a> Paths<'a> {
    /// The runs of one controller.
    pub fn of_runs(scenario: &'a Scenario, runs: Vec<&'a Run>) -> Paths<'a> {
        Paths {
            scenario,
            groups: vec![(String::new(), runs)],
        }
    }

    fn runs(&self) -> impl Iterator<Item = &&'a Run> {
        self.groups.iter().flat_map(|(_, runs)| runs)
    }

    /// The x and y ranges that hold the world, the start, the target and every path.
    fn extent(&self) -> ((f64, f64), (f64, f64)) {
        let scenario = self.scenario;
        let mut points: Vec<Point> = vec![scenario.start.position, scenario.goal];
        points.extend(
            self.runs()
                .flat_map(|r| r.steps.iter().map(|s| Point::new(s.x, s.y))),
        );
        if let Some((lo, hi)) = scenario.world.bounds() {
            points.extend([lo, hi]);
        }
        let range = |coordinate: fn(&Point) -> f64| {
            points
                .iter()
                .map(coordinate)
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                })
        };
        let widen = |(lo, hi): (f64, f64)| {
            let mid = (lo + hi) / 2.0;
            let half = ((hi - lo) / 2.0 + PAD).max(0.5);
            (mid - half, mid + half)
        };
        (widen(range(|p| p.x)), widen(range(|p| p.y)))
    }
}

impl Drawing for Paths<'_> {
    fn size(&self) -> (u32, u32) {
        let ((x0, x1), (y0, y1)) = self.extent();
        (
            800,
            ((800.0 * (y1 - y0) / (x1 - x0)) as u32).clamp(200, 1600),
        )
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let scenario = self.scenario;
        let ((x0, x1), (y0, y1)) = self.extent();
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(root)
            .caption(&scenario.name, (FONT, 20))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .label_style((FONT, 12))
            .draw()
            .map_err(failed)?;
        let world = &scenario.world;
        chart
            .draw_series(world.segments().iter().map(|s| {
                PathElement::new(vec![(s.a.x, s.a.y), (s.b.x, s.b.y)], BLACK.stroke_width(2))
            }))
            .map_err(failed)?;
        chart
            .draw_series(world.circles().iter().map(|c| {
                let ring: Vec<(f64, f64)> = (0..=36)
                    .map(|k| {
                        let p =
                            c.center + heading(k as f64 * std::f64::consts::TAU / 36.0) * c.radius;
                        (p.x, p.y)
                    })
                    .collect();
                PathElement::new(ring, BLACK.stroke_width(2))
            }))
            .map_err(failed)?;
        for grid in world.grids() {
            chart
                .draw_series(blocks(grid).map(|(lo, hi)| Rectangle::new([lo, hi], BLACK.filled())))
                .map_err(failed)?;
        }
        let grouped = self.groups.len() > 1;
        for (g, (label, runs)) in self.groups.iter().enumerate() {
            for (k, run) in runs.iter().enumerate() {
                let colour = COLOURS[if grouped { g } else { k } % COLOURS.len()];
                let series = chart
                    .draw_series(LineSeries::new(
                        run.steps.iter().map(|s| (s.x, s.y)),
                        colour.stroke_width(1),
                    ))
                    .map_err(failed)?;
                if grouped && k == 0 {
                    series.label(label.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
                }
                // Where a run ended badly, a cross in its colour.
                if let (Some(last), true) = (run.steps.last(), run.outcome != Outcome::Reached) {
                    chart
                        .draw_series(std::iter::once(Cross::new(
                            (last.x, last.y),
                            4,
                            colour.stroke_width(2),
                        )))
                        .map_err(failed)?;
                }
            }
        }
        if grouped {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font((FONT, 12))
                .draw()
                .map_err(failed)?;
        }
        if let (false, Some(first)) = (grouped, self.runs().next()) {
            let half = scenario.sonar.cone_deg.to_radians() / 2.0;
            let every = (first.steps.len() / 5).max(1);
            for s in first.steps.iter().step_by(every) {
                for angle in &scenario.sonar.angles_deg {
                    let axis = s.theta + angle.to_radians();
                    let mount = Point::new(s.x, s.y) + heading(axis) * scenario.robot.body_radius_m;
                    let reach = 0.5;
                    let (a, b) = (
                        mount + heading(axis - half) * reach,
                        mount + heading(axis + half) * reach,
                    );
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![(a.x, a.y), (mount.x, mount.y), (b.x, b.y)],
                            CONE.stroke_width(1),
                        )))
                        .map_err(failed)?;
                }
            }
        }
        let (start, goal) = (scenario.start.position, scenario.goal);
        chart
            .draw_series(std::iter::once(Circle::new(
                (start.x, start.y),
                6,
                GREEN.filled(),
            )))
            .map_err(failed)?;
        chart
            .draw_series(std::iter::once(Cross::new(
                (goal.x, goal.y),
                8,
                RED.stroke_width(3),
            )))
            .map_err(failed)?;
        Ok(())
    }
}

/// The occupied blocks of a grid as (lower-left, upper-right) corners in metres.
fn blocks(grid: &Grid) -> impl Iterator<Item = ((f64, f64), (f64, f64))> + '_ {
    let side = grid.width.max(grid.height).div_ceil(MAX_BLOCKS).max(1);
    let (rows, cols) = (grid.height.div_ceil(side), grid.width.div_ceil(side));
    (0..rows)
        .flat_map(move |r| (0..cols).map(move |c| (r, c)))
        .filter(move |&(r, c)| {
            (r * side..((r + 1) * side).min(grid.height)).any(|row| {
                (c * side..((c + 1) * side).min(grid.width))
                    .any(|col| grid.occupied[row * grid.width + col])
            })
        })
        .map(move |(r, c)| {
            let size = side as f64 * grid.resolution;
            let (x, y) = (
                grid.origin.x + c as f64 * size,
                grid.origin.y + r as f64 * size,
            );
            ((x, y), (x + size, y + size))
        })
}
