//! Plots of runs, drawn once per backend: SVG text and PNG bytes (the caller
//! writes the files). `paths`: the world with every run's path, the start, the
//! target and the sonar cones at a few moments (like the paper's Figures
//! 10-13). `velocities`: u(t) and omega(t) of one run (like Figure 15(b)).

mod paths;
mod velocities;

use plotters::coord::Shift;
use plotters::prelude::*;
use std::sync::Once;

pub use paths::Paths;
pub use velocities::Velocities;

/// One figure in both formats.
#[derive(Debug, Clone)]
pub struct Figure {
    pub svg: String,
    pub png: Vec<u8>,
}

/// Something that can draw itself on any plotters backend.
pub trait Drawing {
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// The family every plot asks for: the embedded font lays out and draws the
/// text in both formats (an SVG viewer draws it with its own sans-serif).
pub const FONT: &str = "sans-serif";

fn register_font() {
    static REGISTERED: Once = Once::new();
    REGISTERED.call_once(|| {
        // Embedded, so that PNGs need no system font. DejaVu Sans always parses.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// Draws `drawing` as SVG and as PNG.
pub fn render(drawing: &impl Drawing) -> Result<Figure, String> {
    // Both backends measure text with the registered font.
    register_font();
    let (width, height) = drawing.size();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(Figure {
        svg,
        png: encode_png(&rgb, width, height)?,
    })
}

fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, String> {
    let mut png = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut png, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(rgb).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(png)
}

/// Turns a plotters error into the message the caller shows.
fn failed<E: std::fmt::Display>(error: E) -> String {
    error.to_string()
}
