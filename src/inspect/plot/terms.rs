//! One variable's terms over its universe: each term's curve, labelled at its
//! peak; the points where two terms cross, marked with their degree; for an
//! output, its sampling grid (the engine sees the terms only there); and an
//! input's value, when one is given, as a line with each term's degree.

use super::{colour, short};
use crate::compile::Tables;
use crate::sim::plot::{Drawing, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A variable's terms, ready to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Terms {
    /// `d_l (input)`.
    pub title: String,
    pub min: f64,
    pub max: f64,
    /// Per term its name and its curve as (x, degree) points.
    pub curves: Vec<(String, Vec<(f64, f64)>)>,
    /// Where two terms cross: (x, degree).
    pub crossings: Vec<(f64, f64)>,
    /// An output's grid points (empty for an input).
    pub grid: Vec<f64>,
    /// An input's given value and each term's degree there.
    pub value: Option<(f64, Vec<f64>)>,
}

/// Samples of an input's curve.
const CURVE_POINTS: usize = 801;

impl Terms {
    /// Input `i` of `tables`, with the value `at` drawn when given.
    pub fn input(tables: &Tables, i: usize, at: Option<f64>) -> Terms {
        let input = &tables.inputs[i];
        let shapes = &tables.input_terms[input.first_term..][..input.term_names.len()];
        let xs = super::super::space::axis(input.min, input.max, CURVE_POINTS);
        let curves: Vec<(String, Vec<(f64, f64)>)> = input
            .term_names
            .iter()
            .zip(shapes)
            .map(|(name, shape)| {
                (
                    name.clone(),
                    xs.iter().map(|&x| (x, shape.membership(x))).collect(),
                )
            })
            .collect();
        let value = at.map(|x| {
            let x = crate::engine::clamp(x, input.min, input.max);
            (x, shapes.iter().map(|s| s.membership(x)).collect())
        });
        Terms {
            title: format!(
                "input {}: terms over [{}, {}]",
                input.name,
                short(input.min),
                short(input.max)
            ),
            min: input.min,
            max: input.max,
            crossings: crossings(&curves),
            curves,
            grid: Vec::new(),
            value,
        }
    }

    /// Output `o` of `tables`: its terms as the engine samples them on the grid.
    pub fn output(tables: &Tables, o: usize) -> Terms {
        let output = &tables.outputs[o];
        let curves: Vec<(String, Vec<(f64, f64)>)> = if output.grid.is_empty() {
            // A weighted output (Takagi-Sugeno, Tsukamoto) has no grid: its terms as shapes.
            let xs = super::super::space::axis(output.min, output.max, CURVE_POINTS);
            output
                .term_names
                .iter()
                .zip(&output.shapes)
                .map(|(n, s)| {
                    (
                        n.clone(),
                        xs.iter().map(|&x| (x, s.membership(x))).collect(),
                    )
                })
                .collect()
        } else {
            output
                .term_names
                .iter()
                .zip(&output.samples)
                .map(|(n, samples)| {
                    (
                        n.clone(),
                        output
                            .grid
                            .iter()
                            .copied()
                            .zip(samples.iter().copied())
                            .collect(),
                    )
                })
                .collect()
        };
        let grid_note = if output.grid.is_empty() {
            "no grid (weighted)".to_string()
        } else {
            format!(
                "{} grid points, step {}",
                output.grid.len(),
                short(output.step)
            )
        };
        Terms {
            title: format!(
                "output {}: terms over [{}, {}], {grid_note}",
                output.name,
                short(output.min),
                short(output.max)
            ),
            min: output.min,
            max: output.max,
            crossings: crossings(&curves),
            curves,
            grid: output.grid.clone(),
            value: None,
        }
    }
}

