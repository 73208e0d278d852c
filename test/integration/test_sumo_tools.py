#!/usr/bin/python3
"""Plain unittest (no ROS) of coopdrive red-lights (coopdrive_tools.sumo.red) and
coopdrive baseline (coopdrive_tools.sumo.baseline): the red-light counter on a small synthetic network
with hand-written fcd and tls records (red, amber, green, red-amber, standing,
a one-step jump past the internal lane, moveToXY oddities) and on a real SUMO
red runner; the SUMO baseline of maps/red_light (arrives, stops at the red
light, no violation, --merge-into keeps kpi.json's other keys); bad input.
Run from the repository root: .venv/tools/bin/python test/integration/test_sumo_tools.py"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RED_LIGHT = os.path.join(ROOT, 'maps', 'red_light')
from coopdrive_tools.sumo import red as red_violations

HAVE_SUMO = shutil.which('sumo') is not None
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))

# Two lanes a_0/a_1 (100 m, heading east) into J, internal lanes :J_0_0/:J_0_1
# (10 m), on to b_0/b_1; a_0 uses link 0, a_1 link 1 of the light J.
NET = """<net version="1.9">
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="10.00" shape="100.00,-1.60 110.00,-1.60"/>
        <lane id=":J_0_1" index="1" speed="13.89" length="10.00" shape="100.00,1.60 110.00,1.60"/>
    </edge>
    <edge id="a" from="A" to="J" priority="-1">
        <lane id="a_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
        <lane id="a_1" index="1" speed="13.89" length="100.00" shape="0.00,1.60 100.00,1.60"/>
    </edge>
    <edge id="b" from="J" to="B" priority="-1">
        <lane id="b_0" index="0" speed="13.89" length="100.00" shape="110.00,-1.60 210.00,-1.60"/>
        <lane id="b_1" index="1" speed="13.89" length="100.00" shape="110.00,1.60 210.00,1.60"/>
    </edge>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="10" state="GG"/>
        <phase duration="3" state="yy"/>
        <phase duration="30" state="rr"/>
    </tlLogic>
    <connection from="a" to="b" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="O"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":J_0_1" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from=":J_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
</net>
"""
# Written only on changes, as the counter must accept: the state at t is the last entry <= t.
TLS = [(0, 'GG'), (10, 'yG'), (13, 'rr'), (20, 'rG'), (30, 'uG'), (32, 'GG')]

# vehicle -> [(t, lane, pos, speed[, angle])]; fcd samples every 1 s.
TRACKS = {
    'green': [(4, 'a_0', 92, 10), (5, ':J_0_0', 2, 10), (6, 'b_0', 2, 10)],
    'amber': [(11, 'a_0', 95, 10), (12, ':J_0_0', 5, 10)],
    'at_change': [(12, 'a_0', 96, 8), (13, ':J_0_0', 4, 8)],  # the red of t = 13 counts at t = 13
    'red': [(14, 'a_0', 95, 10), (15, ':J_0_0', 5, 10), (16, 'b_0', 5, 10)],
    'jump': [(14, 'a_1', 97, 12), (15, 'b_1', 1, 12)],  # past the internal lane in one step
    'stand': [(t, 'a_0', 99.5, 0.0) for t in range(14, 34)] + [(34, ':J_0_0', 0.8, 1.5)],
    'other_link': [(21, 'a_1', 96, 10), (22, ':J_0_1', 6, 10)],  # link 1 is green while link 0 is red
    'flicker': [(24, 'a_0', 99, 5), (25, ':J_0_0', 0.3, 5), (26, 'a_0', 99.9, 5), (27, ':J_0_0', 0.5, 5)],
    'red_amber': [(30, 'a_0', 95, 10), (31, ':J_0_0', 5, 10)],
    'wrong_heading': [(16, 'a_0', 99, 10, 270.0), (17, ':J_0_0', 1, 10, 270.0)],  # moveToXY, not on a_0
    'gap': [(16, 'a_0', 95, 10), (18, 'b_0', 10, 10)],  # gone for a step (teleport)
    'too_far': [(16, 'a_0', 40, 10), (17, ':J_0_0', 1, 10)],  # 61 m in 1 s at 10 m/s
}


def write_fcd(path, tracks, t_end=40):
    steps = {t: [] for t in range(t_end + 1)}
    for vid, samples in tracks.items():
        for s in samples:
            t, lane, pos, speed = s[:4]
            angle = s[4] if len(s) > 4 else 90.0
            steps[t].append('<vehicle id="%s" x="0.00" y="0.00" angle="%.2f" type="car" speed="%.2f" pos="%.2f" '
                            'lane="%s" slope="0.00"/>' % (vid, angle, speed, pos, lane))
    with open(path, 'w') as f:
        f.write('<fcd-export>\n')
        for t in sorted(steps):
            f.write('    <timestep time="%.2f">%s</timestep>\n' % (t, ''.join(steps[t])))
        f.write('</fcd-export>\n')


def write_tls(path, entries, tl='J'):
    with open(path, 'w') as f:
        f.write('<tlsStates>\n')
        for t, state in entries:
            f.write('    <tlsState time="%.2f" id="%s" programID="0" phase="0" state="%s"/>\n' % (t, tl, state))
        f.write('</tlsStates>\n')


def run(command, *args):
    """coopdrive <command> args..., with this test's Python."""
    return subprocess.run([sys.executable, '-m', 'coopdrive_tools', command] + list(args),
                          capture_output=True, text=True, env=ENV, timeout=120)


