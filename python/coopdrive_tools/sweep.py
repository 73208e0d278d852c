"""make sweep SWEEP=config/sweeps/<name>.yaml: scenarios x seeds x variants, one
isolated `coopdrive run` each, executed as Ray tasks.

  coopdrive sweep <sweep.yaml> [--workers N] [--out DIR] [--only SCENARIO] ...
  (sweep.sh runs this file with the .venv/sweep Python, which has ray)

Ray: a local Ray instance of its own (ray.init(address="local"), --workers CPUs,
default all) unless RAY_ADDRESS is set: then the runs go to that cluster
(ray.init(address=$RAY_ADDRESS), e.g. "auto" or "<head ip>:<port>"); every node
needs this repository, built, at the same path. One task per run, num_cpus per
task from the yaml (default 1).

The sweep yaml (every key but `scenarios` and `seeds` optional):
  name: smoke                      # out/sweeps/<name>/ (default: the file's stem)
  scenarios: [maps/aglosa_intersection, maps/lam_lane_change]  # folders, relative to the repo
  seeds: [1, 2]                    # a list of ints, or {from: 1, to: 20}
  num_cpus: 1                      # Ray CPUs per run
  timeout_s: 900                   # [s] wall, per run: then the run is ended and counted failed
  args: {lockstep_timeout: 5.0}    # launch args of every run (name:=value of sim.launch / av.launch)
  config: {}                       # config-key overrides of every run (as in variants)
  variants:                        # default: one variant `default` without overrides
    default: {}
    no_advice: {args: {advice: false}}
    loss30: {args: {v2x_loss: 0.3}}
    slow_planner: {config: {planner: {max_iterations: 20}}}   # config/<file>.yaml's keys, nested
A variant's args are passed to coopdrive run as name:=value (seed:= comes from
`seeds`); its config overrides are applied to a copy of config/ in
out/sweeps/<name>/configs/<variant>/, passed as config_dir:=<copy>; every key
must exist in its file, with a value of the same type. Invalid yaml: a message
naming the key, exit 2.

Results: out/sweeps/<name>/runs/<scenario>/<variant>/<seed>/ (the run's
kpi.json, records, run.log = coopdrive run's output, done.json = exit code,
wall time, host, the run's arguments), summary.csv (a row per run),
summary.json (per scenario and variant: counts and min/median/max of the KPIs),
plots/ (coopdrive plot sweep). A run with a done.json of the same arguments
and a kpi.json is complete and is skipped when the sweep runs again
(--retry-failed also runs again those that exited non-zero). A failed run
(non-zero exit or no kpi.json) is reported with its log and does not stop the
sweep. Exit code: 0 when every run exited 0 (ok, and safe where kpi.json says),
1 when some did not, 2 on bad input."""
import argparse
import copy
import csv
import hashlib
import json
import math
import os
import re
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import xml.dom.minidom

import yaml

from coopdrive_tools import ROOT

RUN_SCENARIO = [sys.executable, '-m', 'coopdrive_tools', 'run']  # coopdrive run (coopdrive_tools.run)
CONFIG_DIR = os.path.join(ROOT, 'config')
LAUNCH_FILES = [os.path.join(ROOT, 'launch', 'sim.launch'), os.path.join(ROOT, 'launch', 'av.launch')]
# Args the sweep sets itself (or coopdrive run does): not settable per variant.
RESERVED_ARGS = {'seed', 'scenario', 'output_dir', 'v2x_port_offset', 'config_dir', 'av', 'av_ids',
                 'gui', 'rviz', 'rviz_config', 'map_cache_dir'}
# Config keys the runner reads from the repository's config/ itself (RosSession.pick_v2x picks the
# UDP block from config/v2x.yaml's port_base): a copy that changes them would not be used consistently.
RESERVED_CONFIG = {('v2x', 'port_base')}
TOP_KEYS = {'name', 'scenarios', 'seeds', 'variants', 'args', 'config', 'num_cpus', 'timeout_s', 'description'}
VARIANT_KEYS = {'args', 'config', 'description'}
NAME_RE = re.compile(r'^[A-Za-z0-9_.-]+$')
# The environment a run must not inherit: each run picks its own ROS master and UDP block.
DROP_ENV = ('ROS_PORT', 'ROS_MASTER_URI', 'V2X_PORT_OFFSET', 'RUN_DIR', 'OUT_DIR', 'PYTHONBREAKPOINT')

