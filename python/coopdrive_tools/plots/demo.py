"""Plots the planner demo (planner_demo's CSV) and writes a text summary.

For each road: <road>.png with the reference line, the driven path and every
10th planned trajectory; the speed profile (driven, v_des, limit); the lateral
deviation; and the solve time per cycle. summary.txt holds the figures."""
import argparse
import csv
import math
import os
import statistics
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402
from coopdrive_tools import path  # noqa: E402


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def pct(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(math.ceil(q * len(v))) - 1)]


def plot_road(d, road, roads_dir):
    log = read_csv(os.path.join(d, road + '_log.csv'))
    plans = read_csv(os.path.join(d, road + '_plans.csv'))
    with open(os.path.join(roads_dir, road + '.yaml')) as f:
        pts = yaml.safe_load(f)['points']
    t = [float(r['t']) for r in log]
    s = [float(r['s']) for r in log]
    fig, ax = plt.subplots(2, 2, figsize=(13, 9))
    a = ax[0][0]
    a.plot([p[0] for p in pts], [p[1] for p in pts], 'k--', lw=1, label='lane centre line')
    a.plot([float(r['x']) for r in log], [float(r['y']) for r in log], 'b', lw=2, label='driven')
    cycles = sorted({int(r['cycle']) for r in plans})
    for i, c in enumerate(cycles):
        pr = [r for r in plans if int(r['cycle']) == c]
        a.plot([float(r['x']) for r in pr], [float(r['y']) for r in pr], 'r-', lw=0.8, alpha=0.6,
               label='planned (every 1 s)' if i == 0 else None)
    a.set_aspect('equal')
    a.set_xlabel('x [m]')
    a.set_ylabel('y [m]')
    a.set_title('%s: reference line, driven path, planned trajectories' % road)
    a.legend(loc='best')
    a = ax[0][1]
    a.plot(s, [float(r['v']) for r in log], 'b', label='driven v')
    a.plot(s, [float(r['v_des']) for r in log], 'r--', label='v_des (limit, 2 m/s^2 lateral)')
    a.plot(s, [float(r['v_limit']) for r in log], 'k:', label='speed limit')
    a.set_xlabel('s [m]')
    a.set_ylabel('speed [m/s]')
    a.set_title('speed profile')
    a.legend(loc='best')
    a = ax[1][0]
    a.plot(s, [float(r['lateral']) for r in log], 'b')
    a.set_xlabel('s [m]')
    a.set_ylabel('lateral deviation alpha [m]')
    a.set_title('lateral deviation from the centre line')
    a.grid(True)
    a = ax[1][1]
    ms = [float(r['solve_ms']) for r in log]
    a.plot(t, ms, 'b.', ms=3, label='solve time')
    a2 = a.twinx()
    a2.plot(t, [int(r['iterations']) for r in log], 'g-', lw=0.7, label='Ipopt iterations')
    a.set_xlabel('t [s]')
    a.set_ylabel('solve time [ms]')
    a2.set_ylabel('iterations')
    a.set_title('solver (one cycle = 0.1 s)')
    fig.tight_layout()
    out = os.path.join(d, road + '.png')
    fig.savefig(out, dpi=90)
    plt.close(fig)
    lat = [float(r['lateral']) for r in log]
    sources = {}
    for r in log:
        sources[r['source']] = sources.get(r['source'], 0) + 1
    it = [int(r['iterations']) for r in log]
    warm = [float(r['solve_ms']) for r in log if r['warm'] == '1']
    v = [float(r['v']) for r in log]
    return ('%s: %d cycles (%s), distance %.0f m in %.1f s\n'
            '  lateral deviation: rms %.3f m, max |.| %.3f m\n'
            '  speed: max %.2f m/s, max above v_des %.2f m/s\n'
            '  solve time: median %.2f ms, p99 %.2f ms, max %.2f ms (warm only: median %.2f ms)\n'
            '  Ipopt iterations: median %d, max %d\n'
            '  plot: %s\n') % (
        road, len(log), ', '.join('%s %d' % kv for kv in sorted(sources.items())), s[-1] - s[0],
        t[-1], math.sqrt(sum(x * x for x in lat) / len(lat)), max(abs(x) for x in lat),
        max(v), max(float(r['v']) - float(r['v_des']) for r in log),
        statistics.median(ms), pct(ms, 0.99), max(ms), statistics.median(warm) if warm else float('nan'),
        statistics.median(it), max(it), out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dir', required=True, help='folder with planner_demo output')
    ap.add_argument('--roads', nargs='+', required=True, help='road names')
    ap.add_argument('--roads-dir', default=path('maps', 'demo_roads'))
    a = ap.parse_args(argv)
    try:
        text = ''.join(plot_road(a.dir, r, a.roads_dir) for r in a.roads)
    except (OSError, KeyError, ValueError) as e:
        print('plot_demo: %s' % e, file=sys.stderr)
        return 1
    with open(os.path.join(a.dir, 'summary.txt'), 'w') as f:
        f.write(text)
    print(text, end='')
    return 0


if __name__ == '__main__':
    sys.exit(main())
