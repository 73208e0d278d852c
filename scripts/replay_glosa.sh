#!/usr/bin/env bash
# make replay [BAG=<file>]: drives maps/griesheim_track from a recorded GLOSA bag
# (record_glosa.launch) with no RSU, and writes out/replay_glosa/: kpi.json, logs,
# av1.png, av1_glosa.png (the replayed drive) and <bag name>.png (the recording).
#   scripts/replay_glosa.sh [bag] [extra roslaunch args]
set -uo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then sed -n '2,5p' "$0"; exit 2; fi
source "$(dirname "$0")/ros_run.sh"
bag=$(realpath -m "${1:-$here/test/data/glosa_griesheim.bag}"); shift || true
if [ ! -f "$bag" ]; then echo "replay_glosa: no bag '$bag'" >&2; exit 2; fi
out="$(realpath -m "${OUT_DIR:-$here/out}")/replay_glosa"
launch_into "$out" "$here/launch/replay_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" "$@"
rc=$?
if [ ! -f "$out/kpi.json" ]; then echo "replay_glosa: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
/usr/bin/python3 "$here/scripts/plot_run.py" "$out" || rc=1
/usr/bin/python3 "$here/scripts/plot_glosa.py" "$bag" -o "$out/$(basename "$bag" .bag).png" || rc=1
kpi_ok "$out" || rc=1
exit $rc
