#!/usr/bin/python3
"""Bad input at every entry point (issue 11 section 4), table-driven: each row
builds one bad case in a temp folder (a copy of a small shipped scenario,
config dir or bag, mutated), runs the user's entry point on it
(coopdrive run, coopdrive replay) and asserts what the user
gets: exit status != 0; exactly one message line on stderr from the script
("run_scenario: ..." / "replay_glosa: ...") that names the file and the key or
line (a regex per row; a run that started and failed: the verdict line of
coopdrive_tools.verdict instead); no node killed by a signal (no core dump) in
roslaunch.log and no core file; no kpi.json presented as a result (none, or
one with "ok": false).

  .venv/tools/bin/python test/integration/test_bad_input.py [-k name]   # unittest
  .venv/tools/bin/python test/integration/test_bad_input.py --survey    # print what each case shows, no asserts

COOPDRIVE_SETUP names the setup.bash the runner sources (coopdrive_tools.procs.ros_environment)."""
import concurrent.futures
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
REPLAY = [sys.executable, '-m', 'coopdrive_tools', 'replay']  # coopdrive replay, with this test's Python
MAPS = os.path.join(ROOT, 'maps')
BAG = os.path.join(ROOT, 'test', 'data', 'glosa_griesheim.bag')
PCAP = os.path.join(ROOT, 'test', 'data', 'glosa_griesheim.pcap')
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):  # each run picks its own
    ENV.pop(k, None)
TIMEOUT = 180  # [s] per run: a start failure takes a few seconds; this only stops a hang
WORKERS = 2    # runs at once (a 2-core machine)


# ---- mutations: each takes the case folder (a copy of the base) -------------------------

def edit(rel, old, new, count=1):
    """Replace `old` by `new` in <case>/<rel> (must occur)."""
    def f(d):
        p = os.path.join(d, rel)
        text = open(p).read()
        if old not in text:
            raise AssertionError('test setup: %r not in %s' % (old, p))
        open(p, 'w').write(text.replace(old, new, count))
    return f


def write(rel, text):
    def f(d):
        open(os.path.join(d, rel), 'w').write(text)
    return f


def truncate(rel, fraction):
    def f(d):
        p = os.path.join(d, rel)
        size = os.path.getsize(p)
        with open(p, 'r+b') as fh:
            fh.truncate(int(size * fraction))
    return f


def bag_with_other_topics(rel):
    """A valid bag of std_msgs/String on /chatter only."""
    def f(d):
        import rosbag
        import rospy
        from std_msgs.msg import String
        with rosbag.Bag(os.path.join(d, rel), 'w') as b:
            for i in range(10):
                b.write('/chatter', String(data='hello %d' % i), rospy.Time(1 + i))
    return f


def bag_wrong_type(rel):
    """/av1/v2x/raw present, but of type std_msgs/String."""
    def f(d):
        import rosbag
        import rospy
        from std_msgs.msg import String
        with rosbag.Bag(os.path.join(d, rel), 'w') as b:
            for i in range(10):
                b.write('/av1/v2x/raw', String(data='x'), rospy.Time(1 + i))
    return f


