#!/usr/bin/env bash
# make sweep SWEEP=config/sweeps/<name>.yaml: scenarios x seeds x variants as Ray
# tasks (scripts/sweep.py, run with the .venv/sweep Python: PyPI ray; set up by
# scripts/install_deps.sh --sweep when missing). Local Ray by default; the Ray
# cluster at RAY_ADDRESS when set. Results in out/sweeps/<name>/.
#   scripts/sweep.sh <sweep.yaml> [--workers N] [--out DIR] [--only SCENARIO] [--seeds 1-5] [--check] ...
#   scripts/sweep.sh --help
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${SWEEP_VENV:-$root/.venv/sweep}
if [ $# -lt 1 ]; then sed -n '2,7p' "$0"; exit 2; fi
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import ray, yaml, tqdm" 2>/dev/null; then
  if [ -n "${SWEEP_VENV:-}" ]; then echo "sweep: SWEEP_VENV=$venv has no ray / yaml / tqdm" >&2; exit 1; fi
  "$root/scripts/install_deps.sh" --sweep
fi
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export RAY_USAGE_STATS_ENABLED=${RAY_USAGE_STATS_ENABLED:-0}  # no usage reports to Anyscale
exec "$venv/bin/python" "$root/scripts/sweep.py" "$@"
