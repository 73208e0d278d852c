#!/usr/bin/python3
"""rostest actuated.test: maps/actuated_intersection (SUMO's vehicle-actuated
program, random cross traffic, AGLOSA on with predicted SPaT timing) over ten
traffic seeds. Per seed: the run is ok and arrives, no collision, no red-light
violation judged independently from SUMO's own records (fcd.xml +
tls_states.xml, coopdrive_tools.sumo.red), and kpi.json's red-light count
equals that independent count. Each run is a roslaunch on its own ROS port and
V2X port offset."""
import json
import os
import shutil
import sys
import tempfile
import unittest

import rospkg

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
DRIVE_LAUNCH = os.path.join(SHARE, 'launch', 'drive.launch')
SCENARIO = os.path.join(SHARE, 'maps', 'actuated_intersection')
NET = os.path.join(SCENARIO, 'actuated.net.xml')
from coopdrive_tools.sumo import red as red_violations
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
from coopdrive_tools import procs as reap  # (what a roslaunch left behind)

SEEDS = range(1, 11)


def run(seed, out_dir):
    port, offset = free_ports.run_ports()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    cmd = ['roslaunch', '-p', str(port), DRIVE_LAUNCH, 'scenario:=' + SCENARIO, 'output_dir:=' + out_dir,
           'seed:=%d' % seed, 'v2x_port_offset:=%d' % offset]
    _, out = reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 900)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    return kpi, out


class ActuatedIntersection(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_actuated_')
        cls.runs = {}
        for seed in SEEDS:
            out = os.path.join(cls.tmp, 'seed%d' % seed)
            kpi, log = run(seed, out)
            independent = None
            if kpi is not None:
                independent = red_violations.count_violations(
                    NET, os.path.join(out, 'fcd.xml'), os.path.join(out, 'tls_states.xml'), vehicles=['av1'])
            cls.runs[seed] = (kpi, log, independent)
            print('seed %d: %s' % (seed, None if kpi is None else
                                    {k: kpi[k] for k in ('ok', 'stops', 'travel_time_s', 'red_light_violations',
                                                          'collisions', 'deadline_misses')}), file=sys.stderr)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_seed_runs_to_its_end_and_arrives(self):
        for seed, (kpi, log, _) in self.runs.items():
            self.assertTrue(kpi and kpi['ok'], 'seed %d: %s' % (seed, log[-3000:]))
            self.assertTrue(kpi['arrived'], 'seed %d' % seed)

    def test_no_collision(self):
        for seed, (kpi, _, _) in self.runs.items():
            self.assertEqual(kpi['collisions'], 0, 'seed %d: %s' % (seed, kpi['collision_log']))

    def test_never_enters_on_red_judged_from_sumos_own_records(self):
        for seed, (kpi, _, ind) in self.runs.items():
            self.assertIsNotNone(ind, 'seed %d' % seed)
            self.assertEqual(ind['total'], 0, 'seed %d: %s' % (seed, ind['violations']))
            # the AV's crossing was judged (seen, on a connection, with a state), not skipped
            self.assertEqual(ind['warnings'], [], 'seed %d' % seed)
            self.assertEqual([c['tl'] for c in ind['crossings']], ['J1'], 'seed %d' % seed)

    def test_kpi_red_light_count_equals_the_independent_count(self):
        for seed, (kpi, _, ind) in self.runs.items():
            self.assertEqual(kpi['red_light_violations'], ind['total'], 'seed %d' % seed)

    def test_the_signal_is_actuated_and_advised_with_a_predicted_window(self):
        # the RSU saw the program as actuated (not the fixed-time path)
        _, log, _ = self.runs[1]
        self.assertIn('(actuated): predicted timing', log)


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'actuated', ActuatedIntersection)
