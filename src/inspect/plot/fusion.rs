//! One decision drawn the way the paper's sections 2.2-2.3 explain it. One
//! column per output, one row per behaviour in priority order: each fired
//! rule's consequent clipped at its strength (eq. 9), the behaviour's
//! aggregated set (eq. 10) in black, and, for the lexicographic fusion, the
//! points still in the running after that behaviour's stage shaded green
//! (eq. 17: each behaviour keeps only its maxima among what the ones above
//! it left). The last row shows what remains and the chosen value with the
//! tie-break. A blend shows each behaviour's weight and the combined set or
//! values; an imported engine's aggregate fusion its sets and the value.

use super::{colour, short};
use crate::compile::Tables;
use crate::engine::{StageOutcome, Trace};
use crate::fuzzy::{Combine, Vocabulary};
use crate::sim::plot::{Drawing, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One panel: a behaviour's part in one output, or the final choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    pub heading: String,
    /// Clipped consequents: label and the set over the grid.
    pub rules: Vec<(String, Vec<f64>)>,
    /// The aggregated (or combined) set, when there is one.
    pub set: Option<Vec<f64>>,
    /// Grid intervals still in the running after this panel's stage.
    pub remaining: Vec<[f64; 2]>,
    /// A value marked with a vertical line, and its label.
    pub value: Option<(f64, String)>,
}

/// The whole figure: per output its grid and its panels (one per row).
#[derive(Debug, Clone, PartialEq)]
pub struct FusionView {
    pub title: String,
    /// `lexicographic`, `blend` or `aggregate`.
    pub strategy: &'static str,
    pub columns: Vec<(String, Vec<f64>, Vec<Panel>)>,
}

/// Rules firing below this are not drawn.
const DRAWN_AT_LEAST: f64 = 1e-3;

impl FusionView {
    pub fn new(tables: &Tables, trace: &Trace) -> FusionView {
        let inputs: Vec<String> = trace
            .inputs
            .iter()
            .map(|i| format!("{} = {}", i.name, short(i.used)))
            .collect();
        let decided: Vec<String> = trace
            .outputs
            .iter()
            .map(|o| format!("{} = {}", o.name, short(o.value)))
            .collect();
        let strategy = if tables.blend.is_some() {
            "blend"
        } else if tables.aggregate.is_some() {
            "aggregate"
        } else {
            "lexicographic"
        };
        let title = format!(
            "{} fusion at {}: {}",
            strategy,
            inputs.join(", "),
            decided.join(", ")
        );
        let columns = tables
            .outputs
            .iter()
            .enumerate()
            .map(|(o, output)| {
                (
                    output.name.clone(),
                    output.grid.clone(),
                    panels(tables, trace, o),
                )
            })
            .collect();
        FusionView {
            title,
            strategy,
            columns,
        }
    }
}

/// The behaviours' panels of output `o`, then the final one.
fn panels(tables: &Tables, trace: &Trace, o: usize) -> Vec<Panel> {
    let output = &tables.outputs[o];
    let traced = &trace.outputs[o];
    let mut out = Vec::new();
    let mut remaining = vec![[
        output.grid.first().copied().unwrap_or(0.0),
        output.grid.last().copied().unwrap_or(0.0),
    ]];
    for (position, &b) in tables.priority.iter().enumerate() {
        let behaviour = &tables.behaviours[b];
        let bt = &trace.behaviours[b];
        let rules: Vec<(String, Vec<f64>)> = behaviour
            .outputs
            .iter()
            .filter(|r| r.output == o)
            .flat_map(|r| r.groups.iter())
            .flat_map(|g| g.rules.iter().map(move |&r| (r, g.term)))
            .filter_map(|(r, term)| {
                let h = bt.rules[r].strength;
                (h >= DRAWN_AT_LEAST).then(|| {
                    let clipped = output.samples[term].iter().map(|&s| s.min(h)).collect();
                    (
                        format!(
                            "{} ({} is {}) at {}",
                            bt.rules[r].label,
                            output.name,
                            output.term_names[term],
                            short(h)
                        ),
                        clipped,
                    )
                })
            })
            .collect();
        let set = bt
            .sets
            .iter()
            .find(|(n, _)| *n == output.name)
            .map(|(_, s)| s.clone());
        let state = if bt.active {
            format!("active (strongest rule {})", short(bt.strongest))
        } else {
            format!(
                "inactive (strongest rule {} < threshold {})",
                short(bt.strongest),
                short(bt.threshold)
            )
        };
        let mut heading = format!("{}. {}: {state}", position + 1, bt.name);
        if let Some(stage) = traced.stages.iter().find(|s| s.behaviour == b) {
            let what = match stage.outcome {
                StageOutcome::Narrowed { max } => format!("keeps its maxima {}", short(max)),
                StageOutcome::KeptAll { max } => {
                    format!("flat at {} on what is left: keeps all", short(max))
                }
                StageOutcome::ZeroOnRemaining => "zero on what is left: keeps all".into(),
                StageOutcome::NotTakingPart => "takes no part".into(),
                StageOutcome::AlreadyUnique => "one value already left".into(),
            };
            heading.push_str(&format!("; {what}: {} points left", stage.remaining_points));
            remaining = stage.remaining.clone();
        }
        if let Some(blend) = &traced.blend
            && let Some(share) = blend.shares.iter().find(|s| s.behaviour == b)
        {
            heading.push_str(&format!("; weight {}", short(share.weight)));
            if let Some(v) = share.value {
                heading.push_str(&format!(", value {}", short(v)));
            }
        }
        let shows_remaining = !traced.stages.is_empty();
        out.push(Panel {
            heading,
            rules,
            // An imported engine's trace has no sets (its norms aggregate per output).
            set: set.filter(|s| !s.is_empty() && tables.aggregate.is_none()),
            remaining: if shows_remaining {
                remaining.clone()
            } else {
                Vec::new()
            },
            value: None,
        });
    }
    let (heading, set) = match &traced.blend {
        Some(blend) => match blend.combine {
            Combine::Sets => (
                format!(
                    "combined: max over behaviours of min(weight, set), then {}",
                    blend.defuzzifier.name()
                ),
                blend.combined.clone(),
            ),
            Combine::Values => (
                format!(
                    "{} of each set, then the weighted mean",
                    blend.defuzzifier.name()
                ),
                None,
            ),
        },
        None if tables.aggregate.is_some() => (
            "the imported engine's aggregation and defuzzifier".into(),
            None,
        ),
        None => (
            format!(
                "what is left after every behaviour; tie-break {}",
                traced.tiebreak.name()
            ),
            None,
        ),
    };
    out.push(Panel {
        heading,
        rules: Vec::new(),
        set,
        remaining: if traced.stages.is_empty() {
            Vec::new()
        } else {
            remaining
        },
        value: Some((
            traced.value,
            format!("{}* = {}", output.name, short(traced.value)),
        )),
    });
    out
}

