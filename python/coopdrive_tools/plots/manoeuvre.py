"""The DMM's manoeuvre over a run (D3.3 fig. 19): per AV, <av>_manoeuvre.png
with the state over time and over distance, the speed, and a label at every
transition that fired (Tn(c)); prints the transition sequence.
Usage: plot_manoeuvre.py <run folder (make run's out/<scenario>)> [--print]"""
import csv
import glob
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

STATES = ['LANE_KEEP', 'DISTANCE_KEEP', 'STOP_AND_GO', 'LEFT_LANE_CHANGE', 'RIGHT_LANE_CHANGE', 'DESTINATION']
SHORT = ['LK', 'DK', 'S&G', 'LLC', 'RLC', 'DEST']
COLOURS = ['#dddddd', '#9ecae1', '#fc9272', '#a1d99b', '#c7e9c0', '#bcbddc']
LAM = ['', 'pending', 'accepted', 'refused', 'done', 'aborted']


def transitions(rows):
    """[(t, s, from, to, Tn, c)] from the log's dmm columns."""
    out = []
    prev = None
    for r in rows:
        st = r.get('dmm_state', '')
        if st == '':
            continue
        st = int(float(st))
        tr = int(float(r.get('dmm_transition') or 0))
        if tr:
            out.append((float(r['t']), float(r['s']), prev if prev is not None else st, st, tr,
                        int(float(r.get('dmm_condition') or 0))))
        prev = st
    return out


def plot(path, out_png):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r.get('dmm_state', '') != '']
    if not rows:
        return None
    t = [float(r['t']) for r in rows]
    s = [float(r['s']) for r in rows]
    st = [int(float(r['dmm_state'])) for r in rows]
    v = [float(r['speed']) for r in rows]
    trs = transitions(rows)
    fig, ax = plt.subplots(3, 1, figsize=(11, 10))
    for k, x in enumerate((t, s)):
        a = ax[k]
        a.step(x, st, where='post', color='k')
        for i in range(1, len(rows)):
            a.axvspan(x[i - 1], x[i], color=COLOURS[st[i - 1]], lw=0)
        a.set_yticks(range(len(STATES)))
        a.set_yticklabels(SHORT)
        a.set_ylim(-0.5, len(STATES) - 0.5)
        for (tt, ss, _f, to, n, c) in trs:
            xx = tt if k == 0 else ss
            a.annotate('T%d(%d)' % (n, c), (xx, to), xytext=(3, 6), textcoords='offset points', fontsize=8,
                       color='darkred')
        a.set_xlabel('t [s]' if k == 0 else 's [m]')
        a.set_ylabel('DMM state')
    ax[0].set_title('%s: DMM manoeuvre over time (labels: transition(condition) that fired)' %
                    os.path.basename(path)[:-len('_log.csv')])
    ax[1].set_title('... over distance along the route')
    ax[2].plot(t, v, 'b', label='speed')
    if 'desired_speed' in rows[0]:
        ax[2].plot(t, [float(r['desired_speed'] or 'nan') for r in rows], 'r--', lw=1, label='v_des')
    lam = [int(float(r.get('lam_status') or 0)) for r in rows]
    for i in range(1, len(rows)):
        if lam[i] in (1, 3):
            ax[2].axvspan(t[i - 1], t[i], color='khaki' if lam[i] == 1 else 'salmon', lw=0, alpha=0.5)
    for (tt, _s, _f, _to, n, c) in trs:
        ax[2].axvline(tt, color='darkred', lw=0.5)
    ax[2].set_xlabel('t [s]')
    ax[2].set_ylabel('speed [m/s]')
    ax[2].set_title('speed (LAM pending shaded khaki, refused salmon; lines: transitions)')
    ax[2].legend(loc='lower right')
    ax[2].grid(True)
    fig.tight_layout()
    fig.savefig(out_png, dpi=90)
    plt.close(fig)
    return trs


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('run_folder', help="make run's out/<scenario>")
    ap.add_argument('--print', action='store_true', help='(the sequence is always printed)')
    d = ap.parse_args(argv).run_folder
    for path in sorted(glob.glob(os.path.join(d, '*_log.csv'))):
        av = os.path.basename(path)[:-len('_log.csv')]
        trs = plot(path, os.path.join(d, av + '_manoeuvre.png'))
        if trs is None:
            continue
        seq = ' '.join('%s-T%d(%d)->%s@%.1fs' % (SHORT[f], n, c, SHORT[to], tt) for (tt, _s, f, to, n, c) in trs)
        print('%s DMM: %s' % (av, seq or 'LK throughout'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
