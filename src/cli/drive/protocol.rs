//! The plain UDP protocol between a robot and `bbfm drive`: one JSON object
//! per datagram each way (README "Driving a robot").
//!
//! Robot -> driver: `{"seq": 12, "t": 3.6, "sonar": [d_1, ..., d_8],
//! "pose": {"x": 1.0, "y": 2.0, "theta": 0.5}, "goal": {"x": 4.0, "y": 0.0},
//! "period_s": 0.1}` (`period_s` optional: the driver's `--period` then).
//! Driver -> robot: `{"seq": 12, "u": 0.4, "omega": -0.2, "stop": null}`, or
//! `"stop": "why"` with u = omega = 0. A robot that knows it cannot be
//! driven (a sensor gone quiet: the ROS bridge) reports `{"seq": 12,
//! "fault": "why"}` and is stopped with that reason.

use crate::sim::geometry::Point;
use crate::sim::robot::Pose;
use serde_json::{Value, json};

/// One report of the robot, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub seq: u64,
    pub t: f64,
    pub sonar: Vec<f64>,
    pub pose: Pose,
    pub goal: Point,
    pub period_s: Option<f64>,
}

fn number(value: &Value, what: &str) -> Result<f64, String> {
    let x = value
        .as_f64()
        .ok_or_else(|| format!("`{what}` is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("`{what}` is not finite"))
    }
}

fn point(value: &Value, what: &str) -> Result<Point, String> {
    Ok(Point::new(
        number(&value["x"], &format!("{what}.x"))?,
        number(&value["y"], &format!("{what}.y"))?,
    ))
}

/// Reads a datagram; the error says what is wrong with it.
pub fn parse_report(bytes: &[u8], sensors: usize, range_m: f64) -> Result<Report, String> {
    let value: Value =
        serde_json::from_slice(bytes).map_err(|e| format!("not a JSON report: {e}"))?;
    if let Some(fault) = value.get("fault").filter(|f| !f.is_null()) {
        let why = fault.as_str().map_or(fault.to_string(), str::to_string);
        return Err(format!("the robot reports a fault: {why}"));
    }
    let seq = value["seq"]
        .as_u64()
        .ok_or("`seq` is missing or not a whole number")?;
    let sonar = value["sonar"]
        .as_array()
        .ok_or("`sonar` is missing or not a list")?;
    if sonar.len() != sensors {
        return Err(format!(
            "`sonar` has {} readings, the robot has {sensors} sensors",
            sonar.len()
        ));
    }
    let mut readings = Vec::with_capacity(sensors);
    for (k, reading) in sonar.iter().enumerate() {
        // JSON has no NaN: a robot that sends one writes null or a string.
        let x = reading
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("sonar {} reads {reading}, not a distance", k + 1))?;
        if !(0.0..=range_m * 1.5).contains(&x) {
            return Err(format!(
                "sonar {} reads {x} m, outside 0 ... {range_m} m",
                k + 1
            ));
        }
        readings.push(x.min(range_m));
    }
    let pose = Pose {
        position: point(&value["pose"], "pose")?,
        theta: number(&value["pose"]["theta"], "pose.theta")?,
    };
    let period_s = match &value["period_s"] {
        Value::Null => None,
        v => Some(number(v, "period_s")?).filter(|p| *p > 0.0),
    };
    Ok(Report {
        seq,
        t: value["t"].as_f64().unwrap_or(0.0),
        sonar: readings,
        pose,
        goal: point(&value["goal"], "goal")?,
        period_s,
    })
}

pub fn report_json(report: &Report) -> Value {
    json!({
        "seq": report.seq,
        "t": report.t,
        "sonar": report.sonar,
        "pose": {"x": report.pose.position.x, "y": report.pose.position.y, "theta": report.pose.theta},
        "goal": {"x": report.goal.x, "y": report.goal.y},
        "period_s": report.period_s,
    })
}

/// A command; `stop` says why the robot is stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    pub seq: u64,
    pub u: f64,
    pub omega: f64,
    pub stop: Option<String>,
    /// Which behaviours shaped it (bits in priority order), for statistics.
    pub narrowed: u64,
}

impl Command {
    pub fn stop(seq: u64, why: impl Into<String>) -> Command {
        Command {
            seq,
            u: 0.0,
            omega: 0.0,
            stop: Some(why.into()),
            narrowed: 0,
        }
    }

    pub fn to_json(&self) -> Value {
        json!({"seq": self.seq, "u": self.u, "omega": self.omega, "stop": self.stop, "narrowed": self.narrowed})
    }

    pub fn parse(bytes: &[u8]) -> Result<Command, String> {
        let value: Value =
            serde_json::from_slice(bytes).map_err(|e| format!("not a JSON command: {e}"))?;
        Ok(Command {
            seq: value["seq"].as_u64().unwrap_or(0),
            u: number(&value["u"], "u")?,
            omega: number(&value["omega"], "omega")?,
            stop: value["stop"].as_str().map(str::to_string),
            narrowed: value["narrowed"].as_u64().unwrap_or(0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reports_are_checked_reading_by_reading() {
        let good = br#"{"seq": 3, "t": 0.3, "sonar": [1, 2, 3, 4, 4, 3, 2, 1], "pose": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 1, "y": 2}}"#;
        let report = parse_report(good, 8, 4.0).expect("good");
        assert_eq!((report.seq, report.sonar[2], report.goal.y), (3, 3.0, 2.0));
        let nan = br#"{"seq": 3, "sonar": [1, 2, null, 4, 4, 3, 2, 1], "pose": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 1, "y": 2}}"#;
        assert_eq!(
            parse_report(nan, 8, 4.0).unwrap_err(),
            "sonar 3 reads null, not a distance"
        );
        let far = br#"{"seq": 3, "sonar": [1, 2, 30, 4, 4, 3, 2, 1], "pose": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 1, "y": 2}}"#;
        assert!(parse_report(far, 8, 4.0).unwrap_err().contains("outside"));
        assert!(
            parse_report(b"garbage", 8, 4.0)
                .unwrap_err()
                .starts_with("not a JSON report")
        );
        let short = br#"{"seq": 1, "sonar": [1], "pose": {}, "goal": {}}"#;
        assert!(
            parse_report(short, 8, 4.0)
                .unwrap_err()
                .contains("1 readings")
        );
        let fault = br#"{"seq": 3, "fault": "/bbfm/sonar_3: no message for over 0.30 s"}"#;
        assert_eq!(
            parse_report(fault, 8, 4.0).unwrap_err(),
            "the robot reports a fault: /bbfm/sonar_3: no message for over 0.30 s"
        );
        let command = Command::stop(4, "why");
        assert_eq!(
            Command::parse(command.to_json().to_string().as_bytes()),
            Ok(command)
        );
    }
}
