#!/usr/bin/python3
"""rostest: the v2x_channel node alone, in simulation time. The test writes a
3-AV scenario folder, starts the node itself under the rostest master with
config/v2x.yaml's parameters (some overridden), publishes /clock and the AVs'
vehicle_state, binds the block's RSU and AV ports and sends from them:
range filtering, no echo, the RSU reaching everyone, latency in simulation
time, an unknown sender dropped, loss 0.3 over 1000 datagrams within a
binomial bound and the same drops for the same seed (scenario's via -1, or
given), av_ids, and the counters of v2x_channel.json written at shutdown.
UDP ports of this test: a free block of 5 from scripts/free_ports.py, and a port
of its slot outside the block."""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rosgraph_msgs.msg
import roslib.packages
import rospkg
import rospy
import yaml
from coopdrive.msg import VehicleState

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
sys.path.insert(0, os.path.join(SHARE, 'scripts'))
import free_ports  # noqa: E402
_, _OFFSET = free_ports.run_ports(3)
BLOCK = free_ports.port_base(os.path.join(SHARE, 'config', 'v2x.yaml')) + _OFFSET  # channel, RSU, av1..av3
UNKNOWN_PORT = BLOCK + free_ports.SLOT - 2  # in this test's slot, outside the block: no other run's
SEED = 7


def v2x_config():
    with open(os.path.join(SHARE, 'config', 'v2x.yaml')) as f:
        return yaml.safe_load(f)


def wait_for(cond, timeout=5.0):
    end = time.time() + timeout
    while time.time() < end:
        if cond():
            return True
        time.sleep(0.01)
    return cond()


class Port(object):
    """A bound UDP socket of the block; a thread collects what reaches it."""

    def __init__(self, port):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
        self.sock.bind(('127.0.0.1', port))
        self.sock.settimeout(0.05)
        self.got = []  # (payload, the test's simulation time when it arrived)
        self.clock = None
        self.stop = False
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while not self.stop:
            try:
                data, _ = self.sock.recvfrom(65536)
            except socket.timeout:
                continue
            except OSError:
                return
            self.got.append((data, self.clock[0] if self.clock else None))

    def send(self, data):
        self.sock.sendto(data, ('127.0.0.1', BLOCK))

    def payloads(self):
        return [d for d, _ in self.got]

    def close(self):
        self.stop = True
        self.thread.join()
        self.sock.close()


