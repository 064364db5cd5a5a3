//! Plots as SVG text (the caller writes the files): the world with every
//! run's path, the start, the target and the sonar cones at a few moments
//! (like the paper's Figures 10-13), and u(t), omega(t) of one run (like
//! Figure 15(b)).

use super::geometry::{Point, heading};
use super::run::Run;
use super::scenario::Scenario;
use plotters::prelude::*;

const COLOURS: [RGBColor; 6] = [BLUE, RED, GREEN, MAGENTA, CYAN, RGBColor(200, 120, 0)];

/// The map with paths, or a message saying why it could not be drawn.
pub fn paths_svg(scenario: &Scenario, runs: &[&Run]) -> Result<String, String> {
    let mut points: Vec<Point> = vec![scenario.start.position, scenario.goal];
    points.extend(
        runs.iter()
            .flat_map(|r| r.steps.iter().map(|s| Point::new(s.x, s.y))),
    );
    if let Some((lo, hi)) = scenario.world.bounds() {
        points.push(lo);
        points.push(hi);
    }
    let (min_x, max_x) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.x), b.max(p.x))
        });
    let (min_y, max_y) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.y), b.max(p.y))
        });
    let pad = 0.3;
    let (w, h) = (
        (max_x - min_x + 2.0 * pad).max(1.0),
        (max_y - min_y + 2.0 * pad).max(1.0),
    );
    let size = (800u32, ((800.0 * h / w) as u32).clamp(200, 1600));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&scenario.name, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(min_x - pad..max_x + pad, min_y - pad..max_y + pad)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .draw()
            .map_err(|e| e.to_string())?;
        let world = &scenario.world;
        chart
            .draw_series(world.segments.iter().map(|s| {
                PathElement::new(vec![(s.a.x, s.a.y), (s.b.x, s.b.y)], BLACK.stroke_width(2))
            }))
            .map_err(|e| e.to_string())?;
        for c in &world.circles {
            let ring: Vec<(f64, f64)> = (0..=36)
                .map(|k| {
                    let p = c.center + heading(k as f64 * std::f64::consts::TAU / 36.0) * c.radius;
                    (p.x, p.y)
                })
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    ring,
                    BLACK.stroke_width(2),
                )))
                .map_err(|e| e.to_string())?;
        }
        for g in &world.grids {
            let cells = (0..g.height)
                .flat_map(|row| (0..g.width).map(move |col| (row, col)))
                .filter(|(row, col)| g.occupied[row * g.width + col]);
            chart
                .draw_series(cells.map(|(row, col)| {
                    let (x, y) = (
                        g.origin.x + col as f64 * g.resolution,
                        g.origin.y + row as f64 * g.resolution,
                    );
                    Rectangle::new(
                        [(x, y), (x + g.resolution, y + g.resolution)],
                        BLACK.filled(),
                    )
                }))
                .map_err(|e| e.to_string())?;
        }
        for (k, run) in runs.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(
                    run.steps.iter().map(|s| (s.x, s.y)),
                    colour.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?;
        }
        // Sonar cones of the first run at five moments.
        if let Some(first) = runs.first() {
            let half = scenario.sonar.cone_deg.to_radians() / 2.0;
            let moments = first.steps.iter().step_by((first.steps.len() / 5).max(1));
            for s in moments {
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
                            RGBColor(150, 150, 150).stroke_width(1),
                        )))
                        .map_err(|e| e.to_string())?;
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
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(std::iter::once(Cross::new(
                (goal.x, goal.y),
                8,
                RED.stroke_width(3),
            )))
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// u(t) and omega(t) of one run.
pub fn velocities_svg(name: &str, run: &Run) -> Result<String, String> {
    let t_max = run.steps.last().map(|s| s.t).unwrap_or(1.0).max(0.1);
    let (lo, hi) = run.steps.iter().fold((0.0f64, 0.0f64), |(a, b), s| {
        (a.min(s.u).min(s.omega), b.max(s.u).max(s.omega))
    });
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 400)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("{name}: u (m/s, blue) and omega (rad/s, red)"),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..t_max, (lo - 0.2)..(hi + 0.2))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(LineSeries::new(run.steps.iter().map(|s| (s.t, s.u)), &BLUE))
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(LineSeries::new(
                run.steps.iter().map(|s| (s.t, s.omega)),
                &RED,
            ))
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
