#!/usr/bin/python3
"""A contact inside a junction is counted (issue 18), as a user runs it:
coopdrive run maps/junction_contact. A car standing at the crossing
road's stop line is driven into av1 inside J1 by a scripted `reckless` event.
Asserted from kpi.json and, independently, from SUMO's fcd.xml:
- the run is NOT SAFE (exit != 0, kpi.json ok but not safe), its violation names
  av1 and rusher;
- kpi.json contacts has the pair av1 / rusher, seen by our oriented-box check
  and by SUMO's junction collision check;
- the oriented boxes of the two in fcd.xml (front bumper, angle, length, width)
  do overlap, within 0.5 s of the contact's time;
- the same scenario without the reckless event (a copy, the car standing at its
  line while av1 crosses) is ok and safe with no contact of av1: the check does
  not see contacts that are not there.

  .venv/tools/bin/python test/integration/test_contact.py"""
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):
    ENV.pop(k, None)


def corners(x, y, angle_deg, length, width):
    """The box of a vehicle SUMO places by its front bumper (x, y) and compass angle."""
    yaw = math.radians(90.0 - angle_deg)
    ux, uy = math.cos(yaw), math.sin(yaw)
    cx, cy = x - 0.5 * length * ux, y - 0.5 * length * uy
    out = []
    for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1)):
        out.append((cx + a * 0.5 * length * ux - b * 0.5 * width * uy, cy + a * 0.5 * length * uy + b * 0.5 * width * ux))
    return out


def boxes_overlap(p, q):
    """Separating axes of two convex quadrilaterals (written here, not the C++ check's code)."""
    for poly in (p, q):
        for i in range(4):
            (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % 4]
            nx, ny = y2 - y1, x1 - x2
            pp = [nx * x + ny * y for x, y in p]
            qq = [nx * x + ny * y for x, y in q]
            if max(pp) <= min(qq) or max(qq) <= min(pp):
                return False
    return True


def run(scenario, d):
    p = subprocess.run(RUN + [scenario], env=dict(ENV, RUN_DIR=d), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=600)
    with open(os.path.join(d, 'kpi.json')) as f:
        return p.returncode, p.stdout.decode(errors='replace'), json.load(f)


class JunctionContact(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_contact_')
        calm = os.path.join(cls.tmp, 'junction_calm')
        shutil.copytree(os.path.join(ROOT, 'maps', 'junction_contact'), calm)
        path = os.path.join(calm, 'scenario.yaml')
        with open(path) as f:
            text = f.read()
        assert 'reckless' in text
        with open(path, 'w') as f:
            f.write('\n'.join(l for l in text.split('\n') if 'reckless' not in l) + '\n')
        cls.dir = os.path.join(cls.tmp, 'contact')
        with concurrent.futures.ThreadPoolExecutor(2) as ex:
            hit = ex.submit(run, os.path.join(ROOT, 'maps', 'junction_contact'), cls.dir)
            calm_run = ex.submit(run, calm, os.path.join(cls.tmp, 'calm'))
            cls.rc, cls.out, cls.kpi = hit.result()
            cls.calm_rc, cls.calm_out, cls.calm_kpi = calm_run.result()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_the_run_is_not_safe_and_names_both(self):
        self.assertTrue(self.kpi['ok'], self.kpi.get('error'))
        self.assertFalse(self.kpi['safe'])
        self.assertNotEqual(self.rc, 0, self.out[-2000:])
        self.assertIn('NOT SAFE', self.out)
        v = [x for x in self.kpi['violations'] if x.startswith('av1: collision')]
        self.assertEqual(len(v), 1, self.kpi['violations'])
        self.assertIn('rusher', v[0])
        self.assertEqual(self.kpi['per_av']['av1']['collisions'], 1)  # one episode, not one per step

    def test_sumo_and_the_box_check_agree(self):
        c = [x for x in self.kpi['contacts'] if (x['a'], x['b']) == ('av1', 'rusher')]
        self.assertEqual(len(c), 1, self.kpi['contacts'])
        self.assertTrue(c[0]['box'], c[0])
        self.assertTrue(c[0]['sumo'], c[0])
        self.assertGreater(c[0]['depth_m'], 0.0)

    def test_the_boxes_overlap_in_fcd(self):
        c = [x for x in self.kpi['contacts'] if (x['a'], x['b']) == ('av1', 'rusher')][0]
        sizes = {'rusher': (4.5, 1.8)}
        root = ET.parse(os.path.join(self.dir, 'fcd.xml')).getroot()
        t_first = None
        for ts in root.iter('timestep'):
            v = {e.get('id'): e for e in ts.iter('vehicle') if e.get('id') in ('av1', 'rusher')}
            if len(v) < 2:
                continue
            box = {}
            for vid, e in v.items():
                length, width = sizes.get(vid, (None, None))
                if vid == 'av1':  # the AV's vType (its URDF size)
                    length, width = self.av_size
                box[vid] = corners(float(e.get('x')), float(e.get('y')), float(e.get('angle')), length, width)
            if boxes_overlap(box['av1'], box['rusher']):
                t_first = float(ts.get('time'))
                break
        self.assertIsNotNone(t_first, 'no overlap of av1 and rusher in fcd.xml')
        # fcd's time is SUMO's: the run's t = 0 is two SUMO steps after its start (the AVs' insertion).
        self.assertLess(abs(t_first - c['t_s']), 0.5, (t_first, c))

    @property
    def av_size(self):
        import re
        with open(os.path.join(ROOT, 'urdf', 'vehicle.urdf')) as f:
            urdf = f.read()
        m = re.search(r'<box size="([0-9.]+) ([0-9.]+) [0-9.]+"', urdf)
        return float(m.group(1)), float(m.group(2))

    def test_without_the_event_no_contact_of_the_av(self):
        self.assertEqual(self.calm_rc, 0, self.calm_out[-2000:])
        self.assertTrue(self.calm_kpi['safe'], self.calm_kpi['violations'])
        self.assertEqual([x for x in self.calm_kpi['contacts'] if 'av1' in (x['a'], x['b'])], [])
        with open(os.path.join(self.tmp, 'calm', 'av1_log.csv')) as f:
            rows = f.read().strip().split('\n')
        s_last = float(rows[-1].split(',')[rows[0].split(',').index('s')])
        self.assertGreater(s_last, 730.0)  # through J1 (its centre at s = 700 m), past the standing car


if __name__ == '__main__':
    import rostest
    rostest.rosrun('coopdrive', 'contact', JunctionContact)
