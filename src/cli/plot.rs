//! `bbfm plot FILE [VAR...]` (each variable's terms) and `bbfm surface FILE
//! --x VAR --y VAR --output OUT` (a control surface), written as SVG or PNG.

use super::files::{format_value, load};
use super::sets::{clamping_notice, parse_sets};
use super::{OK, USAGE};
use crate::compile::Tables;
use crate::engine::Engine;
use crate::inspect::plot::surface::{Request, Surface};
use crate::inspect::plot::terms::Terms;
use crate::sim::plot::{Drawing, render};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Svg,
    Png,
}

#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    /// The rule file (or .fll, .fis, .fcl).
    file: PathBuf,
    /// The variables to draw (inputs or outputs); all of them when none is named.
    variables: Vec<String>,
    /// The folder the pictures are written to, one per variable (`VAR.svg`).
    #[arg(long, value_name = "DIR", default_value = ".")]
    out: PathBuf,
    #[arg(long, value_enum, default_value = "svg")]
    format: Format,
    /// An input's value, drawn as a line with each term's degree, e.g. `--set d_f=0.4`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
}

#[derive(clap::Args, Debug)]
pub struct SurfaceArgs {
    /// The rule file (or .fll, .fis, .fcl).
    file: PathBuf,
    /// The input along the horizontal axis.
    #[arg(long, value_name = "VAR")]
    x: String,
    /// The input along the vertical axis.
    #[arg(long, value_name = "VAR")]
    y: String,
    /// The output whose value is coloured.
    #[arg(long, value_name = "OUT")]
    output: String,
    /// The value of another input (default: the middle of its universe).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Points along each axis.
    #[arg(long, value_name = "N", default_value_t = 81, value_parser = clap::value_parser!(u32).range(2..=2000))]
    grid: u32,
    /// Print the surface as CSV (x, y, value) instead of drawing it.
    #[arg(long)]
    csv: bool,
    /// The picture to write, `.svg` or `.png`.
    #[arg(long, value_name = "FILE.svg|png", required_unless_present = "csv")]
    out: Option<PathBuf>,
}

/// Renders `drawing` and writes it to `path` in `format`.
pub fn write_picture(drawing: &impl Drawing, path: &Path, format: Format) -> u8 {
    let figure = match render(drawing) {
        Ok(figure) => figure,
        Err(error) => {
            fail!("cannot draw `{}`: {error}", path.display());
            return USAGE;
        }
    };
    let bytes = match format {
        Format::Svg => figure.svg.into_bytes(),
        Format::Png => figure.png,
    };
    match std::fs::write(path, bytes) {
        Ok(()) => {
            outln!("wrote {}", path.display());
            OK
        }
        Err(error) => {
            fail!("cannot write `{}`: {error}", path.display());
            USAGE
        }
    }
}

/// The format a picture's file name asks for, or a usage error.
pub fn format_of(path: &Path) -> Result<Format, u8> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "svg" => Ok(Format::Svg),
        Some(e) if e == "png" => Ok(Format::Png),
        _ => {
            fail!(
                "`{}`: a picture is written as .svg or .png; end the name with one",
                path.display()
            );
            Err(USAGE)
        }
    }
}

fn input_named(tables: &Tables, name: &str) -> Result<usize, u8> {
    tables
        .inputs
        .iter()
        .position(|i| i.name == name)
        .ok_or_else(|| {
            let names = tables.inputs.iter().map(|i| i.name.as_str());
            let hint = match crate::suggest::closest(name, names.clone()) {
                Some(near) => format!("did you mean `{near}`?"),
                None => format!("the inputs are {}", names.collect::<Vec<_>>().join(", ")),
            };
            fail!("`{name}` is not an input of the controller; {hint}");
            USAGE
        })
}

