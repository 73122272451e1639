# The two commands: `make demo` and `make test`. Both run the (idempotent) set-up first.
SHELL := /bin/bash
ENV := source scripts/env.sh
# tests talk over DDS on this host only, in a domain of their own
TEST_ENV := export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_DOMAIN_ID=$${ROS_DOMAIN_ID:-77}

.PHONY: setup demo test test-core bench lock clean help

help:  ## show the targets
	@grep -E '^[a-z-]+:.*##' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-11s %s\n", $$1, $$2}'

setup:  ## Debian packages, .venv with pinned wheels (+ YOLO training deps unless HRRT_SKIP_TRAIN_DEPS=1), colcon build (idempotent)
	@bash scripts/setup.sh

demo: setup  ## lunar-habitat stowage: an astronaut walks in, the arm aborts to its safe pose
	@$(ENV) && ros2 launch safety_bringup lunar_habitat_demo.launch.py $(DEMO_ARGS)

test: setup  ## the whole suite: core, node and launch_testing graph tests
	@$(ENV) && $(TEST_ENV) && python -m pytest -q $(PYTEST_ARGS)

test-core: setup  ## only the ROS-free core tests (fast)
	@$(ENV) && python -m pytest -q -m "not graph" $(PYTEST_ARGS)

# Fast Downward (for the planner ratio) is pinned in requirements.lock.txt; pip skips it when present
FD_PINS := grep -E '^(up-fast-downward|fast-downward[.]translate)==' requirements.lock.txt
bench: setup  ## run the benchmarks (BENCH_ARGS="--domain N"); writes benchmarks/results/results.{json,md}
	@$(ENV) && { python -m pip install -q --no-deps $$($(FD_PINS)) \
	  || echo "make bench: Fast Downward not installed; the planner comparison says so" >&2; } \
	  && python benchmarks/run_all.py $(BENCH_ARGS)

lock:  ## re-freeze requirements.lock.txt from the current .venv
	@.venv/bin/python scripts/freeze_lock.py > requirements.lock.txt

clean:  ## remove the colcon build, install and log folders
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/build.log
