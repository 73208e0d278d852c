"""Writes the launch file that drives every AV of a scenario in one SUMO:
launch/sim.launch once (sumo_bridge with av_ids = all the scenario's AVs,
rsu_emulator, v2x_channel, RViz) and launch/av.launch once per AV of
scenario.yaml's avs (their ids from the file, in its order).

  make_launch.py <scenario folder> <out.launch> [--rviz-out <file.rviz>] [name:=value ...]

name:=value sets the default of an arg of sim.launch / av.launch in the written
file (e.g. gui:=true seed:=3 channel:=false); roslaunch's own name:=value on the
written file overrides them again. Every arg of sim.launch and av.launch is an
arg of the written file with the same default, except `av` and `av_ids`, which
the file sets per AV. --rviz-out also writes an RViz config with every AV's
body (RobotModel of /<av>/robot_description) and paths, from rviz/drive.rviz
(its AV's displays repeated per AV), and makes it the written launch's
rviz_config. Exit code 0 on success, 2 on bad input (named on stderr)."""
import argparse
import copy
import os
import sys
import xml.dom.minidom
from xml.sax.saxutils import escape, quoteattr

import yaml

from coopdrive_tools import ROOT
from coopdrive_tools import cpp as cpp_tool
from coopdrive_tools import scenario as scenario_info

SHARE = ROOT
SIM_LAUNCH = os.path.join(SHARE, 'launch', 'sim.launch')
AV_LAUNCH = os.path.join(SHARE, 'launch', 'av.launch')
RVIZ_TEMPLATE = os.path.join(SHARE, 'rviz', 'drive.rviz')
PER_AV_ARGS = ('av', 'av_ids')  # set by the written file itself

# The colours of the AVs in sumo-gui (include/coopdrive/sumo/fleet.hpp avColor): each AV's
# planned trajectory in RViz has the colour its car has in sumo-gui.
PALETTE = [(230, 25, 75), (0, 130, 200), (60, 180, 75), (145, 30, 180), (245, 130, 48),
           (70, 240, 240), (240, 50, 230), (0, 128, 128), (128, 0, 0), (0, 0, 128)]


class InputError(Exception):
    pass


def launch_args(path):
    """[(name, default or None)] of a launch file's top-level <arg>s, in file order."""
    try:
        doc = xml.dom.minidom.parse(path)
    except Exception as e:  # noqa: BLE001 (expat raises several kinds)
        raise InputError('cannot read %s: %s' % (path, e))
    out = []
    for node in doc.documentElement.childNodes:
        if node.nodeType == node.ELEMENT_NODE and node.tagName == 'arg':
            if node.hasAttribute('value'):
                continue  # a constant, not settable from outside
            out.append((node.getAttribute('name'),
                        node.getAttribute('default') if node.hasAttribute('default') else None))
    return out


def scenario_av_ids(folder):
    """The ids of scenario.yaml's avs, in file order, as the stack reads the file
    (scenario_info: every key checked, ids ROS names)."""
    try:
        return [av['id'] for av in scenario_info.load(folder)['avs']]
    except (scenario_info.InputError, cpp_tool.ToolError) as e:
        raise InputError(str(e))


def parse_overrides(pairs, known):
    out = {}
    for p in pairs:
        if ':=' not in p:
            raise InputError('%r is not name:=value' % p)
        name, value = p.split(':=', 1)
        if name in PER_AV_ARGS:
            raise InputError('%s is set per AV by the written launch (it drives every AV of the scenario)' % name)
        if name not in known:
            raise InputError('unknown arg %r (sim.launch / av.launch have: %s)' % (name, ', '.join(sorted(known))))
        out[name] = value
    return out


