#!/usr/bin/python3
"""The sweep machinery (coopdrive sweep: coopdrive_tools.sweep on Ray): the smoke
sweep (config/sweeps/smoke.yaml, 2 scenarios x 2 seeds) into a temporary
folder with a local Ray of 2 CPUs: 4 rows in summary.csv, each run's kpi.json,
done.json and run.log, summary.json's counts equal to the rows, the exit code
agreeing with the rows; a second invocation runs nothing (all 4 skipped, the
files untouched). Failed runs (a scenario that cannot start) are reported with
their log and do not stop the sweep. Bad sweep yamls exit 2 naming the key; the
shipped sweeps pass --check; a variant's config overrides land in a copy of
config/. No process of a run outlives the sweep. Run from the repository root:
.venv/tools/bin/python test/integration/test_sweep_smoke.py"""
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'python', 'coopdrive_tools')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
SWEEP = [sys.executable, '-m', 'coopdrive_tools', 'sweep']  # coopdrive sweep, with this test's Python
SMOKE = os.path.join(ROOT, 'config', 'sweeps', 'smoke.yaml')
from coopdrive_tools import sweep  # (the yaml checks and the config copy, without Ray)

ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))


def run_sweep(*args, timeout=900):
    p = subprocess.run(SWEEP + list(args) + ['--no-progress'], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, env=ENV, cwd=ROOT, timeout=timeout)
    return p.returncode, p.stdout


def load_json(path):
    with open(path) as f:
        return json.load(f)


def read_text(path):
    with open(path) as f:
        return f.read()


def processes_naming(path):
    """[(pid, command line)] of the processes whose command line names path."""
    out = []
    for d in os.listdir('/proc'):
        if d.isdigit() and int(d) != os.getpid():
            try:
                with open('/proc/%s/cmdline' % d, 'rb') as f:
                    cmd = f.read().replace(b'\0', b' ').decode(errors='replace')
            except OSError:
                continue
            if path in cmd:
                out.append((int(d), cmd))
    return out


def read_rows(out):
    with open(os.path.join(out, 'summary.csv'), newline='') as f:
        return list(csv.DictReader(f))


class SmokeSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_sweep_')
        cls.out = os.path.join(cls.tmp, 'smoke')
        with open(SMOKE) as f:
            cls.spec = yaml.safe_load(f)
        cls.rc1, cls.log1 = run_sweep(SMOKE, '--out', cls.out, '--workers', '2')
        print(cls.log1)
        cls.left = processes_naming(cls.out)  # the runs' roscore, nodes, SUMO: none may outlive the sweep
        for pid, _ in cls.left:  # ours (their logs are in our temporary folder): end them, then fail
            try:
                os.kill(pid, 9)
            except OSError:
                pass
        cls.rows1 = read_rows(cls.out) if os.path.isfile(os.path.join(cls.out, 'summary.csv')) else []
        cls.mtimes = {p: os.stat(p).st_mtime_ns for p in glob.glob(os.path.join(cls.out, 'runs', '*', '*', '*', '*'))}
        cls.rc2, cls.log2 = run_sweep(SMOKE, '--out', cls.out, '--workers', '2')
        print(cls.log2)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def expected_runs(self):
        scen = [os.path.basename(os.path.normpath(s)) for s in self.spec['scenarios']]
        variants = list(self.spec.get('variants') or {'default': {}})
        return {(s, v, str(seed)) for s in scen for v in variants for seed in self.spec['seeds']}

    def test_a_row_per_run_with_its_records(self):
        self.assertIn(self.rc1, (0, 1), self.log1)
        exp = self.expected_runs()
        self.assertEqual(len(exp), 4)
        self.assertEqual(len(self.rows1), 4, self.log1)
        self.assertEqual({(r['scenario'], r['variant'], r['seed']) for r in self.rows1}, exp)
        for r in self.rows1:
            d = os.path.join(self.out, 'runs', r['scenario'], r['variant'], r['seed'])
            self.assertNotEqual(r['status'], 'not_run', r)
            for f in ('kpi.json', 'done.json', 'run.log', 'fcd.xml'):
                self.assertTrue(os.path.isfile(os.path.join(d, f)), '%s: no %s\n%s' % (d, f, self.log1))
            kpi = load_json(os.path.join(d, 'kpi.json'))
            done = load_json(os.path.join(d, 'done.json'))
            self.assertEqual(kpi['scenario'], r['scenario'])
            self.assertEqual(str(done['exit_code']), r['exit_code'])
            self.assertEqual(done['args'][0], 'seed:=%s' % r['seed'])
            self.assertEqual(r['ok'], str(kpi['ok']))
            self.assertEqual(float(r['travel_time_s']), kpi['travel_time_s'])
            self.assertEqual(float(r['solve_p99_ms']), kpi['solve_time_ms']['p99'])
            self.assertEqual(r['status'], 'ok' if done['exit_code'] == 0 else 'failed')
            self.assertIn('coopdrive_tools run', read_text(os.path.join(d, 'run.log')))
        # the exit code is the rows' verdict; a failed run is named with its log
        self.assertEqual(self.rc1 == 0, all(r['status'] == 'ok' for r in self.rows1), self.log1)
        for r in self.rows1:
            if r['status'] != 'ok':
                self.assertIn(r['log'], self.log1)
        for name in ('aglosa_intersection.png', 'lam_lane_change.png', 'overview.png'):
            self.assertTrue(os.path.isfile(os.path.join(self.out, 'plots', name)), name)

    def test_no_process_of_a_run_left(self):
        self.assertEqual(self.left, [])

    def test_summary_json_counts_match_the_rows(self):
        summary = load_json(os.path.join(self.out, 'summary.json'))
        self.assertEqual(summary['runs'], len(self.rows1))
        n = 0
        for scen, by_var in summary['scenarios'].items():
            for var, e in by_var.items():
                rs = [r for r in self.rows1 if r['scenario'] == scen and r['variant'] == var]
                n += e['runs']
                self.assertEqual(e['runs'], len(rs))
                self.assertEqual(e['runs_failed'], sum(r['status'] == 'failed' for r in rs))
                self.assertEqual(e['runs_not_ok'], sum(r['ok'] != 'True' for r in rs))
                self.assertEqual(e['collisions'], sum(int(r['collisions']) for r in rs if r['collisions']))
                self.assertEqual(e['red_light_violations'],
                                 sum(int(r['red_light_violations']) for r in rs if r['red_light_violations']))
                tt = [float(r['travel_time_s']) for r in rs if r['travel_time_s']]
                self.assertEqual(e['travel_time_s']['n'], len(tt))
                self.assertAlmostEqual(e['travel_time_s']['min'], min(tt))
                self.assertAlmostEqual(e['travel_time_s']['max'], max(tt))
                ttc = sorted(float(r['min_ttc_s']) for r in rs if r['min_ttc_s'])
                self.assertAlmostEqual(e['min_ttc_s']['median'], (ttc[0] + ttc[-1]) / 2 if len(ttc) == 2 else ttc[0])
        self.assertEqual(n, 4)
        self.assertEqual(len(summary['failed']), sum(r['status'] == 'failed' for r in self.rows1))

    def test_second_invocation_runs_nothing(self):
        self.assertEqual(self.rc2, self.rc1, self.log2)
        self.assertIn('4 runs; 4 complete (skipped), 0 to run', self.log2)
        self.assertIn('this invocation ran 0', self.log2)
        self.assertNotIn('Ray', self.log2)  # not even started
        self.assertEqual(sum(os.path.basename(p) in ('kpi.json', 'done.json') for p in self.mtimes), 8)
        for p, t in self.mtimes.items():
            self.assertEqual(os.stat(p).st_mtime_ns, t, '%s was written again' % p)
        self.assertEqual(read_rows(self.out), self.rows1)


class FailedRuns(unittest.TestCase):
    def test_a_run_that_fails_is_reported_and_the_sweep_goes_on(self):
        tmp = tempfile.mkdtemp(prefix='coopdrive_sweep_fail_')
        try:
            scen = []
            for k in ('broken_a', 'broken_b'):  # an incomplete scenario.yaml: the loader refuses it before the launch
                os.makedirs(os.path.join(tmp, k))
                with open(os.path.join(tmp, k, 'scenario.yaml'), 'w') as f:
                    f.write('name: %s\nsumo_config: none.sumocfg\navs: []\n' % k)
                scen.append(os.path.join(tmp, k))
            spec = os.path.join(tmp, 'broken.yaml')
            with open(spec, 'w') as f:
                yaml.safe_dump({'name': 'broken', 'scenarios': scen, 'seeds': [3]}, f)
            out = os.path.join(tmp, 'out')
            rc, log = run_sweep(spec, '--out', out, '--workers', '2', '--no-plots', timeout=300)
            self.assertEqual(rc, 1, log)
            rows = read_rows(out)
            self.assertEqual([r['status'] for r in rows], ['failed', 'failed'], log)
            for r in rows:
                self.assertIn(r['log'], log)
                self.assertIn("missing key '%s/scenario.yaml.step_length'" % os.path.join(tmp, r['scenario']),
                              read_text(r['log']))
                self.assertNotEqual(r['exit_code'], '0')
            self.assertEqual(log.count('FAILED'), 2, log)
            # no kpi.json: not complete, run again next time
            rc, log = run_sweep(spec, '--out', out, '--check')
            self.assertEqual(rc, 0, log)
            self.assertIn('0 complete (skipped), 2 to run', log)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