class RedViolationsSynthetic(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='test_red_violations_')
        cls.net, cls.fcd, cls.tls = (os.path.join(cls.tmp, n) for n in ('j.net.xml', 'fcd.xml', 'tls.xml'))
        with open(cls.net, 'w') as f:
            f.write(NET)
        write_fcd(cls.fcd, TRACKS)
        write_tls(cls.tls, TLS)
        cls.r = red_violations.count_violations(cls.net, cls.fcd, cls.tls)
        cls.by_vehicle = {}
        for v in cls.r['violations']:
            cls.by_vehicle.setdefault(v['vehicle'], []).append(v)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_links_of_the_net(self):
        links = red_violations.load_links(self.net)
        self.assertEqual(links.tls, ['J'])
        (k,) = links.by_from_lane['a_1']
        self.assertEqual((k.to_lane, k.chain, k.tl, k.link_index), ('b_1', [':J_0_1'], 'J', 1))

    def test_crossing_at_red_is_counted_with_its_time_and_link(self):
        self.assertEqual(self.by_vehicle.get('red', []), [{'vehicle': 'red', 'time': 15.0, 'tl': 'J', 'link_index': 0,
                                                   'state': 'r', 'from_lane': 'a_0'}])
        # The state in force at the first sample past the line, an entry at that very time included.
        self.assertEqual([(v['time'], v['state']) for v in self.by_vehicle.get('at_change', [])], [(13.0, 'r')])

    def test_crossing_at_amber_or_green_is_not_counted(self):
        for vid in ('green', 'amber', 'other_link'):
            self.assertEqual(self.r['count_per_vehicle'][vid], 0, vid)

    def test_standing_before_the_line_is_not_counted(self):
        self.assertEqual(self.r['count_per_vehicle']['stand'], 0)

    def test_jump_past_the_internal_lane_uses_the_connection_to_the_next_lane(self):
        self.assertEqual([(v['time'], v['link_index'], v['from_lane']) for v in self.by_vehicle.get('jump', [])],
                         [(15.0, 1, 'a_1')])

    def test_red_amber_counts_as_red(self):
        self.assertEqual([v['state'] for v in self.by_vehicle.get('red_amber', [])], ['u'])

    def test_back_and_forth_over_the_line_is_one_crossing(self):
        self.assertEqual([v['time'] for v in self.by_vehicle.get('flicker', [])], [25.0])

    def test_transitions_it_cannot_judge_are_warnings_not_counts(self):
        for vid in ('wrong_heading', 'gap', 'too_far'):
            self.assertEqual(self.r['count_per_vehicle'][vid], 0, vid)
            self.assertTrue(any(w.startswith(vid + ' ') for w in self.r['warnings']), (vid, self.r['warnings']))
        self.assertEqual(len(self.r['warnings']), 3, self.r['warnings'])

    def test_totals(self):
        self.assertEqual(self.r['total'], 5)
        self.assertEqual(sorted(self.by_vehicle), ['at_change', 'flicker', 'jump', 'red', 'red_amber'])
        self.assertEqual(set(self.r['count_per_vehicle']), set(TRACKS))

    def test_vehicle_selection(self):
        r = red_violations.count_violations(self.net, self.fcd, self.tls, vehicles=['red', 'green', 'nobody'])
        self.assertEqual(r['count_per_vehicle'], {'green': 0, 'nobody': 0, 'red': 1})
        self.assertTrue(any('nobody' in w for w in r['warnings']))

    def test_cli_json(self):
        p = run('red-lights', self.net, self.fcd, self.tls, '--json', '--vehicles', 'red,jump')
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(out['total'], 2)
        self.assertEqual(out['count_per_vehicle'], {'jump': 1, 'red': 1})
        self.assertEqual(set(out['violations'][0]), {'vehicle', 'time', 'tl', 'link_index', 'state', 'from_lane'})

    def test_cli_bad_input_exits_2_naming_the_file(self):
        p = run('red-lights', self.net, os.path.join(self.tmp, 'missing_fcd.xml'), self.tls)
        self.assertEqual(p.returncode, 2)
        self.assertIn('missing_fcd.xml', p.stderr)
        # An fcd of another network: its lanes are unknown, which must not pass as "no violation".
        other = os.path.join(self.tmp, 'other_fcd.xml')
        write_fcd(other, {'x': [(0, 'in_W_0', 5, 10)]}, t_end=1)
        p = run('red-lights', self.net, other, self.tls)
        self.assertEqual(p.returncode, 2)
        self.assertIn('in_W_0', p.stderr)

    def test_no_state_known_is_a_warning(self):
        tls = os.path.join(self.tmp, 'late_tls.xml')
        write_tls(tls, [(14.5, 'rr')])  # nothing known at t = 5 (green) and 12, red from 14.5
        r = red_violations.count_violations(self.net, self.fcd, tls, vehicles=['green', 'amber', 'red'])
        self.assertEqual(r['count_per_vehicle'], {'amber': 0, 'green': 0, 'red': 1})
        self.assertEqual(sum('has no state' in w for w in r['warnings']), 2, r['warnings'])


