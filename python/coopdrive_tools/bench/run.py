"""make bench: coopdrive's planner solve, both backends (SQP + HPIPM, the
default; Ipopt, the reference) timed by Google Benchmark in planner_bench, and
the identical OCP in CasADi + Ipopt (coopdrive_tools.bench.casadi_peer) and in acados, SQP
converged and SQP-RTI (coopdrive_tools.bench.acados_peer, in its own venv), side by side in
one script on the same exported problems.

Protocol (../shared/BENCHMARKS.md):
- rounds: each round times every case on every side; the order of the sides
  alternates from one round to the next;
- the first repetition of each case in each process / round is dropped
  (first touch of the solver's memory);
- per case and round the paired ratio median(ours) / median(peer); the
  report gives the median of those ratios and their range over the rounds;
- iteration counts of every side, and the objectives. The problem's optimum
  comes from one more, untimed, CasADi + Ipopt solve at tol 1e-10; coopdrive's
  SQP and acados' converged SQP (both tol 1e-8) must reach it to 1e-6
  (relative), and the two Ipopts (coopdrive's and CasADi's, both at the
  config's tol 1e-6) each other. Otherwise the case is not the same problem
  and the script exits 1. (An Ipopt at tol 1e-6 can stop up to ~1e-6 above
  the optimum where many bounds are active: "ipopt_excess" in results.json.)

Writes out/bench/results.json (one row per case), report.txt, machine.json."""
import argparse
import json
import os
import platform
import subprocess
import sys

import numpy as np

from coopdrive_tools.bench.casadi_peer import Peer  # noqa: E402

from coopdrive_tools import ROOT

REFERENCE_TOL = 1e-10  # [-] Ipopt tol of the untimed reference solve that decides "same problem"
SIDES = ('sqp', 'ipopt', 'casadi', 'acados', 'acados_rti')
ACADOS_PY = os.path.join(ROOT, '.venv', 'acados', 'bin', 'python')
PLANNER_BENCH = os.path.join(ROOT, 'build', 'coopdrive', 'devel', 'lib', 'coopdrive', 'planner_bench')
BACKEND = {'sqp': 'sqp_hpipm', 'ipopt': 'ipopt'}


def percentile(v, q):
    return float(np.percentile(np.array(v), q))


def same_problem(obj, pobj, in_windows, rel=1e-6):
    """Two solvers solved the same OCP: the objectives agree to `rel` relative
    (Ipopt relaxes its bounds by 1e-8 and stops at tol 1e-6: on the curves,
    where the lateral comfort speed bound is active, it ends 2e-8 below the
    SQP), and the peer's spline windows held the solution."""
    return abs(obj - pobj) <= rel * max(1.0, abs(pobj)) and in_windows


def ours(bin_, config, roads, name, reps, urdf=None, backend=None):
    """Times one case (regex `name`, '.*' for all) in one planner_bench process.
    Returns {case: (times_ms without the first repetition, iterations, objective)}."""
    cmd = [bin_, '--config', config, '--roads', roads] + (['--urdf', urdf] if urdf else []) + \
        (['--backend', backend] if backend else []) + \
        ['--benchmark_filter=^%s/' % name, '--benchmark_repetitions=%d' % reps, '--benchmark_format=json']
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)['benchmarks'] if b.get('run_type') == 'iteration']
    if not runs or any(b.get('error_occurred') for b in runs):
        raise RuntimeError('coopdrive (%s) failed on %s: %s' % (backend, name, runs[:1]))
    res = {}
    for b in runs:
        case = b['run_name'].rsplit('/iterations:', 1)[0]
        t, _, _ = res.get(case, ([], 0, 0.0))
        t.append(b['real_time'])
        res[case] = (t, int(b['iterations']), b['objective'])
    return {c: (t[1:] if len(t) > 1 else t, it, obj) for c, (t, it, obj) in res.items()}


def acados(problems_file, reps, rti, build_dir, out_dir):
    """One round of the acados peer (coopdrive_tools.bench.acados_peer in .venv/acados, its own
    CasADi): {case: (times_ms without the first solve, iterations, objective, converged)}."""
    out = os.path.join(out_dir, 'acados_round%s.json' % ('_rti' if rti else ''))
    cmd = [ACADOS_PY, '-m', 'coopdrive_tools.bench.acados_peer', '--problems', problems_file, '--reps', str(reps), '--drop-first',
           '--build-dir', build_dir, '--out', out] + (['--rti'] if rti else [])
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError('acados peer failed:\n%s' % (p.stdout[-2000:] + p.stderr[-3000:]))
    with open(out) as f:
        res = json.load(f)
    return {n: (r['ms_all'], r['iterations'], r['objective'], r['converged']) for n, r in res.items()}


