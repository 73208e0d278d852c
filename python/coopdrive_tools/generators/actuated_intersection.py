"""Builds maps/actuated_intersection: one four-arm signalised junction J1, two
lanes per approach, 50 km/h, whose signal is SUMO's vehicle-actuated program
(netconvert --tls.default-type actuated: phases with minDur/maxDur, induction
loops placed by SUMO when the net is loaded), and random cross traffic on all
arms. Writes the plain XML, runs netconvert, and writes the .rou.xml,
.sumocfg, scenario.yaml and README.md. Deterministic (no random numbers here:
the flows are drawn by SUMO from --seed). The outputs are committed; run again
only to change the scenario."""
import argparse
import os
import subprocess
import xml.etree.ElementTree as ET

from coopdrive_tools import path

HERE = path('maps', 'actuated_intersection')
NAME = 'actuated'
SPEED = 13.89         # [m/s] 50 km/h on every lane
ARM = {'W': 520.0, 'E': 480.0, 'S': 450.0, 'N': 450.0}  # [m] node distance from J1
MIN_DUR, MAX_DUR = 5, 40  # [s] actuated green bounds (netconvert --tls.min-dur / --tls.max-dur)
GREEN_TIME = 20           # [s] the greens' nominal `duration` (netconvert --tls.green.time): SUMO's actuated
                          # logic does not use it; a reader that takes the program as fixed-time sees it
ALL_RED = 2               # [s] after each amber: without it SUMO's permissive left turners, still clearing
                          # the junction, collide with the next phase's left turners (--collision.check-junctions)
AV_BEFORE_STOP = 400.0    # [m] av1 departs this far before its stop line
FLOW_END = 3600           # [s] the flows outlast any scenario duration
FLOW_BEGIN_W = 1          # [s] flows on in_W start after av1 is inserted (t = 0)

# Per-second insertion probability of each movement (SUMO draws the arrivals,
# Bernoulli per second, from --seed): near the junction's capacity, a heavier
# east-west street and a lighter north-south one, so that some greens run to
# maxDur and others end early (gap-out). (origin arm, destination arm, probability)
FLOWS = [
    ('W', 'E', 0.150), ('W', 'N', 0.020), ('W', 'S', 0.045),
    ('E', 'W', 0.200), ('E', 'S', 0.020), ('E', 'N', 0.045),
    ('S', 'N', 0.110), ('S', 'W', 0.020), ('S', 'E', 0.030),
    ('N', 'S', 0.080), ('N', 'E', 0.015), ('N', 'W', 0.030),
]  # straight, left (permissive: few, they block the left lane), right
TRUCKS = 0.010  # per second on each straight movement of the east-west street
# The net starts empty: standing queues at t = 0 (vehicles per lane, straight on)
# on the arms other than av1's, so that the first greens already have traffic to serve.
QUEUE = {'N': 8, 'S': 8, 'E': 4}
QUEUE_SPACING = 7.0  # [m] 4.5 m car + 2.5 m gap
OPPOSITE = {'W': 'E', 'E': 'W', 'S': 'N', 'N': 'S'}
POS = {'W': (-1, 0), 'E': (1, 0), 'S': (0, -1), 'N': (0, 1)}


