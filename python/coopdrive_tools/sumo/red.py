"""Counts red-light violations from SUMO's own records, independently of the
stack: a .net.xml, an fcd-output (fcd.xml) and a SaveTLSStates output
(tls_states.xml).

A vehicle violates when its front (fcd `pos` is the front bumper along `lane`)
leaves a non-internal lane ending at a signalised connection - into the
connection's internal (via) lane or, in one step, directly onto a later lane -
while that connection's tls link is red ('r', 'R', or red-amber 'u'). Amber
('y', 'Y'), green ('G', 'g'), stop sign ('s') and off ('o', 'O') are not. The
state is the one in force at the time of the first sample past the line: the
last tlsState entry of that light with time <= t (SUMO writes one per change).

Transitions that cannot be judged (a gap in the vehicle's samples, e.g. a
teleport; a jump further than its speed allows; a heading that contradicts the
lane, as TraCI moveToXY can produce; a light without a known state) are not
counted and are reported as warnings instead: nothing is dropped silently.

Usage: red_violations.py NET FCD TLS [--vehicles id1,id2] [--json]
Exit 0 on success (whatever the count), 2 on bad input.
Importable: load_links(net), count_violations(net, fcd, tls, vehicles=None)."""
import argparse
import bisect
import gzip
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

RED = frozenset('rRu')    # 'u' (red-amber) still means stop
HEADING_TOLERANCE = 60.0  # [deg] a vehicle heading further off its lane's end is not on it
JUMP_FACTOR = 1.5         # a step may cover up to this times max(speed) * dt ...
JUMP_MARGIN = 3.0         # [m] ... plus this (moveToXY jitter, rounding)


class InputError(ValueError):
    """Bad or inconsistent input files; the text names the file."""


class Link:
    """One connection from a lane: via internal lanes (`chain`) to `to_lane`,
    controlled by `tl`/`link_index` (tl None: not signalised)."""

    def __init__(self, from_lane, to_lane, via, tl, link_index):
        self.from_lane = from_lane
        self.to_lane = to_lane
        self.via = via
        self.tl = tl
        self.link_index = link_index
        self.chain = []  # internal lanes in driving order, filled by load_links

    def __repr__(self):
        return 'Link(%s -> %s via %s, %s:%s)' % (self.from_lane, self.to_lane, self.via, self.tl, self.link_index)


class NetLinks:
    """What the counter needs from a network: lanes and their connections."""

    def __init__(self, path):
        self.path = path
        self.lanes = {}          # lane id -> {'edge', 'length', 'heading' (deg, SUMO angle at its end)}
        self.by_from_lane = {}   # non-internal lane id -> [Link]
        self.internal_owner = {} # internal lane id -> Link whose chain holds it
        self.tls = []            # tlLogic ids (unique, in file order)

    def edge(self, lane):
        return self.lanes[lane]['edge']

    def signalised(self, lane):
        return any(k.tl is not None for k in self.by_from_lane.get(lane, ()))


def _open(path):
    """A file object for an XML file, gzip-compressed or not; InputError if missing."""
    if not os.path.isfile(path):
        raise InputError('%s: no such file' % path)
    return gzip.open(path, 'rb') if path.endswith('.gz') else open(path, 'rb')


def _sumo_angle(shape):
    """SUMO's angle (deg, 0 = north, clockwise) of a shape's last segment; None if degenerate."""
    pts = [tuple(float(c) for c in p.split(',')[:2]) for p in shape.split()]
    for (x0, y0), (x1, y1) in zip(reversed(pts[:-1]), reversed(pts[1:])):
        if math.hypot(x1 - x0, y1 - y0) > 1e-6:
            return math.degrees(math.atan2(x1 - x0, y1 - y0)) % 360.0
    return None


