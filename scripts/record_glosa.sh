#!/usr/bin/env bash
# make record BAG=<file>: records a GLOSA session on maps/griesheim_track (the RSU
# emulator sends AGLOSA) into <file>, and its plot <file without .bag>.png.
#   scripts/record_glosa.sh <bag> [extra roslaunch args, e.g. scenario:=/abs/folder]
set -uo pipefail
if [ $# -lt 1 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then sed -n '2,4p' "$0"; exit 2; fi
here=$(cd "$(dirname "$0")/.." && pwd)
bag=$(realpath -m "$1"); shift
mkdir -p "$(dirname "$bag")"
out="${OUT_DIR:-$here/out}/record_glosa"
rm -rf "$out"; mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "$here/install/setup.bash"; set -u
port=${ROS_PORT:-11311}
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" "$here/launch/record_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" \
  output_dir:="$out" "$@" > "$out/roslaunch.log" 2>&1
rc=$?
grep -E "sumo_bridge: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -3
if [ ! -f "$bag" ]; then echo "record_glosa: no bag written (see $out/roslaunch.log)" >&2; exit 1; fi
/usr/bin/python3 "$here/scripts/plot_glosa.py" "$bag" || rc=1
exit $rc