/// Where two curves sampled at the same points cross (their difference
/// changes sign, or is 0) at a degree above 0.01, the crossing interpolated
/// between samples; one mark per crossing.
fn crossings(curves: &[(String, Vec<(f64, f64)>)]) -> Vec<(f64, f64)> {
    let mut found: Vec<(f64, f64)> = Vec::new();
    for a in 0..curves.len() {
        for b in a + 1..curves.len() {
            let (p, q) = (&curves[a].1, &curves[b].1);
            for k in 1..p.len().min(q.len()) {
                let before = p[k - 1].1 - q[k - 1].1;
                let after = p[k].1 - q[k].1;
                // A crossing on a sample (symmetric terms on a grid) is a zero after a non-zero.
                if before == 0.0 || (after != 0.0 && before.signum() == after.signum()) {
                    continue;
                }
                let t = before / (before - after);
                let x = p[k - 1].0 + t * (p[k].0 - p[k - 1].0);
                let y = p[k - 1].1 + t * (p[k].1 - p[k - 1].1);
                if y > 0.01 {
                    found.push((x, y));
                }
            }
        }
    }
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    found
}

impl Drawing for Terms {
    fn size(&self) -> (u32, u32) {
        (900, 420)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let failed = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(failed)?;
        let span = (self.max - self.min).abs().max(1e-9);
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FONT, 18))
            .margin(12)
            .x_label_area_size(34)
            .y_label_area_size(44)
            .build_cartesian_2d(self.min..self.min + span, -0.08..1.18)
            .map_err(failed)?;
        chart
            .configure_mesh()
            .x_desc("value")
            .y_desc("degree")
            .label_style((FONT, 12))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(failed)?;
        // The sampling grid: a tick per point (every k-th on a dense grid).
        if !self.grid.is_empty() {
            let every = self.grid.len().div_ceil(400).max(1);
            let tick = RGBColor(150, 150, 150);
            chart
                .draw_series(
                    self.grid
                        .iter()
                        .step_by(every)
                        .map(|&x| PathElement::new(vec![(x, -0.08), (x, -0.04)], tick)),
                )
                .map_err(failed)?;
        }
        for (k, (name, points)) in self.curves.iter().enumerate() {
            let c = colour(k);
            chart
                .draw_series(LineSeries::new(points.iter().copied(), c.stroke_width(2)))
                .map_err(failed)?;
            // The label sits above the peak (the middle of its highest points).
            let top = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
            let highest: Vec<f64> = points
                .iter()
                .filter(|p| p.1 >= top - 1e-9)
                .map(|p| p.0)
                .collect();
            let at = highest.iter().sum::<f64>() / highest.len().max(1) as f64;
            chart
                .draw_series(std::iter::once(Text::new(
                    name.clone(),
                    (at, top.clamp(0.0, 1.0) + 0.07),
                    (FONT, 15).into_font().color(&c),
                )))
                .map_err(failed)?;
        }
        for &(x, y) in &self.crossings {
            chart
                .draw_series([
                    EmptyElement::at((x, y)) + Circle::new((0, 0), 4, BLACK.stroke_width(1))
                ])
                .map_err(failed)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    short(y),
                    (x, y - 0.06),
                    (FONT, 11).into_font().color(&RGBColor(60, 60, 60)),
                )))
                .map_err(failed)?;
        }
        if let Some((x, degrees)) = &self.value {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(*x, -0.02), (*x, 1.1)],
                    BLACK.stroke_width(2),
                )))
                .map_err(failed)?;
            for (k, &d) in degrees.iter().enumerate() {
                chart
                    .draw_series([
                        EmptyElement::at((*x, d)) + Circle::new((0, 0), 4, colour(k).filled())
                    ])
                    .map_err(failed)?;
            }
            let listed: Vec<String> = self
                .curves
                .iter()
                .zip(degrees)
                .map(|((n, _), d)| format!("{n} {}", short(*d)))
                .collect();
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("at {}: {}", short(*x), listed.join(", ")),
                    (*x, 1.14),
                    (FONT, 13),
                )))
                .map_err(failed)?;
        }
        Ok(())
    }
}