def load_links(net):
    """Reads a .net.xml: lanes (edge, length, heading), connections with their
    internal-lane chains and tls link, tlLogic ids. Returns a NetLinks.
    @raises InputError for a missing/unparsable file or a broken connection."""
    nl = NetLinks(net)
    lane_conn = {}  # internal lane -> the internal lane after it (connections between internal lanes)
    links = []
    try:
        with _open(net) as f:
            for _, el in ET.iterparse(f, events=('end',)):
                if el.tag == 'edge':  # its lanes are read with it (they need its id)
                    for ln in el.findall('lane'):
                        nl.lanes[ln.get('id')] = {'edge': el.get('id'), 'length': float(ln.get('length')),
                                                  'heading': _sumo_angle(ln.get('shape', ''))}
                    el.clear()
                elif el.tag == 'connection':
                    fe, te = el.get('from'), el.get('to')
                    fl, tl_ = el.get('fromLane'), el.get('toLane')
                    if None in (fe, te, fl, tl_):
                        raise InputError('%s: <connection> without from/to/fromLane/toLane' % net)
                    from_lane, to_lane, via = '%s_%s' % (fe, fl), '%s_%s' % (te, tl_), el.get('via')
                    if from_lane.startswith(':'):
                        if via:
                            lane_conn[from_lane] = via
                    else:
                        tl = el.get('tl')
                        idx = el.get('linkIndex')
                        if tl is not None and idx is None:
                            raise InputError('%s: connection %s -> %s has tl="%s" but no linkIndex'
                                             % (net, from_lane, to_lane, tl))
                        links.append(Link(from_lane, to_lane, via, tl, int(idx) if tl is not None else None))
                    el.clear()
                elif el.tag == 'tlLogic':
                    if el.get('id') not in nl.tls:
                        nl.tls.append(el.get('id'))
                    el.clear()
    except ET.ParseError as e:
        raise InputError('%s: not a readable XML file (%s)' % (net, e))
    if not nl.lanes:
        raise InputError('%s: no <edge>/<lane> elements: not a SUMO network' % net)
    for k in links:
        lane = k.via
        while lane and lane not in k.chain:  # a chain of internal lanes (split left turns, ...)
            k.chain.append(lane)
            nl.internal_owner.setdefault(lane, k)
            lane = lane_conn.get(lane)
        for lane in (k.from_lane, k.to_lane) + tuple(k.chain):
            if lane not in nl.lanes:
                raise InputError('%s: connection %s -> %s names unknown lane %s' % (net, k.from_lane, k.to_lane, lane))
        nl.by_from_lane.setdefault(k.from_lane, []).append(k)
    return nl


def load_tls(tls):
    """Reads a SaveTLSStates output: {tl id: ([times], [states])}, sorted by time."""
    out = {}
    try:
        with _open(tls) as f:
            for _, el in ET.iterparse(f, events=('end',)):
                if el.tag == 'tlsState':
                    try:
                        t, tid, state = float(el.get('time')), el.get('id'), el.get('state')
                    except (TypeError, ValueError):
                        raise InputError('%s: <tlsState> without a numeric time' % tls)
                    if tid is None or state is None:
                        raise InputError('%s: <tlsState time="%s"> without id or state' % (tls, t))
                    out.setdefault(tid, []).append((t, state))
                    el.clear()
    except ET.ParseError as e:
        raise InputError('%s: not a readable XML file (%s)' % (tls, e))
    return {tid: ([t for t, _ in v], [s for _, s in v]) for tid, v in
            ((tid, sorted(v, key=lambda e: e[0])) for tid, v in out.items())}


def state_at(tls_states, tl, t):
    """The state string of `tl` in force at time t (last entry with time <= t), or None."""
    if tl not in tls_states:
        return None
    times, states = tls_states[tl]
    i = bisect.bisect_right(times, t + 1e-9) - 1
    return states[i] if i >= 0 else None


def iter_fcd(fcd):
    """Yields (timestep index, time, [vehicle attribute dicts]) of an fcd-output."""
    try:
        with _open(fcd) as f:
            i = 0
            for _, el in ET.iterparse(f, events=('end',)):
                if el.tag != 'timestep':
                    continue
                try:
                    t = float(el.get('time'))
                except (TypeError, ValueError):
                    raise InputError('%s: <timestep> without a numeric time' % fcd)
                yield i, t, [dict(v.attrib) for v in el.iter('vehicle')]
                i += 1
                el.clear()
    except ET.ParseError as e:
        raise InputError('%s: not a readable XML file (%s)' % (fcd, e))