CSV_FIELDS = ['scenario', 'variant', 'seed', 'status', 'exit_code', 'ok', 'safe', 'violations', 'collisions',
              'red_light_violations', 'min_ttc_s', 'min_time_headway_s', 'min_following_headway_s', 'stops',
              'travel_time_s', 'arrived',
              'max_abs_long_accel', 'max_abs_jerk', 'solve_p99_ms', 'real_time_factor', 'fallback_cycles',
              'deadline_misses', 'spoofed', 'sec_verified', 'sec_dropped', 'sec_dropped_by_reason', 'misbehaviour',
              'wall_s', 'host', 'run_dir', 'log']
STAT_KPIS = ['min_ttc_s', 'min_time_headway_s', 'min_following_headway_s', 'stops', 'travel_time_s', 'solve_p99_ms', 'real_time_factor',
             'fallback_cycles']


class SpecError(Exception):
    """A bad sweep yaml: the message names the key."""


# ----------------------------------------------------------------- the sweep yaml

def known_launch_args():
    names = set()
    for path in LAUNCH_FILES:
        doc = xml.dom.minidom.parse(path)
        for node in doc.documentElement.childNodes:
            if node.nodeType == node.ELEMENT_NODE and node.tagName == 'arg' and not node.hasAttribute('value'):
                names.add(node.getAttribute('name'))
    return names


def arg_text(key, value):
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, (int, float, str)):
        if isinstance(value, float) and not math.isfinite(value):
            raise SpecError('%s: %r is not a finite number' % (key, value))
        text = repr(value) if isinstance(value, float) else str(value)
        if not text or any(c.isspace() for c in text):
            raise SpecError('%s: %r: a launch arg value must be non-empty without spaces' % (key, value))
        return text
    raise SpecError('%s: %r: a launch arg value must be a number, a bool or a string' % (key, value))


def check_args(where, args, known):
    if args is None:
        return {}
    if not isinstance(args, dict):
        raise SpecError('%s: must be a mapping of launch arg name: value' % where)
    out = {}
    for name, value in args.items():
        key = '%s.%s' % (where, name)
        if name in RESERVED_ARGS:
            raise SpecError('%s: set by the sweep itself, not by a variant' % key)
        if name not in known:
            raise SpecError('%s: not an arg of launch/sim.launch or launch/av.launch (they have: %s)'
                            % (key, ', '.join(sorted(known - RESERVED_ARGS))))
        out[name] = arg_text(key, value)
    return out


def load_config_file(stem):
    path = os.path.join(CONFIG_DIR, stem + '.yaml')
    with open(path) as f:
        return yaml.safe_load(f)


def same_type(old, new):
    if isinstance(old, bool) or isinstance(new, bool):
        return isinstance(old, bool) and isinstance(new, bool)
    if isinstance(old, (int, float)):
        return isinstance(new, (int, float)) and (isinstance(old, float) or isinstance(new, int))
    if isinstance(old, dict):
        return False  # a whole section is replaced key by key, not at once
    return type(old) is type(new)


def check_config(where, cfg):
    """{file stem: nested dict of overrides}: every key must exist in config/<stem>.yaml."""
    if cfg is None:
        return {}
    if not isinstance(cfg, dict):
        raise SpecError('%s: must be a mapping of config file (e.g. planner, v2x) to its keys' % where)
    for stem, tree in cfg.items():
        key = '%s.%s' % (where, stem)
        if not isinstance(stem, str) or not os.path.isfile(os.path.join(CONFIG_DIR, '%s.yaml' % stem)):
            have = sorted(f[:-5] for f in os.listdir(CONFIG_DIR) if f.endswith('.yaml'))
            raise SpecError('%s: no config/%s.yaml (there are: %s)' % (key, stem, ', '.join(have)))
        if not isinstance(tree, dict) or not tree:
            raise SpecError('%s: must be a mapping of keys of config/%s.yaml' % (key, stem))
        base = load_config_file(stem)

        def walk(node, over, path):
            for k, v in over.items():
                kp = path + (k,)
                name = '%s.%s' % (key, '.'.join(str(x) for x in kp))
                if not isinstance(node, dict) or k not in node:
                    raise SpecError('%s: no such key in config/%s.yaml' % (name, stem))
                if (stem,) + kp in RESERVED_CONFIG:
                    raise SpecError('%s: read by the run scripts from the repository\'s config/, '
                                    'cannot be changed per variant' % name)
                if isinstance(v, dict) and isinstance(node[k], dict):
                    walk(node[k], v, kp)
                elif not same_type(node[k], v):
                    raise SpecError('%s: %r is a %s, config/%s.yaml has %r (a %s)'
                                    % (name, v, type(v).__name__, stem, node[k], type(node[k]).__name__))
        walk(base, tree, ())
    return cfg


