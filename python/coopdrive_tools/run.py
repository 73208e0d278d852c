"""The runner: one scenario, one GLOSA recording or one replay as one isolated ROS run
(coopdrive_tools.procs.RosSession: its own master, V2X port block, logs; nothing left behind).

  coopdrive run <scenario folder> [--out DIR] [name:=value ...]   (make run SCENARIO=<folder>)
  coopdrive record <bag> [name:=value ...]                        (make record BAG=<file>)
  coopdrive replay [bag] [name:=value ...]                        (make replay [BAG=<file>])

`run` drives every AV of the folder's scenario.yaml in one SUMO, headless to its end, and
writes out/<scenario name>/ (or --out, or RUN_DIR in the environment): kpi.json, fcd.xml,
tls_states.xml, <av>_log.csv, run.launch / run.rviz (coopdrive_tools.launch), the plots, and
for a scenario.yaml with `baseline: true` kpi.json's "baseline" (SUMO's own driver on the
same route, coopdrive_tools.sumo.baseline). out/<name> that holds the run of another folder of
the same name is refused. Bad input (scenario folder, network, demand, config) ends a run
before or at start with one message "run_scenario: <file>: <key or line>: ..." on stderr and
no kpi.json: exit code 2 before the launch, 1 at start. Exit 0 only if the run is ok and safe.

`record` drives maps/griesheim_track with its RSU sending AGLOSA and records the GLOSA
session into <bag>, with its plot <bag without .bag>.png (out/record_glosa/ holds the run).
`replay` drives maps/griesheim_track from a recorded bag with no RSU and writes
out/replay_glosa/: kpi.json, logs, av1.png, av1_glosa.png and <bag name>.png.

Environment: OUT_DIR (default out/), RUN_DIR (run only), ROS_PORT and V2X_PORT_OFFSET (kept
as given, else picked free), COOPDRIVE_SETUP (the setup.bash, default install/setup.bash).
"""
import os
import re
import shutil
import subprocess
import sys

from coopdrive_tools import path
from coopdrive_tools.procs import RosSession

LAUNCH_ARG = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*:=')


def last_arg(args, name):
    """The value of the last name:=value among args, or None."""
    vals = [a.split(':=', 1)[1] for a in args if a.startswith(name + ':=')]
    return vals[-1] if vals else None


def step(session, module, *args, capture=None):
    """python -m <module> args in the run's environment (the tools' own Python). capture:
    None (through), 'stdout' or 'stderr' (returned). Returns (exit code, captured text)."""
    kw = {}
    if capture == 'stdout':
        kw['stdout'] = subprocess.PIPE
    elif capture == 'stderr':
        kw['stderr'] = subprocess.PIPE
        kw['stdout'] = subprocess.DEVNULL
    sys.stdout.flush()
    p = subprocess.run([sys.executable, '-m', module] + [str(a) for a in args], env=session.env, text=True, **kw)
    return p.returncode, (p.stdout if capture == 'stdout' else p.stderr if capture == 'stderr' else None) or ''


def started_or_said(session, out, **check_args):
    """True if the run reached its first lockstep step. Otherwise its kpi.json is no result
    (removed) and the first fatal error of its log is the one message, said; False."""
    log = os.path.join(out, 'roslaunch.log')
    rc, _ = step(session, 'coopdrive_tools.check', '--started', log)
    if rc == 0:
        return True
    try:
        os.remove(os.path.join(out, 'kpi.json'))
    except FileNotFoundError:
        pass
    if not os.path.isfile(log):
        return False  # no launch: the session said why (e.g. its master did not start)
    extra = []
    for k, v in check_args.items():
        extra += ['--' + k.replace('_', '-'), v]
    _, msg = step(session, 'coopdrive_tools.check', '--launch-log', log, *extra, capture='stdout')
    session.say(msg.strip())
    sys.stderr.write('  (the run\'s log: %s)\n' % log)
    return False


def print_summary(lines):
    if lines:
        print('\n'.join(lines))
        sys.stdout.flush()