def _match(nl, from_lane, lane):
    """The connection from `from_lane` the vehicle took to reach `lane`, and the
    length it must have driven on the connection's internal lanes before `lane`
    (a lower bound); (None, 0) if `lane` does not follow `from_lane` (a lane
    change, a moveToXY jump)."""
    links = nl.by_from_lane.get(from_lane, ())
    for k in links:  # into one of its internal lanes
        if lane in k.chain:
            i = k.chain.index(lane)
            return k, sum(nl.lanes[c]['length'] for c in k.chain[:i])
    # Past them in one step, onto the to-lane (or another lane of the to-edge):
    # their length is not counted, SUMO without internal links jumps them.
    for k in links:
        if lane == k.to_lane:
            return k, 0.0
    for k in links:
        if not lane.startswith(':') and nl.edge(lane) == nl.edge(k.to_lane):
            return k, 0.0
    if lane.startswith(':') and lane in nl.internal_owner:
        # Another lane's internal lane (mapped there by moveToXY, or a lane change
        # while entering): the connection whose internal lane it is, if it leaves
        # from the same edge.
        k = nl.internal_owner[lane]
        if nl.edge(k.from_lane) == nl.edge(from_lane):
            i = k.chain.index(lane)
            return k, sum(nl.lanes[c]['length'] for c in k.chain[:i])
    return None, 0.0