def merge(base, over):
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def parse_seeds(value, where='seeds'):
    if isinstance(value, dict):
        extra = set(value) - {'from', 'to'}
        if extra or 'from' not in value or 'to' not in value:
            raise SpecError('%s: a list of ints or {from: <int>, to: <int>}' % where)
        a, b = value['from'], value['to']
        if not all(isinstance(x, int) and not isinstance(x, bool) for x in (a, b)) or b < a:
            raise SpecError('%s.from / %s.to: ints with from <= to' % (where, where))
        value = list(range(a, b + 1))
    if not isinstance(value, list) or not value:
        raise SpecError('%s: a non-empty list of ints or {from: <int>, to: <int>}' % where)
    for i, s in enumerate(value):
        if not isinstance(s, int) or isinstance(s, bool) or s < 0:
            raise SpecError('%s[%d]: %r is not a seed (an int >= 0)' % (where, i, s))
    if len(set(value)) != len(value):
        raise SpecError('%s: a seed twice' % where)
    return value


def load_spec(path):
    try:
        with open(path) as f:
            spec = yaml.safe_load(f)
    except OSError as e:
        raise SpecError('cannot read %s: %s' % (path, e))
    except yaml.YAMLError as e:
        raise SpecError('not YAML: %s' % e)
    if not isinstance(spec, dict):
        raise SpecError('the top level must be a mapping (name, scenarios, seeds, variants, ...)')
    unknown = set(spec) - TOP_KEYS
    if unknown:
        raise SpecError('%s: unknown key (known: %s)' % (sorted(unknown)[0], ', '.join(sorted(TOP_KEYS))))
    name = spec.get('name', os.path.splitext(os.path.basename(path))[0])
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise SpecError('name: %r: letters, digits, _ . - only' % (name,))
    if 'scenarios' not in spec:
        raise SpecError('scenarios: missing (a list of scenario folders)')
    scen = spec['scenarios']
    if not isinstance(scen, list) or not scen:
        raise SpecError('scenarios: a non-empty list of scenario folders')
    scenarios = []
    for i, s in enumerate(scen):
        if not isinstance(s, str) or not s:
            raise SpecError('scenarios[%d]: %r is not a folder name' % (i, s))
        folder = os.path.normpath(s if os.path.isabs(s) else os.path.join(ROOT, s))
        if not os.path.isfile(os.path.join(folder, 'scenario.yaml')):
            raise SpecError('scenarios[%d]: %s: no scenario.yaml in %s' % (i, s, folder))
        label = os.path.basename(folder)
        if any(label == l for l, _ in scenarios):
            raise SpecError('scenarios[%d]: %s: a scenario folder named %s twice' % (i, s, label))
        scenarios.append((label, folder))
    if 'seeds' not in spec:
        raise SpecError('seeds: missing (a list of ints or {from, to})')
    seeds = parse_seeds(spec['seeds'])
    num_cpus = spec.get('num_cpus', 1)
    if isinstance(num_cpus, bool) or not isinstance(num_cpus, (int, float)) or num_cpus <= 0:
        raise SpecError('num_cpus: %r: a number > 0' % (num_cpus,))
    timeout = spec.get('timeout_s', 1800)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or timeout <= 0:
        raise SpecError('timeout_s: %r: a number of seconds > 0' % (timeout,))
    known = known_launch_args()
    common_args = check_args('args', spec.get('args'), known)
    common_cfg = check_config('config', spec.get('config'))
    variants_in = spec.get('variants', {'default': {}})
    if not isinstance(variants_in, dict) or not variants_in:
        raise SpecError('variants: a non-empty mapping of variant name: {args: {...}, config: {...}}')
    variants = []
    for vname, v in variants_in.items():
        where = 'variants.%s' % vname
        if not isinstance(vname, str) or not NAME_RE.match(vname):
            raise SpecError('%s: a variant name has letters, digits, _ . - only' % where)
        v = {} if v is None else v
        if not isinstance(v, dict):
            raise SpecError('%s: a mapping with args and/or config' % where)
        unknown = set(v) - VARIANT_KEYS
        if unknown:
            raise SpecError('%s.%s: unknown key (a variant has: args, config, description)'
                            % (where, sorted(unknown)[0]))
        args = dict(common_args)
        args.update(check_args(where + '.args', v.get('args'), known))
        cfg = merge(common_cfg, check_config(where + '.config', v.get('config')))
        variants.append({'name': vname, 'args': args, 'config': cfg, 'description': v.get('description', '')})
    return {'name': name, 'file': os.path.abspath(path), 'scenarios': scenarios, 'seeds': seeds,
            'variants': variants, 'num_cpus': num_cpus, 'timeout_s': float(timeout)}


