"""SUMO's own driver as the baseline of a coopdrive scenario: runs the
scenario's SUMO configuration headless with, for each AV of scenario.yaml, an
extra vehicle baseline_<av> of SUMO's default car (Krauss, DEFAULT_VEHTYPE
attributes) on the AV's route, departing as the stack hands the AV to SUMO
(after the warm-up, at the AV's depart; same lane, position and speed, SUMO's
own `free` / `base`; src/nodes/sumo_bridge_node.cpp startSumo), next to the
configuration's own background traffic. The scenario is read by the stack's
own loader (scenario_info). Writes into --out:
  baseline.add.xml        the baseline vehicles and the SaveTLSStates events
  baseline_fcd.xml        SUMO's fcd-output (with acceleration)
  baseline_tls_states.xml SUMO's SaveTLSStates output for every tlLogic
  baseline_tripinfo.xml   SUMO's tripinfo-output (depart, arrival)
  baseline_sumo.log       SUMO's messages
  baseline.json           per baseline vehicle: travel_time, arrived, stops,
                          red_violations, max_long_accel
KPIs as src/sumo/kpi.cpp defines them for the AV: a stop is a drop below
0.1 m/s after having been above 0.5 m/s; max_long_accel is max |a| [m/s^2];
red_violations come from red_violations.py (SUMO's records, not the stack's).
travel_time [s] is SUMO's tripinfo duration (arrival - depart, arrival = the
front reaching arrival_pos, -1 = the end of the route); null if the vehicle
has not arrived within the scenario's duration.
Exit 0 on success, 2 on bad input, 1 if SUMO fails."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from xml.sax.saxutils import quoteattr

from coopdrive_tools import cpp as cpp_tool
from coopdrive_tools import scenario as scenario_info
from coopdrive_tools.sumo import outputs as sumo_outputs
from coopdrive_tools.sumo import red as red_violations

STOP_SPEED = 0.1    # [m/s] below it a moving car has stopped (kpi.cpp kStopSpeed)
MOVE_SPEED = 0.5    # [m/s] above it it moves again (kpi.cpp kMoveSpeed)
VTYPE = 'baseline_krauss'
PREFIX = 'baseline_'


class InputError(ValueError):
    """Bad input; the text names the file and, for scenario.yaml, the key."""


class SumoError(RuntimeError):
    """SUMO did not run the scenario to its end."""


# --- scenario.yaml: through the stack's own loader (scenario_info) ---------

def load_scenario(folder):
    """The scenario as the stack reads it, checked against its network, depart_lane
    best resolved (scenario_info.load). @raises InputError with the loader's message."""
    try:
        return scenario_info.load(folder, net=True)
    except (scenario_info.InputError, cpp_tool.ToolError) as e:
        raise InputError(str(e))


# --- the SUMO run ------------------------------------------------------------

def departs(sc, depart=None):
    """{av id: SUMO depart time [s]}: each AV's as the stack hands it to SUMO (the
    run's start time + its depart), or `depart` for all."""
    return {av['id']: (sc['start_time'] + av['depart'] if depart is None else depart) for av in sc['avs']}


def write_additional(path, sc, depart, tls_ids, tls_out):
    """The baseline vehicles (DEFAULT_VEHTYPE + Krauss), each departing at depart[av id]
    (SUMO time), and one SaveTLSStates per light."""
    with open(path, 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<!-- sumo_baseline.py: SUMO\'s driver on the AVs\' routes -->\n')
        f.write('<additional>\n')
        # Krauss (SUMO's default model), speedFactor 1 (speedDev 0) and a colour only: every other
        # attribute is SUMO's default, i.e. DEFAULT_VEHTYPE's (passenger car, 5 m,
        # accel 2.6, decel 4.5, sigma 0.5). speedFactor 1: it wants the limit, as the
        # AV does (SUMO draws a factor per vehicle otherwise: 1.43 was seen, 71 km/h
        # in a 50 zone, which is no baseline for a car that keeps the limit).
        f.write('    <vType id=%s carFollowModel="Krauss" speedFactor="1" speedDev="0" color="0,0,255"/>\n' % quoteattr(VTYPE))
        for av in sorted(sc['avs'], key=lambda a: depart[a['id']]):  # by depart time, as SUMO wants them
            vid = PREFIX + av['id']
            f.write('    <route id=%s edges=%s/>\n' % (quoteattr('route_' + vid), quoteattr(' '.join(av['route']))))
            arrival = 'max' if av['arrival_pos'] == -1 else repr(av['arrival_pos'])
            pos = av['depart_pos'] if isinstance(av['depart_pos'], str) else repr(av['depart_pos'])  # free / base
            f.write('    <vehicle id=%s type=%s route=%s depart="%r" departLane="%d" departPos="%s" departSpeed="%r"'
                    ' arrivalPos="%s"/>\n' % (quoteattr(vid), quoteattr(VTYPE), quoteattr('route_' + vid),
                                              depart[av['id']], av['depart_lane'], pos,
                                              av['depart_speed'], arrival))
        for tl in tls_ids:
            f.write('    <timedEvent type="SaveTLSStates" source=%s dest=%s/>\n' % (quoteattr(tl), quoteattr(tls_out)))
        f.write('</additional>\n')