@unittest.skipUnless(HAVE_SUMO, 'sumo is not on PATH')
class RedViolationsSumo(unittest.TestCase):
    def test_sumo_red_runner_is_counted(self):
        """SUMO drives one car through the red of maps/red_light (jmDriveAfterRedTime), one obeys it."""
        tmp = tempfile.mkdtemp(prefix='test_red_runner_')
        try:
            add = os.path.join(tmp, 'run.add.xml')
            with open(add, 'w') as f:
                f.write('<additional>\n'
                        '  <vType id="runner" jmDriveAfterRedTime="300" jmDriveAfterYellowTime="300"/>\n'
                        '  <vType id="obeys"/>\n'
                        '  <route id="r" edges="in_W out_E"/>\n'
                        '  <vehicle id="runner" type="runner" route="r" depart="0" departLane="0" departPos="189.6"'
                        ' departSpeed="13.89"/>\n'
                        '  <vehicle id="obeys" type="obeys" route="r" depart="0" departLane="0" departPos="150"'
                        ' departSpeed="13.89"/>\n'
                        '  <timedEvent type="SaveTLSStates" source="J1" dest="%s"/>\n'
                        '</additional>\n' % os.path.join(tmp, 'tls.xml'))
            net = os.path.join(RED_LIGHT, 'aglosa.net.xml')
            subprocess.run(['sumo', '-n', net, '--additional-files', add, '--fcd-output', os.path.join(tmp, 'fcd.xml'),
                            '--step-length', '0.1', '--end', '100', '--no-step-log', 'true', '--seed', '1'],
                           check=True, capture_output=True, env=ENV, timeout=60)
            r = red_violations.count_violations(net, os.path.join(tmp, 'fcd.xml'), os.path.join(tmp, 'tls.xml'))
            self.assertEqual(r['count_per_vehicle'], {'obeys': 0, 'runner': 1}, r)
            (v,) = r['violations']
            self.assertEqual((v['tl'], v['link_index'], v['from_lane'], v['state']), ('J1', 13, 'in_W_0', 'r'))
            self.assertTrue(12.0 < v['time'] < 57.0, v)  # link 13 is red from 12 s to 57 s
            self.assertEqual(r['warnings'], [])
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


