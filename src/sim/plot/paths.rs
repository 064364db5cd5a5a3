//! The world with every run's path, the start, the target, each run's end
//! marked by its outcome, and the sonar cones of the first run at a few moments
//! (like the paper's Figures 10-13); a comparison as one panel per controller.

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

/// One scenario's paths: every run in its own colour with its end marked by
/// outcome, or, with several groups (one per controller), one panel each.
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

/// The mark at a run's end, one shape per outcome, at pixel `at` of `area`;
/// outlined in black, so that a mark stays visible on paths of its colour.
fn end_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    outcome: Outcome,
    at: (i32, i32),
    colour: RGBColor,
) -> Result<(), String> {
    let (x, y) = at;
    match outcome {
        Outcome::Reached => {
            area.draw(&Circle::new(at, 5, colour.filled()))
                .map_err(failed)?;
            area.draw(&Circle::new(at, 5, BLACK.stroke_width(1)))
                .map_err(failed)
        }
        Outcome::Collision => {
            area.draw(&Cross::new(at, 7, BLACK.stroke_width(5)))
                .map_err(failed)?;
            area.draw(&Cross::new(at, 6, colour.stroke_width(3)))
                .map_err(failed)
        }
        Outcome::Stuck => {
            let corners = [(x - 5, y - 5), (x + 5, y + 5)];
            area.draw(&Rectangle::new(corners, colour.filled()))
                .map_err(failed)?;
            area.draw(&Rectangle::new(corners, BLACK.stroke_width(1)))
                .map_err(failed)
        }
        Outcome::Timeout => {
            area.draw(&TriangleMarker::new(at, 7, colour.filled()))
                .map_err(failed)?;
            area.draw(&TriangleMarker::new(at, 7, BLACK.stroke_width(1)))
                .map_err(failed)
        }
    }
}

/// The legend's words for an outcome.
fn outcome_name(outcome: Outcome) -> &'static str {
    match outcome {
        Outcome::Reached => "reached",
        Outcome::Collision => "collision",
        Outcome::Stuck => "stuck",
        Outcome::Timeout => "timeout",
    }
}

const OUTCOMES: [Outcome; 4] = [
    Outcome::Reached,
    Outcome::Collision,
    Outcome::Stuck,
    Outcome::Timeout,
];

/// `15 runs: 6 reached, 9 stuck`.
fn tally(runs: &[&Run]) -> String {
    let counts: Vec<String> = OUTCOMES
        .iter()
        .map(|&o| (o, runs.iter().filter(|r| r.outcome == o).count()))
        .filter(|(_, n)| *n > 0)
        .map(|(o, n)| format!("{n} {}", outcome_name(o)))
        .collect();
    format!("{} runs: {}", runs.len(), counts.join(", "))
}

/// Panels per row of a comparison figure.
const PANELS_PER_ROW: usize = 3;
/// The size of one panel of a comparison figure, and of a single figure.
const PANEL_WIDTH: u32 = 520;
const SINGLE_WIDTH: u32 = 800;
/// Under each map: two rows of runs, a note, two rows of markers.
const LEGEND_HEIGHT: u32 = 100;
/// The markers' key is drawn in grey: a key, not a run.
const KEY: RGBColor = RGBColor(140, 140, 140);
/// The comparison figure's title above its panels.
const TITLE_HEIGHT: u32 = 36;

impl Paths<'_> {
    fn panel_height(&self, width: u32) -> u32 {
        let ((x0, x1), (y0, y1)) = self.extent();
        // Room under the map for the legend of runs and outcomes.
        ((width as f64 * (y1 - y0) / (x1 - x0)) as u32).clamp(200, 1600) + LEGEND_HEIGHT
    }

    /// One panel: the world, the runs of one group (each run its own
    /// colour, numbered in the legend), the ends marked by outcome.
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        title: &str,
        runs: &[&Run],
        cones: bool,
    ) -> Result<(), String> {
        let scenario = self.scenario;
        let ((x0, x1), (y0, y1)) = self.extent();
        let (_, height) = area.dim_in_pixel();
        let (map, legend) = area.split_vertically(height.saturating_sub(LEGEND_HEIGHT));
        let mut chart = ChartBuilder::on(&map)
            .caption(title, (FONT, 18))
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
        for (k, run) in runs.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(
                    run.steps.iter().map(|s| (s.x, s.y)),
                    colour.stroke_width(1),
                ))
                .map_err(failed)?;
        }
        // The ends over every path, in pixels of the plotting area.
        let plot = chart.plotting_area();
        let pixels = plot.strip_coord_spec();
        let (base_x, base_y) = pixels.get_base_pixel();
        for (k, run) in runs.iter().enumerate() {
            if let Some(last) = run.steps.last() {
                let (x, y) = plot.map_coordinate(&(last.x, last.y));
                let colour = COLOURS[k % COLOURS.len()];
                end_marker(&pixels, run.outcome, (x - base_x, y - base_y), colour)?;
            }
        }
        if let (true, Some(first)) = (cones, runs.first()) {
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
        draw_legend(&legend, runs, cones)
    }
}

