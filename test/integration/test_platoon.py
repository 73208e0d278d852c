#!/usr/bin/python3
"""rostest platoon_urban.test / platoon_string.test / platoon_lossy.test: the
platoon logic (docs/platoon.md, D3.3 3.1.3.3) with several AVs, each with its
full stack, in one real SUMO. Every AV's stack is started from the scenario's
AV list (coopdrive_tools.launch); the platoon states come from the recorded
PlatoonStatus (the pl_* columns of <av>_log.csv the bridge writes), the
headways from SUMO's own positions (fcd.xml: the front bumper; the roads here
are straight along x).
 - urban (maps/platoon_urban): forming, the time headway to 1.5 +- 0.1 s
   within 30 s of forming and holding, GAP 3.0 +- 0.2 s before the merging car
   enters, CLOSE again after it turned off, av2 LEAVING before its turn; the
   headway never below 1.0 s; no collision.
 - string (maps/platoon_string): four AVs in one platoon; after the leader's
   speed step 14 -> 8 m/s each follower's peak speed error and peak spacing
   error no larger than its predecessor's.
 - lossy: platoon_urban with 30 % of V2V datagrams lost, 100 ms latency and
   20 ms jitter in v2x_channel: no collision, headway >= 1.0 s, and the
   platoon holds or falls back to NORMAL distance: never CLOSE / GAP on a
   stale predecessor message."""
import csv
import json
import math
import os
import shutil
import subprocess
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
MAKE_LAUNCH = [sys.executable, '-m', 'coopdrive_tools', 'launch']  # coopdrive launch
PLATOON = yaml.safe_load(open(os.path.join(SHARE, 'config', 'platoon.yaml')))
NOT_IN, FORMING, IN_PLATOON, LEAVING = range(4)
NORMAL, CLOSE, GAP = range(3)
MOVING = 5.0  # [m/s] time headways are compared while the follower moves at least this fast


def run(name, scenario, out_dir, extra=()):
    with open(os.path.join(SHARE, 'maps', scenario, 'scenario.yaml')) as f:
        port, offset = free_ports.run_ports(len(yaml.safe_load(f)['avs']))
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    launch = os.path.join(out_dir, 'run.launch')
    subprocess.run(MAKE_LAUNCH + [os.path.join(SHARE, 'maps', scenario), launch],
                   check=True, env=env, capture_output=True, text=True)
    cmd = ['roslaunch', '-p', str(port), launch, 'scenario:=' + os.path.join(SHARE, 'maps', scenario),
           'output_dir:=' + out_dir, 'v2x_port_offset:=%d' % offset] + list(extra)
    _, out = reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 1200)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    return kpi, out


def read_log(out_dir, av):
    rows = []
    with open(os.path.join(out_dir, av + '_log.csv')) as f:
        for r in csv.DictReader(f):
            rows.append({'t': float(r['t']), 'speed': float(r['speed']), 'state': int(float(r['pl_state'])),
                         'distance': int(float(r['pl_distance'])), 'predecessor': r['pl_predecessor'],
                         'fresh': r['pl_fresh'] == '1', 'target': float(r['pl_headway_target']),
                         'transition': r['pl_transition']})
    return rows


def fcd(out_dir):
    """{t: {id: (x, y, speed, lane, length)}} from SUMO's fcd.xml (x, y: the front bumper)."""
    steps = {}
    for _, el in ET.iterparse(os.path.join(out_dir, 'fcd.xml')):
        if el.tag == 'timestep':
            steps[round(float(el.get('time')), 3)] = {
                v.get('id'): (float(v.get('x')), float(v.get('y')), float(v.get('speed')), v.get('lane'))
                for v in el.findall('vehicle')}
            el.clear()
    return steps


LENGTH = 4.6  # [m] the AV body (urdf/vehicle.urdf); SUMO cars here are 4.5 m


def headway(steps, follower, lengths):
    """[(t, h, leader)]: the follower's time headway to the nearest vehicle ahead in its lane (same y
    within 1.6 m, x ahead), from SUMO's positions; while it moves faster than MOVING."""
    out = []
    for t in sorted(steps):
        v = steps[t]
        if follower not in v:
            continue
        x, y, speed, _lane = v[follower]
        if speed < MOVING:
            continue
        best, who = math.inf, None
        for vid, (xo, yo, _so, _lo) in v.items():
            if vid == follower or abs(yo - y) > 1.6 or xo <= x:
                continue
            gap = xo - lengths.get(vid, 4.5) - x
            if gap < best:
                best, who = gap, vid
        if who is not None:
            out.append((t, best / speed, who))
    return out


