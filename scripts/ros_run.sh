# Sourced by run_scenario.sh, record_glosa.sh and replay_glosa.sh: the ROS
# environment of the built workspace, and one roslaunch into an output folder.
# COOPDRIVE_SETUP names another setup.bash (e.g. build/coopdrive/devel/setup.bash
# to run the devel space without an install).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "${COOPDRIVE_SETUP:-$here/install/setup.bash}"; set -u
# Each run its own ROS master port and V2X UDP port block unless told (ROS_PORT,
# V2X_PORT_OFFSET): two runs at once on one machine must not meet. The run starts
# its own master (start_master) and never joins one it did not start.
if [ -z "${ROS_PORT:-}" ]; then
  # A free TCP port above the kernel's ephemeral range: one inside it can be handed to another
  # process's outgoing connection between this check and roscore's bind (seen once).
  ROS_PORT=$(/usr/bin/python3 - <<'EOF'
import random, socket
try:
    hi = int(open('/proc/sys/net/ipv4/ip_local_port_range').read().split()[1])
except (OSError, ValueError, IndexError):
    hi = 60999
lo = hi + 1 if hi < 65000 else 20000
for port in random.sample(range(lo, 65536), min(400, 65536 - lo)):
    s = socket.socket()
    try:
        s.bind(('127.0.0.1', port))
        print(port)
        break
    except OSError:
        pass
    finally:
        s.close()
EOF
)
fi
export ROS_PORT
export ROS_MASTER_URI=http://localhost:$ROS_PORT
user_v2x_offset=${V2X_PORT_OFFSET:-}

# pick_v2x_offset <number of AVs> [config dir]: V2X_PORT_OFFSET such that the run's whole UDP
# block is free: <config dir, default config/>/v2x.yaml's port_base + offset + 0 (v2x_channel), + 1
# (RSU), + 2 + i (AV i of the scenario), i < N. An offset given by the caller
# (V2X_PORT_OFFSET in the environment) is kept as it is.
pick_v2x_offset() {
  if [ -n "$user_v2x_offset" ]; then V2X_PORT_OFFSET=$user_v2x_offset; export V2X_PORT_OFFSET; return 0; fi
  V2X_PORT_OFFSET=$(/usr/bin/python3 - "${2:-$here/config}/v2x.yaml" "$1" "$ROS_PORT" "$$" <<'EOF'
import random, socket, sys, yaml
cfg = yaml.safe_load(open(sys.argv[1]))
base = int(cfg['port_base'])
block = 2 + int(sys.argv[2])
def free(first):
    socks = []
    try:
        for p in range(first, first + block):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            socks.append(s)
            s.bind(('127.0.0.1', p))
        return True
    except OSError:
        return False
    finally:
        for s in socks:
            s.close()
rng = random.Random(int(sys.argv[3]))  # the ROS port: runs started together try different blocks
# Above the kernel's ephemeral range (ip_local_port_range, 32768-60999 here): a block inside it
# can be taken by another process's unbound socket between this check and the nodes' bind.
try:
    eph_hi = int(open('/proc/sys/net/ipv4/ip_local_port_range').read().split()[1])
except (OSError, ValueError, IndexError):
    eph_hi = 60999
lo = max(0, eph_hi + 1 - base)
slots = (65535 - block - base - lo) // 32
if slots <= 0:
    lo, slots = 0, (65535 - block - base) // 32
# A block free now can be taken by a run started at the same moment before either binds
# (seen in a sweep: two runs, one RSU port): each run reserves its slot with a file
# /tmp/coopdrive_ports/<first port> naming the run script's pid, created exclusively; a
# reservation whose pid is gone is stale. release_v2x_block removes it after the run.
import os
lock_dir = '/tmp/coopdrive_ports'
os.makedirs(lock_dir, exist_ok=True)
owner = int(sys.argv[4])
def reserve(first):
    path = os.path.join(lock_dir, str(first))
    for _ in range(2):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            os.write(fd, str(owner).encode())
            os.close(fd)
            return True
        except FileExistsError:
            try:
                pid = int(open(path).read().strip() or 0)
                os.kill(pid, 0)
                return False  # a live run holds it
            except (ValueError, ProcessLookupError, FileNotFoundError):
                try:
                    os.unlink(path)  # stale: its run is gone
                except FileNotFoundError:
                    pass
            except PermissionError:
                return False
    return False
for _ in range(200):
    offset = lo + rng.randrange(0, slots) * 32
    if free(base + offset) and reserve(base + offset):
        print(offset)
        sys.exit(0)
sys.exit('ros_run: no free block of %d UDP ports above %d' % (block, base))
EOF
) || return 1
  export V2X_PORT_OFFSET
}
trap 'stop_master; release_v2x_block' EXIT  # nothing of the run left behind: no master, no port reservation
pick_v2x_offset 1 || exit 1  # a one-AV run (record_glosa.sh, replay_glosa.sh); run_scenario.sh picks again for its N