class V2xChannel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_v2x_channel')
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_v2x_channel_')
        cls.scenario = os.path.join(cls.tmp, 'three_avs')
        os.makedirs(cls.scenario)
        net = os.path.join(SHARE, 'maps', 'curvy_road', 'curvy_road.net.xml')
        with open(os.path.join(cls.scenario, 'three.sumocfg'), 'w') as f:
            f.write('<configuration><input><net-file value="%s"/></input></configuration>\n' % net)
        avs = [{'id': a, 'route': ['E0'], 'depart_lane': 0, 'depart_pos': 5.0 + 20 * i,
                'depart_speed': 10.0, 'arrival_pos': -1} for i, a in enumerate(['av1', 'av2', 'av3'])]
        with open(os.path.join(cls.scenario, 'scenario.yaml'), 'w') as f:
            yaml.safe_dump({'name': 'three_avs', 'sumo_config': 'three.sumocfg', 'step_length': 0.1,
                            'seed': SEED, 'duration': 60.0, 'avs': avs}, f)
        cls.config = v2x_config()
        cls.offset = BLOCK - cls.config['port_base']
        cls.clock = [0.0]
        cls.clock_pub = rospy.Publisher('/clock', rosgraph_msgs.msg.Clock, queue_size=10, latch=True)
        cls.state_pub = {a: rospy.Publisher('/%s/vehicle_state' % a, VehicleState, queue_size=10, latch=True)
                         for a in ('av1', 'av2', 'av3')}
        cls.rsu = Port(BLOCK + 1)
        cls.av = {a: Port(BLOCK + 2 + i) for i, a in enumerate(('av1', 'av2', 'av3'))}
        cls.stranger = Port(UNKNOWN_PORT)
        for p in list(cls.av.values()) + [cls.rsu, cls.stranger]:
            p.clock = cls.clock
        cls.binary = roslib.packages.find_node(PKG, 'v2x_channel')[0]

    @classmethod
    def tearDownClass(cls):
        for p in list(cls.av.values()) + [cls.rsu, cls.stranger]:
            p.close()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    # ------------------------------------------------------------ helpers
    def set_clock(self, t, settle=0.3):
        self.clock[0] = t
        msg = rosgraph_msgs.msg.Clock()
        msg.clock = rospy.Time.from_sec(t)
        self.clock_pub.publish(msg)
        time.sleep(settle)

    def set_state(self, av, x, y):
        s = VehicleState()
        s.header.stamp = rospy.Time.from_sec(self.clock[0])
        s.header.frame_id = 'map'
        s.x, s.y = x, y
        self.state_pub[av].publish(s)

    def start(self, out, seed, av_ids='', **channel):
        params = dict(self.config)
        params['channel'] = dict(params['channel'], **channel)
        params.update({'scenario': self.scenario, 'v2x_port_offset': self.offset, 'seed': seed,
                       'av_ids': av_ids, 'output_dir': out})
        if rospy.has_param('/v2x_channel'):
            rospy.delete_param('/v2x_channel')
        rospy.set_param('/v2x_channel', params)
        for p in list(self.av.values()) + [self.rsu, self.stranger]:
            p.got = []
        proc = subprocess.Popen([self.binary, '__name:=v2x_channel'])
        active = [a for a in ('av1', 'av2', 'av3') if not av_ids or a in av_ids]
        self.assertTrue(wait_for(lambda: all(self.state_pub[a].get_num_connections() > 0 for a in active), 15.0),
                        'v2x_channel did not subscribe to the vehicle states')
        time.sleep(0.5)  # the latched clock and states reach it
        return proc

    def stop(self, proc, out):
        proc.send_signal(signal.SIGINT)
        self.assertEqual(proc.wait(timeout=20), 0)
        with open(os.path.join(out, 'v2x_channel.json')) as f:
            return json.load(f)

    # ------------------------------------------------------------ tests
    def test_range_latency_rsu_unknown_sender(self):
        out = os.path.join(self.tmp, 'lossless')
        self.set_clock(10.0, 0.0)
        self.set_state('av1', 0.0, 0.0)
        self.set_state('av2', 100.0, 0.0)     # 100 m from av1: in the 300 m range
        # av3 has no state yet: out of every AV's range, but not of the RSU's.
        proc = self.start(out, SEED, latency=0.5)
        try:
            av1, av2, av3 = self.av['av1'], self.av['av2'], self.av['av3']
            # 1. av1 at t = 10.0: due at 10.5 in simulation time, never before.
            av1.send(b'from av1 #1')
            time.sleep(0.3)
            self.assertEqual(av2.got, [])
            self.set_clock(10.4)
            self.assertEqual(av2.got, [], 'delivered before now + latency')
            self.set_clock(10.5, 0.0)
            self.assertTrue(wait_for(lambda: len(av2.got) == 1))
            self.assertEqual(av2.got[0], (b'from av1 #1', 10.5))
            # 2. the RSU at 10.5 reaches all three at 11.0, av3 without a state too.
            self.rsu.send(b'from the RSU')
            time.sleep(0.3)
            self.set_clock(11.0, 0.0)
            for a in (av1, av2, av3):
                self.assertTrue(wait_for(lambda: b'from the RSU' in a.payloads()))
            # 3. a port outside the block: dropped.
            self.stranger.send(b'from a stranger')
            time.sleep(0.3)
            self.set_clock(12.0)
            # 4. av3 at 1000 m: av2 (900 m away) does not reach it, av1 (100 m) is reached.
            self.set_state('av3', 1000.0, 0.0)
            time.sleep(0.3)
            av2.send(b'from av2')
            time.sleep(0.3)
            self.set_clock(12.5, 0.0)
            self.assertTrue(wait_for(lambda: b'from av2' in av1.payloads()))
            # 5. av3 moves to 250 m: av1's next datagram reaches av2 and av3.
            self.set_state('av3', 250.0, 0.0)
            time.sleep(0.3)
            av1.send(b'from av1 #2')
            time.sleep(0.3)
            self.set_clock(13.0, 0.0)
            self.assertTrue(wait_for(lambda: b'from av1 #2' in av3.payloads() and b'from av1 #2' in av2.payloads()))
            time.sleep(0.3)
            self.set_clock(14.0)
        finally:
            report = self.stop(proc, out)
        # What each AV got: never its own datagram, nothing from the stranger.
        self.assertEqual(av1.payloads(), [b'from the RSU', b'from av2'])
        self.assertEqual(av2.payloads(), [b'from av1 #1', b'from the RSU', b'from av1 #2'])
        self.assertEqual(av3.payloads(), [b'from the RSU', b'from av1 #2'])
        for a in (av1, av2, av3):
            for _, t in a.got:
                self.assertIn(t, (10.5, 11.0, 12.5, 13.0))  # each exactly at send + 0.5 s
        # received 5 (one of them unknown); delivered 1 + 3 + 1 + 2; out of range:
        # av1 -> av3 (no state), av2 -> av3 (900 m).
        c = report['counters']
        self.assertEqual(c, {'received': 5, 'delivered': 7, 'dropped_loss': 0, 'dropped_range': 2,
                             'unknown_sender': 1, 'pending': 0, 'send_failed': 0,
                             'duplicated': 0, 'reordered': 0, 'corrupted': 0, 'spoofed': 0})  # no faults
        self.assertEqual(report['work']['scheduled'], 7)  # one datagram per receiver in range, none else
        self.assertEqual(report['params']['latency'], 0.5)
        self.assertEqual(report['params']['range'], self.config['channel']['range'])
        self.assertEqual(report['params']['seed'], SEED)
        self.assertEqual(report['ports'], {'channel': BLOCK, 'rsu': BLOCK + 1,
                                           'avs': {'av1': BLOCK + 2, 'av2': BLOCK + 3, 'av3': BLOCK + 4}})

    def lossy_run(self, name, seed, av_ids):
        out = os.path.join(self.tmp, name)
        self.set_clock(20.0, 0.0)
        self.set_state('av1', 0.0, 0.0)
        self.set_state('av2', 100.0, 0.0)
        self.set_state('av3', 1000.0, 0.0)   # out of av1's range
        proc = self.start(out, seed, av_ids, loss=0.3, latency=0.0)
        n = 1000
        try:
            for i in range(n):
                self.av['av1'].send(b'%04d' % i)
                if i % 10 == 9:
                    time.sleep(0.01)  # paced: no datagram lost in a socket buffer
            self.av['av3'].send(b'av3')   # an AV not in av_ids is an unknown sender
            time.sleep(1.0)
        finally:
            report = self.stop(proc, out)
        print('v2x_channel %s (seed %d, av_ids "%s"): %s' % (name, seed, av_ids, report['counters']))
        got = sorted(int(d) for d in self.av['av2'].payloads())
        self.assertEqual(self.av['av1'].got, [])
        self.assertEqual(self.av['av3'].got, [])
        return report['counters'], got

    def test_loss_is_seeded_and_within_a_binomial_bound(self):
        all_avs, got1 = self.lossy_run('lossy_all', -1, '')            # -1: scenario.yaml's seed (7)
        two_avs, got2 = self.lossy_run('lossy_two', SEED, 'av1, av2')  # the same seed, av3 not driven
        # 1000 datagrams, p = 0.3: mean 300 drops, sd = sqrt(1000 * 0.3 * 0.7) = 14.5; 5 sd = 72.
        for c, got in ((all_avs, got1), (two_avs, got2)):
            self.assertEqual(c['received'], 1001)
            self.assertEqual(c['delivered'], len(got))
            self.assertEqual(c['delivered'] + c['dropped_loss'], 1000)
            self.assertGreaterEqual(c['dropped_loss'], 300 - 72)
            self.assertLessEqual(c['dropped_loss'], 300 + 72)
        # av3 in the run: 1000 m from av1 (1000 datagrams), and its own one
        # reaches neither av1 (1000 m) nor av2 (900 m).
        self.assertEqual(all_avs['dropped_range'], 1000 + 2)
        self.assertEqual(all_avs['unknown_sender'], 0)
        self.assertEqual(two_avs['dropped_range'], 0)     # av3 is no receiver
        self.assertEqual(two_avs['unknown_sender'], 1)    # ... and no sender
        # The same seed and the same datagrams: the same ones lost.
        self.assertEqual(got1, got2)


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'test_v2x_channel', V2xChannel)
