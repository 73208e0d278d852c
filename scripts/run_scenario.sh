#!/usr/bin/env bash
# make run SCENARIO=<folder>: runs a scenario headless to its end with the ROS
# stack and writes out/<scenario name>/: kpi.json, fcd.xml, tls_states.xml,
# <av>_log.csv and plots. Exit code 0 only if the run is ok.
#   scripts/run_scenario.sh <scenario folder> [extra roslaunch args, e.g. gui:=true]
set -uo pipefail
if [ $# -lt 1 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  sed -n '2,6p' "$0"; exit 2
fi
here=$(cd "$(dirname "$0")/.." && pwd)
folder=$(realpath -m "$1"); shift
if [ ! -f "$folder/scenario.yaml" ]; then echo "run_scenario: no scenario.yaml in $folder" >&2; exit 2; fi
name=$(/usr/bin/python3 -c "import sys,yaml; print(yaml.safe_load(open(sys.argv[1]))['name'])" "$folder/scenario.yaml") \
  || { echo "run_scenario: $folder/scenario.yaml has no readable 'name'" >&2; exit 2; }
out="${OUT_DIR:-$here/out}/$name"
rm -rf "$out"; mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
set +u; source "$here/install/setup.bash"; set -u
port=${ROS_PORT:-11311}
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" coopdrive drive.launch scenario:="$folder" output_dir:="$out" "$@" > "$out/roslaunch.log" 2>&1
rc=$?
grep -E "sumo_bridge: |FATAL|ERROR" "$out/roslaunch.log" | sed 's/\x1b\[[0-9;]*m//g' | tail -5
if [ ! -f "$out/kpi.json" ]; then echo "run_scenario: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
/usr/bin/python3 "$here/scripts/plot_run.py" "$out" || rc=1
# Runs with AGLOSA advice also get the fig. 13 / 24 plot: <av>_glosa.png.
for log in "$out"/*_log.csv; do
  [ -f "$log" ] || continue
  av=$(basename "$log" _log.csv)
  if /usr/bin/python3 -c "import csv,sys; sys.exit(0 if any(float(r['aglosa_speed'])>0 for r in csv.DictReader(open(sys.argv[1]))) else 1)" "$log"; then
    /usr/bin/python3 "$here/scripts/plot_glosa.py" "$out" --av "$av" || rc=1
  fi
done
/usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['ok'] else 1)" "$out/kpi.json" || rc=1
exit $rc
