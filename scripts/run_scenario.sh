#!/usr/bin/env bash
# make run SCENARIO=<folder>: runs a scenario headless to its end with the ROS
# stack of every AV of its scenario.yaml in one SUMO (out/<name>/run.launch,
# written by scripts/make_launch.py, with run.rviz) and writes out/<scenario
# name>/: kpi.json, fcd.xml, tls_states.xml, <av>_log.csv and plots (and, for a
# scenario.yaml with baseline: true, kpi.json's "baseline": SUMO's own driver on
# the same route, scripts/sumo_baseline.py). Exit code 0 only if the run is ok.
# RUN_DIR=<folder> writes there instead of out/<name>.
#   scripts/run_scenario.sh <scenario folder> [extra roslaunch args, e.g. gui:=true rviz:=true seed:=3]
set -uo pipefail
if [ $# -lt 1 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  sed -n '2,8p' "$0"; exit 2
fi
source "$(dirname "$0")/ros_run.sh"
folder=$(realpath -m "$1"); shift
if [ ! -f "$folder/scenario.yaml" ]; then echo "run_scenario: no scenario.yaml in $folder" >&2; exit 2; fi
name=$(/usr/bin/python3 -c "import sys,yaml; print(yaml.safe_load(open(sys.argv[1]))['name'])" "$folder/scenario.yaml") \
  || { echo "run_scenario: $folder/scenario.yaml has no readable 'name'" >&2; exit 2; }
# absolute: the nodes run in their own working directory. RUN_DIR names the exact
# folder (make sweep); else OUT_DIR (default out/) plus the scenario's name.
if [ -n "${RUN_DIR:-}" ]; then out=$(realpath -m "$RUN_DIR"); else out="$(realpath -m "${OUT_DIR:-$here/out}")/$name"; fi
n_avs=$(/usr/bin/python3 -c "import sys,yaml; print(len(yaml.safe_load(open(sys.argv[1])).get('avs') or []))" "$folder/scenario.yaml") \
  || { echo "run_scenario: $folder/scenario.yaml has no readable 'avs'" >&2; exit 2; }
pick_v2x_offset "$n_avs" || exit 1  # the run's UDP block: channel, RSU and one port per AV
rm -rf "$out"; mkdir -p "$out"
/usr/bin/python3 "$here/scripts/make_launch.py" "$folder" "$out/run.launch" --rviz-out "$out/run.rviz" >/dev/null || exit 2
launch_in "$out" "$out/run.launch" "$@"
rc=$?
if [ ! -f "$out/kpi.json" ]; then echo "run_scenario: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
# SUMO's own driver on the same route, depart and seed (scenario.yaml baseline: true): kpi.json's "baseline".
if /usr/bin/python3 -c "import sys,yaml; sys.exit(0 if yaml.safe_load(open(sys.argv[1])).get('baseline') else 1)" "$folder/scenario.yaml"; then
  seed=$(printf '%s\n' "$@" | sed -n 's/^seed:=//p' | tail -1)
  /usr/bin/python3 "$here/scripts/sumo_baseline.py" "$folder" --out "$out" ${seed:+--seed "$seed"} --merge-into "$out/kpi.json" || rc=1
fi
/usr/bin/python3 "$here/scripts/plot_run.py" "$out" || rc=1
/usr/bin/python3 "$here/scripts/plot_manoeuvre.py" "$out" || rc=1
/usr/bin/python3 "$here/scripts/plot_platoon.py" "$out" || rc=1
kpi_ok "$out" || rc=1
exit $rc