def tls_ids(links, additional_files):
    """The net's tlLogic ids, then those only the cfg's additional files name."""
    ids = list(links.tls)
    for p in additional_files:
        try:
            for _, el in ET.iterparse(p, events=('end',)):
                if el.tag == 'tlLogic' and el.get('id') not in ids:
                    ids.append(el.get('id'))
                el.clear()
        except ET.ParseError as e:
            raise InputError('%s: not a readable XML file (%s)' % (p, e))
    return ids


def run_sumo(sc, seed, out, depart, binary='sumo'):
    """Runs SUMO; returns the network's links and the paths of its outputs.
    @raises SumoError, InputError."""
    links = red_violations.load_links(sc['net_file'])
    lights = tls_ids(links, sc['additional_files'])
    paths = {k: os.path.join(out, 'baseline_%s' % k) for k in
             ('fcd.xml', 'tls_states.xml', 'tripinfo.xml', 'sumo.log')}
    paths['add'] = os.path.join(out, 'baseline.add.xml')
    write_additional(paths['add'], sc, depart, lights, paths['tls_states.xml'])
    # What the scenario's own files write (tripinfo, logs, detectors) goes into out/baseline
    # (sumo_outputs: the stack's rule), the additional files that name outputs rewritten there.
    try:
        files = sumo_outputs.run_files(sc['sumo_config'], os.path.join(out, 'baseline'),
                                       own=['fcd-output', 'tripinfo-output'])
    except sumo_outputs.ToolError as e:
        raise InputError(str(e))
    binary = sumo_outputs.sumo_binary(binary)
    cmd = [binary, '-c', sc['sumo_config'], '--seed', str(seed), '--step-length', repr(sc['step_length']),
           '--end', repr(sc['start_time'] + sc['duration']), '--no-step-log', 'true'] + files['args'] + [
           # The cfg's own additional files stay: the command line would override them.
           '--additional-files', ','.join(files['additional_files'] + [paths['add']]),
           '--fcd-output', paths['fcd.xml'], '--fcd-output.acceleration', 'true',
           # from the warm-up's end, as the stack's fcd.xml
           '--device.fcd.begin', repr(sc['begin'] + sc['warmup']),
           '--tripinfo-output', paths['tripinfo.xml'],
           # As the stack's SumoSession starts SUMO: collisions are reported, not resolved.
           '--collision.action', 'warn', '--collision.check-junctions', 'true']
    env = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    try:
        with open(paths['sumo.log'], 'w') as log:
            log.write(' '.join(cmd) + '\n')
            log.flush()
            rc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=out).returncode
    except OSError as e:
        raise SumoError('cannot start %s: %s' % (binary, e))
    if rc != 0:
        with open(paths['sumo.log']) as f:
            tail = ''.join(f.readlines()[-10:])
        raise SumoError('%s exited with %d; the end of %s:\n%s' % (binary, rc, paths['sumo.log'], tail))
    if not lights:  # nothing to save: an empty output, as the bridge writes one
        with open(paths['tls_states.xml'], 'w') as f:
            f.write('<tlsStates/>\n')
    return links, paths


def stops(speeds):
    """Stops as kpi.cpp counts them: below STOP_SPEED after having been above MOVE_SPEED."""
    n, moving = 0, False
    for v in speeds:
        if v > MOVE_SPEED:
            moving = True
        if moving and v < STOP_SPEED:
            n += 1
            moving = False
    return n


def vehicle_samples(fcd, ids):
    """{id: [(t, speed, acceleration or None)]} of the given vehicles in an fcd-output."""
    out = {i: [] for i in ids}
    for _, t, vehs in red_violations.iter_fcd(fcd):
        for v in vehs:
            if v.get('id') in out:
                a = v.get('acceleration')
                out[v['id']].append((t, float(v['speed']), float(a) if a is not None else None))
    return out


def max_abs_accel(samples):
    """max |a| [m/s^2]: fcd's acceleration, else dv/dt between samples."""
    if all(a is not None for _, _, a in samples):
        return max((abs(a) for _, _, a in samples), default=0.0)
    return max((abs(v1 - v0) / (t1 - t0) for (t0, v0, _), (t1, v1, _) in zip(samples, samples[1:]) if t1 > t0),
               default=0.0)


