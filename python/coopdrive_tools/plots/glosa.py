"""D3.3 fig. 13 / fig. 24 style plot of a GLOSA drive, from a bag written by
record_glosa.launch or from a run's output folder (make run / roslaunch
output_dir): driven speed, v_des sent to the planner, the AGLOSA speed and the
signal phase, over distance and over time.

Usage: plot_glosa.py <session.bag | run folder> [-o out.png] [--av av1]
Writes <bag>.png / <folder>/<av>_glosa.png unless -o is given."""
import argparse
import csv
import math
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

PHASE_COLOURS = {'G': 'green', 'g': 'green', 'y': 'gold', 'Y': 'gold', 'r': 'red', 'R': 'red'}
ADVICE_PHASE = {1: 'r', 2: 'y', 3: 'G'}  # GlosaAdvice.PHASE_RED / AMBER / GREEN


def from_run(folder, av):
    path = os.path.join(folder, '%s_log.csv' % av)
    if not os.path.exists(path):
        raise SystemExit('plot_glosa: no %s in %s' % (os.path.basename(path), folder))
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit('plot_glosa: %s is empty' % path)
    return {
        't': [float(r['t']) for r in rows], 's': [float(r['s']) for r in rows],
        'speed': [float(r['speed']) for r in rows], 'v_des': [float(r['desired_speed']) for r in rows],
        'advice': [float(r['aglosa_speed']) for r in rows], 'phase': [r['signal'] for r in rows],
        'title': '%s (%s)' % (os.path.basename(os.path.normpath(folder)), av),
    }


def from_bag(path, av):
    import rosbag  # the Debian ROS Python (/usr/bin/python3)
    state, req, adv = [], [], []
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # noqa: BLE001 - rosbag raises several kinds
        raise SystemExit("plot_glosa: cannot read bag '%s': %s" % (path, e))
    with bag:
        for topic, m, _ in bag.read_messages(topics=['/%s/vehicle_state' % av, '/%s/ocp_request' % av,
                                                     '/%s/v2x/glosa' % av]):
            t = m.header.stamp.to_sec()
            if topic.endswith('vehicle_state'):
                state.append((t, m.x, m.y, m.speed))
            elif topic.endswith('ocp_request'):
                req.append((t, m.desired_speed, m.aglosa_speed))
            else:
                adv.append((t, ADVICE_PHASE.get(m.phase, '?')))
    if not state:
        raise SystemExit("plot_glosa: bag '%s' has no /%s/vehicle_state" % (path, av))
    state.sort()
    req.sort()
    adv.sort()
    # Distance driven from the states; requests and advice at the state times.
    s, d = [0.0], 0.0
    for a, b in zip(state, state[1:]):
        d += math.hypot(b[1] - a[1], b[2] - a[2])
        s.append(d)

    def at(series, t, k, default):
        lo, hi, best = 0, len(series) - 1, None
        while lo <= hi:
            mid = (lo + hi) // 2
            if series[mid][0] <= t + 1e-9:
                best, lo = series[mid], mid + 1
            else:
                hi = mid - 1
        return best[k] if best is not None else default

    ts = [x[0] for x in state]
    return {
        't': ts, 's': s, 'speed': [x[3] for x in state],
        'v_des': [at(req, t, 1, float('nan')) for t in ts], 'advice': [at(req, t, 2, 0.0) for t in ts],
        'phase': [at(adv, t, 1, '?') for t in ts], 'title': os.path.basename(path),
    }


def draw(a, x, d, xlabel):
    """One fig. 13 / 24 panel on axes `a` over `x` (d['s'] or d['t'])."""
    advice = [v if v > 0 else float('nan') for v in d['advice']]
    a.plot(x, d['speed'], 'b', label='driven speed')
    a.plot(x, d['v_des'], 'r', lw=1, label='v_des sent to the planner')
    a.plot(x, advice, 'g.', ms=2, label='AGLOSA speed')
    for i in range(1, len(x)):
        c = PHASE_COLOURS.get(d['phase'][i])
        if c:
            a.axvspan(x[i - 1], x[i], ymin=0.0, ymax=0.04, color=c, lw=0)
    a.set_xlabel(xlabel)
    a.set_ylabel('speed [m/s]')
    a.grid(True, alpha=0.3)
    a.legend(loc='upper right')


def plot(d, out):
    fig, ax = plt.subplots(2, 1, figsize=(11, 8))
    draw(ax[0], d['s'], d, 'distance [m]')
    draw(ax[1], d['t'], d, 'time [s]')
    ax[0].set_title('%s: GLOSA drive (bar: the signal phase as the car drives)' % d['title'])
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('source', help='a bag from record_glosa.launch, or a run output folder')
    p.add_argument('-o', '--output', help='the PNG to write')
    p.add_argument('--av', default='av1', help='the automated vehicle (default av1)')
    a = p.parse_args(argv)
    if os.path.isdir(a.source):
        d = from_run(a.source, a.av)
        out = a.output or os.path.join(a.source, '%s_glosa.png' % a.av)
    elif os.path.isfile(a.source):
        d = from_bag(a.source, a.av)
        out = a.output or os.path.splitext(a.source)[0] + '.png'
    else:
        raise SystemExit("plot_glosa: '%s' is neither a bag nor a folder" % a.source)
    plot(d, out)
    print('plot_glosa: wrote %s' % out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
