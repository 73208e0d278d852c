#!/usr/bin/env python3
"""SUMO's own driver as the baseline of a coopdrive scenario: runs the
scenario's SUMO configuration headless with, for each AV of scenario.yaml, an
extra vehicle baseline_<av> of SUMO's default car (Krauss, DEFAULT_VEHTYPE
attributes) on the AV's route, inserted as the stack inserts the AV (the first
step, same lane, position and speed; src/sumo/sumo_session.cpp addEgo), next
to the configuration's own background traffic. Writes into --out:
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

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import red_violations  # noqa: E402
import sumo_outputs  # noqa: E402

STOP_SPEED = 0.1    # [m/s] below it a moving car has stopped (kpi.cpp kStopSpeed)
MOVE_SPEED = 0.5    # [m/s] above it it moves again (kpi.cpp kMoveSpeed)
VTYPE = 'baseline_krauss'
PREFIX = 'baseline_'


class InputError(ValueError):
    """Bad input; the text names the file and, for scenario.yaml, the key."""


class SumoError(RuntimeError):
    """SUMO did not run the scenario to its end."""


# --- scenario.yaml (as src/map/scenario.cpp loadScenario reads it) -----------

def _require(node, key, ctx, file, kind):
    """node[key] converted to `kind` ('str', 'float', 'int', 'str_list');
    InputError naming file and key if it is missing, null or of the wrong type."""
    if not isinstance(node, dict):
        raise InputError("%s: '%s' is not a mapping (looking for '%s')" % (file, ctx or '<top level>', key))
    name = '%s.%s' % (ctx, key) if ctx else key
    if key not in node or node[key] is None:
        raise InputError("%s: missing key '%s'" % (file, name))
    v = node[key]
    ok = {'str': isinstance(v, (str, int, float)) and not isinstance(v, bool),
          'float': isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v),
          'int': isinstance(v, int) and not isinstance(v, bool),
          'str_list': isinstance(v, list) and all(isinstance(e, str) for e in v)}[kind]
    if not ok:
        want = {'str': 'a string', 'float': 'a finite number', 'int': 'an integer',
                'str_list': 'a list of strings'}[kind]
        raise InputError("%s: key '%s' has the wrong type (%r, expected %s)" % (file, name, v, want))
    return {'str': str, 'float': float, 'int': int, 'str_list': list}[kind](v)


def _file_list(value):
    """A SUMO file-list option value: comma (or blank) separated."""
    return [p for p in value.replace(',', ' ').split() if p]


def load_scenario(folder):
    """Reads <folder>/scenario.yaml and the .sumocfg it names. Returns a dict
    (name, folder, sumo_config, net_file, route_files, additional_files, begin,
    step_length, seed, duration, avs [{id, route, depart_lane, depart_pos,
    depart_speed, arrival_pos}]) with absolute paths. @raises InputError."""
    folder = os.path.abspath(folder)
    file = os.path.join(folder, 'scenario.yaml')
    if not os.path.isfile(file):
        raise InputError("no scenario.yaml in '%s'" % folder)
    try:
        with open(file) as f:
            root = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise InputError('%s: cannot read: %s' % (file, e))
    sc = {'folder': folder, 'file': file}
    sc['name'] = _require(root, 'name', '', file, 'str')
    sc['step_length'] = _require(root, 'step_length', '', file, 'float')
    sc['seed'] = _require(root, 'seed', '', file, 'int')
    sc['duration'] = _require(root, 'duration', '', file, 'float')
    if not sc['step_length'] > 0:
        raise InputError('%s: step_length must be > 0' % file)
    if not sc['duration'] > 0:
        raise InputError('%s: duration must be > 0' % file)
    cfg = _require(root, 'sumo_config', '', file, 'str')
    sc['sumo_config'] = os.path.normpath(os.path.join(folder, cfg))
    if not os.path.isfile(sc['sumo_config']):
        raise InputError("%s: sumo_config '%s' does not exist" % (file, cfg))
    try:
        doc = ET.parse(sc['sumo_config']).getroot()
    except ET.ParseError as e:
        raise InputError("cannot parse '%s': %s" % (sc['sumo_config'], e))
    cfg_dir = os.path.dirname(sc['sumo_config'])

    def option(name):
        el = doc.find('.//' + name)
        return el.get('value') if el is not None else None

    net = option('net-file')
    if not net:
        raise InputError("'%s' names no net-file" % sc['sumo_config'])
    sc['net_file'] = os.path.normpath(os.path.join(cfg_dir, net))
    if not os.path.isfile(sc['net_file']):
        raise InputError("net-file '%s' does not exist" % sc['net_file'])
    sc['route_files'] = [os.path.normpath(os.path.join(cfg_dir, p)) for p in _file_list(option('route-files') or '')]
    sc['additional_files'] = [os.path.normpath(os.path.join(cfg_dir, p))
                              for p in _file_list(option('additional-files') or '')]
    for p in sc['additional_files']:
        if not os.path.isfile(p):
            raise InputError("additional file '%s' of '%s' does not exist" % (p, sc['sumo_config']))
    try:
        sc['begin'] = float(option('begin') or 0.0)
    except ValueError:
        raise InputError("'%s': begin is not a number" % sc['sumo_config'])
    avs = root.get('avs')  # root is a mapping: _require checked it
    if avs is None:
        raise InputError("%s: missing key 'avs'" % file)
    if not isinstance(avs, list) or not avs:
        raise InputError('%s: avs must be a non-empty list' % file)
    sc['avs'] = []
    ids = set()
    for i, node in enumerate(avs):
        ctx = 'avs[%d]' % i
        av = {'id': _require(node, 'id', ctx, file, 'str'),
              'route': _require(node, 'route', ctx, file, 'str_list'),
              'depart_lane': _require(node, 'depart_lane', ctx, file, 'int'),
              'depart_pos': _require(node, 'depart_pos', ctx, file, 'float'),
              'depart_speed': _require(node, 'depart_speed', ctx, file, 'float'),
              'arrival_pos': _require(node, 'arrival_pos', ctx, file, 'float')}
        if not av['route']:
            raise InputError('%s: %s.route is empty' % (file, ctx))
        if av['id'] in ids:
            raise InputError("%s: %s.id '%s' twice" % (file, ctx, av['id']))
        if not av['depart_speed'] >= 0:
            raise InputError('%s: %s.depart_speed must be >= 0' % (file, ctx))
        if av['arrival_pos'] < 0 and av['arrival_pos'] != -1:
            raise InputError('%s: %s.arrival_pos must be >= 0 or -1 (the end of the route)' % (file, ctx))
        ids.add(av['id'])
        sc['avs'].append(av)
    return sc


# --- the SUMO run ------------------------------------------------------------

def write_additional(path, sc, depart, tls_ids, tls_out):
    """The baseline vehicles (DEFAULT_VEHTYPE + Krauss) and one SaveTLSStates per light."""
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
        for av in sc['avs']:
            vid = PREFIX + av['id']
            f.write('    <route id=%s edges=%s/>\n' % (quoteattr('route_' + vid), quoteattr(' '.join(av['route']))))
            arrival = 'max' if av['arrival_pos'] == -1 else repr(av['arrival_pos'])
            f.write('    <vehicle id=%s type=%s route=%s depart="%s" departLane="%d" departPos="%r" departSpeed="%r"'
                    ' arrivalPos="%s"/>\n' % (quoteattr(vid), quoteattr(VTYPE), quoteattr('route_' + vid),
                                              repr(depart), av['depart_lane'], av['depart_pos'],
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
    cmd = [binary, '-c', sc['sumo_config'], '--seed', str(seed), '--step-length', repr(sc['step_length']),
           '--end', repr(sc['duration']), '--no-step-log', 'true'] + files['args'] + [
           # The cfg's own additional files stay: the command line would override them.
           '--additional-files', ','.join(files['additional_files'] + [paths['add']]),
           '--fcd-output', paths['fcd.xml'], '--fcd-output.acceleration', 'true',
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
                    help="the baseline vehicles' depart time [s] (default: the .sumocfg's begin, 0 unless set: "
                         'the stack inserts its AVs at the first step)')
    ap.add_argument('--merge-into', metavar='KPI_JSON',
                    help='add/replace the top-level "baseline" block of this kpi.json (written atomically)')
    ap.add_argument('--sumo', default='sumo', help='SUMO binary (default: sumo)')
    a = ap.parse_args(argv)
    if a.out is None and a.merge_into is None:
        ap.error('give --out DIR (or --merge-into KPI_JSON, whose folder is then used)')
    try:
        sc = load_scenario(a.scenario)
        kpi = read_kpi(a.merge_into) if a.merge_into else None  # checked before the run
        seed = sc['seed'] if a.seed is None else a.seed
        depart = sc['begin'] if a.depart is None else a.depart
        if not (math.isfinite(depart) and sc['begin'] <= depart < sc['begin'] + sc['duration']):
            raise InputError('--depart %g is outside the run [%g, %g)'
                             % (depart, sc['begin'], sc['begin'] + sc['duration']))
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
