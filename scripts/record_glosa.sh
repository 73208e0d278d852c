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
summary=$(launch_into "$out" "$here/launch/record_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" "$@")
rc=$?
# Failed at start (never reached the first step): the first fatal error is the one message.
if ! "$PY" -m coopdrive_tools.check --started "$out/roslaunch.log"; then
  rm -f "$out/kpi.json"
  [ -f "$out/roslaunch.log" ] || exit 1  # no launch (ros_run.sh said why: e.g. its master did not start)
  echo "record_glosa: $("$PY" -m coopdrive_tools.check --launch-log "$out/roslaunch.log")" >&2
  echo "  (the run's log: $out/roslaunch.log)" >&2
  exit 1
fi
[ -n "$summary" ] && printf '%s\n' "$summary"
if [ ! -f "$bag" ]; then echo "record_glosa: no bag written (see $out/roslaunch.log)" >&2; exit 1; fi
"$PY" -m coopdrive_tools.plots.glosa "$bag" || rc=1
exit $rc
