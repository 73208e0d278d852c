"""Where the project's C++ command-line tools are, for the Python tools that call
them (sumo_outputs, scenario_info): one lookup for all.

    path = cpp.find('scenario_info')
"""
import os

from coopdrive_tools import ROOT


class ToolError(RuntimeError):
    pass


def find(name):
    """The executable `name`: $COOPDRIVE_<NAME>, else the source tree's install/ or build/. @raises ToolError naming where it looked."""
    env = os.environ.get('COOPDRIVE_' + name.upper())
    candidates = [env] if env else []
    candidates += [os.path.join(ROOT, 'install', 'coopdrive', 'lib', 'coopdrive', name),
                   os.path.join(ROOT, 'build', 'coopdrive', 'devel', 'lib', 'coopdrive', name)]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return os.path.normpath(c)
    raise ToolError('%s not found (looked in %s); `make build` builds it'
                    % (name, ', '.join(os.path.normpath(c) for c in candidates if c)))
