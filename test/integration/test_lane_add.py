#!/usr/bin/python3
"""Two AVs side by side through a junction where a 2-lane road becomes 3 lanes and
the internal lanes run diagonally (issue 19), as a user runs it:
coopdrive run maps/lane_add_junction. Asserted from the plant's poses, SUMO's fcd.xml and
the network's lane shapes (read from the .net.xml), independently of the planner's reference path:
- the run is ok and safe, both AVs arrive, kpi.json counts no contact;
- at every step each AV's centre of gravity lies within 0.3 m of the centre line of
  the nearest lane it drives (its route's lanes, internal lanes included: SUMO's
  polylines), and its heading within 15 degrees of that lane's direction there;
- the two oriented body boxes (4.6 x 1.8 m) never overlap.

  .venv/tools/bin/python test/integration/test_lane_add.py [--keep DIR]"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
SUMO_HOME = os.environ.get('SUMO_HOME', '/usr/share/sumo')

RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
SCENARIO = os.path.join(ROOT, 'maps', 'lane_add_junction')
ENV = dict(os.environ, SUMO_HOME=SUMO_HOME)
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):
    ENV.pop(k, None)
LENGTH, WIDTH = 4.6, 1.8  # the body box of urdf/vehicle.urdf [m]
BOX_BEHIND_COG = 0.1       # [m]
MAX_HEADING_DEG, MAX_LATERAL_M = 15.0, 0.3


def corners(cx, cy, yaw):
    ux, uy = math.cos(yaw), math.sin(yaw)
    return [(cx + a * 0.5 * LENGTH * ux - b * 0.5 * WIDTH * uy, cy + a * 0.5 * LENGTH * uy + b * 0.5 * WIDTH * ux)
            for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1))]


def boxes_overlap(p, q):
    """Separating axes of two convex quadrilaterals."""
    for poly in (p, q):
        for i in range(4):
            (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % 4]
            nx, ny = y2 - y1, x1 - x2
            pp = [nx * x + ny * y for x, y in p]
            qq = [nx * x + ny * y for x, y in q]
            if max(pp) <= min(qq) or max(qq) <= min(pp):
                return False
    return True


def lane_frame(shape, x, y):
    """Distance of (x, y) from the polyline and the polyline's direction [rad] at the nearest point."""
    best = (float('inf'), 0.0)
    for (x1, y1), (x2, y2) in zip(shape[:-1], shape[1:]):
        dx, dy = x2 - x1, y2 - y1
        L2 = dx * dx + dy * dy
        if L2 <= 0.0:
            continue
        t = max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / L2))
        d = math.hypot(x - (x1 + t * dx), y - (y1 + t * dy))
        if d < best[0]:
            best = (d, math.atan2(dy, dx))
    return best


def lane_shapes(net_file):
    """Every lane's shape [(x, y), ...] of a .net.xml, internal lanes included."""
    return {lane.get('id'): [tuple(float(c) for c in p.split(',')[:2]) for p in lane.get('shape').split()]
            for lane in ET.parse(net_file).getroot().iter('lane')}


