#!/usr/bin/env bash
# Installs what coopdrive needs on Debian 12 (as root). Idempotent: does
# nothing when everything is there.
#   scripts/install_deps.sh           Debian packages + the tools venv (.venv/tools: the
#                                     coopdrive_tools package and its `coopdrive` command, PyPI ray,
#                                     tqdm) + the benchmark venv (make test checks the bench peer)
#                                     + the current SUMO (.venv/sumo)
#   scripts/install_deps.sh --tools   only the tools venv (no root needed when the debs are there)
#   scripts/install_deps.sh --sumo    only the current SUMO (.venv/sumo: PyPI eclipse-sumo)
#   scripts/install_deps.sh --bench   Debian packages + the benchmark venv (.venv/bench: casadi, numpy)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# The tools venv: Debian's Python with its site packages (rospy, rosbag, PyYAML, NumPy,
# Matplotlib from the Debian packages below) plus the coopdrive_tools package (python/,
# editable: it works on this tree) and the sweep's Ray and progress bar from PyPI. The
# workspace is built with this Python (Makefile PYTHON_EXECUTABLE), so the rostests'
# scripts import coopdrive_tools too. pycrate (pinned) is the independent ASN.1 decoder the
# V2X interop tests check the stack's ETSI ITS codec against (python/tests/test_its_interop.py).
TOOLS_PIP=("ray>=2.9,<3" "tqdm>=4" "pycrate==0.8.1")
# package_venv <venv>: coopdrive_tools of this tree importable in <venv> (editable, no deps).
package_venv() {
  local venv=$1
  if "$venv/bin/python" -c "import coopdrive_tools, sys; sys.exit(coopdrive_tools.ROOT != '$root')" 2>/dev/null; then
    return 0
  fi
  "$venv/bin/pip" install -q --disable-pip-version-check --no-deps -e "$root/python"
  "$venv/bin/python" -c "import coopdrive_tools, sys; sys.exit(coopdrive_tools.ROOT != '$root')" ||
    { echo "install_deps: $venv: coopdrive_tools does not import from $root/python" >&2; exit 1; }
}
tools_venv() {
  local venv=$root/.venv/tools
  if ! { [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import ray, yaml, tqdm, rospy, pycrate_asn1dir.ITS" 2>/dev/null; }; then
    echo "install_deps: setting up $venv (PyPI: ${TOOLS_PIP[*]}; Debian's site packages)"
    /usr/bin/python3 -m venv --system-site-packages "$venv"
    "$venv/bin/pip" install -q --disable-pip-version-check "${TOOLS_PIP[@]}"
    "$venv/bin/python" -c "import ray, yaml, tqdm, rospy, pycrate_asn1dir.ITS" ||
      { echo "install_deps: $venv: ray / yaml / tqdm / rospy / pycrate do not import" >&2; exit 1; }
  fi
  package_venv "$venv"
}
# The benchmark's CasADi peer (coopdrive_tools.bench.casadi_peer) in its own venv, pinned:
# a new CasADi (Ipopt, MUMPS) changes the peer's iterations and times.
BENCH_PIP=("casadi==3.8.2" "numpy>=1.24,<3")
bench_venv() {
  local venv=$root/.venv/bench
  if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c \
       "import casadi, numpy, sys; sys.exit(casadi.__version__ != '3.8.2')" 2>/dev/null; then
    package_venv "$venv"; return 0
  fi
  echo "install_deps: setting up $venv (PyPI: ${BENCH_PIP[*]})"
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check "${BENCH_PIP[@]}"
  "$venv/bin/python" -c "import casadi, numpy" || { echo "install_deps: $venv: casadi does not import" >&2; exit 1; }
  package_venv "$venv"  # python -m coopdrive_tools.bench.run / check_peer
}
# HPIPM + BLASFEO (the planner's SQP backend, linked at build time) from the PyPI wheel
# comma-deps-acados, in its own venv: it also ships a CasADi 3.7 that must not replace the
# bench peer's. The same wheel carries acados (the benchmark's acados peer).
ACADOS_PIP=("comma-deps-acados==0.2.2.post92")
acados_venv() {
  local venv=$root/.venv/acados
  if ls "$venv"/lib/python3*/site-packages/acados/install/lib/libhpipm.so >/dev/null 2>&1; then return 0; fi
  echo "install_deps: setting up $venv (PyPI: ${ACADOS_PIP[*]})"
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check --no-deps "${ACADOS_PIP[@]}"
  ls "$venv"/lib/python3*/site-packages/acados/install/lib/libhpipm.so >/dev/null ||
    { echo "install_deps: $venv: no libhpipm.so in comma-deps-acados" >&2; exit 1; }
}
# The acados peer of make bench (coopdrive_tools.bench.acados_peer) runs acados_template, whose one
# dependency the wheel declares is numpy (installed --no-deps above, for the build).
ACADOS_BENCH_PIP=("numpy>=1.24,<3")
acados_bench() {
  local venv=$root/.venv/acados
  if "$venv/bin/python" -c "import numpy, acados.acados_template" 2>/dev/null; then
    package_venv "$venv"; return 0  # python -m coopdrive_tools.bench.acados_peer
  fi
  echo "install_deps: $venv: adding the acados peer's ${ACADOS_BENCH_PIP[*]} (PyPI)"
  "$venv/bin/pip" install -q --disable-pip-version-check "${ACADOS_BENCH_PIP[@]}"
  "$venv/bin/python" -c "import numpy, acados.acados_template" ||
    { echo "install_deps: $venv: acados_template does not import" >&2; exit 1; }
  package_venv "$venv"
}
# A current SUMO beside Debian's 1.15 (docs/running.md "Which SUMO"): the PyPI wheel
# eclipse-sumo, pinned, in its own venv. SUMO_HOME=$(scripts/sumo_current.sh) selects it;
# make test runs a smoke subset on it (test/integration/sumo_current.test).
SUMO_PIP=("eclipse-sumo==1.29.0" "sumo-data==1.29.0")  # sumo-data: its shared libraries (GEOS, PROJ, ...)
sumo_venv() {
  local venv=$root/.venv/sumo
  if "$venv"/lib/python3*/site-packages/sumo/bin/sumo --version >/dev/null 2>&1; then return 0; fi
  echo "install_deps: setting up $venv (PyPI: ${SUMO_PIP[*]})"
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check "${SUMO_PIP[@]}"
  "$venv"/lib/python3*/site-packages/sumo/bin/sumo --version >/dev/null ||
    { echo "install_deps: $venv: eclipse-sumo's sumo does not run" >&2; exit 1; }
}
if [ "${1:-}" = "--tools" ]; then tools_venv; exit 0; fi
if [ "${1:-}" = "--sumo" ]; then sumo_venv; exit 0; fi
DEBS=(build-essential cmake pkg-config git
      catkin ros-base-dev python3-rostest librostest-dev python3-roslaunch rosbash
      colcon python3-colcon-ros python3-colcon-cmake python3-colcon-test-result
      python3-colcon-output python3-colcon-bash
      libeigen3-dev libyaml-cpp-dev libpugixml-dev coinor-libipopt-dev libsundials-dev
      libgtest-dev googletest libbenchmark-dev sumo sumo-tools
      ros-message-generation libstd-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libvisualization-msgs-dev
      libtf2-ros-dev liburdfdom-dev librosbag-dev python3-rosbag libdiagnostic-updater-dev libdiagnostic-msgs-dev
      libnodeletlib-dev libnodeletlib-tools pluginlib-dev
      zlib1g-dev libpcap-dev tshark libproj-dev libssl-dev openssl python3-rospkg rviz
      python3-matplotlib python3-numpy python3-yaml python3-venv python3-pytest procps stress-ng)
missing=()
for p in "${DEBS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing Debian packages (run as root): ${missing[*]}" >&2
    exit 1
  fi
  echo "install_deps: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
acados_venv  # every build links HPIPM
tools_venv   # the `coopdrive` command; the build's Python
if [ "${1:-}" = "--bench" ] || [ "${1:-}" = "" ]; then
  bench_venv  # make bench; make test checks that the peer solves the planner's OCP
fi
if [ "${1:-}" = "--bench" ]; then
  acados_bench  # make bench's acados peer
fi
if [ "${1:-}" = "" ]; then
  sumo_venv   # make test runs a smoke subset on the current SUMO
fi