impl FusionView {
    /// How to read the figure.
    fn legend(&self) -> [&'static str; 2] {
        let first = "Coloured: each fired rule's consequent clipped at the rule's strength. Black: the behaviour's set, their maximum.";
        let second = match self.strategy {
            "lexicographic" => {
                "Green: the values still allowed after this behaviour (each keeps the best of what those above it left). Red: the decision."
            }
            "blend" => {
                "Last row: the behaviours' sets or values combined by their weights, then defuzzified. Red: the decision."
            }
            _ => {
                "Last row: the value the imported engine's aggregation and defuzzifier give. Red: the decision."
            }
        };
        [first, second]
    }
}

impl Drawing for FusionView {
    fn size(&self) -> (u32, u32) {
        let rows = self.columns.iter().map(|c| c.2.len()).max().unwrap_or(1) as u32;
        (620 * self.columns.len().max(1) as u32, 64 + 190 * rows)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let failed = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(failed)?;
        let (top, body) = root.split_vertically(64);
        top.draw(&Text::new(self.title.clone(), (10, 6), (FONT, 15)))
            .map_err(failed)?;
        let grey = (FONT, 12).into_font().color(&RGBColor(80, 80, 80));
        for (k, line) in self.legend().into_iter().enumerate() {
            top.draw(&Text::new(line, (10, 28 + 16 * k as i32), grey.clone()))
                .map_err(failed)?;
        }
        let columns = body.split_evenly((1, self.columns.len().max(1)));
        for ((_, grid, panels), area) in self.columns.iter().zip(&columns) {
            let rows = area.split_evenly((panels.len().max(1), 1));
            for (panel, cell) in panels.iter().zip(&rows) {
                draw_panel(cell, grid, panel)?;
            }
        }
        Ok(())
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    grid: &[f64],
    panel: &Panel,
) -> Result<(), String> {
    let failed = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (Some(&lo), Some(&hi)) = (grid.first(), grid.last()) else {
        area.draw(&Text::new(
            format!("{} (no grid to draw)", panel.heading),
            (10, 10),
            (FONT, 12),
        ))
        .map_err(failed)?;
        return Ok(());
    };
    let hi = if hi > lo { hi } else { lo + 1.0 };
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.heading, (FONT, 12))
        .margin(6)
        .x_label_area_size(20)
        .y_label_area_size(30)
        .build_cartesian_2d(lo..hi, 0.0..1.05)
        .map_err(failed)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .y_labels(3)
        .label_style((FONT, 10))
        .draw()
        .map_err(failed)?;
    let kept = RGBColor(200, 235, 200);
    chart
        .draw_series(panel.remaining.iter().map(|&[a, b]| {
            // A single point is drawn as a thin band so that it shows.
            let pad = if b > a { 0.0 } else { (hi - lo) / 300.0 };
            Rectangle::new([(a - pad, 0.0), (b + pad, 1.05)], kept.filled())
        }))
        .map_err(failed)?;
    for (k, (label, set)) in panel.rules.iter().enumerate() {
        let c = colour(k);
        chart
            .draw_series(LineSeries::new(
                grid.iter().copied().zip(set.iter().copied()),
                c.stroke_width(1),
            ))
            .map_err(failed)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], c));
    }
    if let Some(set) = &panel.set {
        chart
            .draw_series(LineSeries::new(
                grid.iter().copied().zip(set.iter().copied()),
                BLACK.stroke_width(2),
            ))
            .map_err(failed)?;
    }
    if let Some((x, label)) = &panel.value
        && x.is_finite()
    {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(*x, 0.0), (*x, 1.05)],
                RED.stroke_width(2),
            )))
            .map_err(failed)?;
        chart
            .draw_series(std::iter::once(Text::new(
                label.clone(),
                (*x, 0.95),
                (FONT, 13).into_font().color(&RED),
            )))
            .map_err(failed)?;
    }
    if !panel.rules.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 10))
            .background_style(WHITE.mix(0.8))
            .border_style(RGBColor(200, 200, 200))
            .draw()
            .map_err(failed)?;
    }
    Ok(())
}