def analyse(run_dir, net_file):
    """Per AV: worst lateral deviation [m] and heading error [deg] (with where), and the
    steps at which the two boxes overlap.

    Where a car is comes from the plant (<av>_log.csv: x, y of the centre of gravity):
    SUMO, given the pose by moveToXY with keepRoute, puts fcd's front bumper back on
    its lane's centre line, so fcd's x, y hide a lateral offset. The heading is fcd's
    angle (the plant's yaw as the bridge hands it to SUMO), and the lanes are the ones
    fcd names for that AV (its route's lanes, internal lanes included): the centre of
    gravity is measured against the nearest of them."""
    net = lane_shapes(net_file)
    yaws, driven = {}, {}
    for _, step in ET.iterparse(os.path.join(run_dir, 'fcd.xml'), events=('end',)):
        if step.tag != 'timestep':
            continue
        t = round(float(step.get('time')), 1)
        for v in step.findall('vehicle'):
            vid, lane = v.get('id'), v.get('lane')
            if not vid.startswith('av') or not lane:
                continue
            yaws[(vid, t)] = math.radians(90.0 - float(v.get('angle')))
            driven.setdefault(vid, [])
            if lane not in driven[vid]:
                driven[vid].append(lane)
        step.clear()
    shapes = {l: net[l] for ls in driven.values() for l in ls}
    worst, poses = {}, {}
    for vid in sorted(driven):
        with open(os.path.join(run_dir, vid + '_log.csv')) as f:
            for row in csv.DictReader(f):
                t = round(float(row['t']), 1)
                if (vid, t) not in yaws:
                    continue
                x, y, yaw = float(row['x']), float(row['y']), yaws[(vid, t)]
                d, direction, lane = min(lane_frame(shapes[l], x, y) + (l,) for l in driven[vid])
                err = abs(math.degrees(math.atan2(math.sin(yaw - direction), math.cos(yaw - direction))))
                w = worst.setdefault(vid, {'lateral_m': 0.0, 'lateral_at': None, 'heading_deg': 0.0,
                                           'heading_at': None, 'lanes': driven[vid]})
                if d > w['lateral_m']:
                    w['lateral_m'], w['lateral_at'] = d, (t, lane)
                if err > w['heading_deg']:
                    w['heading_deg'], w['heading_at'] = err, (t, lane)
                # The body box's centre is 0.1 m behind the centre of gravity (urdf/vehicle.urdf).
                poses.setdefault(t, []).append((x - BOX_BEHIND_COG * math.cos(yaw), y - BOX_BEHIND_COG * math.sin(yaw), yaw))
    overlaps = [t for t, ps in sorted(poses.items()) if len(ps) == 2 and boxes_overlap(corners(*ps[0]), corners(*ps[1]))]
    return worst, overlaps


class LaneAddJunction(unittest.TestCase):
    run_dir = None

    @classmethod
    def setUpClass(cls):
        if cls.run_dir is None:
            cls.run_dir = tempfile.mkdtemp(prefix='coopdrive_lane_add_')
        p = subprocess.run(RUN + [SCENARIO], env=dict(ENV, RUN_DIR=cls.run_dir), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=600)
        cls.rc, cls.out = p.returncode, p.stdout.decode(errors='replace')
        with open(os.path.join(cls.run_dir, 'kpi.json')) as f:
            cls.kpi = json.load(f)
        cls.worst, cls.overlaps = analyse(cls.run_dir, os.path.join(SCENARIO, 'lane_add.net.xml'))
        print('lane_add_junction:', json.dumps(cls.worst), 'overlaps:', cls.overlaps[:5], flush=True)

    def test_ok_safe_and_both_arrive(self):
        self.assertEqual(self.rc, 0, self.out[-2000:])
        self.assertTrue(self.kpi['ok'] and self.kpi['safe'], self.kpi)
        self.assertEqual(self.kpi['fleet']['arrived'], 2, self.kpi['fleet'])
        self.assertEqual(self.kpi['fleet']['collisions'], 0, self.kpi['fleet'])

    def test_each_car_follows_its_lane_through_the_junction(self):
        self.assertEqual(sorted(self.worst), ['av1', 'av2'])
        for vid, w in sorted(self.worst.items()):
            self.assertLess(w['heading_deg'], MAX_HEADING_DEG, '%s: %s' % (vid, w))
            self.assertLess(w['lateral_m'], MAX_LATERAL_M, '%s: %s' % (vid, w))

    def test_the_two_boxes_never_overlap(self):
        self.assertEqual(self.overlaps, [], 'boxes overlap at t = %s' % self.overlaps[:10])


if __name__ == '__main__':
    if len(sys.argv) > 2 and sys.argv[1] == '--keep':
        LaneAddJunction.run_dir = sys.argv[2]
        del sys.argv[1:3]
    if len(sys.argv) > 1 and sys.argv[1] == '--analyse':  # an existing run: print its figures
        w, o = analyse(sys.argv[2], os.path.join(SCENARIO, 'lane_add.net.xml'))
        print(json.dumps(w, indent=1), 'overlaps:', o[:10])
        sys.exit(0)
    import rostest
    rostest.rosrun('coopdrive', 'lane_add', LaneAddJunction)
