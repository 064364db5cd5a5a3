//! u(t) and omega(t) of one run (like the paper's Figure 15(b)).

use super::{Drawing, FONT, failed};
use crate::sim::run::Run;
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Velocities<'a> {
    pub name: &'a str,
    pub run: &'a Run,
}

impl Drawing for Velocities<'_> {
    fn size(&self) -> (u32, u32) {
        (800, 400)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let steps = &self.run.steps;
        let t_max = steps.last().map(|s| s.t).unwrap_or(1.0).max(0.1);
        let (lo, hi) = steps.iter().fold((0.0f64, 0.0f64), |(a, b), s| {
            (a.min(s.u).min(s.omega), b.max(s.u).max(s.omega))
        });
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!("{}: u (m/s, blue) and omega (rad/s, red)", self.name),
                (FONT, 18),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..t_max, (lo - 0.2)..(hi + 0.2))
            .map_err(failed)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .label_style((FONT, 12))
            .draw()
            .map_err(failed)?;
        chart
            .draw_series(LineSeries::new(steps.iter().map(|s| (s.t, s.u)), &BLUE))
            .map_err(failed)?;
        chart
            .draw_series(LineSeries::new(steps.iter().map(|s| (s.t, s.omega)), &RED))
            .map_err(failed)?;
        Ok(())
    }
}
