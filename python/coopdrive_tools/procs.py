"""One isolated ROS run (RosSession: the workspace's environment, its own master, its V2X
port block, roslaunch into a folder) and the reaping of what a roslaunch left behind.

  python -m coopdrive_tools.procs <log dir>   (the run's ROS_LOG_DIR; ends every process
                                              whose command line names it, prints how many)

roslaunch can exit with nodes still running: a required node that dies while
roslaunch is still starting others ("cannot add process ... after process
monitor has been shut down") leaves the node started in that moment waiting for
a master that is gone, for ever (seen with 20 AVs, and in scenarios.test on a
loaded machine: its stdout pipe kept the test waiting). Each node's command line
carries __log:=<ROS_LOG_DIR>/<run id>/<node>.log, so a run whose ROS_LOG_DIR is
its own folder is found by that path. RosSession.launch reaps after each roslaunch; the
rostests that start roslaunch themselves use reap / run_roslaunch.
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
            _end(proc, grace=60.0)
        finally:
            left = reap(log_dir)
        f.seek(0)
        out = f.read()
    if left:
        out += '\nreap.py: roslaunch left %d process(es) behind: ended\n' % left
    return proc.returncode, out


def strip_ansi(text):
    import re
    return re.sub(r'\x1b\[[0-9;]*m', '', text)


def ros_environment(setup=None, base=None):
    """The environment of the built workspace: `base` (default os.environ) with SUMO_HOME
    defaulted to Debian's and `setup` (COOPDRIVE_SETUP, default <tree>/install/setup.bash)
    sourced. Raises RuntimeError naming the file when it cannot be sourced."""
    import subprocess
    from coopdrive_tools import path
    env = dict(os.environ if base is None else base)
    env.setdefault('SUMO_HOME', '/usr/share/sumo')
    setup = setup or env.get('COOPDRIVE_SETUP') or path('install', 'setup.bash')
    if not os.path.isfile(setup):
        raise RuntimeError('no %s: build the workspace first (make build)' % setup)
    p = subprocess.run(['bash', '-c', 'set +u; source "$1" > /dev/null || exit 1; env -0', 'ros_env', setup],
                       env=env, capture_output=True)
    if p.returncode != 0:
        raise RuntimeError('cannot source %s: %s' % (setup, p.stderr.decode(errors='replace').strip()[-300:]))
    out = {}
    for item in p.stdout.split(b'\0'):
        if b'=' in item:
            k, v = item.split(b'=', 1)
            out[k.decode()] = v.decode(errors='replace')
    out.pop('_', None)
    return out


class RosSession:
    """One run's ROS world, nothing of it shared with another run on the machine, nothing left
    behind when it ends (a context manager; also on SIGINT / SIGTERM):

    - the built workspace's environment (ros_environment);
    - its own ROS master port (ROS_PORT if given, else coopdrive_tools.ports) and its own
      roscore on it, started by launch() and never one it did not start: a taken port is an
      error;
    - its own V2X UDP block, reserved (pick_v2x; V2X_PORT_OFFSET if given is kept);
    - launch(): roslaunch into an output folder (ROS_HOME, ROS_LOG_DIR, roslaunch.log and
      roscore.log there), then what it left behind reaped.
    Messages go to stderr prefixed with `prog`."""

    MASTER_WAIT = 20.0  # [s] for the master on a loaded machine

    def __init__(self, prog, env=None):
        from coopdrive_tools import ports
        self.prog = prog
        self.env = ros_environment(base=env)
        self.port = int(self.env.get('ROS_PORT') or ports.ros_port())
        self.env['ROS_PORT'] = str(self.port)
        self.env['ROS_MASTER_URI'] = 'http://localhost:%d' % self.port
        self.user_offset = self.env.get('V2X_PORT_OFFSET') or None
        self.owner = os.getpid()
        self.master = None
        self._old_term = None

    def __enter__(self):
        self._old_term = signal.signal(signal.SIGTERM, _terminate)
        return self

    def __exit__(self, *exc):
        self.stop_master()
        self.release()
        if self._old_term is not None:
            signal.signal(signal.SIGTERM, self._old_term)
        return False

    def say(self, text):
        sys.stderr.write('%s: %s\n' % (self.prog, text))
        sys.stderr.flush()

    # ------------------------------------------------------------------ ports
    def release(self):
        from coopdrive_tools import ports
        if self.user_offset is None:
            ports.release(self.owner)

    def pick_v2x(self, n_avs, config_dir=None):
        """V2X_PORT_OFFSET such that the run's whole UDP block (<config_dir or config/>/v2x.yaml's
        port_base + offset + 0 channel, + 1 RSU, + 2 + i AV i < n_avs) is free and reserved for
        this run; seeded by the ROS port, so runs started together try different blocks.
        Returns False (said why) when none is free."""
        from coopdrive_tools import path, ports
        if self.user_offset is not None:
            self.env['V2X_PORT_OFFSET'] = self.user_offset
            return True
        self.release()  # a block picked before, for fewer AVs
        try:
            offset = ports.v2x_offset(int(n_avs), os.path.join(config_dir or path('config'), 'v2x.yaml'),
                                      self.owner, self.port)
        except (RuntimeError, OSError, ValueError, KeyError) as e:
            self.say('no V2X port block: %s' % e)
            return False
        self.env['V2X_PORT_OFFSET'] = str(offset)
        return True

    # ----------------------------------------------------------------- master
    def start_master(self, out):
        """This run's roscore on its port (master + rosout, log <out>/roscore.log, its own
        process group). False (said why) if it does not come up: a taken port is refused."""
        import subprocess
        log = os.path.join(out, 'roscore.log')
        with open(log, 'w') as f:
            self.master = subprocess.Popen(['roscore', '-p', str(self.port)], stdout=f, stderr=subprocess.STDOUT,
                                           stdin=subprocess.DEVNULL, env=self.env, start_new_session=True)
        import rosgraph
        end = time.time() + self.MASTER_WAIT
        while time.time() < end:
            if self.master.poll() is not None:
                tail = ' '.join(l for l in open(log).read().splitlines() if l.strip())[-300:]
                self.say('cannot start this run\'s ROS master on port %d (taken by another master or process?): %s'
                         % (self.port, tail))
                self.master = None
                return False
            try:
                online = rosgraph.Master('/ros_run', master_uri=self.env['ROS_MASTER_URI']).is_online()
            except Exception:  # noqa: BLE001 (any failure to reach it: not up yet)
                online = False
            if online and 'started core service [/rosout]' in open(log).read():
                return True
            time.sleep(0.1)
        self.say('this run\'s ROS master on port %d did not come up in %.0f s (see %s)'
                 % (self.port, self.MASTER_WAIT, log))
        self.stop_master()
        return False

    def stop_master(self):
        """Ends the roscore start_master started (its whole process group): INT, then KILL."""
        if self.master is None:
            return
        for sig, wait in ((signal.SIGINT, 5.0), (signal.SIGKILL, 5.0)):
            try:
                os.killpg(self.master.pid, sig)
            except ProcessLookupError:
                break
            try:
                self.master.wait(timeout=wait)
                break
            except Exception:  # noqa: BLE001 (subprocess.TimeoutExpired: the next signal)
                continue
        self.master = None

    # ----------------------------------------------------------------- launch
    def launch(self, out, launch_file, args, clear=False):
        """roslaunch <launch_file> args v2x_port_offset:= output_dir:=<out> with its own master,
        its log in <out>/roslaunch.log; then the master stopped and what the launch left behind
        reaped. Returns (roslaunch's exit code, the log's summary lines: the last 5 of the
        bridge's, the replay's, FATAL and ERROR)."""
        import shutil
        import subprocess
        if clear:
            shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out, exist_ok=True)
        # The run's ROS files (logs, rospack cache) inside its own folder.
        self.env['ROS_HOME'] = os.path.join(out, 'ros_home')
        self.env['ROS_LOG_DIR'] = os.path.join(out, 'ros_log')
        if not self.start_master(out):
            return 1, []
        log = os.path.join(out, 'roslaunch.log')
        try:
            with open(log, 'w') as f:
                proc = subprocess.Popen(['roslaunch', '-p', str(self.port), launch_file] + list(args)
                                        + ['v2x_port_offset:=%s' % self.env['V2X_PORT_OFFSET'], 'output_dir:=%s' % out],
                                        stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=self.env)
                try:
                    rc = proc.wait()
                except BaseException:  # interrupted: roslaunch ends its nodes on SIGINT
                    _end(proc)
                    raise
        finally:
            self.stop_master()
            left = reap(self.env['ROS_LOG_DIR'])  # after the master: what is still there was left behind
            if left:
                self.say('roslaunch left %d process(es) of this run behind: ended them' % left)
        pat = ('sumo_bridge: ', 'v2x_replay: ', 'FATAL', 'ERROR')
        lines = [strip_ansi(l) for l in open(log, errors='replace').read().splitlines()]
        return rc, [l for l in lines if any(p in l for p in pat)][-5:]


def _terminate(signum, frame):
    raise SystemExit(128 + signum)  # the session's finally / __exit__ ends the master, frees the ports


def _end(proc, grace=20.0):
    """SIGINT to a roslaunch (it ends its nodes), then SIGKILL."""
    import subprocess
    for sig in (signal.SIGINT, signal.SIGKILL):
        try:
            proc.send_signal(sig)
            proc.wait(timeout=grace)
            return
        except (ProcessLookupError, subprocess.TimeoutExpired):
            continue


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('log_dir', help="the run's ROS_LOG_DIR")
    a = ap.parse_args(argv)
    print(reap(a.log_dir))
    return 0


if __name__ == '__main__':
    sys.exit(main())