@unittest.skipUnless(HAVE_SUMO, 'sumo is not on PATH')
class SumoBaseline(unittest.TestCase):
    SEED = 3

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='test_sumo_baseline_')
        cls.kpi_path = os.path.join(cls.tmp, 'kpi.json')
        cls.kpi_before = {'scenario': 'red_light', 'ok': True, 'stops': 0, 'travel_time_s': 80.5,
                          'per_av': {'av1': {'stops': 0, 'red_light_violations': 0}}, 'baseline': {'stale': True}}
        with open(cls.kpi_path, 'w') as f:
            json.dump(cls.kpi_before, f)
        cls.out = os.path.join(cls.tmp, 'out')
        cls.p = run('baseline', RED_LIGHT, '--out', cls.out, '--seed', str(cls.SEED),
                    '--merge-into', cls.kpi_path)
        with open(os.path.join(RED_LIGHT, 'scenario.yaml')) as f:
            cls.scenario = yaml.safe_load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.assertEqual(self.p.returncode, 0, self.p.stderr)
        with open(os.path.join(self.out, 'baseline.json')) as f:
            self.baseline = json.load(f)
        self.av = self.baseline['vehicles']['av1']

    def samples(self, vid):
        return [(t, v) for _, t, vs in red_violations.iter_fcd(os.path.join(self.out, 'baseline_fcd.xml'))
                for v in vs if v['id'] == vid]

    def test_outputs_and_seed(self):
        for n in ('baseline_fcd.xml', 'baseline_tls_states.xml', 'baseline.json'):
            self.assertTrue(os.path.getsize(os.path.join(self.out, n)) > 0, n)
        self.assertEqual(self.baseline['seed'], self.SEED)
        self.assertEqual(self.av['vehicle'], 'baseline_av1')
        self.assertEqual(json.loads(self.p.stdout), self.baseline)

    def test_inserted_as_the_stack_inserts_the_av(self):
        av = self.scenario['avs'][0]
        t, first = self.samples('baseline_av1')[0]
        # At the run's t = 0: SUMO's begin (0) + two steps, when the AV's plant starts.
        self.assertAlmostEqual(t, 2 * self.scenario['step_length'], places=6)
        self.assertEqual(first['lane'], '%s_%d' % (av['route'][0], av['depart_lane']))
        self.assertAlmostEqual(float(first['pos']), av['depart_pos'], places=1)
        self.assertAlmostEqual(float(first['speed']), av['depart_speed'], places=1)

    def test_background_traffic_is_kept(self):
        ids = {v['id'] for _, _, vs in red_violations.iter_fcd(os.path.join(self.out, 'baseline_fcd.xml')) for v in vs}
        self.assertTrue(any(i.startswith('east') for i in ids), sorted(ids)[:10])

    def test_arrives_within_the_duration_after_the_red(self):
        self.assertTrue(self.av['arrived'])
        self.assertGreater(self.av['travel_time'], 57.0)  # not before its light turns green
        self.assertLess(self.av['travel_time'], self.scenario['duration'])

    def test_stops_at_the_red_light_without_violation(self):
        self.assertGreaterEqual(self.av['stops'], 1)
        self.assertEqual(self.av['red_violations'], 0)
        standing = [(t, v) for t, v in self.samples('baseline_av1') if float(v['speed']) < 0.1]
        self.assertTrue(standing)
        for t, v in standing:  # before the stop line of in_W (689.6 m), while red
            self.assertEqual(v['lane'], 'in_W_0')
            self.assertGreater(float(v['pos']), 689.6 - 10.0)
            self.assertLess(t, 57.5)

    def test_max_accel_is_that_of_the_krauss_car(self):
        self.assertGreater(self.av['max_long_accel'], 1.0)  # it brakes for the red
        self.assertLessEqual(self.av['max_long_accel'], 4.5 + 1e-6)  # DEFAULT_VEHTYPE decel: no emergency braking

    def test_merge_into_keeps_the_other_keys(self):
        with open(self.kpi_path) as f:
            kpi = json.load(f)
        self.assertEqual(kpi['baseline'], self.baseline)
        del kpi['baseline']
        before = dict(self.kpi_before)
        del before['baseline']
        self.assertEqual(kpi, before)
        self.assertEqual([n for n in os.listdir(self.tmp) if n.startswith('.')], [])  # no temporary file left


