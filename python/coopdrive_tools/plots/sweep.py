"""Plots of a sweep (coopdrive_tools.sweep) from its summary.csv and summary.json:

  plot_sweep.py <sweep folder, e.g. out/sweeps/smoke> [--out <folder>]

writes into <sweep folder>/plots/ (or --out):
  <scenario>.png     the KPI distributions over the seeds, a box per variant with
                     every run as a point (min TTC, min headway, stops, travel
                     time, solve p99, real-time factor, fallback cycles,
                     collisions + red-light violations)
  overview.png       per scenario and variant: runs failed, not ok, not safe,
                     with collisions, with red-light violations
  advice_on_off.png  when the sweep has a variant with advice:=false and its
                     counterpart (the same overrides without it): travel time,
                     stops and max |longitudinal acceleration| with and without
                     advice, seed by seed
Exit code 0, 2 on bad input (named on stderr)."""
import argparse
import csv
import json
import math
import os
import random
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

KPIS = [('min_ttc_s', 'min TTC [s]'), ('min_time_headway_s', 'min time headway [s]'),
        ('min_following_headway_s', 'min following headway [s]'), ('stops', 'stops'),
        ('travel_time_s', 'travel time [s]'), ('solve_p99_ms', 'solve time p99 [ms]'),
        ('real_time_factor', 'real-time factor'), ('fallback_cycles', 'fallback cycles'),
        ('safety', 'collisions + red-light violations')]
BIG = 1e3  # a min TTC / headway above this is "no one ahead": drawn at the top of the axis


def fnum(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def load(folder):
    csv_path = os.path.join(folder, 'summary.csv')
    json_path = os.path.join(folder, 'summary.json')
    if not os.path.isfile(csv_path) or not os.path.isfile(json_path):
        raise ValueError('%s: no summary.csv / summary.json (run coopdrive_tools.sweep first)' % folder)
    with open(csv_path, newline='') as f:
        rows = list(csv.DictReader(f))
    with open(json_path) as f:
        summary = json.load(f)
    for r in rows:
        c, rl = fnum(r.get('collisions')), fnum(r.get('red_light_violations'))
        r['safety'] = '' if c is None and rl is None else str((c or 0) + (rl or 0))
    return rows, summary


def values(rows, key):
    out = []
    for r in rows:
        if r.get('status') == 'not_run' or r.get('ok', '') == '':
            continue
        v = fnum(r.get(key))
        if v is not None:
            out.append(v)
    return out


def strip_box(ax, groups, labels):
    rng = random.Random(1)  # the same jitter every time
    data = [[min(v, BIG) for v in g] for g in groups]
    present = [i for i, g in enumerate(data) if g]
    if present:
        ax.boxplot([data[i] for i in present], positions=[i + 1 for i in present], widths=0.5,
                   showfliers=False, medianprops={'color': 'tab:orange'})
    for i, g in enumerate(data):
        xs = [i + 1 + rng.uniform(-0.15, 0.15) for _ in g]
        ax.plot(xs, g, 'o', ms=3.5, alpha=0.7, color='tab:blue')
        if not g:
            ax.text(i + 1, 0.5, 'no data', ha='center', va='center', transform=ax.get_xaxis_transform(),
                    fontsize=7, color='grey')
    ax.set_xticks(range(1, len(labels) + 1))
    ax.set_xticklabels(labels, rotation=30, ha='right', fontsize=7)
    ax.set_xlim(0.4, len(labels) + 0.6)
    ax.grid(True, axis='y', alpha=0.3)


def scenario_plot(scen, rows, variants, out):
    fig, axes = plt.subplots(3, 3, figsize=(13, 10.5))  # one panel per KPIS entry
    n = len([r for r in rows if r.get('ok', '') != ''])
    seeds = sorted({int(r['seed']) for r in rows})
    for ax, (key, title) in zip(axes.flat, KPIS):
        groups = [values([r for r in rows if r['variant'] == v], key) for v in variants]
        strip_box(ax, groups, variants)
        ax.set_title(title, fontsize=9)
    fig.suptitle('%s: %d run(s) with kpi.json, seeds %s' % (scen, n, compact(seeds)), fontsize=11)
    fig.tight_layout()
    path = os.path.join(out, '%s.png' % scen)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def compact(seeds):
    if not seeds:
        return '-'
    if seeds == list(range(seeds[0], seeds[-1] + 1)) and len(seeds) > 2:
        return '%d-%d' % (seeds[0], seeds[-1])
    return ','.join(str(s) for s in seeds)


def overview_plot(summary, out):
    cats = [('runs_failed', 'failed'), ('runs_not_ok', 'not ok'), ('runs_not_safe', 'not safe'),
            ('runs_with_collisions', 'with collisions'), ('runs_with_red_light_violations', 'red-light violations')]
    labels, data = [], {c: [] for c, _ in cats}
    totals = []
    for scen, by_var in summary['scenarios'].items():
        for var, e in by_var.items():
            labels.append('%s / %s' % (scen, var) if len(by_var) > 1 or var != 'default' else scen)
            totals.append(e['runs'])
            for c, _ in cats:
                data[c].append(e.get(c, 0))
    fig, ax = plt.subplots(figsize=(max(8, 0.5 * len(labels) + 4), 5))
    width = 0.8 / len(cats)
    for k, (c, name) in enumerate(cats):
        xs = [i + (k - (len(cats) - 1) / 2) * width for i in range(len(labels))]
        ax.bar(xs, data[c], width, label=name)
    ax.plot(range(len(labels)), totals, '_', color='k', ms=18, label='runs')
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=40, ha='right', fontsize=7)
    ax.set_ylabel('runs')
    clean = not any(sum(v) for v in data.values())
    ax.set_title('sweep %s: %d run(s)%s' % (summary['sweep'], summary['runs'], ': none failed, not ok, unsafe, '
                                            'with a collision or a red-light violation' if clean else ''))
    ax.legend(fontsize=8)
    ax.grid(True, axis='y', alpha=0.3)
    fig.tight_layout()
    path = os.path.join(out, 'overview.png')
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def advice_pairs(variants):
    """[(on, off)]: a variant with advice false and the one with the same overrides without it."""
    def off(v):
        return str(v['args'].get('advice', 'true')).lower() == 'false'

    def rest(v):
        return ({k: x for k, x in v['args'].items() if k != 'advice'}, json.dumps(v.get('config', {}), sort_keys=True))
    pairs = []
    for name_off, v_off in variants.items():
        if not off(v_off):
            continue
        for name_on, v_on in variants.items():
            if not off(v_on) and rest(v_on) == rest(v_off):
                pairs.append((name_on, name_off))
                break
    return pairs


