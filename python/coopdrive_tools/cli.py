"""coopdrive: the project's tools behind one command.

  coopdrive run <scenario folder> [--out DIR] [name:=value ...]
                                  drive a scenario headless (its AVs' stacks in one SUMO):
                                  kpi.json, fcd.xml, logs and plots in out/<name>/ (or --out)
  coopdrive record <bag> [name:=value ...] | replay [bag] [name:=value ...]
                                  record a GLOSA session on maps/griesheim_track, or drive it from one
  coopdrive sweep <sweep.yaml> [...]
                                  scenarios x seeds x variants as Ray tasks: out/sweeps/<name>/
  coopdrive plot <run|glosa|platoon|manoeuvre|demo|sweep> ...
                                  the plots of a run folder, a GLOSA bag, the planner demo, a sweep
  coopdrive check <scenario folder> | --bag <file.bag> | --launch-log <roslaunch.log> | --started <log>
                                  the start-up checks of a run, without running it
  coopdrive make-scenario <name> [...]
                                  write a shipped synthetic scenario (or road set) again: <names below>
  coopdrive bench [planner|peer|fleet|junctions|its|sec] [...]
                                  make bench (the planner against its CasADi and acados peers),
                                  the peer check of make test, the fleet scale and junction figures,
                                  the ETSI ITS codec beside pycrate, signing and verifying beside OpenSSL
  coopdrive pki init <dir> --stations rsu,av1,... [--hours H] [--utc0 S] | show <file.cert>
                                  a PKI of the stack's own (root CA, AA, a ticket per station;
                                  docs/security.md): a run makes its own, this is the same by hand
  coopdrive baseline | red-lights | launch | verdict | test-summary ...
                                  the single steps a run is made of (SUMO's own driver, the red-light
                                  judge, the launch file, the verdict, the test counts)

`coopdrive <command> --help` prints that command's arguments and does nothing else; an
unknown argument exits 2. Installed into .venv/tools by scripts/install_deps.sh
(`source .venv/tools/bin/activate`, or call .venv/tools/bin/coopdrive).
"""
import importlib
import os
import sys

from coopdrive_tools import ROOT, __version__

PLOTS = {'run': 'coopdrive_tools.plots.run', 'glosa': 'coopdrive_tools.plots.glosa',
         'platoon': 'coopdrive_tools.plots.platoon', 'manoeuvre': 'coopdrive_tools.plots.manoeuvre',
         'demo': 'coopdrive_tools.plots.demo', 'sweep': 'coopdrive_tools.plots.sweep'}
GENERATORS = {'curvy-road': 'coopdrive_tools.generators.curvy_road',
              'demo-roads': 'coopdrive_tools.generators.demo_roads',
              'actuated-intersection': 'coopdrive_tools.generators.actuated_intersection',
              'fleet': 'coopdrive_tools.generators.fleet',
              'lane-change': 'coopdrive_tools.generators.lane_change',
              'platoon': 'coopdrive_tools.generators.platoon'}
# The bench modules and the venv each runs in (casadi / acados are not in .venv/tools).
BENCH = {'planner': ('coopdrive_tools.bench.run', 'bench'), 'peer': ('coopdrive_tools.bench.check_peer', 'bench'),
         'fleet': ('coopdrive_tools.bench.fleet_scale', None), 'junctions': ('coopdrive_tools.bench.junction_runs', None),
         'its': ('coopdrive_tools.bench.its', None), 'sec': ('coopdrive_tools.bench.sec', None)}
STEPS = {'baseline': 'coopdrive_tools.sumo.baseline', 'red-lights': 'coopdrive_tools.sumo.red',
         'launch': 'coopdrive_tools.launch', 'verdict': 'coopdrive_tools.verdict',
         'test-summary': 'coopdrive_tools.testsummary'}


class UsageError(Exception):
    pass