def run_scenario(folder, launch_args, run_dir=None):
    """coopdrive run. Returns the exit code."""
    folder = os.path.realpath(folder)
    prog = 'run_scenario'
    if not os.path.isfile(os.path.join(folder, 'scenario.yaml')):
        sys.stderr.write('%s: no scenario.yaml in %s\n' % (prog, folder))
        return 2
    with RosSession(prog) as s:
        run_dir = run_dir or s.env.get('RUN_DIR') or None
        # A run that fails leaves no kpi.json of an earlier run there.
        if run_dir:
            out = os.path.realpath(run_dir)
            shutil.rmtree(out, ignore_errors=True)
        # Bad input fails here or at start with one message naming the file and the key or
        # line (coopdrive_tools.check): scenario.yaml's YAML, its name and AV count here; the
        # nodes check the rest at start (the scenario against its network, the config).
        rc, info = step(s, 'coopdrive_tools.check', '--prog', prog, folder, capture='stdout')
        if rc != 0:
            return 2
        name, n_avs, sumo_config, baseline = (info.rstrip('\n').split('\t') + ['', '', '', ''])[:4]
        if not run_dir:
            out = os.path.join(os.path.realpath(s.env.get('OUT_DIR') or path('out')), name)
            # out/<name> is this scenario's: a folder that holds another scenario's run of the
            # same name (out/<name>/.scenario) is refused, not overwritten.
            mark = os.path.join(out, '.scenario')
            if os.path.isfile(mark):
                other = open(mark).read().strip()
                if other != folder:
                    s.say("%s holds a run of %s, which has the same name: '%s'; rename one of them in its "
                          "scenario.yaml, or give this run its own folder with --out DIR" % (out, other, name))
                    return 2
        # The run's UDP block: channel, RSU and one port per AV (config_dir:='s v2x.yaml when given).
        if not s.pick_v2x(n_avs, last_arg(launch_args, 'config_dir')):
            return 1
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        with open(os.path.join(out, '.scenario'), 'w') as f:
            f.write(folder + '\n')  # whose run this is (the check above)
        # The user's name:=value args go to the launch writer too: a misspelt one (sead:=3) is
        # refused there, naming the args there are, instead of roslaunch ignoring it.
        rc, err = step(s, 'coopdrive_tools.launch', folder, os.path.join(out, 'run.launch'), '--rviz-out',
                       os.path.join(out, 'run.rviz'), *launch_args, capture='stderr')
        if rc != 0:
            err = err.strip()
            s.say(err[len('make_launch: '):] if err.startswith('make_launch: ') else err)
            return 2
        rc, summary = s.launch(out, os.path.join(out, 'run.launch'), launch_args)
        if not started_or_said(s, out, sumo_config=sumo_config):
            return 1
        print_summary(summary)
        if not os.path.isfile(os.path.join(out, 'kpi.json')):
            s.say('no kpi.json (see %s)' % os.path.join(out, 'roslaunch.log'))
            return 1
        rc = 1 if rc else 0
        # SUMO's own driver on the same route, depart and seed: kpi.json's "baseline".
        if baseline == 'baseline':
            seed = last_arg(launch_args, 'seed')
            if step(s, 'coopdrive_tools.sumo.baseline', folder, '--out', out,
                    *(['--seed', seed] if seed else []), '--merge-into', os.path.join(out, 'kpi.json'))[0]:
                rc = 1
        for plot in ('run', 'manoeuvre', 'platoon'):
            if step(s, 'coopdrive_tools.plots.' + plot, out)[0]:
                rc = 1
        if step(s, 'coopdrive_tools.verdict', out)[0]:  # "ok and safe", or why not
            rc = 1
        return rc


def record(bag, launch_args):
    """coopdrive record. Returns the exit code."""
    bag = os.path.realpath(bag)
    with RosSession('record_glosa') as s:
        if not s.pick_v2x(1, last_arg(launch_args, 'config_dir')):
            return 1
        os.makedirs(os.path.dirname(bag), exist_ok=True)
        out = os.path.join(os.path.realpath(s.env.get('OUT_DIR') or path('out')), 'record_glosa')
        rc, summary = s.launch(out, path('launch', 'record_glosa.launch'),
                               ['bag:=' + bag, 'scenario:=' + path('maps', 'griesheim_track')] + list(launch_args),
                               clear=True)
        if not started_or_said(s, out):
            return 1
        print_summary(summary)
        if not os.path.isfile(bag):
            s.say('no bag written (see %s)' % os.path.join(out, 'roslaunch.log'))
            return 1
        rc = 1 if rc else 0
        if step(s, 'coopdrive_tools.plots.glosa', bag)[0]:
            rc = 1
        return rc