pub fn run_plot(args: &PlotArgs) -> u8 {
    let (_, _, tables) = match load(&args.file) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let values = match parse_sets(&tables, &args.set) {
        Ok(values) => values,
        Err(message) => {
            fail!("{message}");
            return USAGE;
        }
    };
    if let Some(notice) = clamping_notice(&tables, &values) {
        errln!("{notice}");
    }
    let all: Vec<String> = tables
        .inputs
        .iter()
        .map(|i| i.name.clone())
        .chain(tables.outputs.iter().map(|o| o.name.clone()))
        .collect();
    let wanted = if args.variables.is_empty() {
        all.clone()
    } else {
        args.variables.clone()
    };
    let mut drawings = Vec::new();
    for name in &wanted {
        if let Some(i) = tables.inputs.iter().position(|v| &v.name == name) {
            drawings.push((name, Terms::input(&tables, i, values[i])));
        } else if let Some(o) = tables.outputs.iter().position(|v| &v.name == name) {
            drawings.push((name, Terms::output(&tables, o)));
        } else {
            let hint = match crate::suggest::closest(name, all.iter().map(String::as_str)) {
                Some(near) => format!("did you mean `{near}`?"),
                None => format!("the variables are {}", all.join(", ")),
            };
            fail!("`{name}` is not a variable of the controller; {hint}");
            return USAGE;
        }
    }
    if let Err(error) = std::fs::create_dir_all(&args.out) {
        fail!("cannot create `{}`: {error}", args.out.display());
        return USAGE;
    }
    let extension = match args.format {
        Format::Svg => "svg",
        Format::Png => "png",
    };
    let mut worst = OK;
    for (name, drawing) in &drawings {
        let path = args.out.join(format!("{name}.{extension}"));
        worst = worst.max(write_picture(drawing, &path, args.format));
    }
    worst
}

pub fn run_surface(args: &SurfaceArgs) -> u8 {
    let (_, _, tables) = match load(&args.file) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let (x, y) = match (input_named(&tables, &args.x), input_named(&tables, &args.y)) {
        (Ok(x), Ok(y)) => (x, y),
        (Err(code), _) | (_, Err(code)) => return code,
    };
    if x == y {
        fail!("--x and --y name the same input `{}`; give two", args.x);
        return USAGE;
    }
    let Some(output) = tables.outputs.iter().position(|o| o.name == args.output) else {
        let names: Vec<&str> = tables.outputs.iter().map(|o| o.name.as_str()).collect();
        fail!(
            "`{}` is not an output of the controller; the outputs are {}",
            args.output,
            names.join(", ")
        );
        return USAGE;
    };
    let values = match parse_sets(&tables, &args.set) {
        Ok(values) => values,
        Err(message) => {
            fail!("{message}");
            return USAGE;
        }
    };
    if values[x].is_some() || values[y].is_some() {
        fail!(
            "--set gives a value to an axis input (--x {} or --y {}); set only the others",
            args.x,
            args.y
        );
        return USAGE;
    }
    if let Some(notice) = clamping_notice(&tables, &values) {
        errln!("{notice}");
    }
    let held: Vec<f64> = tables
        .inputs
        .iter()
        .zip(&values)
        .map(|(i, v)| v.unwrap_or((i.min + i.max) / 2.0))
        .collect();
    let format = match (&args.out, args.csv) {
        (_, true) => None,
        (Some(path), false) => match format_of(path) {
            Ok(format) => Some(format),
            Err(code) => return code,
        },
        (None, false) => return USAGE,
    };
    let mut engine = Engine::new(tables.clone());
    let surface = Surface::compute(
        &mut engine,
        &Request {
            x,
            y,
            output,
            held: &held,
            points: args.grid as usize,
        },
    );
    match (format, &args.out) {
        (Some(format), Some(path)) => {
            let code = write_picture(&surface, path, format);
            if code == OK
                && let Some((lo, hi)) = surface.range()
            {
                outln!(
                    "{} from {} to {}",
                    args.output,
                    format_value(lo),
                    format_value(hi)
                );
            }
            code
        }
        _ => {
            out!("{}", surface.csv(&args.output));
            OK
        }
    }
}