def plan_runs(spec, out):
    runs = []
    for label, folder in spec['scenarios']:
        for v in spec['variants']:
            for seed in spec['seeds']:
                run_dir = os.path.join(out, 'runs', label, v['name'], str(seed))
                args = ['seed:=%d' % seed] + ['%s:=%s' % kv for kv in sorted(v['args'].items())]
                ident = {'scenario': folder, 'seed': seed, 'args': args, 'config': v['config']}
                key = hashlib.sha1(json.dumps(ident, sort_keys=True).encode()).hexdigest()[:16]
                runs.append({'scenario': label, 'folder': folder, 'variant': v['name'], 'seed': seed,
                             'args': args, 'config': v['config'],
                             'config_dir': os.path.join(out, 'configs', v['name']) if v['config'] else None,
                             'run_dir': run_dir, 'key': key, 'timeout_s': spec['timeout_s']})
    return runs


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def complete(run, retry_failed):
    done = read_json(os.path.join(run['run_dir'], 'done.json'))
    if not done or done.get('key') != run['key'] or not done.get('finished'):
        return False
    if not os.path.isfile(os.path.join(run['run_dir'], 'kpi.json')):
        return False
    return not (retry_failed and done.get('exit_code') != 0)


# ----------------------------------------------------------------- one run (a Ray task)

def write_config_copy(target, overrides):
    """config/ with the overrides at <target>, written once (atomically: tasks of one variant race)."""
    if os.path.isfile(os.path.join(target, '.complete')):
        return
    parent = os.path.dirname(target)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix='.config-', dir=parent)
    for f in os.listdir(CONFIG_DIR):
        src = os.path.join(CONFIG_DIR, f)
        if os.path.isfile(src):
            shutil.copy2(src, tmp)
    for stem, tree in overrides.items():
        path = os.path.join(tmp, stem + '.yaml')
        with open(path) as f:
            data = yaml.safe_load(f)
        with open(path, 'w') as f:
            f.write('# config/%s.yaml with the sweep variant\'s overrides: %s\n' % (stem, json.dumps(tree)))
            yaml.safe_dump(merge(data, tree), f, sort_keys=False, default_flow_style=False)
    open(os.path.join(tmp, '.complete'), 'w').close()
    try:
        os.rename(tmp, target)
    except OSError:  # another task was first: its copy is the same
        shutil.rmtree(tmp, ignore_errors=True)


def end_group(proc):
    """Ends the run's process group (coopdrive run, roslaunch, its nodes, SUMO): INT, then TERM, then KILL."""
    for sig, wait in ((signal.SIGINT, 20.0), (signal.SIGTERM, 10.0), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        end = time.time() + wait
        while time.time() < end:
            proc.poll()  # reap the leader: a zombie keeps the group alive
            try:
                os.killpg(proc.pid, 0)
            except ProcessLookupError:
                proc.wait()
                return
            time.sleep(0.2)
    proc.wait()


def execute_run(run):
    """Runs one scenario with coopdrive run as a subprocess; returns what the driver needs."""
    t0 = time.time()
    run_dir = run['run_dir']
    parent = os.path.dirname(run_dir)
    os.makedirs(parent, exist_ok=True)
    args = list(run['args'])
    if run['config_dir']:
        write_config_copy(run['config_dir'], run['config'])
        args.append('config_dir:=%s' % run['config_dir'])
    env = {k: v for k, v in os.environ.items() if k not in DROP_ENV and not k.startswith('RAY_')}
    env['SUMO_HOME'] = env.get('SUMO_HOME') or '/usr/share/sumo'
    env['RUN_DIR'] = run_dir
    cmd = RUN_SCENARIO + [run['folder']] + args
    # coopdrive run clears RUN_DIR first: its output goes next to it, then into it as run.log.
    part = os.path.join(parent, '.%s.run.log' % os.path.basename(run_dir))
    timed_out = False
    with open(part, 'w') as log:
        log.write('$ RUN_DIR=%s %s\n' % (run_dir, ' '.join(cmd)))
        log.flush()
        # A Ray worker blocks SIGINT in its threads and a child inherits the mask: the run's
        # roscore then ignores the INT that coopdrive run ends it with (and is killed, leaving
        # its rosmaster and rosout behind). The child starts with no signal blocked.
        mask = signal.pthread_sigmask(signal.SIG_SETMASK, [])
        try:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    env=env, cwd=ROOT, start_new_session=True)
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        try:
            rc = proc.wait(timeout=run['timeout_s'])
        except subprocess.TimeoutExpired:
            timed_out = True
            end_group(proc)
            rc = proc.returncode if proc.returncode is not None else -9
        except BaseException:  # cancelled (ray.cancel -> KeyboardInterrupt): leave nothing behind
            end_group(proc)
            log.write('\nsweep: cancelled\n')
            log.close()
            if os.path.isdir(run_dir):
                os.replace(part, os.path.join(run_dir, 'run.log'))
            raise
        if timed_out:
            log.write('\nsweep: the run took longer than timeout_s = %g s: ended\n' % run['timeout_s'])
    wall = time.time() - t0
    os.makedirs(run_dir, exist_ok=True)
    log_path = os.path.join(run_dir, 'run.log')
    os.replace(part, log_path)
    if run['config_dir']:  # what the run used, for the record
        shutil.copytree(run['config_dir'], os.path.join(run_dir, 'config'), dirs_exist_ok=True)
    with open(log_path) as f:
        log_text = f.read()
    kpi = read_json(os.path.join(run_dir, 'kpi.json'))
    host = socket.gethostname()
    try:  # the Ray node (several can share a host)
        import ray
        host += '/' + ray.get_runtime_context().get_node_id()[:8]
    except Exception:  # noqa: BLE001 (not under Ray)
        pass
    return {'exit_code': rc, 'timed_out': timed_out, 'wall_s': round(wall, 2), 'host': host,
            'kpi': kpi, 'log_text': log_text[-200000:], 'finished': not timed_out, 'key': run['key']}


