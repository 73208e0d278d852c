# Sourced by run_scenario.sh, record_glosa.sh and replay_glosa.sh: the ROS
# environment of the built workspace, and one roslaunch into an output folder.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "$here/install/setup.bash"; set -u
export ROS_MASTER_URI=http://localhost:${ROS_PORT:-11311}

# launch_into <out folder> <launch file | package launch-file> [roslaunch args...]:
# a fresh <out>, output_dir:=<out>, the log in <out>/roslaunch.log, its summary
# lines printed; returns roslaunch's exit code.
launch_into() {
  local out=$1; shift
  rm -rf "$out"; mkdir -p "$out"
  roslaunch -p "${ROS_PORT:-11311}" "$@" output_dir:="$out" > "$out/roslaunch.log" 2>&1
  local rc=$?
  grep -E "sumo_bridge: |v2x_replay: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -5
  return $rc
}

# kpi_ok <out folder>: 0 if its kpi.json says the run was ok.
kpi_ok() {
  /usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['ok'] else 1)" "$1/kpi.json"
}
