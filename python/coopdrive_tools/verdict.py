"""The verdict of one run, for a user's CI to gate on (issue 11).
  python -m coopdrive_tools.verdict <run folder>
Reads <run folder>/kpi.json. When the run was shut down before its end and
roslaunch.log names the required node whose death ended it ("REQUIRED process
[av1/trajectory_planner-7] has died!"; for an AV's one process, av1/stack, the
node it names as it ends: "av_stack: nodelet /av1/trajectory_planner ..."), that becomes kpi.json's error (the
file is rewritten in place, atomically). Prints one line: "ok and safe", or
"NOT OK: <error>" / "NOT SAFE: <violation>; ...". Exit status 0 only if the run
is ok and safe; 1 if not; 2 if there is no readable kpi.json."""
import json
import os
import re
import sys

ANSI = re.compile(r'\x1b\[[0-9;]*m')


def died_node(log_path):
    """(node, detail) of the first required process roslaunch saw die, or None."""
    try:
        with open(log_path, errors='replace') as f:
            text = ANSI.sub('', f.read())
    except OSError:
        return None
    m = re.search(r'REQUIRED process \[([^\]]+?)(-\d+)?\] has died!', text)
    if not m:
        return None
    node = m.group(1)
    # The AV's process (av_stack) names the nodelet whose failure ended it.
    n = node.endswith('/stack') and re.search(
        r'av_stack: nodelet /(%s/\S+) (?:\(\S+\) failed to start|was unloaded)' % re.escape(node[:-len('/stack')]), text)
    if n:
        node = '%s (a node of the AV process %s)' % (n.group(1), node)
    detail = ''
    d = re.search(r'process has died \[pid (\d+), exit code (-?\d+)[^\]]*\]', text)
    if d:
        detail = ' (pid %s, exit code %s%s)' % (d.group(1), d.group(2), ', SIGKILL' if d.group(2) == '-9' else '')
    return node, detail


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('run_folder', help='a run folder (kpi.json, roslaunch.log)')
    folder = ap.parse_args(argv).run_folder
    path = os.path.join(folder, 'kpi.json')
    try:
        with open(path) as f:
            kpi = json.load(f)
    except (OSError, ValueError) as e:
        print('verdict: no readable kpi.json in %s: %s' % (folder, e), file=sys.stderr)
        return 2
    if not kpi.get('ok', False):
        died = died_node(os.path.join(folder, 'roslaunch.log'))
        if died and 'required node' not in kpi.get('error', ''):
            kpi['error'] = 'required node %s died%s: %s' % (died[0], died[1], kpi.get('error', ''))
            tmp = path + '.tmp'
            with open(tmp, 'w') as f:
                json.dump(kpi, f, indent=1)
            os.replace(tmp, path)
    problems = []
    if not kpi.get('ok', False):
        problems.append('NOT OK: %s' % kpi.get('error', 'no error given'))
    violations = kpi.get('violations')
    if violations is None:
        problems.append('NOT SAFE: kpi.json has no violations list')
    elif violations or kpi.get('safe') is False:
        problems.append('NOT SAFE: %s' % '; '.join(violations or ['safe is false']))
    if problems:
        print('%s: %s' % (kpi.get('scenario', folder), ' | '.join(problems)))
        return 1
    print('%s: ok and safe' % kpi.get('scenario', folder))
    return 0


if __name__ == '__main__':
    sys.exit(main())
