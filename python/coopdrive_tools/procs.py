"""Ends what a roslaunch left behind: every process whose command line names <log dir>.

  python -m coopdrive_tools.procs <log dir>   (the run's ROS_LOG_DIR; prints how many it ended)

roslaunch can exit with nodes still running: a required node that dies while
roslaunch is still starting others ("cannot add process ... after process
monitor has been shut down") leaves the node started in that moment waiting for
a master that is gone, for ever (seen with 20 AVs, and in scenarios.test on a
loaded machine: its stdout pipe kept the test waiting). Each node's command line
carries __log:=<ROS_LOG_DIR>/<run id>/<node>.log, so a run whose ROS_LOG_DIR is
its own folder is found by that path. scripts/ros_run.sh does the same in bash
(reap_run, by run id); the rostests that start roslaunch themselves use this.
"""
import os
import signal
import sys
import time


def processes_naming(path):
    path = os.path.abspath(path).rstrip('/') + '/'
    me = os.getpid()
    found = []
    for pid in os.listdir('/proc'):
        if not pid.isdigit() or int(pid) == me:
            continue
        try:
            with open('/proc/%s/cmdline' % pid, 'rb') as f:
                cmd = f.read().replace(b'\0', b' ').decode(errors='replace')
        except OSError:
            continue
        if path in cmd:
            found.append(int(pid))
    return found


def reap(log_dir, grace=5.0):
    """SIGTERM, then after `grace` s SIGKILL, to each process naming log_dir. Returns how many."""
    pids = processes_naming(log_dir)
    for pid in pids:
        try:
            os.kill(pid, signal.SIGTERM)
        except OSError:
            pass
    end = time.time() + grace
    while time.time() < end and any(os.path.exists('/proc/%d' % p) for p in pids):
        time.sleep(0.1)
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    return len(pids)


def run_roslaunch(cmd, env, log_dir, timeout=600, while_running=None):
    """Runs a roslaunch command line with ROS_LOG_DIR=log_dir, its output in a file (a node
    left behind cannot hold a pipe open), SIGINT after `timeout` s, then reaps what it left.
    while_running(proc) is called once it started. Returns (exit code, output)."""
    import signal as _signal
    import subprocess
    import tempfile
    env = dict(env, ROS_LOG_DIR=log_dir)
    with tempfile.TemporaryFile(mode='w+') as f:
        proc = subprocess.Popen(cmd, env=env, stdout=f, stderr=subprocess.STDOUT, text=True)
        try:
            if while_running is not None:
                while_running(proc)
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.send_signal(_signal.SIGINT)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        finally:
            left = reap(log_dir)
        f.seek(0)
        out = f.read()
    if left:
        out += '\nreap.py: roslaunch left %d process(es) behind: ended\n' % left
    return proc.returncode, out


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('log_dir', help="the run's ROS_LOG_DIR")
    a = ap.parse_args(argv)
    print(reap(a.log_dir))
    return 0


if __name__ == '__main__':
    sys.exit(main())
