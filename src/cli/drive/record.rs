//! Drive logs: JSON lines, a header then one line per step with the inputs
//! the controller saw, its command and the behaviours that shaped it.

use serde_json::{Value, json};
use std::io::Write;
use std::path::Path;

pub struct Recorder {
    file: std::fs::File,
}

/// A log's first line.
pub fn header(rules: &Path, period_s: f64) -> Value {
    json!({"bbfm_drive_log": 1, "rules": rules.display().to_string(), "period_s": period_s})
}

impl Recorder {
    pub fn create(path: &Path, rules: &Path, period_s: f64) -> std::io::Result<Recorder> {
        let mut file = std::fs::File::create(path)?;
        writeln!(file, "{}", header(rules, period_s))?;
        Ok(Recorder { file })
    }

    /// Appends one step (flushed, so a killed driver leaves a whole log).
    pub fn step(&mut self, line: &Value) {
        let _ = writeln!(self.file, "{line}");
        let _ = self.file.flush();
    }
}

/// One recorded step.
#[derive(Debug, Clone)]
pub struct Step {
    pub seq: u64,
    pub t: f64,
    pub inputs: Vec<(String, f64)>,
    pub u: f64,
    pub omega: f64,
    pub stop: Option<String>,
}

/// A log's header and steps; the error names the line that is wrong.
pub fn read(text: &str) -> Result<(Value, Vec<Step>), String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or("the log is empty")?;
    let header: Value =
        serde_json::from_str(header).map_err(|e| format!("line 1: not a drive log header: {e}"))?;
    if header.get("bbfm_drive_log").is_none() {
        return Err("line 1: not a `bbfm drive --record` log (no `bbfm_drive_log` header)".into());
    }
    let mut steps = Vec::new();
    for (k, line) in lines {
        let value: Value =
            serde_json::from_str(line).map_err(|e| format!("line {}: not JSON: {e}", k + 1))?;
        let inputs = value["inputs"]
            .as_object()
            .map(|o| {
                o.iter()
                    .filter_map(|(name, v)| Some((name.clone(), v.as_f64()?)))
                    .collect()
            })
            .unwrap_or_default();
        steps.push(Step {
            seq: value["seq"].as_u64().unwrap_or(0),
            t: value["t"].as_f64().unwrap_or(0.0),
            inputs,
            u: value["u"]
                .as_f64()
                .ok_or(format!("line {}: no `u`", k + 1))?,
            omega: value["omega"]
                .as_f64()
                .ok_or(format!("line {}: no `omega`", k + 1))?,
            stop: value["stop"].as_str().map(str::to_string),
        });
    }
    Ok((header, steps))
}