class BadSweepYaml(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='coopdrive_sweep_bad_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def check(self, text, key):
        path = os.path.join(self.tmp, 'bad.yaml')
        with open(path, 'w') as f:
            f.write(text)
        out = os.path.join(self.tmp, 'out')
        rc, log = run_sweep(path, '--out', out, timeout=120)
        self.assertEqual(rc, 2, log)
        self.assertIn(key, log)
        self.assertFalse(os.path.exists(out), 'a bad sweep wrote %s' % out)

    def test_bad_yamls_exit_2_naming_the_key(self):
        ok = 'scenarios: [maps/aglosa_intersection]\nseeds: [1]\n'
        self.check('seeds: [1]\n', 'scenarios: missing')
        self.check('scenarios: [maps/no_such_scenario]\nseeds: [1]\n', 'scenarios[0]')
        self.check('scenarios: [maps/aglosa_intersection]\nseeds: [1, x]\n', 'seeds[1]')
        self.check('scenarios: [maps/aglosa_intersection]\nseeds: {from: 5, to: 1}\n', 'seeds.from')
        self.check(ok + 'seedz: [2]\n', 'seedz: unknown key')
        self.check(ok + 'variants:\n  v1: {args: {no_such_arg: 1}}\n', 'variants.v1.args.no_such_arg')
        self.check(ok + 'variants:\n  v1: {args: {seed: 4}}\n', 'variants.v1.args.seed')
        self.check(ok + 'variants:\n  v1: {argz: {advice: false}}\n', 'variants.v1.argz')
        self.check(ok + 'variants:\n  v1: {config: {planner: {solver: {no_such_key: 3}}}}\n',
                   'variants.v1.config.planner.solver.no_such_key')
        self.check(ok + 'variants:\n  v1: {config: {planner: {solver: {max_iterations: many}}}}\n',
                   'variants.v1.config.planner.solver.max_iterations')
        self.check(ok + 'variants:\n  v1: {config: {no_such_file: {a: 1}}}\n', 'variants.v1.config.no_such_file')
        self.check(ok + 'variants:\n  v1: {config: {v2x: {port_base: 40000}}}\n', 'variants.v1.config.v2x.port_base')
        self.check(ok + 'num_cpus: 0\n', 'num_cpus')
        self.check('scenarios: [maps/aglosa_intersection\n', 'not YAML')

    def test_shipped_sweeps_pass_check(self):
        files = sorted(glob.glob(os.path.join(ROOT, 'config', 'sweeps', '*.yaml')))
        self.assertGreaterEqual(len(files), 3)
        for path in files:
            rc, log = run_sweep(path, '--check', '--out', os.path.join(self.tmp, os.path.basename(path)), timeout=120)
            self.assertEqual(rc, 0, '%s: %s' % (path, log))

    def test_config_overrides_go_into_a_copy_of_config(self):
        path = os.path.join(self.tmp, 'cfg.yaml')
        with open(path, 'w') as f:
            f.write('scenarios: [maps/aglosa_intersection]\nseeds: [1]\nvariants:\n'
                    '  few_iter: {config: {planner: {solver: {max_iterations: 17}}, v2x: {channel: {loss: 0.25}}}}\n')
        spec = sweep.load_spec(path)
        runs = sweep.plan_runs(spec, os.path.join(self.tmp, 'out'))
        self.assertEqual(len(runs), 1)
        target = runs[0]['config_dir']
        sweep.write_config_copy(target, runs[0]['config'])
        sweep.write_config_copy(target, runs[0]['config'])  # a second task of the variant: no change, no error
        cfg_files = sorted(f for f in os.listdir(os.path.join(ROOT, 'config')) if f.endswith('.yaml'))
        self.assertEqual(sorted(f for f in os.listdir(target) if not f.startswith('.')), cfg_files)
        base = yaml.safe_load(read_text(os.path.join(ROOT, 'config', 'planner.yaml')))
        got = yaml.safe_load(read_text(os.path.join(target, 'planner.yaml')))
        self.assertEqual(got['solver']['max_iterations'], 17)
        base['solver']['max_iterations'] = 17
        self.assertEqual(got, base)
        self.assertEqual(yaml.safe_load(read_text(os.path.join(target, 'v2x.yaml')))['channel']['loss'], 0.25)
        self.assertEqual(read_text(os.path.join(target, 'dmm.yaml')),
                         read_text(os.path.join(ROOT, 'config', 'dmm.yaml')))


if __name__ == '__main__':
    if any(a.startswith('--gtest_output') for a in sys.argv):  # under rostest (sweep_smoke.test)
        import rosunit
        flag = '--gtest_output=xml:'
        result_file = next(a[len(flag):] for a in sys.argv if a.startswith(flag))
        suite = unittest.TestSuite(unittest.defaultTestLoader.loadTestsFromTestCase(c)
                                   for c in (BadSweepYaml, FailedRuns, SmokeSweep))
        result = rosunit.create_xml_runner('coopdrive', 'sweep_smoke', result_file).run(suite)
        rosunit.print_unittest_summary(result)
        sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
    else:
        unittest.main()
