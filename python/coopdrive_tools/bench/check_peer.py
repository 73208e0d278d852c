"""The benchmark's peer still solves the planner's OCP (part of make test, no timing).

Exports the bench problems with planner_bench, solves three of them once with
coopdrive (planner_bench) (each backend) and once with the CasADi peer (casadi_peer.py), and
fails when the objectives differ by more than 1e-6 relative (either of
coopdrive's backends against the peer), when either
solver fails, or when the peer left its spline windows. A change to the OCP
(a term, a bound, an OcpInstance field) that the peer does not follow makes
this fail in CI instead of in the next `make bench` nobody runs.

Writes a JUnit file (--junit) with one test case per problem, which
`make test` counts."""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from xml.sax.saxutils import escape, quoteattr

from coopdrive_tools.bench.casadi_peer import Peer  # noqa: E402
from coopdrive_tools import ROOT  # noqa: E402
from coopdrive_tools.bench.run import add_problem_args, ours, same_problem  # noqa: E402

# One per road and start: the curvature bound (curve), both signs of curvature
# and a cold start (S-curve), the plain problem warm (straight).
CASES = ['curve_r50/N25/warm', 's_curve/N25/cold', 'straight/N25/warm']


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_problem_args(ap)
    ap.add_argument('--urdf', default=os.path.join(ROOT, 'urdf', 'vehicle.urdf'))
    ap.add_argument('--junit', help='write a JUnit XML result here')
    ap.add_argument('--cases', nargs='+', default=CASES)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        problems_file = os.path.join(tmp, 'problems.json')
        subprocess.run([a.bin, '--config', a.config, '--roads', a.roads, '--urdf', a.urdf,
                        '--export', problems_file], check=True, capture_output=True)
        with open(problems_file) as f:
            problems = {p['name']: p for p in json.load(f)}
    results = []
    for name, backend in [(c, b) for c in a.cases for b in ('sqp_hpipm', 'ipopt')]:
        t0 = time.time()
        failure = None
        try:
            if name not in problems:
                raise RuntimeError('no exported problem %s (have %s)' % (name, sorted(problems)))
            _, it, obj = ours(a.bin, a.config, a.roads, name, 1, urdf=a.urdf, backend=backend)[name]
            _, pit, pobj, ok, in_windows = Peer(problems[name]).solve()
            line = '%s: coopdrive (%s) %.9f (%d it), CasADi peer %.9f (%d it)' % (
                name, backend, obj, it, pobj, pit)
            if not ok:
                failure = line + ': the peer did not converge'
            elif not same_problem(obj, pobj, in_windows):
                failure = line + (': objectives differ' if in_windows else ': the peer left its spline windows')
                failure += ' (the peer no longer solves the planner\'s OCP: update coopdrive_tools.bench.casadi_peer'
                failure += ' and the export in bench/planner_bench.cpp)'
        except Exception as e:  # noqa: BLE001 - reported as the test's failure
            line, failure = name, '%s: %s' % (name, e)
        print(('FAIL ' + failure) if failure else ('ok   ' + line), flush=True)
        results.append((name + ' ' + backend, time.time() - t0, failure))
    failed = sum(1 for r in results if r[2])
    print('%d passed, %d failed' % (len(results) - failed, failed))
    if a.junit:
        os.makedirs(os.path.dirname(os.path.abspath(a.junit)), exist_ok=True)
        with open(a.junit, 'w') as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
            f.write('<testsuite name="bench_peer" tests="%d" failures="%d" errors="0">\n' % (len(results), failed))
            for name, dt, failure in results:
                f.write('  <testcase classname="bench_peer" name=%s time="%.3f">' % (quoteattr(name), dt))
                if failure:
                    f.write('<failure message=%s>%s</failure>' % (quoteattr(failure), escape(failure)))
                f.write('</testcase>\n')
            f.write('</testsuite>\n')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