def launch_xml(folder, ids, sim_args, av_args, overrides):
    names = []  # the union, sim.launch's first, each once
    defaults = {}
    for name, default in sim_args + av_args:
        if name in PER_AV_ARGS or name in defaults:
            continue
        names.append(name)
        defaults[name] = default
    defaults['scenario'] = folder  # this file is for this scenario
    defaults.update(overrides)
    lines = ['<?xml version="1.0"?>',
             '<!-- Written by coopdrive_tools.launch for %s (%d AV(s): %s): do not edit, write it again.'
             % (escape(folder), len(ids), escape(', '.join(ids))),
             '     roslaunch <this file> [gui:=true] [rviz:=true] [seed:=N] ... -->',
             '<launch>']
    for n in names:
        d = defaults[n]
        lines.append('  <arg name=%s%s/>' % (quoteattr(n), '' if d is None else ' default=%s' % quoteattr(d)))
    lines.append('')
    lines.append('  <include file=%s>' % quoteattr(SIM_LAUNCH))
    for n, _ in sim_args:
        if n == 'av_ids':
            lines.append('    <arg name="av_ids" value=%s/>' % quoteattr(','.join(ids)))
        elif n != 'av':
            lines.append('    <arg name=%s value="$(arg %s)"/>' % (quoteattr(n), n))
    lines.append('  </include>')
    for av in ids:
        lines.append('  <!-- %s -->' % escape(av))
        lines.append('  <include file=%s>' % quoteattr(AV_LAUNCH))
        for n, _ in av_args:
            if n == 'av':
                lines.append('    <arg name="av" value=%s/>' % quoteattr(av))
            elif n != 'av_ids':
                lines.append('    <arg name=%s value="$(arg %s)"/>' % (quoteattr(n), n))
        lines.append('  </include>')
    lines.append('</launch>')
    return '\n'.join(lines) + '\n'


def rviz_config(ids, template_path=RVIZ_TEMPLATE):
    """The template's displays that name its AV (its view's target frame's
    namespace) once per AV, the others once; the view on the first AV."""
    with open(template_path) as f:
        cfg = yaml.safe_load(f)
    manager = cfg['Visualization Manager']
    view = manager['Views']['Current']
    target = view.get('Target Frame', '')
    if '/' not in target:
        raise InputError('%s: Views/Current/Target Frame %r is not <av>/base_link' % (template_path, target))
    tmpl_av, frame = target.split('/', 1)

    def names_av(v):
        return isinstance(v, str) and (v == tmpl_av or v.startswith(tmpl_av + '/') or v.startswith('/' + tmpl_av + '/')
                                       or v.startswith(tmpl_av + ' '))

    def for_av(v, av):
        if isinstance(v, dict):
            return {k: for_av(x, av) for k, x in v.items()}
        if isinstance(v, list):
            return [for_av(x, av) for x in v]
        if names_av(v):
            return v.replace(tmpl_av, av, 1) if not v.startswith('/') else '/' + av + v[len(tmpl_av) + 1:]
        return v

    shared, per_av = [], []
    for d in manager['Displays']:
        (per_av if any(names_av(v) for v in d.values()) else shared).append(d)
    displays = []
    for i, av in enumerate(ids):
        for d in per_av:
            c = for_av(copy.deepcopy(d), av)
            if str(c.get('Topic', '')).endswith('planned_path'):
                c['Color'] = '%d; %d; %d' % PALETTE[i % len(PALETTE)]
            displays.append(c)
    manager['Displays'] = shared[:1] + displays + shared[1:]  # the grid first, the shared layers last
    view['Target Frame'] = ids[0] + '/' + frame
    return ('# Written by coopdrive_tools.launch from rviz/drive.rviz for %s: do not edit.\n' % ', '.join(ids)
            + yaml.safe_dump(cfg, sort_keys=False, default_flow_style=False))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument('scenario', help='scenario folder (with scenario.yaml)')
    ap.add_argument('out', help='the launch file to write')
    ap.add_argument('--rviz-out', help='also write an RViz config with every AV, and use it')
    ap.add_argument('args', nargs='*', metavar='name:=value', help='defaults of sim.launch / av.launch args')
    a = ap.parse_intermixed_args(argv)
    try:
        folder = os.path.abspath(a.scenario)
        ids = scenario_av_ids(folder)
        sim_args, av_args = launch_args(SIM_LAUNCH), launch_args(AV_LAUNCH)
        known = {n for n, _ in sim_args + av_args} - set(PER_AV_ARGS)
        overrides = parse_overrides(a.args, known)
        if a.rviz_out:
            rviz_path = os.path.abspath(a.rviz_out)
            text = rviz_config(ids)
            os.makedirs(os.path.dirname(rviz_path), exist_ok=True)
            with open(rviz_path, 'w') as f:
                f.write(text)
            overrides.setdefault('rviz_config', rviz_path)
        text = launch_xml(folder, ids, sim_args, av_args, overrides)
        out = os.path.abspath(a.out)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, 'w') as f:
            f.write(text)
    except (InputError, OSError) as e:
        print('make_launch: %s' % e, file=sys.stderr)
        return 2
    print('make_launch: %s drives %d AV(s) (%s)' % (out, len(ids), ', '.join(ids)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
