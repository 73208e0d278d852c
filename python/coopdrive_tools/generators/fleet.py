"""Writes an N-AV scenario on the Bologna network (maps/bologna_acosta: the
Andrea Costa area with its real morning-peak demand and signal programs) for
runs with many AVs in one SUMO (docs/scenarios.md "Many AVs").

  coopdrive make-scenario fleet --avs N --out <folder> [--name NAME] [--duration S] [--warmup S] [--seed K]
                         [--min-length M] [--max-length M] [--depart-speed V] [--lanes-apart]

The AVs' routes are routes of the background demand (acosta.rou.xml), each
driven once, that
  - are between --min-length and --max-length long from the depart position,
  - a passenger car may drive on every lane of (no bus lane),
  - need no lane change: from the depart lane on, every connection to the next
    edge leaves from the lane the car is on, as map::HdMap::route picks it
    (the AV's reference path follows the lanes; a change over a whole edge in
    dense traffic is not what a fleet run is about),
  - do not end at a traffic light (an AV that waits at the last stop line of its
    route has not arrived),
  - start on distinct first edges (with --lanes-apart: distinct first lanes)
    where no demand vehicle is inserted (SUMO
    inserts an edge's vehicles in turn: a bus waiting to go in at an edge's
    start keeps an AV there from being inserted at t = 0; no two AVs insert at
    one place; the first
    edge at least --depart-room metres long from the depart position to its
    end, so an AV can stop before a first red).
The most used routes of the demand come first (the AVs meet its traffic), the
order among equals is shuffled by --seed. The folder gets scenario.yaml and a
.sumocfg that names the Bologna files by relative path (keep the folder next
to or below the repository's maps/ or pass an absolute --out: the path is
written relative to --out). Exit code 0, or 2 naming why (fewer such routes
than N, bad arguments)."""
import argparse
import collections
import os
import random
import sys
import xml.etree.ElementTree as ET

from coopdrive_tools import path

BOLOGNA = path('maps', 'bologna_acosta')
NET = 'acosta_buslanes.net.xml'
ROUTES = ['acosta.rou.xml', 'acosta_busses.rou.xml']
ADDITIONAL = ['acosta_vtypes.add.xml', 'acosta_detectors.add.xml', 'acosta_bus_stops.add.xml', 'acosta_tls.add.xml']
MAX_AVS = 60  # the routes with distinct first edges run out at about that on Bologna


class InputError(Exception):
    pass


class Net:
    """What the choice needs of a SUMO .net.xml: lanes (length, permissions), connections."""

    def __init__(self, path):
        self.lanes = {}   # edge id -> [(length, allows passenger)] by lane index
        self.to_signal = set()  # edges that end at a traffic light
        to_node, signals = {}, set()
        self.conns = collections.defaultdict(list)  # (from, to) -> [(from_lane, to_lane)] in file order
        for ev, el in ET.iterparse(path, events=('end',)):
            if el.tag == 'edge' and el.get('function') != 'internal':
                lanes = sorted(el.findall('lane'), key=lambda l: int(l.get('index')))
                self.lanes[el.get('id')] = [(float(l.get('length')), self.passenger(l)) for l in lanes]
                to_node[el.get('id')] = el.get('to')
            elif el.tag == 'junction' and el.get('type', '').startswith('traffic_light'):
                signals.add(el.get('id'))
            elif el.tag == 'connection' and not el.get('from', '').startswith(':'):
                self.conns[(el.get('from'), el.get('to'))].append((int(el.get('fromLane')), int(el.get('toLane'))))
        self.to_signal = {e for e, n in to_node.items() if n in signals}

    @staticmethod
    def passenger(lane):
        allow, disallow = lane.get('allow'), lane.get('disallow')
        if allow is not None:
            return 'passenger' in allow.split() or allow == 'all'
        return disallow is None or 'passenger' not in disallow.split()

    def lane_walk(self, edges, depart_lane):
        """The lane index per edge as HdMap::route chooses it from `depart_lane`,
        as far as it goes without a lane change, an ambiguous choice or a lane a
        car may not use (the whole route: one index per edge)."""
        cur = depart_lane
        walk = [cur]
        for a, b in zip(edges, edges[1:]):
            cands = self.conns.get((a, b))
            if not cands:
                break
            rank = lambda c: abs(c[0] - cur) * 100 + abs(c[1] - cur)  # noqa: E731 (HdMap::route's)
            best = min(rank(c) for c in cands)
            tops = {c for c in cands if rank(c) == best}
            if len(tops) != 1:
                break  # two lanes equally good: the reference path is not certain
            from_lane, to_lane = tops.pop()
            if from_lane != cur:
                break  # a lane change
            if to_lane >= len(self.lanes[b]) or not self.lanes[b][to_lane][1]:
                break
            cur = to_lane
            walk.append(cur)
        return walk


