"""Plots one run of a scenario (the folder make run writes): per AV, speed over
s with v_des and the limit, lateral deviation, and a histogram of solve times;
runs with AGLOSA advice also get the fig. 13 / 24 panel and <av>_glosa.png
(plot_glosa.py); a run with several AVs also fleet.png (every AV's speed over
time and its path in the map, in its sumo-gui colour); prints the KPIs (the
fleet totals last). Usage: plot_run.py <out/scenario folder>"""
import csv
import glob
import json
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

from coopdrive_tools.plots import glosa as plot_glosa  # noqa: E402


# The AVs' sumo-gui colours (include/coopdrive/sumo/fleet.hpp avColor), in the scenario's order.
PALETTE = [(230, 25, 75), (0, 130, 200), (60, 180, 75), (145, 30, 180), (245, 130, 48),
           (70, 240, 240), (240, 50, 230), (0, 128, 128), (128, 0, 0), (0, 0, 128)]


def plot_fleet(d, kpi, logs):
    """fleet.png: speed over time and the driven path of every AV."""
    order = kpi.get('fleet', {}).get('ids') or list(kpi.get('per_av', {}))  # the run's order = the colours
    fig, ax = plt.subplots(1, 2, figsize=(15, 6))
    for path in logs:
        av = os.path.basename(path)[:-len('_log.csv')]
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            continue
        i = order.index(av) if av in order else 0
        c = tuple(x / 255.0 for x in PALETTE[i % len(PALETTE)])
        a = kpi['per_av'].get(av, {})
        label = '%s: %.1f s%s' % (av, a.get('travel_time_s') or 0.0, '' if a.get('arrived') else ' (not arrived)')
        ax[0].plot([float(r['t']) for r in rows], [float(r['speed']) for r in rows], color=c, label=label)
        ax[1].plot([float(r['x']) for r in rows], [float(r['y']) for r in rows], color=c, label=av)
        ax[1].plot(float(rows[0]['x']), float(rows[0]['y']), 'o', color=c)
    f = kpi.get('fleet', {})
    ax[0].set_xlabel('t [s]')
    ax[0].set_ylabel('speed [m/s]')
    ax[0].legend(loc='lower right')
    ax[0].set_title('%s: %s AVs, %s arrived, %s collisions, %s red-light violations' % (
        kpi['scenario'], f.get('avs', len(logs)), f.get('arrived', '?'), f.get('collisions', '?'),
        f.get('red_light_violations', '?')))
    ax[1].set_xlabel('x [m]')
    ax[1].set_ylabel('y [m]')
    ax[1].set_aspect('equal', adjustable='datalim')
    ax[1].set_title('driven paths (o: departure)')
    fig.tight_layout()
    fig.savefig(os.path.join(d, 'fleet.png'), dpi=80)
    plt.close(fig)


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('run_folder', help='out/<scenario> (kpi.json, <av>_log.csv)')
    d = ap.parse_args(argv).run_folder
    with open(os.path.join(d, 'kpi.json')) as f:
        kpi = json.load(f)
    logs = sorted(glob.glob(os.path.join(d, '*_log.csv')))
    for path in logs:
        av = os.path.basename(path)[:-len('_log.csv')]
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            continue
        col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
        s = col('s')
        glosa = any(float(r['aglosa_speed']) > 0 for r in rows)
        fig, ax = plt.subplots(4 if glosa else 3, 1, figsize=(11, 13 if glosa else 10))
        ax[0].plot(s, col('speed'), 'b', label='driven speed')
        ax[0].plot(s, col('desired_speed'), 'r--', lw=1, label='v_des (tactical decision)')
        ax[0].plot(s, col('speed_limit'), 'k:', label='speed limit')
        ax[0].set_xlabel('s [m]')
        ax[0].set_ylabel('speed [m/s]')
        ax[0].legend(loc='lower right')
        ax[0].set_title('%s / %s: speed over distance' % (kpi['scenario'], av))
        ax[1].plot(s, col('lateral_deviation'), 'b')
        ax[1].set_xlabel('s [m]')
        ax[1].set_ylabel('lateral deviation [m]')
        ax[1].grid(True)
        ax[1].set_title('deviation from the followed lane centre line (RMS %.3f m, lane changes excluded)'
                        % kpi['per_av'][av]['rms_lateral_deviation_m'])
        # A lane change (3.1.3.1): its phases shaded; the deviation jumps when the
        # reference becomes the target lane and returns to 0 along the transition.
        shade = {'merging': 'khaki', 'changing': 'lightgreen', 'aborting': 'salmon'}
        states = [r.get('lane_change', '') for r in rows]
        for st, c in shade.items():
            first = True
            for i in range(1, len(rows)):
                if states[i] == st:
                    ax[1].axvspan(s[i - 1], s[i], color=c, lw=0, alpha=0.6, label=st if first else None)
                    first = False
        lc = kpi['per_av'][av].get('lane_change')
        if lc:
            ax[1].legend(loc='upper right', title='lane change to %s: %s, gap %s-%s' % (
                lc['target_lane'], lc['state'], lc['gap_preceding'] or 'open', lc['gap_following'] or 'open'))
        ax[2].hist(col('solve_ms'), bins=50, color='g')
        ax[2].set_xlabel('solve time [ms]')
        ax[2].set_ylabel('cycles')
        st = kpi['per_av'][av]['solve_time_ms']
        ax[2].set_title('planner solve time: median %.2f ms, p99 %.2f ms, max %.2f ms' % (st['median'], st['p99'], st['max']))
        if glosa:
            # D3.3 fig. 13 / 24: driven speed, v_des sent to the planner, advised speed, signal phase.
            g = plot_glosa.from_run(d, av)
            plot_glosa.draw(ax[3], g['s'], g, 's [m]')
            ax[3].set_title('AGLOSA: speeds and the next signal (bar: its phase as the car drives)')
            plot_glosa.plot(g, os.path.join(d, '%s_glosa.png' % av))
        fig.tight_layout()
        fig.savefig(os.path.join(d, '%s.png' % av), dpi=80)
        plt.close(fig)
    if len(logs) > 1:
        plot_fleet(d, kpi, logs)
    top = {k: v for k, v in kpi.items() if k not in ('per_av', 'fleet')}
    print(json.dumps(top, indent=1))
    if 'fleet' in kpi:
        print('fleet: ' + json.dumps(kpi['fleet']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
