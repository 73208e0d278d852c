"""scenario.yaml as the stack reads it: the C++ map::loadScenario (the one parser,
src/map/scenario.cpp) through its command-line tool `scenario_info`. The Python
tools read a scenario only through this module, so the file has one schema.

    sc = scenario_info.load(folder)            # the file and its .sumocfg
    sc = scenario_info.load(folder, net=True)  # also checked against the net, depart_lane best resolved

A dict: name, folder, sumo_config, net_file, additional_files, begin, warmup,
start_time (SUMO's time at the run's t = 0), step_length, seed, duration,
baseline, avs [{id, route, depart, depart_lane, depart_lane_best, depart_pos
(metres, or 'free' / 'base'), depart_speed, arrival_pos, platoon_capable,
platoon_desire}], with absolute paths.
"""
import json
import subprocess

from coopdrive_tools import cpp as cpp_tool


class InputError(ValueError):
    """The scenario is bad: the loader's message, naming the file and the key."""


def load(folder, net=False):
    """@raises InputError for a bad scenario, cpp_tool.ToolError without the tool."""
    p = subprocess.run([cpp_tool.find('scenario_info'), folder] + (['--net'] if net else []),
                       capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        msg = p.stderr.strip() or 'scenario_info exited with %d' % p.returncode
        raise InputError(msg[len('scenario_info: '):] if msg.startswith('scenario_info: ') else msg)
    return json.loads(p.stdout)
