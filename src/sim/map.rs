//! ROS map_server maps: a YAML file (image, resolution, origin, negate,
//! occupied_thresh, free_thresh) and a PGM image (P5 binary or P2 text).
//!
//! A pixel's occupancy is p / 255 with `negate: 1`, else (255 - p) / 255, as
//! map_server computes it; cells above `occupied_thresh` are obstacles and
//! everything else (free and unknown) is not. Row 0 of the image is the top of
//! the map; `origin` is the pose of the bottom-left pixel (its yaw must be 0).

use super::geometry::Point;
use super::world::Grid;
use crate::diagnostic::{Diagnostic, Problem};
use crate::source::{SourceFile, Span};

/// The YAML keys of a map, with where each value was written.
/// The cell sizes a map may have, m per pixel.
pub const MIN_RESOLUTION_M: f64 = 1e-4;
pub const MAX_RESOLUTION_M: f64 = 1e3;
/// How far from 0 a map's origin, a start or a goal may lie, m.
pub const MAX_COORDINATE_M: f64 = 1e6;

#[derive(Debug, Clone, PartialEq)]
pub struct MapYaml {
    pub image: (String, Span),
    pub resolution: f64,
    pub origin: [f64; 3],
    pub negate: bool,
    pub occupied_thresh: f64,
    pub free_thresh: f64,
}

fn invalid(span: Span, message: impl Into<String>, help: impl Into<String>) -> Diagnostic {
    Problem::MapInvalid {
        message: message.into(),
        help: help.into(),
    }
    .at(span)
}

