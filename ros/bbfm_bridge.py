#!/usr/bin/env python3
"""bbfm's ROS bridge: bbfm's plain UDP protocol on one side, ROS topics on the other.

`bbfm drive --ros` and `bbfm sim --serve --ros` start it (the script is built into
bbfm); it can also be run by hand. Modes:

  driver CONFIG   a robot's topics -> UDP reports to `bbfm drive`; its commands -> cmd_vel
  robot CONFIG    UDP reports of `bbfm sim --serve` -> the robot's topics; cmd_vel -> commands
  bag-log BAG     print the drive log a bag keeps on /bbfm/log as JSON lines

CONFIG is a JSON object (see `bbfm drive --ros`, src/cli/drive/bridge.rs). Only the `Ros1`
class touches ROS (rospy, rosbag); the rest is plain Python, so a ROS 2 variant is one more
class with the same methods over rclpy, and the tests of ros/test_bridge.py need no ROS.
The bridge exits when its standard input closes (the bbfm process that started it ended).
"""

import json
import math
import socket
import sys
import threading
import time

LOG_TOPIC = "/bbfm/log"
# sync "stamps": how long without a new frame before the bridge reports a fault, s.
STAMPS_PATIENCE_S = 5.0


def say(text):
    sys.stderr.write("bbfm bridge: %s\n" % text)
    sys.stderr.flush()


# --- Conversions (no ROS) ---------------------------------------------------------------