README = """# actuated_intersection

Made by `coopdrive make-scenario actuated-intersection` (run it again to change the
scenario; it rewrites every file here). One four-arm junction `J1`, two lanes
per approach (lane 0: right + straight, lane 1: straight + permissive left),
50 km/h, arms `in_W`/`out_E` 520/480 m, `in_S`/`in_N` 450 m (node distances).

Network: `actuated.nod.xml` + `actuated.edg.xml` -> `netconvert --no-turnarounds true
--tls.default-type actuated --tls.min-dur 5 --tls.max-dur 40 --tls.green.time 20
--tls.allred.time 2 -o actuated.net.xml`. `J1`'s tlLogic is `type="actuated"`:

| phase | state | duration | minDur | maxDur |
|---|---|---|---|---|
| 0 | N-S green (`GGGgrrrrGGGgrrrr`) | 20 | 5 | 40 |
| 1 | N-S amber | 3 | | |
| 2 | all red | 2 | | |
| 3 | E-W green (`rrrrGGGgrrrrGGGg`) | 20 | 5 | 40 |
| 4 | E-W amber | 3 | | |
| 5 | all red | 2 | | |

SUMO builds the induction loops itself when it loads the net (none are in the
file): one per ingress lane, 23.5 m before the stop line (`J1_0_D<arm>.<lane>`),
default max-gap 3 s. A green lasts at least minDur, is extended while a loop of a
lane with green sees vehicles less than max-gap apart, ends at maxDur at the latest.
The `duration` (20 s) is not used by SUMO's actuated logic; a reader that takes the
program as fixed-time sees 20 + 3 + 2 + 20 + 3 + 2 = 50 s cycles, which SUMO does not
run. The all-red phases are there because without them SUMO's permissive left
turners still in the junction collided with the next phase's left turners
(`--collision.check-junctions`).

Demand (`actuated.rou.xml`): random flows (`probability` = insertion chance per
second, SUMO draws them from `--seed`) for the 12 movements, `departLane="best"`,
cars ~775 veh/h on `in_W`, ~955 on `in_E`, ~575 on `in_S`, ~450 on `in_N`, plus
36 trucks/h on each of `in_W` and `in_E`, and standing queues at t = 0 (8 cars per lane on `in_N`, `in_S`,
4 on `in_E`) so that the first greens have traffic to serve. The flows on `in_W`
start at t = 1 s: `av1` (scenario.yaml, 400 m before the stop line on `in_W` lane 0,
13.89 m/s, straight: link 13 from lane 0) is inserted at t = 0 on an empty lane.

Checked with plain SUMO 1.15 (`--step-length 0.1`, a `SaveTLSStates` output,
tripinfo, a SUMO car in av1's place: same lane/position/speed, speedFactor 1):

* 180 s, seeds 1..10: N-S greens 5..31 s (median 11; 12 of 49 ended at minDur),
  E-W greens 5..40 s (median 10; 4 of 45 ended at minDur, 2 ran to maxDur). No
  teleports, no collisions, no vehicle left waiting for insertion; 32..53 vehicles
  arrived in the last 60 s of each run. The SUMO car stops once at the red
  (10.5..17.5 s) and arrives at 79.6..86.7 s.
* 3600 s, seeds 1..3 (the flows run to 3600 s): N-S greens median 9 s (64 of 267 at
  minDur, 1 at maxDur), E-W greens median 17 s (11 of 265 at minDur, 34 at maxDur);
  no queue builds up (5..6 vehicles halting at the end).
"""


def write_plain():
    with open(os.path.join(HERE, NAME + '.nod.xml'), 'w') as f:
        f.write('<nodes>\n  <node id="J1" x="0" y="0" type="traffic_light"/>\n')
        for a in ('W', 'E', 'S', 'N'):
            f.write('  <node id="%s" x="%.1f" y="%.1f" type="priority"/>\n'
                    % (a, POS[a][0] * ARM[a], POS[a][1] * ARM[a]))
        f.write('</nodes>\n')
    with open(os.path.join(HERE, NAME + '.edg.xml'), 'w') as f:
        f.write('<edges>\n')
        for a in ('W', 'E', 'S', 'N'):
            f.write('  <edge id="in_%s" from="%s" to="J1" numLanes="2" speed="%.2f"/>\n' % (a, a, SPEED))
            f.write('  <edge id="out_%s" from="J1" to="%s" numLanes="2" speed="%.2f"/>\n' % (a, a, SPEED))
        f.write('</edges>\n')


def netconvert():
    subprocess.run(['netconvert', '--node-files', NAME + '.nod.xml', '--edge-files', NAME + '.edg.xml',
                    '--no-turnarounds', 'true', '--tls.default-type', 'actuated',
                    '--tls.min-dur', str(MIN_DUR), '--tls.max-dur', str(MAX_DUR), '--tls.green.time', str(GREEN_TIME),
                    '--tls.allred.time', str(ALL_RED),
                    '--output-file', NAME + '.net.xml'], cwd=HERE, check=True)


def check_net():
    """The checks the scenario relies on; returns ({arm: ingress lane length}, av1's link index)."""
    net = ET.parse(os.path.join(HERE, NAME + '.net.xml')).getroot()
    tl = net.find('tlLogic')
    assert tl is not None and tl.get('type') == 'actuated', 'J1 is not actuated'
    greens = [p for p in tl.findall('phase') if 'G' in p.get('state')]
    assert greens and all(float(p.get('minDur')) < float(p.get('maxDur')) for p in greens), 'no minDur < maxDur'
    lengths = {e.get('id')[3:]: float(e.find('lane').get('length')) for e in net.findall('edge')
               if e.get('id', '').startswith('in_')}
    link = [c for c in net.findall('connection')
            if c.get('from') == 'in_W' and c.get('to') == 'out_E' and c.get('fromLane') == '0']
    assert link and link[0].get('dir') == 's' and link[0].get('tl') == 'J1', 'no straight link from in_W lane 0'
    return lengths, int(link[0].get('linkIndex'))


