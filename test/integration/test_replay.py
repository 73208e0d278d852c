#!/usr/bin/python3
"""rostest: replay of the shipped GLOSA recording (test/data/glosa_griesheim.bag,
made with record_glosa.launch on maps/griesheim_track) through replay_glosa.launch:
no RSU runs, the recorded datagrams go through v2x_interface's decoder. The ego
follows the AGLOSA speed and crosses without stopping; without the replay the
same track makes it stop at the red light; a bad bag fails at start by name. The
recorded datagrams are ETSI (GeoNetworking frames with MAPEM and SPATEM, issue 20):
the AV matches the recorded MAPEM to its map and reads the SPaT through it. A bag
of the project's old format (test/data/glosa_griesheim_old_format.bag) is read,
every GLOSA datagram in it dropped and counted (old_format), and the ego stops."""
import csv
import json
import os
import shutil
import sys
import tempfile
import unittest

import rospkg

PKG = 'coopdrive'
SHARE = rospkg.RosPack().get_path(PKG)
from coopdrive_tools import ports as free_ports  # (each run its own ROS port and V2X block)
from coopdrive_tools import procs as reap  # (what a roslaunch left behind)
BAG = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data', 'glosa_griesheim.bag')
if not os.path.exists(BAG):  # installed test: the source tree's data
    BAG = os.path.join(SHARE, 'test', 'data', 'glosa_griesheim.bag')
OLD_BAG = os.path.join(os.path.dirname(BAG), 'glosa_griesheim_old_format.bag')
PCAP = os.path.join(os.path.dirname(BAG), 'glosa_griesheim.pcap')  # a session recorded with pcap:=true
TRACK = os.path.join(SHARE, 'maps', 'griesheim_track')
STOP_LINE_S = 850.0   # in_0's length [m]
GREEN_AT = 75.0       # J turns green again [s] (track.tll.xml)
FRONT = 2.2           # urdf: CoG to front bumper [m]


def num(v):
    try:
        return float(v)
    except ValueError:
        return v


