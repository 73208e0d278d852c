#!/usr/bin/env bash
# make record BAG=<file>: records a GLOSA session on maps/griesheim_track (the RSU
# emulator sends AGLOSA) into <file>, and its plot <file without .bag>.png.
#   scripts/record_glosa.sh <bag> [extra roslaunch args, e.g. scenario:=/abs/folder]
set -uo pipefail
if [ $# -lt 1 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then sed -n '2,4p' "$0"; exit 2; fi
source "$(dirname "$0")/ros_run.sh"
bag=$(realpath -m "$1"); shift
mkdir -p "$(dirname "$bag")"
out="$(realpath -m "${OUT_DIR:-$here/out}")/record_glosa"
launch_into "$out" "$here/launch/record_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" "$@"
rc=$?
if [ ! -f "$bag" ]; then echo "record_glosa: no bag written (see $out/roslaunch.log)" >&2; exit 1; fi
/usr/bin/python3 "$here/scripts/plot_glosa.py" "$bag" || rc=1
exit $rc
