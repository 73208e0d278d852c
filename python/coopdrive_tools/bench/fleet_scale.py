"""The many-AVs scale figure (issue 10, section 5): N AVs, each with its full
stack, plus background traffic on the Bologna network (maps/bologna_acosta's
net, coopdrive make-scenario fleet; above 40 AVs with --lanes-apart), for N in --avs (default 1 5 10 20).
Per N, --repeats runs (default 1: a 20-AV run is minutes), each headless in
lockstep at full speed, its own ROS master and V2X port block
(coopdrive run). Reports per N:
  - the real-time factor (kpi.json: simulated / wall time of the stepping loop)
  - per-AV solve time p99 (median and max over the AVs) and deadline misses
  - start-up: roslaunch start to the first SUMO step (the bridge's log line)
  - where the CPU goes: each process's user+system CPU time (from /proc, sampled
    until it exits), summed per kind: trajectory_planner, tactical_decision,
    dmm, vehicle_sim, vehicle_controller, v2x_interface, v2x_channel,
    sumo_bridge (libtraci client + KPIs), sumo (SUMO itself), rsu_emulator,
    rosmaster/rosout/roslaunch (ROS); with the AVs' nodes as nodelets
    (launch/av.launch nodelets:=true, the default) an AV's nodes are one
    process, av_process (av_stack; their CPU is not split by node); with
    nodelets:=false each node its own process, counted by kind; the map load is its
    own figure (bench/map_load)
  - the process count: every process of the run seen (by kind)
Writes out/bench/fleet_scale.json and prints a markdown table. The machine
(nproc, CPU model) goes with it.

  coopdrive bench fleet [--avs 1 5 10 20] [--duration 60] [--repeats 1] [--out out/bench] [--launch-args nodelets:=false]"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time

from coopdrive_tools import ROOT

KINDS = ['trajectory_planner', 'tactical_decision', 'dmm', 'vehicle_sim', 'vehicle_controller', 'v2x_interface',
         'v2x_channel', 'sumo_bridge', 'rsu_emulator', 'sumo']
TICK = os.sysconf('SC_CLK_TCK')


def cpu_model():
    for line in open('/proc/cpuinfo'):
        if line.startswith('model name'):
            return line.split(':', 1)[1].strip()
    return '?'


def descendants(pid):
    """All pids in the process tree under pid."""
    children = {}
    for p in os.listdir('/proc'):
        if not p.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % p) as f:
                st = f.read()
            ppid = int(st[st.rfind(')') + 2:].split()[1])
            children.setdefault(ppid, []).append(int(p))
        except (OSError, ValueError, IndexError):
            continue
    out, todo = [], [pid]
    while todo:
        q = todo.pop()
        for c in children.get(q, []):
            out.append(c)
            todo.append(c)
    return out


def kind_of(pid):
    try:
        cmd = open('/proc/%d/cmdline' % pid, 'rb').read().split(b'\0')
    except OSError:
        return None
    exe = os.path.basename(cmd[0].decode(errors='replace')) if cmd and cmd[0] else ''
    args = b' '.join(cmd).decode(errors='replace')
    if exe in KINDS:
        return exe
    if exe == 'av_stack':
        return 'av_process'
    if exe == 'nodelet':
        return 'av_process' if cmd[1:2] == [b'manager'] else 'nodelet_load'

    if exe in ('sumo', 'sumo-gui'):
        return 'sumo'
    if 'rosmaster' in args or 'rosout' in args or 'roslaunch' in args:
        return 'ros'
    return 'other'


def cpu_seconds(pid):
    try:
        with open('/proc/%d/stat' % pid) as f:
            st = f.read()
        fields = st[st.rfind(')') + 2:].split()
        return (int(fields[11]) + int(fields[12])) / TICK
    except (OSError, ValueError, IndexError):
        return None


def mentioning(text):
    """Pids whose command line contains `text` (SUMO, started by libtraci, is not a descendant)."""
    out = []
    for p in os.listdir('/proc'):
        if p.isdigit():
            try:
                if text.encode() in open('/proc/%s/cmdline' % p, 'rb').read():
                    out.append(int(p))
            except OSError:
                pass
    return out


class CpuSampler(threading.Thread):
    """Samples the CPU time of every process under `root` (and of those naming `marker` on their
    command line) every 0.5 s; keeps the last per pid."""

    def __init__(self, root, marker):
        super().__init__(daemon=True)
        self.root, self.marker, self.last, self.kind, self.stop = root, marker, {}, {}, False

    def run(self):
        while not self.stop:
            for p in set(descendants(self.root)) | set(mentioning(self.marker)):
                c = cpu_seconds(p)
                if c is None:
                    continue
                if p not in self.kind:
                    self.kind[p] = kind_of(p)
                self.last[p] = c
            time.sleep(0.5)

    def counts(self):
        n = {}
        for p in self.last:
            k = self.kind.get(p) or 'other'
            n[k] = n.get(k, 0) + 1
        return n

    def totals(self):
        t = {}
        for p, c in self.last.items():
            k = self.kind.get(p) or 'other'
            t[k] = t.get(k, 0.0) + c
        return t


def v2x_counts(run_dir):
    """The run's V2X traffic: the channel's counters and work, the CAMs the AVs sent."""
    out = {}
    p = os.path.join(run_dir, 'v2x_channel.json')
    if os.path.exists(p):
        ch = json.load(open(p))
        out['channel'] = dict(ch['counters'], **ch.get('work', {}))
    cams = platoon = cam_bytes = platoon_bytes = 0
    for f in os.listdir(run_dir) if os.path.isdir(run_dir) else []:
        if f.startswith('v2x_') and f.endswith('.json') and f != 'v2x_channel.json':
            r = json.load(open(os.path.join(run_dir, f)))
            cams += r.get('sent_cam', 0)
            platoon += r.get('sent_platoon', 0)
            cam_bytes += r.get('sent_cam_bytes', 0)  # GN frames: each CAM with MAVEN's awareness message
            platoon_bytes += r.get('sent_platoon_bytes', 0)
    out['sent_cam'], out['sent_platoon'] = cams, platoon
    out['sent_cam_bytes'], out['sent_platoon_bytes'] = cam_bytes, platoon_bytes
    return out


def run_once(n, duration, out_root, seed, launch_args=()):
    folder = os.path.join(out_root, 'fleet_%d' % n)
    # Beyond the ~43 routes with distinct first edges, two AVs may start side by side on one edge.
    subprocess.run([sys.executable, '-m', 'coopdrive_tools.generators.fleet', '--avs', str(n),
                    '--out', folder, '--duration', str(duration), '--seed', str(seed)] +
                   (['--lanes-apart'] if n > 40 else []), check=True)
    out = os.path.join(out_root, 'runs')
    env = dict(os.environ, OUT_DIR=out)
    t0 = time.time()
    proc = subprocess.Popen([sys.executable, '-m', 'coopdrive_tools', 'run', folder] + list(launch_args), env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sampler = CpuSampler(proc.pid, os.path.join(out, 'fleet_%d' % n))
    sampler.start()
    log, = proc.communicate(timeout=7200)[:1]
    sampler.stop = True
    sampler.join()
    wall = time.time() - t0
    name = 'fleet_%d' % n
    kpi = json.load(open(os.path.join(out, name, 'kpi.json')))
    startup = None
    rl = os.path.join(out, name, 'roslaunch.log')
    if os.path.exists(rl):
        m = re.search(r'startup ([0-9.]+) s', open(rl, errors='replace').read())
        startup = float(m.group(1)) if m else None
    p99 = [a['solve_time_ms']['p99'] for a in kpi['per_av'].values() if a.get('solve_time_ms')]
    return {'avs': n, 'ok': kpi['ok'], 'real_time_factor': kpi.get('real_time_factor'), 'wall_s': wall,
            'startup_s': startup, 'solve_p99_ms_median': statistics.median(p99) if p99 else None,
            'solve_p99_ms_max': max(p99) if p99 else None, 'deadline_misses': kpi.get('deadline_misses'),
            'collisions': kpi.get('collisions'), 'cpu_s': sampler.totals(), 'processes': sampler.counts(),
            'run_dir': os.path.join(out, name), 'v2x': v2x_counts(os.path.join(out, name)),
            'tail': log[-800:] if not kpi['ok'] else ''}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--avs', type=int, nargs='+', default=[1, 5, 10, 20])
    ap.add_argument('--duration', type=float, default=60.0, help='[s] simulated per run')
    ap.add_argument('--repeats', type=int, default=1)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--config-dir', default='', help='a config folder to run with (roslaunch config_dir:=), e.g. a '
                    'copy of config/ with another CAM rule')
    ap.add_argument('--launch-args', nargs='*', default=[], metavar='name:=value',
                    help='launch args of every run (e.g. nodelets:=false: each node its own process)')
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix='fleet_scale_', dir=args.out)
    results = []
    for n in args.avs:
        for r in range(args.repeats):
            res = run_once(n, args.duration, work, args.seed + r, list(args.launch_args) +
                           (['config_dir:=' + os.path.abspath(args.config_dir)] if args.config_dir else []))
            print('N=%d run %d: RTF %.2f, startup %s s, solve p99 median %.1f ms' % (
                n, r, res['real_time_factor'] or 0, res['startup_s'], res['solve_p99_ms_median'] or 0), flush=True)
            results.append(res)
    doc = {'machine': {'nproc': os.cpu_count(), 'cpu': cpu_model()}, 'duration_s': args.duration,
           'launch_args': args.launch_args, 'runs': results}
    path = os.path.join(args.out, 'fleet_scale.json')
    json.dump(doc, open(path, 'w'), indent=1)
    print('\n| AVs | RTF | start-up [s] | solve p99 [ms] median / max over AVs | deadline misses | processes (AV stacks) '
          '| CPU s: planner / tactical+dmm / sim+ctrl / v2x / AV process (nodelets) / bridge / SUMO / ROS |')
    print('|---|---|---|---|---|---|---|')
    for r in results:
        c = r['cpu_s']
        g = lambda *ks: sum(c.get(k, 0.0) for k in ks)
        n = r['processes']
        stacks = sum(v for k, v in n.items() if k in KINDS[:6] or k in ('av_process', 'nodelet_load'))
        print('| %d | %.2f | %s | %.1f / %.1f | %s | %d (%d: %d busy) | %.0f / %.0f / %.0f / %.0f / %.0f / %.0f / %.0f / %.0f |' % (
            r['avs'], r['real_time_factor'] or 0, '%.1f' % r['startup_s'] if r['startup_s'] else '?',
            r['solve_p99_ms_median'] or 0, r['solve_p99_ms_max'] or 0, r['deadline_misses'],
            sum(n.values()), stacks, stacks - n.get('nodelet_load', 0),
            g('trajectory_planner'), g('tactical_decision', 'dmm'), g('vehicle_sim', 'vehicle_controller'),
            g('v2x_interface', 'v2x_channel', 'rsu_emulator'), g('av_process'), g('sumo_bridge'), g('sumo'), g('ros')))
    for r in results:
        v, c = r['v2x'], r['cpu_s']
        ch = v.get('channel', {})
        print('N=%d V2X: %d CAMs (%d B, %.0f B/s per AV), %d platoon messages (%d B) sent; channel: %s datagrams '
              'in, %s deliveries, %s distance checks; CPU s v2x_channel %.1f, v2x_interface %.1f' % (
                  r['avs'], v['sent_cam'], v.get('sent_cam_bytes', 0),
                  v.get('sent_cam_bytes', 0) / max(1e-9, args.duration) / max(1, r['avs']), v['sent_platoon'],
                  v.get('sent_platoon_bytes', 0), ch.get('received'), ch.get('delivered'), ch.get('range_checks'),
                  c.get('v2x_channel', 0.0), c.get('v2x_interface', 0.0)))
    print('wrote', path)
    return 0


if __name__ == '__main__':
    sys.exit(main())
