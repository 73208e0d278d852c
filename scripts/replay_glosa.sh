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
rm -rf "$out"  # a bag that fails leaves no kpi.json of an earlier replay
# The bag up front (coopdrive_tools.check --bag): readable to its end (not
# truncated), the datagram topic (topic:= or av:= as given) and the recorded drive.
av=$(printf '%s\n' "$@" | sed -n 's/^av:=//p' | tail -1)
topic=$(printf '%s\n' "$@" | sed -n 's/^topic:=//p' | tail -1)
"$PY" -m coopdrive_tools.check --prog replay_glosa --bag "$bag" --av "${av:-av1}" ${topic:+--topic "$topic"} || exit 2
summary=$(launch_into "$out" "$here/launch/replay_glosa.launch" bag:="$bag" scenario:="$here/maps/griesheim_track" "$@")
rc=$?
# Failed at start (never reached the first step): the first fatal error is the one
# message, and the bridge's kpi.json of it is no result.
if ! "$PY" -m coopdrive_tools.check --started "$out/roslaunch.log"; then
  rm -f "$out/kpi.json"
  [ -f "$out/roslaunch.log" ] || exit 1  # no launch (ros_run.sh said why: e.g. its master did not start)
  echo "replay_glosa: $("$PY" -m coopdrive_tools.check --launch-log "$out/roslaunch.log")" >&2
  echo "  (the run's log: $out/roslaunch.log)" >&2
  exit 1
fi
[ -n "$summary" ] && printf '%s\n' "$summary"
if [ ! -f "$out/kpi.json" ]; then echo "replay_glosa: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
"$PY" -m coopdrive_tools.plots.run "$out" || rc=1
"$PY" -m coopdrive_tools.plots.glosa "$bag" --av "${av:-av1}" -o "$out/$(basename "$bag" .bag).png" || rc=1
kpi_ok "$out" || rc=1
exit $rc
