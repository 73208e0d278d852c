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

HERE = os.path.dirname(os.path.abspath(__file__))


class ToolError(RuntimeError):
    pass


def tool():
    """The sumo_outputs executable: $COOPDRIVE_SUMO_OUTPUTS, else next to the installed
    scripts (<prefix>/share/coopdrive/scripts -> <prefix>/lib/coopdrive), else the
    source tree's install/ or build/."""
    env = os.environ.get('COOPDRIVE_SUMO_OUTPUTS')
    candidates = [env] if env else []
    candidates += [os.path.join(HERE, '..', '..', '..', 'lib', 'coopdrive', 'sumo_outputs'),
                   os.path.join(HERE, '..', 'install', 'coopdrive', 'lib', 'coopdrive', 'sumo_outputs'),
                   os.path.join(HERE, '..', 'build', 'coopdrive', 'devel', 'lib', 'coopdrive', 'sumo_outputs')]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return os.path.normpath(c)
    raise ToolError('sumo_outputs not found (looked in %s); `make build` builds it'
                    % ', '.join(os.path.normpath(c) for c in candidates if c))


def run_files(cfg, out, own=()):
    """{'args': [...], 'additional_files': [...], 'outputs': [{source, what, from, to}]}
    for SUMO on `cfg` writing into `out`; `own`: output options the caller passes itself.
    @raises ToolError with the tool's message (an unreadable .sumocfg or additional file)."""
    p = subprocess.run([tool(), cfg, out] + list(own), capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        raise ToolError(p.stderr.strip() or 'sumo_outputs exited with %d' % p.returncode)
    return json.loads(p.stdout)
