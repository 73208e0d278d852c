#!/usr/bin/python3
"""rostest sumo_current.test: the stack on the current SUMO (PyPI eclipse-sumo,
.venv/sumo, scripts/install_deps.sh; docs/running.md "Which SUMO") beside
Debian's 1.15, which every other test uses. A smoke subset:
 - the SumoSession gtest against the current SUMO's server;
 - maps/curvy_road: ok, safe and arrived, and fcd.xml written by SUMO 1.29;
 - maps/doerpfeldstr (built with SUMO 1.18, begin 50300 s, a gzipped net): runs
   to its end with av1 joining after the warm-up and driving; on Debian's 1.15
   the run is refused before it starts with SUMO's own error."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import shutil
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'python', 'coopdrive_tools')):
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
GTEST = os.path.join(ROOT, 'build', 'coopdrive', 'devel', 'lib', 'coopdrive', 'test_sumo_session')
BASE_ENV = dict(os.environ)
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR', 'SUMO_HOME'):
    BASE_ENV.pop(k, None)
PKG = 'coopdrive'


def current_sumo_home():
    p = subprocess.run([os.path.join(ROOT, 'scripts', 'sumo_current.sh')], capture_output=True, text=True)
    return p.stdout.strip() if p.returncode == 0 else None


def run(folder, out_dir, sumo_home):
    p = subprocess.run(RUN + [folder], env=dict(BASE_ENV, RUN_DIR=out_dir, SUMO_HOME=sumo_home),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1200)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    return p.returncode, (json.load(open(kpi_path)) if os.path.exists(kpi_path) else None), p.stdout


def sumo_version_of(fcd):
    with open(fcd) as f:
        head = f.read(600)
    return head


class SumoCurrent(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.home = current_sumo_home()
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_sumo_current_')
        if cls.home is None:
            return
        cls.curvy = run(os.path.join(ROOT, 'maps', 'curvy_road'), os.path.join(cls.tmp, 'curvy'), cls.home)
        cls.doerpfeld = run(os.path.join(ROOT, 'maps', 'doerpfeldstr'), os.path.join(cls.tmp, 'doerpfeld'), cls.home)
        cls.doerpfeld_debian = run(os.path.join(ROOT, 'maps', 'doerpfeldstr'), os.path.join(cls.tmp, 'debian'),
                                   '/usr/share/sumo')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.assertIsNotNone(self.home, 'no current SUMO in .venv/sumo: scripts/install_deps.sh installs it')

    def test_sumo_session_against_the_current_sumo(self):
        # All but the scripted speed change: SUMO 1.29's slowDown ramps from the speed
        # before the step (the first step of a 7 m/s^2 brake from an accelerating car lost
        # 0.79 m/s, 1.15's 0.70), which the gtest pins to 1.15's 0.05 m/s (docs/running.md).
        p = subprocess.run([GTEST, '--gtest_filter=-SumoSession.ScriptedSpeedChangesBrakeAtTheirRateAndHold'],
                           env=dict(BASE_ENV, SUMO_HOME=self.home), capture_output=True, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stdout[-3000:] + p.stderr[-2000:])
        self.assertIn('[  PASSED  ] 11 tests', p.stdout)
        self.assertNotIn('FAILED', p.stdout)

    def test_curvy_road_is_safe_and_arrives_on_sumo_1_29(self):
        rc, kpi, out = self.curvy
        self.assertEqual(rc, 0, out[-3000:])
        self.assertTrue(kpi['ok'] and kpi['safe'], kpi.get('violations'))
        self.assertTrue(kpi['arrived'])
        self.assertIn('SUMO sumo 1.29', sumo_version_of(os.path.join(self.tmp, 'curvy', 'fcd.xml')))

    def test_doerpfeldstr_is_safe_and_arrives_with_an_av_that_joins_after_the_warmup(self):
        rc, kpi, out = self.doerpfeld
        self.assertIsNotNone(kpi, out[-3000:])
        self.assertTrue(kpi['ok'], kpi.get('error'))
        # Safe: av1 stops at a red on a 7 m radius and drives off at green (the plant held a
        # car standing with its wheels turned for good: 4 rear contacts, no arrival).
        self.assertTrue(kpi['safe'], kpi.get('violations'))
        self.assertEqual(rc, 0, out[-3000:])
        self.assertTrue(kpi['per_av']['av1']['arrived'])
        self.assertEqual(kpi['collisions'], 0, kpi.get('collision_log'))
        self.assertEqual([v for v in kpi['violations'] if 'shorter' in v], [])  # all 240 s
        av = kpi['per_av']['av1']
        self.assertIsNotNone(av['inserted_s'])
        self.assertEqual(av['red_light_violations'], 0)
        with open(os.path.join(self.tmp, 'doerpfeld', 'av1_log.csv')) as f:
            s = [float(r['s']) for r in csv.DictReader(f)]
        self.assertGreater(max(s), 500.0)  # it drove into the city
        self.assertIn('SUMO sumo 1.29', sumo_version_of(os.path.join(self.tmp, 'doerpfeld', 'fcd.xml')))
        self.assertIsNotNone(kpi.get('baseline'))  # SUMO's own driver, on the same SUMO

    def test_doerpfeldstr_on_debians_sumo_is_refused_with_sumos_error(self):
        rc, kpi, out = self.doerpfeld_debian
        self.assertEqual(rc, 2, out[-3000:])
        self.assertIsNone(kpi)
        self.assertIn('all_modes.sumocfg', out)


if __name__ == '__main__':
    import rosunit
    rosunit.unitrun(PKG, 'sumo_current', SumoCurrent)
