#!/usr/bin/python3
"""rostest dmm_obstacles.test / dmm_lam.test: the HMETC DMM (D3.3 3.2.1,
docs/dmm.md) in closed loop against real SUMO. Each test asserts the sequence
of DMM states and transitions that fired (the recorded Manoeuvre: the
dmm_* columns of <av>_log.csv and kpi.json per_av.dmm.transitions) and the
KPIs. Which scenarios run: the `group` argument (obstacles | lam).
 - static_obstacle: S&G >= 5 m behind a broken-down car while the left lane is
   busy, the gap not shrinking for >= 60 s; then LLC as soon as the lane
   clears, LK; no collision.
 - slow_leader: DK at the keep distance behind a slower leader while the left
   lane is blocked; LLC when it clears, overtaking, RLC back; |a_lat| <= 2.
 - destination: DEST stops the front within 2 m of arrival_pos, |a| <= 3.
 - lam_abort: the target gap's leader brakes hard during the LAM change:
   T15(2) abort back to the origin lane, counted, no collision.
 - lam_refused: no safe gap ever: the LAM is refused at the threshold
   distance, no lane change.
 - lam_aglosa: the LAM change and AGLOSA at one junction (fig. 25)."""
import csv
import json
import os
import shutil
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import rospkg
import yaml

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
from coopdrive_tools import procs as reap  # (what a roslaunch left behind)
DRIVE_LAUNCH = os.path.join(SHARE, 'launch', 'drive.launch')
DMM = yaml.safe_load(open(os.path.join(SHARE, 'config', 'dmm.yaml')))['dmm']
LK, DK, SG, LLC, RLC, DEST = range(6)
GROUPS = {'obstacles': ['static_obstacle', 'slow_leader', 'destination'],
          'lam': ['lam_abort', 'lam_refused', 'lam_aglosa']}


def run(scenario, out_dir):
    port, offset = free_ports.run_ports()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    cmd = ['roslaunch', '-p', str(port), DRIVE_LAUNCH, 'scenario:=' + os.path.join(SHARE, 'maps', scenario),
           'output_dir:=' + out_dir, 'v2x_port_offset:=%d' % offset]
    _, out = reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 900)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    log = []
    if os.path.exists(os.path.join(out_dir, 'av1_log.csv')):
        with open(os.path.join(out_dir, 'av1_log.csv')) as f:
            log = [r for r in csv.DictReader(f) if int(float(r['dmm_state'])) >= 0]
    return kpi, log, out


NAMES = ['LANE_KEEP', 'DISTANCE_KEEP', 'STOP_AND_GO', 'LEFT_LANE_CHANGE', 'RIGHT_LANE_CHANGE', 'DESTINATION']


def fired(kpi):
    """[(t, s, from, to, Tn, c)]: the transitions of the recorded Manoeuvre, one
    per stamp (kpi.json per_av.dmm.transitions, which the bridge records from
    each Manoeuvre it receives, republished ones ignored)."""
    return [(x['t'], x['s'], NAMES.index(x['from']), NAMES.index(x['to']), x['transition'], x['condition'])
            for x in kpi['per_av']['av1']['dmm']['transitions']]


def seq(trs):
    return [(f, to, n, c) for (_t, _s, f, to, n, c) in trs]


def last_positions(fcd, ids):
    pos = {}
    for _, el in ET.iterparse(fcd):
        if el.tag == 'timestep':
            for v in el.findall('vehicle'):
                if v.get('id') in ids:
                    pos[v.get('id')] = float(v.get('x'))
            el.clear()
    return pos


