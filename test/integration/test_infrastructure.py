#!/usr/bin/python3
"""rostest: the cooperative intersection scenarios through drive.launch (real SUMO,
RSU emulator, UDP V2X). AGLOSA against the same run with advice off; the red
light without advice; garbage datagrams during a run."""
import csv
import json
import os
import random
import shutil
import socket
import sys
import tempfile
import threading
import time
import unittest

import rospkg
import yaml

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
from coopdrive_tools import procs as reap  # (what a roslaunch left behind)
DRIVE_LAUNCH = os.path.join(SHARE, 'launch', 'drive.launch')
STOP_LINE_S = 689.6   # in_W_0's length: the stop line on av1's route [m]
GREEN_AT = 57.0       # av1's link turns green [s]
FRONT = 2.2           # urdf: CoG to front bumper [m]


def av1_port(v2x_port_offset=0):
    """av1's UDP port (src/nodes/v2x_ports.hpp): port_base + offset + 2 + its
    index in scenario.yaml's avs (av1 is the first: 0)."""
    return free_ports.block(os.path.join(SHARE, 'config', 'v2x.yaml'), v2x_port_offset, 1)['avs'][0]


def num(v):
    try:
        return float(v)
    except ValueError:
        return v  # the text columns (sources, signal, lane change)


def run(scenario, out_dir, extra=(), ports=None):
    port, offset = ports or free_ports.run_ports()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    cmd = ['roslaunch', '-p', str(port), DRIVE_LAUNCH, 'scenario:=' + os.path.join(SHARE, 'maps', scenario),
           'output_dir:=' + out_dir, 'v2x_port_offset:=%d' % offset] + list(extra)
    _, out = reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 900)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    with open(os.path.join(out_dir, 'av1_log.csv')) as f:
        log = [{k: num(v) for k, v in r.items()}
               for r in csv.DictReader(f)]
    return kpi, log, out


