#!/usr/bin/python3
"""rostest join.test: AVs that join a running city (scenario.yaml warmup and
depart, docs/scenarios.md "Depart and warm-up").
 - maps/bologna_acosta as published, a scenario.yaml with a 300 s warm-up of
   its real morning peak: av1 departs at 0 (depart_pos free), av2 at 10 s
   (depart_pos base, depart_lane best). Both enter a city that is already
   flowing, each no earlier than its depart, and drive safely; av2's stack
   starts only when it enters (its log begins then); `best` is the lane its
   route needs (85_1: lane 0 of 72[0] ends without a connection); the baseline
   cars depart at the same moments.
 - maps/curvy_road with av2 asking for av1's place at t = 0: SUMO inserts it
   once av1 has driven off (the delay is in kpi.json), and with
   insertion_timeout 0.3 s the run fails naming av2."""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import yaml

try:  # the source tree's scripts (make test), else the installed package's
    ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
    assert os.path.isdir(os.path.join(ROOT, 'python', 'coopdrive_tools'))
except AssertionError:
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):
    ENV.pop(k, None)

PKG = 'coopdrive'
BOLOGNA_ROUTE = ["85", "72[0]", "72[1]", "69", "161", "122", "3", "2", "202", "34", "113", "209"]


def run(folder, out_dir, *args):
    """coopdrive run as a user runs it (its baseline, when asked for, merged
    into kpi.json): (kpi or None, its output)."""
    p = subprocess.run(RUN + [folder] + list(args), env=dict(ENV, RUN_DIR=out_dir), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=1200)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    return kpi, p.stdout


def log_of(out_dir, av):
    path = os.path.join(out_dir, av + '_log.csv')
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def fcd(path):
    """{time: {vehicle id: (lane, pos)}} of SUMO's fcd-output."""
    steps = {}
    for _, el in ET.iterparse(path):
        if el.tag == 'timestep':
            steps[round(float(el.get('time')), 3)] = {v.get('id'): (v.get('lane'), float(v.get('pos')))
                                                      for v in el.findall('vehicle')}
            el.clear()
    return steps