def replay(bag, launch_args):
    """coopdrive replay. Returns the exit code."""
    bag = os.path.realpath(bag or path('test', 'data', 'glosa_griesheim.bag'))
    prog = 'replay_glosa'
    if not os.path.isfile(bag):
        sys.stderr.write("%s: no bag '%s'\n" % (prog, bag))
        return 2
    with RosSession(prog) as s:
        out = os.path.join(os.path.realpath(s.env.get('OUT_DIR') or path('out')), 'replay_glosa')
        shutil.rmtree(out, ignore_errors=True)  # a bag that fails leaves no kpi.json of an earlier replay
        # The bag up front: readable to its end (not truncated), the datagram topic (topic:= or
        # av:= as given) and the recorded drive.
        av = last_arg(launch_args, 'av') or 'av1'
        topic = last_arg(launch_args, 'topic')
        pcap = bag.endswith('.pcap')  # a pcap of GeoNetworking frames: v2x_replay checks it at start
        if not pcap and step(s, 'coopdrive_tools.check', '--prog', prog, '--bag', bag, '--av', av,
                             *(['--topic', topic] if topic else []))[0]:
            return 2
        if not s.pick_v2x(1, last_arg(launch_args, 'config_dir')):
            return 1
        rc, summary = s.launch(out, path('launch', 'replay_glosa.launch'),
                               ['bag:=' + bag, 'scenario:=' + path('maps', 'griesheim_track')] + list(launch_args),
                               clear=True)
        if not started_or_said(s, out):
            return 1
        print_summary(summary)
        if not os.path.isfile(os.path.join(out, 'kpi.json')):
            s.say('no kpi.json (see %s)' % os.path.join(out, 'roslaunch.log'))
            return 1
        rc = 1 if rc else 0
        stem = os.path.splitext(os.path.basename(bag))[0]
        for module, args in (('coopdrive_tools.plots.run', [out]),
                             ('coopdrive_tools.plots.glosa', [out if pcap else bag, '--av', av,
                                                             '-o', os.path.join(out, stem + '.png')]),
                             ('coopdrive_tools.verdict', [out])):
            if step(s, module, *args)[0]:
                rc = 1
        return rc


def _parser(prog, what, positional, nargs=None, out=False):
    import argparse
    ap = argparse.ArgumentParser(prog=prog, description=what,
                                 epilog='name:=value: the launch arguments (seed:=3 gui:=true rviz:=true '
                                 'config_dir:=DIR ...); a misspelt one is refused, naming those there are.')
    ap.add_argument(positional[0], help=positional[1], **({'nargs': nargs} if nargs else {}))
    if out:
        ap.add_argument('--out', metavar='DIR', help='the run folder (default out/<name>; RUN_DIR in the environment)')
    ap.add_argument('launch_args', nargs='*', metavar='name:=value')
    return ap


def _parse(ap, argv):
    a = ap.parse_intermixed_args(argv)  # --out anywhere among the launch args
    bad = [x for x in a.launch_args if not LAUNCH_ARG.match(x)]
    if bad:
        ap.error('not a launch argument name:=value: %s' % ' '.join(bad))
    return a


def _guarded(prog, fn, *args):
    """fn(*args), its exit code; an environment that cannot be set up is exit 1, an interrupt 130
    (the session ended its master and freed its ports on the way out)."""
    try:
        return fn(*args)
    except RuntimeError as e:
        sys.stderr.write('%s: %s\n' % (prog, e))
        return 1
    except KeyboardInterrupt:
        sys.stderr.write('%s: interrupted\n' % prog)
        return 130


def main_run(argv=None):
    ap = _parser('coopdrive run', 'Runs a scenario folder headless to its end, one isolated ROS run. Exit 0 only '
                 'if the run is ok and safe; 2 for bad input before the launch, 1 at or after it.',
                 ('folder', 'a scenario folder (scenario.yaml beside a .sumocfg)'), out=True)
    a = _parse(ap, sys.argv[1:] if argv is None else argv)
    return _guarded('run_scenario', run_scenario, a.folder, a.launch_args, a.out)


def main_record(argv=None):
    ap = _parser('coopdrive record', 'Records a GLOSA session on maps/griesheim_track (its RSU sends AGLOSA) '
                 'into a bag, with its plot.', ('bag', 'the bag to write'))
    a = _parse(ap, sys.argv[1:] if argv is None else argv)
    return _guarded('record_glosa', record, a.bag, a.launch_args)


def main_replay(argv=None):
    ap = _parser('coopdrive replay', 'Drives maps/griesheim_track from a recorded GLOSA bag with no RSU.',
                 ('bag', 'the recording: a bag, or a pcap of GeoNetworking frames (default '
                         'test/data/glosa_griesheim.bag)'), nargs='?')
    a = _parse(ap, list(sys.argv[1:] if argv is None else argv))
    if a.bag is not None and LAUNCH_ARG.match(a.bag):  # only launch args: the default bag
        a.launch_args.insert(0, a.bag)
        a.bag = None
    return _guarded('replay_glosa', replay, a.bag, a.launch_args)


if __name__ == '__main__':
    sys.exit(main_run())
