# Sourced by run_scenario.sh, record_glosa.sh and replay_glosa.sh: the ROS
# environment of the built workspace, and one roslaunch into an output folder.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "$here/install/setup.bash"; set -u
# Each run its own ROS master port and V2X UDP ports unless told (ROS_PORT,
# V2X_PORT_OFFSET): two runs at once on one machine must not meet.
if [ -z "${ROS_PORT:-}" ]; then
  ROS_PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
fi
V2X_PORT_OFFSET=${V2X_PORT_OFFSET:-$(( (ROS_PORT % 1000) * 10 ))}
export ROS_PORT V2X_PORT_OFFSET
export ROS_MASTER_URI=http://localhost:$ROS_PORT

# launch_into <out folder> <launch file | package launch-file> [roslaunch args...]:
# a fresh <out>, output_dir:=<out>, the log in <out>/roslaunch.log, its summary
# lines printed; returns roslaunch's exit code.
launch_into() {
  local out=$1; shift
  rm -rf "$out"; mkdir -p "$out"
  roslaunch -p "$ROS_PORT" "$@" v2x_port_offset:="$V2X_PORT_OFFSET" output_dir:="$out" > "$out/roslaunch.log" 2>&1
  local rc=$?
  grep -E "sumo_bridge: |v2x_replay: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -5
  return $rc
}

# kpi_ok <out folder>: 0 if its kpi.json says the run was ok.
kpi_ok() {
  /usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['ok'] else 1)" "$1/kpi.json"
}
