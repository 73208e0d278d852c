#!/usr/bin/env python3
"""make bench: coopdrive's planner solve (Google Benchmark) and the identical
OCP in CasADi + Ipopt (bench/casadi_peer.py), side by side in one script,
interleaved by case and round, on the same exported problems.

Writes out/bench/results.json (one row per case) and out/bench/report.txt."""
import argparse
import json
import os
import platform
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from casadi_peer import Peer  # noqa: E402


def percentile(v, q):
    return float(np.percentile(np.array(v), q))


def same_problem(obj, pobj, in_windows):
    """The two solvers solved the same OCP: the objectives agree to the solver
    tolerance (tol = 1e-6 on the scaled KKT error; 1e-5 relative on f is what
    two Ipopt builds reach), and the peer's spline windows held the solution."""
    return abs(obj - pobj) <= 1e-5 * max(1.0, abs(pobj)) and in_windows


def ours(bin_, config, roads, name, reps, urdf=None):
    out = subprocess.run(
        [bin_, '--config', config, '--roads', roads] + (['--urdf', urdf] if urdf else []) +
        ['--benchmark_filter=^%s/' % name,
         '--benchmark_repetitions=%d' % reps, '--benchmark_format=json'],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)['benchmarks'] if b.get('run_type') == 'iteration']
    if not runs or any(b.get('error_occurred') for b in runs):
        raise RuntimeError('coopdrive failed on %s: %s' % (name, runs[:1]))
    return [b['real_time'] for b in runs], int(runs[-1]['ipopt_iterations']), runs[-1]['objective']


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--bin', required=True)
    ap.add_argument('--config', required=True)
    ap.add_argument('--roads', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--reps', type=int, default=40, help='solves per case per round and side')
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    problems_file = os.path.join(a.out, 'problems.json')
    subprocess.run([a.bin, '--config', a.config, '--roads', a.roads, '--export', problems_file], check=True)
    with open(problems_file) as f:
        problems = json.load(f)
    peers = {p['name']: Peer(p) for p in problems}
    samples = {p['name']: {'ours': [], 'peer': []} for p in problems}
    meta = {}
    for r in range(a.rounds):
        for p in problems:
            name = p['name']
            # Interleaved: ours, then the peer, per case and round.
            t, it, obj = ours(a.bin, a.config, a.roads, name, a.reps)
            samples[name]['ours'] += t
            pt = []
            for _ in range(a.reps):
                ms, pit, pobj, ok, in_windows = peers[name].solve()
                if not ok:
                    raise RuntimeError('CasADi failed on %s' % name)
                pt.append(ms)
            samples[name]['peer'] += pt
            meta[name] = (it, obj, pit, pobj, in_windows)
        print('round %d/%d done' % (r + 1, a.rounds), flush=True)
    rows = []
    for p in problems:
        name = p['name']
        o, q = samples[name]['ours'], samples[name]['peer']
        it, obj, pit, pobj, in_windows = meta[name]
        same = same_problem(obj, pobj, in_windows)
        rows.append({
            'N': p['N'], 'case': p['road'], 'warm': p['warm'],
            'median_ms': float(np.median(o)), 'p99_ms': percentile(o, 99), 'max_ms': float(np.max(o)),
            'iterations': it, 'objective': obj,
            'casadi_median_ms': float(np.median(q)), 'casadi_p99_ms': percentile(q, 99),
            'casadi_iterations': pit, 'casadi_objective': pobj,
            'ratio': float(np.median(o) / np.median(q)),
            'same_problem': bool(same), 'samples': len(o),
        })
    machine = {'nproc': os.cpu_count(), 'cpu': platform.processor() or '',
               'python': platform.python_version()}
    try:
        with open('/proc/cpuinfo') as f:
            machine['cpu'] = next(l.split(':', 1)[1].strip() for l in f if l.startswith('model name'))
    except (OSError, StopIteration):
        pass
    import casadi
    machine['casadi'] = casadi.__version__
    with open(os.path.join(a.out, 'results.json'), 'w') as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(a.out, 'machine.json'), 'w') as f:
        json.dump(machine, f, indent=1)
    lines = ['machine: %s, %d cores, CasADi %s' % (machine['cpu'], machine['nproc'], machine['casadi']),
             '%-10s %4s %-5s %9s %9s %5s %11s %5s %7s %14s %14s %s' % (
                 'case', 'N', 'start', 'med[ms]', 'p99[ms]', 'iter', 'casadi[ms]', 'iter', 'ratio',
                 'objective', 'casadi_obj', 'same')]
    for r in rows:
        lines.append('%-10s %4d %-5s %9.2f %9.2f %5d %11.2f %5d %7.2f %14.6f %14.6f %s' % (
            r['case'], r['N'], 'warm' if r['warm'] else 'cold', r['median_ms'], r['p99_ms'],
            r['iterations'], r['casadi_median_ms'], r['casadi_iterations'], r['ratio'], r['objective'],
            r['casadi_objective'], 'yes' if r['same_problem'] else 'NO'))
    for case in ('straight', 'curve_r50', 's_curve'):
        for warm in (False, True):
            t = {r['N']: r['median_ms'] for r in rows if r['case'] == case and r['warm'] == warm}
            it = {r['N']: r['iterations'] for r in rows if r['case'] == case and r['warm'] == warm}
            if 50 in t and 100 in t:
                lines.append('%s %s: time(N=100)/time(N=50) = %.2f, per iteration %.2f' % (
                    case, 'warm' if warm else 'cold', t[100] / t[50],
                    (t[100] / it[100]) / (t[50] / it[50])))
    text = '\n'.join(lines) + '\n'
    with open(os.path.join(a.out, 'report.txt'), 'w') as f:
        f.write(text)
    print(text, end='')
    bad = [r for r in rows if not r['same_problem']]
    if bad:
        print('NOT THE SAME PROBLEM for %d cases (objectives differ or the peer left its spline window)'
              % len(bad))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
