#!/usr/bin/python3
"""Isolated runs (issue 11 section 1), as a user or a sweep starts them: two
V2X runs of maps/aglosa_intersection (RSU advice through the radio channel) at
once give the KPIs of the same run alone; each had its own ROS master port and
UDP block; nothing of either is left running; ROS's own files stay in the run
folder (nothing new under ~/.ros/log); and a run refuses a ROS port whose
master it did not start (a foreign roscore there keeps its graph clean).

  .venv/tools/bin/python test/integration/test_isolation.py"""
import concurrent.futures
import json
import os
import re
import socket
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
if not os.path.isdir(os.path.join(ROOT, 'scripts')):  # an installed copy: the package's share folder
    import rospkg
    ROOT = rospkg.RosPack().get_path('coopdrive')
RUN = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run, with this test's Python
SCENARIO = os.path.join(ROOT, 'maps', 'aglosa_intersection')
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR', 'ROS_HOME', 'ROS_LOG_DIR'):
    ENV.pop(k, None)
HOME_LOG = os.path.expanduser('~/.ros/log')


def run(d, extra_env=None):
    t0 = time.time()
    p = subprocess.run(RUN + [SCENARIO], env=dict(ENV, RUN_DIR=d, **(extra_env or {})),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=400)
    r = {'rc': p.returncode, 'output': p.stdout.decode(errors='replace'), 'wall': time.time() - t0, 'dir': d}
    for name, f in (('kpi', 'kpi.json'), ('channel', 'v2x_channel.json')):
        try:
            with open(os.path.join(d, f)) as fh:
                r[name] = json.load(fh)
        except (OSError, ValueError):
            r[name] = None
    try:
        with open(os.path.join(d, 'roscore.log'), errors='replace') as f:
            m = re.search(r'ROS_MASTER_URI=http://[^:]+:(\d+)', f.read())
        r['ros_port'] = int(m.group(1)) if m else None
    except OSError:
        r['ros_port'] = None
    return r


def outcome(k):
    """What must not depend on another run beside it."""
    a = k['per_av']['av1']
    return {'ok': k['ok'], 'safe': k['safe'], 'collisions': k['collisions'],
            'red_light_violations': k['red_light_violations'], 'stops': k['stops'], 'arrived': k['arrived'],
            'states': [(t['from'], t['to'], t['transition']) for t in a['dmm'].get('transitions', [])]}


