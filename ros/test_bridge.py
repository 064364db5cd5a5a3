"""Unit tests of the ROS bridge's plain-Python part (no ROS needed):
python3 -m unittest discover -s ros -p 'test_*.py' (tests/run-all.sh runs it)."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(__file__))

import bbfm_bridge as bridge  # noqa: E402

ANGLES = [-80.0 + 160.0 * i / 7.0 for i in range(8)]
NAMES = ["/s%d" % k for k in range(1, 9)] + ["/odom", "/goal"]


class Conversions(unittest.TestCase):
    def test_yaw_and_quaternion_are_inverse(self):
        for theta in (-3.0, -1.0, 0.0, 0.5, 3.1):
            self.assertAlmostEqual(bridge.yaw_of(*bridge.quaternion_of(theta)), theta, places=12)

    def test_rep_117_infinities_and_nan(self):
        self.assertEqual(bridge.sonar_value(math.inf, 4.0), 4.0)
        self.assertEqual(bridge.sonar_value(-math.inf, 4.0), 0.0)
        self.assertEqual(bridge.sonar_value(math.nan, 4.0), "NaN")
        self.assertEqual(bridge.sonar_value(1.5, 4.0), 1.5)

    def test_a_scan_reduces_to_the_nearest_ray_of_each_cone(self):
        readings = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]
        angle_min, increment, ranges = bridge.cone_scan(readings, ANGLES, 15.0)
        self.assertEqual(
            bridge.scan_cones(angle_min, increment, ranges, 4.0, ANGLES, 15.0, 4.0), readings
        )
        # A near ray inside cone 4 wins; one just outside every cone changes nothing.
        near = list(ranges)
        near[180 + int(math.degrees(math.radians(ANGLES[3])))] = 0.25
        near[180] = 0.1  # straight ahead: between cones 4 and 5 (+-11.4 deg, 7.5 half-width)
        got = bridge.scan_cones(angle_min, increment, near, 4.0, ANGLES, 15.0, 4.0)
        self.assertEqual(got[3], 0.25)
        self.assertEqual(got[4], readings[4])

    def test_a_scan_past_its_range_is_nothing_and_all_nan_is_nan(self):
        n = 360
        inc = 2 * math.pi / n
        far = bridge.scan_cones(-math.pi, inc, [30.0] * n, 10.0, ANGLES, 15.0, 4.0)
        self.assertEqual(far, [4.0] * 8)
        nan = bridge.scan_cones(-math.pi, inc, [math.nan] * n, 10.0, ANGLES, 15.0, 4.0)
        self.assertEqual(nan, ["NaN"] * 8)

    def test_a_scan_that_misses_a_cone_is_an_error(self):
        # A front-only scan (-30 ... +30 deg) does not see sensors 1 and 8.
        rays = 61
        with self.assertRaises(ValueError) as caught:
            bridge.scan_cones(math.radians(-30), math.radians(1), [1.0] * rays, 4.0, ANGLES, 15.0, 4.0)
        self.assertIn("sensor 1", str(caught.exception))


def heard(frames, stamp, now, sonar=2.0, skip=()):
    for k in range(8):
        if k + 1 not in skip:
            frames.on_sonar(k, stamp, sonar, now)
    frames.on_odom(stamp, (0.0, 0.0, 0.0), now)


class FramesByPeriod(unittest.TestCase):
    def test_no_goal_no_report_then_reports_count_from_the_goal(self):
        frames = bridge.Frames(NAMES, "period", 0.3)
        heard(frames, 1, 0.0)
        self.assertIsNone(frames.tick(0.1))
        frames.on_goal(1, (3.0, 0.0), 0.1)
        first = frames.tick(0.2)
        self.assertEqual((first["seq"], first["goal"]), (0, {"x": 3.0, "y": 0.0}))
        heard(frames, 2, 0.25)
        self.assertEqual(frames.tick(0.3)["seq"], 1)
        frames.on_goal(3, (1.0, 1.0), 0.3)
        self.assertEqual(frames.tick(0.4)["seq"], 0)

    def test_a_quiet_topic_is_one_fault_naming_it(self):
        frames = bridge.Frames(NAMES, "period", 0.3)
        frames.on_goal(1, (3.0, 0.0), 0.0)
        heard(frames, 1, 0.0)
        self.assertIn("sonar", frames.tick(0.1))
        heard(frames, 2, 0.5, skip=(3,))
        fault = frames.tick(0.6)
        self.assertEqual(fault["fault"], "no message for over 0.30 s on /s3")
        self.assertIsNone(frames.tick(0.7), "the same fault is reported once")
        heard(frames, 3, 0.75)
        self.assertIn("sonar", frames.tick(0.8))


class FramesByStamps(unittest.TestCase):
    def test_a_report_per_complete_frame_and_a_new_run_waits_for_its_goal(self):
        frames = bridge.Frames(NAMES, "stamps", 0.3)
        frames.on_goal(0, (3.0, 0.0), 0.0)
        for k in range(7):
            frames.on_sonar(k, 0, 2.0, 0.0)
        self.assertIsNone(frames.stamped(0.0), "sonar 8 and odometry are missing")
        frames.on_sonar(7, 0, 2.0, 0.0)
        frames.on_odom(0, (0.0, 0.0, 0.0), 0.0)
        self.assertEqual(frames.stamped(0.0)["seq"], 0)
        self.assertIsNone(frames.stamped(0.0), "one report per frame")
        heard(frames, 100, 0.01)
        self.assertEqual(frames.stamped(0.01)["seq"], 1)
        # The simulator's next run: its clock starts again; no report before its goal.
        heard(frames, 0, 0.02)
        self.assertIsNone(frames.stamped(0.02))
        frames.on_goal(0, (3.0, 0.0), 0.02)
        self.assertEqual(frames.stamped(0.02)["seq"], 0)

    def test_silence_after_frames_is_a_fault(self):
        frames = bridge.Frames(NAMES, "stamps", 0.3)
        frames.on_goal(0, (3.0, 0.0), 0.0)
        heard(frames, 0, 0.0)
        frames.stamped(0.0)
        self.assertIsNone(frames.tick(0.5), "a lock-step simulator may be slow")
        patience = bridge.STAMPS_PATIENCE_S
        self.assertIsNone(frames.tick(patience - 0.1))
        fault = frames.tick(patience + 0.1)["fault"]
        self.assertIn("no message for over %.2f s on /s1" % patience, fault)


if __name__ == "__main__":
    unittest.main()