class RedLightCopy(unittest.TestCase):
    """A copy of maps/red_light in a temporary folder; self.sc its scenario.yaml, write() puts it back."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='test_sumo_tools_red_light_')
        self.folder = os.path.join(self.tmp, 'scenario')
        shutil.copytree(RED_LIGHT, self.folder)
        with open(os.path.join(self.folder, 'scenario.yaml')) as f:
            self.sc = yaml.safe_load(f)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write(self, sc):
        with open(os.path.join(self.folder, 'scenario.yaml'), 'w') as f:
            yaml.safe_dump(sc, f)


class SumoBaselineDepart(RedLightCopy):
    """After a warm-up, each baseline car departs when its AV does: SUMO time begin +
    warmup + two steps + its depart; SUMO's own free / base; the scenario read by
    the stack's loader (a typo is the loader's error)."""

    def run_baseline(self):
        self.write(self.sc)
        return run('baseline', self.folder, '--out', os.path.join(self.tmp, 'out'))

    def test_departs_after_the_warmup_at_its_depart(self):
        self.sc['warmup'] = 20.0
        self.sc['avs'][0]['depart'] = 5.0
        self.sc['avs'][0]['depart_pos'] = 'base'
        p = self.run_baseline()
        self.assertEqual(p.returncode, 0, p.stderr)
        fcd = os.path.join(self.tmp, 'out', 'baseline_fcd.xml')
        samples = [(t, v) for _, t, vs in red_violations.iter_fcd(fcd) for v in vs if v['id'] == 'baseline_av1']
        self.assertTrue(samples)
        t, first = samples[0]
        self.assertAlmostEqual(t, 20.0 + 2 * self.sc['step_length'] + 5.0, places=6)
        self.assertAlmostEqual(float(first['pos']), 5.0, delta=0.15)  # base: SUMO's vType length (5 m), whole on the lane
        with open(os.path.join(self.tmp, 'out', 'baseline.json')) as f:
            self.assertAlmostEqual(json.load(f)['depart']['av1'], 25.2, places=6)

    def test_a_typo_is_the_loaders_error(self):
        self.sc['warmpu'] = 20.0
        p = self.run_baseline()
        self.assertEqual(p.returncode, 2)
        self.assertIn("unknown key 'warmpu' (did you mean 'warmup'?)", p.stderr)


class SumoBaselineBadInput(RedLightCopy):
    def check_exit_2(self, *names):
        p = run('baseline', self.folder, '--out', os.path.join(self.tmp, 'out'))
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        for n in names:
            self.assertIn(n, p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'out', 'baseline.json')))

    def test_missing_top_level_key(self):
        del self.sc['duration']
        self.write(self.sc)
        self.check_exit_2(os.path.join(self.folder, 'scenario.yaml'), "missing key", ".duration'")

    def test_missing_av_key(self):
        del self.sc['avs'][0]['route']
        self.write(self.sc)
        self.check_exit_2('scenario.yaml', "missing key", "avs[0].route'")

    def test_wrong_type(self):
        self.sc['step_length'] = 'fast'
        self.write(self.sc)
        self.check_exit_2('scenario.yaml', ".step_length' has the wrong type")

    def test_missing_sumo_config(self):
        os.remove(os.path.join(self.folder, 'aglosa.sumocfg'))
        self.check_exit_2('aglosa.sumocfg')

    def test_no_scenario_folder(self):
        p = run('baseline', os.path.join(self.tmp, 'nowhere'), '--out', os.path.join(self.tmp, 'out'))
        self.assertEqual(p.returncode, 2)
        self.assertIn('scenario.yaml', p.stderr)

    def test_unreadable_kpi_json(self):
        bad = os.path.join(self.tmp, 'kpi.json')
        with open(bad, 'w') as f:
            f.write('{not json')
        p = run('baseline', self.folder, '--out', os.path.join(self.tmp, 'out'), '--merge-into', bad)
        self.assertEqual(p.returncode, 2)
        self.assertIn('kpi.json', p.stderr)
        with open(bad) as f:
            self.assertEqual(f.read(), '{not json')  # untouched


class ScenarioInfo(RedLightCopy):
    """The Python tools read scenario.yaml through the stack's own loader (scenario_info):
    one schema; a bad file is the loader's message."""

    def test_the_scenario_as_the_stack_reads_it(self):
        from coopdrive_tools import scenario as scenario_info
        sc = scenario_info.load(os.path.join(ROOT, 'maps', 'bologna_acosta'), net=True)
        self.assertEqual(sc['name'], 'bologna_acosta')
        self.assertTrue(sc['baseline'])
        self.assertEqual(sc['warmup'], 300.0)  # its morning peak flows when av1 enters
        self.assertAlmostEqual(sc['start_time'], 300.2, places=9)
        self.assertTrue(sc['sumo_config'].endswith('/maps/bologna_acosta/run.sumocfg'))
        av = sc['avs'][0]
        self.assertEqual((av['id'], av['depart_lane'], av['depart_pos'], av['depart']), ('av1', 1, 100.0, 0.0))
        self.assertFalse(av['depart_lane_best'])

    def test_best_is_resolved_with_the_net_only(self):
        from coopdrive_tools import scenario as scenario_info
        self.sc['avs'][0]['depart_lane'] = 'best'
        self.sc['avs'][0]['depart_pos'] = 'free'
        self.write(self.sc)
        plain = scenario_info.load(self.folder)
        self.assertIsNone(plain['avs'][0]['depart_lane'])
        self.assertTrue(plain['avs'][0]['depart_lane_best'])
        self.assertEqual(plain['avs'][0]['depart_pos'], 'free')
        self.assertEqual(scenario_info.load(self.folder, net=True)['avs'][0]['depart_lane'], 0)
        self.sc['avs'][0]['route'] = ['nowhere']
        self.write(self.sc)
        with self.assertRaises(scenario_info.InputError) as e:
            scenario_info.load(self.folder, net=True)
        self.assertIn("avs[0].route[0]: unknown route edge 'nowhere'", str(e.exception))

    def test_the_tool_says_how_it_is_used(self):
        from coopdrive_tools import cpp as cpp_tool
        tool = cpp_tool.find('scenario_info')
        p = subprocess.run([tool, '--help'], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0)
        self.assertIn('usage: scenario_info', p.stdout)
        self.assertEqual(p.stderr, '')
        self.assertEqual(subprocess.run([tool], capture_output=True).returncode, 2)
        self.assertEqual(subprocess.run([tool, RED_LIGHT, '--nett'], capture_output=True).returncode, 2)
        self.assertEqual(subprocess.run([tool, '/nonexistent'], capture_output=True).returncode, 1)


