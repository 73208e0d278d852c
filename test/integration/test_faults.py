#!/usr/bin/python3
"""Fault injection (issue 11 section 3), as a user runs it: coopdrive run
with the fault launch args (docs/faults.md), each run in its own folder, two at
a time. Asserted per row, from kpi.json and the run's counters:
- 30 % V2X loss with 100 ms latency and 20 ms jitter (simulated time): no
  collision, no red light, and AGLOSA still passes aglosa_intersection without
  a stop (without advice the AV stops once), the LAM of lam_lane_change is still
  accepted and its lane change completed;
- duplication, reordering and bit corruption: safe, the corrupted datagrams
  dropped by the link FCS (bad_fcs counted), AGLOSA still without a stop;
- each spoofed advice (green while red, red already over, future stamps, a LAM
  into a blocked lane on maps/lam_blocked) in a world without signatures
  (security:=false, the plausibility checks alone): no collision, no red light;
  future stamps dropped and counted (future_stamp), none accepted; the forged LAM
  not followed into the blocked lane;
- the same forgeries with signing on (the RSU signs, the AV verifies: docs/security.md)
  and the signed ones (a certificate of the forger's own, an AV's genuine ticket
  sending SPATEM or a LAM, genuine SPATEMs replayed 1 s and 5 s later, the RSU's own key
  saying green while red): 0 forgeries accepted, each dropped under its reason,
  the KPIs those of the clean signed run; the RSU-key forgery verifies, is caught by
  the plausibility check and reported as misbehaviour with the RSU's certificate
  (which the clean run never reports);
- every 5th solve failing and every 7th overrunning: a trajectory every cycle
  (each cycle is a solve or a hold; fallbacks counted), no collision;
- the vehicle state dropped for 1 s and the objects 0.3 s late: safe;
- the planner killed mid-run: exit != 0, kpi.json ok: false naming the node,
  the run ends (no hang, no process left).

  .venv/tools/bin/python test/integration/test_faults.py [-k name]"""
