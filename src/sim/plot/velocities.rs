//! u(t) and omega(t) of one run (like the paper's Figure 15(b)): each on its
//! own labelled axis, drawn as the held steps the robot was commanded (a
//! command holds until the next control step).

use super::{Drawing, FONT, failed};
use crate::sim::run::{Run, Step};
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Velocities<'a> {
    pub name: &'a str,
    pub run: &'a Run,
}

/// One command's axis: its label, how to read it, its colour, and whether it
/// is the bottom panel (which carries the time axis).
struct Panel {
    label: &'static str,
    value: fn(&Step) -> f64,
    colour: RGBColor,
    last: bool,
}

/// The staircase of one command: each value from its step's time to the next one's.
fn held(steps: &[Step], value: fn(&Step) -> f64, t_end: f64) -> Vec<(f64, f64)> {
    let mut points = Vec::with_capacity(2 * steps.len());
    for (k, step) in steps.iter().enumerate() {
        let until = steps.get(k + 1).map_or(t_end, |next| next.t);
        points.push((step.t, value(step)));
        points.push((until, value(step)));
    }
    points
}

/// A value range with some room around it, never empty.
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    let room = ((hi - lo) * 0.1).max(0.05);
    (lo - room, hi + room)
}

impl Drawing for Velocities<'_> {
    fn size(&self) -> (u32, u32) {
        (800, 500)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let steps = &self.run.steps;
        let period = match steps.as_slice() {
            [a, b, ..] => b.t - a.t,
            _ => 0.1,
        };
        let t_end = steps.last().map_or(1.0, |s| s.t + period).max(0.1);
        root.fill(&WHITE).map_err(failed)?;
        let root = root
            .titled(
                &format!(
                    "{}: the commands of one run, held for each control period",
                    self.name
                ),
                (FONT, 18),
            )
            .map_err(failed)?;
        let (top, bottom) = root.split_vertically(230);
        let panels = [
            (
                &top,
                Panel {
                    label: "u (m/s)",
                    value: |s: &Step| s.u,
                    colour: BLUE,
                    last: false,
                },
            ),
            (
                &bottom,
                Panel {
                    label: "omega (rad/s)",
                    value: |s: &Step| s.omega,
                    colour: RED,
                    last: true,
                },
            ),
        ];
        for (
            area,
            Panel {
                label,
                value,
                colour,
                last,
            },
        ) in panels
        {
            let (lo, hi) = padded(steps.iter().map(value));
            let mut chart = ChartBuilder::on(area)
                .margin(10)
                .x_label_area_size(if last { 30 } else { 10 })
                .y_label_area_size(55)
                .build_cartesian_2d(0.0..t_end, lo..hi)
                .map_err(failed)?;
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(label).label_style((FONT, 12));
            if last {
                mesh.x_desc("t (s)");
            } else {
                mesh.x_label_formatter(&|_| String::new());
            }
            mesh.draw().map_err(failed)?;
            chart
                .draw_series(LineSeries::new(
                    held(steps, value, t_end),
                    colour.stroke_width(2),
                ))
                .map_err(failed)?;
        }
        Ok(())
    }
}
