#!/bin/bash
# Prints the SUMO_HOME of the current SUMO that scripts/install_deps.sh puts into
# .venv/sumo (PyPI eclipse-sumo), for: SUMO_HOME=$(scripts/sumo_current.sh) make run ...
# Exit 1 (and a message) when it is not installed. docs/running.md "Which SUMO".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
for d in "$root"/.venv/sumo/lib/python3*/site-packages/sumo; do
  if [ -x "$d/bin/sumo" ]; then echo "$d"; exit 0; fi
done
echo "sumo_current: no current SUMO in $root/.venv/sumo (scripts/install_deps.sh --sumo installs it)" >&2
exit 1
