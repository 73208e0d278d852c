"""Builds the platoon scenarios (docs/platoon.md, docs/scenarios.md):

  maps/platoon_urban   av1 and av2 (100 m behind) on a two-lane urban main road with two
                       signals: forming -> CLOSE (1.5 s) -> a car on the left lane blinks
                       right and changes into the platoon's lane -> GAP (3.0 s) opens before
                       it changes in -> it turns off at J2 -> CLOSE again -> av2 turns off at J3
                       (routes diverge: it leaves).
  maps/platoon_string  four AVs on a straight two-lane road; the leader's speed steps from
                       14 to 8 m/s where the limit drops (string stability, D3.3 3.1.3.3).

Plain netconvert nets made here (no external data); background cars without driver imperfection
(sigma 0) and lane changes of their own. What the platoon reacts to is drawn from SUMO's seed
within narrow bounds (one seed always gives the same traffic, other seeds other traffic): the
pace car's desired speed (13.44..14 m/s), the side-road cars' insertion (probability per second)
and desired speeds; the merger stays deterministic (the scenario's events are timed to it). Each
scenario is checked with plain SUMO over seeds 1-5 (no error, no warning). Run again only to
change them."""
import argparse
import os
import subprocess
import xml.etree.ElementTree as ET

from coopdrive_tools import ROOT

MAPS = os.path.join(ROOT, 'maps')
URBAN = 13.89  # [m/s] 50 km/h

VTYPES = """    <vType id="merger" vClass="passenger" length="4.5" width="1.8" maxSpeed="{speed:.2f}" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0" color="1,0.5,0"/>
    <!-- Side-road cars: each its own desired speed from SUMO's seed, 0.85..1 x the limit. -->
    <vType id="cross" vClass="passenger" length="4.5" width="1.8" maxSpeed="{speed:.2f}" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(0.95,0.05,0.85,1.0)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
"""


def sh(args, cwd):
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    out = (r.stdout + r.stderr)
    if r.returncode != 0:
        raise SystemExit('%s failed in %s:\n%s' % (' '.join(args), cwd, out))
    return out


def netconvert(folder, name, nodes, edges, extra=()):
    """nodes: [(id, x, y, type)]; edges: [(id, from, to, lanes, speed)]."""
    with open(os.path.join(folder, name + '.nod.xml'), 'w') as f:
        f.write('<nodes>\n')
        for nid, x, y, typ in nodes:
            f.write('    <node id="%s" x="%.1f" y="%.1f" type="%s"/>\n' % (nid, x, y, typ))
        f.write('</nodes>\n')
    with open(os.path.join(folder, name + '.edg.xml'), 'w') as f:
        f.write('<edges>\n')
        for eid, a, b, lanes, speed in edges:
            f.write('    <edge id="%s" from="%s" to="%s" numLanes="%d" speed="%.2f"/>\n' % (eid, a, b, lanes, speed))
        f.write('</edges>\n')
    out = sh(['netconvert', '--node-files', name + '.nod.xml', '--edge-files', name + '.edg.xml',
              '--no-turnarounds', 'true', '--output-file', name + '.net.xml'] + list(extra), folder)
    if 'Warning' in out:
        raise SystemExit('netconvert warned in %s:\n%s' % (folder, out))
    net = ET.parse(os.path.join(folder, name + '.net.xml')).getroot()
    return net


