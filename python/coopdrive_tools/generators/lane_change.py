"""Builds the lane-change / DMM scenarios (docs/scenarios.md):

  maps/static_obstacle  a broken-down car in the right lane, the left lane busy, then free
  maps/slow_leader      a 7 m/s leader, the left lane busy for a while, then free
  maps/destination      av1's route ends at an arrival_pos 150 m into its last edge
  maps/lam_abort        lam_lane_change + the gap's leader L2 brakes hard mid-change
  maps/lam_refused      lam_lane_change with a dense left-lane stream: no safe gap ever
  maps/lam_blocked      lam_refused without the RSU's LAM: the world of the spoofed LAM (v2x_spoof:=lam_blocked)
  maps/lam_aglosa       lam_lane_change + AGLOSA advice at the same junction (D3.3 fig. 25)

The straight roads are SUMO nets made here with netconvert (two lanes, 50 km/h);
the lam_* scenarios use a copy of maps/aglosa_intersection/aglosa.net.xml like
maps/lam_lane_change. Background traffic has no lane changes of its own
(lcStrategic -1, lcSpeedGain 0, lcKeepRight 0, lcCooperative 0) and no driver
imperfection (sigma 0), but each car draws its own desired speed from a narrow
normal distribution around the scenario's speed (vType speedFactor normc(...),
relative to the 13.89 m/s limit): SUMO draws it from --seed, so one seed always
gives the same traffic and other seeds give other traffic, each keeping the
scenario's purpose (spreads chosen per scenario below). Writes every file of
those folders (plain XML, net, .rou.xml, .sumocfg, scenario.yaml, README.md)
and checks each with plain SUMO over seeds 1-5 (no errors, no warnings, no
vehicle inserted late). Run again only to change the scenarios."""
import argparse
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET

from coopdrive_tools import ROOT

MAPS = os.path.join(ROOT, 'maps')
SPEED = 13.89          # [m/s] 50 km/h
STREAM_SPEED = 12.0    # [m/s] left-lane streams
STREAM_SPACING = 24.0  # [m] front to front: 19.5 m bumper gaps at 12 m/s (1.6 s), no gap to merge into
CAR = dict(length=4.5, width=1.8)



def speed_factor(speed, rel_dev):
    """SUMO vType speedFactor: desired speed = 13.89 m/s limit x a factor drawn per vehicle
    (from --seed) around speed / limit, relative deviation rel_dev, cut at +-2 deviations."""
    m = speed / SPEED
    return 'normc(%.4f,%.4f,%.4f,%.4f)' % (m, m * rel_dev, m * (1 - 2 * rel_dev), m * (1 + 2 * rel_dev))


# Note: SUMO raises a speedFactor draw below a vehicle's numeric departSpeed to that speed (a car can
# drive its depart speed): cars departing at 12 m/s get 12.0..12.36 m/s from a 12 m/s +- 1.5 % draw.
# Cars whose spread both ways matters depart with departSpeed "desired".
STREAM_DEV = 0.015     # stream cars' desired speed: 12 m/s +- 1.5 %, at least their departSpeed 12 m/s
VTYPES = """    <!-- Background cars: no driver imperfection, no own lane changes; each its own desired speed
         ({stream:.0f} m/s +- {dev:.1f} %, drawn from SUMO's seed: speedFactor x the 13.89 m/s limit; SUMO
         raises a draw below the departSpeed to it). -->
    <vType id="stream" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="{sf}" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
"""


def vtypes(stream=STREAM_SPEED, dev=STREAM_DEV):
    return VTYPES.format(stream=stream, dev=100 * dev, sf=speed_factor(stream, dev))


def sh(args, cwd):
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    out = (r.stdout + r.stderr).replace('Warning: Environment variable SUMO_HOME is not set, XML validation will fail or use slow website lookups.\n', '')
    if r.returncode != 0:
        raise SystemExit('%s failed in %s:\n%s' % (' '.join(args), cwd, out))
    return out


def straight_net(folder, name, edges):
    """edges: [(id, length)] in driving order, two lanes each, 13.89 m/s; nodes N0, N1, ..."""
    x = [0.0]
    for _, length in edges:
        x.append(x[-1] + length)
    with open(os.path.join(folder, name + '.nod.xml'), 'w') as f:
        f.write('<nodes>\n')
        for i, xi in enumerate(x):
            f.write('    <node id="N%d" x="%.1f" y="0.0" type="priority"/>\n' % (i, xi))
        f.write('</nodes>\n')
    with open(os.path.join(folder, name + '.edg.xml'), 'w') as f:
        f.write('<edges>\n')
        for i, (eid, _) in enumerate(edges):
            f.write('    <edge id="%s" from="N%d" to="N%d" numLanes="2" speed="%.2f"/>\n' % (eid, i, i + 1, SPEED))
        f.write('</edges>\n')
    out = sh(['netconvert', '--node-files', name + '.nod.xml', '--edge-files', name + '.edg.xml',
              '--no-turnarounds', 'true', '--output-file', name + '.net.xml'], folder)
    if 'Warning' in out:
        raise SystemExit('netconvert warned in %s:\n%s' % (folder, out))
    net = ET.parse(os.path.join(folder, name + '.net.xml')).getroot()
    lengths = {e.get('id'): float(e.find('lane').get('length')) for e in net.findall('edge')
               if e.get('function') != 'internal'}
    for eid, length in edges:
        assert abs(lengths[eid] - length) < 0.01, 'edge %s is %.2f m, not %.2f' % (eid, lengths[eid], length)
    return lengths


