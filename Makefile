# coopdrive: the two commands a new user needs are `make demo` and `make test`.
# Both install their Debian packages first (as root), then build with colcon.
SHELL := /bin/bash
.DEFAULT_GOAL := help
# The workspace's Python is the tools venv (.venv/tools: Debian's Python and site packages plus
# coopdrive_tools), so the rostests' scripts import the package.
PY := $(CURDIR)/.venv/tools/bin/python
COOPDRIVE := $(CURDIR)/.venv/tools/bin/coopdrive
BUILD_ARGS := --base-paths . --cmake-args -DPYTHON_EXECUTABLE=$(PY) -DCMAKE_BUILD_TYPE=Release
BIN := build/coopdrive/devel/lib/coopdrive
export SUMO_HOME ?= /usr/share/sumo

.PHONY: help deps build demo test bench run replay record planner-demo fuzz sweep clean

help:
	@echo "make demo   - install deps, build, drive maps/curvy_road in SUMO (headless): out/curvy_road/ (kpi.json, plots)"
	@echo "make run SCENARIO=<folder> - the same for any scenario folder"
	@echo "make replay [BAG=<file>] - drive the Griesheim track from a recorded GLOSA bag (default: the shipped one), no RSU"
	@echo "make record BAG=<file> - record a GLOSA session on the Griesheim track into a bag"
	@echo "make planner-demo - the ROS-free planner demo on the shipped roads: out/demo/"
	@echo "make test   - install deps, build, run every test (gtest via colcon/ctest), print the counts"
	@echo "make bench  - planner benchmark against a CasADi + Ipopt peer, writes out/bench/results.json"
	@echo "make fuzz   - the V2X decoder fuzz (ASan + UBSan) with FUZZ_RUNS mutated datagrams (default 1000000)"
	@echo "make sweep SWEEP=config/sweeps/<name>.yaml [SWEEP_ARGS="--workers 2 --seeds 1-5"] - scenarios x seeds x variants as Ray tasks: out/sweeps/<name>/ (summary.csv, summary.json, plots)"
	@echo "make build  - build only"

deps:
	@scripts/install_deps.sh

build: deps
	@source /usr/share/catkin/setup.sh 2>/dev/null || true; colcon build $(BUILD_ARGS) --event-handlers console_cohesion-

SCENARIO ?= maps/curvy_road
run: build
	@$(COOPDRIVE) run $(SCENARIO)

BAG ?= test/data/glosa_griesheim.bag
replay: build
	@$(COOPDRIVE) replay $(BAG)

record: build
	@[ "$(origin BAG)" = "command line" ] || { echo "make record BAG=<file.bag>: name the bag to write"; exit 2; }
	@$(COOPDRIVE) record $(BAG) $(if $(PCAP),pcap:=true)

demo: build
	@$(COOPDRIVE) run maps/curvy_road

planner-demo: build
	@mkdir -p out/demo
	@rc=0; for road in curve_r50 s_curve; do \
	  $(BIN)/planner_demo --config config/planner.yaml --urdf urdf/vehicle.urdf --road maps/demo_roads/$$road.yaml --out out/demo || rc=1; \
	done; \
	$(COOPDRIVE) plot demo --dir out/demo --roads curve_r50 s_curve || rc=1; \
	exit $$rc

test: build
	@colcon test $(BUILD_ARGS) --event-handlers console_cohesion- >/dev/null; \
	colcon test-result --verbose --test-result-base build/coopdrive/test_results; \
	rc=$$?; \
	$(COOPDRIVE) test-summary build/coopdrive/test_results || rc=1; \
	exit $$rc

FUZZ_RUNS ?= 1000000
fuzz: build
	@cmake --build build/coopdrive --target test_codec_fuzz -- -j2 >/dev/null
	@COOPDRIVE_FUZZ_RUNS=$(FUZZ_RUNS) $(BIN)/test_codec_fuzz

SWEEP ?= config/sweeps/smoke.yaml
SWEEP_ARGS ?=
sweep: build
	@$(COOPDRIVE) sweep $(SWEEP) $(SWEEP_ARGS)

bench: build
	@scripts/install_deps.sh --bench
	@mkdir -p out/bench
	@$(COOPDRIVE) bench planner --bin $(BIN)/planner_bench --config config/planner.yaml \
	  --roads maps/demo_roads --out out/bench

clean:
	rm -rf build install log out