def advice_plot(rows, summary, pairs, out):
    keys = [('travel_time_s', 'travel time [s]'), ('stops', 'stops'),
            ('max_abs_long_accel', 'max |long. accel| [m/s^2]')]
    scens = list(summary['scenarios'])
    panels = [(s, on, off) for s in scens for on, off in pairs
              if any(r['scenario'] == s and r['variant'] == on for r in rows)
              and any(r['scenario'] == s and r['variant'] == off for r in rows)]
    if not panels:
        return None
    fig, axes = plt.subplots(len(panels), len(keys), figsize=(4.2 * len(keys), 2.8 * len(panels)), squeeze=False)
    for row_axes, (s, on, off) in zip(axes, panels):
        by_seed = {}
        for r in rows:
            if r['scenario'] == s and r['variant'] in (on, off) and r.get('ok', '') != '':
                by_seed.setdefault(r['seed'], {})[r['variant']] = r
        for ax, (key, title) in zip(row_axes, keys):
            for seed, d in sorted(by_seed.items(), key=lambda x: int(x[0])):
                a = fnum(d[on].get(key)) if on in d else None
                b = fnum(d[off].get(key)) if off in d else None
                if a is not None and b is not None:
                    ax.plot([0, 1], [min(a, BIG), min(b, BIG)], '-', color='grey', alpha=0.4, lw=0.8)
                if a is not None:
                    ax.plot(0, min(a, BIG), 'o', color='tab:green', ms=4)
                if b is not None:
                    ax.plot(1, min(b, BIG), 'o', color='tab:red', ms=4)
            for x, v in ((0, on), (1, off)):
                vals = [fnum(d[v].get(key)) for d in by_seed.values() if v in d]
                vals = sorted(min(x_, BIG) for x_ in vals if x_ is not None)
                if vals:
                    h = len(vals) // 2
                    med = vals[h] if len(vals) % 2 else 0.5 * (vals[h - 1] + vals[h])
                    ax.plot([x - 0.2, x + 0.2], [med, med], '-', color='k', lw=2)
            ax.set_xticks([0, 1])
            ax.set_xticklabels(['%s\n(advice)' % on, '%s\n(no advice)' % off], fontsize=7)
            ax.set_xlim(-0.5, 1.5)
            ax.set_title('%s: %s' % (s, title), fontsize=9)
            ax.grid(True, axis='y', alpha=0.3)
    fig.suptitle('advice on vs off, seed by seed (line = one seed, bar = median)', fontsize=11)
    fig.tight_layout()
    path = os.path.join(out, 'advice_on_off.png')
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument('folder', help='the sweep folder (with summary.csv and summary.json)')
    ap.add_argument('--out', help='where the plots go (default: <folder>/plots)')
    a = ap.parse_args(argv)
    try:
        rows, summary = load(a.folder)
    except (ValueError, OSError, json.JSONDecodeError, csv.Error) as e:
        print('plot_sweep: %s' % e, file=sys.stderr)
        return 2
    out = a.out or os.path.join(a.folder, 'plots')
    os.makedirs(out, exist_ok=True)
    variants = list(summary.get('variants', {})) or sorted({r['variant'] for r in rows})
    written = []
    for scen in summary['scenarios']:
        rs = [r for r in rows if r['scenario'] == scen]
        vs = [v for v in variants if any(r['variant'] == v for r in rs)]
        written.append(scenario_plot(scen, rs, vs, out))
    written.append(overview_plot(summary, out))
    pairs = advice_pairs(summary.get('variants', {}))
    if pairs:
        p = advice_plot(rows, summary, pairs, out)
        if p:
            written.append(p)
    print('plot_sweep: %d plot(s) in %s' % (len(written), out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
