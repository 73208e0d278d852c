#!/usr/bin/env bash
# coopdrive run <folder> (make run SCENARIO=<folder>): runs a scenario headless to its end with the ROS
# stack of every AV of its scenario.yaml in one SUMO (out/<name>/run.launch,
# written by coopdrive_tools.launch, with run.rviz) and writes out/<scenario
# name>/: kpi.json, fcd.xml, tls_states.xml, <av>_log.csv and plots (and, for a
# scenario.yaml with baseline: true, kpi.json's "baseline": SUMO's own driver on
# the same route, coopdrive_tools.sumo.baseline). Exit code 0 only if the run is ok.
# Bad input (scenario folder, network, demand, config) ends it before or at start with
# one message "run_scenario: <file>: <key or line>: ..." on stderr and no kpi.json:
# exit code 2 before the launch, 1 at start. RUN_DIR=<folder> writes there instead of out/<name>;
# out/<name> that holds the run of another scenario folder of the same name is refused (exit 2).
#   scripts/run_scenario.sh <scenario folder> [extra roslaunch args, e.g. gui:=true rviz:=true seed:=3]
set -uo pipefail
if [ $# -lt 1 ]; then sed -n '2,12p' "$0" >&2; exit 2; fi
if [ "$1" = "--help" ] || [ "$1" = "-h" ]; then sed -n '2,12p' "$0"; exit 0; fi
source "$(dirname "$0")/ros_run.sh"
folder=$(realpath -m "$1"); shift
if [ ! -f "$folder/scenario.yaml" ]; then echo "run_scenario: no scenario.yaml in $folder" >&2; exit 2; fi
# absolute: the nodes run in their own working directory. RUN_DIR names the exact
# folder (make sweep); else OUT_DIR (default out/) plus the scenario's name. A run
# that fails leaves no kpi.json of an earlier run there.
if [ -n "${RUN_DIR:-}" ]; then out=$(realpath -m "$RUN_DIR"); rm -rf "$out"; fi
# Bad input fails here or at start with one message naming the file and the key or
# line (coopdrive_tools.check): scenario.yaml's YAML, its name and AV count here;
# the nodes check the rest at start (the scenario against its network, the config).
info=$("$PY" -m coopdrive_tools.check --prog run_scenario "$folder") || exit 2
IFS=$'\t' read -r name n_avs sumo_config baseline <<< "$info"
if [ -z "${RUN_DIR:-}" ]; then
  out="$(realpath -m "${OUT_DIR:-$here/out}")/$name"
  # out/<name> is this scenario's: two folders with the same name: would overwrite each
  # other's runs. A folder that holds another scenario's run (out/<name>/.scenario) is refused.
  if [ -f "$out/.scenario" ] && [ "$(cat "$out/.scenario")" != "$folder" ]; then
    echo "run_scenario: $out holds a run of $(cat "$out/.scenario"), which has the same name: '$name';" \
         "rename one of them in its scenario.yaml, or give this run its own folder with RUN_DIR=<folder>" >&2
    exit 2
  fi
fi
# The run's UDP block: channel, RSU and one port per AV (port_base of config_dir:='s v2x.yaml when given).
config_dir=$(printf '%s\n' "$@" | sed -n 's/^config_dir:=//p' | tail -1)
pick_v2x_offset "$n_avs" "$config_dir" || exit 1
rm -rf "$out"; mkdir -p "$out"
printf '%s\n' "$folder" > "$out/.scenario"  # whose run this is (the check above)
# The user's name:=value args go to make_launch.py too: a misspelt one (sead:=3) is refused
# there (coopdrive_tools.launch), naming the args there are, instead of roslaunch ignoring it.
err=$("$PY" -m coopdrive_tools.launch "$folder" "$out/run.launch" --rviz-out "$out/run.rviz" "$@" 2>&1 >/dev/null) \
  || { echo "run_scenario: ${err#make_launch: }" >&2; exit 2; }
summary=$(launch_in "$out" "$out/run.launch" "$@")
rc=$?
# A run that never reached its first step failed at start: its first fatal error is
# the one message (roslaunch's, a node's, SUMO's own text), and a kpi.json the bridge
# wrote on its way down is no result.
if ! "$PY" -m coopdrive_tools.check --started "$out/roslaunch.log"; then
  rm -f "$out/kpi.json"
  [ -f "$out/roslaunch.log" ] || exit 1  # no launch (ros_run.sh said why: e.g. its master did not start)
  echo "run_scenario: $("$PY" -m coopdrive_tools.check --launch-log "$out/roslaunch.log" \
                          --sumo-config "$sumo_config")" >&2
  echo "  (the run's log: $out/roslaunch.log)" >&2
  exit 1
fi
[ -n "$summary" ] && printf '%s\n' "$summary"
if [ ! -f "$out/kpi.json" ]; then echo "run_scenario: no kpi.json (see $out/roslaunch.log)" >&2; exit 1; fi
# SUMO's own driver on the same route, depart and seed (scenario.yaml baseline: true): kpi.json's "baseline".
if [ "$baseline" = baseline ]; then
  seed=$(printf '%s\n' "$@" | sed -n 's/^seed:=//p' | tail -1)
  "$PY" -m coopdrive_tools.sumo.baseline "$folder" --out "$out" ${seed:+--seed "$seed"} --merge-into "$out/kpi.json" || rc=1
fi
"$PY" -m coopdrive_tools.plots.run "$out" || rc=1
"$PY" -m coopdrive_tools.plots.manoeuvre "$out" || rc=1
"$PY" -m coopdrive_tools.plots.platoon "$out" || rc=1
kpi_ok "$out" || rc=1
exit $rc