def write_cfg(folder, name, net, routes, additional=None):
    add = '        <additional-files value="%s"/>\n' % additional if additional else ''
    with open(os.path.join(folder, name + '.sumocfg'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n    <input>\n'
                '        <net-file value="%s"/>\n        <route-files value="%s"/>\n%s'
                '    </input>\n</configuration>\n' % (net, routes, add))


def check_sumo(folder, cfg, duration, seeds=(1, 2, 3, 4, 5)):
    bad = []
    for seed in seeds:
        out = sh(['sumo', '-c', cfg, '--no-step-log', 'true', '--step-length', '0.1', '--seed', str(seed),
                  '--end', str(duration), '--collision.check-junctions', 'true'], folder)
        bad += ['--seed %d: %s' % (seed, l) for l in out.splitlines() if 'Warning' in l or 'Error' in l]
    if bad:
        raise SystemExit('sumo in %s:\n%s' % (folder, '\n'.join(bad)))


def tls_program(net, tl, main_green, cycle, offset):
    """A fixed-time program for `tl`: the main road (links from edge b/a/c...) green for main_green s,
    then amber 3 s, the side road green, amber 3 s; `offset` shifts it (SUMO tlLogic offset)."""
    conns = [c for c in net.findall('connection') if c.get('tl') == tl]
    n = 1 + max(int(c.get('linkIndex')) for c in conns)
    main = set(int(c.get('linkIndex')) for c in conns if not c.get('from').startswith('s'))
    side_green = cycle - main_green - 6
    def state(main_ch, side_ch):
        return ''.join(main_ch if i in main else side_ch for i in range(n))
    phases = [(main_green, state('G', 'r')), (3, state('y', 'r')), (side_green, state('r', 'G')), (3, state('r', 'y'))]
    xml = '    <tlLogic id="%s" type="static" programID="platoon" offset="%d">\n' % (tl, offset)
    for d, s in phases:
        xml += '        <phase duration="%d" state="%s"/>\n' % (d, s)
    return xml + '    </tlLogic>\n'


# ---------------------------------------------------------------- platoon_urban
# Main road W -> E, two lanes, 50 km/h: a (0-400) J1 b (400-800) J2 c (800-1200) J3 d (1200-1600).
# J1, J2 signalised with a side road each; at J2 a side road leaves south (the merger turns off),
# at J3 one leaves south (av2's turn).
AV1_POS = 110.0     # [m] av1's front on a
AV2_POS = 10.0      # [m] av2's front: 100 m behind
MERGER_POS = 11.0     # [m] the merger's front on lane 1 of a at t = 0 (50 km/h): beside av2's gap to av1 when it blinks
SIGNAL_AT = 480.0   # [m] of av2's route (its centre): the merger blinks right (a lane-change intention)
CHANGE_AT = 640.0   # [m] ... and changes into lane 0 (between av1 and av2) this much later


def platoon_urban():
    folder = os.path.join(MAPS, 'platoon_urban')
    os.makedirs(folder, exist_ok=True)
    nodes = [('W', 0, 0, 'priority'), ('J1', 400, 0, 'traffic_light'), ('J2', 800, 0, 'traffic_light'),
             ('J3', 1200, 0, 'priority'), ('E', 1600, 0, 'priority'),
             ('N1', 400, 200, 'priority'), ('S1', 400, -200, 'priority'),
             ('N2', 800, 200, 'priority'), ('S2', 800, -200, 'priority'), ('S3', 1200, -200, 'priority')]
    edges = [('a', 'W', 'J1', 2, URBAN), ('b', 'J1', 'J2', 2, URBAN), ('c', 'J2', 'J3', 2, URBAN),
             ('d', 'J3', 'E', 2, URBAN),
             ('s1in', 'N1', 'J1', 1, URBAN), ('s1out', 'J1', 'S1', 1, URBAN),
             ('s2in', 'N2', 'J2', 1, URBAN), ('s2out', 'J2', 'S2', 1, URBAN), ('s3out', 'J3', 'S3', 1, URBAN)]
    net = netconvert(folder, 'urban', nodes, edges)
    # Green wave for the platoon (it reaches J1 at ~25 s, J2 at ~55 s): J1 green 0-60 s, J2 40-100 s; 90 s cycles.
    with open(os.path.join(folder, 'urban_tls.add.xml'), 'w') as f:
        f.write('<additional>\n')
        f.write(tls_program(net, 'J1', 60, 90, 0))
        f.write(tls_program(net, 'J2', 60, 90, 40))
        f.write('</additional>\n')
    with open(os.path.join(folder, 'urban.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/platoon_urban (coopdrive make-scenario platoon). merger: on the left lane of a at\n'
                '     %.0f m at t = 0, keeps 50 km/h beside the platoon; scenario.yaml\'s events make it blink\n'
                '     right, then change into the right lane (it turns right at J2). cross_*: side-road traffic\n'
                '     at J1 / J2 in their green, random (insertion probability 1/6 per second, drawn from\n'
                '     SUMO\'s seed). av1 / av2 come from scenario.yaml. -->\n' % MERGER_POS)
        f.write('<routes>\n' + VTYPES.format(speed=URBAN))
        f.write('    <route id="merger_route" edges="a b s2out"/>\n')
        f.write('    <route id="cross1" edges="s1in s1out"/>\n')
        f.write('    <route id="cross2" edges="s2in s2out"/>\n')
        f.write('    <vehicle id="merger" type="merger" route="merger_route" depart="0" departLane="1" '
                'departPos="%.1f" departSpeed="%.2f"/>\n' % (MERGER_POS, URBAN))
        f.write('    <flow id="cross_J2" type="cross" route="cross2" begin="2" end="38" probability="0.1667" departSpeed="max"/>\n')
        f.write('    <flow id="cross_J1" type="cross" route="cross1" begin="62" end="88" probability="0.1667" departSpeed="max"/>\n')
        f.write('</routes>\n')
    write_cfg(folder, 'urban', 'urban.net.xml', 'urban.rou.xml', 'urban_tls.add.xml')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/platoon_urban (D3.3 3.1.3.3, figs. 14 / 15; docs/platoon.md): av1 and av2, 100 m behind it, on the
# right lane of a two-lane urban main road (a J1 b J2 c J3 d, 400 m each, 50 km/h; J1 and J2 signalised
# with a green wave for the platoon). Both desire a platoon: forming -> CLOSE (1.5 s) -> the car 'merger'
# on the left lane blinks right (t ~ av2 at {SIGNAL_AT:.0f} m) and changes into the platoon's lane at
# av2 {CHANGE_AT:.0f} m -> the GAP (3.0 s) opens before it changes in -> it turns right at J2 -> CLOSE
# again on c -> av2 turns right at J3 (routes diverge: LEAVING), av1 drives on to d's end.
# Made by coopdrive make-scenario platoon.
name: platoon_urban
sumo_config: urban.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 130.0                   # [s]
avs:
  - id: av1
    route: [a, b, c, d]
    depart_lane: 0
    depart_pos: {AV1_POS:.1f}             # [m] front bumper
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {{capable: true, desire: true}}
  - id: av2
    route: [a, b, c, s3out]
    depart_lane: 0
    depart_pos: {AV2_POS:.1f}              # [m] 100 m behind av1
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {{capable: true, desire: true}}
infrastructure:
  signals: [J1, J2]
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]
    min_speed: 5.0
events:
  # The merger's lane-change intention (blinker), then the change itself: the gap must be open first.
  - {{when: {{av: av2, distance: {SIGNAL_AT:.1f}}}, vehicle: merger, signal: {{side: right, duration: 30.0}}}}
  - {{when: {{av: av2, distance: {CHANGE_AT:.1f}}}, vehicle: merger, lane: {{index: 0, duration: 30.0}}}}
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write("""# platoon_urban

Made by `coopdrive make-scenario platoon` (it rewrites every file here): `urban.nod.xml` +
`urban.edg.xml` -> netconvert; `urban_tls.add.xml` holds J1's and J2's fixed-time programs
(90 s cycles, 60 s green for the main road; J2 offset for a green wave). See scenario.yaml's
header for the sequence it shows and test/integration/test_platoon.py for what is asserted.
""")
    check_sumo(folder, 'urban.sumocfg', 130)


# ---------------------------------------------------------------- platoon_string
STRING_AVS = 4
STRING_SPACING = 45.0  # [m] front to front at depart
STRING_FAST = 14.0     # [m/s] the road's limit and the pace car's first speed
STRING_SLOW = 8.0      # [m/s] the pace car's second speed: the leader's speed step
STRING_STEP_AT = 50.0  # [s] when the pace car slows
PACE_AHEAD = 40.0      # [m] the pace car's front ahead of av1's at depart


def platoon_string():
    folder = os.path.join(MAPS, 'platoon_string')
    os.makedirs(folder, exist_ok=True)
    nodes = [('N0', 0, 0, 'priority'), ('N1', 1600, 0, 'priority')]
    edges = [('e1', 'N0', 'N1', 1, STRING_FAST)]  # one lane: the pace car is not overtaken
    netconvert(folder, 'road', nodes, edges)
    lead = 10.0 + (STRING_AVS - 1) * STRING_SPACING
    with open(os.path.join(folder, 'road.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- maps/platoon_string: the pace car ahead of av1 (no own\n'
                '     lane changes, sigma 0); scenario.yaml\'s event slows it from %.0f to %.0f m/s at t = %.0f s.\n'
                '     Its desired speed is drawn from SUMO\'s seed: the limit x normc(0.98, 0.01, 0.96, 1), at most\n'
                '     its maxSpeed %.0f m/s (%.2f..%.2f m/s). -->\n'
                '<routes>\n' % (STRING_FAST, STRING_SLOW, STRING_STEP_AT, STRING_FAST, 0.96 * STRING_FAST, STRING_FAST))
        f.write('    <vType id="pace" vClass="passenger" length="4.5" width="1.8" maxSpeed="%.2f" accel="2.6" decel="4.5"\n'
                '           sigma="0" speedFactor="normc(0.98,0.01,0.96,1.0)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" '
                'lcCooperative="0" color="1,0.5,0"/>\n' % STRING_FAST)
        f.write('    <route id="road" edges="e1"/>\n')
        # departSpeed "desired": with a number SUMO raises a lower speedFactor draw to the depart speed.
        f.write('    <vehicle id="pace" type="pace" route="road" depart="0" departLane="0" departPos="%.1f" '
                'departSpeed="desired"/>\n' % (lead + PACE_AHEAD))
        f.write('</routes>\n')
    write_cfg(folder, 'road', 'road.net.xml', 'road.rou.xml')
    avs = ''
    for i in range(STRING_AVS):
        pos = 10.0 + (STRING_AVS - 1 - i) * STRING_SPACING
        avs += f"""  - id: av{i + 1}
    route: [e1]
    depart_lane: 0
    depart_pos: {pos:.1f}
    depart_speed: {STRING_FAST:.1f}            # [m/s] at the limit: no one is a slower car to overtake
    arrival_pos: -1
    platoon: {{capable: true, desire: true}}
"""
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/platoon_string (D3.3 3.1.3.3; docs/platoon.md): {STRING_AVS} AVs, {STRING_SPACING:.0f} m apart,
# of a straight one-lane road (1600 m, {STRING_FAST:.0f} m/s), behind a pace car. They form one platoon (av1 leads,
# following the pace car at the usual headway) and close to 1.5 s; at t = {STRING_STEP_AT:.0f} s the pace car slows
# {STRING_FAST:.0f} -> {STRING_SLOW:.0f} m/s: the leader's speed step, which only the platoon carries back (string stability).
# Made by coopdrive make-scenario platoon.
name: platoon_string
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 120.0                   # [s]
avs:
{avs}events:
  - {{at: {STRING_STEP_AT:.1f}, vehicle: pace, speed: {{speed: {STRING_SLOW:.1f}, decel: 3.0}}}}
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# platoon_string

Made by `coopdrive make-scenario platoon`. One edge e1 (1600 m, one lane, {STRING_FAST:.0f} m/s); the pace car
`pace` {PACE_AHEAD:.0f} m ahead of av1, slowed by scenario.yaml's event at t = {STRING_STEP_AT:.0f} s to {STRING_SLOW:.0f} m/s
(3 m/s^2): av1's speed steps {STRING_FAST:.0f} -> {STRING_SLOW:.0f} m/s; av2..av4 follow it in the platoon.
""")
    check_sumo(folder, 'road.sumocfg', 120)



# scenario.yaml `expect:` (docs/scenarios.md, kpi.json violations): what each AV must do.
EXPECT = {'platoon_urban': {'av1': ['platoon', 'arrive'], 'av2': ['platoon', 'arrive']}, 'platoon_string': {'av1': ['platoon'], 'av2': ['platoon'], 'av3': ['platoon'], 'av4': ['platoon']}}


def append_expect(folder):
    """Appends the scenario's `expect:` (EXPECT) to its scenario.yaml."""
    avs = EXPECT.get(os.path.basename(os.path.normpath(folder)))
    if not avs:
        return
    with open(os.path.join(folder, 'scenario.yaml'), 'a') as f:
        f.write('expect:                           # the promises beyond safety (kpi.json violations)\n')
        f.write('  avs: {%s}\n' % ', '.join('%s: [%s]' % (av, ', '.join(k)) for av, k in avs.items()))

def parse_args(argv=None):
    """--help prints this and writes nothing; an unknown argument exits 2."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    return ap.parse_args(argv)


def main(argv=None):
    parse_args(argv)
    os.environ.setdefault('SUMO_HOME', '/usr/share/sumo')
    platoon_urban()
    platoon_string()
    for name in EXPECT:
        append_expect(os.path.join(MAPS, name))
    print('wrote maps/platoon_urban, maps/platoon_string')


if __name__ == '__main__':
    main()
