"""Fig. 15 style plots of a run's platoons (D3.3 3.1.3.3): for every AV that
followed in a platoon, its time headway to its predecessor and its speed over
time, with the distance states shaded (NORMAL / CLOSE / GAP) and the
platooning state (FORMING / IN_PLATOON / LEAVING) as a band; for a run with
three or more AVs in one platoon also the string: every member's speed and
spacing error. Reads <out>/<av>_log.csv (the platoon columns pl_*) and the
scenario's AV list from <out>/kpi.json. Writes <out>/<av>_platoon.png and
<out>/platoon_string.png; prints the files. Nothing to plot (no AV ever in a
platoon) is not an error.

  coopdrive plot platoon <run output folder>"""
import argparse
import csv
import json
import math
import os
import sys

PLATOONING = ['NOT_IN_PLATOON', 'FORMING', 'IN_PLATOON', 'LEAVING']
DISTANCE = ['NORMAL', 'CLOSE', 'GAP']
DIST_COLOUR = {0: '#dddddd', 1: '#9ecae1', 2: '#fdae6b'}
STATE_COLOUR = {1: '#c7e9c0', 2: '#41ab5d', 3: '#fc9272'}


def read_log(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            try:
                rows.append({'t': float(r['t']), 'speed': float(r['speed']), 's': float(r['s']),
                             'state': int(float(r['pl_state'])), 'distance': int(float(r['pl_distance'])),
                             'predecessor': r['pl_predecessor'], 'target': float(r['pl_headway_target']),
                             'headway': float(r['pl_time_headway']) if r['pl_time_headway'] not in ('', 'nan') else math.nan,
                             'gap': float(r['front_gap']) if r.get('front_gap') not in (None, '') else math.nan})
            except (KeyError, ValueError):
                continue
    return rows


def spans(rows, key):
    """[(t0, t1, value)] runs of equal rows[key]."""
    out = []
    for r in rows:
        if out and out[-1][2] == r[key]:
            out[-1][1] = r['t']
        else:
            out.append([r['t'], r['t'], r[key]])
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('out', help='the run output folder (kpi.json, <av>_log.csv)')
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    kpi_path = os.path.join(args.out, 'kpi.json')
    if not os.path.exists(kpi_path):
        print('plot_platoon: no kpi.json in %s' % args.out, file=sys.stderr)
        return 1
    avs = list(json.load(open(kpi_path)).get('per_av', {}).keys())
    logs = {}
    for av in avs:
        p = os.path.join(args.out, av + '_log.csv')
        if os.path.exists(p):
            logs[av] = read_log(p)
    written = []
    for av, rows in logs.items():
        if not any(r['state'] in (1, 2) and r['predecessor'] for r in rows):
            continue
        fig, (ax_h, ax_v, ax_s) = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True,
                                               gridspec_kw={'height_ratios': [3, 3, 0.6]})
        for t0, t1, d in spans(rows, 'distance'):
            if d in DIST_COLOUR and d != 0:
                for ax in (ax_h, ax_v):
                    ax.axvspan(t0, t1, color=DIST_COLOUR[d], alpha=0.6, lw=0)
        t = [r['t'] for r in rows]
        ax_h.plot(t, [r['headway'] if r['speed'] > 1.0 else math.nan for r in rows], 'k', lw=1.2, label='time headway')
        ax_h.plot(t, [r['target'] if r['state'] in (1, 2) else math.nan for r in rows], 'b--', lw=1, label='target')
        ax_h.set_ylim(0, 5)
        ax_h.set_ylabel('time headway to predecessor [s]')
        ax_h.legend(loc='upper right')
        ax_v.plot(t, [r['speed'] for r in rows], 'k', lw=1.2, label=av)
        pred = {r['predecessor'] for r in rows if r['predecessor']}
        for p in sorted(pred):
            if p in logs:
                ax_v.plot([r['t'] for r in logs[p]], [r['speed'] for r in logs[p]], color='grey', lw=1, label=p)
        ax_v.set_ylabel('speed [m/s]')
        ax_v.legend(loc='upper right')
        for t0, t1, s in spans(rows, 'state'):
            if s in STATE_COLOUR:
                ax_s.axvspan(t0, t1, color=STATE_COLOUR[s], lw=0)
                ax_s.text((t0 + t1) / 2, 0.5, PLATOONING[s], ha='center', va='center', fontsize=7)
        ax_s.set_yticks([])
        ax_s.set_xlabel('t [s]')
        from matplotlib.patches import Patch
        ax_h.legend(handles=[Patch(color=DIST_COLOUR[1], label='CLOSE'), Patch(color=DIST_COLOUR[2], label='GAP'),
                             plt.Line2D([], [], color='k', label='time headway'),
                             plt.Line2D([], [], color='b', ls='--', label='target')], loc='upper right', fontsize=8)
        ax_h.set_title('%s in a platoon behind %s (fig. 15 style): distance states shaded' % (av, ', '.join(sorted(pred))))
        fig.tight_layout()
        path = os.path.join(args.out, av + '_platoon.png')
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    # The string: every AV that was in one platoon of >= 3.
    import yaml
    from coopdrive_tools import path
    with open(path('config', 'platoon.yaml')) as f:
        standstill = float(yaml.safe_load(f)['standstill_gap'])
    members = [av for av in avs if av in logs and any(r['state'] == 2 for r in logs[av])]
    if len(members) >= 3:
        fig, (ax_v, ax_e) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
        for av in members:
            rows = logs[av]
            ax_v.plot([r['t'] for r in rows], [r['speed'] for r in rows], lw=1.2, label=av)
            ax_e.plot([r['t'] for r in rows],
                      [r['gap'] - max(standstill, r['target'] * r['speed']) if r['predecessor'] and r['state'] == 2 else math.nan
                       for r in rows], lw=1.2, label=av)
        ax_v.set_ylabel('speed [m/s]')
        ax_v.legend(loc='upper right')
        ax_e.set_ylabel('spacing error [m]\n(gap - max(s0, target headway * v))')
        ax_e.set_xlabel('t [s]')
        ax_e.axhline(0, color='grey', lw=0.8)
        ax_v.set_title('the platoon string: speeds and spacing errors')
        fig.tight_layout()
        path = os.path.join(args.out, 'platoon_string.png')
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    for p in written:
        print('plot_platoon: wrote %s' % p)
    return 0


if __name__ == '__main__':
    sys.exit(main())