/// Reads map_server's flat YAML: one `key: value` per line, `#` comments.
pub fn parse_yaml(file: &SourceFile) -> Result<MapYaml, Vec<Diagnostic>> {
    let mut errors = Vec::new();
    let mut image = None;
    let mut resolution_given = false;
    let (mut resolution, mut origin, mut negate, mut occupied, mut free) =
        (None, None, false, 0.65, 0.196);
    for line in 0..file.line_count() {
        let range = file.line_range(line);
        let text = &file.text[range.clone()];
        let content = text.split('#').next().unwrap_or("");
        if content.trim().is_empty() {
            continue;
        }
        let Some((key, value)) = content.split_once(':') else {
            errors.push(invalid(
                Span::new(range.start, range.end),
                "expected `key: value`",
                "a map_server YAML has one `key: value` per line",
            ));
            continue;
        };
        let value_start = range.start + key.len() + 1 + (value.len() - value.trim_start().len());
        let value = value.trim();
        let span = Span::new(value_start, value_start + value.len());
        let number = |errors: &mut Vec<Diagnostic>| match value.parse::<f64>() {
            Ok(v) if v.is_finite() => Some(v),
            _ => {
                errors.push(invalid(
                    span,
                    format!("`{}` needs a number, found `{value}`", key.trim()),
                    "write a decimal number",
                ));
                None
            }
        };
        match key.trim() {
            "image" => image = Some((value.trim_matches(['"', '\'']).to_string(), span)),
            "resolution" => {
                resolution_given = true;
                resolution = number(&mut errors).map(|r| (r, span));
            }
            "negate" => negate = value == "1" || value.eq_ignore_ascii_case("true"),
            "occupied_thresh" => occupied = number(&mut errors).unwrap_or(occupied),
            "free_thresh" => free = number(&mut errors).unwrap_or(free),
            "origin" => {
                let parts: Vec<Option<f64>> = value
                    .trim_start_matches('[')
                    .trim_end_matches(']')
                    .split(',')
                    .map(|p| p.trim().parse().ok().filter(|v: &f64| v.is_finite()))
                    .collect();
                match parts[..] {
                    [Some(x), Some(y), Some(yaw)] => origin = Some(([x, y, yaw], span)),
                    _ => errors.push(invalid(span, "`origin` needs `[x, y, yaw]` of finite numbers", "e.g. `origin: [-10.0, -10.0, 0.0]`")),
                }
            }
            "mode" => {}
            other => errors.push(invalid(
                Span::new(range.start, range.start + key.len()),
                format!("unknown map key `{other}`"),
                "map_server keys are image, resolution, origin, negate, occupied_thresh, free_thresh, mode",
            )),
        }
    }
    let whole = Span::new(0, 0);
    if image.is_none() {
        errors.push(invalid(
            whole,
            "the map has no `image`",
            "add `image: map.pgm`",
        ));
    }
    match resolution {
        None if resolution_given => {} // already reported as not a number
        None => errors.push(invalid(
            whole,
            "the map has no `resolution`",
            "add e.g. `resolution: 0.05`",
        )),
        Some((r, span)) if r <= 0.0 => errors.push(invalid(
            span,
            "`resolution` must be positive",
            "metres per pixel, e.g. 0.05",
        )),
        // A subnormal or huge cell size makes the grid's cell arithmetic
        // meaningless (and the simulation endless).
        Some((r, span)) if !(MIN_RESOLUTION_M..=MAX_RESOLUTION_M).contains(&r) => {
            errors.push(invalid(
                span,
                "`resolution` must be between 0.0001 and 1000 metres per pixel",
                "metres per pixel, e.g. 0.05",
            ))
        }
        _ => {}
    }
    if let Some(([x, y, _], span)) = origin
        && (x.abs() > MAX_COORDINATE_M || y.abs() > MAX_COORDINATE_M)
    {
        errors.push(invalid(
            span,
            "the map origin must lie within a million metres of 0",
            "e.g. `origin: [-10.0, -10.0, 0.0]`",
        ));
    }
    if let Some(([_, _, yaw], span)) = origin
        && yaw != 0.0
    {
        errors.push(invalid(
            span,
            "a rotated map origin is not supported",
            "use yaw 0",
        ));
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(MapYaml {
        image: image.expect("checked"),
        resolution: resolution.expect("checked").0,
        origin: origin.map(|o| o.0).unwrap_or([0.0, 0.0, 0.0]),
        negate,
        occupied_thresh: occupied,
        free_thresh: free,
    })
}

/// Decodes a PGM image into (width, height, 8-bit pixels), or says what is wrong.
pub fn parse_pgm(bytes: &[u8]) -> Result<(usize, usize, Vec<u8>), String> {
    let mut position = 0;
    let mut token = || -> Option<String> {
        loop {
            while position < bytes.len() && bytes[position].is_ascii_whitespace() {
                position += 1;
            }
            if bytes.get(position) == Some(&b'#') {
                while position < bytes.len() && bytes[position] != b'\n' {
                    position += 1;
                }
                continue;
            }
            break;
        }
        let start = position;
        while position < bytes.len() && !bytes[position].is_ascii_whitespace() {
            position += 1;
        }
        (position > start).then(|| String::from_utf8_lossy(&bytes[start..position]).into_owned())
    };
    let magic = token().ok_or("the image is empty")?;
    let number = |t: Option<String>, what: &str| -> Result<usize, String> {
        t.and_then(|t| t.parse().ok())
            .ok_or_else(|| format!("the PGM header has no valid {what}"))
    };
    let width = number(token(), "width")?;
    let height = number(token(), "height")?;
    let max = number(token(), "maximum value")?;
    if width == 0 || height == 0 || width.saturating_mul(height) > 100_000_000 {
        return Err(format!("a {width} x {height} image is not a usable map"));
    }
    if max == 0 || max > 65535 {
        return Err(format!("the PGM maximum value {max} is out of range"));
    }
    let scale = |v: usize| (v * 255 / max) as u8;
    match magic.as_str() {
        "P5" => {
            let data = &bytes[(position + 1).min(bytes.len())..];
            let per = if max > 255 { 2 } else { 1 };
            if data.len() < width * height * per {
                return Err(format!(
                    "the image data is short: {} bytes for {width} x {height} pixels",
                    data.len()
                ));
            }
            Ok((
                width,
                height,
                (0..width * height)
                    .map(|i| {
                        if per == 1 {
                            scale(data[i] as usize)
                        } else {
                            scale(u16::from_be_bytes([data[2 * i], data[2 * i + 1]]) as usize)
                        }
                    })
                    .collect(),
            ))
        }
        "P2" => {
            let mut pixels = Vec::with_capacity(width * height);
            for _ in 0..width * height {
                pixels.push(scale(number(token(), "pixel")?.min(max)));
            }
            Ok((width, height, pixels))
        }
        other => Err(format!("`{other}` is not a PGM image (P5 or P2)")),
    }
}

/// The occupancy grid of a map: cells whose occupancy exceeds `occupied_thresh`.
pub fn grid(map: &MapYaml, width: usize, height: usize, pixels: &[u8]) -> Grid {
    let mut occupied = vec![false; width * height];
    for row in 0..height {
        for col in 0..width {
            // Image row 0 is the top of the map; grid row 0 is the bottom.
            let p = pixels[(height - 1 - row) * width + col] as f64;
            let occupancy = if map.negate {
                p / 255.0
            } else {
                (255.0 - p) / 255.0
            };
            occupied[row * width + col] = occupancy > map.occupied_thresh;
        }
    }
    Grid {
        origin: Point::new(map.origin[0], map.origin[1]),
        resolution: map.resolution,
        width,
        height,
        occupied,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_map_server_yaml_and_a_pgm() {
        let yaml = SourceFile::new(
            "m.yaml",
            "image: m.pgm\nresolution: 0.5\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        );
        let map = parse_yaml(&yaml).expect("valid");
        assert_eq!(map.image.0, "m.pgm");
        assert_eq!(map.origin, [-1.0, -2.0, 0.0]);
        // 2 x 2: top-left black (occupied), the rest white.
        let (w, h, pixels) = parse_pgm(b"P2\n# c\n2 2\n255\n0 255\n255 255\n").expect("valid");
        let g = grid(&map, w, h, &pixels);
        assert_eq!(g.occupied, vec![false, false, true, false]);
        let (w5, h5, p5) = parse_pgm(b"P5\n2 2\n255\n\x00\xff\xff\xff").expect("valid");
        assert_eq!((w5, h5, p5), (w, h, pixels));
    }

    #[test]
    fn malformed_maps_are_reported() {
        let yaml = SourceFile::new(
            "m.yaml",
            "image: m.pgm\nresolution: fast\norigin: [1, 2]\nsize: 3\n",
        );
        let errors = parse_yaml(&yaml).expect_err("invalid");
        assert_eq!(errors.len(), 3, "{errors:#?}");
        assert!(parse_pgm(b"P6\n1 1\n255\n\x00").is_err());
        assert!(parse_pgm(b"P5\n4 4\n255\n\x00").is_err());
        assert!(parse_pgm(b"").is_err());
    }
}