# ---- the table ----------------------------------------------------------------------------
# (name, entry, base, mutations, args, regex on the one message line)
#   entry 'run': coopdrive run <case>/<base> [args]; base a folder under maps/
#   entry 'config': coopdrive run maps/curvy_road config_dir:=<case>/config [args]; base 'config'
#   entry 'replay': coopdrive replay <case>/session.bag [args]; base the shipped bag ('bag') or
#                   <case>/session.pcap, base the shipped pcap ('pcap')
SC = 'scenario.yaml'
CURVY_NET = 'curvy_road.net.xml'
CURVY_ROU = 'curvy_road.rou.xml'
CASES = [
    # 1. scenario.yaml
    ('yaml_syntax', 'run', 'curvy_road', [edit(SC, 'route: [E0, E1, E2]', 'route: [E0, E1, E2')], [],
     r'scenario\.yaml.*line 1[0-9]'),
    ('yaml_tab', 'run', 'curvy_road', [edit(SC, '    depart_lane: 0', '\tdepart_lane: 0')], [],
     r'scenario\.yaml.*line 1[0-9]'),
    ('yaml_not_a_map', 'run', 'curvy_road', [write(SC, '- just\n- a list\n')], [],
     r'scenario\.yaml.*(map|mapping|name)'),
    ('missing_name', 'run', 'curvy_road', [edit(SC, 'name: curvy_road', 'title: curvy_road')], [],
     r'scenario\.yaml.*\bname\b'),
    ('missing_duration', 'run', 'curvy_road', [edit(SC, 'duration: 160.0', 'length: 160.0')], [],
     r'scenario\.yaml.*\bduration\b'),
    ('missing_avs', 'run', 'curvy_road', [edit(SC, 'avs:', 'cars:')], [],
     r'scenario\.yaml.*\bavs\b'),
    ('missing_route', 'run', 'curvy_road', [edit(SC, 'route: [E0, E1, E2]', 'path: [E0, E1, E2]')], [],
     r'scenario\.yaml.*avs\[0\].*\broute\b'),
    # A key the loader does not know: `expct:` would drop the run's promises unseen.
    ('unknown_key_expect', 'run', 'curvy_road', [edit(SC, 'expect:  ', 'expct:   ')], [],
     r"scenario\.yaml: unknown key 'expct' \(did you mean 'expect'\?\)"),
    ('unknown_key_av', 'run', 'curvy_road', [edit(SC, 'depart_speed: 10.0', 'depart_sped: 10.0')], [],
     r"scenario\.yaml:avs\[0\]: unknown key 'depart_sped' \(did you mean 'depart_speed'\?\)"),
    ('duration_string', 'run', 'curvy_road', [edit(SC, 'duration: 160.0', 'duration: "abc"')], [],
     r'scenario\.yaml.*\bduration\b'),
    ('duration_negative', 'run', 'curvy_road', [edit(SC, 'duration: 160.0', 'duration: -5')], [],
     r'scenario\.yaml.*\bduration\b.*> 0'),
    ('step_length_zero', 'run', 'curvy_road', [edit(SC, 'step_length: 0.1', 'step_length: 0')], [],
     r'scenario\.yaml.*\bstep_length\b.*> 0'),
    ('depart_lane_negative', 'run', 'curvy_road', [edit(SC, 'depart_lane: 0', 'depart_lane: -1')], [],
     r'scenario\.yaml.*avs\[0\]\.depart_lane'),
    ('depart_lane_fraction', 'run', 'curvy_road', [edit(SC, 'depart_lane: 0', 'depart_lane: 1.5')], [],
     r'scenario\.yaml.*avs\[0\]\.depart_lane'),
    ('depart_speed_negative', 'run', 'curvy_road', [edit(SC, 'depart_speed: 10.0', 'depart_speed: -3')], [],
     r'scenario\.yaml.*avs\[0\]\.depart_speed'),
    ('sumo_config_missing', 'run', 'curvy_road', [edit(SC, 'sumo_config: curvy_road.sumocfg', 'sumo_config: nope.sumocfg')], [],
     r'scenario\.yaml.*sumo_config.*nope\.sumocfg'),
    ('launch_arg_misspelt', 'run', 'curvy_road', [], ['sead:=3'], r"unknown arg 'sead'"),
    # 2. the .net.xml
    ('net_not_xml', 'run', 'curvy_road', [write(CURVY_NET, 'this is not XML\n{]\n')], [],
     r'(parse|XML|document).*curvy_road\.net\.xml.*line'),
    ('net_truncated', 'run', 'curvy_road', [truncate(CURVY_NET, 0.5)], [],
     r'(parse|XML|end of input).*curvy_road\.net\.xml.*line'),
    ('net_missing', 'run', 'curvy_road', [lambda d: os.remove(os.path.join(d, CURVY_NET))], [],
     r'curvy_road\.net\.xml.*(does not exist|not accessible)'),
    ('net_not_sumo', 'run', 'curvy_road', [write(CURVY_NET, '<?xml version="1.0"?>\n<html><body>hi</body></html>\n')], [],
     r'(network|SUMO).*curvy_road\.net\.xml|curvy_road\.net\.xml.*(network|SUMO)'),
    # 3. routes
    ('route_not_connected', 'run', 'curvy_road', [edit(SC, 'route: [E0, E1, E2]', 'route: [E0, E2]')], [],
     r'scenario\.yaml.*avs\[0\]\.route.*(E0|E2)'),
    ('route_unknown_edge', 'run', 'curvy_road', [edit(SC, 'route: [E0, E1, E2]', 'route: [E0, E1, X9]')], [],
     r'scenario\.yaml.*avs\[0\]\.route\[2\].*unknown.*X9'),
    # 4. depart
    ('depart_lane_missing', 'run', 'curvy_road', [edit(SC, 'depart_lane: 0', 'depart_lane: 5')], [],
     r'scenario\.yaml.*avs\[0\]\.depart_lane.*5'),
    ('depart_pos_beyond', 'run', 'curvy_road', [edit(SC, 'depart_pos: 5.0', 'depart_pos: 5000')], [],
     r'scenario\.yaml.*avs\[0\]\.depart_pos.*5000'),
    ('arrival_pos_beyond', 'run', 'curvy_road', [edit(SC, 'arrival_pos: -1', 'arrival_pos: 9000')], [],
     r'scenario\.yaml.*avs\[0\]\.arrival_pos.*9000'),
    ('av_id_slash', 'run', 'curvy_road', [edit(SC, 'id: av1', 'id: av/1')], [],
     r'scenario\.yaml.*avs\[0\]\.id'),
    # 5. background demand (SUMO's own text)
    ('rou_unknown_edge', 'run', 'curvy_road', [edit(CURVY_ROU, 'edges="E0 E1 E2"', 'edges="E0 E1 NOPE"')], [],
     r'SUMO.*curvy_road\.sumocfg.*NOPE.*forward'),
    ('rou_not_xml', 'run', 'curvy_road', [edit(CURVY_ROU, '</routes>', '<vehicle id=\n')], [],
     r'SUMO.*curvy_road\.sumocfg.*curvy_road\.rou\.xml.*line'),
    ('rou_unsorted', 'run', 'curvy_road',
     [edit(CURVY_ROU, '<flow id="oncoming" type="car" route="backward" begin="0"',
           '<flow id="oncoming" type="car" route="backward" begin="30"'),
      edit(CURVY_ROU, '</routes>', '    <flow id="late_sorted" type="car" route="backward" begin="5" end="120" '
                                   'period="30" departLane="0" departSpeed="max"/>\n</routes>')], [],
     r'sorted by departure time.*late_sorted'),
    # 7. config values (config_dir:=<copy>)
    ('config_horizon_negative', 'config', 'config', [edit('planner.yaml', 'horizon_steps: 50', 'horizon_steps: -5')], [],
     r'planner\.yaml.*horizon_steps'),
    ('config_string_for_number', 'config', 'config', [edit('planner.yaml', 'step: 0.1 ', 'step: fast ')], [],
     r'planner\.yaml.*\bstep\b'),
    # A key nothing reads (common::KnownKeys): named with the closest known one.
    ('config_unknown_key', 'config', 'config', [edit('planner.yaml', '  max_speed: 40.0', '  max_speedd: 30.0\n  max_speed: 40.0')],
     [], r"planner\.yaml:ocp: unknown key 'max_speedd' \(did you mean 'max_speed'\?\)"),
    # vehicle.yaml, read by three nodes (planner, tactical, controller), names itself.
    ('config_vehicle_unknown_key', 'config', 'config', [edit('vehicle.yaml', '  jerk: 2.5', '  jerk: 2.5\n  jerks: 3.0')],
     [], r"vehicle\.yaml:limits: unknown key 'jerks' \(did you mean 'jerk'\?\)"),
    # The rosparam-loaded files, each against its reader (common/run_config.hpp): a key nothing
    # reads, and a misspelt one whose real key is then missing (either message may come first:
    # the bridge's file check, or a node's own read).
    ('config_rosparam_unknown_key', 'config', 'config', [edit('v2x.yaml', '  corrupt: 0.0 ', '  corrupt: 0.0\n  corrupts: 0.1 ')],
     [], r"v2x\.yaml: unknown key 'channel/corrupts' \(did you mean 'channel/corrupt'\?\)"),
    ('config_rosparam_misspelt', 'config', 'config', [edit('route.yaml', 'route_smoothing:', 'route_smothing:')], [],
     r"route_smoothing'.*route_smothing'.*misspelt"),
    ('config_tactical_section_key', 'config', 'config', [edit('tactical.yaml', '  foe_range: 60.0', '  foe_rnge: 60.0\n  foe_range: 60.0')],
     [], r"tactical\.yaml:path: unknown key 'foe_rnge' \(did you mean 'foe_range'\?\)"),
    ('config_yaml_syntax', 'config', 'config', [edit('controller.yaml', 'heading_gain: 1.0', 'heading_gain: [1.0')], [],
     r'controller\.yaml.*line \d+'),
    ('config_rosparam_syntax', 'config', 'config', [edit('sumo_bridge.yaml', 'sensor_range: 150.0', 'sensor_range: {150.0')], [],
     r'sumo_bridge\.yaml.*line \d+'),
    ('config_rosparam_type', 'config', 'config', [edit('sumo_bridge.yaml', 'lockstep_timeout: 20.0', 'lockstep_timeout: soon')], [],
     r'lockstep_timeout.*(wrong type|must be)'),  # today's node says "missing parameter": see ros_params.hpp
    # 6. the bag of make replay
    ('bag_truncated', 'replay', 'bag', [truncate('session.bag', 0.5)], [],
     r'session\.bag.*(truncat|unindexed|index|cannot read)'),
    ('bag_other_topics', 'replay', 'bag', [bag_with_other_topics('session.bag')], [],
     r'session\.bag.*/av1/v2x/raw'),
    ('bag_wrong_type', 'replay', 'bag', [bag_wrong_type('session.bag')], [],
     r'session\.bag.*/av1/v2x/raw.*(V2xDatagram|std_msgs/String)'),
    ('bag_not_a_bag', 'replay', 'bag', [write('session.bag', 'not a bag at all\n')], [],
     r'session\.bag.*(not a (readable )?bag|cannot read)'),
    # ... or a pcap of GeoNetworking frames (issue 20)
    ('pcap_truncated', 'replay', 'pcap', [truncate('session.pcap', 0.5)], [],
     r"v2x_replay: pcap '.*session\.pcap': truncated"),
    ('pcap_not_a_pcap', 'replay', 'pcap', [write('session.pcap', 'not a capture at all\n')], [],
     r"v2x_replay: cannot read pcap '.*session\.pcap'"),
]
CASE_NAMES = [c[0] for c in CASES]
assert len(set(CASE_NAMES)) == len(CASE_NAMES)


