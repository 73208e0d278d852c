#!/usr/bin/python3
"""rostest: many AVs in one SUMO. coopdrive_tools.launch writes the launch for
maps/fleet_three (3 AVs on the Bologna network), which is checked as XML (one
sim.launch, one av.launch per AV of the scenario, named from it) and run
headless with real-time pacing on its own ROS master and V2X port block; while
it runs, each AV's topics, its body's static frames and robot_description are
looked at through the run's master; after it, kpi.json (per_av for every AV,
fleet totals that agree with per_av, no collision), the radio channel's record and each
AV's log (its state, plans and DMM cycles were alive). The AVs are named from
scenario.yaml."""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xml.dom.minidom

import rospkg
import yaml

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
FLEET = os.path.join(SHARE, 'maps', 'fleet_three')
MAKE_LAUNCH = [sys.executable, '-m', 'coopdrive_tools', 'launch']  # coopdrive launch
from coopdrive_tools import scenario  # noqa: E402  (scenario.yaml as the stack reads it)
PORT, V2X_OFFSET = free_ports.run_ports(len(scenario.load(FLEET)['avs']))  # the run's own master and block
RUN_ARGS = ['realtime:=true', 'nodelets:=true']  # with the v2x_channel radio (sim.launch's default); the AVs as nodelets


# /tf_static's frames as "parent child" lines, from its publishers' own message
# definition (no tf2_msgs Python package is needed: the connection header has it).
TF_STATIC_PROBE = r"""
import sys, threading, time
import genpy.dynamic, rospy
# Each AV's latched /tf_static, one message per publisher (callerid). A latched message can be
# missed when its publisher's connection comes up late under load: subscribe afresh (which gets
# every latched message again) up to three times before giving up.
want, got, lock = int(sys.argv[1]), {}, threading.Lock()
def cb(m):
    h = m._connection_header
    msg = genpy.dynamic.generate_dynamic(h['type'], h['message_definition'])[h['type']]().deserialize(m._buff)
    with lock:
        got[h.get('callerid', str(len(got)))] = [(t.header.frame_id, t.child_frame_id) for t in msg.transforms]
rospy.init_node('fleet_tf_static_probe', anonymous=True, disable_signals=True)
for attempt in range(3):
    sub = rospy.Subscriber('/tf_static', rospy.AnyMsg, cb)
    end = time.time() + 10
    while time.time() < end and len(got) < want:
        time.sleep(0.1)
    sub.unregister()
    if len(got) >= want:
        break
for frames in got.values():
    for parent, child in frames:
        print(parent, child)
"""

# /tf's frames over 3 s as "parent child" lines (the moving ones: each AV's body and its steered
# front wheels, urdf/vehicle.urdf's revolute joints at the plant's steering angle).
TF_PROBE = r"""
import threading, time
import genpy.dynamic, rospy
got, lock = set(), threading.Lock()
def cb(m):
    h = m._connection_header
    msg = genpy.dynamic.generate_dynamic(h['type'], h['message_definition'])[h['type']]().deserialize(m._buff)
    with lock:
        got.update((t.header.frame_id, t.child_frame_id) for t in msg.transforms)
rospy.init_node('fleet_tf_probe', anonymous=True, disable_signals=True)
sub = rospy.Subscriber('/tf', rospy.AnyMsg, cb)
time.sleep(3.0)
sub.unregister()
for parent, child in sorted(got):
    print(parent, child)
"""


def reap(log):
    """Ends the processes a roslaunch left behind (a required node dying while it still
    starts others, coopdrive_tools.procs.reap): those of its run id. Returns their count."""
    m = re.search(r'logging to .*/([0-9a-f-]{36})/roslaunch-', log)
    if not m:
        return 0
    own_master = 'auto-starting new master' in log
    left = []
    for p in filter(str.isdigit, os.listdir('/proc')):
        try:
            with open('/proc/%s/cmdline' % p, 'rb') as f:
                cmd = f.read().replace(b'\0', b' ').decode(errors='replace')
        except OSError:
            continue
        core = '/%s/master.log' % m.group(1) in cmd or ('__name:=rosout ' in cmd and '/%s/' % m.group(1) in cmd)
        if ('__log:=' in cmd and '/%s/' % m.group(1) in cmd) and (own_master or not core):
            left.append(int(p))
    for p in left:
        try:
            os.kill(p, signal.SIGTERM)
        except OSError:
            pass
    return len(left)


def scenario_ids():
    return [a['id'] for a in scenario.load(FLEET)['avs']]


def env():
    return dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % PORT,
                SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))