def write_routes(lengths):
    with open(os.path.join(HERE, NAME + '.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- Random cross traffic at the actuated junction J1 (the AV, av1, comes from scenario.yaml).\n'
                '     q_*: standing queues at t = 0 on in_N, in_S, in_E; f_*/t_*: flows, probability =\n'
                '     insertion chance per second. Flows on in_W start at t = %d s, after av1 is inserted\n'
                '     on in_W lane 0 (they insert at the edge start, behind it). -->\n' % FLOW_BEGIN_W)
        f.write('<routes>\n')
        f.write('    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="14.0" accel="2.6" '
                'decel="4.5" sigma="0.5"/>\n')
        f.write('    <vType id="truck" vClass="truck" length="9.0" width="2.4" maxSpeed="12.0" accel="1.2" '
                'decel="4.0" sigma="0.3"/>\n')
        for o, d, _ in FLOWS:
            f.write('    <route id="%s_%s" edges="in_%s out_%s"/>\n' % (o, d, o, d))
        for a, n in QUEUE.items():
            for lane in (0, 1):
                for k in range(n):
                    f.write('    <vehicle id="q_%s%d_%d" type="car" route="%s_%s" depart="0" departLane="%d" '
                            'departPos="%.1f" departSpeed="0"/>\n'
                            % (a, lane, k, a, OPPOSITE[a], lane, lengths[a] - 1.0 - k * QUEUE_SPACING))
        flows = [('f', 'car', o, d, p, 'best') for o, d, p in FLOWS]
        flows += [('t', 'truck', o, OPPOSITE[o], TRUCKS, 'random') for o in ('W', 'E')]
        # SUMO wants the route file sorted by begin: the flows starting at 0 first.
        flows.sort(key=lambda fl: fl[2] == 'W')
        for pre, typ, o, d, p, lane in flows:
            begin = FLOW_BEGIN_W if o == 'W' else 0
            f.write('    <flow id="%s_%s_%s" type="%s" route="%s_%s" begin="%d" end="%d" probability="%.3f" '
                    'departLane="%s" departSpeed="max"/>\n' % (pre, o, d, typ, o, d, begin, FLOW_END, p, lane))
        f.write('</routes>\n')


def write_config():
    with open(os.path.join(HERE, NAME + '.sumocfg'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n    <input>\n'
                '        <net-file value="%s.net.xml"/>\n        <route-files value="%s.rou.xml"/>\n'
                '    </input>\n</configuration>\n' % (NAME, NAME))


def write_scenario(in_w_len, link):
    depart = in_w_len - AV_BEFORE_STOP
    with open(os.path.join(HERE, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/actuated_intersection: a four-arm junction J1, two ingress lanes per arm, 50 km/h,
# with SUMO's vehicle-actuated signal program (phases with minDur/maxDur, extended by
# SUMO's own induction loops) and random cross traffic on all arms. av1 starts
# {AV_BEFORE_STOP:.0f} m before the stop line on the right lane of in_W and goes straight
# (link {link}). Made by coopdrive make-scenario actuated-intersection.
name: actuated_intersection
baseline: true                    # kpi.json gets SUMO's own driver on the same route, depart and seed (coopdrive_tools.sumo.baseline)
sumo_config: {NAME}.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 150.0                   # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: {depart:.1f}             # [m] = {in_w_len:.2f} - {AV_BEFORE_STOP:.0f}: {AV_BEFORE_STOP:.0f} m before the stop line
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
infrastructure:
  signals: all
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
""")
    return depart


def parse_args(argv=None):
    """--help prints this and writes nothing; an unknown argument exits 2."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    return ap.parse_args(argv)


def main(argv=None):
    parse_args(argv)
    os.makedirs(HERE, exist_ok=True)
    write_plain()
    netconvert()
    lengths, link = check_net()
    write_routes(lengths)
    write_config()
    depart = write_scenario(lengths['W'], link)
    with open(os.path.join(HERE, 'README.md'), 'w') as f:
        f.write(README)
    print('in_W length %.2f m, av1 depart_pos %.1f m, link %d' % (lengths['W'], depart, link))


if __name__ == '__main__':
    main()