def prepare(tmp, case):
    """The case's folder and the command that runs it."""
    name, entry, base, mutations, args = case[:5]
    d = os.path.join(tmp, name)
    os.makedirs(d)
    if entry == 'run':
        target = os.path.join(d, base)
        shutil.copytree(os.path.join(MAPS, base), target)
        work = target
        cmd = RUN + [target] + args
    elif entry == 'config':
        work = os.path.join(d, 'config')
        shutil.copytree(os.path.join(ROOT, 'config'), work)
        cmd = RUN + [os.path.join(MAPS, 'curvy_road'), 'config_dir:=' + work] + args
    else:
        work = d
        rec = 'session.pcap' if base == 'pcap' else 'session.bag'
        shutil.copy(PCAP if base == 'pcap' else BAG, os.path.join(d, rec))
        cmd = REPLAY + [os.path.join(d, rec)] + args
    for m in mutations:
        m(work)
    return d, cmd


def run_case(tmp, case):
    res = run_once(tmp, case, 0)
    if 'could not contact master' in res['stderr'] or "cannot start this run's ROS master" in res['stderr']:
        # The ROS master port the runner picked was taken before the master bound it
        # (a race of the machine, not of the input): once more.
        res = run_once(tmp, case, 1)
    return res


def run_once(tmp, case, attempt):
    d, cmd = prepare(tmp if attempt == 0 else os.path.join(tmp, 'retry'), case)
    out = os.path.join(d, 'out')
    env = dict(ENV, RUN_DIR=os.path.join(out, 'run'), OUT_DIR=out)  # coopdrive replay: OUT_DIR/replay_glosa
    try:
        p = subprocess.run(cmd, env=env, cwd=d, capture_output=True, text=True, timeout=TIMEOUT)
        rc, stdout, stderr = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, stdout, stderr = 'timeout', e.stdout or '', e.stderr or ''
        stdout = stdout.decode() if isinstance(stdout, bytes) else stdout
        stderr = stderr.decode() if isinstance(stderr, bytes) else stderr
    run_dir = os.path.join(out, 'run') if case[1] != 'replay' else os.path.join(out, 'replay_glosa')
    kpi_path = os.path.join(run_dir, 'kpi.json')
    kpi = None
    if os.path.exists(kpi_path):
        try:
            kpi = json.load(open(kpi_path))
        except ValueError:
            kpi = 'unparsable'
    log_path = os.path.join(run_dir, 'roslaunch.log')
    log = open(log_path, errors='replace').read() if os.path.exists(log_path) else ''
    cores = [c for c in glob.glob(os.path.join(d, '**', 'core*'), recursive=True) if os.path.isfile(c)]
    return {'cmd': cmd, 'rc': rc, 'stdout': stdout, 'stderr': stderr, 'kpi': kpi, 'log': log, 'cores': cores}


