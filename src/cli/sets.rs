//! `--set NAME=VALUE` arguments: input values by name, each checked.

use crate::compile::Tables;

/// The values `--set` gives, per input (`None` where none is given); a
/// malformed, unknown, NaN or repeated one is a usage error's message.
pub fn parse_sets(tables: &Tables, sets: &[String]) -> Result<Vec<Option<f64>>, String> {
    let names: Vec<&str> = tables.inputs.iter().map(|i| i.name.as_str()).collect();
    let mut values = vec![None; names.len()];
    for set in sets {
        let Some((name, text)) = set.split_once('=') else {
            return Err(format!("`--set {set}` is not NAME=VALUE"));
        };
        let (name, text) = (name.trim(), text.trim());
        let Some(index) = names.iter().position(|n| *n == name) else {
            let hint = match crate::suggest::closest(name, names.iter().copied()) {
                Some(near) => format!("did you mean `{near}`?"),
                None => format!("the inputs are {}", names.join(", ")),
            };
            return Err(format!(
                "`{name}` is not an input of the controller; {hint}"
            ));
        };
        let value: f64 = text
            .parse()
            .map_err(|_| format!("`{text}` is not a number (in `--set {set}`)"))?;
        if value.is_nan() {
            return Err(format!("input `{name}` is NaN; give a number"));
        }
        if values[index].replace(value).is_some() {
            return Err(format!("`{name}` is set more than once"));
        }
    }
    Ok(values)
}

/// The inputs whose `--set` value lies outside the universe, as a notice:
/// the engine clamps them, and a user should know.
pub fn clamping_notice(tables: &Tables, values: &[Option<f64>]) -> Option<String> {
    let clamped: Vec<String> = tables
        .inputs
        .iter()
        .zip(values)
        .filter_map(|(input, v)| {
            let v = (*v)?;
            let used = crate::engine::clamp(v, input.min, input.max);
            (used != v).then(|| {
                format!(
                    "{} = {} is outside [{}, {}], used as {}",
                    input.name,
                    super::files::format_value(v),
                    super::files::format_value(input.min),
                    super::files::format_value(input.max),
                    super::files::format_value(used)
                )
            })
        })
        .collect();
    (!clamped.is_empty()).then(|| format!("note: clamped to the universe: {}", clamped.join("; ")))
}