class Isolation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_isolation_')
        cls.home_log_before = set(os.listdir(HOME_LOG)) if os.path.isdir(HOME_LOG) else set()
        cls.alone = run(os.path.join(cls.tmp, 'alone'))
        with concurrent.futures.ThreadPoolExecutor(2) as ex:
            cls.pair = list(ex.map(run, [os.path.join(cls.tmp, 'pair_a'), os.path.join(cls.tmp, 'pair_b')]))

    def test_two_runs_at_once_give_the_kpis_of_one_alone(self):
        a = self.alone
        self.assertEqual(a['rc'], 0, a['output'][-2000:])
        for r in self.pair:
            self.assertEqual(r['rc'], 0, r['output'][-2000:])
            self.assertIsNotNone(r['kpi'])
            self.assertEqual(outcome(r['kpi']), outcome(a['kpi']))
            # Lockstep: the same plan to within one step (an advice can meet a cycle one step
            # later when the machine is loaded: the phase edges move by <= 0.1 s).
            self.assertAlmostEqual(r['kpi']['travel_time_s'], a['kpi']['travel_time_s'], delta=0.11)
            self.assertGreater(r['channel']['counters']['delivered'], 1000)  # the advice went over the radio

    def test_each_run_had_its_own_master_and_udp_block(self):
        a, b = self.pair
        self.assertIsNotNone(a['ros_port'])
        self.assertNotEqual(a['ros_port'], b['ros_port'])
        self.assertNotEqual(a['channel']['ports']['channel'], b['channel']['ports']['channel'])
        self.assertNotEqual(a['channel']['ports']['avs']['av1'], b['channel']['ports']['avs']['av1'])

    def test_nothing_left_running_and_nothing_written_outside(self):
        for r in [self.alone] + self.pair:
            left = subprocess.run(['pgrep', '-f', r['dir']], stdout=subprocess.PIPE).stdout.decode().split()
            self.assertEqual(left, [], 'processes of %s left behind' % r['dir'])
            self.assertTrue(os.path.isdir(os.path.join(r['dir'], 'ros_log')))
        after = set(os.listdir(HOME_LOG)) if os.path.isdir(HOME_LOG) else set()
        self.assertEqual(after - self.home_log_before, set(), 'ROS logs written to ~/.ros/log')

    def test_a_run_refuses_a_master_it_did_not_start(self):
        with socket.socket() as s:
            s.bind(('127.0.0.1', 0))
            port = s.getsockname()[1]
        env = dict(ENV, ROS_HOME=os.path.join(self.tmp, 'foreign_home'), ROS_LOG_DIR=os.path.join(self.tmp, 'foreign_log'))
        core = subprocess.Popen(['roscore', '-p', str(port)], env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            import rosgraph
            master = rosgraph.Master('/isolation_test', master_uri='http://127.0.0.1:%d' % port)
            for _ in range(200):
                try:
                    master.getPid()
                    break
                except Exception:  # noqa: BLE001 (not up yet)
                    time.sleep(0.1)
            r = run(os.path.join(self.tmp, 'foreign'), {'ROS_PORT': str(port)})
            self.assertNotEqual(r['rc'], 0)
            self.assertIn('cannot start this run\'s ROS master on port %d' % port, r['output'])
            nodes = [n for n in subprocess.run(['rosnode', 'list'], env=dict(env, ROS_MASTER_URI='http://127.0.0.1:%d' % port),
                                               stdout=subprocess.PIPE).stdout.decode().split()]
            self.assertEqual([n for n in nodes if n != '/rosout'], [], 'the run joined the foreign master')
            self.assertIsNone(r['kpi'])
        finally:
            os.killpg(core.pid, 2)
            core.wait(timeout=30)


from coopdrive_tools import ports as free_ports


class PortReservations(unittest.TestCase):
    """coopdrive_tools.ports, the one source of ports of runs and rostests."""

    def setUp(self):
        self.v2x_yaml = os.path.join(ROOT, 'config', 'v2x.yaml')
        self.base = free_ports.port_base(self.v2x_yaml)
        self.sleeper = subprocess.Popen(['sleep', '60'])  # a live owner other than this process

    def tearDown(self):
        free_ports.release(self.sleeper.pid)
        self.sleeper.kill()
        self.sleeper.wait()

    def test_blocks_never_overlap_and_avoid_the_ephemeral_range(self):
        eph_hi = free_ports._ephemeral_high()
        blocks = []
        for n in (1, 3, 20, 1, 5, 2, 30, 1):
            off = free_ports.v2x_offset(n, self.v2x_yaml, self.sleeper.pid, seed=1)  # the same seed each time
            blocks.append(set(range(self.base + off, self.base + off + 2 + n)))
            self.assertGreater(self.base + off, eph_hi)
            self.assertLessEqual(self.base + off + 2 + n, 65536)
        for i, a in enumerate(blocks):
            for b in blocks[i + 1:]:
                self.assertEqual(a & b, set())
        self.assertGreater(free_ports.ros_port(), eph_hi)

    def test_a_block_held_by_a_live_run_is_not_handed_out_a_stale_one_is(self):
        seed = 12345
        first = free_ports.v2x_offset(1, self.v2x_yaml, self.sleeper.pid, seed=seed)
        # the same seed tries the same slot first: held by a live pid, it is skipped
        self.assertNotEqual(free_ports.v2x_offset(1, self.v2x_yaml, self.sleeper.pid, seed=seed), first)
        free_ports.release(self.sleeper.pid)
        self.assertEqual(os.listdir(free_ports.LOCK_DIR).count(str(self.base + first)), 0)
        dead = subprocess.Popen(['true'])
        dead.wait()
        self.assertEqual(free_ports.v2x_offset(1, self.v2x_yaml, dead.pid, seed=seed), first)  # reserved by a pid now gone
        self.assertEqual(free_ports.v2x_offset(1, self.v2x_yaml, self.sleeper.pid, seed=seed), first)  # stale: reclaimed
        with open(os.path.join(free_ports.LOCK_DIR, str(self.base + first))) as f:
            self.assertEqual(f.read(), str(self.sleeper.pid))

    def test_the_command_line(self):
        ports = [sys.executable, '-m', 'coopdrive_tools.ports']
        p = subprocess.run(ports + ['v2x', '2', self.v2x_yaml, str(self.sleeper.pid)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        first = self.base + int(p.stdout)
        self.assertTrue(os.path.exists(os.path.join(free_ports.LOCK_DIR, str(first))))
        subprocess.run(ports + ['release', str(self.sleeper.pid)], check=True)
        self.assertFalse(os.path.exists(os.path.join(free_ports.LOCK_DIR, str(first))))
        bad = subprocess.run(ports + ['v2x', '2'], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.assertEqual(bad.returncode, 2)
        missing = subprocess.run(ports + ['v2x', '2', '/nonexistent/v2x.yaml', '1'],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertEqual(missing.returncode, 1)
        self.assertIn('/nonexistent/v2x.yaml', missing.stderr)


from coopdrive_tools import procs as reap  # noqa: E402


class Reaper(unittest.TestCase):
    """coopdrive_tools.procs (reap): a process left behind by a launch, holding its output open, is ended."""

    def test_a_left_behind_process_does_not_keep_the_caller_waiting(self):
        tmp = tempfile.mkdtemp(prefix='coopdrive_reap_')
        log_dir = os.path.join(tmp, 'ros_log')
        # like a node started as roslaunch shut down: in the background, naming the run's log
        # dir, holding the launch's stdout, waiting for ever
        # ("started" only once it runs: before its exec the child could be missed, a flaky failure once)
        marker = os.path.join(tmp, 'running')
        cmd = ['bash', '-c', '/usr/bin/python3 -c "import sys, time; open(sys.argv[1], \'w\').close(); time.sleep(300)" '
               '%s %s/run/node.log & while [ ! -e %s ]; do sleep 0.01; done; echo started' % (marker, log_dir, marker)]
        rc, out = reap.run_roslaunch(cmd, dict(os.environ), log_dir, timeout=60)  # returns: a pipe would wait 300 s
        self.assertEqual(rc, 0)
        self.assertIn('started', out)
        self.assertIn('left 1 process(es) behind', out)
        self.assertEqual(reap.processes_naming(log_dir), [])


if __name__ == '__main__':
    argv = sys.argv[:]
    if any(a.startswith('--gtest_output') for a in argv):  # under rostest (isolation.test)
        import rosunit
        flag = '--gtest_output=xml:'
        result_file = next(a[len(flag):] for a in argv if a.startswith(flag))
        suite = unittest.TestSuite([unittest.defaultTestLoader.loadTestsFromTestCase(c)
                                    for c in (PortReservations, Reaper, Isolation)])
        result = rosunit.create_xml_runner('coopdrive', 'isolation', result_file).run(suite)
        rosunit.print_unittest_summary(result)
        sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
    unittest.main(argv=argv)