class Infrastructure(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_infra_')
        cls.on = run('aglosa_intersection', os.path.join(cls.tmp, 'on'))
        cls.off = run('aglosa_intersection', os.path.join(cls.tmp, 'off'), ['advice:=false'])
        cls.red = run('red_light', os.path.join(cls.tmp, 'red'))
        cls.lam = run('lam_lane_change', os.path.join(cls.tmp, 'lam'))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_aglosa_crosses_after_green_without_stopping(self):
        kpi, log, out = self.on
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        self.assertEqual(kpi['collisions'], 0)
        self.assertEqual(kpi['red_light_violations'], 0)
        self.assertEqual(kpi['stops'], 0)
        self.assertTrue(kpi['arrived'])
        last150 = [r['speed'] for r in log if STOP_LINE_S - 150.0 <= r['s'] + FRONT <= STOP_LINE_S]
        self.assertTrue(last150)
        self.assertGreater(min(last150), 0.1)  # never stands (the stops KPI's threshold)
        crossing = next(r['t'] for r in log if r['s'] + FRONT >= STOP_LINE_S)
        self.assertGreaterEqual(crossing, GREEN_AT)
        self.assertTrue(any(r['speed_source'] == 'aglosa' for r in log))

    def test_aglosa_beats_the_run_without_advice(self):
        on, off = self.on[0], self.off[0]
        self.assertTrue(off and off['ok'], self.off[2][-3000:])
        self.assertEqual(off['red_light_violations'], 0)
        self.assertLess(on['stops'], off['stops'])
        self.assertTrue(on['arrived'] and off['arrived'])
        self.assertLessEqual(on['travel_time_s'], off['travel_time_s'])

    def test_red_light_stops_before_the_line_and_goes_on_green(self):
        kpi, log, out = self.red
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        self.assertEqual(kpi['red_light_violations'], 0)
        self.assertGreaterEqual(kpi['stops'], 1)
        standing = [r for r in log if r['speed'] < 0.1 and r['t'] < GREEN_AT]
        self.assertTrue(standing)
        gap = STOP_LINE_S - (standing[-1]['s'] + FRONT)  # front bumper to the line
        self.assertGreaterEqual(gap, 0.5)
        self.assertLessEqual(gap, 5.0)
        crossing = next(r['t'] for r in log if r['s'] + FRONT >= STOP_LINE_S)
        self.assertGreaterEqual(crossing, GREEN_AT)
        self.assertTrue(kpi['arrived'])

    def test_lam_lane_change_into_the_minimum_cost_gap(self):
        kpi, log, out = self.lam
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        self.assertEqual(kpi['collisions'], 0)
        with open(os.path.join(SHARE, 'maps', 'lam_lane_change', 'scenario.yaml')) as f:
            lam = yaml.safe_load(f)['infrastructure']['lam'][0]
        lc = kpi['per_av']['av1']['lane_change']
        self.assertEqual(lc['state'], 'done', lc)
        self.assertEqual(lc['target_lane'], lam['target_lane'])
        # Gaps front to back: 0 ahead of L1, 1 L1-L2 (too short), 2 L2-L3: the
        # second gap between the three cars is the one of minimum cost.
        self.assertEqual((lc['gap_preceding'], lc['gap_following'], lc['gap_index']), ('L2', 'L3', 2), lc)
        self.assertEqual(lc['aborts'], 0)
        self.assertGreater(lc['done_distance_to_stop_line_m'], lam['threshold_distance'])
        self.assertGreaterEqual(lc['min_new_follower_headway_s'], 1.0)
        # Triggered at the LAM's distance, merging (speed adapted to L3) before changing.
        states = [r['lane_change'] for r in log]
        first_merge = states.index('merging')
        self.assertLess(first_merge, states.index('changing'))
        self.assertGreaterEqual(STOP_LINE_S - log[first_merge]['s'], lam['threshold_distance'])
        self.assertLessEqual(STOP_LINE_S - log[first_merge]['s'], lam['trigger_distance'] + 2.0)
        self.assertTrue(any(r['speed_source'] == 'merging' for r in log))
        # On the target lane afterwards, on its centre line, comfortably.
        self.assertEqual(log[-1]['route_lane'], lam['target_lane'])
        self.assertLess(abs(log[-1]['lateral_deviation']), 0.2)
        self.assertLessEqual(kpi['max_abs_lat_accel'], 2.0)
        self.assertLess(kpi['rms_lateral_deviation_m'], 0.1)

    def test_garbage_datagrams_change_nothing(self):
        stop = threading.Event()
        sent = [0]
        ports = free_ports.run_ports()
        target = ('127.0.0.1', av1_port(ports[1]))

        def spam():
            rng = random.Random(7)
            sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            good = bytes.fromhex('43445658')  # the magic alone, and worse
            while not stop.is_set():
                n = rng.randrange(0, 300)
                data = (good if rng.random() < 0.3 else b'') + bytes(rng.randrange(256) for _ in range(n))
                sock.sendto(data, target)
                sent[0] += 1
                time.sleep(0.002)

        th = threading.Thread(target=spam, daemon=True)
        th.start()
        try:
            kpi, log, out = run('aglosa_intersection', os.path.join(self.tmp, 'garbage'), ports=ports)
        finally:
            stop.set()
            th.join()
        self.assertGreater(sent[0], 1000)
        ref = self.on[0]
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        for k in ('collisions', 'red_light_violations', 'stops', 'arrived'):
            self.assertEqual(kpi[k], ref[k], k)
        # UDP arrival within a lockstep step is not ordered, so advice may act one
        # step earlier or later: continuous KPIs agree to that, not to the bit.
        self.assertAlmostEqual(kpi['travel_time_s'], ref['travel_time_s'], delta=0.5)
        self.assertAlmostEqual(kpi['rms_lateral_deviation_m'], ref['rms_lateral_deviation_m'], delta=0.01)


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'infrastructure', Infrastructure)