def copy_scenario(src, dst, scenario):
    shutil.copytree(src, dst)
    with open(os.path.join(dst, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump(scenario, f, sort_keys=False)


class Join(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_join_')
        # Bologna, 300 s into its morning peak.
        cls.bologna_sc = {
            'name': 'bologna_join', 'baseline': True, 'sumo_config': 'run.sumocfg', 'step_length': 0.1, 'seed': 1,
            'warmup': 300.0, 'duration': 60.0,
            'avs': [{'id': 'av1', 'route': BOLOGNA_ROUTE, 'depart_lane': 1, 'depart_pos': 'free',
                     'depart_speed': 0.0, 'arrival_pos': -1},
                    {'id': 'av2', 'route': BOLOGNA_ROUTE, 'depart': 10.0, 'depart_lane': 'best',
                     'depart_pos': 'base', 'depart_speed': 0.0, 'arrival_pos': -1}],
            'infrastructure': {'signals': 'all', 'broadcast_rate': 10.0,
                               'aglosa': {'zone_bounds': [0, 50, 100, 150, 200, 250, 300], 'min_speed': 5.0}}}
        folder = os.path.join(cls.tmp, 'bologna_join')
        copy_scenario(os.path.join(ROOT, 'maps', 'bologna_acosta'), folder, cls.bologna_sc)
        cls.bologna_out = os.path.join(cls.tmp, 'bologna_out')
        cls.bologna = run(folder, cls.bologna_out)
        cls.baseline = (cls.bologna[0] or {}).get('baseline')  # baseline: true: coopdrive run merged it
        # curvy_road: av2 asks for av1's place at t = 0.
        with open(os.path.join(ROOT, 'maps', 'curvy_road', 'scenario.yaml')) as f:
            curvy = yaml.safe_load(f)
        curvy['duration'] = 20.0
        del curvy['expect']
        av2 = dict(curvy['avs'][0], id='av2')
        curvy['avs'].append(av2)
        cls.curvy_folder = os.path.join(cls.tmp, 'curvy_join')
        copy_scenario(os.path.join(ROOT, 'maps', 'curvy_road'), cls.curvy_folder, curvy)
        cls.curvy_out = os.path.join(cls.tmp, 'curvy_out')
        cls.curvy = run(cls.curvy_folder, cls.curvy_out)
        config = os.path.join(cls.tmp, 'config')
        shutil.copytree(os.path.join(ROOT, 'config'), config)
        with open(os.path.join(config, 'sumo_bridge.yaml')) as f:
            text = f.read()
        assert 'insertion_timeout: 120.0' in text
        with open(os.path.join(config, 'sumo_bridge.yaml'), 'w') as f:
            f.write(text.replace('insertion_timeout: 120.0', 'insertion_timeout: 0.3'))
        cls.timeout_out = os.path.join(cls.tmp, 'timeout_out')
        cls.timeout = run(cls.curvy_folder, cls.timeout_out, 'config_dir:=' + config)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    # ------------------------------------------------------------------ bologna
    def test_bologna_both_enter_no_earlier_than_their_depart_and_drive_safely(self):
        kpi, out = self.bologna
        self.assertTrue(kpi and kpi['ok'] and kpi['safe'], out[-3000:])
        self.assertEqual(kpi['collisions'], 0, kpi['collision_log'])
        for av, depart in (('av1', 0.0), ('av2', 10.0)):
            k = kpi['per_av'][av]
            self.assertEqual(k['depart_s'], depart)
            self.assertIsNotNone(k['inserted_s'], av)
            self.assertGreaterEqual(k['inserted_s'], depart - 1e-9, av)
            self.assertAlmostEqual(k['insertion_delay_s'], k['inserted_s'] - depart, places=6)
            self.assertLess(k['inserted_s'], 60.0, av)
            self.assertEqual(k['red_light_violations'], 0, av)
            self.assertGreater(k['samples'], 100, av)  # it drove

    def test_bologna_the_city_is_flowing_when_the_avs_enter(self):
        steps = fcd(os.path.join(self.bologna_out, 'fcd.xml'))
        # fcd.xml from the warm-up's end (SUMO time 300 s), the AVs not yet in it.
        first = min(steps)
        self.assertAlmostEqual(first, 300.0, places=6)
        self.assertNotIn('av1', steps[first])
        self.assertNotIn('av2', steps[first])
        self.assertGreater(len(steps[first]), 100)  # the morning peak, 300 s on

    def test_bologna_av2_is_in_sumo_and_its_stack_runs_only_from_its_insertion(self):
        kpi, _ = self.bologna
        inserted = kpi['per_av']['av2']['inserted_s']
        t0 = 300.0 + 2 * 0.1  # SUMO's time at the run's t = 0
        steps = fcd(os.path.join(self.bologna_out, 'fcd.xml'))
        present = sorted(t for t, v in steps.items() if 'av2' in v)
        # SUMO inserted it in the step to the run's time `inserted`, which fcd.xml labels with its start.
        self.assertAlmostEqual(present[0], t0 + inserted - 0.1, places=6)
        lane, pos = steps[present[0]]['av2']
        self.assertEqual(lane, '85_1')  # `best`: lane 0 of 72[0] ends without a connection
        log = log_of(self.bologna_out, 'av2')
        self.assertTrue(log)
        self.assertGreaterEqual(float(log[0]['t']), inserted - 1e-6)
        self.assertLess(float(log[0]['t']), inserted + 0.25)

    def test_bologna_the_baseline_departs_when_the_avs_do(self):
        self.assertIsNotNone(self.baseline)
        self.assertAlmostEqual(self.baseline['depart']['av1'], 300.2, places=6)
        self.assertAlmostEqual(self.baseline['depart']['av2'], 310.2, places=6)
        for av in ('av1', 'av2'):
            v = self.baseline['vehicles'][av]
            self.assertIsNotNone(v['depart'], av)
            self.assertGreaterEqual(v['depart'], self.baseline['depart'][av] - 1e-6, av)

    # ------------------------------------------------------------------ curvy_road
    def test_curvy_av2_enters_once_av1_has_driven_off_its_place(self):
        kpi, out = self.curvy
        self.assertTrue(kpi and kpi['ok'] and kpi['safe'], out[-3000:])
        k1, k2 = kpi['per_av']['av1'], kpi['per_av']['av2']
        self.assertEqual(k1['inserted_s'], 0.0)
        self.assertGreater(k2['insertion_delay_s'], 0.0)  # av1 stood on its place
        self.assertLess(k2['insertion_delay_s'], 5.0)
        self.assertEqual(kpi['collisions'], 0, kpi['collision_log'])

    def test_curvy_an_av_not_inserted_within_the_timeout_fails_the_run_naming_it(self):
        kpi, out = self.timeout
        self.assertIsNotNone(kpi, out[-3000:])
        self.assertFalse(kpi['ok'])
        self.assertIn("SUMO has not inserted 'av2'", kpi['error'])
        self.assertIn('insertion_timeout', kpi['error'])


if __name__ == '__main__':
    import rosunit
    rosunit.unitrun(PKG, 'join', Join)
