//! The score per generation of a tuning run: each generation's best and
//! median, the best so far, and the original's score as a line.

use super::Generation;
use crate::sim::plot::{Drawing, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Scores<'a> {
    pub history: &'a [Generation],
    pub original: f64,
}

impl Drawing for Scores<'_> {
    fn size(&self) -> (u32, u32) {
        (800, 450)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let failed = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        // Infeasible candidates score 1000 and more: the plot shows the feasible range.
        let shown = |v: f64| v.is_finite() && v < super::INFEASIBLE;
        let values: Vec<f64> = self
            .history
            .iter()
            .flat_map(|g| [g.best, g.median, g.best_so_far])
            .chain([self.original])
            .filter(|v| shown(*v))
            .collect();
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
        let pad = ((hi - lo) * 0.1).max(1e-3);
        let generations = self.history.len().max(1) as f64;
        root.fill(&WHITE).map_err(failed)?;
        let mut chart = ChartBuilder::on(root)
            .caption(
                "score per generation (lower is better): best (blue), median (grey), best so far (red), original (black)",
                (FONT, 14),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..generations + 0.5, (lo - pad)..(hi + pad))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("generation")
            .y_desc("score")
            .label_style((FONT, 12))
            .draw()
            .map_err(|e| e.to_string())?;
        let series = |pick: fn(&Generation) -> f64| {
            self.history
                .iter()
                .filter(move |g| shown(pick(g)))
                .map(move |g| (g.index as f64, pick(g)))
                .collect::<Vec<_>>()
        };
        chart
            .draw_series(LineSeries::new(
                [(0.0, self.original), (generations + 0.5, self.original)],
                &BLACK,
            ))
            .map_err(|e| e.to_string())?;
        for (points, colour) in [
            (series(|g| g.median), RGBColor(150, 150, 150)),
            (series(|g| g.best), BLUE),
            (series(|g| g.best_so_far), RED),
        ] {
            chart
                .draw_series(LineSeries::new(points.clone(), &colour))
                .map_err(|e| e.to_string())?;
            chart
                .draw_series(
                    points
                        .into_iter()
                        .map(|p| Circle::new(p, 3, colour.filled())),
                )
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}
