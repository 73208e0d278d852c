# Sourced by run_scenario.sh, record_glosa.sh and replay_glosa.sh: the ROS
# environment of the built workspace, and one roslaunch into an output folder.
# COOPDRIVE_SETUP names another setup.bash (e.g. build/coopdrive/devel/setup.bash
# to run the devel space without an install).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# The tools' Python (coopdrive_tools, scripts/install_deps.sh): the steps of a run are its modules.
PY=${COOPDRIVE_PYTHON:-$here/.venv/tools/bin/python}
if ! "$PY" -c "import coopdrive_tools" 2>/dev/null; then
  echo "ros_run: $PY cannot import coopdrive_tools (scripts/install_deps.sh --tools sets up .venv/tools)" >&2
  exit 1
fi
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "${COOPDRIVE_SETUP:-$here/install/setup.bash}"; set -u
# Each run its own ROS master port and V2X UDP port block unless told (ROS_PORT,
# V2X_PORT_OFFSET): two runs at once on one machine must not meet. The run starts
# its own master (start_master) and never joins one it did not start.
# Both from coopdrive_tools.ports (above the kernel's ephemeral range; the block reserved by
# a /tmp/coopdrive_ports/<first port> file naming this script's pid until release_v2x_block).
if [ -z "${ROS_PORT:-}" ]; then
  ROS_PORT=$("$PY" -m coopdrive_tools.ports ros) || exit 1
fi
export ROS_PORT
export ROS_MASTER_URI=http://localhost:$ROS_PORT
user_v2x_offset=${V2X_PORT_OFFSET:-}

# release_v2x_block: removes this run's reservation of its UDP block (pick_v2x_offset).
release_v2x_block() {
  "$PY" -m coopdrive_tools.ports release "$$" 2>/dev/null
  return 0
}

# pick_v2x_offset <number of AVs> [config dir]: V2X_PORT_OFFSET such that the run's whole UDP
# block is free and reserved for this run: <config dir, default config/>/v2x.yaml's port_base
# + offset + 0 (v2x_channel), + 1 (RSU), + 2 + i (AV i of the scenario), i < N. An offset
# given by the caller (V2X_PORT_OFFSET in the environment) is kept as it is.
pick_v2x_offset() {
  if [ -n "$user_v2x_offset" ]; then V2X_PORT_OFFSET=$user_v2x_offset; export V2X_PORT_OFFSET; return 0; fi
  release_v2x_block  # a block picked before, for fewer AVs
  # seeded by the ROS port: runs started together try different blocks
  V2X_PORT_OFFSET=$("$PY" -m coopdrive_tools.ports v2x "$1" "${2:-$here/config}/v2x.yaml" "$$" "$ROS_PORT") || return 1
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
  stop_master
  reap_run  # after the master: what is still there was left behind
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
    if "$PY" -c "import rosgraph,sys; sys.exit(0 if rosgraph.Master('/ros_run').is_online() else 1)" 2>/dev/null \
       && grep -q "started core service \[/rosout\]" "$out/roscore.log"; then
      return 0
    fi
    sleep 0.1
  done
  echo "ros_run: this run's ROS master on port $ROS_PORT did not come up in 20 s (see $out/roscore.log)" >&2
  stop_master
  return 1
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

# reap_run: ends what this run's roslaunch left behind (coopdrive_tools.procs: every process naming
# the run's own ROS_LOG_DIR, i.e. its nodes' __log:= files). roslaunch can exit with nodes still
# running: a required node that dies while it is still starting others ("cannot add process
# ... after process monitor has been shut down") leaves the one started in that moment waiting
# for a master that is gone (seen with 20 AVs).
reap_run() {
  local n
  n=$("$PY" -m coopdrive_tools.procs "$ROS_LOG_DIR" 2>/dev/null)
  [ "${n:-0}" -gt 0 ] 2>/dev/null && echo "ros_run: roslaunch left $n process(es) of this run behind: ended them" >&2
  return 0
}

# kpi_ok <out folder>: 0 if its kpi.json says the run was ok and safe (coopdrive_tools.verdict:
# prints the verdict, names the required node whose death ended a run).
kpi_ok() {
  "$PY" -m coopdrive_tools.verdict "$1"
}