def launch(launch_file, out_dir, args):
    port, offset = free_ports.run_ports()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
    cmd = ['roslaunch', '-p', str(port), os.path.join(SHARE, 'launch', launch_file),
           'output_dir:=' + out_dir, 'v2x_port_offset:=%d' % offset] + list(args)
    _, out = reap.run_roslaunch(cmd, env, out_dir.rstrip('/') + '_ros_log', 600)
    kpi_path = os.path.join(out_dir, 'kpi.json')
    kpi = json.load(open(kpi_path)) if os.path.exists(kpi_path) else None
    log = []
    if os.path.exists(os.path.join(out_dir, 'av1_log.csv')):
        with open(os.path.join(out_dir, 'av1_log.csv')) as f:
            log = [{k: num(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return kpi, log, out


class Replay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='coopdrive_replay_')
        cls.replay = launch('replay_glosa.launch', os.path.join(cls.tmp, 'replay'),
                            ['bag:=' + os.path.abspath(BAG)])
        cls.bare = launch('drive.launch', os.path.join(cls.tmp, 'bare'),
                          ['scenario:=' + TRACK, 'rsu:=false'])
        cls.old = launch('replay_glosa.launch', os.path.join(cls.tmp, 'old'), ['bag:=' + os.path.abspath(OLD_BAG)])
        cls.pcap = launch('replay_glosa.launch', os.path.join(cls.tmp, 'pcap'), ['bag:=' + os.path.abspath(PCAP)])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_replay_follows_the_zone_speed_and_crosses_without_stopping(self):
        kpi, log, out = self.replay
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        import rosbag  # the Debian ROS Python (/usr/bin/python3)
        with rosbag.Bag(BAG) as b:
            recorded = b.get_message_count(topic_filters=['/av1/v2x/raw'])
        self.assertGreater(recorded, 500)
        self.assertIn('v2x_replay: %d datagrams' % recorded, out)  # every recorded datagram fed
        self.assertEqual(kpi['collisions'], 0)
        self.assertEqual(kpi['red_light_violations'], 0)
        self.assertEqual(kpi['stops'], 0)
        self.assertTrue(kpi['arrived'])
        crossing = next(r['t'] for r in log if r['s'] + FRONT >= STOP_LINE_S)
        self.assertGreaterEqual(crossing, GREEN_AT)
        last150 = [r['speed'] for r in log if STOP_LINE_S - 150.0 <= r['s'] + FRONT <= STOP_LINE_S]
        self.assertGreater(min(last150), 0.1)
        # After settling (3 s into the advice) the driven speed follows the AGLOSA speed.
        advised = [r for r in log if r['speed_source'] == 'aglosa' and r['aglosa_speed'] > 0]
        self.assertTrue(advised, 'the replayed advice never set v_des')
        t0 = advised[0]['t'] + 3.0
        settled = [r for r in advised if r['t'] >= t0]
        self.assertGreater(len(settled), 200)  # > 20 s of it
        row = max(settled, key=lambda r: abs(r['speed'] - r['aglosa_speed']))
        worst = abs(row['speed'] - row['aglosa_speed'])
        self.assertLessEqual(worst, 1.5, 'max |v - v_aglosa| = %.2f m/s at t = %.1f s (v %.2f, v_aglosa %.4f, s %.1f)'
                             % (worst, row['t'], row['speed'], row['aglosa_speed'], row['s']))

    def test_without_the_replay_the_ego_stops_at_the_red_light(self):
        kpi, log, out = self.bare
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        self.assertEqual(kpi['red_light_violations'], 0)
        self.assertGreaterEqual(kpi['stops'], 1)
        self.assertGreater(kpi['travel_time_s'], self.replay[0]['travel_time_s'])

    def test_the_replayed_mapem_is_matched_and_read(self):
        kpi, log, out = self.replay
        rx = json.load(open(os.path.join(self.tmp, 'replay', 'v2x_av1.json')))
        self.assertEqual(rx['mapem_intersections_matched'], 1, rx)
        self.assertEqual(rx['mapem_lanes_matched'], 2, rx)  # the track's one ingress and one egress lane
        self.assertEqual(rx['mapem_problems'], [])
        self.assertGreater(rx['its']['accepted'], 500)
        self.assertEqual(rx['old_format'], 0)

    def test_a_pcap_replays_like_the_bag(self):
        import subprocess
        from coopdrive_tools import cpp
        kpi, log, out = self.pcap
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        frames = subprocess.run([cpp.find('its_pcap'), 'read', PCAP], capture_output=True, text=True, check=True)
        n = len(frames.stdout.splitlines())
        self.assertGreater(n, 500)
        self.assertIn('v2x_replay: %d datagrams' % n, out)  # every captured frame fed
        self.assertEqual(kpi['stops'], 0)
        self.assertEqual(kpi['red_light_violations'], 0)
        self.assertLess(kpi['travel_time_s'], self.bare[0]['travel_time_s'])
        rx = json.load(open(os.path.join(self.tmp, 'pcap', 'v2x_av1.json')))
        self.assertEqual(rx['mapem_lanes_matched'], 2, rx)

    def test_a_bag_of_the_old_format_is_dropped_and_counted(self):
        kpi, log, out = self.old
        self.assertTrue(kpi and kpi['ok'], out[-3000:])
        import rosbag
        with rosbag.Bag(OLD_BAG) as b:
            recorded = b.get_message_count(topic_filters=['/av1/v2x/raw'])
        self.assertGreater(recorded, 500)
        rx = json.load(open(os.path.join(self.tmp, 'old', 'v2x_av1.json')))
        self.assertEqual(rx['old_format'], recorded, rx)  # every one of its GLOSA datagrams, none read
        self.assertFalse([r for r in log if r['speed_source'] == 'aglosa'])
        self.assertGreaterEqual(kpi['stops'], 1)  # without advice it stops at the red, as without the replay
        self.assertEqual(kpi['red_light_violations'], 0)

    def test_a_missing_bag_fails_at_start_naming_it(self):
        kpi, log, out = launch('replay_glosa.launch', os.path.join(self.tmp, 'nobag'),
                               ['bag:=/nonexistent/session.bag'])
        self.assertIn("cannot read bag '/nonexistent/session.bag'", out)
        self.assertFalse(kpi and kpi['ok'])


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'replay', Replay)