VERDICT = re.compile(r'^\S+: NOT (OK|SAFE): ')  # coopdrive_tools.verdict's line for a run that started


def message_lines(case, res):
    """The script's own message lines on stderr (a failure before or at start), and
    the verdict line on stdout of a run that started and was failed by what it met."""
    prefix = 'replay_glosa: ' if case[1] == 'replay' else 'run_scenario: '
    return [l for l in res['stderr'].splitlines() if l.startswith(prefix)] + \
        [l for l in res['stdout'].splitlines() if VERDICT.match(l)]


_results = {}


def results():
    """Every case run once (WORKERS at a time), shared by the test methods."""
    if not _results:
        tmp = tempfile.mkdtemp(prefix='coopdrive_bad_input_')
        wanted = [c for c in CASES if not ONLY or c[0] in ONLY]
        with concurrent.futures.ThreadPoolExecutor(WORKERS) as ex:
            futs = {c[0]: ex.submit(run_case, tmp, c) for c in wanted}
            for n, f in futs.items():
                _results[n] = f.result()
        if not os.environ.get('COOPDRIVE_KEEP_TMP'):
            shutil.rmtree(tmp, ignore_errors=True)
    return _results


ONLY = set()
# SIGILL, SIGABRT, SIGBUS, SIGFPE, SIGSEGV: a crash (roslaunch ends nodes with SIGINT / SIGTERM / SIGKILL)
SIGNAL_DEATH = re.compile(r'process has died \[pid \d+, exit code -(4|6|7|8|11)\b|core dumped|Segmentation fault')


