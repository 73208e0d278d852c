"""Start-up checks of the runner (coopdrive_tools.run: coopdrive run, replay,
record): what they need before a launch, and the one message a run
that failed at start leaves (issue 11 section 4). The nodes validate the
scenario, its network and the config themselves (map::loadScenario,
validateAgainstNet, each core's Params::validate); this only reads what the
scripts need and says it with the file and the line or key.

  check_scenario.py <scenario folder>
      scenario.yaml as the stack reads it (scenario_info: its YAML with the line of an
      error, its keys, values and files) and SUMO on its .sumocfg over the warm-up and the
      run: prints "<name>\t<number of AVs>\t<absolute path of the sumo_config>\t<baseline|->".
  check_scenario.py --bag <file.bag> [--topic /av1/v2x/raw] [--av av1]
      a GLOSA recording `coopdrive replay` can drive: readable (not truncated),
      the datagram topic of coopdrive/V2xDatagram with messages, the AV's
      vehicle_state (plot_glosa.py plots the recording from it).
  check_scenario.py --launch-log <roslaunch.log> [--sumo-config <file.sumocfg>]
      the first fatal error of a run that failed at start, on one line:
      roslaunch's own (RLException), a node's ROS_FATAL, SUMO's "Error: ...",
      the bridge's "run failed", or which node died.
  check_scenario.py --started <roslaunch.log>
      exit 0 if the run reached its first lockstep step (sumo_bridge's
      "every AV ... answered" line), 1 if not.

Exit code 0 on success, 2 on bad input (the message on stderr, after --prog's
name, default check_scenario); --launch-log prints the message on stdout."""
import argparse
import os
import re
import sys

ANSI = re.compile(r'\x1b\[[0-9;]*[A-Za-z]|\x1b\][^\x07]*\x07')
STARTED = 'the first lockstep step'  # sumo_bridge: "every AV (N) answered: the first lockstep step, ..."


class InputError(Exception):
    pass


def scenario(folder):
    """(name, number of AVs, absolute .sumocfg, 'baseline' | '-') of a scenario folder, read by
    the stack's own loader (coopdrive_tools.scenario: scenario.yaml's one parser, its YAML, keys,
    values and files), then SUMO alone over its warm-up and run."""
    if not os.path.isfile(os.path.join(folder, 'scenario.yaml')):
        raise InputError('no scenario.yaml in %s' % folder)
    # The rest as the stack reads it (src/map/scenario.cpp through scenario_info): every key,
    # value and file, with the same message the nodes would give at start.
    from coopdrive_tools import cpp as cpp_tool
    from coopdrive_tools import scenario as scenario_info
    try:
        info = scenario_info.load(folder)
    except (scenario_info.InputError, cpp_tool.ToolError) as e:
        raise InputError(str(e))
    if info['duration'] < 1e5:  # SUMO alone over the warm-up and the run: its errors and broken demand
        sumo_preflight(info['sumo_config'], info['start_time'] + info['duration'])
    return info['name'], len(info['avs']), info['sumo_config'], 'baseline' if info['baseline'] else '-'


# SUMO warnings that drop or move demand: a broken scenario, not a warning (issue 11). The
# same list as sumo::SumoSession's (src/sumo/sumo_session.cpp kDemandWarnings), which checks
# the run itself; SUMO writes its --error-log only when it exits, so the run's check comes at
# its end and this one, SUMO alone (no AVs) over the scenario's duration, at the start. SUMO
# reads flows as their time comes: a shorter preflight misses an unsorted one.
DEMAND_WARNINGS = ('should be sorted by departure time', 'Invalid departPos', 'Invalid departLane',
                   'Invalid departSpeed', 'will not be able to depart', 'No connection between',
                   'has no valid route', 'is not known', 'Invalid arrivalPos', 'could not be inserted')


def net_file(cfg):
    """The net-file a .sumocfg names (absolute), or '?'."""
    import xml.etree.ElementTree as ET
    try:
        el = ET.parse(cfg).getroot().find('.//net-file')
        return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(cfg)), el.get('value')))
    except Exception:  # noqa: BLE001 (SUMO has said what is wrong with the file)
        return '?'