def evaluate(sc, seed, depart, links, paths):
    """baseline.json's content from SUMO's outputs."""
    ids = [PREFIX + av['id'] for av in sc['avs']]
    trips = {}
    for el in ET.parse(paths['tripinfo.xml']).getroot().iter('tripinfo'):
        if el.get('id') in ids:
            trips[el.get('id')] = el
    samples = vehicle_samples(paths['fcd.xml'], ids)
    red = red_violations.count_violations(links, paths['fcd.xml'], paths['tls_states.xml'], ids)
    warnings = list(red['warnings'])
    vehicles = {}
    for av, vid in zip(sc['avs'], ids):
        s = samples[vid]
        trip = trips.get(vid)
        v = {'vehicle': vid,
             'travel_time': float(trip.get('duration')) if trip is not None else None,
             'arrived': trip is not None,
             'stops': stops([sp for _, sp, _ in s]),
             'red_violations': red['count_per_vehicle'].get(vid, 0),
             'red_violation_times': [x['time'] for x in red['violations'] if x['vehicle'] == vid],
             'max_long_accel': max_abs_accel(s) if s else None,
             'depart': float(trip.get('depart')) if trip is not None else (s[0][0] if s else None),
             'speed_factor': float(trip.get('speedFactor')) if trip is not None else None}
        if not s:
            warnings.append('%s was never inserted (its depart position blocked?)' % vid)
        elif trip is not None and float(trip.get('departDelay', 0.0)) > 0.5 * sc['step_length']:
            warnings.append('%s was inserted %s s late: its travel time starts then' % (vid, trip.get('departDelay')))
        vehicles[av['id']] = v
    return {'scenario': sc['name'], 'seed': seed, 'depart': depart, 'step_length': sc['step_length'],
            'duration': sc['duration'], 'vehicles': vehicles, 'warnings': warnings}


def write_json_atomically(path, data):
    """Writes `data` to a temporary file next to `path`, then renames it over
    `path`: a reader sees the old or the new file, never half of one. The
    mode is that of the file replaced (or the umask's default)."""
    d = os.path.dirname(os.path.abspath(path))
    if os.path.exists(path):
        mode = os.stat(path).st_mode & 0o7777
    else:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    fd, tmp = tempfile.mkstemp(prefix='.' + os.path.basename(path) + '.', dir=d)
    try:
        os.chmod(tmp, mode)
        with os.fdopen(fd, 'w') as f:
            json.dump(data, f, indent=2)
            f.write('\n')
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read_kpi(path):
    """An existing kpi.json as a dict. @raises InputError."""
    try:
        with open(path) as f:
            kpi = json.load(f)
    except OSError as e:
        raise InputError('%s: cannot read: %s' % (path, e.strerror))
    except ValueError as e:
        raise InputError('%s: not JSON: %s' % (path, e))
    if not isinstance(kpi, dict):
        raise InputError('%s: not a JSON object' % path)
    return kpi


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('scenario', help='scenario folder (with scenario.yaml)')
    ap.add_argument('--seed', type=int, help="SUMO --seed (default: the scenario's)")
    ap.add_argument('--out', help='output folder (default: that of --merge-into)')
    ap.add_argument('--depart', type=float,
                    help="every baseline vehicle's depart time [s, SUMO time] (default: each AV's as the stack "
                         "hands it to SUMO: the .sumocfg's begin + warmup + two steps + the AV's depart)")
    ap.add_argument('--merge-into', metavar='KPI_JSON',
                    help='add/replace the top-level "baseline" block of this kpi.json (written atomically)')
    ap.add_argument('--sumo', default='sumo',
                    help="SUMO binary (default: sumo, from $SUMO_HOME/bin when there, as the stack's)")
    a = ap.parse_args(argv)
    if a.out is None and a.merge_into is None:
        ap.error('give --out DIR (or --merge-into KPI_JSON, whose folder is then used)')
    try:
        sc = load_scenario(a.scenario)
        kpi = read_kpi(a.merge_into) if a.merge_into else None  # checked before the run
        seed = sc['seed'] if a.seed is None else a.seed
        end = sc['start_time'] + sc['duration']
        if a.depart is not None and not (math.isfinite(a.depart) and sc['begin'] <= a.depart < end):
            raise InputError('--depart %g is outside the run [%g, %g)' % (a.depart, sc['begin'], end))
        depart = departs(sc, a.depart)
        out = os.path.abspath(a.out if a.out is not None else os.path.dirname(os.path.abspath(a.merge_into)))
        os.makedirs(out, exist_ok=True)
        if os.path.exists(os.path.join(out, 'baseline.json')):
            os.remove(os.path.join(out, 'baseline.json'))  # a failed run must not leave an old result
        links, paths = run_sumo(sc, seed, out, depart, a.sumo)
        result = evaluate(sc, seed, depart, links, paths)
    except (InputError, red_violations.InputError) as e:
        print('sumo_baseline: %s' % e, file=sys.stderr)
        return 2
    except (SumoError, OSError, ET.ParseError) as e:
        print('sumo_baseline: %s' % e, file=sys.stderr)
        return 1
    write_json_atomically(os.path.join(out, 'baseline.json'), result)
    if kpi is not None:
        kpi = read_kpi(a.merge_into)  # again: keep what was written meanwhile
        kpi['baseline'] = result
        write_json_atomically(a.merge_into, kpi)
    for w in result['warnings']:
        print('sumo_baseline: warning: %s' % w, file=sys.stderr)
    print(json.dumps(result, indent=2))
    return 0


if __name__ == '__main__':
    sys.exit(main())
