"""Builds maps/curvy_road: a two-way road of two lanes per direction, ~1.1 km,
with curves of 200, 80 and 40 m radius, as SUMO plain XML, then runs
netconvert. The outputs are committed; run again only to change the road."""
import argparse
import math
import os
import subprocess

from coopdrive_tools import path

HERE = path('maps', 'curvy_road')
STEP = 5.0  # [m] shape point spacing

# (kind, length or radius, angle [rad]); the junction nodes split the road into three edges.
PIECES = [('straight', 150.0), ('arc', 200.0, math.pi / 2), ('straight', 100.0), ('node',),
          ('arc', 80.0, -math.pi / 2), ('straight', 100.0), ('node',),
          ('arc', 40.0, 2 * math.pi / 3), ('straight', 200.0)]


def parse_args(argv=None):
    """--help prints this and writes nothing; an unknown argument exits 2."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    return ap.parse_args(argv)


def main(argv=None):
    parse_args(argv)
    x, y, h = 0.0, 0.0, 0.0
    pts = [[(x, y)]]
    for p in PIECES:
        if p[0] == 'node':
            pts.append([(x, y)])
            continue
        if p[0] == 'straight':
            n = max(1, round(p[1] / STEP))
            for i in range(1, n + 1):
                pts[-1].append((x + p[1] * i / n * math.cos(h), y + p[1] * i / n * math.sin(h)))
        else:
            r, ang = p[1], p[2]
            sgn = 1.0 if ang > 0 else -1.0
            cx, cy = x - sgn * r * math.sin(h), y + sgn * r * math.cos(h)
            n = max(1, round(r * abs(ang) / STEP))
            for i in range(1, n + 1):
                hh = h + ang * i / n
                pts[-1].append((cx + sgn * r * math.sin(hh), cy - sgn * r * math.cos(hh)))
            h += ang
        x, y = pts[-1][-1]
    nodes = [seg[0] for seg in pts] + [pts[-1][-1]]
    os.makedirs(HERE, exist_ok=True)
    with open(os.path.join(HERE, 'curvy_road.nod.xml'), 'w') as f:
        f.write('<nodes>\n')
        for i, (nx, ny) in enumerate(nodes):
            f.write('  <node id="n%d" x="%.3f" y="%.3f" type="priority"/>\n' % (i, nx, ny))
        f.write('</nodes>\n')
    with open(os.path.join(HERE, 'curvy_road.edg.xml'), 'w') as f:
        f.write('<edges>\n')
        for i, seg in enumerate(pts):
            shape = ' '.join('%.3f,%.3f' % q for q in seg)
            rshape = ' '.join('%.3f,%.3f' % q for q in reversed(seg))
            f.write('  <edge id="E%d" from="n%d" to="n%d" numLanes="2" speed="13.89" shape="%s"/>\n'
                    % (i, i, i + 1, shape))
            f.write('  <edge id="-E%d" from="n%d" to="n%d" numLanes="2" speed="13.89" shape="%s"/>\n'
                    % (i, i + 1, i, rshape))
        f.write('</edges>\n')
    subprocess.run(['netconvert', '--node-files', 'curvy_road.nod.xml', '--edge-files', 'curvy_road.edg.xml',
                    '--no-turnarounds', 'true', '--output-file', 'curvy_road.net.xml'], cwd=HERE, check=True)


if __name__ == '__main__':
    main()