def sim_t(steps):
    """SUMO time of the run's t = 0 (the bridge's ROS time 0 is its first step)."""
    return min(steps)


class PlatoonBase(unittest.TestCase):
    """The run machinery; each group's class below holds only its own test (nothing skipped)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_platoon_')

    @classmethod
    def tearDownClass(cls):
        keep = os.environ.get('COOPDRIVE_KEEP_TEST_OUTPUT')
        if keep:
            shutil.copytree(cls.tmp, os.path.join(keep, os.path.basename(cls.tmp)), dirs_exist_ok=True)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def _run(self, name, scenario, extra=()):
        out_dir = os.path.join(self.tmp, name)
        os.makedirs(out_dir, exist_ok=True)
        kpi, out = run(name, scenario, out_dir, extra)
        self.assertIsNotNone(kpi, 'no kpi.json:\n' + out[-3000:])
        self.assertTrue(kpi['ok'], json.dumps(kpi.get('error', ''))[:500] + '\n' + out[-3000:])
        self.assertEqual(kpi['collisions'], 0)
        return out_dir, kpi

    def _urban_common(self, out_dir, kpi):
        steps = fcd(out_dir)
        lengths = {'av1': LENGTH, 'av2': LENGTH}
        av2 = read_log(out_dir, 'av2')
        t0 = sim_t(steps)
        hw = [(t - t0, h, who) for t, h, who in headway(steps, 'av2', lengths)]
        self.assertTrue(hw, 'av2 never had a vehicle ahead in its lane')
        worst = min(hw, key=lambda x: x[1])
        self.assertGreaterEqual(worst[1], 1.0, 'av2 headway %.2f s to %s at t=%.1f' % (worst[1], worst[2], worst[0]))
        self.assertTrue(kpi['per_av']['av2']['arrived'] and kpi['per_av']['av1']['arrived'], 'an AV did not arrive')
        return steps, av2, hw


class UrbanTest(PlatoonBase):
    def test_urban(self):
        out_dir, kpi = self._run('urban', 'platoon_urban')
        steps, av2, hw = self._urban_common(out_dir, kpi)
        states = [r['state'] for r in av2]
        self.assertIn(FORMING, states, 'av2 never formed')
        t_form = next(r['t'] for r in av2 if r['state'] == FORMING)
        t_in = next(r['t'] for r in av2 if r['state'] == IN_PLATOON)
        self.assertLess(t_in, t_form + 10.0)
        # the merger enters the platoon's lane: its lane becomes b_0
        t0 = sim_t(steps)
        t_enter = next(t - t0 for t in sorted(steps) if steps[t].get('merger', (0, 0, 0, ''))[3] == 'b_0')
        t_gap = next(r['t'] for r in av2 if r['distance'] == GAP)
        self.assertLess(t_gap, t_enter, 'GAP opened only after the merger entered')
        # 1.5 +- 0.1 s within 30 s of forming, and held until the GAP opens
        to_av1 = [(t, h) for t, h, who in hw if who == 'av1']
        reached = [t for t, h in to_av1 if abs(h - PLATOON['close_headway']) <= 0.1 and t <= t_form + 30.0]
        self.assertTrue(reached, 'headway 1.5 +- 0.1 s not reached within 30 s of forming (t=%.1f); closest: %s' % (
            t_form, min(to_av1, key=lambda x: abs(x[1] - 1.5)) if to_av1 else None))
        held = [(t, h) for t, h in to_av1 if reached[0] <= t < t_gap]
        bad = [(t, h) for t, h in held if abs(h - PLATOON['close_headway']) > 0.1]
        self.assertFalse(bad, 'CLOSE headway left 1.5 +- 0.1 s: %s' % bad[:5])
        # 3.0 +- 0.2 s just before the merger enters (the last 0.5 s)
        before = [h for t, h, who in hw if who == 'av1' and t_enter - 0.5 <= t < t_enter]
        self.assertTrue(before, 'no headway sample before the merger entered at %.1f' % t_enter)
        for h in before:
            self.assertAlmostEqual(h, PLATOON['gap_headway'], delta=0.2)
        # CLOSE again after it turned off, then av2 leaves at its turn
        after = [r for r in av2 if r['t'] > t_enter]
        self.assertIn(CLOSE, [r['distance'] for r in after], 'never CLOSE again after the merge')
        self.assertIn(LEAVING, [r['state'] for r in after], 'av2 never left')
        t_leave = next(r['t'] for r in after if r['state'] == LEAVING)
        self.assertIn('diverge', next(r['transition'] for r in after if r['state'] == LEAVING))
        self.assertGreater(t_leave, next(r['t'] for r in after if r['distance'] == CLOSE))


class LossyTest(PlatoonBase):
    def test_lossy(self):
        out_dir, kpi = self._run('lossy', 'platoon_urban', ['v2x_loss:=0.3', 'v2x_latency:=0.1', 'v2x_jitter:=0.02'])
        channel = json.load(open(os.path.join(out_dir, 'v2x_channel.json')))
        self.assertGreater(channel['counters']['dropped_loss'], 0, 'the channel dropped nothing')
        _steps, av2, _hw = self._urban_common(out_dir, kpi)
        self.assertIn(IN_PLATOON, [r['state'] for r in av2], 'never formed under loss')
        stale_close = [r['t'] for r in av2 if r['distance'] in (CLOSE, GAP) and not r['fresh']]
        self.assertFalse(stale_close, 'CLOSE / GAP on a stale predecessor message at t=%s' % stale_close[:5])


class StringTest(PlatoonBase):
    def test_string(self):
        out_dir, kpi = self._run('string', 'platoon_string')
        avs = ['av1', 'av2', 'av3', 'av4']
        logs = {av: read_log(out_dir, av) for av in avs}
        steps = fcd(out_dir)
        t0 = sim_t(steps)
        # all followers in the platoon before the leader's step (the pace car ahead of av1 slows)
        scenario = yaml.safe_load(open(os.path.join(SHARE, 'maps', 'platoon_string', 'scenario.yaml')))
        t_step = float(scenario['events'][0]['at'])
        for av in avs[1:]:
            st = [r for r in logs[av] if abs(r['t'] - (t_step - 1.0)) < 0.06]
            self.assertTrue(st and st[0]['state'] == IN_PLATOON and st[0]['distance'] == CLOSE,
                            '%s not in the platoon before the step' % av)
        # peak errors over the step's response (the pace car slows at t_step; av1 reaches it later), from
        # SUMO's positions: speed error |v_i - v_(i-1)|, spacing error |gap - max(s0, 1.5 s v_i)|
        speed_err, spacing_err = {}, {}
        for pred, av in zip(avs, avs[1:]):
            ev, es = 0.0, 0.0
            for t in sorted(steps):
                tr = t - t0
                if not (t_step <= tr <= t_step + 60.0):
                    continue
                v = steps[t]
                if av not in v or pred not in v:
                    continue
                xp, _yp, vp, _ = v[pred]
                xf, _yf, vf, _ = v[av]
                gap = xp - LENGTH - xf
                ev = max(ev, abs(vf - vp))
                es = max(es, abs(gap - max(PLATOON['standstill_gap'], PLATOON['close_headway'] * vf)))
            speed_err[av], spacing_err[av] = ev, es
        print('string: peak speed errors %s, spacing errors %s' % (speed_err, spacing_err))
        v1 = [steps[t]['av1'][2] for t in sorted(steps) if t_step <= t - t0 <= t_step + 60.0 and 'av1' in steps[t]]
        self.assertLess(min(v1), 9.0, 'the leader never slowed: no speed step')
        for a, b in zip(avs[1:], avs[2:]):
            self.assertLessEqual(speed_err[b], speed_err[a], 'speed error grows from %s to %s: %s' % (a, b, speed_err))
            self.assertLessEqual(spacing_err[b], spacing_err[a], 'spacing error grows from %s to %s: %s' % (a, b, spacing_err))


if __name__ == '__main__':
    import rostest
    group = next((a.split(':=')[1] for a in sys.argv if a.startswith('group:=')), 'urban')
    rostest.rosrun(PKG, 'platoon_' + group, {'urban': UrbanTest, 'lossy': LossyTest, 'string': StringTest}[group])
