//! `bbfm drive --ros` against a real `roscore` on loopback: the simulated
//! robot over ROS (`bbfm sim --serve --ros`) reaches scenario 1's goal with
//! the same outcome as `bbfm sim`, through eight Range topics and through a
//! LaserScan; the recorded drive replays (its log and its bag) with zero
//! differences and an edit is found with its rule; faults over ROS (NaN, a
//! sensor gone quiet, a broken rule file, Ctrl-C) end in a stop on cmd_vel
//! and a message. Skipped with a message where ROS is not installed (failing
//! instead under BBFM_REQUIRE_ROS=1, as .ci/run sets).

use crate::common::{bbfm, extended_controller_with_slow_u, root, sim_outcomes as runs};
use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::os::unix::process::CommandExt;
use std::path::PathBuf;
use std::process::{Child, ChildStdin, Command, Output, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

fn python() -> String {
    std::env::var("BBFM_ROS_PYTHON").unwrap_or_else(|_| "/usr/bin/python3".into())
}

/// Whether roscore and the ROS Python packages are here; the SKIP message if not.
fn ros_installed(test: &str) -> bool {
    let roscore = Command::new("roscore").arg("--help").output().is_ok();
    let modules = Command::new(python())
        .args([
            "-c",
            "import rospy, rosbag, sensor_msgs.msg, nav_msgs.msg, geometry_msgs.msg",
        ])
        .output()
        .is_ok_and(|o| o.status.success());
    if roscore && modules {
        return true;
    }
    assert!(
        std::env::var("BBFM_REQUIRE_ROS").as_deref() != Ok("1"),
        "BBFM_REQUIRE_ROS=1 but ROS is not installed (apt-get install ros-core python3-rospy python3-rosbag python3-sensor-msgs python3-geometry-msgs python3-nav-msgs)"
    );
    eprintln!(
        "SKIP {test}: ROS 1 is not installed (roscore: {roscore}, rospy and messages for {}: {modules}); apt-get install ros-core python3-rospy python3-rosbag python3-sensor-msgs python3-geometry-msgs python3-nav-msgs",
        python()
    );
    false
}

/// A roscore of its own on a free loopback port, with its own ROS_HOME.
struct Master {
    child: Child,
    env: Vec<(String, String)>,
    home: PathBuf,
}

impl Master {
    fn start(name: &str) -> Master {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .expect("a free port")
            .port();
        let home = std::env::temp_dir().join(format!("bbfm-ros-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&home).expect("ROS_HOME");
        let env = vec![
            ("ROS_MASTER_URI".into(), format!("http://127.0.0.1:{port}")),
            ("ROS_IP".into(), "127.0.0.1".into()),
            ("ROS_HOME".into(), home.display().to_string()),
            ("ROS_LOG_DIR".into(), home.join("log").display().to_string()),
        ];
        let child = Command::new("roscore")
            .args(["-p", &port.to_string()])
            .envs(env.iter().cloned())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .stdin(Stdio::null())
            .process_group(0)
            .spawn()
            .expect("roscore starts");
        let deadline = Instant::now() + Duration::from_secs(30);
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(
                Instant::now() < deadline,
                "roscore did not listen on {port}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        Master { child, env, home }
    }

    fn command(&self, program: &str) -> Command {
        let mut command = Command::new(program);
        command.envs(self.env.iter().cloned()).current_dir(root());
        command
    }

    fn bbfm(&self, args: &[&str]) -> Output {
        self.command(env!("CARGO_BIN_EXE_bbfm"))
            .args(args)
            .output()
            .expect("bbfm runs")
    }
}

impl Drop for Master {
    fn drop(&mut self) {
        // roslaunch ends rosmaster and rosout on SIGINT; then the whole group.
        let group = format!("-{}", self.child.id());
        let _ = Command::new("kill").args(["-INT", "--", &group]).status();
        let deadline = Instant::now() + Duration::from_secs(5);
        while matches!(self.child.try_wait(), Ok(None)) && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(50));
        }
        let _ = Command::new("kill")
            .args(["-KILL", "--", &group])
            .stderr(Stdio::null())
            .status();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.home);
    }
}

/// A child whose output lines arrive on a channel.
struct Running {
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Receiver<String>,
}

impl Running {
    fn start(mut command: Command, read_stdout: bool) -> Running {
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("starts");
        let (send, lines) = channel();
        let stdout = child.stdout.take().expect("stdout");
        let stderr = child.stderr.take().expect("stderr");
        let (out, err) = (send.clone(), send);
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if read_stdout {
                    let _ = out.send(line);
                }
            }
        });
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                if !read_stdout {
                    let _ = err.send(line);
                }
            }
        });
        Running {
            stdin: child.stdin.take(),
            child,
            lines,
        }
    }

    /// The first line (from now) that `wanted` accepts; panics after `within`.
    fn wait_for(&self, what: &str, within: Duration, wanted: impl Fn(&str) -> bool) -> String {
        let deadline = Instant::now() + within;
        let mut seen = Vec::new();
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.lines.recv_timeout(left) {
                Ok(line) if wanted(&line) => return line,
                Ok(line) => seen.push(line),
                Err(_) => break,
            }
        }
        let tail = seen[seen.len().saturating_sub(8)..].join("\n");
        panic!("no {what} within {within:?}; the last lines:\n{tail}");
    }

    fn drain(&self) {
        while self.lines.try_recv().is_ok() {}
    }

    fn tell(&mut self, line: &str) {
        let stdin = self.stdin.as_mut().expect("stdin");
        writeln!(stdin, "{line}").expect("write");
        stdin.flush().expect("flush");
    }

    fn running(&mut self) -> bool {
        self.child.try_wait().expect("status").is_none()
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        drop(self.stdin.take());
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// `bbfm drive --ros` and `bbfm sim --serve --ros` on `master`: the runs' outcomes.
fn closed_loop(
    master: &Master,
    robot: &str,
    record: Option<&str>,
) -> Vec<(String, String, String)> {
    let mut drive = master.command(env!("CARGO_BIN_EXE_bbfm"));
    drive.args(["drive", "rules/bbfm-plus.bbfm", "--ros", "--robot", robot]);
    if let Some(log) = record {
        drive.args(["--record", log]);
    }
    let mut driver = Running::start(drive, false);
    let served = master.bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--serve",
        "--ros",
        "--robot",
        robot,
        "--runs",
        "1",
        "--json",
    ]);
    assert!(
        served.status.success(),
        "{}",
        String::from_utf8_lossy(&served.stderr)
    );
    assert!(driver.running(), "the driver runs on after the robot ends");
    // Ctrl-C: the driver sends a stop, its bridge closes the bag, it exits 0.
    let _ = Command::new("kill")
        .args(["-INT", &driver.child.id().to_string()])
        .status();
    let status = driver.child.wait().expect("the driver exits");
    assert!(status.success(), "{status}");
    runs(&served.stdout)
}