def record_result(run, res):
    """The driver's side: done.json (and, for a run on another machine, its kpi.json and log)."""
    run_dir = run['run_dir']
    os.makedirs(run_dir, exist_ok=True)
    if res.get('kpi') is not None and not os.path.isfile(os.path.join(run_dir, 'kpi.json')):
        with open(os.path.join(run_dir, 'kpi.json'), 'w') as f:
            json.dump(res['kpi'], f, indent=1)
    if not os.path.isfile(os.path.join(run_dir, 'run.log')):
        with open(os.path.join(run_dir, 'run.log'), 'w') as f:
            f.write(res.get('log_text', ''))
    done = {k: res[k] for k in ('exit_code', 'timed_out', 'wall_s', 'host', 'finished', 'key')}
    done.update({'scenario': run['folder'], 'variant': run['variant'], 'seed': run['seed'], 'args': run['args'],
                 'config': run['config'], 'kpi': res.get('kpi') is not None,
                 'finished_at': time.strftime('%Y-%m-%dT%H:%M:%S%z')})
    tmp = os.path.join(run_dir, '.done.json.tmp')
    with open(tmp, 'w') as f:
        json.dump(done, f, indent=1)
    os.replace(tmp, os.path.join(run_dir, 'done.json'))


# ----------------------------------------------------------------- results

def num(v):
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else None


def row_of(run):
    run_dir = run['run_dir']
    done = read_json(os.path.join(run_dir, 'done.json'))
    if done and done.get('key') != run['key']:
        done = None
    kpi = read_json(os.path.join(run_dir, 'kpi.json')) if done else None
    row = {k: '' for k in CSV_FIELDS}
    row.update(scenario=run['scenario'], variant=run['variant'], seed=run['seed'],
               run_dir=os.path.relpath(run_dir, ROOT) if run_dir.startswith(ROOT + os.sep) else run_dir,
               log=os.path.join(run_dir, 'run.log'))
    if not done:
        row['status'] = 'not_run'
        return row
    row['exit_code'] = done.get('exit_code')
    row['wall_s'] = done.get('wall_s')
    row['host'] = done.get('host', '')
    if not isinstance(kpi, dict):
        row['status'] = 'failed'
        return row
    row['status'] = 'ok' if done.get('exit_code') == 0 else 'failed'
    row['ok'] = kpi.get('ok')
    row['safe'] = kpi.get('safe', '')  # optional (missing = unknown)
    viol = kpi.get('violations')
    row['violations'] = '; '.join(str(x) for x in viol) if isinstance(viol, list) else ''
    for k in ('collisions', 'red_light_violations', 'min_ttc_s', 'min_time_headway_s', 'min_following_headway_s',
              'stops', 'travel_time_s',
              'real_time_factor', 'fallback_cycles', 'deadline_misses', 'max_abs_long_accel', 'max_abs_jerk'):
        row[k] = kpi.get(k, '')
    row['arrived'] = kpi.get('arrived', '')
    st = kpi.get('solve_time_ms')
    row['solve_p99_ms'] = st.get('p99', '') if isinstance(st, dict) else ''
    row.update(v2x_counters(run_dir))
    return row


