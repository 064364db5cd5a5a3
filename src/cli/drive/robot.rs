//! The simulator as a robot (`bbfm sim --serve --udp DRIVER`): each control
//! period it reports its sonar, pose and goal to the driver over the plain
//! UDP protocol and carries out the command that comes back. A command that
//! does not come within `REPLY_TIMEOUT` is a stop.

use super::protocol::{Command, Report, report_json};
use crate::sim::controller::{Command as Decision, Controller, Sensed};
use std::net::UdpSocket;
use std::time::Duration;

/// How long the robot waits for a command before it stops for the period.
pub const REPLY_TIMEOUT: Duration = Duration::from_secs(2);
/// The same through the ROS bridge, which waits a little less for its Twist:
/// two Python hops on a loaded machine must not cost a period.
pub const ROS_REPLY_TIMEOUT: Duration = Duration::from_secs(10);

pub struct RemoteDriver {
    socket: UdpSocket,
    seq: u64,
    /// Periods in which no command came (the robot stopped).
    pub missed: usize,
}

impl RemoteDriver {
    pub fn connect(driver: &str, reply_timeout: Duration) -> std::io::Result<RemoteDriver> {
        let socket = UdpSocket::bind("127.0.0.1:0").or_else(|_| UdpSocket::bind("0.0.0.0:0"))?;
        socket.connect(driver)?;
        socket.set_read_timeout(Some(reply_timeout))?;
        Ok(RemoteDriver {
            socket,
            seq: 0,
            missed: 0,
        })
    }
}

impl Controller for RemoteDriver {
    fn behaviours(&self) -> Vec<String> {
        Vec::new()
    }

    fn decide(&mut self, sensed: &Sensed) -> Decision {
        let report = Report {
            seq: self.seq,
            t: self.seq as f64 * sensed.control_period_s,
            sonar: sensed.readings.sensors.clone(),
            pose: sensed.pose,
            goal: sensed.goal,
            period_s: Some(sensed.control_period_s),
        };
        let stop = Decision {
            u: 0.0,
            omega: 0.0,
            narrowed: 0,
        };
        if self
            .socket
            .send(report_json(&report).to_string().as_bytes())
            .is_err()
        {
            self.missed += 1;
            return stop;
        }
        let mut buffer = [0u8; 65536];
        // Skip stale answers to earlier reports.
        loop {
            let Ok(n) = self.socket.recv(&mut buffer) else {
                self.missed += 1;
                self.seq += 1;
                return stop;
            };
            if let Ok(command) = Command::parse(&buffer[..n])
                && command.seq == self.seq
            {
                self.seq += 1;
                return Decision {
                    u: command.u,
                    omega: command.omega,
                    narrowed: command.narrowed,
                };
            }
        }
    }

    fn reset(&mut self) {
        self.seq = 0;
    }
}