class RunFolder(unittest.TestCase):
    """out/<name> belongs to one scenario folder: a second folder with the same name: is
    refused before anything runs, naming both, instead of overwriting the first one's run."""

    def test_a_folder_of_another_scenario_with_the_same_name_is_refused(self):
        tmp = tempfile.mkdtemp(prefix='test_run_folder_')
        try:
            other = os.path.join(tmp, 'elsewhere', 'red_light')
            out = os.path.join(tmp, 'out')
            os.makedirs(os.path.join(out, 'red_light'))
            with open(os.path.join(out, 'red_light', '.scenario'), 'w') as f:
                f.write(other + '\n')
            with open(os.path.join(out, 'red_light', 'kpi.json'), 'w') as f:
                f.write('{"scenario": "red_light"}')
            env = {k: v for k, v in ENV.items() if k != 'RUN_DIR'}
            env['OUT_DIR'] = out
            p = subprocess.run([sys.executable, '-m', 'coopdrive_tools', 'run', RED_LIGHT], capture_output=True,
                               text=True, env=env, timeout=120)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn('holds a run of %s' % other, p.stderr)
            self.assertIn("'red_light'", p.stderr)
            with open(os.path.join(out, 'red_light', 'kpi.json')) as f:
                self.assertEqual(f.read(), '{"scenario": "red_light"}')  # the other's run untouched
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    if any(a.startswith('--gtest_output') for a in sys.argv):  # under rostest (sumo_tools.test)
        # rostest.rosrun loads one TestCase (or a name, which catkin's devel
        # relay hides): hand rosunit's XML runner the whole suite instead.
        import rosunit
        flag = '--gtest_output=xml:'
        result_file = next(a[len(flag):] for a in sys.argv if a.startswith(flag))
        # Every TestCase of this file (a hand-kept list left SumoBaselineDepart and ScenarioInfo
        # out). From globals(): catkin's devel relay execs this file in a namespace of its own,
        # so sys.modules['__main__'] is the relay, without these classes.
        cases = [c for c in list(globals().values())
                 if isinstance(c, type) and issubclass(c, unittest.TestCase) and c is not unittest.TestCase]
        suite = unittest.TestSuite(unittest.defaultTestLoader.loadTestsFromTestCase(c) for c in cases)
        result = rosunit.create_xml_runner('coopdrive', 'sumo_tools', result_file).run(suite)
        rosunit.print_unittest_summary(result)
        sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
    else:
        unittest.main()
