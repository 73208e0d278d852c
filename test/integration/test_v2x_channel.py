#!/usr/bin/python3
"""rostest: the v2x_channel node alone, in the run's step. The test writes a
3-AV scenario folder, starts the node itself under the rostest master with
config/v2x.yaml's parameters (some overridden), plays the bridge (publishes
/sumo/step with the AVs' positions), binds the block's RSU and AV ports and
sends step frames from them (docs/v2x_wire_format.md "Step frames"): a step is
released only when every sender has ended the step before; range filtering at
the sending step's positions, no echo, the RSU reaching everyone, latency in
simulation time (steps), each step's datagrams in index order whatever their
arrival order and the RSU's first, an unknown sender and a bare datagram
dropped, loss 0.3 over 1000 datagrams within a binomial bound and the same
drops for the same seed (scenario's via -1, or given), av_ids, and the
counters of v2x_channel.json written at shutdown.
UDP ports of this test: a free block of 5 from coopdrive_tools.ports, and a port
of its slot outside the block."""
import json
import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import roslib.packages
import rospkg
import rospy
import yaml
from coopdrive.msg import SimStep

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports
_, _OFFSET = free_ports.run_ports(3)
BLOCK = free_ports.port_base(os.path.join(SHARE, 'config', 'v2x.yaml')) + _OFFSET  # channel, RSU, av1..av3
UNKNOWN_PORT = BLOCK + free_ports.SLOT - 2  # in this test's slot, outside the block: no other run's
SEED = 7
AVS = ('av1', 'av2', 'av3')
NAN = float('nan')

# The step carrier (include/coopdrive/v2x/step_frame.hpp), written here from its documentation.
FRAME = struct.Struct('<IBBHdI')
MAGIC = 0x54534443


