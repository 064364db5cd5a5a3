//! A robot file (`bbfm drive --robot ROBOT.toml`): the robot and its sonar
//! under a scenario's own keys (`control_period_s`, `[robot]`, `[sonar]`, so
//! a scenario file is a robot file too; its other keys are ignored) and the
//! ROS topics (`[ros]`, see `ros/robot.toml`).

use super::super::INPUT_ERRORS;
use super::super::files::{read_source, report};
use crate::diagnostic::{Diagnostic, Problem};
use crate::sim::robot::RobotParams;
use crate::sim::sonar::SonarParams;
use crate::source::{SourceFile, Span};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How the ROS bridge turns topics into reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Sync {
    /// A report each control period from the latest message of each topic.
    #[default]
    Period,
    /// A report whenever odometry and every sonar carry one new stamp: a
    /// simulator that steps in lock step with its commands (`bbfm sim --serve --ros`).
    Stamps,
}

#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct RosTopics {
    /// One `sensor_msgs/Range` topic per sensor, sensor 1 first (default `/bbfm/sonar_K`).
    pub ranges: Vec<String>,
    /// A `sensor_msgs/LaserScan` topic to read instead, reduced to the sonar cones.
    pub scan: Option<String>,
    pub odom: String,
    pub goal: String,
    pub cmd_vel: String,
    pub sync: Sync,
    /// 1 (rospy); the bridge is written so that 2 (rclpy) is one more class.
    pub ros_version: u8,
}

impl Default for RosTopics {
    fn default() -> Self {
        RosTopics {
            ranges: Vec::new(),
            scan: None,
            odom: "/odom".into(),
            goal: "/move_base_simple/goal".into(),
            cmd_vel: "/cmd_vel".into(),
            sync: Sync::Period,
            ros_version: 1,
        }
    }
}

#[derive(Debug, Clone, Deserialize, Default)]
struct Keys {
    control_period_s: Option<f64>,
    #[serde(default)]
    robot: RobotParams,
    #[serde(default)]
    sonar: SonarParams,
    #[serde(default)]
    ros: RosTopics,
}

/// A checked robot file.
#[derive(Debug, Clone)]
pub struct RobotFile {
    pub control_period_s: Option<f64>,
    pub robot: RobotParams,
    pub sonar: SonarParams,
    pub ros: RosTopics,
}

impl Default for RobotFile {
    fn default() -> Self {
        let sonar = SonarParams::default();
        let ros = RosTopics {
            ranges: RobotFile::default_ranges(sonar.angles_deg.len()),
            ..RosTopics::default()
        };
        RobotFile {
            control_period_s: None,
            robot: RobotParams::default(),
            sonar,
            ros,
        }
    }
}

impl RobotFile {
    /// `/bbfm/sonar_1` ... one topic per sensor.
    pub fn default_ranges(sensors: usize) -> Vec<String> {
        (1..=sensors).map(|k| format!("/bbfm/sonar_{k}")).collect()
    }

    fn check(keys: Keys) -> Result<RobotFile, String> {
        let Keys {
            control_period_s,
            robot,
            sonar,
            mut ros,
        } = keys;
        if control_period_s.is_some_and(|p| !(p.is_finite() && p > 0.0)) {
            return Err("control_period_s must be a positive number of seconds".into());
        }
        let sensors = sonar.angles_deg.len();
        if sensors == 0 || sensors > 64 {
            return Err(format!(
                "[sonar] angles_deg has {sensors} sensors; 1 to 64 are possible"
            ));
        }
        let numbers = [sonar.cone_deg, sonar.range_m];
        if sonar
            .angles_deg
            .iter()
            .chain(&numbers)
            .any(|x| !x.is_finite())
            || sonar.range_m <= 0.0
            || sonar.cone_deg <= 0.0
        {
            return Err(
                "[sonar] angles, cone_deg and range_m must be finite, the last two positive".into(),
            );
        }
        if ros.ranges.is_empty() {
            ros.ranges = RobotFile::default_ranges(sensors);
        }
        if ros.scan.is_none() && ros.ranges.len() != sensors {
            return Err(format!(
                "[ros] ranges names {} topics for {sensors} sensors",
                ros.ranges.len()
            ));
        }
        if ros.ros_version != 1 {
            return Err(format!(
                "[ros] ros_version = {}: the bridge speaks ROS 1 (see README, Driving a robot)",
                ros.ros_version
            ));
        }
        Ok(RobotFile {
            control_period_s,
            robot,
            sonar,
            ros,
        })
    }

    /// Parses a robot file's text; the diagnostic points into it.
    pub fn parse(file: &SourceFile) -> Result<RobotFile, Vec<Diagnostic>> {
        let keys: Keys = toml::from_str(&file.text).map_err(|error| {
            let at = error
                .span()
                .map(|r| Span::new(r.start, r.end))
                .unwrap_or_default();
            vec![
                Problem::ScenarioSyntax {
                    message: error.message().to_string(),
                }
                .at(at),
            ]
        })?;
        RobotFile::check(keys).map_err(|message| {
            vec![
                Problem::ScenarioInvalid {
                    message,
                    label: "in this file".into(),
                    help: "see ros/robot.toml for a robot file's keys".into(),
                }
                .at(Span::new(0, 0)),
            ]
        })
    }

    /// Reads a robot file; reports errors and returns the exit code.
    pub fn load(path: &Path) -> Result<RobotFile, u8> {
        let file = read_source(path)?;
        RobotFile::parse(&file).map_err(|diagnostics| {
            report(&file, &diagnostics);
            INPUT_ERRORS
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<RobotFile, String> {
        RobotFile::parse(&SourceFile::new("robot.toml", text)).map_err(|d| format!("{d:?}"))
    }

    #[test]
    fn a_scenario_is_a_robot_file_and_topics_default_per_sensor() {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/scenario1.toml"),
        )
        .expect("scenario");
        let robot = parse(&text).expect("a scenario reads as a robot file");
        assert_eq!(robot.ros.ranges.len(), 8);
        assert_eq!(robot.ros.ranges[7], "/bbfm/sonar_8");
        assert_eq!(robot.ros.sync, Sync::Period);
        let stamps = parse("control_period_s = 0.3\n[ros]\nsync = \"stamps\"\nscan = \"/scan\"\n")
            .expect("ok");
        assert_eq!(
            (stamps.control_period_s, stamps.ros.sync),
            (Some(0.3), Sync::Stamps)
        );
    }

    #[test]
    fn wrong_keys_and_counts_are_errors_not_panics() {
        assert!(parse("[ros]\nrange = []\n").unwrap_err().contains("range"));
        assert!(
            parse("[ros]\nranges = [\"/a\"]\n")
                .unwrap_err()
                .contains("1 topics for 8 sensors")
        );
        assert!(parse("control_period_s = -1\n").is_err());
        assert!(parse("[ros]\nros_version = 2\n").is_err());
        assert!(parse("[sonar]\nangles_deg = []\n").is_err());
        assert!(parse("[ros]\nsync = \"often\"\n").is_err());
    }
}
