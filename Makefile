# The two commands: `make demo` and `make test`. Both run the (idempotent) set-up first.
SHELL := /bin/bash
ENV := source scripts/env.sh
# tests talk over DDS on this host only, in a domain of their own
TEST_ENV := export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_DOMAIN_ID=$${ROS_DOMAIN_ID:-77}
# -rs lists every skipped test with its reason (conftest.py fails the run on an unexpected skip);
# --durations names the slowest tests, to keep the suite short
PYTEST := python -m pytest -q -rs --durations=25

.PHONY: setup setup-train demo test test-train test-core docs bench lock clean help

help:  ## show the targets
	@grep -E '^[a-z-]+:.*##' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-11s %s\n", $$1, $$2}'

setup:  ## the runtime: Debian packages, .venv with pinned wheels (~400 MB download, no torch), colcon build (idempotent)
	@bash scripts/setup.sh

setup-train:  ## setup + the YOLO training dependencies (torch, ultralytics: ~3 GB download, 5.4 GB installed)
	@HRRT_TRAIN_DEPS=1 bash scripts/setup.sh

demo: setup  ## lunar-habitat stowage: an astronaut walks in, the arm aborts to its safe pose
	@$(ENV) && ros2 launch safety_bringup lunar_habitat_demo.launch.py $(DEMO_ARGS)

test: setup  ## the whole suite but YOLO training: core, node and launch_testing graph tests, the docs build
	@$(ENV) && $(TEST_ENV) && $(PYTEST) -m "not train" $(PYTEST_ARGS)

test-train: setup-train  ## the YOLO training tests (ONNX against ultralytics, a training smoke run)
	@$(ENV) && $(TEST_ENV) && $(PYTEST) -m train $(PYTEST_ARGS)

test-core: setup  ## the core and node tests, without the graph and training tests (fast)
	@$(ENV) && $(PYTEST) -m "not graph and not train" $(PYTEST_ARGS)

docs: setup  ## build the docs site into site/ (offline, strict: a broken link fails)
	@$(ENV) && bash scripts/build_docs.sh

# Fast Downward (for the planner ratio) is pinned in requirements.lock.txt; pip skips it when present
FD_PINS := grep -E '^(up-fast-downward|fast-downward[.]translate)==' requirements.lock.txt
bench: setup  ## run the benchmarks (BENCH_ARGS="--domain N"); writes benchmarks/results/results.{json,md}
	@$(ENV) && { python -m pip install -q --no-deps $$($(FD_PINS)) \
	  || echo "make bench: Fast Downward not installed; the planner comparison says so" >&2; } \
	  && python benchmarks/run_all.py $(BENCH_ARGS)

lock:  ## re-freeze requirements.lock.txt from the current .venv
	@.venv/bin/python scripts/freeze_lock.py > requirements.lock.txt.new && mv requirements.lock.txt.new requirements.lock.txt

clean:  ## remove the colcon build, install and log folders
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/build.log