def v2x_counters(run_dir):
    """The run's V2X security counters (docs/security.md), summed over its AVs' v2x_<av>.json: frames
    verified, dropped (and by reason), misbehaviour reported; and the spoofer's forgeries
    (v2x_channel.json). Blank where the files are not there (a run on another host)."""
    out = {}
    ch = read_json(os.path.join(run_dir, 'v2x_channel.json'))
    if isinstance(ch, dict) and isinstance(ch.get('counters'), dict):
        out['spoofed'] = ch['counters'].get('spoofed', '')
    verified = dropped = misbehaviour = 0
    reasons = {}
    found = False
    try:
        names = sorted(os.listdir(run_dir))
    except OSError:
        names = []
    for n in names:
        if not (n.startswith('v2x_') and n.endswith('.json')) or n == 'v2x_channel.json':
            continue
        d = read_json(os.path.join(run_dir, n))
        sec = d.get('security') if isinstance(d, dict) else None
        if not isinstance(sec, dict) or not isinstance(sec.get('verdicts'), dict):
            continue
        found = True
        for reason, count in sec['verdicts'].items():
            if reason == 'ok':
                verified += count
            elif count:
                dropped += count
                reasons[reason] = reasons.get(reason, 0) + count
        misbehaviour += (d.get('misbehaviour') or {}).get('count', 0)
    if found:
        out.update(sec_verified=verified, sec_dropped=dropped, misbehaviour=misbehaviour,
                   sec_dropped_by_reason=' '.join('%s=%d' % kv for kv in sorted(reasons.items())))
    return out


def stats(values):
    vals = [v for v in (num(x) for x in values) if v is not None]
    if not vals:
        return {'n': 0, 'min': None, 'median': None, 'max': None}
    return {'n': len(vals), 'min': min(vals), 'median': statistics.median(vals), 'max': max(vals)}