def demand_routes(folder):
    """{edge tuple: number of vehicles} of the background demand (cars and buses)."""
    count = collections.Counter()
    for name in ROUTES:
        for ev, el in ET.iterparse(os.path.join(folder, name), events=('end',)):
            if el.tag == 'vehicle':
                r = el.find('route')
                if r is not None and r.get('edges'):
                    count[tuple(r.get('edges').split())] += 1
                el.clear()
    return count


def departure_edges(routes):
    """The edges demand vehicles are inserted on: SUMO inserts an edge's vehicles in
    turn, and one that cannot go yet (a bus at its start) keeps an AV waiting there."""
    return {edges[0] for edges in routes}


def candidates(net, routes, a):
    """[(uses, edges, depart_lane, depart_pos, length)] of the routes an AV can take:
    per demand route and start edge, the longest part of it from there that needs
    no lane change and is at most --max-length long (at least --min-length)."""
    out = {}
    for edges, uses in routes.items():
        if any(e not in net.lanes for e in edges):
            continue
        for i in range(len(edges) - 1):
            if edges[i] in a.departures:
                continue
            for lane, (first_len, ok) in enumerate(net.lanes[edges[i]]):
                if not ok or first_len < a.depart_room + a.depart_pos:
                    continue  # room to stop before the first edge's end
                walk = net.lane_walk(list(edges[i:]), lane)
                length, j = first_len - a.depart_pos, i + 1
                while j < i + len(walk) and length + net.lanes[edges[j]][walk[j - i]][0] <= a.max_length:
                    length += net.lanes[edges[j]][walk[j - i]][0]
                    j += 1
                while j - i >= 2 and edges[j - 1] in net.to_signal:  # an AV waiting at the last red never arrives
                    j -= 1
                    length -= net.lanes[edges[j]][walk[j - i]][0]
                if length < a.min_length or j - i < 2:
                    continue
                key = (edges[i], lane, tuple(edges[i:j]))
                if key not in out or out[key][0] < uses:
                    out[key] = (uses, list(edges[i:j]), lane, a.depart_pos, length, edges)
    return list(out.values())


def choose(cands, n, seed, per_route, lanes_apart=False):
    rng = random.Random(seed)
    rng.shuffle(cands)
    cands.sort(key=lambda c: (-c[0], -c[4]))  # stable: the most used first, then the longest
    chosen, firsts, per = [], set(), collections.Counter()
    for c in cands:
        first = (c[1][0], c[2]) if lanes_apart else c[1][0]  # (edge, lane): side by side on one edge
        if first in firsts or (per_route > 0 and per[c[5]] >= per_route):
            continue
        chosen.append(c)
        firsts.add(first)
        per[c[5]] += 1
        if len(chosen) == n:
            break
    return chosen