class BadInput(unittest.TestCase):
    def check(self, case):
        res = results()[case[0]]
        msg = '\n$ %s\nrc=%s\n--- stderr\n%s\n--- stdout (tail)\n%s' % (
            ' '.join(res['cmd']), res['rc'], res['stderr'], res['stdout'][-1500:])
        self.assertNotEqual(res['rc'], 'timeout', msg)
        self.assertNotEqual(res['rc'], 0, 'exit status 0 on bad input' + msg)
        lines = message_lines(case, res)
        self.assertEqual(len(lines), 1, 'not one message line' + msg)
        self.assertRegex(lines[0], case[5], msg)
        self.assertIsNone(SIGNAL_DEATH.search(res['log']),
                          'a node died of a signal:\n' + (SIGNAL_DEATH.search(res['log']) or [''])[0] + msg)
        self.assertEqual(res['cores'], [], msg)
        kpi = res['kpi']
        self.assertFalse(isinstance(kpi, dict) and kpi.get('ok') is True, 'kpi.json says ok: true' + msg)
        self.assertNotEqual(kpi, 'unparsable', 'a half-written kpi.json' + msg)


def _make_test(case):
    return lambda self: self.check(case)


for _c in CASES:
    setattr(BadInput, 'test_' + _c[0], _make_test(_c))


def survey():
    res = results()
    for c in CASES:
        if c[0] not in res:
            continue
        r = res[c[0]]
        lines = message_lines(c, r)
        kpi = r['kpi']
        kpi_s = 'none' if kpi is None else ('unparsable' if kpi == 'unparsable' else 'ok=%s' % kpi.get('ok'))
        ok = r['rc'] not in (0, 'timeout') and len(lines) == 1 and re.search(c[5], lines[0]) \
            and not SIGNAL_DEATH.search(r['log']) and not r['cores'] and not (isinstance(kpi, dict) and kpi.get('ok'))
        print('== %-26s rc=%-4s kpi=%-10s %s' % (c[0], r['rc'], kpi_s, 'PASS' if ok else 'FAIL'))
        err = [l for l in r['stderr'].splitlines() if l.strip()]
        for l in (err[-4:] if err else ['(no stderr)']):
            print('   stderr| ' + l[:400])
        if SIGNAL_DEATH.search(r['log']):
            print('   log   | ' + SIGNAL_DEATH.search(r['log']).group(0))


if __name__ == '__main__':
    argv = sys.argv[:]
    if '--only' in argv:
        i = argv.index('--only')
        ONLY.update(argv[i + 1].split(','))
        del argv[i:i + 2]
    if '--survey' in argv:
        survey()
        sys.exit(0)
    if any(a.startswith('--gtest_output') for a in argv):  # under rostest (bad_input.test)
        import rosunit
        flag = '--gtest_output=xml:'
        result_file = next(a[len(flag):] for a in argv if a.startswith(flag))
        suite = unittest.defaultTestLoader.loadTestsFromTestCase(BadInput)
        result = rosunit.create_xml_runner('coopdrive', 'bad_input', result_file).run(suite)
        rosunit.print_unittest_summary(result)
        sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
    unittest.main(argv=argv)
