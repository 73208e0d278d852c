"""pytest of coopdrive_tools (issue 21): runs in make test with the workspace's Python
(.venv/tools). Each test builds its own inputs in a temporary folder; the shipped maps/ and
config/ are read, never written."""
import os
import subprocess
import sys

import pytest

from coopdrive_tools import ROOT


def coopdrive(*args, **kw):
    """`coopdrive <args>` with this interpreter: a CompletedProcess (text)."""
    kw.setdefault('timeout', 300)
    return subprocess.run([sys.executable, '-m', 'coopdrive_tools'] + [str(a) for a in args],
                          capture_output=True, text=True, cwd=kw.pop('cwd', ROOT), **kw)


@pytest.fixture
def run_cli():
    return coopdrive


def tree_state(top):
    """{path: (mtime_ns, size)} of every file under top."""
    out = {}
    for d, _, files in os.walk(top):
        for f in files:
            p = os.path.join(d, f)
            st = os.stat(p)
            out[p] = (st.st_mtime_ns, st.st_size)
    return out