#[test]
fn the_simulated_robot_over_ros_does_what_bbfm_sim_does_and_its_bag_replays() {
    if !ros_installed("drive_ros closed loop") {
        return;
    }
    let master = Master::start("loop");
    let log = master.home.join("drive.jsonl");
    let log = log.to_string_lossy();
    let over_ros = closed_loop(&master, "ros/simulated-robot.toml", Some(&log));
    let local = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--controller",
        "rules/bbfm-plus.bbfm",
        "--runs",
        "1",
        "--json",
    ]);
    let local = runs(&local.stdout);
    assert_eq!(over_ros, local, "outcome, time and distance");
    assert!(local[0].0.contains("reached"), "{local:?}");

    // The same through one LaserScan reduced to the cones.
    let scan = master.home.join("scan.toml");
    std::fs::write(&scan, "[ros]\nsync = \"stamps\"\nscan = \"/scan\"\n").expect("write");
    assert_eq!(closed_loop(&master, &scan.to_string_lossy(), None), local);

    let bag = log.replace(".jsonl", ".bag");
    let plot = master.home.join("replay.svg");
    for recorded in [log.to_string(), bag.clone()] {
        let same = master.bbfm(&[
            "replay",
            &recorded,
            "--controller",
            "rules/bbfm-plus.bbfm",
            "--plot",
            &plot.to_string_lossy(),
        ]);
        let text = String::from_utf8_lossy(&same.stdout);
        assert_eq!(
            same.status.code(),
            Some(0),
            "{recorded}: {text}{}",
            String::from_utf8_lossy(&same.stderr)
        );
        assert!(text.contains("u differs in 0, omega in 0"), "{text}");
        let svg = std::fs::read_to_string(&plot).expect("the plot");
        assert!(svg.contains("omega (rad/s)") && svg.contains("recorded"));
    }
    let edited = master.home.join("edited.bbfm");
    std::fs::write(&edited, extended_controller_with_slow_u(0.6)).expect("write");
    let changed = master.bbfm(&["replay", &bag, "--controller", &edited.to_string_lossy()]);
    let text = String::from_utf8_lossy(&changed.stdout);
    assert_eq!(changed.status.code(), Some(1), "{text}");
    assert!(
        !text.contains("u differs in 0,") && text.contains("guard rule 3"),
        "{text}"
    );
}