class _Runs(unittest.TestCase):
    group = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_dmm_')
        cls.runs = {s: run(s, os.path.join(cls.tmp, s)) for s in GROUPS[cls.group]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def get(self, s):
        kpi, log, out = self.runs[s]
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        self.assertEqual(kpi['collisions'], 0, kpi['collision_log'])
        self.assertGreater(len(log), 100, 'no DMM recorded')
        trs = fired(kpi)
        # the log's per-step record of the Manoeuvre agrees with it
        self.assertEqual(sum(1 for r in log if int(float(r['dmm_transition']))), len(trs))
        return kpi, log, trs


class Obstacles(_Runs):
    group = 'obstacles'

    # ---------------------------------------------------------------- static_obstacle
    def test_static_obstacle(self):
        kpi, log, trs = self.get('static_obstacle')
        # LK -T5(1)-> S&G (static obstacle, the left lane busy) -T14(2)-> LLC -T15(1)-> LK,
        # then back right in front of it: -T16(3)-> RLC -T19(1)-> LK
        self.assertEqual(seq(trs), [(LK, SG, 5, 1), (SG, LLC, 14, 2), (LLC, LK, 15, 1), (LK, RLC, 16, 3),
                                    (RLC, LK, 19, 1)], trs)
        t_llc = [t for (t, _s, f, to, n, c) in trs if n == 14][0]
        # Standing behind it: >= 5 m, for >= 60 s, the gap not shrinking (today's
        # creep drove into it after ~80 s).
        stand = [r for r in log if int(float(r['dmm_state'])) == SG and float(r['speed']) < 0.05]
        self.assertGreater(float(stand[-1]['t']) - float(stand[0]['t']), 60.0)
        gaps = [float(r['front_gap']) for r in stand]
        self.assertGreaterEqual(min(gaps), 5.0)
        self.assertLess(max(gaps) - min(gaps), 0.05, 'the gap to the standing car changed while waiting')
        s_stand = [float(r['s']) for r in stand]
        self.assertLess(max(s_stand) - min(s_stand), 0.05)
        # The change starts as soon as the left lane clears (the stream's last car passes at 88.8 s).
        self.assertLess(t_llc, 92.0)
        self.assertGreater(t_llc, 85.0)
        self.assertTrue(kpi['arrived'])
        self.assertLessEqual(kpi['per_av']['av1']['max_abs_lat_accel'], 2.0)

    # ---------------------------------------------------------------- slow_leader
    def test_slow_leader(self):
        kpi, log, trs = self.get('slow_leader')
        # LK -T1(1)-> DK -T13(2)-> LLC -T15(1)-> LK -T16(3)-> RLC -T19(1)-> LK
        self.assertEqual(seq(trs), [(LK, DK, 1, 1), (DK, LLC, 13, 2), (LLC, LK, 15, 1), (LK, RLC, 16, 3),
                                    (RLC, LK, 19, 1)], trs)
        # DK starts at the keep distance of the ego's speed (keep_standstill + keep_time_gap v).
        t_dk = trs[0][0]
        r = min(log, key=lambda x: abs(float(x['t']) - t_dk))
        keep = DMM['keep_standstill'] + DMM['keep_time_gap'] * float(r['speed'])
        self.assertLessEqual(float(r['front_gap']), keep)
        self.assertGreater(float(r['front_gap']), keep - 3.0)
        # While in DK the ego follows the leader at its speed (7 m/s) and stays within the keep distance.
        dk = [x for x in log if int(float(x['dmm_state'])) == DK and float(x['t']) > t_dk + 15.0]
        self.assertGreater(len(dk), 50)
        self.assertLess(max(abs(float(x['speed']) - 7.0) for x in dk), 0.5)
        # Overtaken: av1 ends ahead of the leader, back on the right lane.
        pos = last_positions(os.path.join(self.tmp, 'slow_leader', 'fcd.xml'), {'av1', 'leader'})
        self.assertGreater(pos['av1'], pos['leader'] + 20.0)
        self.assertEqual(log[-1]['route_lane'], 'E0_0')
        self.assertLessEqual(kpi['per_av']['av1']['max_abs_lat_accel'], 2.0)
        self.assertGreaterEqual(kpi['min_time_headway_s'], 1.0)

    # ---------------------------------------------------------------- destination
    def test_destination(self):
        kpi, log, trs = self.get('destination')
        # overtakes the slower car ahead (T12(2)), which then moves into the
        # left lane in front of it: DK (T1(1)); then DEST near arrival_pos (T8(1))
        self.assertEqual(seq(trs), [(LK, LLC, 12, 2), (LLC, LK, 15, 1), (LK, DK, 1, 1), (DK, DEST, 8, 1)], trs)
        self.assertEqual(int(float(log[-1]['dmm_state'])), DEST)
        a = kpi['per_av']['av1']
        self.assertTrue(a['destination_reached'])
        self.assertLessEqual(abs(a['destination_error']), 2.0)
        self.assertLessEqual(a['max_abs_long_accel'], 3.0)
        self.assertTrue(kpi['arrived'])


class Lam(_Runs):
    group = 'lam'

    # ---------------------------------------------------------------- lam_abort
    def test_lam_abort(self):
        kpi, log, trs = self.get('lam_abort')
        s = seq(trs)
        self.assertEqual(s[0], (LK, LLC, 12, 1), trs)
        self.assertEqual(s[1], (LLC, LK, 15, 2), trs)  # aborted: L2 braked hard in the change
        a = kpi['per_av']['av1']
        self.assertGreaterEqual(a['dmm']['lane_change_aborts'], 1)
        self.assertGreaterEqual(a['lane_change']['aborts'], 1)
        self.assertTrue(a['dmm']['transitions'][1].get('abort'))
        # Back on the origin lane after the abort (the route lane never left it until a new change).
        # the abort follows L2's hard braking (the event when av1 reaches s = 370 m) within 1 s
        self.assertEqual([e['vehicle'] for e in kpi['events']], ['L2'])
        self.assertTrue(0.0 <= trs[1][0] - kpi['events'][0]['t'] <= 1.0, (trs, kpi['events']))
        t_abort, t_next = trs[1][0], (trs[2][0] if len(trs) > 2 else 1e9)
        back = [x for x in log if t_abort + 3.0 < float(x['t']) < t_next]
        self.assertTrue(back)
        self.assertEqual({x['route_lane'] for x in back}, {'in_W_0'})
        self.assertLess(max(abs(float(x['lateral_deviation'])) for x in back), 0.5)

    # ---------------------------------------------------------------- lam_refused
    def test_lam_refused(self):
        kpi, log, trs = self.get('lam_refused')
        self.assertFalse([x for x in seq(trs) if x[1] in (LLC, RLC)], trs)
        lam = [int(float(x['lam_status'])) for x in log]
        self.assertIn(1, lam)  # pending ...
        first_refused = [x for x in log if int(float(x['lam_status'])) == 3][0]
        # ... retried until the threshold distance (150 m before the line at s = 689.6), then refused.
        self.assertAlmostEqual(float(first_refused['s']), 689.6 - 150.0, delta=3.0)
        self.assertEqual({x['route_lane'] for x in log}, {'in_W_0'})
        a = kpi['per_av']['av1']
        self.assertEqual(a['dmm']['lam_refused'], 1)
        self.assertEqual(a['dmm']['lam_accepted'], 0)
        self.assertEqual(kpi['red_light_violations'], 0)

    # ---------------------------------------------------------------- lam_aglosa
    def test_lam_aglosa(self):
        kpi, log, trs = self.get('lam_aglosa')
        s = seq(trs)
        self.assertEqual(s[:2], [(LK, LLC, 12, 1), (LLC, LK, 15, 1)], trs)
        self.assertFalse([x for x in s[2:] if x[1] in (LLC, RLC)], trs)  # one change, no flapping
        t_done = [t for (t, _s, f, to, n, c) in trs if n == 15][0]
        after = [x for x in log if float(x['t']) > t_done]
        self.assertTrue(any(float(x['aglosa_speed']) > 0 for x in after), 'no AGLOSA advice on the target lane')
        self.assertEqual(kpi['red_light_violations'], 0, kpi['red_light_log'])
        self.assertEqual(kpi['stops'], 0)
        self.assertTrue(kpi['arrived'])
        self.assertLessEqual(kpi['per_av']['av1']['max_abs_lat_accel'], 2.0)


if __name__ == '__main__':
    import rostest
    group = next((a.split(':=')[1] for a in sys.argv if a.startswith('group:=')), 'obstacles')
    rostest.rosrun(PKG, 'dmm_' + group, {'obstacles': Obstacles, 'lam': Lam}[group], sys.argv)