def frames(step, payloads):
    """Step `step`'s frames: the data frames 0..n-1, then the end frame (n)."""
    return ([FRAME.pack(MAGIC, 1, 0, 0, step, i) + p for i, p in enumerate(payloads)] +
            [FRAME.pack(MAGIC, 1, 1, 0, step, len(payloads))])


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
    """A bound UDP socket of the block; a thread collects the frames that reach it."""

    def __init__(self, port):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
        self.sock.bind(('127.0.0.1', port))
        self.sock.settimeout(0.05)
        self.lock = threading.Lock()
        self.data = {}   # step -> {index: payload}
        self.ends = {}   # step -> count
        self.other = []  # anything that is not a frame
        self.stop = False
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while not self.stop:
            try:
                b, _ = self.sock.recvfrom(65536)
            except socket.timeout:
                continue
            except OSError:
                return
            with self.lock:
                if len(b) < FRAME.size or FRAME.unpack_from(b)[0] != MAGIC:
                    self.other.append(b)
                    continue
                _, _, kind, _, step, index = FRAME.unpack_from(b)
                step = round(step, 6)
                if kind == 1:
                    self.ends[step] = index
                else:
                    self.data.setdefault(step, {})[index] = b[FRAME.size:]

    def released(self, step):
        """Step `step`'s datagrams in index order once its end frame and all of them are here, else None."""
        step = round(step, 6)
        with self.lock:
            if step not in self.ends:
                return None
            got = self.data.get(step, {})
            n = self.ends[step]
            if any(i not in got for i in range(n)):
                return None
            return [got[i] for i in range(n)]

    def send_step(self, step, payloads, order=None):
        f = frames(step, payloads)
        for i in (order or range(len(f))):
            self.sock.sendto(f[i], ('127.0.0.1', BLOCK))

    def send(self, data):
        self.sock.sendto(data, ('127.0.0.1', BLOCK))

    def reset(self):
        with self.lock:
            self.data, self.ends, self.other = {}, {}, []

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
        # not latched: a channel started again must not get the last run's step first
        cls.step_pub = rospy.Publisher('/sumo/step', SimStep, queue_size=10)
        cls.rsu = Port(BLOCK + 1)
        cls.av = {a: Port(BLOCK + 2 + i) for i, a in enumerate(AVS)}
        cls.stranger = Port(UNKNOWN_PORT)
        cls.binary = roslib.packages.find_node(PKG, 'v2x_channel')[0]

    @classmethod
    def tearDownClass(cls):
        for p in list(cls.av.values()) + [cls.rsu, cls.stranger]:
            p.close()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    # ------------------------------------------------------------ helpers
    def step(self, t, positions):
        """The bridge's step t with the AVs in the world at `positions` ({av: (x, y)}, NaN: unknown)."""
        m = SimStep()
        m.header.stamp = rospy.Time.from_sec(t)
        for a in AVS:
            if a in positions:
                m.avs.append(a)
                m.x.append(positions[a][0])
                m.y.append(positions[a][1])
        self.step_pub.publish(m)

    def released(self, t, avs, timeout=5.0):
        """{av: step t's datagrams} once every AV of `avs` has step t's release."""
        self.assertTrue(wait_for(lambda: all(self.av[a].released(t) is not None for a in avs), timeout),
                        'no release of step %.1f at %s' % (t, [a for a in avs if self.av[a].released(t) is None]))
        return {a: self.av[a].released(t) for a in avs}

    def start(self, out, seed, av_ids='', **channel):
        params = dict(self.config)
        params['channel'] = dict(params['channel'], **channel)
        params.update({'scenario': self.scenario, 'v2x_port_offset': self.offset, 'seed': seed,
                       'av_ids': av_ids, 'output_dir': out, 'rsu': True})
        if rospy.has_param('/v2x_channel'):
            rospy.delete_param('/v2x_channel')
        rospy.set_param('/v2x_channel', params)
        for p in list(self.av.values()) + [self.rsu, self.stranger]:
            p.reset()
        proc = subprocess.Popen([self.binary, '__name:=v2x_channel'])
        self.assertTrue(wait_for(lambda: self.step_pub.get_num_connections() > 0, 15.0),
                        'v2x_channel did not subscribe to /sumo/step')
        time.sleep(0.3)
        return proc

    def stop(self, proc, out):
        proc.send_signal(signal.SIGINT)
        self.assertEqual(proc.wait(timeout=20), 0)
        with open(os.path.join(out, 'v2x_channel.json')) as f:
            return json.load(f)

    # ------------------------------------------------------------ tests
    def test_steps_range_latency_rsu_order_unknown_sender(self):
        out = os.path.join(self.tmp, 'lossless')
        proc = self.start(out, SEED, latency=0.25)  # due 0.25 s after the sending step: released 3 steps later
        av1, av2, av3 = self.av['av1'], self.av['av2'], self.av['av3']
        # av1 at 0 m, av2 at 100 m (in the 300 m range); av3's position unknown: out of every AV's range,
        # not of the RSU's.
        pos = {'av1': (0.0, 0.0), 'av2': (100.0, 0.0), 'av3': (NAN, NAN)}
        sends = {  # step -> {sender: [payloads]}; every sender of the world ends every step
            10.0: {'av1': [b'from av1 #1']},
            10.2: {'rsu': [b'from the RSU']},
            10.5: {'av2': [b'from av2']},
            10.8: {'av1': [b'from av1 #2']},
            11.1: {'rsu': [b'r'], 'av1': [b'a', b'b']},
        }
        got = {a: {} for a in AVS}
        try:
            t = 10.0
            for k in range(16):
                t = round(10.0 + 0.1 * k, 6)
                if t >= 10.5:
                    pos['av3'] = (1000.0, 0.0)  # 900 m from av2, 1000 m from av1
                if t >= 10.8:
                    pos['av3'] = (250.0, 0.0)   # in range of av1 (250 m) and av2 (150 m)
                self.step(t, pos)
                if t == 10.2:
                    # av3 has not ended step 10.1 yet: step 10.2 is not released
                    time.sleep(0.5)
                    self.assertIsNone(av1.released(t), 'released before every sender ended the step before')
                    av3.send_step(10.1, [])
                r = self.released(t, AVS)
                for a in AVS:
                    if r[a]:
                        got[a][t] = r[a]
                s = sends.get(t, {})
                self.rsu.send_step(t, s.get('rsu', []))
                for a in AVS:
                    if a == 'av3' and t == 10.1:
                        continue  # sent at 10.2, above
                    payloads = s.get(a, [])
                    # av1's two datagrams of 11.1 arrive end frame first, then b, then a
                    order = [2, 1, 0] if len(payloads) == 2 else None
                    self.av[a].send_step(t, payloads, order)
                if t == 10.0:
                    self.stranger.send(b'from a stranger')  # a port outside the block: dropped
                    av2.send(b'bare')                        # not a step frame: dropped
            time.sleep(0.3)
        finally:
            report = self.stop(proc, out)
        # What each AV got and when: never its own datagram, nothing from the stranger, the RSU's first,
        # a step's datagrams in index order, each 3 steps (0.25 s rounded up) after it was sent.
        self.assertEqual(got['av1'], {10.5: [b'from the RSU'], 10.8: [b'from av2'], 11.4: [b'r']})
        self.assertEqual(got['av2'], {10.3: [b'from av1 #1'], 10.5: [b'from the RSU'], 11.1: [b'from av1 #2'],
                                      11.4: [b'r', b'a', b'b']})
        self.assertEqual(got['av3'], {10.5: [b'from the RSU'], 11.1: [b'from av1 #2'], 11.4: [b'r', b'a', b'b']})
        for p in list(self.av.values()):
            self.assertEqual(p.other, [])
        # received 8 (one of them unknown); delivered 1 + 3 + 1 + 2 + 3 + 2 + 2; out of range:
        # av1 -> av3 (unknown position), av2 -> av3 (900 m).
        c = report['counters']
        self.assertEqual(c, {'received': 8, 'delivered': 14, 'dropped_loss': 0, 'dropped_range': 2,
                             'unknown_sender': 1, 'pending': 0, 'send_failed': 0,
                             'duplicated': 0, 'reordered': 0, 'corrupted': 0, 'spoofed': 0,
                             'bare': 1, 'late': 0, 'lost': 0, 'bad_fcs': 0, 'receiver_gone': 0})  # no faults
        self.assertEqual(report['work']['scheduled'], 14)  # one datagram per receiver in range, none else
        # the first step's, 15 after it, and 11.6's at once after the last frames of 11.5
        self.assertEqual(report['steps']['released'], 17)
        self.assertAlmostEqual(report['steps']['last'], 11.6, places=6)
        self.assertEqual(report['params']['latency'], 0.25)
        self.assertEqual(report['params']['range'], self.config['channel']['range'])
        self.assertEqual(report['params']['seed'], SEED)
        self.assertEqual(report['ports'], {'channel': BLOCK, 'rsu': BLOCK + 1,
                                           'avs': {'av1': BLOCK + 2, 'av2': BLOCK + 3, 'av3': BLOCK + 4}})

    def lossy_run(self, name, seed, av_ids):
        out = os.path.join(self.tmp, name)
        proc = self.start(out, seed, av_ids, loss=0.3, latency=0.0)
        driven = [a for a in AVS if not av_ids or a in av_ids]
        pos = {'av1': (0.0, 0.0), 'av2': (100.0, 0.0), 'av3': (1000.0, 0.0)}   # av3 out of av1's range
        pos = {a: p for a, p in pos.items() if a in driven}
        got = []
        n, per_step = 1000, 10
        try:
            for k in range(n // per_step + 3):
                t = round(20.0 + 0.1 * k, 6)
                self.step(t, pos)
                r = self.released(t, driven)
                got += r['av2']
                self.assertEqual(r['av1'], [])
                if 'av3' in r:
                    self.assertEqual(r['av3'], [])
                first = k * per_step
                self.rsu.send_step(t, [])
                self.av['av1'].send_step(t, [b'%04d' % i for i in range(first, min(first + per_step, n))])
                self.av['av2'].send_step(t, [])
                # av3 once, after av1's last: in av_ids an AV whose datagram reaches no one, else an unknown sender
                self.av['av3'].send_step(t, [b'av3'] if k == n // per_step else [])
        finally:
            report = self.stop(proc, out)
        print('v2x_channel %s (seed %d, av_ids "%s"): %s' % (name, seed, av_ids, report['counters']))
        return report['counters'], sorted(int(d) for d in got)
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
