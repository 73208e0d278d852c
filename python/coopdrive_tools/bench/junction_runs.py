"""Closed-loop figures of the real-junction scenarios (issue #8), AV against
SUMO's own driver (the peer: the same route, depart and seed, driven by the
default Krauss car; coopdrive_tools.sumo.baseline), run side by side per seed:

    coopdrive bench junctions [--seeds 1-10] [--scenarios actuated_intersection,bologna_acosta] [--out out/junctions]

Per scenario and seed: make run's runner (coopdrive run, headless,
its own ports) writes kpi.json with the baseline block; this collects stops,
travel time, red violations (kpi and SUMO's records), collisions, solve
median / p99 / max, deadline misses, fallback and hold cycles, real-time
factor, max |a_lat|, and writes <out>/junctions.json and <out>/junctions.md
(a table per scenario, then medians). Figures, not assertions."""
import argparse
import json
import os
import statistics
import subprocess
import sys

from coopdrive_tools import scenario as scenario_info  # noqa: E402
from coopdrive_tools.sumo import red as red_violations  # noqa: E402

from coopdrive_tools import ROOT


def seeds(text):
    out = []
    for part in text.split(','):
        a, _, b = part.partition('-')
        out.extend(range(int(a), int(b or a) + 1))
    return out


def net_of(folder):
    """The scenario's net-file, as the stack reads scenario.yaml (scenario_info)."""
    return scenario_info.load(folder)['net_file']


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--seeds', default='1-10', help='e.g. 1-10 or 1,3,5 (default 1-10)')
    ap.add_argument('--scenarios', default='actuated_intersection,bologna_acosta')
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'junctions'))
    a = ap.parse_args(argv)
    a.out = os.path.abspath(a.out)  # the nodes run in their own working directory
    rows = []
    for name in a.scenarios.split(','):
        folder = os.path.join(ROOT, 'maps', name)
        if not os.path.isfile(os.path.join(folder, 'scenario.yaml')):
            print('junction_runs: no scenario %s' % folder, file=sys.stderr)
            return 2
        for seed in seeds(a.seeds):
            out = os.path.join(a.out, '%s_seed%d' % (name, seed))
            env = dict(os.environ, OUT_DIR=out)
            p = subprocess.run([sys.executable, '-m', 'coopdrive_tools', 'run', folder, 'seed:=%d' % seed],
                               env=env, capture_output=True, text=True)
            kpi_path = os.path.join(out, name, 'kpi.json')
            if not os.path.exists(kpi_path):
                print('%s seed %d: no kpi.json (%s)' % (name, seed, p.stdout[-500:]), file=sys.stderr)
                continue
            k = json.load(open(kpi_path))
            b = k.get('baseline', {}).get('vehicles', {}).get('av1', {})
            ind = red_violations.count_violations(net_of(folder), os.path.join(out, name, 'fcd.xml'),
                                                  os.path.join(out, name, 'tls_states.xml'), vehicles=['av1'])
            row = {'scenario': name, 'seed': seed, 'ok': k['ok'], 'arrived': k['arrived'],
                   'stops': k['stops'], 'travel_time_s': k['travel_time_s'],
                   'red_kpi': k['red_light_violations'], 'red_sumo': ind['total'],
                   'collisions': k['collisions'], 'max_abs_lat_accel': k['max_abs_lat_accel'],
                   'solve_median_ms': k['solve_time_ms']['median'], 'solve_p99_ms': k['solve_time_ms']['p99'],
                   'solve_max_ms': k['solve_time_ms']['max'], 'deadline_misses': k['deadline_misses'],
                   'fallback_cycles': k.get('fallback_cycles'), 'hold_cycles': k.get('hold_cycles'),
                   'real_time_factor': k['real_time_factor'],
                   'baseline_stops': b.get('stops'), 'baseline_travel_time_s': b.get('travel_time'),
                   'baseline_red': b.get('red_violations')}
            rows.append(row)
            print(json.dumps(row), flush=True)
    os.makedirs(a.out, exist_ok=True)
    json.dump({'machine': {'nproc': os.cpu_count(), 'cpu': cpu()}, 'rows': rows},
              open(os.path.join(a.out, 'junctions.json'), 'w'), indent=1)
    with open(os.path.join(a.out, 'junctions.md'), 'w') as f:
        cols = ['seed', 'stops', 'baseline_stops', 'travel_time_s', 'baseline_travel_time_s', 'red_kpi', 'red_sumo',
                'collisions', 'max_abs_lat_accel', 'solve_median_ms', 'solve_p99_ms', 'solve_max_ms',
                'deadline_misses', 'fallback_cycles', 'hold_cycles', 'real_time_factor']
        for name in a.scenarios.split(','):
            rs = [r for r in rows if r['scenario'] == name]
            if not rs:
                continue
            f.write('\n### %s (%d seeds; machine: %d cores, %s)\n\n| %s |\n|%s\n' % (
                name, len(rs), os.cpu_count(), cpu(), ' | '.join(cols), '---|' * len(cols)))
            for r in rs:
                f.write('| ' + ' | '.join(fmt(r[c]) for c in cols) + ' |\n')
            med = {c: statistics.median([r[c] for r in rs if isinstance(r[c], (int, float))] or [float('nan')])
                   for c in cols[1:]}
            f.write('| median | ' + ' | '.join(fmt(med[c]) for c in cols[1:]) + ' |\n')
    print(open(os.path.join(a.out, 'junctions.md')).read())
    return 0


def fmt(v):
    return '%.2f' % v if isinstance(v, float) else str(v)


def cpu():
    try:
        for line in open('/proc/cpuinfo'):
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return '?'


if __name__ == '__main__':
    sys.exit(main())