def sumo_preflight(cfg, duration):
    """SUMO on the .sumocfg alone for `duration` [s] of simulated time: its errors, and the
    warnings that drop or move demand, as InputError."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory(prefix='coopdrive_preflight_') as tmp:
        log = os.path.join(tmp, 'sumo.log')
        # Every output the .sumocfg and its additional files name goes into tmp, whatever
        # its path (sumo_outputs; an --output-prefix broke relative detector outputs).
        from coopdrive_tools.sumo import outputs as sumo_outputs
        try:
            files = sumo_outputs.run_files(os.path.abspath(cfg), tmp, own=['error-log'])
        except sumo_outputs.ToolError as e:
            raise InputError(str(e))
        adds = ['--additional-files', ','.join(files['additional_files'])] if files['additional_files'] else []
        try:
            r = subprocess.run([sumo_outputs.sumo_binary('sumo'), '-c', os.path.abspath(cfg), '--end', str(duration), '--no-step-log', 'true',
                                '--error-log', 'sumo.log', '--duration-log.disable', 'true'] + files['args'] + adds,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=120, cwd=tmp)
        except FileNotFoundError:
            raise InputError('sumo not found on PATH (scripts/install_deps.sh installs it)')
        except subprocess.TimeoutExpired:
            raise InputError('%s: SUMO did not load it within 120 s' % cfg)
        try:
            with open(log, errors='replace') as f:
                lines = [l.strip() for l in f if l.strip()]
        except OSError:
            lines = []
        lines += [l.strip() for l in r.stderr.decode(errors='replace').splitlines() if l.strip()]
        # An error with its context lines (" In file '...'", " At line/column 2/1.").
        errors, raw = [], []
        try:
            with open(log, errors='replace') as f:
                raw = [l.rstrip() for l in f]
        except OSError:
            pass
        raw += r.stderr.decode(errors='replace').splitlines()
        for l in raw:
            if l.startswith('Error:'):
                errors.append(l.strip())
            elif errors and l.startswith(' ') and l.strip() and len(errors[-1]) < 600:
                errors[-1] += ' ' + l.strip()
        errors = [e if 'network' not in e or "In file" in e else '%s (net-file %s)' % (e, net_file(cfg))
                  for e in errors]
        if r.returncode != 0 or errors:
            raise InputError('SUMO on %s: %s' % (cfg, '; '.join(dict.fromkeys(errors or lines[-2:] or
                                                                               ['exit status %d' % r.returncode]))))
        demand = list(dict.fromkeys(l for l in lines if any(w in l for w in DEMAND_WARNINGS)))
        if demand:
            raise InputError('SUMO on %s: %s%s (a warning that drops or moves demand is an error of the scenario)'
                             % (cfg, demand[0], ' (and %d more)' % (len(demand) - 1) if len(demand) > 1 else ''))


def bag(path, topic, av):
    import rosbag
    try:
        b = rosbag.Bag(path)
    except rosbag.ROSBagUnindexedException:
        raise InputError('%s: truncated or not closed (the bag has no index); `rosbag reindex` repairs a copy'
                         % path)
    except rosbag.ROSBagException as e:
        raise InputError('%s: not a readable bag: %s' % (path, e))
    except (OSError, ValueError) as e:
        raise InputError('%s: cannot read: %s' % (path, e))
    with b:
        try:
            info = b.get_type_and_topic_info()
        except Exception as e:  # noqa: BLE001 - rosbag raises several kinds on a damaged bag
            raise InputError('%s: damaged: %s' % (path, e))
        topics = info.topics
        want = [(topic, 'coopdrive/V2xDatagram', 'the V2X datagrams replayed'),
                ('/%s/vehicle_state' % av, 'coopdrive/VehicleState', 'the recorded drive plot_glosa.py plots')]
        problems = []
        for t, typ, what in want:
            if t not in topics:
                problems.append('no %s (%s: %s)' % (t, typ, what))
            elif topics[t].msg_type != typ:
                problems.append('%s is %s, not %s' % (t, topics[t].msg_type, typ))
            elif topics[t].message_count == 0:
                problems.append('%s has no message' % t)
        if problems:
            have = ', '.join('%s (%s)' % (t, topics[t].msg_type) for t in sorted(topics)) or 'no topic'
            raise InputError('%s: not a GLOSA recording of record_glosa.launch: %s; the bag has %s'
                             % (path, '; '.join(problems), have))
        try:
            for _ in b.read_messages(topics=[topic]):
                pass
        except Exception as e:  # noqa: BLE001
            raise InputError('%s: %s cannot be read to its end: %s' % (path, topic, e))


def log_lines(path):
    try:
        with open(path, errors='replace') as f:
            return [ANSI.sub('', l.rstrip('\n')) for l in f]
    except OSError:
        return []


def started(path):
    return any(STARTED in l for l in log_lines(path))


ROS_LINE = re.compile(r'^\[\s*(FATAL|ERROR)\]\s*\[[0-9., ]+\]:\s*(.*)$')
DIED = re.compile(r'process has died \[pid \d+, exit code (-?\d+), cmd (\S+)')


def one_line(parts):
    return re.sub(r'\s+', ' ', ' '.join(p.strip() for p in parts if p.strip())).strip()


def master_error(lines):
    """' (master: <its ERROR line>)' from the master.log of the run's log folder, or ''."""
    for l in lines:
        m = re.search(r'logging to (\S+)/roslaunch-\S+\.log', l)
        if m:
            try:
                with open(os.path.join(m.group(1), 'master.log'), errors='replace') as f:
                    for e in f:
                        if '[ERROR]' in e:
                            return ' (master: %s)' % e.split(':', 3)[-1].strip()
            except OSError:
                pass
            break
    return ''