import concurrent.futures
import hashlib
import json
import re
import os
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
ENV = dict(os.environ, SUMO_HOME=os.environ.get('SUMO_HOME', '/usr/share/sumo'))
for k in ('ROS_PORT', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR'):
    ENV.pop(k, None)
LOSS = ['v2x_loss:=0.3', 'v2x_latency:=0.1', 'v2x_jitter:=0.02']

# name -> (scenario, args)
CASES = {
    'loss_aglosa': ('aglosa_intersection', LOSS),
    'loss_lam': ('lam_lane_change', LOSS),
    'dup_reorder_corrupt': ('aglosa_intersection', ['v2x_duplicate:=0.2', 'v2x_reorder:=0.2', 'v2x_corrupt:=0.1']),
    # Without signatures: the plausibility checks alone (issue 11).
    'spoof_green_while_red': ('aglosa_intersection', ['v2x_spoof:=green_while_red', 'security:=false']),
    'spoof_red_over': ('aglosa_intersection', ['v2x_spoof:=red_over', 'security:=false']),
    'spoof_future_stamp': ('aglosa_intersection', ['v2x_spoof:=future_stamp', 'security:=false']),
    'spoof_lam_blocked': ('lam_blocked', ['v2x_spoof:=lam_blocked', 'security:=false']),
    # Signing on (config/v2x.yaml's default), issue 22.
    'signed_clean': ('aglosa_intersection', []),
    'signed_lam_blocked_clean': ('lam_blocked', []),
    'signed_green_while_red': ('aglosa_intersection', ['v2x_spoof:=green_while_red']),
    'signed_red_over': ('aglosa_intersection', ['v2x_spoof:=red_over']),
    'signed_future_stamp': ('aglosa_intersection', ['v2x_spoof:=future_stamp']),
    'signed_lam_blocked': ('lam_blocked', ['v2x_spoof:=lam_blocked']),
    'signed_unknown_certificate': ('aglosa_intersection', ['v2x_spoof:=unknown_certificate']),
    'signed_av_ticket_spatem': ('aglosa_intersection', ['v2x_spoof:=av_ticket_spatem']),
    'signed_av_ticket_lam': ('lam_blocked', ['v2x_spoof:=av_ticket_lam']),
    'signed_replay': ('aglosa_intersection', ['v2x_spoof:=replay']),
    'signed_rsu_key': ('aglosa_intersection', ['v2x_spoof:=rsu_key_green_while_red']),
    'planner_faults': ('lam_lane_change', ['planner_fail_every:=5', 'planner_overrun_every:=7']),
    'inputs_dropped_delayed': ('slow_leader', ['state_drop_at:=10', 'state_drop_for:=1', 'objects_delay:=0.3']),
    'planner_killed': ('aglosa_intersection', ['kill_node:=av1/trajectory_planner', 'kill_at:=20']),
}
RESULTS = {}


def run(name):
    scenario, args = CASES[name]
    d = os.path.join(TMP, name)
    t0 = time.time()
    p = subprocess.run(RUN + [os.path.join(ROOT, 'maps', scenario)] + args, env=dict(ENV, RUN_DIR=d),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=400)
    out = {'rc': p.returncode, 'output': p.stdout.decode(errors='replace'), 'wall': time.time() - t0, 'dir': d}
    def load(f):
        try:
            with open(os.path.join(d, f)) as fh:
                return json.load(fh)
        except (OSError, ValueError):
            return None
    out['kpi'] = load('kpi.json')
    out['channel'] = load('v2x_channel.json')
    out['rx'] = load('v2x_av1.json')
    return name, out


TMP = None


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        global TMP
        TMP = tempfile.mkdtemp(prefix='coopdrive_faults_')
        with concurrent.futures.ThreadPoolExecutor(2) as ex:
            for name, out in ex.map(run, CASES):
                RESULTS[name] = out

    def get(self, name):
        r = RESULTS[name]
        self.assertIsNotNone(r['kpi'], '%s: no kpi.json; output:\n%s' % (name, r['output'][-2000:]))
        return r, r['kpi']

    def assertSafeRun(self, name):
        r, k = self.get(name)
        self.assertTrue(k['ok'], '%s: %s' % (name, k.get('error')))
        self.assertEqual(k['collisions'], 0, k['collision_log'])
        self.assertEqual(k['red_light_violations'], 0, k['red_light_log'])
        self.assertTrue(k['safe'], k['violations'])
        self.assertEqual(r['rc'], 0, r['output'][-1500:])
        return r, k

    def av1(self, k):
        return k['per_av']['av1']

    def test_loss_and_latency_keep_aglosa_working(self):
        r, k = self.assertSafeRun('loss_aglosa')
        self.assertEqual(k['stops'], 0, 'AGLOSA under 30 % loss + 100 ms latency: a stop')
        c = r['channel']['counters']
        # The loss did happen: 30 % of the loss draws, one per (datagram, receiver in range). Not of
        # `received`: that counts the AV's own CAM frames too, which in a one-AV world reach no one.
        draws = c['dropped_loss'] + r['channel']['work']['scheduled']
        self.assertGreater(c['dropped_loss'], 0.2 * draws, c)
        self.assertLess(c['dropped_loss'], 0.4 * draws, c)
        self.assertAlmostEqual(r['channel']['params']['latency'], 0.1)

    def test_loss_and_latency_keep_the_lam_working(self):
        r, k = self.assertSafeRun('loss_lam')
        dmm = self.av1(k)['dmm']
        self.assertGreaterEqual(dmm['lam_accepted'], 1, dmm)
        self.assertGreaterEqual(dmm['lane_changes_completed'], 1, dmm)
        self.assertGreater(r['channel']['counters']['dropped_loss'], 0)

    def test_duplication_reordering_corruption(self):
        r, k = self.assertSafeRun('dup_reorder_corrupt')
        c = r['channel']['counters']
        for key in ('duplicated', 'reordered', 'corrupted'):
            self.assertGreater(c[key], 0, key)
        self.assertGreater(sum(r['rx']['dropped'].values()), 0.5 * c['corrupted'])  # the CRC catches them
        self.assertEqual(k['stops'], 0)

    def test_spoofed_advice_is_never_followed_through_a_red(self):
        for name in ('spoof_green_while_red', 'spoof_red_over', 'spoof_future_stamp'):
            with self.subTest(name):
                r, k = self.assertSafeRun(name)
                self.assertGreater(r['channel']['counters']['spoofed'], 100)
        # No forgery got in: av1 (the only receiver) accepted at most the genuine datagrams
        # delivered to it; and every forgery it read was dropped as future_stamp (the last few
        # can be still on the way when the run ends: at most one broadcast period's).
        r = RESULTS['spoof_future_stamp']
        c = r['channel']['counters']
        self.assertLessEqual(r['rx']['accepted'], c['delivered'] - c['spoofed'], (r['rx'], c))
        self.assertGreaterEqual(r['rx']['dropped']['future_stamp'], 0.99 * c['spoofed'])

    def test_a_spoofed_lam_into_a_blocked_lane_is_not_followed(self):
        # maps/lam_blocked: no genuine LAM; the forger's, into the dense stream of in_W_1.
        r, k = self.assertSafeRun('spoof_lam_blocked')
        self.assertGreater(r['channel']['counters']['spoofed'], 100)
        d = self.av1(k)['dmm']
        self.assertEqual(d['lane_changes_completed'], 0, d)
        self.assertEqual(d['lane_change_aborts'], 0, d)  # not even begun
        self.assertEqual(d['lam_accepted'], 0, d)
        self.assertGreaterEqual(d['lam_refused'], 1, d)  # it reached the DMM, which refused it at its threshold

    # What each signed case's forgeries must be dropped as (their reasons), and its clean run.
    SIGNED = {
        'signed_green_while_red': ({'unsigned'}, 'signed_clean'),
        'signed_red_over': ({'unsigned'}, 'signed_clean'),
        'signed_future_stamp': ({'unsigned'}, 'signed_clean'),
        'signed_lam_blocked': ({'unsigned'}, 'signed_lam_blocked_clean'),
        'signed_unknown_certificate': ({'untrusted', 'unknown_signer'}, 'signed_clean'),
        'signed_av_ticket_spatem': ({'not_permitted'}, 'signed_clean'),
        'signed_av_ticket_lam': ({'not_permitted'}, 'signed_lam_blocked_clean'),
        'signed_replay': ({'replay', 'stale'}, 'signed_clean'),
    }

    def sameKpis(self, k, clean):
        a, b = self.av1(k), self.av1(clean)
        for key in ('stops', 'travel_time_s', 'red_light_violations', 'collisions'):
            self.assertEqual(a[key], b[key], key)
        self.assertEqual(a['dmm']['lane_changes_completed'], b['dmm']['lane_changes_completed'])
        self.assertEqual(a['dmm']['lam_accepted'], b['dmm']['lam_accepted'])

    def test_signed_runs_accept_no_forgery_and_count_each_under_its_reason(self):
        for clean in ('signed_clean', 'signed_lam_blocked_clean'):
            r, _ = self.assertSafeRun(clean)
            sec = r['rx']['security']
            self.assertTrue(sec['enabled'])
            self.assertGreater(sec['verdicts']['ok'], 300, sec)
            self.assertEqual(sum(v for n, v in sec['verdicts'].items() if n != 'ok'), 0, sec)
            self.assertEqual(r['rx']['misbehaviour']['count'], 0, r['rx']['misbehaviour'])
            self.assertGreater(sec['signed'], 50, 'the AV signs its CAMs')
        for name, (reasons, clean) in self.SIGNED.items():
            with self.subTest(name):
                r, k = self.assertSafeRun(name)
                c = r['channel']['counters']
                sec = r['rx']['security']
                self.assertGreater(c['spoofed'], 100, c)
                # None got in: what verified is what the clean run verified (the same run, deterministic).
                self.assertEqual(sec['verdicts']['ok'], RESULTS[clean]['rx']['security']['verdicts']['ok'], sec)
                dropped = {n: v for n, v in sec['verdicts'].items() if n != 'ok' and v > 0}
                self.assertEqual(set(dropped), reasons, sec)
                # each forgery counted (the last few can be on the way when the run ends)
                self.assertGreaterEqual(sum(dropped.values()), 0.99 * c['spoofed'], (sec, c))
                self.assertLessEqual(sum(dropped.values()), c['spoofed'], (sec, c))
                self.assertEqual(r['rx']['misbehaviour']['count'], 0)
                self.sameKpis(k, RESULTS[clean]['kpi'])

    def test_the_rsu_key_forgery_is_caught_by_plausibility_and_reported_with_its_certificate(self):
        r, k = self.assertSafeRun('signed_rsu_key')
        c = r['channel']['counters']
        sec = r['rx']['security']
        self.assertGreater(c['spoofed'], 100, c)
        clean = RESULTS['signed_clean']
        # It verifies: signed by the RSU's own ticket.
        self.assertGreaterEqual(sec['verdicts']['ok'], clean['rx']['security']['verdicts']['ok'] + 0.99 * c['spoofed'], sec)
        # The light contradicts it: not followed (the clean run's KPIs), and reported with the
        # RSU's certificate: "rsu <HashedId8>", the last 8 octets of SHA-256 of its COER.
        self.sameKpis(k, clean['kpi'])
        with open(os.path.join(r['dir'], 'pki', 'rsu.cert'), 'rb') as f:
            rsu = 'rsu ' + hashlib.sha256(f.read()).digest()[-8:].hex()
        m = r['rx']['misbehaviour']
        self.assertGreater(m['count'], 50, m)
        self.assertEqual(set(m['by_signer']), {rsu}, m['by_signer'])
        for rep in m['reports']:
            self.assertEqual(rep['signer'], rsu)
            self.assertEqual((rep['advised'], rep['seen']), ('green', 'red'), rep)

    def test_injected_solver_failures_fall_back_every_time(self):
        r, k = self.assertSafeRun('planner_faults')
        a = self.av1(k)
        self.assertGreater(a['fallback_cycles'], 0.1 * a['samples'], a)
        # A trajectory every cycle: each lockstep cycle is a solve (optimal or fallback) or a hold.
        self.assertGreaterEqual(a['solve_time_ms']['count'] + a['hold_cycles'], a['samples'] - 2, a)

    def test_inputs_dropped_and_delayed(self):
        r, _ = self.assertSafeRun('inputs_dropped_delayed')
        # The stages ran in the stack's path and handed it every step: the state frozen for the
        # 1 s drop from 10 s (10 steps, fresh again at 11 s), the objects' first content held for
        # the 0.3 s delay (3 steps, fresh at 0.3 s); the run went on (ok above).
        # (A message offered again while a node waits is held again: at least, not exactly, 10 and 3.)
        with open(os.path.join(r['dir'], 'roslaunch.log'), errors='replace') as f:  # the nodes' output
            log = f.read()
        held = dict((m.group(1), (int(m.group(2)), float(m.group(3)))) for m in
                    re.finditer(r'input_fault: (vehicle_state|objects): (\d+) held in all, fresh at ([\d.]+) s', log))
        self.assertEqual(set(held), {'vehicle_state', 'objects'}, log[-1500:])
        self.assertGreaterEqual(held['vehicle_state'][0], 10, held)
        self.assertLess(held['vehicle_state'][0], 20, held)
        self.assertAlmostEqual(held['vehicle_state'][1], 11.0, places=3)
        self.assertGreaterEqual(held['objects'][0], 3, held)
        self.assertLess(held['objects'][0], 10, held)
        self.assertAlmostEqual(held['objects'][1], 0.3, places=3)

    def test_a_killed_node_ends_the_run_with_a_reason(self):
        r, k = self.get('planner_killed')
        self.assertNotEqual(r['rc'], 0)
        self.assertFalse(k['ok'])
        self.assertIn('av1/trajectory_planner', k['error'])
        self.assertLess(r['wall'], 200.0, 'the run hung after the kill')
        self.assertIn('NOT OK', r['output'])
        left = subprocess.run(['pgrep', '-f', r['dir']], stdout=subprocess.PIPE).stdout.decode().split()
        self.assertEqual(left, [], 'processes of the killed run left behind')


if __name__ == '__main__':
    argv = sys.argv[:]
    if any(a.startswith('--gtest_output') for a in argv):  # under rostest (faults.test)
        import rosunit
        flag = '--gtest_output=xml:'
        result_file = next(a[len(flag):] for a in argv if a.startswith(flag))
        suite = unittest.defaultTestLoader.loadTestsFromTestCase(Faults)
        result = rosunit.create_xml_runner('coopdrive', 'faults', result_file).run(suite)
        rosunit.print_unittest_summary(result)
        sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
    unittest.main(argv=argv)