def _angle_diff(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _num(v, what, veh, t, fcd):
    try:
        return float(v)
    except (TypeError, ValueError):
        raise InputError('%s: vehicle %s at t=%g has no numeric %s' % (fcd, veh, t, what))


def count_violations(net, fcd, tls, vehicles=None):
    """Red-light violations of `vehicles` (ids; None = all) in an fcd-output.
    `net` is a .net.xml path or a NetLinks from load_links. Returns
    {"violations": [{"vehicle", "time", "tl", "link_index", "state", "from_lane"}],
     "count_per_vehicle": {id: n}, "total": n, "warnings": [text],
     "crossings": [every judged stop-line crossing: {"vehicle", "time", "tl", "link_index", "state"}]}.
    @raises InputError for missing/unreadable files, an fcd without lane/pos, or
            lanes the network does not have (the wrong net file)."""
    nl = net if isinstance(net, NetLinks) else load_links(net)
    states = load_tls(tls)
    wanted = set(vehicles) if vehicles is not None else None
    violations, warnings, crossings = [], [], []
    seen = set()
    last = {}     # vehicle -> (timestep index, time, lane, pos, speed, angle) of its last on-lane sample
    crossed = {}  # vehicle -> edge of the stop line last crossed, until it is on another normal edge
    for i, t, vehs in iter_fcd(fcd):
        for v in vehs:
            vid = v.get('id')
            if wanted is not None and vid not in wanted:
                continue
            seen.add(vid)
            if 'lane' not in v or 'pos' not in v:
                raise InputError('%s: vehicle %s at t=%g has no lane/pos attribute (fcd-output.attributes?)'
                                 % (fcd, vid, t))
            lane = v['lane']
            if not lane:
                continue  # off-road (moveToXY): the next on-lane sample is judged as after a gap
            if lane not in nl.lanes:
                raise InputError('%s: lane %s of vehicle %s at t=%g is not in %s (the wrong network?)'
                                 % (fcd, lane, vid, t, nl.path))
            pos = _num(v['pos'], 'pos', vid, t, fcd)
            speed = _num(v.get('speed', 0.0), 'speed', vid, t, fcd)
            prev = last.get(vid)
            last[vid] = (i, t, lane, pos, speed, v.get('angle'))
            if not lane.startswith(':') and crossed.get(vid) not in (None, nl.edge(lane)):
                crossed.pop(vid)  # past the junction: the next stop line is a new one
            if prev is None or prev[2] == lane or prev[2].startswith(':') or not nl.signalised(prev[2]):
                continue
            pi, pt, plane, ppos, pspeed, pangle = prev
            link, via_len = _match(nl, plane, lane)
            if link is None:
                if not lane.startswith(':') and nl.edge(lane) == nl.edge(plane):
                    continue  # a lane change
                warnings.append('%s: %s -> %s at t=%g does not follow a connection of %s: not judged'
                                % (vid, plane, lane, t, plane))
                continue
            if link.tl is None:
                continue
            where = '%s crossing %s (%s link %d) at t=%g' % (vid, plane, link.tl, link.link_index, t)
            if pi != i - 1:
                warnings.append('%s: after a gap in its samples since t=%g (teleport?): not judged' % (where, pt))
                continue
            if pangle is not None and nl.lanes[plane]['heading'] is not None:
                d = _angle_diff(float(pangle), nl.lanes[plane]['heading'])
                if d > HEADING_TOLERANCE:
                    warnings.append('%s: heading %.0f deg off %s at t=%g, not on it: not judged'
                                    % (where, d, plane, pt))
                    continue
            driven = (nl.lanes[plane]['length'] - ppos) + via_len + pos
            allowed = JUMP_FACTOR * max(pspeed, speed) * (t - pt) + JUMP_MARGIN
            if driven > allowed:
                warnings.append('%s: %.1f m in %.2f s at <= %.1f m/s is no drive: not judged'
                                % (where, driven, t - pt, max(pspeed, speed)))
                continue
            if crossed.get(vid) == nl.edge(plane):
                continue  # back on the ingress lane and out again (moveToXY): the same crossing
            crossed[vid] = nl.edge(plane)
            state = state_at(states, link.tl, t)
            if state is None:
                warnings.append('%s: %s has no state at that time in %s: not judged' % (where, link.tl, tls))
                continue
            if link.link_index >= len(state):
                warnings.append('%s: state "%s" of %s has no link %d: not judged'
                                % (where, state, link.tl, link.link_index))
                continue
            c = state[link.link_index]
            crossings.append({'vehicle': vid, 'time': t, 'tl': link.tl, 'link_index': link.link_index, 'state': c})
            if c in RED:
                violations.append({'vehicle': vid, 'time': t, 'tl': link.tl, 'link_index': link.link_index,
                                   'state': c, 'from_lane': plane})
    counts = {vid: 0 for vid in sorted(seen | (wanted or set()))}
    for x in violations:
        counts[x['vehicle']] += 1
    for vid in sorted((wanted or set()) - seen):
        warnings.append('%s: not in %s' % (vid, fcd))
    return {'violations': violations, 'count_per_vehicle': counts, 'total': len(violations), 'warnings': warnings,
            'crossings': crossings}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='A violation is reported with the time of the first sample past the line.')
    ap.add_argument('net', help='SUMO .net.xml')
    ap.add_argument('fcd', help='fcd-output file (fcd.xml; .gz accepted)')
    ap.add_argument('tls', help='SaveTLSStates output (tls_states.xml)')
    ap.add_argument('--vehicles', help='comma-separated vehicle ids (default: all)')
    ap.add_argument('--json', action='store_true', help='print the result as JSON')
    a = ap.parse_args(argv)
    vehicles = None
    if a.vehicles is not None:
        vehicles = [x.strip() for x in a.vehicles.split(',') if x.strip()]
        if not vehicles:
            ap.error('--vehicles names no vehicle')
    try:
        r = count_violations(a.net, a.fcd, a.tls, vehicles)
    except InputError as e:
        print('red_violations: %s' % e, file=sys.stderr)
        return 2
    for w in r['warnings']:
        print('red_violations: warning: %s' % w, file=sys.stderr)
    if a.json:
        print(json.dumps(r, indent=2))
        return 0
    for x in r['violations']:
        print('%s passed red at t=%.2f s: %s link %d state %s from %s'
              % (x['vehicle'], x['time'], x['tl'], x['link_index'], x['state'], x['from_lane']))
    print('%d red-light violation(s) by %d vehicle(s) of %d'
          % (r['total'], sum(1 for n in r['count_per_vehicle'].values() if n), len(r['count_per_vehicle'])))
    return 0


if __name__ == '__main__':
    sys.exit(main())
