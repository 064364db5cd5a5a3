//! A control surface, like MATLAB's gensurf: one output over two inputs,
//! the others held, as a heatmap of one rectangle per grid cell (no
//! interpolation, so the lexicographic fusion's jumps stay jumps) with a
//! colour bar.

use super::short;
use crate::engine::Engine;
use crate::sim::plot::{Drawing, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    pub title: String,
    pub x_name: String,
    pub y_name: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    /// `values[j][i]`: the output at `(xs[i], ys[j])`; NaN where nothing fired.
    pub values: Vec<Vec<f64>>,
}

/// Which inputs and output a surface shows and where the others are held.
pub struct Request<'a> {
    pub x: usize,
    pub y: usize,
    pub output: usize,
    /// Every input's value (x and y are overwritten).
    pub held: &'a [f64],
    pub points: usize,
}

impl Surface {
    /// Decides the grid of `request.points` x `request.points` points.
    pub fn compute(engine: &mut Engine, request: &Request) -> Surface {
        let tables = engine.tables().clone();
        let output = request.output;
        let name = tables.outputs[output].name.clone();
        Surface::sample(&tables, request, &name, |point| {
            engine.decide(point).map_or(f64::NAN, |d| d[output])
        })
    }

    /// The grid of `request` over `tables`' inputs, each point's value from
    /// `value` (given every input in `tables`' order); `what` names it.
    pub fn sample(
        tables: &crate::compile::Tables,
        request: &Request,
        what: &str,
        mut value: impl FnMut(&[f64]) -> f64,
    ) -> Surface {
        let (ix, iy) = (&tables.inputs[request.x], &tables.inputs[request.y]);
        let xs = super::super::space::axis(ix.min, ix.max, request.points);
        let ys = super::super::space::axis(iy.min, iy.max, request.points);
        let mut point = request.held.to_vec();
        let values = ys
            .iter()
            .map(|&y| {
                xs.iter()
                    .map(|&x| {
                        point[request.x] = x;
                        point[request.y] = y;
                        value(&point)
                    })
                    .collect()
            })
            .collect();
        let held: Vec<String> = tables
            .inputs
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != request.x && i != request.y)
            .map(|(i, input)| format!("{} = {}", input.name, short(request.held[i])))
            .collect();
        let title = if held.is_empty() {
            format!("{what} over {} and {}", ix.name, iy.name)
        } else {
            format!(
                "{what} over {} and {} ({})",
                ix.name,
                iy.name,
                held.join(", ")
            )
        };
        Surface {
            title,
            x_name: ix.name.clone(),
            y_name: iy.name.clone(),
            xs,
            ys,
            values,
        }
    }

    /// The surface as CSV: `x,y,value` per point, x fastest.
    pub fn csv(&self, output: &str) -> String {
        let mut text = format!("{},{},{output}\n", self.x_name, self.y_name);
        for (j, &y) in self.ys.iter().enumerate() {
            for (i, &x) in self.xs.iter().enumerate() {
                text.push_str(&format!("{x},{y},{}\n", self.values[j][i]));
            }
        }
        text
    }

    /// The smallest and largest value that is not NaN.
    pub fn range(&self) -> Option<(f64, f64)> {
        let finite = self.values.iter().flatten().filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
        (lo <= hi).then_some((lo, hi))
    }
}

/// Viridis at `t` in [0, 1], from five of its stops.
pub fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let at = t * (STOPS.len() - 1) as f64;
    let k = (at.floor() as usize).min(STOPS.len() - 2);
    let f = at - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Where NaN (nothing fired) is drawn.
const NOTHING: RGBColor = RGBColor(200, 200, 200);

/// The edges of the cells around sorted points: midway between neighbours,
/// the ends half a cell out.
fn edges(points: &[f64]) -> Vec<f64> {
    match points {
        [] => Vec::new(),
        [only] => vec![only - 0.5, only + 0.5],
        _ => {
            let mut e = Vec::with_capacity(points.len() + 1);
            e.push(points[0] - (points[1] - points[0]) / 2.0);
            for w in points.windows(2) {
                e.push((w[0] + w[1]) / 2.0);
            }
            let n = points.len();
            e.push(points[n - 1] + (points[n - 1] - points[n - 2]) / 2.0);
            e
        }
    }
}

impl Drawing for Surface {
    fn size(&self) -> (u32, u32) {
        (900, 640)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let failed = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(failed)?;
        let (main, bar) = root.split_horizontally(760);
        let (xe, ye) = (edges(&self.xs), edges(&self.ys));
        let (Some(&x0), Some(&x1), Some(&y0), Some(&y1)) =
            (xe.first(), xe.last(), ye.first(), ye.last())
        else {
            return Ok(());
        };
        let (lo, hi) = self.range().unwrap_or((0.0, 1.0));
        let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        let mut chart = ChartBuilder::on(&main)
            .caption(&self.title, (FONT, 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(self.x_name.as_str())
            .y_desc(self.y_name.as_str())
            .label_style((FONT, 12))
            .draw()
            .map_err(failed)?;
        let cells = self.values.iter().enumerate().flat_map(|(j, row)| {
            let (xe, ye) = (&xe, &ye);
            row.iter().enumerate().map(move |(i, &v)| {
                let fill = if v.is_nan() {
                    NOTHING
                } else {
                    viridis(scale(v))
                };
                Rectangle::new([(xe[i], ye[j]), (xe[i + 1], ye[j + 1])], fill.filled())
            })
        });
        chart.draw_series(cells).map_err(failed)?;
        // The colour bar: 100 bands from the smallest value to the largest.
        let mut legend = ChartBuilder::on(&bar)
            .margin_top(40)
            .margin_bottom(48)
            .margin_right(60)
            .y_label_area_size(0)
            .right_y_label_area_size(50)
            .build_cartesian_2d(0.0..1.0, lo..if hi > lo { hi } else { lo + 1.0 })
            .map_err(failed)?;
        legend
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .label_style((FONT, 12))
            .draw()
            .map_err(failed)?;
        let top = if hi > lo { hi } else { lo + 1.0 };
        legend
            .draw_series((0..100).map(|k| {
                let a = lo + (top - lo) * k as f64 / 100.0;
                let b = lo + (top - lo) * (k + 1) as f64 / 100.0;
                Rectangle::new([(0.0, a), (1.0, b)], viridis(k as f64 / 99.0).filled())
            }))
            .map_err(failed)?;
        if self.values.iter().flatten().any(|v| v.is_nan()) {
            bar.draw(&Text::new("grey: nothing fired", (0, 620), (FONT, 11)))
                .map_err(failed)?;
        }
        Ok(())
    }
}
