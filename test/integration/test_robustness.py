#!/usr/bin/python3
"""rostest: the AV's nodes (no SUMO) get NaN, empty and out-of-order messages
and must neither crash nor pass garbage on; the controller answers an empty
trajectory with a safe braking command."""
import math
import os
import sys
import time
import unittest

import rosnode
import rospy

try:
    from coopdrive.msg import ActuatorCommand, ObjectList, OcpRequest, Trajectory, VehicleState
except ImportError:
    # catkin caches the test environment at the first configure, before the
    # devel space's python folder exists: look for it along CMAKE_PREFIX_PATH.
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(':'):
        d = os.path.join(prefix, 'lib', 'python3', 'dist-packages')
        if os.path.isdir(os.path.join(d, 'coopdrive', 'msg')):
            sys.path.insert(0, d)
            break
    from coopdrive.msg import ActuatorCommand, ObjectList, OcpRequest, Trajectory, VehicleState

NODES = ['/av1/vehicle_sim', '/av1/dmm', '/av1/tactical_decision', '/av1/trajectory_planner', '/av1/vehicle_controller']


class Robustness(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('robustness_test')
        cls.cmds, cls.requests, cls.trajs = [], [], []
        rospy.Subscriber('/av1/actuator_cmd', ActuatorCommand, cls.cmds.append)
        rospy.Subscriber('/av1/ocp_request', OcpRequest, cls.requests.append)
        rospy.Subscriber('/av1/trajectory', Trajectory, cls.trajs.append)
        cls.state = rospy.Publisher('/av1/vehicle_state', VehicleState, queue_size=10)
        cls.objects = rospy.Publisher('/av1/objects', ObjectList, queue_size=10)
        cls.request = rospy.Publisher('/av1/ocp_request', OcpRequest, queue_size=10)
        cls.traj = rospy.Publisher('/av1/trajectory', Trajectory, queue_size=10)
        cls.cmd = rospy.Publisher('/av1/actuator_cmd', ActuatorCommand, queue_size=10)
        deadline = time.time() + 60
        while time.time() < deadline and not all(n in rosnode.get_node_names() for n in NODES):
            time.sleep(0.2)
        time.sleep(2.0)  # connections

    def alive(self):
        names = rosnode.get_node_names()
        return [n for n in NODES if n not in names]

    def test_garbage_changes_nothing_and_crashes_nothing(self):
        stamp = rospy.Time(500.0)
        nan = float('nan')
        bad = VehicleState()
        bad.header.stamp = stamp
        bad.x = bad.y = bad.speed = nan
        self.state.publish(bad)
        self.objects.publish(ObjectList(header=bad.header))
        req = OcpRequest(header=bad.header, desired_speed=nan)
        self.request.publish(req)
        cmd = ActuatorCommand(header=bad.header, steering=nan, drive_force=nan)
        self.cmd.publish(cmd)
        empty = Trajectory(header=bad.header)
        self.traj.publish(empty)
        time.sleep(2.0)
        self.assertEqual(self.alive(), [])
        # Nothing was planned or requested from a NaN state.
        self.assertFalse([r for r in self.requests if r.header.stamp == stamp and r.desired_speed == r.desired_speed])
        self.assertFalse([t for t in self.trajs if t.header.stamp == stamp and t.points])

    def test_a_bad_reference_in_the_request_keeps_the_current_one(self):
        # A lane change request naming a lane the route does not have, and a
        # NaN transition: the planner refuses it, keeps its reference and plans.
        # (Stamp 400: the tests run in name order and nodes drop older stamps.)
        stamp = rospy.Time(400.0)
        s = VehicleState()
        s.header.stamp = stamp
        s.x, s.y, s.speed = 0.0, 0.0, 10.0
        self.state.publish(s)
        self.request.publish(OcpRequest(header=s.header, desired_speed=10.0, route_lane='no_such_lane_0',
                                        transition_s=float('nan'), transition_offset=1.0, transition_length=40.0))
        deadline = time.time() + 20
        while time.time() < deadline and not [t for t in self.trajs if t.header.stamp == stamp]:
            time.sleep(0.1)
        self.assertEqual(self.alive(), [])
        got = [t for t in self.trajs if t.header.stamp == stamp]
        self.assertTrue(got and got[0].points, 'no trajectory for a request with a bad reference')

    def test_empty_trajectory_gets_a_braking_command(self):
        stamp = rospy.Time(600.0)
        s = VehicleState()
        s.header.stamp = stamp
        s.x, s.y, s.speed = 0.0, 0.0, 10.0
        self.state.publish(s)
        self.traj.publish(Trajectory(header=s.header))
        deadline = time.time() + 10
        while time.time() < deadline and not [c for c in self.cmds if c.header.stamp == stamp]:
            time.sleep(0.1)
        got = [c for c in self.cmds if c.header.stamp == stamp]
        self.assertTrue(got)
        self.assertLess(got[-1].drive_force, 0.0)
        self.assertEqual(got[-1].steering, 0.0)
        self.assertTrue(all(math.isfinite(c.drive_force) for c in self.cmds))
        self.assertEqual(self.alive(), [])


if __name__ == '__main__':
    import rostest
    rostest.rosrun('coopdrive', 'robustness', Robustness)
