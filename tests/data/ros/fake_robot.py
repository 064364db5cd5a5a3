"""A stand-in ROS robot for tests/integration/drive_ros.rs (run with rospy's Python).

Publishes eight sensor_msgs/Range (/bbfm/sonar_1 ... 8, all 2 m), nav_msgs/Odometry at
the origin facing +x, and once a goal 3 m ahead, at 20 Hz. Prints every Twist it gets on
/cmd_vel as a JSON line. Its standard input steers the faults, one word a line:
`nan K` (sensor K reads NaN), `quiet K` (sensor K stops publishing), `ok` (all well).
It exits when its standard input closes.
"""

import json
import math
import os
import sys
import threading

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Range

rospy.init_node("fake_robot", anonymous=True, disable_signals=True)
sonar = [rospy.Publisher("/bbfm/sonar_%d" % k, Range, queue_size=5) for k in range(1, 9)]
odom = rospy.Publisher("/odom", Odometry, queue_size=5)
goal = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
fault = {"nan": None, "quiet": None}


def on_twist(msg):
    print(json.dumps({"u": msg.linear.x, "omega": msg.angular.z}), flush=True)


rospy.Subscriber("/cmd_vel", Twist, on_twist, tcp_nodelay=True)


def steer():
    for line in sys.stdin:
        words = line.split()
        if words == ["ok"]:
            fault.update(nan=None, quiet=None)
        elif len(words) == 2 and words[0] in fault:
            fault[words[0]] = int(words[1])
    os._exit(0)


threading.Thread(target=steer, daemon=True).start()

while goal.get_num_connections() == 0:
    rospy.sleep(0.05)
target = PoseStamped()
target.header.stamp = rospy.Time.now()
target.header.frame_id = "odom"
target.pose.position.x = 3.0
target.pose.orientation.w = 1.0
goal.publish(target)

rate = rospy.Rate(20)
while not rospy.is_shutdown():
    stamp = rospy.Time.now()
    for k, publisher in enumerate(sonar, start=1):
        if fault["quiet"] == k:
            continue
        reading = Range()
        reading.header.stamp = stamp
        reading.field_of_view = math.radians(15)
        reading.min_range, reading.max_range = 0.0, 4.0
        reading.range = math.nan if fault["nan"] == k else 2.0
        publisher.publish(reading)
    pose = Odometry()
    pose.header.stamp = stamp
    pose.pose.pose.orientation.w = 1.0
    odom.publish(pose)
    rate.sleep()
