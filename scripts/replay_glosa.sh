#!/usr/bin/env bash
# make replay [BAG=<file>]: drives maps/griesheim_track from a recorded GLOSA bag
# (record_glosa.launch) with no RSU, and writes out/replay_glosa/: kpi.json, logs,
# av1.png, av1_glosa.png (the replayed drive) and <bag name>.png (the recording).
#   scripts/replay_glosa.sh [bag] [extra roslaunch args]
set -uo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then sed -n '2,5p' "$0"; exit 2; fi
here=$(cd "$(dirname "$0")/.." && pwd)
bag=$(realpath -m "${1:-$here/test/data/glosa_griesheim.bag}"); shift || true
if [ ! -f "$bag" ]; then echo "replay_glosa: no bag '$bag'" >&2; exit 2; fi
out="${OUT_DIR:-$here/out}/replay_glosa"
rm -rf "$out"; mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "$here/install/setup.bash"; set -u
port=${ROS_PORT:-11311}
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" "$here/launch/replay_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" \
  output_dir:="$out" "$@" > "$out/roslaunch.log" 2>&1
rc=$?
grep -E "sumo_bridge: |v2x_replay: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -5
if [ ! -f "$out/kpi.json" ]; then echo "replay_glosa: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
/usr/bin/python3 "$here/scripts/plot_run.py" "$out" || rc=1
/usr/bin/python3 "$here/scripts/plot_glosa.py" "$out" || rc=1
/usr/bin/python3 "$here/scripts/plot_glosa.py" "$bag" -o "$out/$(basename "$bag" .bag).png" || rc=1
/usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['ok'] else 1)" "$out/kpi.json" || rc=1
exit $rc
