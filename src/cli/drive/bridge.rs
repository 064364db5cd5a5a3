//! The ROS bridge, `ros/bbfm_bridge.py`, built into bbfm and run with the
//! system's Python (where Debian's rospy is): `bbfm drive --ros` starts its
//! driver side, `bbfm sim --serve --ros` its robot side, and each speaks the
//! plain UDP protocol to bbfm. A rospy node rather than a Rust ROS crate
//! because Debian ships ROS 1 as Python packages, messages included, while the
//! Rust crates (rosrust) generate messages from a ROS install at build time and
//! are no longer kept up (README, "Driving a robot over ROS").

use super::robot_file::RobotFile;
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

pub const SCRIPT: &str = include_str!("../../../ros/bbfm_bridge.py");

/// The Python that runs the bridge: `BBFM_ROS_PYTHON`, else the system's
/// (Debian's ROS packages are for /usr/bin/python3, not a pyenv or venv one).
fn python() -> String {
    if let Ok(python) = std::env::var("BBFM_ROS_PYTHON") {
        return python;
    }
    if Path::new("/usr/bin/python3").exists() {
        "/usr/bin/python3".into()
    } else {
        "python3".into()
    }
}

/// The bridge's settings for a robot file, speaking UDP to `udp`.
pub fn config(robot: &RobotFile, period_s: f64, stale_periods: u32, udp: &str) -> Value {
    json!({
        "ros_version": robot.ros.ros_version,
        "topics": robot.ros,
        "sync": robot.ros.sync,
        "sonar": {
            "angles_deg": robot.sonar.angles_deg,
            "cone_deg": robot.sonar.cone_deg,
            "range_m": robot.sonar.range_m,
        },
        "period_s": period_s,
        "stale_periods": stale_periods,
        "udp": udp,
    })
}

/// A running bridge; dropping it closes its standard input, which ends it
/// (the driver side first commands a stop and closes its bag), and waits.
pub struct Bridge {
    child: Child,
    stdin: Option<ChildStdin>,
}

impl Bridge {
    /// Starts `mode` ("driver" or "robot") with `config`.
    pub fn start(mode: &str, config: &Value) -> Result<(Bridge, ChildStdout), String> {
        let python = python();
        let mut child = Command::new(&python)
            .arg("-c")
            .arg(SCRIPT)
            .arg(mode)
            .arg(config.to_string())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            // Its own process group: Ctrl-C reaches bbfm, which sends the stop.
            .process_group(0)
            .spawn()
            .map_err(|e| format!("cannot start the ROS bridge with {python}: {e}"))?;
        let stdin = child.stdin.take();
        let stdout = child.stdout.take().ok_or("the ROS bridge has no stdout")?;
        Ok((Bridge { child, stdin }, stdout))
    }

    /// Why the bridge is no longer running, if it is not.
    pub fn ended(&mut self) -> Option<String> {
        match self.child.try_wait() {
            Ok(Some(status)) => Some(format!("the ROS bridge exited ({status})")),
            Ok(None) => None,
            Err(e) => Some(format!("the ROS bridge cannot be watched: {e}")),
        }
    }
}

impl Drop for Bridge {
    fn drop(&mut self) {
        drop(self.stdin.take());
        for _ in 0..50 {
            if !matches!(self.child.try_wait(), Ok(None)) {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Waits for the robot side's `ready udp ADDR` line (a driver has subscribed).
pub fn ready(stdout: ChildStdout, wait: Duration) -> Result<String, String> {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if let Some(address) = line.strip_prefix("ready udp ") {
                let _ = send.send(address.trim().to_string());
            }
        }
    });
    receive.recv_timeout(wait).map_err(|error| match error {
        mpsc::RecvTimeoutError::Timeout => format!(
            "no ROS driver subscribed within {} s (is `bbfm drive --ros` running on the same master?)",
            wait.as_secs()
        ),
        mpsc::RecvTimeoutError::Disconnected => {
            "the ROS bridge ended before a driver subscribed (its message is above)".into()
        }
    })
}

/// The drive log a bag keeps on /bbfm/log, as the JSON lines of a drive log.
pub fn bag_log(path: &Path) -> Result<String, String> {
    let python = python();
    let output = Command::new(&python)
        .arg("-c")
        .arg(SCRIPT)
        .arg("bag-log")
        .arg(path)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("cannot run {python} to read the bag: {e}"))?;
    if output.status.success() {
        String::from_utf8(output.stdout).map_err(|e| format!("the bag's log is not UTF-8: {e}"))
    } else {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let last = stderr.lines().last().unwrap_or("").trim();
        Err(format!(
            "cannot read the bag: {}",
            last.trim_start_matches("bbfm bridge: ")
        ))
    }
}

/// Writes nothing but keeps the pipe of a child's stdout drained.
pub fn drain(stdout: ChildStdout) {
    std::thread::spawn(move || {
        let mut sink = std::io::sink();
        let _ = std::io::copy(&mut BufReader::new(stdout), &mut sink);
        let _ = sink.flush();
    });
}
