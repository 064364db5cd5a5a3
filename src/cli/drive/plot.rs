//! `bbfm replay --plot`: both command streams over time, u above and omega
//! below, the recorded one and the one the new rule file decides.

use crate::sim::plot::{Drawing, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One command: (t, u, omega).
pub type Sample = (f64, f64, f64);

pub struct Streams {
    pub title: String,
    pub recorded: Vec<Sample>,
    pub new: Vec<Sample>,
    pub new_name: String,
}

const RECORDED: RGBColor = RGBColor(31, 119, 180);
const NEW: RGBColor = RGBColor(214, 39, 40);

fn failed<E: std::fmt::Display>(error: E) -> String {
    error.to_string()
}

impl Streams {
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        what: &str,
        value: fn(&Sample) -> f64,
    ) -> Result<(), String> {
        let all = self.recorded.iter().chain(&self.new);
        let t_max = all.clone().map(|s| s.0).fold(0.1f64, f64::max);
        let (lo, hi) = all
            .map(value)
            .fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        let pad = ((hi - lo) * 0.08).max(0.05);
        let mut chart = ChartBuilder::on(area)
            .caption(what, (FONT, 16))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(44)
            .build_cartesian_2d(0.0..t_max, (lo - pad)..(hi + pad))
            .map_err(failed)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .label_style((FONT, 12))
            .draw()
            .map_err(failed)?;
        chart
            .draw_series(LineSeries::new(
                self.recorded.iter().map(|s| (s.0, value(s))),
                RECORDED.stroke_width(2),
            ))
            .map_err(failed)?
            .label("recorded")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], RECORDED.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                self.new.iter().map(|s| (s.0, value(s))),
                NEW.stroke_width(1),
            ))
            .map_err(failed)?
            .label(self.new_name.as_str())
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], NEW.stroke_width(1)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(failed)
    }
}

impl Drawing for Streams {
    fn size(&self) -> (u32, u32) {
        (900, 620)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(failed)?;
        let root = root.titled(&self.title, (FONT, 18)).map_err(failed)?;
        let panels = root.split_evenly((2, 1));
        self.panel(&panels[0], "u (m/s)", |s| s.1)?;
        self.panel(&panels[1], "omega (rad/s)", |s| s.2)
    }
}
