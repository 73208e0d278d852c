"""Where a scenario's SUMO outputs go when a tool starts SUMO on its .sumocfg:
the C++ sumo::redirectOutputs (src/sumo/sumo_outputs.cpp, the one
implementation; the bridge links it) through its command-line tool
`sumo_outputs`. Every output the .sumocfg and its additional files name
(tripinfo, logs, detectors), whatever its path, goes into <out>/sumo_outputs.

    files = sumo_outputs.run_files(cfg, out, own=['fcd-output'])
    cmd = ['sumo', '-c', cfg] + files['args'] + ['--additional-files', ','.join(files['additional_files'])]
"""
import json
import os
import subprocess

from coopdrive_tools import cpp as cpp_tool
from coopdrive_tools.cpp import ToolError  # noqa: F401 (the callers catch sumo_outputs.ToolError)


def sumo_binary(name='sumo'):
    """The SUMO program `name` of the selected SUMO install, as the stack picks it
    (sumo::sumoBinary): $SUMO_HOME/bin/<name> when it is there, else `name` (PATH)."""
    if '/' in name:
        return name
    home = os.environ.get('SUMO_HOME')
    path = os.path.join(home, 'bin', name) if home else ''
    return path if path and os.access(path, os.X_OK) else name


def tool():
    """The sumo_outputs executable ($COOPDRIVE_SUMO_OUTPUTS, installed, or the tree's build)."""
    return cpp_tool.find('sumo_outputs')


def run_files(cfg, out, own=()):
    """{'args': [...], 'additional_files': [...], 'outputs': [{source, what, from, to}]}
    for SUMO on `cfg` writing into `out`; `own`: output options the caller passes itself.
    @raises ToolError with the tool's message (an unreadable .sumocfg or additional file)."""
    p = subprocess.run([tool(), cfg, out] + list(own), capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        raise ToolError(p.stderr.strip() or 'sumo_outputs exited with %d' % p.returncode)
    return json.loads(p.stdout)
