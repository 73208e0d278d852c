#!/usr/bin/python3
"""The same run gives the same fcd on a loaded machine (issue 18), as a user
runs it: coopdrive run maps/fleet_three (three AVs on the Bologna
network, real demand and signals) twice, the second time beside a CPU hog
(stress-ng, one worker per core). Asserted: both runs ok and safe, and their
SUMO fcd.xml identical except for the header (SUMO's own comment with the
command line and date), timestep by timestep.

  .venv/tools/bin/python test/integration/test_determinism.py"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import json

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):
    ENV.pop(k, None)


def body(path):
    """fcd.xml from its first <timestep> on: SUMO's header comment names the time and the command line."""
    with open(path) as f:
        text = f.read()
    i = text.find('<timestep')
    assert i >= 0, path + ' has no timestep'
    return text[i:]


def run(d):
    p = subprocess.run(RUN + [os.path.join(ROOT, 'maps', 'fleet_three')], env=dict(ENV, RUN_DIR=d),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=900)
    with open(os.path.join(d, 'kpi.json')) as f:
        return p.returncode, p.stdout.decode(errors='replace'), json.load(f)


class Determinism(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_determinism_')
        cls.alone = run(os.path.join(cls.tmp, 'alone'))
        hog = subprocess.Popen(['stress-ng', '--cpu', str(os.cpu_count() or 2), '--timeout', '900s', '--quiet'],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            cls.loaded = run(os.path.join(cls.tmp, 'loaded'))
            cls.hog_alive = hog.poll() is None  # it ran for the whole second run
        finally:
            hog.terminate()
            try:
                hog.wait(10)
            except subprocess.TimeoutExpired:
                hog.kill()

    @classmethod
    def tearDownClass(cls):
        if not os.environ.get('COOPDRIVE_KEEP_RUNS'):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_both_runs_ok_and_safe(self):
        for name, (rc, out, kpi) in (('alone', self.alone), ('loaded', self.loaded)):
            self.assertEqual(rc, 0, name + ': ' + out[-2000:])
            self.assertTrue(kpi['ok'] and kpi['safe'], (name, kpi.get('error'), kpi['violations']))

    def test_the_hog_ran_beside_the_second_run(self):
        self.assertTrue(self.hog_alive)

    def test_fcd_identical_but_for_the_header(self):
        a = body(os.path.join(self.tmp, 'alone', 'fcd.xml'))
        b = body(os.path.join(self.tmp, 'loaded', 'fcd.xml'))
        self.assertGreater(a.count('<timestep'), 800)  # the whole 90 s at 0.1 s
        if a != b:
            sa, sb = a.split('<timestep'), b.split('<timestep')
            first = next((i for i, (x, y) in enumerate(zip(sa, sb)) if x != y), min(len(sa), len(sb)))
            self.fail('fcd.xml differs from timestep %d on:\nalone:  %s\nloaded: %s' %
                      (first, sa[first][:300] if first < len(sa) else '(end)', sb[first][:300] if first < len(sb) else '(end)'))


if __name__ == '__main__':
    import rostest
    rostest.rosrun('coopdrive', 'determinism', Determinism)
