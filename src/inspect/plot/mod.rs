//! The pictures of a controller, each a `sim::plot::Drawing` rendered as SVG
//! and PNG: a variable's terms (`terms`), a control surface (`surface`), and
//! one decision's fusion (`fusion`).

pub mod fusion;
pub mod surface;
pub mod terms;

use plotters::style::RGBColor;

/// Distinct colours for the terms of a variable (and behaviours), cycled.
pub const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
];

pub fn colour(k: usize) -> RGBColor {
    COLOURS[k % COLOURS.len()]
}

/// A number for a label: at most 3 decimals, trailing zeros trimmed.
pub fn short(value: f64) -> String {
    let text = format!("{value:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match text {
        "-0" => "0".to_string(),
        other => other.to_string(),
    }
}