def write(a, chosen):
    os.makedirs(a.out, exist_ok=True)
    rel = os.path.relpath(BOLOGNA, os.path.abspath(a.out))
    cfg = os.path.join(a.out, 'fleet.sumocfg')
    with open(cfg, 'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<!-- Written by coopdrive make-scenario fleet: maps/bologna_acosta\'s network, demand and\n'
                '     signal programs (see its README.md, NOTICE.md, LICENSE), named by relative path. -->\n'
                '<configuration>\n    <input>\n'
                '        <net-file value="%s"/>\n' % os.path.join(rel, NET)
                + '        <route-files value="%s"/>\n' % ','.join(os.path.join(rel, r) for r in ROUTES)
                + '        <additional-files value="%s"/>\n' % ','.join(os.path.join(rel, x) for x in ADDITIONAL)
                + '    </input>\n    <gui_only>\n'
                '        <gui-settings-file value="%s"/>\n' % os.path.join(rel, 'settings.gui.xml')
                + '    </gui_only>\n</configuration>\n')
    lines = ['# %s: %d AVs on the Bologna network (maps/bologna_acosta, its real demand and signals),' % (a.name, len(chosen)),
             '# written by coopdrive make-scenario fleet --avs %d --seed %d --min-length %g --max-length %g --per-route %d'
             % (a.avs, a.seed, a.min_length, a.max_length, a.per_route),
             '# --depart-speed %g --duration %g --warmup %g. Each AV drives a route of the background demand'
             % (a.depart_speed, a.duration, a.warmup),
             '# (how many demand vehicles take it in brackets) without a lane change, all handed to SUMO at',
             '# t = 0 (after the warm-up: the morning peak is flowing) on distinct first edges.',
             'name: %s' % a.name,
             'sumo_config: fleet.sumocfg',
             'step_length: 0.1                  # [s]',
             'seed: 1',
             'warmup: %.1f                     # [s] the city alone first, at SUMO speed' % a.warmup,
             'duration: %.1f                   # [s]' % a.duration,
             'avs:']
    for i, (uses, edges, lane, pos, length, _) in enumerate(chosen):
        lines += ['  - id: av%d                       # %.0f m (%d demand vehicles)' % (i + 1, length, uses),
                  '    route: [%s]' % ', '.join('"%s"' % e for e in edges),
                  '    depart_lane: %d' % lane,
                  '    depart_pos: %.1f              # [m]' % pos,
                  '    depart_speed: %.2f            # [m/s]' % a.depart_speed,
                  '    arrival_pos: -1']
    lines += ['infrastructure:',
              '  signals: all',
              '  broadcast_rate: 10.0            # [Hz]',
              '  aglosa:',
              '    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line',
              '    min_speed: 5.0                # [m/s]; below it: no advice']
    with open(os.path.join(a.out, 'scenario.yaml'), 'w') as f:
        f.write('\n'.join(lines) + '\n')


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument('--avs', type=int, required=True, help='number of AVs, 1..%d' % MAX_AVS)
    ap.add_argument('--out', required=True, help='the scenario folder to write')
    ap.add_argument('--name', help='scenario name (default: fleet_<N>)')
    ap.add_argument('--duration', type=float, default=90.0, help='[s] simulated (default 90)')
    ap.add_argument('--seed', type=int, default=1, help='order among equally used routes (default 1)')
    ap.add_argument('--warmup', type=float, default=300.0,
                    help='[s] the city runs alone this long before the AVs enter (default 300: its morning peak flows)')
    ap.add_argument('--min-length', type=float, default=400.0, help='[m] shortest route from the depart (default 400)')
    ap.add_argument('--max-length', type=float, default=900.0, help='[m] longest route (default 900)')
    ap.add_argument('--depart-pos', type=float, default=30.0,
                    help='[m] on the first edge (default 30: clear of demand vehicles departing at its start)')
    ap.add_argument('--depart-room', type=float, default=50.0,
                    help='[m] at least this much of the first edge ahead of the depart (default 50)')
    ap.add_argument('--depart-speed', type=float, default=8.0, help='[m/s] (default 8)')
    ap.add_argument('--per-route', type=int, default=0,
                    help='at most this many AVs on parts of one demand route (0 = no limit, the default): '
                         '1 spreads the AVs over the corridors, more let them follow each other')
    ap.add_argument('--lanes-apart', action='store_true',
                    help='two AVs may start on one first edge, on different lanes (side by side at the depart '
                         'position): more AVs than first edges (Bologna: about 43 with distinct first edges)')
    a = ap.parse_args(argv)
    try:
        if not 1 <= a.avs <= MAX_AVS:
            raise InputError('--avs %d: 1..%d' % (a.avs, MAX_AVS))
        if not (0 < a.min_length <= a.max_length) or a.duration <= 0 or a.depart_speed < 0 or a.depart_pos < 0 \
                or a.warmup < 0:
            raise InputError('need 0 < --min-length <= --max-length, --duration > 0, --depart-speed >= 0, '
                             '--depart-pos >= 0, --warmup >= 0')
        a.name = a.name or 'fleet_%d' % a.avs
        net = Net(os.path.join(BOLOGNA, NET))
        routes = demand_routes(BOLOGNA)
        a.departures = departure_edges(routes)
        cands = candidates(net, routes, a)
        chosen = choose(cands, a.avs, a.seed, a.per_route, a.lanes_apart)
        if len(chosen) < a.avs:
            raise InputError('only %d routes with distinct first %s fit (%d candidates): fewer AVs, widen '
                             '--min-length / --max-length%s' % (len(chosen), 'lanes' if a.lanes_apart else 'edges',
                                                               len(cands), '' if a.lanes_apart else ', or --lanes-apart'))
        write(a, chosen)
    except (InputError, OSError, ET.ParseError) as e:
        print('make_fleet_scenario: %s' % e, file=sys.stderr)
        return 2
    print('make_fleet_scenario: %s: %d AVs, routes %s m' % (
        a.out, len(chosen), ', '.join('%.0f' % c[4] for c in chosen)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