fn twist(line: &str) -> Option<(f64, f64)> {
    let value: Value = serde_json::from_str(line).ok()?;
    Some((value["u"].as_f64()?, value["omega"].as_f64()?))
}

fn moving(line: &str) -> bool {
    twist(line).is_some_and(|(u, _)| u > 0.0)
}

fn stopped(line: &str) -> bool {
    twist(line) == Some((0.0, 0.0))
}

#[test]
fn faults_over_ros_stop_the_robot_on_cmd_vel_with_a_reason() {
    if !ros_installed("drive_ros faults") {
        return;
    }
    let master = Master::start("faults");
    let rules = master.home.join("watched.bbfm");
    let good = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("rules");
    std::fs::write(&rules, &good).expect("write");
    let robot = master.home.join("robot.toml");
    std::fs::write(&robot, "control_period_s = 0.1\n").expect("write");
    let mut drive = master.command(env!("CARGO_BIN_EXE_bbfm"));
    drive.args(["drive", &rules.to_string_lossy(), "--ros", "--watch"]);
    drive.args([
        "--robot",
        &robot.to_string_lossy(),
        "--timeout-periods",
        "3",
    ]);
    let mut driver = Running::start(drive, false);
    let mut fake = master.command(&python());
    fake.arg(root().join("tests/data/ros/fake_robot.py"));
    let mut robot = Running::start(fake, true);
    let long = Duration::from_secs(30);
    let short = Duration::from_secs(10);
    robot.wait_for("a moving command", long, moving);

    let mut fault = |command: &str, message: &str| {
        robot.drain();
        driver.drain();
        robot.tell(command);
        robot.wait_for("a stop on cmd_vel", short, stopped);
        driver.wait_for(message, short, |l| l.contains(message));
        robot.tell("ok");
        robot.wait_for("a moving command again", short, moving);
    };
    fault("nan 3", "sonar 3 reads \"NaN\", not a distance");
    fault(
        "quiet 3",
        "the robot reports a fault: no message for over 0.30 s on /bbfm/sonar_3",
    );

    // A broken rule file saved mid-run: a stop, then the last good version drives on.
    robot.drain();
    driver.drain();
    std::fs::write(
        &rules,
        good.replace(
            "behaviour goal_reaching {",
            "behaviour goal_reaching { oops",
        ),
    )
    .expect("write");
    robot.wait_for("a stop on cmd_vel", short, stopped);
    driver.wait_for("the reload's error", short, |l| {
        l.contains("has errors; keeping the last good version")
    });
    robot.wait_for("the last good version driving", short, moving);
    assert!(driver.running(), "the driver is still running");

    // Ctrl-C: a stop on cmd_vel before the driver exits.
    robot.drain();
    let _ = Command::new("kill")
        .args(["-INT", &driver.child.id().to_string()])
        .status();
    robot.wait_for("the stop of Ctrl-C", short, stopped);
    let status = driver.child.wait().expect("exits");
    assert!(status.success(), "{status}");
}
