#!/usr/bin/python3
"""rostest: drives maps/curvy_road through drive.launch (real SUMO, every node)
and checks the KPIs, that two runs give identical KPIs, that a broken scenario
fails at start naming file and key, and that a node dying ends the run with a
kpi.json marked failed. Each run is a roslaunch of its own on its own port."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
from coopdrive_tools import procs as reap  # (what a roslaunch left behind)
CURVY = os.path.join(SHARE, 'maps', 'curvy_road')
# By path: under colcon test the package is found both in the source tree and installed.
DRIVE_LAUNCH = os.path.join(SHARE, 'launch', 'drive.launch')
TIMING_KEYS = {'solve_time_ms', 'real_time_factor', 'deadline_misses'}


def wait_for(predicate, timeout=120.0):
    """Polls until predicate() holds (the machine may be slow to start the stack)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def run_is_under_way(out_dir):
    """The bridge writes <av>_log.csv once SUMO runs and steps are being taken."""
    p = os.path.join(out_dir, 'av1_log.csv')
    return os.path.exists(p) and os.path.getsize(p) > 2000


def launch(scenario, out_dir, extra=(), kill_after=None, kill_node=None):
    port, offset = free_ports.run_ports()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    cmd = ['roslaunch', '-p', str(port), DRIVE_LAUNCH, 'scenario:=' + scenario,
           'output_dir:=' + out_dir, 'v2x_port_offset:=%d' % offset] + list(extra)

    def kill(proc):
        wait_for(lambda: run_is_under_way(out_dir))
        time.sleep(kill_after)
        subprocess.run(['rosnode', 'kill', kill_node], env=env, capture_output=True, timeout=30)
    # A node that dies at start can leave one started in that moment behind (reap.py)
    return reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 600,
                              kill if kill_after is not None else None)


def strip(d):
    return {k: (strip(v) if isinstance(v, dict) else v) for k, v in d.items() if k not in TIMING_KEYS}


class Scenarios(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_rostest_')
        cls.kpi = []
        cls.logs = []
        for i in range(2):
            out = os.path.join(cls.tmp, 'run%d' % i)
            rc, log = launch(CURVY, out)
            cls.logs.append(log)
            path = os.path.join(out, 'kpi.json')
            cls.kpi.append(json.load(open(path)) if os.path.exists(path) else None)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_run_is_ok_and_safe(self):
        k = self.kpi[0]
        self.assertIsNotNone(k, self.logs[0][-3000:])
        self.assertTrue(k['ok'], k.get('error'))
        self.assertTrue(k['arrived'])
        self.assertEqual(k['collisions'], 0)
        # Behind the slower vehicle (9 m/s) the time headway stays >= 1.0 s.
        self.assertIsNotNone(k['min_time_headway_s'])
        self.assertGreaterEqual(k['min_time_headway_s'], 1.0)

    def test_tracking_and_comfort(self):
        k = self.kpi[0]
        self.assertLessEqual(k['rms_lateral_deviation_m'], 0.3)
        self.assertLessEqual(k['max_abs_lat_accel'], 2.5)
        self.assertLessEqual(k['max_speed_over_limit'], 1.0)
        self.assertGreater(k['real_time_factor'], 0.0)  # reported (a benchmark figure, not asserted)

    def test_sumo_records_next_to_kpis(self):
        out = os.path.join(self.tmp, 'run0')
        for f in ('fcd.xml', 'tls_states.xml', 'av1_log.csv'):
            self.assertTrue(os.path.getsize(os.path.join(out, f)) > 0, f)

    def test_two_runs_give_identical_kpis(self):
        self.assertIsNotNone(self.kpi[1], self.logs[1][-3000:])
        self.assertEqual(strip(self.kpi[0]), strip(self.kpi[1]))


    # ----------------------------------------------------------- bad input
    def broken_copy(self):
        self.bad = tempfile.mkdtemp(prefix='coopdrive_bad_')
        self.addCleanup(shutil.rmtree, self.bad, True)
        self.scenario = os.path.join(self.bad, 'scenario')
        shutil.copytree(CURVY, self.scenario)
        return self.bad

    def edit(self, old, new):
        p = os.path.join(self.scenario, 'scenario.yaml')
        text = open(p).read()
        self.assertIn(old, text)
        open(p, 'w').write(text.replace(old, new))

    def test_missing_key_fails_at_start_naming_file_and_key(self):
        self.broken_copy()
        self.edit('    depart_speed: 10.0', '')
        rc, log = launch(self.scenario, os.path.join(self.bad, 'out'))
        self.assertIn('scenario.yaml:avs[0]', log)
        self.assertIn('depart_speed', log)

    def test_missing_route_edge_fails_at_start_naming_it(self):
        self.broken_copy()
        self.edit('route: [E0, E1, E2]', 'route: [E0, E1, E7]')
        rc, log = launch(self.scenario, os.path.join(self.bad, 'out'))
        self.assertIn("unknown route edge 'E7'", log)

    def test_a_dying_node_ends_the_run_marked_failed(self):
        self.broken_copy()  # an intact copy: only the run is disturbed
        out = os.path.join(self.bad, 'out')
        rc, log = launch(self.scenario, out, extra=['lockstep_timeout:=5.0'], kill_after=0.5,
                         kill_node='/av1/stack')  # the AV's one process (av.launch nodelets:=true)
        k = json.load(open(os.path.join(out, 'kpi.json')))
        self.assertFalse(k['ok'])
        self.assertTrue(k['error'], log[-2000:])

    def test_a_sumo_crash_ends_the_run_marked_failed(self):
        self.broken_copy()
        out = os.path.join(self.bad, 'out')
        cfg = os.path.join(self.scenario, 'curvy_road.sumocfg')
        port, offset = free_ports.run_ports()
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
        cmd = ['roslaunch', '-p', str(port), DRIVE_LAUNCH, 'scenario:=' + self.scenario, 'output_dir:=' + out,
               'v2x_port_offset:=%d' % offset]
        started = []

        def crash(proc):
            started.append(wait_for(lambda: run_is_under_way(out)))
            subprocess.run(['pkill', '-9', '-f', cfg])  # only this run's SUMO has this config path
        rc, log = reap.run_roslaunch(cmd, env, out + '_ros_log', 120, crash)
        self.assertTrue(started[0], 'the run did not start')
        k = json.load(open(os.path.join(out, 'kpi.json')))
        self.assertFalse(k['ok'], log[-2000:])
        self.assertIn('SUMO', k['error'])


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'scenarios', Scenarios)