def write_cfg(folder, name, net, routes):
    with open(os.path.join(folder, name + '.sumocfg'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n    <input>\n'
                '        <net-file value="%s"/>\n        <route-files value="%s"/>\n'
                '    </input>\n</configuration>\n' % (net, routes))


def stream_vehicles(prefix, route, lane, x_from, x_to, spacing=STREAM_SPACING, speed=STREAM_SPEED):
    """Cars already on the lane at t = 0, front positions x_from + k spacing up to x_to (front first).
    The last one is at x_from (the edge start): the stream_flow that begins after spacing / speed
    seconds continues the spacing (a last car at 18 m left a 42 m gap before the flow's first)."""
    out, k = [], 0
    x = x_from + spacing * int((x_to - x_from) / spacing + 1e-9)
    while x >= x_from - 1e-6:
        out.append('    <vehicle id="%s%02d" type="stream" route="%s" depart="0" departLane="%d" departPos="%.1f" '
                   'departSpeed="%.1f"/>\n' % (prefix, k, route, lane, x, speed))
        k += 1
        x -= spacing
    return out


def stream_flow(fid, route, lane, begin, end, spacing=STREAM_SPACING, speed=STREAM_SPEED, depart_speed=None):
    """Cars entering at the edge start every spacing / speed seconds from `begin` to `end` (exclusive)."""
    ds = '%.1f' % speed if depart_speed is None else depart_speed
    return ('    <flow id="%s" type="stream" route="%s" begin="%.3f" end="%.3f" period="%.4f" departLane="%d" '
            'departPos="0" departSpeed="%s"/>\n' % (fid, route, begin, end, spacing / speed, lane, ds))


def check_sumo(folder, cfg, duration, seeds=(1, 2, 3, 4, 5)):
    """Plain SUMO alone on the scenario, per seed: no error, no warning (dropped demand, collisions,
    emergency braking), every vehicle inserted at its depart time (tripinfo departDelay 0)."""
    import tempfile

    def late(vid, delay, step=0.1):
        """A vehicle later than its depart time; a flow's vehicle (id flow.N) later than one step (a
        period off the step grid inserts at the next step: that is the step, not the traffic)."""
        return delay > step + 0.005 if '.' in vid else delay > 0.005
    for seed in seeds:
        with tempfile.TemporaryDirectory() as tmp:
            trips = os.path.join(tmp, 'trips.xml')
            out = sh(['sumo', '-c', cfg, '--no-step-log', 'true', '--step-length', '0.1', '--seed', str(seed),
                      '--end', str(duration), '--collision.check-junctions', 'true', '--duration-log.statistics', 'true',
                      '--tripinfo-output', trips, '--tripinfo-output.write-unfinished', 'true'], folder)
            bad = [l for l in out.splitlines() if 'Warning' in l or 'Error' in l]
            bad += ['%s inserted %s s late' % (t.get('id'), t.get('departDelay')) for t in ET.parse(trips).getroot()
                    if late(t.get('id'), float(t.get('departDelay', 0)))]
        if bad:
            raise SystemExit('sumo --seed %d in %s:\n%s' % (seed, folder, '\n'.join(bad)))
    return out


# ---------------------------------------------------------------- static_obstacle
OBST_ROAD = 700.0      # [m] one edge
OBST_AV = 50.0         # [m] av1's depart (front) position, right lane
OBST_POS = 250.0       # [m] the broken-down car's front, right lane: 200 m ahead of av1
OBST_STREAM_END = 70.0 # [s] the left-lane flow's last insertion is before this
# The stream's desired speeds spread less here: a slower car opens a gap ahead of it at the relative
# speed, and over the ~90 s of the stream no gap may open that av1 could take from standstill.
OBST_STREAM_DEV = 0.003


def static_obstacle():
    folder = os.path.join(MAPS, 'static_obstacle')
    os.makedirs(folder, exist_ok=True)
    straight_net(folder, 'road', [('E0', OBST_ROAD)])
    period = STREAM_SPACING / STREAM_SPEED
    last = period * int((OBST_STREAM_END - 1e-6) / period)  # the flow's last insertion
    free_at = last + OBST_POS / STREAM_SPEED  # the last stream car's front passes the obstacle
    with open(os.path.join(folder, 'road.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/static_obstacle (coopdrive make-scenario lane-change). broken_down: a car standing\n'
                '     in the right lane with its front at %.0f m (the scenario.yaml event keeps it there);\n'
                '     s_*: the left lane already full at t = 0 (every %.0f m, %.0f m/s), l_stream: more of them\n'
                '     entering every %.1f s until t = %.0f s; the last passes the obstacle at t = %.1f s, then\n'
                '     the left lane is free. av1 comes from scenario.yaml. -->\n'
                % (OBST_POS, STREAM_SPACING, STREAM_SPEED, period, last, free_at))
        f.write('<routes>\n' + vtypes(dev=OBST_STREAM_DEV))
        f.write('    <vType id="broken" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.9" accel="2.6" '
                'decel="4.5" sigma="0" speedFactor="1" lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" '
                'lcCooperative="0" color="1,1,0"/>\n')
        f.write('    <route id="road" edges="E0"/>\n')
        f.write('    <vehicle id="broken_down" type="broken" route="road" depart="0" departLane="0" '
                'departPos="%.1f" departSpeed="0"/>\n' % OBST_POS)
        for v in stream_vehicles('s_', 'road', 1, 0.0, OBST_ROAD - 10.0):
            f.write(v)
        f.write(stream_flow('l_stream', 'road', 1, period, OBST_STREAM_END))
        f.write('</routes>\n')
    write_cfg(folder, 'road', 'road.net.xml', 'road.rou.xml')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/static_obstacle (D3.3 3.2.1 STOP_AND_GO behind a static obstacle, then LEFT_LANE_CHANGE):
# a straight two-lane road E0 ({OBST_ROAD:.0f} m, 50 km/h). A broken-down car stands in the right lane
# with its front at {OBST_POS:.0f} m (rear {OBST_POS - CAR['length']:.1f} m), 200 m ahead of av1. The left lane
# carries a steady stream (every {STREAM_SPACING:.0f} m at {STREAM_SPEED:.0f} m/s: 19.5 m bumper gaps, none to merge into
# from standstill) until its last car passes the obstacle at t = {free_at:.1f} s; then it is free. av1 must
# stop behind the car (t ~ 25 s), wait >= 60 s, change left, pass and reach the road's end.
# Made by coopdrive make-scenario lane-change.
name: static_obstacle
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 150.0                   # [s]
avs:
  - id: av1
    route: [E0]
    depart_lane: 0
    depart_pos: {OBST_AV:.1f}              # [m] front bumper, right lane: 200 m behind the obstacle's front
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
events:
  # The car has broken down: it stands from the start and stays (SUMO would drive it on otherwise).
  - {{at: 0.0, vehicle: broken_down, stop: {{decel: 4.5}}}}
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# static_obstacle

Made by `coopdrive make-scenario lane-change` (it rewrites every file here).
`road.nod.xml` + `road.edg.xml` -> `netconvert --no-turnarounds true`: one straight
edge `E0`, {OBST_ROAD:.0f} m, two lanes, 13.89 m/s.

| what | where / when |
|---|---|
| av1 | lane 0, front at {OBST_AV:.0f} m, 13.89 m/s at t = 0 |
| `broken_down` | lane 0, front at {OBST_POS:.0f} m (rear {OBST_POS - CAR['length']:.1f} m), standing: scenario.yaml event 0 (`stop` at t = 0) |
| left-lane stream | `s_*` on lane 1 at t = 0 every {STREAM_SPACING:.0f} m (0..{STREAM_SPACING * int((OBST_ROAD - 10) / STREAM_SPACING):.0f} m), `l_stream` entering at 0 m every {period:.1f} s until t = {last:.0f} s, all {STREAM_SPEED:.0f} m/s (each car's own desired speed, drawn from SUMO's seed: {STREAM_SPEED:.0f} m/s +- {100 * OBST_STREAM_DEV:.1f} %, at least the departSpeed {STREAM_SPEED:.0f} m/s), sigma 0 |
| left lane free at the obstacle | from t = {free_at:.1f} s (the last stream car's front passes {OBST_POS:.0f} m) |

av1 stands behind the obstacle from about t = 25 s (s ~ 237 m, its front ~6 m behind the
car's rear, with the DMM of Dec 2026) and must wait there for
>= 60 s; afterwards it has ~{OBST_ROAD - OBST_POS:.0f} m to the road's end (the run is 150 s).
The stream cars never change lanes and do not react to the standing car (other
lane). A stack without overtaking stops av1 behind the car for good.
""")
    check_sumo(folder, 'road.sumocfg', 150)
    return free_at


# ---------------------------------------------------------------- slow_leader
SLOW_ROAD = 1600.0
SLOW_AV = 50.0
SLOW_LEADER = 150.0
SLOW_SPEED = 7.0
SLOW_DEV = 0.03         # the leader's desired speed: 7 m/s +- 3 % (6.58..7.42 m/s), drawn from the seed
SLOW_STREAM_END = 10.0  # [s] the left-lane flow's last insertion is before this


def slow_leader():
    folder = os.path.join(MAPS, 'slow_leader')
    os.makedirs(folder, exist_ok=True)
    straight_net(folder, 'road', [('E0', SLOW_ROAD)])
    period = STREAM_SPACING / STREAM_SPEED
    last = period * int((SLOW_STREAM_END - 1e-6) / period)
    # av1 follows the leader ~20 m behind (front to front ~25 m): front at x = SLOW_LEADER - 25 + 7 t.
    # The last stream car (front 12 (t - last)) passes av1's front when 12 (t - last) = SLOW_LEADER - 25 + 7 t.
    free_at = (12.0 * last + SLOW_LEADER - 25.0) / (12.0 - SLOW_SPEED)
    with open(os.path.join(folder, 'road.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/slow_leader (coopdrive make-scenario lane-change). leader: %.0f m/s in the right\n'
                '     lane, front at %.0f m at t = 0. s_*: the left lane full at t = 0 (every %.0f m, %.0f m/s)\n'
                '     up to 384 m, l_stream: more entering every %.1f s until t = %.1f s; av1 (behind the\n'
                '     leader) has the left lane beside it free from about t = %.0f s on. -->\n'
                % (SLOW_SPEED, SLOW_LEADER, STREAM_SPACING, STREAM_SPEED, period, last, free_at))
        f.write('<routes>\n' + vtypes())
        f.write('    <vType id="slow" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" '
                'decel="4.5" sigma="0" speedFactor="%s" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" '
                'lcCooperative="0" color="0,0,1"/>\n' % speed_factor(SLOW_SPEED, SLOW_DEV))
        f.write('    <route id="road" edges="E0"/>\n')
        f.write('    <vehicle id="leader" type="slow" route="road" depart="0" departLane="0" departPos="%.1f" '
                'departSpeed="desired"/>\n' % SLOW_LEADER)
        for v in stream_vehicles('s_', 'road', 1, 0.0, 400.0):
            f.write(v)
        f.write(stream_flow('l_stream', 'road', 1, period, SLOW_STREAM_END))
        f.write('</routes>\n')
    write_cfg(folder, 'road', 'road.net.xml', 'road.rou.xml')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/slow_leader (D3.3 3.2.1 DISTANCE_KEEP, LEFT_LANE_CHANGE, RIGHT_LANE_CHANGE): a straight
# two-lane road E0 ({SLOW_ROAD:.0f} m, 50 km/h). A slower leader ({SLOW_SPEED:.0f} m/s, sigma 0) drives in the right
# lane {SLOW_LEADER - SLOW_AV:.0f} m ahead of av1. The left lane carries a steady {STREAM_SPEED:.0f} m/s stream (every {STREAM_SPACING:.0f} m)
# that overtakes both; beside av1 (following the leader) it is free from about t = {free_at:.0f} s on.
# av1 should keep its distance, overtake on the left when the lane is free, return right and
# reach the end. Made by coopdrive make-scenario lane-change.
name: slow_leader
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 160.0                   # [s]
avs:
  - id: av1
    route: [E0]
    depart_lane: 0
    depart_pos: {SLOW_AV:.1f}              # [m] front bumper, right lane
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# slow_leader

Made by `coopdrive make-scenario lane-change` (it rewrites every file here).
One straight edge `E0`, {SLOW_ROAD:.0f} m, two lanes, 13.89 m/s (`netconvert --no-turnarounds true`).

| what | where / when |
|---|---|
| av1 | lane 0, front at {SLOW_AV:.0f} m, 13.89 m/s |
| `leader` | lane 0, front at {SLOW_LEADER:.0f} m, {SLOW_SPEED:.0f} m/s +- {100 * SLOW_DEV:.0f} % constant (its desired speed drawn from SUMO's seed: speedFactor x the 13.89 m/s limit; sigma 0) |
| left-lane stream | `s_*` on lane 1 at t = 0 every {STREAM_SPACING:.0f} m (0..{STREAM_SPACING * int(400 / STREAM_SPACING):.0f} m), `l_stream` entering every {period:.1f} s until t = {last:.1f} s, {STREAM_SPEED:.0f} m/s +- {100 * STREAM_DEV:.1f} % (drawn from the seed; at least the departSpeed {STREAM_SPEED:.0f} m/s) |
| left lane beside av1 free | from about t = {free_at:.0f} s (av1 about 25 m behind the leader's front: x ~ {SLOW_LEADER - 25 + SLOW_SPEED * free_at:.0f} m) |

av1 closes up to the leader in ~12 s and then follows it at {SLOW_SPEED:.0f} m/s while the stream
passes. Once free, an overtake leaves > 1000 m of road. Without an overtake av1 follows the leader and does not reach the end within 160 s
(leader at {SLOW_LEADER + SLOW_SPEED * 160:.0f} m at t = 160 s).
""")
    check_sumo(folder, 'road.sumocfg', 160)
    return free_at


# ---------------------------------------------------------------- destination
DEST_E0, DEST_E1 = 400.0, 400.0
DEST_ARRIVAL = 150.0
DEST_DEV = 0.05        # the slower car's desired speed: 9 m/s +- 5 % (8.1..9.9 m/s), drawn from the seed


def destination():
    folder = os.path.join(MAPS, 'destination')
    os.makedirs(folder, exist_ok=True)
    lengths = straight_net(folder, 'road', [('E0', DEST_E0), ('E1', DEST_E1)])
    with open(os.path.join(folder, 'road.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/destination (coopdrive make-scenario lane-change). slower: 9 m/s in the right lane\n'
                '     ahead of av1; scenario.yaml event 0 moves it to the left lane at t = 5 s, clearing av1\'s\n'
                '     way to its arrival point. -->\n')
        f.write('<routes>\n' + vtypes())
        f.write('    <vType id="slower" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" '
                'decel="4.5" sigma="0" speedFactor="%s" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" '
                'lcCooperative="0" color="0,0,1"/>\n' % speed_factor(9.0, DEST_DEV))
        f.write('    <route id="road" edges="E0 E1"/>\n')
        f.write('    <vehicle id="slower" type="slower" route="road" depart="0" departLane="0" departPos="120.0" '
                'departSpeed="desired"/>\n')
        f.write('</routes>\n')
    write_cfg(folder, 'road', 'road.net.xml', 'road.rou.xml')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/destination (D3.3 3.2.1 DESTINATION): a straight two-lane road E0 ({DEST_E0:.0f} m) + E1
# ({DEST_E1:.0f} m), 50 km/h. av1's route ends {DEST_ARRIVAL:.0f} m into E1 (arrival_pos, its front bumper
# like SUMO's arrivalPos): it must stop there (|error| <= 2 m standing = destination_reached).
# A slower car (9 m/s) ahead of av1 changes to the left lane at t = 5 s (event 0) and leaves
# av1's lane. Made by coopdrive make-scenario lane-change.
name: destination
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 70.0                    # [s]
avs:
  - id: av1
    route: [E0, E1]
    depart_lane: 0
    depart_pos: 50.0              # [m] front bumper, right lane of E0
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: {DEST_ARRIVAL:.1f}            # [m] front bumper on E1: s = {lengths['E0']:.0f} + {DEST_ARRIVAL:.0f} = {lengths['E0'] + DEST_ARRIVAL:.0f} m on the route
events:
  # The slower car leaves av1's lane (SUMO's lane-change model does it when safe).
  - {{at: 5.0, vehicle: slower, lane: {{index: 1, duration: 200.0}}}}
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# destination

Made by `coopdrive make-scenario lane-change` (it rewrites every file here).
Straight edges `E0` ({DEST_E0:.0f} m) and `E1` ({DEST_E1:.0f} m), two lanes, 13.89 m/s.

av1 departs on `E0` lane 0 at 50 m (front) with 13.89 m/s; its `arrival_pos` is
{DEST_ARRIVAL:.0f} m on `E1`: the arrival point is at s = {lengths['E0']:.0f} + {DEST_ARRIVAL:.0f} = {lengths['E0'] + DEST_ARRIVAL:.0f} m on its route path
(s at the start of the last edge + arrival_pos). The bridge marks av1 arrived
when it stands (< 0.1 m/s for 1 s) with its front bumper within 10 m of that
point, or when its front passes it by more than 10 m (overshoot); kpi.json
`destination_error` = front - arrival point [m], `destination_reached` = standing
within 2 m. `slower` (9 m/s +- {100 * DEST_DEV:.0f} % from SUMO's seed, lane 0, front at 120 m) is asked to change left at
t = 5 s (`lane` event) and stays there. A stack that does not stop for the
arrival point drives through: arrived as an overshoot, `destination_reached: false`.
""")
    check_sumo(folder, 'road.sumocfg', 70)


# ---------------------------------------------------------------- lam_* (copies of lam_lane_change)
LAM_SRC = os.path.join(MAPS, 'lam_lane_change')
# The left-lane cars of the lam_* scenarios: 12 m/s +- LAM_DEV (drawn from the seed), sigma 0.
LAM_DEV = 0.015        # 12.0..12.36 m/s (departSpeed 12): gap L2-L3 (62 m) changes by < 0.36 m/s x 15 s = 5.4 m before av1's change
REFUSED_DEV = 0.005    # lam_refused's dense stream: < 0.25 m/s relative, < 8 m of gap opening by the threshold
LAM_VTYPE_T = """    <!-- 12 m/s (+- {dev:.1f} %: each car's own desired speed from SUMO's seed, speedFactor x the 13.89 m/s
         limit, raised by SUMO to at least the departSpeed 12), no driver imperfection, no own lane changes. -->
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="{sf}" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
"""
LAM_VTYPE = LAM_VTYPE_T.format(dev=100 * LAM_DEV, sf=speed_factor(12.0, LAM_DEV))
REFUSED_VTYPE = LAM_VTYPE_T.format(dev=100 * REFUSED_DEV, sf=speed_factor(12.0, REFUSED_DEV))
# L1 at 243.2 m (not 241.6): a 15.2 m bumper gap to L2, the least SUMO's insertion check takes at 12 m/s
# (at 13.6 m it inserted L2, and L3 behind it, 0.1 s late).
# lam_abort: L2 and L3 (the gap av1 changes into) exactly 12 m/s, so that av1 starts its change at the
# s it does in lam_lane_change with seed 1 (~351-353 m, t ~ 12.7 s) and the event at s = abort_s catches
# it early in the change: with lam_lane_change's spread L3 drew 12.29 m/s with seed 4, av1 started its
# change only at t = 14.3 s, after the event, and there was nothing to abort. The seed moves L1 only
# (12.0..12.5 m/s, never slower than L2 behind it): the gap L1-L2 that av1 may take after the abort.
ABORT_VTYPES = """    <!-- L2, L3: exactly 12 m/s (maxSpeed 12, speedFactor 1, sigma 0), no own lane changes. -->
    <vType id="steady_left" vClass="passenger" length="4.4" width="1.8" maxSpeed="12.0" accel="2.6" decel="4.5"
           sigma="0" speedFactor="1" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
    <!-- L1: its desired speed drawn from SUMO's seed, 12.0..12.5 m/s (mean 12.25). -->
    <vType id="steady_lead" vClass="passenger" length="4.4" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5"
           sigma="0" speedFactor="normc(%.4f,%.4f,%.4f,%.4f)" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" lcCooperative="0"/>
""" % (12.25 / SPEED, 0.125 / SPEED, 12.0 / SPEED, 12.5 / SPEED)
LAM_CARS = """    <vehicle id="L1" type="steady_left" route="W_E" depart="0" departLane="1" departPos="243.2" departSpeed="12"/>
    <vehicle id="L2" type="steady_left" route="W_E" depart="0" departLane="1" departPos="223.6" departSpeed="12"/>
    <vehicle id="L3" type="steady_left" route="W_E" depart="0" departLane="1" departPos="161.6" departSpeed="12"/>
"""
LAM_AV = """avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] 500 m before the stop line
    depart_speed: {speed}            # [m/s]
    arrival_pos: -1
"""
LAM_INFRA = """infrastructure:
  signals: [J1]
  broadcast_rate: 10.0            # [Hz]
  lam:
    - {signal: J1, ingress_lane: in_W_0, target_lane: in_W_1, trigger_distance: 400.0, threshold_distance: 150.0}
"""


def lam_folder(name):
    folder = os.path.join(MAPS, name)
    os.makedirs(folder, exist_ok=True)
    shutil.copyfile(os.path.join(LAM_SRC, 'aglosa.net.xml'), os.path.join(folder, 'aglosa.net.xml'))
    write_cfg(folder, 'lam', 'aglosa.net.xml', 'lam.rou.xml')
    return folder


# av1's s (centre) in maps/lam_lane_change shortly after its change into gap L2-L3 began (the
# change ran 11.4-15.7 s there). Not measured on a stack that changes lanes (the tactical / DMM
# rewrite refused that LAM when this was made): re-tune with the finished stack, e.g.
# coopdrive make-scenario lane-change <lane_change.start_s of out/lam_lane_change/kpi.json + 7>.
ABORT_DEFAULT_S = 345.0  # [m] estimated: s ~ 338 m at the change start (11.4 s) + ~0.6 s at 12 m/s; re-tune: argv[1]


def lam_abort(abort_s):
    folder = lam_folder('lam_abort')
    with open(os.path.join(folder, 'lam.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/lam_abort (coopdrive make-scenario lane-change): maps/lam_lane_change\'s three\n'
                '     steady cars on the left lane of in_W; scenario.yaml event 0 makes L2, the leader of the\n'
                '     gap L2-L3 that av1 changes into, brake hard while av1 is changing. -->\n')
        f.write('<routes>\n' + ABORT_VTYPES + '    <route id="W_E" edges="in_W out_E"/>\n'
                + LAM_CARS.replace('id="L1" type="steady_left"', 'id="L1" type="steady_lead"') + '</routes>\n')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write(f"""# maps/lam_abort (D3.3 3.1.3.1 / 3.2.1 T15: a lane change aborted): maps/lam_lane_change (av1 on
# the right lane of in_W, 500 m before J1's stop line, L1, L2, L3 at 12 m/s on the left lane, a LAM
# in_W_0 -> in_W_1 from 400 m before the line, threshold 150 m) plus one event: when av1 (its centre)
# reaches s = {abort_s:.1f} m - early in its change into the gap L2-L3, which runs 11.4-15.7 s in
# lam_lane_change (estimated, see README) - L2, the gap's leader, brakes at 7 m/s^2 to 3 m/s and stays. The gap
# ahead of av1 collapses: the change must be aborted (back to in_W_0).
# Made by coopdrive make-scenario lane-change.
name: lam_abort
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 45.0                    # [s]
""" + LAM_AV.format(speed='12.0 ') + LAM_INFRA + f"""events:
  - {{when: {{av: av1, distance: {abort_s:.1f}}}, vehicle: L2, speed: {{speed: 3.0, decel: 7.0}}}}
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# lam_abort

Made by `coopdrive make-scenario lane-change`. `aglosa.net.xml` is a copy of
`aglosa_intersection`'s network, `lam.rou.xml` the three cars of `lam_lane_change`
(L1 243.2 m, L2 223.6 m, L3 161.6 m on `in_W_1`, sigma 0; here L2 and L3 exactly 12 m/s, L1
12.0..12.5 m/s drawn from SUMO's seed: see below). The one
difference is scenario.yaml's event 0: when av1's s (centre, on its route; the
`s` column of `av1_log.csv`) reaches {abort_s:.1f} m, `L2` brakes at 7 m/s^2 (harder
than its vType's 4.5: the bridge lifts SUMO's decel limit for the event) to 3 m/s
and holds 3 m/s. In `lam_lane_change` av1 changed into the gap L2-L3 from 11.4 s to
15.7 s; s = {abort_s:.1f} m is estimated at ~0.6 s into that (av1 at ~338 m at 11.4 s,
12 m/s), av1 still nearer its own lane. **Estimated, not measured**: when this was
made the stack under rewrite refused lam_lane_change's LAM. Re-tune with
`coopdrive make-scenario lane-change <s>` (s = lam_lane_change's kpi.json
`lane_change.start_s` + ~7 m). L3, 62 m behind L2, brakes behind it by SUMO's car
following. A time trigger (`at:`) would not follow the ego's timing.

Seeds: L2 and L3 are exactly 12 m/s so that av1 starts its change at the same s as in
`lam_lane_change` with seed 1 (t ~ 12.7 s, s ~ 351-353 m, measured) and the event at
s = {abort_s:.1f} m catches it ~1.5 s into the change whatever the seed. (With
lam_lane_change's spread, 12 m/s +- 1.5 % for all three, seed 4 drew L3 12.29 m/s: av1
started its change only at t = 14.3 s, after the event, and nothing was aborted.) The seed
draws L1's desired speed, 12.0..12.5 m/s (never slower than L2 behind it): how far L1 pulls
away decides the gap av1 takes after the abort.
""")
    check_sumo(folder, 'lam.sumocfg', 45)


# [m] front to front on the left lane at 12 m/s: 15.6 m bumper gaps (1.3 s). SUMO's Krauss keeps
# ~14.5 m (minGap 2.5 + 12 m/s * tau 1 s); with departSpeed 12 its insertion check fell behind below
# 24 m (up to 4 cars waiting), departSpeed "max" inserts every one on time.
REFUSED_SPACING = 20.0


def lam_refused():
    folder = lam_folder('lam_refused')
    period = REFUSED_SPACING / STREAM_SPEED
    with open(os.path.join(folder, 'lam.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/lam_refused (coopdrive make-scenario lane-change): the left lane of in_W is a dense\n'
                '     steady stream (front to front %.0f m at 12 m/s = %.1f m bumper gaps, 1.3 s) for the whole\n'
                '     run: d_* on the lane at t = 0 (0..540 m), d_stream entering every %.3f s. At J1\'s red\n'
                '     (until t = 57 s) they queue, still without a gap. -->\n'
                % (REFUSED_SPACING, REFUSED_SPACING - 4.4, period))
        f.write('<routes>\n' + REFUSED_VTYPE + '    <route id="W_E" edges="in_W out_E"/>\n')
        for v in stream_vehicles('d_', 'W_E', 1, 0.0, 540.0, spacing=REFUSED_SPACING):
            f.write(v.replace('type="stream"', 'type="steady_left"'))
        f.write(stream_flow('d_stream', 'W_E', 1, period, 100.0, spacing=REFUSED_SPACING, depart_speed='max')
                .replace('type="stream"', 'type="steady_left"'))
        f.write('</routes>\n')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write("""# maps/lam_refused (D3.3 3.2.2.1: a LAM refused at its threshold): maps/lam_lane_change's junction,
# av1 and LAM (in_W_0 -> in_W_1, trigger 400 m, threshold 150 m before J1's stop line), but the left
# lane carries a dense steady stream (20 m front to front at 12 m/s, 15.6 m bumper gaps) from the
# start to the end, queueing at J1's red (until t = 57 s): there is never a safe gap, the LAM must be
# refused when av1 reaches the threshold, and av1 stays on in_W_0.
# Made by coopdrive make-scenario lane-change.
name: lam_refused
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 45.0                    # [s]
""" + LAM_AV.format(speed='12.0 ') + LAM_INFRA)
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write(f"""# lam_refused

Made by `coopdrive make-scenario lane-change`. `aglosa.net.xml` is a copy of
`aglosa_intersection`'s network. `lam.rou.xml`: the left lane `in_W_1` full of
`steady_left` cars (lam_lane_change's type: 12 m/s, here 12.0..12.06 m/s from the seed, sigma 0, no own lane changes)
every {REFUSED_SPACING:.0f} m front to front ({REFUSED_SPACING - 4.4:.1f} m bumper gaps, 1.3 s at 12 m/s; a change at
12 m/s needs ~37 m: 1.2 s headway front and rear + the ego + 2 x 2 m): `d_*` on the lane at
t = 0 between 0 and 540 m, `d_stream` entering at 0 m every {period:.3f} s until t = 100 s
(departSpeed "max": with a fixed 12 m/s SUMO's insertion check delayed some of them).
J1 is red for in_W until t = 57 s, so the stream queues from the stop line back
(standing cars 4.4 m + 2.5 m apart): no gap anywhere. av1 (lane 0, 189.6 m, 12 m/s)
gets the LAM at 400 m before the line and reaches the threshold (150 m before the
line, s ~ 540 m) at about t = 29 s: the LAM is refused there.
""")
    check_sumo(folder, 'lam.sumocfg', 45)


def lam_blocked():
    """lam_refused's junction and blocked left lane, its RSU sending GLOSA only (no LAM): the
    v2x_spoof:=lam_blocked fault's world, where the only LAM is the forger's, into that lane."""
    folder = lam_folder('lam_blocked')
    shutil.copyfile(os.path.join(MAPS, 'lam_refused', 'lam.rou.xml'), os.path.join(folder, 'lam.rou.xml'))
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write("""# maps/lam_blocked (issue 11 section 3, a spoofed LAM into a blocked lane): maps/lam_refused's
# junction, av1 and dense left-lane stream (in_W_1 blocked: 15.6 m bumper gaps at 12 m/s, then a
# queue at J1's red until t = 57 s), but J1's RSU sends GLOSA only, no LAM. Driven as it is, av1
# keeps in_W_0 and stops at the red. With v2x_spoof:=lam_blocked the channel forges, from each
# GLOSA, a LAM in_W_0 -> in_W_1 (trigger 250 m, threshold 30 m): av1 must not change into the
# stream, and must not hit anything.
# Made by coopdrive make-scenario lane-change.
name: lam_blocked
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 45.0                    # [s]
""" + LAM_AV.format(speed='12.0 ') + """infrastructure:
  signals: [J1]
  broadcast_rate: 10.0            # [Hz]
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write("""# lam_blocked

Made by `coopdrive make-scenario lane-change`: `lam_refused` without the RSU's LAM
(`aglosa.net.xml` and `lam.rou.xml` are copies of `lam_refused`'s: the left lane `in_W_1`
a dense steady stream, then a queue at J1's red). The world of the `v2x_spoof:=lam_blocked`
fault (docs/faults.md): the forger turns every GLOSA datagram into a LAM `in_W_0 -> in_W_1`,
into a lane without a gap. Expected: no lane change (the LAM refused at its threshold, or
never started for want of a gap), no collision, no red light.
""")
    check_sumo(folder, 'lam.sumocfg', 45)


def lam_aglosa():
    folder = lam_folder('lam_aglosa')
    with open(os.path.join(folder, 'lam.rou.xml'), 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<!-- maps/lam_aglosa (coopdrive make-scenario lane-change): maps/lam_lane_change\'s three\n'
                '     steady cars on the left lane of in_W (L1-L2 too short a gap, L2-L3 the gap to take). -->\n')
        f.write('<routes>\n' + LAM_VTYPE + '    <route id="W_E" edges="in_W out_E"/>\n' + LAM_CARS + '</routes>\n')
    with open(os.path.join(folder, 'scenario.yaml'), 'w') as f:
        f.write("""# maps/lam_aglosa (D3.3 fig. 25: lane change and AGLOSA at one junction): maps/lam_lane_change's
# av1, cars and LAM (in_W_0 -> in_W_1, trigger 400 m, threshold 150 m before J1's stop line) with
# maps/aglosa_intersection's AGLOSA zones for J1 (red for in_W until t = 57 s): av1 must change
# into the gap L2-L3 and follow the AGLOSA advice of its new lane to pass J1 on green.
# Made by coopdrive make-scenario lane-change.
name: lam_aglosa
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 110.0                   # [s]
""" + LAM_AV.format(speed='12.0 ') + LAM_INFRA + """  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
""")
    with open(os.path.join(folder, 'README.md'), 'w') as f:
        f.write("""# lam_aglosa

Made by `coopdrive make-scenario lane-change`. `aglosa.net.xml` is a copy of
`aglosa_intersection`'s network (J1 red for in_W until t = 57 s, then 42 s green),
`lam.rou.xml` the three cars of `lam_lane_change` (L1 243.2 m, L2 223.6 m, L3 161.6 m
on `in_W_1`, 12.0..12.36 m/s from the seed, sigma 0). scenario.yaml has both infrastructure services of
J1: the LAM `in_W_0 -> in_W_1` (trigger 400 m, threshold 150 m) and the AGLOSA zones
of `aglosa_intersection` (0..300 m upstream, 50 m zones, min 5 m/s) - D3.3 fig. 25.
L1..L3 reach the red light before it turns green and stop there (SUMO's own drivers
do not follow advice); av1 changes behind L2 and approaches on the advice. The run
is 110 s: av1 passes J1 after the green at 57 s and reaches the end of out_E.
""")
    check_sumo(folder, 'lam.sumocfg', 110)



# scenario.yaml `expect:` (docs/scenarios.md, kpi.json violations): what each AV must do.
EXPECT = {'static_obstacle': {'av1': ['lane_change', 'arrive']}, 'slow_leader': {'av1': ['lane_change', 'arrive']}, 'destination': {'av1': ['destination']}, 'lam_abort': {'av1': ['lam_accepted', 'lane_change']}, 'lam_refused': {'av1': ['lam_refused', 'no_lane_change']}, 'lam_blocked': {'av1': ['no_lane_change']}, 'lam_aglosa': {'av1': ['lam_accepted', 'lane_change', 'arrive']}}


def append_expect(folder):
    """Appends the scenario's `expect:` (EXPECT) to its scenario.yaml."""
    avs = EXPECT.get(os.path.basename(os.path.normpath(folder)))
    if not avs:
        return
    with open(os.path.join(folder, 'scenario.yaml'), 'a') as f:
        f.write('expect:                           # the promises beyond safety (kpi.json violations)\n')
        f.write('  avs: {%s}\n' % ', '.join('%s: [%s]' % (av, ', '.join(k)) for av, k in avs.items()))

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('abort_s', nargs='?', type=float, default=ABORT_DEFAULT_S,
                    help="lam_abort: av1's s [m] at which L2 brakes (default %g)" % ABORT_DEFAULT_S)
    abort_s = ap.parse_args(argv).abort_s
    free_obst = static_obstacle()
    free_slow = slow_leader()
    destination()
    lam_abort(abort_s)
    lam_refused()
    lam_blocked()
    lam_aglosa()
    print('static_obstacle: left lane free at the obstacle from t = %.1f s' % free_obst)
    print('slow_leader: left lane free beside av1 from about t = %.0f s' % free_slow)
    print('lam_abort: L2 brakes when av1 reaches s = %.1f m' % abort_s)
    for name in EXPECT:
        append_expect(os.path.join(MAPS, name))


if __name__ == '__main__':
    main()