def add_problem_args(ap):
    """--bin, --config, --roads: what planner_bench exports the problems from (the build tree's
    planner_bench, the shipped planner.yaml and demo roads by default)."""
    ap.add_argument('--bin', default=PLANNER_BENCH, help='planner_bench (default: the build tree\'s)')
    ap.add_argument('--config', default=os.path.join(ROOT, 'config', 'planner.yaml'))
    ap.add_argument('--roads', default=os.path.join(ROOT, 'maps', 'demo_roads'))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_problem_args(ap)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--reps', type=int, default=40, help='solves per case per round and side (+1 dropped)')
    ap.add_argument('--jit', action='store_true',
                    help='CasADi peer with JIT-compiled derivatives (about 6 minutes of gcc per case here)')
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    problems_file = os.path.join(a.out, 'problems.json')
    subprocess.run([a.bin, '--config', a.config, '--roads', a.roads, '--export', problems_file], check=True)
    with open(problems_file) as f:
        problems = json.load(f)
    names = [p['name'] for p in problems]
    peers = {p['name']: Peer(p, jit=a.jit) for p in problems}
    build_dir = os.path.join(a.out, 'acados_build')  # generated solvers, one per shape, kept between runs
    samples = {n: {s: [] for s in SIDES} for n in names}  # per side: a list of rounds, each a list of ms
    meta = {n: {} for n in names}
    for r in range(a.rounds):
        order = SIDES if r % 2 == 0 else tuple(reversed(SIDES))
        for side in order:
            if side in ('acados', 'acados_rti'):
                res = acados(problems_file, a.reps, side == 'acados_rti', build_dir, a.out)
                for n in names:
                    t, it, obj, ok = res[n]
                    if not ok:
                        raise RuntimeError('%s failed on %s' % (side, n))
                    samples[n][side].append(t)
                    meta[n][side] = (it, obj)
            elif side == 'casadi':
                for n in names:
                    pt = []
                    for i in range(a.reps + 1):
                        ms, pit, pobj, ok, in_windows = peers[n].solve()
                        if not ok:
                            raise RuntimeError('CasADi failed on %s' % n)
                        if i > 0:
                            pt.append(ms)
                    samples[n]['casadi'].append(pt)
                    meta[n]['casadi'] = (pit, pobj, in_windows)
            else:
                res = ours(a.bin, a.config, a.roads, '.*', a.reps + 1, backend=BACKEND[side])
                for n in names:
                    t, it, obj = res[n]
                    samples[n][side].append(t)
                    meta[n][side] = (it, obj)
        print('round %d/%d done (order %s)' % (r + 1, a.rounds, ', '.join(order)), flush=True)
    rows = []
    for p in problems:
        n = p['name']
        s = samples[n]
        flat = {side: [x for rnd in s[side] for x in rnd] for side in SIDES}

        def paired(num, den):
            rs = [np.median(x) / np.median(y) for x, y in zip(s[num], s[den])]
            return float(np.median(rs)), float(np.min(rs)), float(np.max(rs))
        it, obj = meta[n]['sqp']
        iit, iobj = meta[n]['ipopt']
        pit, pobj, in_windows = meta[n]['casadi']
        ait, aobj = meta[n]['acados']
        rit, robj = meta[n]['acados_rti']
        # The problem's optimum: the peer once more, untimed, at Ipopt tol 1e-10. The two
        # converged SQPs (tol 1e-8) are held to it; the two Ipopts (tol 1e-6, which stop up
        # to ~1e-6 relative above the optimum where many bounds are active) to each other.
        _, _, ref, ref_ok, ref_windows = Peer(p, tol=REFERENCE_TOL).solve()
        same = (ref_ok and same_problem(obj, ref, ref_windows) and same_problem(aobj, ref, True) and
                same_problem(iobj, pobj, in_windows))
        row = {'N': p['N'], 'case': p['road'], 'warm': p['warm'], 'samples': len(flat['sqp'])}
        for side, label in (('sqp', ''), ('ipopt', 'ipopt_'), ('casadi', 'casadi_'), ('acados', 'acados_'),
                            ('acados_rti', 'rti_')):
            row[label + 'median_ms'] = float(np.median(flat[side]))
            row[label + 'p99_ms'] = percentile(flat[side], 99)
        row.update({'max_ms': float(np.max(flat['sqp'])), 'iterations': it, 'objective': obj,
                    'ipopt_iterations': iit, 'ipopt_objective': iobj,
                    'casadi_iterations': pit, 'casadi_objective': pobj,
                    'acados_iterations': ait, 'acados_objective': aobj, 'reference_objective': ref,
                    'ipopt_excess': (iobj - ref) / max(1.0, abs(ref)),
                    # SQP-RTI: one iteration per call from the same start, not converged
                    'rti_suboptimality': (robj - aobj) / max(1.0, abs(aobj)), 'same_problem': bool(same)})
        row['ratio_acados'], row['ratio_acados_min'], row['ratio_acados_max'] = paired('sqp', 'acados')
        row['ratio_rti'], row['ratio_rti_min'], row['ratio_rti_max'] = paired('sqp', 'acados_rti')
        row['ratio'], row['ratio_min'], row['ratio_max'] = paired('sqp', 'casadi')
        row['ratio_ipopt'], row['ratio_ipopt_min'], row['ratio_ipopt_max'] = paired('sqp', 'ipopt')
        rows.append(row)
    machine = {'nproc': os.cpu_count(), 'cpu': platform.processor() or '', 'python': platform.python_version()}
    try:
        with open('/proc/cpuinfo') as f:
            machine['cpu'] = next(l.split(':', 1)[1].strip() for l in f if l.startswith('model name'))
    except (OSError, StopIteration):
        pass
    import casadi
    machine['casadi'] = casadi.__version__
    machine['casadi_jit'] = a.jit
    machine['rounds'], machine['reps'] = a.rounds, a.reps
    with open(os.path.join(a.out, 'results.json'), 'w') as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(a.out, 'machine.json'), 'w') as f:
        json.dump(machine, f, indent=1)
    lines = ['machine: %s, %d cores, CasADi %s%s; %d rounds x %d solves per side and case' % (
        machine['cpu'], machine['nproc'], machine['casadi'], ' (JIT)' if a.jit else ' (SX, no JIT)',
        a.rounds, a.reps),
        'sqp = coopdrive SQP + HPIPM (default); ipopt = coopdrive on Ipopt 3.11; casadi = CasADi + Ipopt;',
        'acados = acados SQP + HPIPM converged (tol 1e-8); rti = acados SQP-RTI (one iteration, its',
        'objective\'s excess over the converged one in "rti_subopt"). Times in ms (median, p99);',
        'ratios = sqp / other, the median of the per-round paired ratios [min, max].',
        '%-10s %4s %-5s %7s %7s %2s | %7s %2s | %8s %2s | %7s %2s | %6s %8s | %-17s | %-17s | %-17s | %s' % (
            'case', 'N', 'start', 'sqp', 'p99', 'it', 'ipopt', 'it', 'casadi', 'it', 'acados', 'it',
            'rti', 'rti_sub', 'sqp/acados', 'sqp/rti', 'sqp/ipopt', 'same')]
    for r in rows:
        lines.append('%-10s %4d %-5s %7.3f %7.3f %2d | %7.3f %2d | %8.3f %2d | %7.3f %2d | %6.3f %8.1e | '
                     '%5.2f [%4.2f,%4.2f] | %5.2f [%4.2f,%4.2f] | %5.2f [%4.2f,%4.2f] | %s' % (
                         r['case'], r['N'], 'warm' if r['warm'] else 'cold', r['median_ms'], r['p99_ms'],
                         r['iterations'], r['ipopt_median_ms'], r['ipopt_iterations'], r['casadi_median_ms'],
                         r['casadi_iterations'], r['acados_median_ms'], r['acados_iterations'],
                         r['rti_median_ms'], r['rti_suboptimality'],
                         r['ratio_acados'], r['ratio_acados_min'], r['ratio_acados_max'],
                         r['ratio_rti'], r['ratio_rti_min'], r['ratio_rti_max'],
                         r['ratio_ipopt'], r['ratio_ipopt_min'], r['ratio_ipopt_max'],
                         'yes' if r['same_problem'] else 'NO'))
    for case in ('straight', 'curve_r50', 's_curve', 'red_light'):
        for warm in (False, True):
            t = {r['N']: r['median_ms'] for r in rows if r['case'] == case and r['warm'] == warm}
            if 50 in t and 100 in t:
                ta = {r['N']: r['acados_median_ms'] for r in rows if r['case'] == case and r['warm'] == warm}
                lines.append('%s %s: time(N=100)/time(N=50) sqp %.2f, acados %.2f' % (
                    case, 'warm' if warm else 'cold', t[100] / t[50], ta[100] / ta[50]))
    lines.append('coopdrive Ipopt (tol 1e-6) above the optimum (untimed peer at tol 1e-10): max %.1e relative'
                 % max(r['ipopt_excess'] for r in rows))
    text = '\n'.join(lines) + '\n'
    with open(os.path.join(a.out, 'report.txt'), 'w') as f:
        f.write(text)
    print(text, end='')
    bad = [r for r in rows if not r['same_problem']]
    if bad:
        print('NOT THE SAME PROBLEM for %d cases (objectives differ by > 1e-6 or the peer left its spline window)'
              % len(bad))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