/// Under the map: the runs by colour with their outcomes, then the markers
/// (start, target, one per outcome) and, when drawn, what the grey cones are.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    runs: &[&Run],
    cones: bool,
) -> Result<(), String> {
    let style = TextStyle::from((FONT, 12).into_font()).color(&BLACK);
    let (width, _) = area.dim_in_pixel();
    let columns = ((width as i32 - 20) / 130).max(1);
    let shown = runs.len().min(2 * columns as usize);
    for (k, run) in runs.iter().take(shown).enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let (x, y) = (
            10 + 130 * (k as i32 % columns),
            8 + 18 * (k as i32 / columns),
        );
        area.draw(&PathElement::new(
            vec![(x, y + 6), (x + 16, y + 6)],
            colour.stroke_width(2),
        ))
        .map_err(failed)?;
        end_marker(area, run.outcome, (x + 16, y + 6), colour)?;
        area.draw(&Text::new(
            format!("run {}: {}", k + 1, outcome_name(run.outcome)),
            (x + 26, y),
            style.clone(),
        ))
        .map_err(failed)?;
    }
    let mut y = 8 + 18 * ((shown as i32 + columns - 1) / columns);
    if shown < runs.len() {
        area.draw(&Text::new(
            format!(
                "(runs {}-{} in the same colours, in turn)",
                shown + 1,
                runs.len()
            ),
            (10, y),
            style.clone(),
        ))
        .map_err(failed)?;
        y += 18;
    }
    // The markers' key, left to right.
    let mut x = 10;
    // Each key is a marker and its words; one that would run past the edge
    // starts a new line.
    let width = width as i32;
    let place = |x: &mut i32, y: &mut i32, text: &str| {
        if *x > 10 && *x + 12 + 7 * text.len() as i32 > width - 10 {
            *x = 10;
            *y += 18;
        }
        (*x, *y)
    };
    let label = |x: &mut i32, y: i32, text: &str| -> Result<(), String> {
        area.draw(&Text::new(text.to_string(), (*x + 12, y), style.clone()))
            .map_err(failed)?;
        *x += 12 + 7 * text.len() as i32 + 18;
        Ok(())
    };
    let (at_x, at_y) = place(&mut x, &mut y, "start");
    area.draw(&Circle::new((at_x + 4, at_y + 6), 5, GREEN.filled()))
        .map_err(failed)?;
    label(&mut x, y, "start")?;
    let (at_x, at_y) = place(&mut x, &mut y, "target");
    area.draw(&Cross::new((at_x + 4, at_y + 6), 6, RED.stroke_width(3)))
        .map_err(failed)?;
    label(&mut x, y, "target")?;
    for outcome in OUTCOMES {
        let text = format!("end: {}", outcome_name(outcome));
        let (at_x, at_y) = place(&mut x, &mut y, &text);
        end_marker(area, outcome, (at_x + 4, at_y + 6), KEY)?;
        label(&mut x, y, &text)?;
    }
    if cones {
        let text = "sonar cones (run 1)";
        let (at_x, at_y) = place(&mut x, &mut y, text);
        area.draw(&PathElement::new(
            vec![
                (at_x - 2, at_y + 12),
                (at_x + 4, at_y + 2),
                (at_x + 10, at_y + 12),
            ],
            CONE.stroke_width(1),
        ))
        .map_err(failed)?;
        label(&mut x, y, text)?;
    }
    Ok(())
}

impl Drawing for Paths<'_> {
    fn size(&self) -> (u32, u32) {
        if self.groups.len() <= 1 {
            return (SINGLE_WIDTH, self.panel_height(SINGLE_WIDTH));
        }
        let columns = self.groups.len().min(PANELS_PER_ROW);
        let rows = self.groups.len().div_ceil(PANELS_PER_ROW);
        (
            PANEL_WIDTH * columns as u32,
            self.panel_height(PANEL_WIDTH) * rows as u32 + TITLE_HEIGHT,
        )
    }

    /// One controller: one map. Several (a comparison): small multiples, one
    /// panel per controller on the same axes, in the order given.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(failed)?;
        if self.groups.len() <= 1 {
            let runs = self
                .groups
                .first()
                .map(|(_, r)| r.as_slice())
                .unwrap_or(&[]);
            let title = format!("{}: {}", self.scenario.name, tally(runs));
            return self.draw_panel(root, &title, runs, true);
        }
        let columns = self.groups.len().min(PANELS_PER_ROW);
        let rows = self.groups.len().div_ceil(PANELS_PER_ROW);
        let root = root
            .titled(
                &format!("{}: one panel per controller", self.scenario.name),
                (FONT, 22),
            )
            .map_err(failed)?;
        let panels = root.split_evenly((rows, columns));
        for ((label, runs), panel) in self.groups.iter().zip(&panels) {
            let title = format!("{label}: {}", tally(runs));
            self.draw_panel(panel, &title, runs, false)?;
        }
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