# launch_into <out folder> <launch file | package launch-file> [roslaunch args...]:
# a fresh <out>, output_dir:=<out>, the log in <out>/roslaunch.log, its summary
# lines printed; returns roslaunch's exit code.
launch_into() {
  local out=$1; shift
  rm -rf "$out"; mkdir -p "$out"
  launch_in "$out" "$@"
}

# launch_in <out folder> <launch file> [roslaunch args...]: launch_into without
# clearing <out> first (for files prepared in it, e.g. the generated run.launch).
launch_in() {
  local out=$1; shift
  # The run's ROS files (logs, rospack cache) inside its own folder.
  export ROS_HOME="$out/ros_home" ROS_LOG_DIR="$out/ros_log"
  start_master "$out" || return 1
  roslaunch -p "$ROS_PORT" "$@" v2x_port_offset:="$V2X_PORT_OFFSET" output_dir:="$out" > "$out/roslaunch.log" 2>&1
  local rc=$?
  reap_run "$out/roslaunch.log"
  stop_master
  grep -E "sumo_bridge: |v2x_replay: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -5
  return $rc
}

# start_master <out folder>: this run's own roscore on ROS_PORT (master + rosout, its
# log in <out>/roscore.log, in its own process group). A run never joins a master it
# did not start: if ROS_PORT is taken (another run's master, or anything else), roscore
# refuses and so does the run.
MASTER_PID=""
start_master() {
  local out=$1
  setsid roscore -p "$ROS_PORT" > "$out/roscore.log" 2>&1 < /dev/null &
  MASTER_PID=$!
  local i
  for i in $(seq 1 200); do  # up to 20 s on a loaded machine
    if ! kill -0 "$MASTER_PID" 2>/dev/null; then
      echo "ros_run: cannot start this run's ROS master on port $ROS_PORT (taken by another master or process?): $(grep -v '^\s*$' "$out/roscore.log" | tail -2 | tr '\n' ' ')" >&2
      MASTER_PID=""
      return 1
    fi
    if /usr/bin/python3 -c "import rosgraph,sys; sys.exit(0 if rosgraph.Master('/ros_run').is_online() else 1)" 2>/dev/null \
       && grep -q "started core service \[/rosout\]" "$out/roscore.log"; then
      return 0
    fi
    sleep 0.1
  done
  echo "ros_run: this run's ROS master on port $ROS_PORT did not come up in 20 s (see $out/roscore.log)" >&2
  stop_master
  return 1
}

# release_v2x_block: removes this run's reservation of its UDP block (pick_v2x_offset).
release_v2x_block() {
  local f
  for f in /tmp/coopdrive_ports/*; do
    [ -f "$f" ] && [ "$(cat "$f" 2>/dev/null)" = "$$" ] && rm -f "$f"
  done
  return 0
}

# stop_master: ends the roscore start_master started (its whole process group).
stop_master() {
  [ -n "$MASTER_PID" ] || return 0
  kill -INT -- "-$MASTER_PID" 2>/dev/null
  local i
  for i in $(seq 1 50); do
    kill -0 "$MASTER_PID" 2>/dev/null || { MASTER_PID=""; return 0; }
    sleep 0.1
  done
  kill -9 -- "-$MASTER_PID" 2>/dev/null
  MASTER_PID=""
}

# reap_run <roslaunch.log>: ends what that roslaunch left behind. roslaunch can exit
# with nodes still running: a required node that dies while it is still starting
# others ("cannot add process ... after process monitor has been shut down") takes
# down only part of the run (seen with 20 AVs). The run's processes are the ones whose
# __log:= lies in its run id's log folder; the master and rosout only if this
# roslaunch started them ("auto-starting new master").
reap_run() {
  local log=$1 run_id own_master p cmd pids=""
  run_id=$(sed -n 's#^.*logging to .*/\([0-9a-f-]\{36\}\)/roslaunch-.*#\1#p' "$log" | head -1)
  [ -n "$run_id" ] || return 0
  own_master=$(grep -c "auto-starting new master" "$log")
  for p in /proc/[0-9]*; do
    cmd=$(tr '\0' ' ' 2>/dev/null < "$p/cmdline") || continue
    case "$cmd" in
      *"/$run_id/master.log"*|*"__name:=rosout "*"/$run_id/"*) [ "$own_master" -gt 0 ] && pids="$pids ${p#/proc/}" ;;
      *"__log:="*"/$run_id/"*) pids="$pids ${p#/proc/}" ;;
    esac
  done
  [ -n "$pids" ] || return 0
  echo "ros_run: roslaunch left$(echo $pids | wc -w | xargs printf ' %s') process(es) of run $run_id behind: ending them" >&2
  kill $pids 2>/dev/null
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    local alive=""
    for p in $pids; do [ -d "/proc/$p" ] && alive="$alive $p"; done
    [ -z "$alive" ] && return 0
    sleep 0.5
  done
  kill -9 $alive 2>/dev/null
  return 0
}

# kpi_ok <out folder>: 0 if its kpi.json says the run was ok and safe (scripts/verdict.py:
# prints the verdict, names the required node whose death ended a run).
kpi_ok() {
  /usr/bin/python3 "$here/scripts/verdict.py" "$1"
}