def ros(cmd, timeout=30):
    """A ROS command line tool against the run's master: (exit code, output)."""
    try:
        p = subprocess.run(cmd, env=env(), capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        return -1, '%s timed out: %s' % (' '.join(cmd), e.stdout or '')


# The pid of a node (argv[1]) from its XML-RPC API, as fault_killer.py finds it.
PID_PROBE = r"""
import sys, xmlrpc.client, rosgraph, rosnode
uri = rosnode.get_api_uri(rosgraph.Master('/fleet_pid_probe'), sys.argv[1], skip_cache=True)
print(xmlrpc.client.ServerProxy(uri).getPid('/fleet_pid_probe')[2])
"""
# The nodes the master has, one per line.
NODES_PROBE = r"""
import rosgraph
state = rosgraph.Master('/fleet_nodes_probe').getSystemState()
print('\n'.join(sorted({n for kind in state for _, nodes in kind for n in nodes})))
"""
# The publishers of each topic (argv[1:]) as the master has them: a line "topic node node ...".
PUBLISHERS_PROBE = r"""
import sys, rosgraph
pubs = dict(rosgraph.Master('/fleet_publishers_probe').getSystemState()[0])
for t in sys.argv[1:]:
    print(t, *sorted(pubs.get(t, [])))
"""
# One topic of each per-AV node: vehicle_sim, dmm, tactical_decision, trajectory_planner,
# vehicle_controller, v2x_interface.
AV_TOPICS = ('vehicle_state', 'manoeuvre', 'ocp_request', 'trajectory', 'actuator_cmd', 'v2x/raw')


class Fleet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ids = scenario_ids()
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_fleet_')
        cls.launch = os.path.join(cls.tmp, 'run.launch')
        cls.rviz = os.path.join(cls.tmp, 'run.rviz')
        cls.out = os.path.join(cls.tmp, 'out')
        cls.make = subprocess.run(MAKE_LAUNCH + [FLEET, cls.launch, '--rviz-out', cls.rviz],
                                  capture_output=True, text=True)
        cls.live, cls.left_behind = {}, 0
        cls.rc, cls.log = None, ''
        if cls.make.returncode != 0:
            return
        cmd = ['roslaunch', '-p', str(PORT), cls.launch, 'output_dir:=' + cls.out,
               'v2x_port_offset:=%d' % V2X_OFFSET] + RUN_ARGS
        proc = subprocess.Popen(cmd, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        chunks = []
        reader = threading.Thread(target=lambda: chunks.append(proc.stdout.read()), daemon=True)
        reader.start()
        try:
            cls.live = cls.look_while_running()
            proc.wait(timeout=400)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=60)
        reader.join(timeout=30)
        cls.rc, cls.log = proc.returncode, ''.join(chunks)
        cls.left_behind = reap(cls.log)

    @classmethod
    def look_while_running(cls):
        """Once every AV is being stepped (its log grows), what the run's master shows."""
        deadline = time.time() + 120
        logs = [os.path.join(cls.out, '%s_log.csv' % av) for av in cls.ids]
        while time.time() < deadline:
            if all(os.path.exists(p) and os.path.getsize(p) > 3000 for p in logs):
                break
            time.sleep(0.5)
        live = {'topics': ros(['rostopic', 'list'])[1].split(),
                'tf_static': ros(['/usr/bin/python3', '-c', TF_STATIC_PROBE, str(len(cls.ids))])[1],
                'tf': ros(['/usr/bin/python3', '-c', TF_PROBE])[1],
                'nodes': ros(['/usr/bin/python3', '-c', NODES_PROBE])}
        for av in cls.ids:
            live['state_' + av] = ros(['rostopic', 'echo', '-n', '1', '/%s/vehicle_state/header/stamp' % av])
            live['publishers_' + av] = ros(['/usr/bin/python3', '-c', PUBLISHERS_PROBE] + ['/%s/%s' % (av, t) for t in AV_TOPICS])
            live['stack_pid_' + av] = ros(['/usr/bin/python3', '-c', PID_PROBE, '/%s/stack' % av])
            try:
                pid = int(live['stack_pid_' + av][1])
                live['stack_cmdline_' + av] = open('/proc/%d/cmdline' % pid, 'rb').read().decode(errors='replace')
            except (OSError, ValueError) as e:
                live['stack_cmdline_' + av] = 'unreadable: %s' % e
            live['urdf_' + av] = ros(['rosparam', 'get', '/%s/robot_description' % av])
        return live

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def kpi(self):
        p = os.path.join(self.out, 'kpi.json')
        self.assertTrue(os.path.exists(p), 'no kpi.json: ' + self.log[-3000:])
        with open(p) as f:
            return json.load(f)

    # ------------------------------------------------------- the written launch
    def test_the_launch_has_one_sim_and_one_stack_per_scenario_av(self):
        self.assertEqual(self.make.returncode, 0, self.make.stderr)
        self.assertEqual(len(self.ids), 3)
        doc = xml.dom.minidom.parse(self.launch)
        includes = doc.getElementsByTagName('include')
        sims = [i for i in includes if i.getAttribute('file').endswith('/sim.launch')]
        stacks = [i for i in includes if i.getAttribute('file').endswith('/av.launch')]
        self.assertEqual(len(sims), 1)
        self.assertEqual(len(includes), 1 + len(self.ids))

        def args(inc):
            return {a.getAttribute('name'): a.getAttribute('value') for a in inc.getElementsByTagName('arg')}
        self.assertEqual(args(sims[0])['av_ids'], ','.join(self.ids))
        self.assertEqual([args(s)['av'] for s in stacks], self.ids)  # the scenario's ids, in its order
        top = {a.getAttribute('name'): a.getAttribute('default') for a in doc.documentElement.childNodes
               if a.nodeType == a.ELEMENT_NODE and a.tagName == 'arg'}
        self.assertEqual(top['scenario'], FLEET)
        self.assertEqual(top['rviz_config'], self.rviz)
        # The RViz config: a body and a planned path per AV, the view on the first.
        with open(self.rviz) as f:
            rviz = yaml.safe_load(f)['Visualization Manager']
        bodies = [d for d in rviz['Displays'] if d['Class'] == 'rviz/RobotModel']
        self.assertEqual([d['TF Prefix'] for d in bodies], self.ids)
        self.assertEqual([d['Robot Description'] for d in bodies], ['%s/robot_description' % av for av in self.ids])
        planned = [d['Topic'] for d in rviz['Displays'] if str(d.get('Topic', '')).endswith('planned_path')]
        self.assertEqual(planned, ['/%s/planned_path' % av for av in self.ids])
        self.assertEqual(rviz['Views']['Current']['Target Frame'], self.ids[0] + '/base_link')

    def test_bad_input_fails_with_exit_code_2(self):
        for argv, needle in (([os.path.join(self.tmp, 'nowhere'), os.path.join(self.tmp, 'x.launch')], 'no scenario.yaml'),
                             ([FLEET, os.path.join(self.tmp, 'x.launch'), 'no_such_arg:=1'], "unknown arg 'no_such_arg'"),
                             ([FLEET, os.path.join(self.tmp, 'x.launch'), 'av:=' + self.ids[0]], 'set per AV')):
            p = subprocess.run(MAKE_LAUNCH + argv, capture_output=True, text=True)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(needle, p.stderr)

    # ------------------------------------------------------- while it ran
    def test_every_av_was_alive_on_its_own_topics(self):
        topics = self.live.get('topics', [])
        for av in self.ids:
            for t in ('vehicle_state', 'objects', 'manoeuvre', 'ocp_request', 'trajectory', 'planned_path',
                      'actuator_cmd'):
                self.assertIn('/%s/%s' % (av, t), topics)
            rc, out = self.live['state_' + av]
            self.assertEqual(rc, 0, out)
            self.assertIn('secs', out)
            rc, out = self.live['urdf_' + av]
            self.assertEqual(rc, 0, out)
            self.assertIn('coopdrive_vehicle', out)  # the URDF's robot name

    def test_each_av_is_one_process_with_its_nodes_as_nodelets(self):
        # launch/av.launch nodelets:=true (RUN_ARGS, the default): the AV's process /<av>/stack
        # (av_stack) loads its six nodes itself, so it is the one publisher of each node's
        # topics and the only node of the AV at the master: no `nodelet load` process per node.
        pids = set()
        rc, nodes = self.live.get('nodes', (-1, 'not probed'))
        self.assertEqual(rc, 0, nodes)
        for av in self.ids:
            rc, out = self.live.get('publishers_' + av, (-1, 'not probed'))
            self.assertEqual(rc, 0, out)
            pubs = {l.split()[0]: l.split()[1:] for l in out.splitlines() if l.strip()}
            self.assertEqual(pubs, {'/%s/%s' % (av, t): ['/%s/stack' % av] for t in AV_TOPICS}, out)
            self.assertEqual([n for n in nodes.split() if n.startswith('/%s/' % av)], ['/%s/stack' % av], nodes)
            rc, stack = self.live['stack_pid_' + av]
            self.assertEqual(rc, 0, stack)
            self.assertIn('av_stack', self.live['stack_cmdline_' + av])
            pids.add(int(stack))
        self.assertEqual(len(pids), len(self.ids))  # one process per AV

    def test_every_body_has_its_urdf_frames_and_its_wheels_steer(self):
        pairs = set(tuple(line.split()) for line in self.live.get('tf_static', '').splitlines() if len(line.split()) == 2)
        moving = set(tuple(line.split()) for line in self.live.get('tf', '').splitlines() if len(line.split()) == 2)
        for av in self.ids:  # the URDF's fixed joints, each AV's frames under its own prefix
            self.assertIn(('%s/base_link' % av, '%s/front_axle' % av), pairs, self.live.get('tf_static'))
            self.assertIn(('%s/base_link' % av, '%s/rear_axle' % av), pairs)
            # The front wheels are the URDF's steering joints: on /tf at the plant's angle, not static.
            for wheel in ('front_left_wheel', 'front_right_wheel'):
                self.assertIn(('%s/front_axle' % av, '%s/%s' % (av, wheel)), moving, self.live.get('tf'))
                self.assertNotIn(('%s/front_axle' % av, '%s/%s' % (av, wheel)), pairs)
            self.assertIn(('map', '%s/base_link' % av), moving)

    # ------------------------------------------------------- after it
    def test_the_run_is_ok_safe_and_paced(self):
        k = self.kpi()
        self.assertTrue(k['ok'], k.get('error'))
        self.assertEqual(self.rc, 0, self.log[-3000:])
        self.assertEqual(k['collisions'], 0)
        self.assertEqual(k['red_light_violations'], 0)
        # realtime:=true: the simulation never ran ahead of the wall clock.
        self.assertGreater(k['real_time_factor'], 0.0)
        self.assertLessEqual(k['real_time_factor'], 1.02)
        # Start-up (roslaunch to the first lockstep step): the bridge's log line.
        self.assertRegex(self.log, r'first lockstep step, startup [0-9.]+ s after roslaunch started')
        self.assertEqual(self.left_behind, 0)  # roslaunch ended every process of the run

    def test_per_av_has_every_av_with_its_travel_time(self):
        per = self.kpi()['per_av']
        self.assertEqual(sorted(per), sorted(self.ids))
        for av in self.ids:
            self.assertIsNotNone(per[av]['travel_time_s'], av)
            self.assertGreater(per[av]['travel_time_s'], 10.0, av)
            self.assertGreater(per[av]['samples'], 100, av)
            self.assertGreater(per[av]['solve_time_ms']['count'], 0, av)  # its planner's trajectories came

    def test_fleet_totals_agree_with_per_av(self):
        k = self.kpi()
        f, per = k['fleet'], list(k['per_av'].values())
        self.assertEqual(f['avs'], len(self.ids))
        self.assertEqual(f['ids'], self.ids)  # the scenario's order: the AVs' colours follow it
        self.assertEqual(f['arrived'], sum(1 for a in per if a['arrived']))
        for key in ('collisions', 'red_light_violations', 'stops'):
            self.assertEqual(f[key], sum(a[key] for a in per), key)
        travel = [a['travel_time_s'] for a in per]
        self.assertAlmostEqual(f['mean_travel_time_s'], sum(travel) / len(travel), places=6)
        self.assertAlmostEqual(f['max_travel_time_s'], max(travel), places=6)
        self.assertEqual(f['collisions'], 0)

    def test_the_radio_served_every_av(self):
        p = os.path.join(self.out, 'v2x_channel.json')
        self.assertTrue(os.path.exists(p), 'no v2x_channel.json: ' + self.log[-2000:])
        with open(p) as f:
            ports = json.load(f)['ports']
        block = free_ports.block(os.path.join(SHARE, 'config', 'v2x.yaml'), V2X_OFFSET, len(self.ids))
        self.assertEqual(ports['channel'], block['channel'])  # the run's own block
        self.assertEqual(sorted(ports['avs']), sorted(self.ids))

    def test_every_av_was_stepped_planned_and_decided_for(self):
        for av in self.ids:
            with open(os.path.join(self.out, '%s_log.csv' % av)) as f:
                rows = list(csv.DictReader(f))
            self.assertGreater(len(rows), 100, av)
            s = [float(r['s']) for r in rows]
            self.assertGreater(max(s) - s[0], 100.0, av)  # it drove
            self.assertTrue(any(r['plan_source'] == 'optimal' for r in rows), av)  # /<av>/trajectory
            self.assertTrue(any(r['speed_source'] for r in rows), av)              # /<av>/ocp_request
            self.assertTrue(any(int(r['dmm_state']) >= 0 for r in rows), av)       # /<av>/manoeuvre


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'fleet', Fleet)
