//! `bbfm drive` over UDP: the simulated robot (`bbfm sim --serve`) reaches
//! the same outcomes in closed loop as `bbfm sim`; every fault ends in a
//! stop command and a message with the driver still running; a recorded
//! drive replays with zero differences, and an edit is found with its rule.

use crate::common::{bbfm, extended_controller_with_slow_u, root, sim_outcomes as outcomes};
use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::net::UdpSocket;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

struct Driver {
    child: Child,
    address: String,
}

impl Driver {
    fn start(rules: &str, extra: &[&str]) -> Driver {
        let mut child = Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .args(["drive", rules, "--udp", "127.0.0.1:0"])
            .args(extra)
            .current_dir(root())
            .stderr(Stdio::piped())
            .stdout(Stdio::null())
            .spawn()
            .expect("bbfm drive starts");
        let mut stderr = BufReader::new(child.stderr.take().expect("stderr"));
        let mut first = String::new();
        stderr.read_line(&mut first).expect("banner");
        let address = first
            .split("on udp ")
            .nth(1)
            .and_then(|rest| rest.split_whitespace().next())
            .expect("the banner names the address")
            .to_string();
        // Keep reading stderr so the driver never blocks on a full pipe.
        std::thread::spawn(move || for _ in stderr.lines() {});
        Driver { child, address }
    }

    fn running(&mut self) -> bool {
        self.child.try_wait().expect("status").is_none()
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[test]
fn the_simulated_robot_driven_over_udp_does_what_bbfm_sim_does_and_replays_exactly() {
    let log = std::env::temp_dir().join(format!("bbfm-drive-{}.jsonl", std::process::id()));
    let log_arg = log.to_string_lossy().to_string();
    let driver = Driver::start("rules/bbfm-plus.bbfm", &["--record", &log_arg]);
    let over_udp = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--serve",
        "--udp",
        &driver.address,
        "--runs",
        "2",
        "--json",
    ]);
    assert!(
        over_udp.status.success(),
        "{}",
        String::from_utf8_lossy(&over_udp.stderr)
    );
    let local = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--controller",
        "rules/bbfm-plus.bbfm",
        "--runs",
        "2",
        "--json",
    ]);
    let (remote, local) = (outcomes(&over_udp.stdout), outcomes(&local.stdout));
    assert_eq!(remote, local, "bit for bit: outcome, time and distance");
    assert!(remote[0].0.contains("reached"));
    drop(driver);

    let same = bbfm(&["replay", &log_arg, "--controller", "rules/bbfm-plus.bbfm"]);
    let text = String::from_utf8_lossy(&same.stdout);
    assert_eq!(same.status.code(), Some(0), "{text}");
    assert!(text.contains("u differs in 0, omega in 0"), "{text}");

    let edited = std::env::temp_dir().join(format!("bbfm-edited-{}.bbfm", std::process::id()));
    std::fs::write(&edited, extended_controller_with_slow_u(0.6)).expect("write");
    let changed = bbfm(&[
        "replay",
        &log_arg,
        "--controller",
        &edited.to_string_lossy(),
    ]);
    let text = String::from_utf8_lossy(&changed.stdout);
    assert_eq!(changed.status.code(), Some(1), "{text}");
    assert!(
        !text.contains("u differs in 0,") && text.contains("guard rule 3"),
        "{text}"
    );
    let _ = std::fs::remove_file(&log);
    let _ = std::fs::remove_file(&edited);
}

fn exchange(socket: &UdpSocket, driver: &str, datagram: &str) -> Value {
    socket.send_to(datagram.as_bytes(), driver).expect("send");
    let mut buffer = [0u8; 65536];
    let (n, _) = socket.recv_from(&mut buffer).expect("a reply");
    serde_json::from_slice(&buffer[..n]).expect("json reply")
}

fn report(seq: u64, third: &str) -> String {
    format!(
        r#"{{"seq": {seq}, "t": 0, "sonar": [2, 2, {third}, 2, 2, 2, 2, 2], "pose": {{"x": 0, "y": 0, "theta": 0}}, "goal": {{"x": 3, "y": 0}}, "period_s": 0.1}}"#
    )
}

#[test]
fn faults_stop_the_robot_with_a_reason_and_the_driver_runs_on() {
    let rules = std::env::temp_dir().join(format!("bbfm-watch-{}.bbfm", std::process::id()));
    let good = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("rules");
    std::fs::write(&rules, &good).expect("write");
    let mut driver = Driver::start(
        &rules.to_string_lossy(),
        &["--watch", "--timeout-periods", "3"],
    );
    let robot = UdpSocket::bind("127.0.0.1:0").expect("socket");
    robot
        .set_read_timeout(Some(Duration::from_secs(5)))
        .expect("timeout");

    let moving = exchange(&robot, &driver.address, &report(0, "2"));
    assert!(
        moving["stop"].is_null() && moving["u"].as_f64().expect("u") > 0.0,
        "{moving}"
    );

    let garbage = exchange(&robot, &driver.address, "\u{1}garbage{");
    assert!(
        garbage["stop"]
            .as_str()
            .expect("a reason")
            .starts_with("not a JSON report"),
        "{garbage}"
    );
    assert_eq!(
        (garbage["u"].as_f64(), garbage["omega"].as_f64()),
        (Some(0.0), Some(0.0))
    );

    let nan = exchange(&robot, &driver.address, &report(1, "null"));
    assert_eq!(nan["stop"], "sonar 3 reads null, not a distance");
    let far = exchange(&robot, &driver.address, &report(2, "-1"));
    assert!(
        far["stop"].as_str().expect("reason").contains("outside"),
        "{far}"
    );

    // Silence: a stop after 3 periods without a report.
    let mut buffer = [0u8; 4096];
    let (n, _) = robot
        .recv_from(&mut buffer)
        .expect("a stop for the silence");
    let silence: Value = serde_json::from_slice(&buffer[..n]).expect("json");
    assert!(
        silence["stop"]
            .as_str()
            .expect("reason")
            .starts_with("no sensor report for 3 periods"),
        "{silence}"
    );

    // A broken rule file saved mid-run: a stop for that period, then the last good version drives on.
    std::thread::sleep(Duration::from_millis(20));
    std::fs::write(
        &rules,
        good.replace(
            "behaviour goal_reaching {",
            "behaviour goal_reaching { oops",
        ),
    )
    .expect("write");
    let broken = exchange(&robot, &driver.address, &report(3, "2"));
    assert!(
        broken["stop"]
            .as_str()
            .expect("reason")
            .contains("has errors; keeping the last good version"),
        "{broken}"
    );
    let again = exchange(&robot, &driver.address, &report(4, "2"));
    assert!(again["stop"].is_null(), "{again}");
    assert!(driver.running(), "the driver is still running");
    let _ = std::fs::remove_file(&rules);
}