def summarise(spec, rows, out):
    per = {}
    for r in rows:
        per.setdefault(r['scenario'], {}).setdefault(r['variant'], []).append(r)
    result = {'sweep': spec['name'], 'file': spec['file'], 'runs': len(rows),
              'seeds': spec['seeds'],
              'variants': {v['name']: {'args': v['args'], 'config': v['config'], 'description': v['description']}
                           for v in spec['variants']},
              'scenarios': {}, 'failed': [], 'not_run': []}
    for scen, by_var in per.items():
        for var, rs in by_var.items():
            with_kpi = [r for r in rs if r['ok'] != '']
            entry = {
                'runs': len(rs),
                'runs_with_kpi': len(with_kpi),
                'runs_failed': sum(1 for r in rs if r['status'] == 'failed'),
                'runs_not_run': sum(1 for r in rs if r['status'] == 'not_run'),
                'runs_not_ok': sum(1 for r in rs if r['status'] != 'not_run' and r['ok'] is not True),
                'runs_not_safe': sum(1 for r in with_kpi if r['safe'] is False),
                'runs_safe_unknown': sum(1 for r in with_kpi if r['safe'] == ''),
                'collisions': sum(num(r['collisions']) or 0 for r in with_kpi),
                'runs_with_collisions': sum(1 for r in with_kpi if (num(r['collisions']) or 0) > 0),
                'red_light_violations': sum(num(r['red_light_violations']) or 0 for r in with_kpi),
                'runs_with_red_light_violations': sum(1 for r in with_kpi if (num(r['red_light_violations']) or 0) > 0),
                'runs_not_arrived': sum(1 for r in with_kpi if r['arrived'] is False),
                'violations': sorted({v for r in with_kpi for v in r['violations'].split('; ') if v}),
                'wall_s': stats(r['wall_s'] for r in rs),
                'spoofed': sum(num(r['spoofed']) or 0 for r in with_kpi),
                'sec_dropped': sum(num(r['sec_dropped']) or 0 for r in with_kpi),
                'misbehaviour': sum(num(r['misbehaviour']) or 0 for r in with_kpi),
            }
            # Forgeries that verified: a run's verified frames beyond the same seed's default run's
            # (the lockstep is deterministic: the genuine frames are the same ones).
            base = {r['seed']: num(r['sec_verified']) for r in by_var.get('default', []) if r['ok'] != ''}
            extra = [num(r['sec_verified']) - base[r['seed']] for r in with_kpi
                     if num(r['sec_verified']) is not None and base.get(r['seed']) is not None]
            entry['sec_verified_beyond_default'] = stats(extra)
            for k in STAT_KPIS:
                entry[k] = stats(r[k] for r in with_kpi)
            result['scenarios'].setdefault(scen, {})[var] = entry
    for r in rows:
        if r['status'] == 'failed':
            result['failed'].append({'scenario': r['scenario'], 'variant': r['variant'], 'seed': r['seed'],
                                     'exit_code': r['exit_code'], 'log': r['log']})
        elif r['status'] == 'not_run':
            result['not_run'].append({'scenario': r['scenario'], 'variant': r['variant'], 'seed': r['seed']})
    with open(os.path.join(out, 'summary.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow(r)
    with open(os.path.join(out, 'summary.json'), 'w') as f:
        json.dump(result, f, indent=1)
    return result


# ----------------------------------------------------------------- the driver

def progress(total, enabled):
    if enabled:
        try:
            from tqdm import tqdm
            return tqdm(total=total, unit='run', dynamic_ncols=True, file=sys.stderr)
        except ImportError:
            pass
    return None


def say(bar, text):
    if bar is not None:
        bar.write(text)
    else:
        print(text, flush=True)


def init_ray(workers):
    import ray
    address = os.environ.get('RAY_ADDRESS', '').strip()
    kw = dict(include_dashboard=False, logging_level='WARNING', log_to_driver=False)
    if address:
        ray.init(address=address, **kw)
        where = 'the Ray cluster at %s' % address
    else:
        # a Ray instance of its own: never the one someone else started with `ray start`
        # (the tasks pass a kpi.json each: a small object store is plenty)
        ray.init(address='local', num_cpus=workers or os.cpu_count() or 1,
                 object_store_memory=200 * 1024 * 1024, **kw)
        where = 'a local Ray'
    res = ray.cluster_resources()
    nodes = [n for n in ray.nodes() if n.get('Alive')]
    return ray, '%s (%d node(s), %g CPU(s))' % (where, len(nodes), res.get('CPU', 0))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument('sweep', help='the sweep yaml (config/sweeps/<name>.yaml)')
    ap.add_argument('--workers', type=int, help='local Ray: its CPUs (default: all); with RAY_ADDRESS: '
                    'at most this many runs at once (default: as many as the cluster takes)')
    ap.add_argument('--out', help='the sweep folder (default: out/sweeps/<name>)')
    ap.add_argument('--only', action='append', metavar='SCENARIO',
                    help='only this scenario (its folder name; repeatable)')
    ap.add_argument('--variant', action='append', metavar='VARIANT', help='only this variant (repeatable)')
    ap.add_argument('--seeds', help='override the seeds: a list "1,2,5" or a range "1-20"')
    ap.add_argument('--retry-failed', action='store_true', help='also run again runs that exited non-zero')
    ap.add_argument('--check', action='store_true', help='check the yaml and list the runs, run nothing')
    ap.add_argument('--no-plots', action='store_true', help='no coopdrive plot sweep')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar (a line per run only)')
    a = ap.parse_args(argv)
    try:
        spec = load_spec(a.sweep)
        if a.seeds:
            m = re.match(r'^(\d+)-(\d+)$', a.seeds)
            try:
                seeds = (list(range(int(m.group(1)), int(m.group(2)) + 1)) if m
                         else [int(x) for x in a.seeds.split(',')])
            except ValueError:
                raise SpecError('--seeds: %r: "1,2,5" or "1-20"' % a.seeds)
            spec['seeds'] = parse_seeds(seeds, '--seeds')
        if a.only:
            labels = [l for l, _ in spec['scenarios']]
            for o in a.only:
                if os.path.basename(os.path.normpath(o)) not in labels:
                    raise SpecError('--only %s: not a scenario of this sweep (%s)' % (o, ', '.join(labels)))
            keep = {os.path.basename(os.path.normpath(o)) for o in a.only}
            spec['scenarios'] = [s for s in spec['scenarios'] if s[0] in keep]
        if a.variant:
            names = [v['name'] for v in spec['variants']]
            for v in a.variant:
                if v not in names:
                    raise SpecError('--variant %s: not a variant of this sweep (%s)' % (v, ', '.join(names)))
            spec['variants'] = [v for v in spec['variants'] if v['name'] in a.variant]
        if a.workers is not None and a.workers < 1:
            raise SpecError('--workers: %d: at least 1' % a.workers)
    except SpecError as e:
        print('sweep: %s: %s' % (a.sweep, e), file=sys.stderr)
        return 2
    # Ctrl-C, and a TERM (a CI job's timeout), cancel the sweep: even when started in the background
    # of a script (SIGINT ignored there), and only after the yaml is checked.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    out = os.path.abspath(a.out or os.path.join(ROOT, 'out', 'sweeps', spec['name']))
    runs = plan_runs(spec, out)
    todo = [r for r in runs if not complete(r, a.retry_failed)]
    print('sweep %s: %d scenario(s) x %d variant(s) x %d seed(s) = %d runs; %d complete (skipped), %d to run; '
          'results in %s' % (spec['name'], len(spec['scenarios']), len(spec['variants']), len(spec['seeds']),
                             len(runs), len(runs) - len(todo), len(todo), out), flush=True)
    if a.check:
        for r in todo:
            print('  %s/%s/%d: %s %s' % (r['scenario'], r['variant'], r['seed'], r['folder'], ' '.join(r['args'])
                                         + (' config_dir:=%s' % r['config_dir'] if r['config_dir'] else '')))
        return 0
    os.makedirs(out, exist_ok=True)
    shutil.copy2(spec['file'], os.path.join(out, 'sweep.yaml'))
    t0 = time.time()
    interrupted = False
    n_done = 0
    if todo:
        ray, where = init_ray(a.workers)
        print('sweep: %s, %g CPU(s) per run' % (where, spec['num_cpus']), flush=True)
        task = ray.remote(num_cpus=spec['num_cpus'], max_retries=0)(execute_run)
        limit = a.workers if os.environ.get('RAY_ADDRESS', '').strip() and a.workers else len(todo)
        bar = progress(len(todo), not a.no_progress and sys.stderr.isatty())
        pending, queue, n_bad = {}, list(todo), 0
        try:
            while queue or pending:
                while queue and len(pending) < limit:
                    r = queue.pop(0)
                    pending[task.remote(r)] = r
                ready, _ = ray.wait(list(pending), num_returns=1)
                for ref in ready:
                    r = pending.pop(ref)
                    try:
                        res = ray.get(ref)
                    except Exception as e:  # noqa: BLE001 (the task itself broke: a worker died, ...)
                        res = {'exit_code': -1, 'timed_out': False, 'wall_s': None, 'host': '', 'kpi': None,
                               'log_text': 'sweep: the Ray task failed: %s\n' % e, 'finished': False,
                               'key': r['key']}
                    record_result(r, res)
                    n_done += 1
                    log = os.path.join(r['run_dir'], 'run.log')
                    kpi = res.get('kpi')
                    if res['exit_code'] == 0 and kpi is not None:
                        state = 'ok'
                    else:
                        n_bad += 1
                        why = ('timed out' if res.get('timed_out') else 'no kpi.json' if kpi is None
                               else 'exit %s' % res['exit_code'])
                        detail = ''
                        if kpi is not None:
                            detail = ' (ok %s, safe %s%s)' % (kpi.get('ok'), kpi.get('safe', '?'),
                                                              ', ' + '; '.join(map(str, kpi['violations']))
                                                              if isinstance(kpi.get('violations'), list)
                                                              and kpi['violations'] else '')
                        state = 'FAILED: %s%s, log %s' % (why, detail, log)
                    say(bar, '[%d/%d] %s/%s/%d %s on %s: %s' % (n_done, len(todo), r['scenario'], r['variant'],
                                                                 r['seed'], '%.1f s' % res['wall_s'] if res['wall_s']
                                                                 else '', res.get('host') or '?', state))
                    if bar is not None:
                        bar.set_postfix(failed=n_bad)
                        bar.update(1)
        except KeyboardInterrupt:
            interrupted = True
            say(bar, 'sweep: interrupted: cancelling %d run(s); a run not finished runs again next time'
                % len(pending))
            for ref in pending:
                ray.cancel(ref)
            try:
                ray.wait(list(pending), num_returns=len(pending), timeout=40)
            except Exception:  # noqa: BLE001
                pass
        finally:
            if bar is not None:
                bar.close()
            ray.shutdown()
    rows = [row_of(r) for r in runs]
    summary = summarise(spec, rows, out)
    wall = time.time() - t0
    n_ok = sum(1 for r in rows if r['status'] == 'ok')
    print('sweep %s: %d run(s) ok, %d failed, %d not run; this invocation ran %d in %.1f s wall; '
          'summary: %s, %s' % (spec['name'], n_ok, len(summary['failed']), len(summary['not_run']),
                               n_done, wall, os.path.join(out, 'summary.csv'), os.path.join(out, 'summary.json')),
          flush=True)
    for f in summary['failed']:
        print('  failed: %s/%s/%s exit %s, log %s' % (f['scenario'], f['variant'], f['seed'], f['exit_code'], f['log']))
    if not a.no_plots:
        rc = subprocess.call([sys.executable, '-m', 'coopdrive_tools.plots.sweep', out])
        if rc != 0:
            print('sweep: plot_sweep.py failed (exit %d); the summary is written' % rc, file=sys.stderr)
    if interrupted:
        return 130
    return 0 if not summary['failed'] and not summary['not_run'] else 1


if __name__ == '__main__':
    sys.exit(main())