def yaw_of(x, y, z, w):
    """The heading of a quaternion, rad."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_of(theta):
    """(x, y, z, w) of a rotation by theta about z."""
    return (0.0, 0.0, math.sin(theta / 2.0), math.cos(theta / 2.0))


def sonar_value(value, range_m):
    """A Range reading as the UDP report carries it (REP 117: +inf means nothing detected,
    -inf an object too close); NaN stays as the string "NaN", which the driver rejects."""
    if math.isnan(value):
        return "NaN"
    if math.isinf(value):
        return range_m if value > 0 else 0.0
    return float(value)


def dedupe(names):
    """The names in order, each once (a scan's cones share one topic)."""
    seen = []
    for name in names:
        if name not in seen:
            seen.append(name)
    return seen


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def scan_cones(angle_min, angle_increment, ranges, range_max, angles_deg, cone_deg, range_m):
    """A LaserScan reduced to the sonar cones: per sensor the nearest valid ray within half
    the cone of its axis; a reading past the scanner's range is nothing detected (range_m);
    a cone whose rays are all NaN reads NaN. A cone with no ray raises ValueError."""
    half = math.radians(cone_deg) / 2.0
    readings = []
    for k, axis_deg in enumerate(angles_deg):
        axis = math.radians(axis_deg)
        seen, nearest = False, None
        for i, r in enumerate(ranges):
            if abs(wrap(angle_min + i * angle_increment - axis)) > half + 1e-9:
                continue
            seen = True
            if math.isnan(r):
                continue
            value = range_m if (r > range_max or math.isinf(r)) else max(float(r), 0.0)
            nearest = value if nearest is None else min(nearest, value)
        if not seen:
            raise ValueError("the scan has no ray in the cone of sensor %d" % (k + 1))
        readings.append("NaN" if nearest is None else min(nearest, range_m))
    return readings


def cone_scan(readings, angles_deg, cone_deg, rays=360):
    """The simulated robot's sonar as a LaserScan: each ray inside a cone reads that sensor,
    every other ray +inf. Returns (angle_min, angle_increment, ranges)."""
    increment = 2.0 * math.pi / rays
    angle_min = -math.pi
    half = math.radians(cone_deg) / 2.0
    ranges = [math.inf] * rays
    for i in range(rays):
        angle = angle_min + i * increment
        for axis_deg, reading in zip(angles_deg, readings):
            if abs(wrap(angle - math.radians(axis_deg))) <= half + 1e-9:
                ranges[i] = min(ranges[i], reading)
    return angle_min, increment, ranges


# --- Frames: the latest message of each topic, made into reports (no ROS) -----------------


class Frames:
    """What the driver side has heard. `sync` "period": a report each period from the
    latest messages, a fault when one is older than `stale_s`. `sync` "stamps": a report
    whenever odometry and every sonar carry one new stamp (a simulator that steps in lock
    step with its commands). A new goal message is a new run: the report's seq restarts."""

    def __init__(self, names, sync, stale_s):
        """`names`: the topic of each sensor, then odometry's, then the goal's."""
        self.names = names
        sensors = len(names) - 2
        self.sensors = sensors
        self.sync = sync
        self.stale_s = stale_s
        self.sonar = [None] * sensors  # (stamp, value, heard at)
        self.odom = None  # (stamp, (x, y, theta), heard at)
        self.goal = None  # (stamp, (x, y), heard at)
        self.fresh_goal = False
        self.run_start = None
        self.seq = 0
        self.last_stamp = None
        self.last_report_at = None
        self.fault = None

    def on_sonar(self, k, stamp, value, now):
        self.sonar[k] = (stamp, value, now)

    def on_scan(self, stamp, readings, now):
        for k, value in enumerate(readings):
            self.sonar[k] = (stamp, value, now)

    def on_odom(self, stamp, pose, now):
        self.odom = (stamp, pose, now)

    def on_goal(self, stamp, point, now):
        self.goal = (stamp, point, now)
        self.fresh_goal = True

    def _report(self, t, now):
        if self.fresh_goal:
            self.fresh_goal = False
            self.seq = 0
            self.run_start = now
        else:
            self.seq += 1
        self.last_report_at = now
        self.fault = None
        x, y, theta = self.odom[1]
        gx, gy = self.goal[1]
        return {
            "seq": self.seq,
            "t": t,
            "sonar": [s[1] for s in self.sonar],
            "pose": {"x": x, "y": y, "theta": theta},
            "goal": {"x": gx, "y": gy},
        }

    def stamped(self, now):
        """sync "stamps": the report of a new complete frame, or None."""
        if self.odom is None or self.goal is None:
            return None
        stamp = self.odom[0]
        if any(s is None or s[0] != stamp for s in self.sonar) or stamp == self.last_stamp:
            return None
        # The robot's clock went back (a simulator's new run): wait for its goal.
        if self.last_stamp is not None and stamp < self.last_stamp and not self.fresh_goal:
            return None
        self.last_stamp = stamp
        return self._report(stamp / 1e9, now)

    def missing(self, now, stale_s=None):
        """Why a report cannot be made: the topics not heard yet, and those quiet for
        longer than `stale_s` (the goal is sent once, so it never goes stale)."""
        stale_s = self.stale_s if stale_s is None else stale_s
        entries = list(self.sonar) + [self.odom, self.goal]
        unheard, quiet = [], []
        for k, (name, entry) in enumerate(zip(self.names, entries)):
            if entry is None:
                unheard.append(name)
            elif k < len(entries) - 1 and now - entry[2] > stale_s:
                quiet.append(name)
        why = []
        if unheard:
            why.append("no message yet on %s" % ", ".join(dedupe(unheard)))
        if quiet:
            why.append("no message for over %.2f s on %s" % (stale_s, ", ".join(dedupe(quiet))))
        return why

    def tick(self, now):
        """Each period: the report (sync "period") or a fault report, once per fault."""
        if self.sync == "period":
            why = self.missing(now)
            if not why:
                return self._report(now - (self.run_start or now), now)
        else:
            # A lock-step simulator stands still between frames, and a stop sent for a
            # slow frame would be taken as the answer to it: be patient.
            patience = max(self.stale_s, STAMPS_PATIENCE_S)
            if self.last_report_at is None or now - self.last_report_at <= patience:
                return None
            why = self.missing(now, patience) or [
                "no new stamped frame for over %.2f s" % patience
            ]
        if self.goal is None and self.last_report_at is None:
            return None  # nothing has started: no robot to stop
        fault = "; ".join(why)
        if fault == self.fault:
            return None
        self.fault = fault
        return {"seq": self.seq, "fault": fault}


# --- ROS 1 -------------------------------------------------------------------------------


class Ros1:
    """The ROS binding: rospy topics and rosbag. A ROS 2 variant implements the same
    methods over rclpy (and rosbag2_py for `bag`)."""

    def __init__(self, name):
        try:
            import rospy
        except ImportError:
            raise SystemExit(
                "bbfm bridge: rospy is not installed (Debian: apt-get install ros-core "
                "python3-rospy python3-rosbag python3-sensor-msgs python3-geometry-msgs "
                "python3-nav-msgs)"
            )

        self.rospy = rospy
        from geometry_msgs.msg import PoseStamped, Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan, Range
        from std_msgs.msg import String

        self.types = {
            "range": Range,
            "scan": LaserScan,
            "odom": Odometry,
            "goal": PoseStamped,
            "twist": Twist,
            "string": String,
        }
        rospy.init_node(name, anonymous=True, disable_signals=True)

    def publisher(self, topic, kind, latch=False):
        return self.rospy.Publisher(topic, self.types[kind], queue_size=20, latch=latch)

    def subscribe(self, topic, kind, callback):
        # No Nagle: a lock-step loop waits for every message.
        return self.rospy.Subscriber(
            topic, self.types[kind], callback, queue_size=20, tcp_nodelay=True
        )

    def message(self, kind):
        return self.types[kind]()

    def stamp(self, msg):
        return msg.header.stamp.to_nsec()

    def set_stamp(self, msg, t):
        msg.header.stamp = self.rospy.Time.from_sec(t)

    def connected(self, endpoint):
        return endpoint.get_num_connections() > 0

    def bag(self, path):
        import rosbag

        return rosbag.Bag(path, "w")

    def bag_time(self):
        return self.rospy.Time.from_sec(time.time())

    @staticmethod
    def read_bag(path, topic):
        import rosbag

        with rosbag.Bag(path) as bag:
            for _, msg, _ in bag.read_messages(topics=[topic]):
                yield msg.data

    def shutdown(self, why):
        self.rospy.signal_shutdown(why)


def ros_of(version, name):
    if version == 1:
        return Ros1(name)
    raise SystemExit("bbfm bridge: ROS %s is not supported (ROS 1 is)" % version)


# --- The two sides -----------------------------------------------------------------------


def udp_address(text):
    host, port = text.rsplit(":", 1)
    return host, int(port)


def on_stdin_close(callback):
    """Calls `callback` when the standard input closes: the bbfm process is gone."""

    def wait():
        try:
            while sys.stdin.buffer.read(1024):
                pass
        except (OSError, ValueError):
            pass
        callback()

    threading.Thread(target=wait, daemon=True).start()


class DriverSide:
    def __init__(self, ros, config):
        self.ros = ros
        self.config = config
        topics = config["topics"]
        self.topics = topics
        sonar = config["sonar"]
        self.sonar = sonar
        sensors = len(sonar["angles_deg"])
        period = config["period_s"]
        names = [topics["scan"]] * sensors if topics.get("scan") else list(topics["ranges"])
        self.frames = Frames(
            names + [topics["odom"], topics["goal"]],
            config["sync"],
            config["stale_periods"] * period,
        )
        self.lock = threading.Lock()
        self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.udp.connect(udp_address(config["udp"]))
        self.bag = ros.bag(config["bag"]) if config.get("bag") else None
        if self.bag is not None:
            header = ros.message("string")
            header.data = json.dumps(config["log_header"])
            self.bag.write(LOG_TOPIC, header, ros.bag_time())
        self.cmd_vel = ros.publisher(topics["cmd_vel"], "twist")
        self.subscriptions = []
        if topics.get("scan"):
            self.subscriptions.append(ros.subscribe(topics["scan"], "scan", self.on_scan))
        else:
            if len(topics["ranges"]) != sensors:
                raise SystemExit(
                    "bbfm bridge: %d range topics for %d sensors"
                    % (len(topics["ranges"]), sensors)
                )
            for k, topic in enumerate(topics["ranges"]):
                self.subscriptions.append(
                    ros.subscribe(topic, "range", lambda m, k=k, t=topic: self.on_range(k, t, m))
                )
        self.subscriptions.append(ros.subscribe(topics["odom"], "odom", self.on_odom))
        self.running = True
        self.subscriptions.append(ros.subscribe(topics["goal"], "goal", self.on_goal))

    def record(self, topic, msg):
        if self.bag is not None:
            with self.lock:
                self.bag.write(topic, msg, self.ros.bag_time())

    def heard(self, topic, msg, update):
        now = time.monotonic()
        self.record(topic, msg)
        with self.lock:
            update(now)
            report = self.frames.stamped(now) if self.frames.sync == "stamps" else None
        if report is not None:
            self.send(report)

    def on_range(self, k, topic, msg):
        value = sonar_value(msg.range, self.sonar["range_m"])
        self.heard(topic, msg, lambda now: self.frames.on_sonar(k, self.ros.stamp(msg), value, now))

    def on_scan(self, msg):
        try:
            readings = scan_cones(
                msg.angle_min,
                msg.angle_increment,
                msg.ranges,
                msg.range_max,
                self.sonar["angles_deg"],
                self.sonar["cone_deg"],
                self.sonar["range_m"],
            )
        except ValueError as error:
            with self.lock:
                self.frames.fault = None
            self.send({"seq": self.frames.seq, "fault": str(error)})
            return
        self.heard(self.topics["scan"], msg, lambda now: self.frames.on_scan(self.ros.stamp(msg), readings, now))

    def on_odom(self, msg):
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        pose = (p.x, p.y, yaw_of(q.x, q.y, q.z, q.w))
        self.heard(self.topics["odom"], msg, lambda now: self.frames.on_odom(self.ros.stamp(msg), pose, now))

    def on_goal(self, msg):
        point = (msg.pose.position.x, msg.pose.position.y)
        self.heard(self.topics["goal"], msg, lambda now: self.frames.on_goal(self.ros.stamp(msg), point, now))

    def send(self, report):
        report["period_s"] = self.config["period_s"]
        try:
            self.udp.send(json.dumps(report).encode())
        except OSError as error:
            say("cannot reach bbfm drive: %s" % error)
        if "fault" in report:
            say(report["fault"])

    def twist(self, u, omega):
        msg = self.ros.message("twist")
        msg.linear.x = u
        msg.angular.z = omega
        self.cmd_vel.publish(msg)
        self.record(self.topics["cmd_vel"], msg)

    def commands(self):
        while self.running:
            try:
                data = self.udp.recv(65536)
            except OSError:
                if self.running:
                    time.sleep(self.config["period_s"])
                continue
            try:
                command = json.loads(data)
                u, omega = float(command["u"]), float(command["omega"])
            except (ValueError, KeyError, TypeError):
                continue
            self.twist(u, omega)
            if "log" in command and self.bag is not None:
                line = self.ros.message("string")
                line.data = json.dumps(command["log"])
                self.record(LOG_TOPIC, line)

    def ticks(self):
        period = self.config["period_s"]
        next_tick = time.monotonic()
        while self.running:
            next_tick += period
            time.sleep(max(0.0, next_tick - time.monotonic()))
            with self.lock:
                report = self.frames.tick(time.monotonic())
            if report is not None:
                self.send(report)

    def close(self):
        if not self.running:
            return
        self.running = False
        self.twist(0.0, 0.0)
        if self.bag is not None:
            with self.lock:
                self.bag.close()
                self.bag = None

    def run(self):
        say("driver side: %s -> bbfm drive at %s" % (self.describe(), self.config["udp"]))
        done = threading.Event()
        on_stdin_close(done.set)
        threading.Thread(target=self.commands, daemon=True).start()
        threading.Thread(target=self.ticks, daemon=True).start()
        done.wait()
        self.close()
        self.ros.shutdown("bbfm drive ended")

    def describe(self):
        t = self.topics
        sensors = t["scan"] if t.get("scan") else "%s ... %s" % (t["ranges"][0], t["ranges"][-1])
        return "%s, %s, %s; commands on %s" % (sensors, t["odom"], t["goal"], t["cmd_vel"])


class RobotSide:
    """The simulated robot's reports published as a robot's topics, in lock step: each
    report's messages carry its time as their stamp, and the next Twist on cmd_vel is the
    answer to it."""

    def __init__(self, ros, config):
        self.ros = ros
        self.config = config
        self.sonar = config["sonar"]
        topics = config["topics"]
        self.topics = topics
        self.goal = ros.publisher(topics["goal"], "goal", latch=True)
        self.odom = ros.publisher(topics["odom"], "odom")
        if topics.get("scan"):
            self.scan = ros.publisher(topics["scan"], "scan")
            self.ranges = []
        else:
            self.scan = None
            self.ranges = [ros.publisher(t, "range") for t in topics["ranges"]]
        self.twists = []
        self.arrived = threading.Condition()
        self.cmd_vel = ros.subscribe(topics["cmd_vel"], "twist", self.on_twist)
        self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.udp.bind(udp_address(config["udp"]))

    def on_twist(self, msg):
        with self.arrived:
            self.twists.append((msg.linear.x, msg.angular.z))
            self.arrived.notify_all()

    def publish(self, report):
        t = report["t"]
        if report["seq"] == 0:
            goal = self.ros.message("goal")
            self.ros.set_stamp(goal, t)
            goal.header.frame_id = "odom"
            goal.pose.position.x = report["goal"]["x"]
            goal.pose.position.y = report["goal"]["y"]
            goal.pose.orientation.w = 1.0
            self.goal.publish(goal)
        if self.scan is not None:
            msg = self.ros.message("scan")
            self.ros.set_stamp(msg, t)
            msg.header.frame_id = "base_link"
            angle_min, increment, ranges = cone_scan(
                report["sonar"], self.sonar["angles_deg"], self.sonar["cone_deg"]
            )
            msg.angle_min, msg.angle_increment = angle_min, increment
            msg.angle_max = angle_min + increment * (len(ranges) - 1)
            msg.range_min, msg.range_max = 0.0, self.sonar["range_m"]
            msg.ranges = ranges
            self.scan.publish(msg)
        for k, publisher in enumerate(self.ranges):
            msg = self.ros.message("range")
            self.ros.set_stamp(msg, t)
            msg.header.frame_id = "sonar_%d" % (k + 1)
            msg.radiation_type = 0  # ULTRASOUND
            msg.field_of_view = math.radians(self.sonar["cone_deg"])
            msg.min_range, msg.max_range = 0.0, self.sonar["range_m"]
            msg.range = report["sonar"][k]
            publisher.publish(msg)
        odom = self.ros.message("odom")
        self.ros.set_stamp(odom, t)
        odom.header.frame_id, odom.child_frame_id = "odom", "base_link"
        pose = report["pose"]
        odom.pose.pose.position.x, odom.pose.pose.position.y = pose["x"], pose["y"]
        q = odom.pose.pose.orientation
        q.x, q.y, q.z, q.w = quaternion_of(pose["theta"])
        self.odom.publish(odom)

    def wait_for_driver(self, done):
        endpoints = [self.goal, self.odom, self.cmd_vel] + self.ranges
        endpoints += [self.scan] if self.scan is not None else []
        while not all(self.ros.connected(e) for e in endpoints):
            if done.is_set():
                return False
            time.sleep(0.05)
        return True

    def run(self):
        done = threading.Event()
        on_stdin_close(done.set)
        say("robot side: waiting for a driver on %s" % self.topics["cmd_vel"])
        if not self.wait_for_driver(done):
            return self.ros.shutdown("bbfm sim ended")
        host, port = self.udp.getsockname()
        print("ready udp %s:%d" % (host, port), flush=True)
        wait_s = self.config["reply_timeout_s"]
        # A closed socket does not wake a blocked recvfrom: poll for the end instead.
        self.udp.settimeout(0.2)
        while not done.is_set():
            try:
                data, sim = self.udp.recvfrom(65536)
            except socket.timeout:
                continue
            except OSError:
                break
            try:
                report = json.loads(data)
            except ValueError:
                continue
            with self.arrived:
                self.twists.clear()
            self.publish(report)
            with self.arrived:
                if not self.arrived.wait_for(lambda: self.twists, timeout=wait_s):
                    continue
                u, omega = self.twists.pop(0)
            reply = {"seq": report["seq"], "u": u, "omega": omega, "stop": None}
            self.udp.sendto(json.dumps(reply).encode(), sim)
        self.ros.shutdown("bbfm sim ended")


def bag_log(path):
    count = 0
    for line in Ros1.read_bag(path, LOG_TOPIC):
        print(line)
        count += 1
    if count == 0:
        raise SystemExit(
            "bbfm bridge: %s has no %s: it was not recorded by `bbfm drive --ros --record`"
            % (path, LOG_TOPIC)
        )


def main(argv):
    if len(argv) < 2 or argv[0] not in ("driver", "robot", "bag-log"):
        raise SystemExit(__doc__)
    if argv[0] == "bag-log":
        try:
            import rosbag  # noqa: F401
        except ImportError:
            raise SystemExit("bbfm bridge: reading a bag needs rosbag (Debian: python3-rosbag)")
        return bag_log(argv[1])
    config = json.loads(argv[1])
    ros = ros_of(config.get("ros_version", 1), "bbfm_" + argv[0])
    side = DriverSide(ros, config) if argv[0] == "driver" else RobotSide(ros, config)
    side.run()


if __name__ == "__main__":
    main(sys.argv[1:])