def launch_failure(path, sumo_config=None):
    """The first fatal error of a run that failed at start, on one line (SUMO's own
    text names `sumo_config`, the file SUMO was started on, when given)."""
    lines = log_lines(path)
    # The first of: roslaunch's own error (a launch or rosparam file it cannot load:
    # its RLException block) and a node that failed at start (failAtStart's ROS_FATAL
    # "<node>: <what>"). "cannot add process ... after process monitor has been shut
    # down" is roslaunch stopping because of an earlier one.
    for i, l in enumerate(lines):
        m = ROS_LINE.match(l)
        if m and m.group(1) == 'FATAL':
            return m.group(2)
        if (l.startswith('RLException:') or l.startswith('roslaunch.core.RLException:')) \
                and 'after process monitor has been shut down' not in l:
            block = [l.split('RLException: ', 1)[1]]
            for n in lines[i + 1:]:
                if n.startswith('XML is') or n.startswith('The traceback') or not n.strip():
                    break
                if n.startswith('    ') or n.strip() == '^':  # PyYAML's quoted source and its caret
                    continue
                block.append(n)
            text = one_line(block).replace('in "<unicode string>", ', 'at ').rstrip(':')
            if 'could not contact master' in text:  # the master it started: why, from its own log
                text += master_error(lines)
            return 'roslaunch: ' + text
    # SUMO's own text: "Error: ..." and its indented continuation lines.
    for i, l in enumerate(lines):
        if l.startswith('Error: '):
            block = [l]
            for m in lines[i + 1:]:
                if not m.startswith(' ') or not m.strip():
                    break
                block.append(m)
            return 'SUMO%s: %s' % (' on ' + sumo_config if sumo_config else '', one_line(block))
    for l in lines:
        m = ROS_LINE.match(l)
        if m and m.group(1) == 'ERROR':
            return m.group(2)
    for l in lines:
        m = DIED.search(l)
        if m:
            return '%s died at start (exit code %s)' % (os.path.basename(m.group(2)), m.group(1))
    return 'the run stopped before its first step'


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('folder', nargs='?', help='a scenario folder')
    p.add_argument('--bag', help='check a bag for coopdrive replay')
    p.add_argument('--topic', help='the datagram topic (default /<av>/v2x/raw)')
    p.add_argument('--av', default='av1')
    p.add_argument('--launch-log', help='print the start failure of a roslaunch.log')
    p.add_argument('--sumo-config', help='with --launch-log: the .sumocfg SUMO ran, named with its errors')
    p.add_argument('--started', help='exit 0 if the run of this roslaunch.log reached its first step')
    p.add_argument('--prog', default='check_scenario', help='the name before the message')
    a = p.parse_args(argv)
    try:
        if a.launch_log:
            print(launch_failure(a.launch_log, a.sumo_config))
        elif a.started:
            return 0 if started(a.started) else 1
        elif a.bag:
            bag(a.bag, a.topic or '/%s/v2x/raw' % a.av, a.av)
        elif a.folder:
            print('%s\t%d\t%s\t%s' % scenario(a.folder))
        else:
            p.error('a scenario folder, --bag, --launch-log or --started')
    except InputError as e:
        print('%s: %s' % (a.prog, e), file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