def call_main(main, prog, argv):
    """main(argv) with argparse's prog = `prog`; its exit status."""
    sys.argv[0] = prog
    try:
        rc = main(argv)
    except SystemExit as e:
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    return rc or 0


def call(module, prog, argv):
    """module.main(argv) with argparse's prog = `prog`; its exit status."""
    sys.argv[0] = prog  # argparse names the command in its usage and errors
    try:
        rc = importlib.import_module(module).main(argv)
    except SystemExit as e:  # argparse: --help (0), a bad argument (2)
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    return rc or 0


def pick(table, argv, what, default=None):
    """(key, rest) for the sub-name in argv[0]; a missing or unknown one is a UsageError."""
    if argv and argv[0] in table:
        return argv[0], argv[1:]
    if default is not None and (not argv or argv[0].startswith('-')):
        return default, argv
    got = ('%r' % argv[0]) if argv else 'nothing'
    raise UsageError('%s: one of %s, not %s' % (what, ', '.join(table), got))


def run(argv, what='run'):
    """coopdrive run | record | replay: coopdrive_tools.run, the runner (its own ROS master, V2X
    port block, preflight, launch, baseline, plots, verdict)."""
    from coopdrive_tools import run as runner
    main = {'run': runner.main_run, 'record': runner.main_record, 'replay': runner.main_replay}[what]
    return call_main(main, 'coopdrive ' + what, argv)


def bench(argv):
    key, rest = pick(BENCH, argv, 'coopdrive bench', default='planner')
    module, venv = BENCH[key]
    if venv is None:
        return call(module, 'coopdrive bench ' + key, rest)
    py = os.path.join(ROOT, '.venv', venv, 'bin', 'python')
    if not os.access(py, os.X_OK):
        print('coopdrive bench: no %s (`scripts/install_deps.sh --bench` sets it up)' % py, file=sys.stderr)
        return 1
    os.execv(py, [py, '-m', module] + rest)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ('-h', '--help'):
        print(__doc__.replace('<names below>', ', '.join(GENERATORS)).strip())
        return 0 if argv else 2
    if argv[0] == '--version':
        print('coopdrive_tools %s (%s)' % (__version__, ROOT))
        return 0
    cmd, rest = argv[0], argv[1:]
    try:
        if cmd in ('run', 'record', 'replay'):
            return run(rest, cmd)
        if cmd == 'sweep':
            os.environ.setdefault('SUMO_HOME', '/usr/share/sumo')
            os.environ.setdefault('RAY_USAGE_STATS_ENABLED', '0')  # no usage reports to Anyscale
            return call('coopdrive_tools.sweep', 'coopdrive sweep', rest)
        if cmd == 'plot':
            kind, rest = pick(PLOTS, rest, 'coopdrive plot')
            return call(PLOTS[kind], 'coopdrive plot ' + kind, rest)
        if cmd == 'check':
            return call('coopdrive_tools.check', 'coopdrive check', rest)
        if cmd == 'make-scenario':
            name, rest = pick(GENERATORS, rest, 'coopdrive make-scenario')
            return call(GENERATORS[name], 'coopdrive make-scenario ' + name, rest)
        if cmd == 'bench':
            return bench(rest)
        if cmd == 'pki':  # the C++ tool (src/apps/pki.cpp), its arguments and exit codes as they are
            from coopdrive_tools import cpp
            try:
                tool = cpp.find('coopdrive_pki')
            except cpp.ToolError as e:
                print('coopdrive pki: %s' % e, file=sys.stderr)
                return 1
            sys.stdout.flush()
            os.execv(tool, [tool] + rest)
        if cmd in STEPS:
            return call(STEPS[cmd], 'coopdrive ' + cmd, rest)
    except UsageError as e:
        print('%s\n(coopdrive --help lists the commands)' % e, file=sys.stderr)
        return 2
    print('coopdrive: unknown command %r: one of run, record, replay, sweep, plot, check, make-scenario, bench, pki, %s '
          '(coopdrive --help)' % (cmd, ', '.join(STEPS)), file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main())
