# The two README commands: `make run` and `make test`. Both install what is missing for their
# tier (scripts/setup.sh run|test, scripts/debian-packages.txt), configure the preset, build and run:
#   make run    the run tier's packages; builds dem_platform alone and runs it on configs/small.ini
#   make test   the test tier's packages too; builds everything and runs the whole suite (CTest)
#   make build  everything the installed packages allow (the tests once `make test` has installed theirs)
# PRESET=sanitize for ASan+UBSan.
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
RUN_CONFIG ?= configs/small.ini
TIER = run
TARGETS =
run: TARGETS = --target dem_platform
test: TIER = test
# Yosys and the RTL are the test tier's.
synth: TIER = test

.PHONY: setup configure build run test bench synth clean
setup:
	@scripts/setup.sh $(TIER)

# Configured once; again when the test tier's packages have come since (the tests, the fuzzers).
configure: setup
	@mkdir -p build; if [ ! -f $(BUILD)/CMakeCache.txt ] || \
	  { [ $(TIER) = test ] && ! grep -q '^DEMVP_TESTS:INTERNAL=ON' $(BUILD)/CMakeCache.txt; }; then \
	  echo "configuring $(BUILD) (cmake --preset $(PRESET))"; \
	  cmake --preset $(PRESET) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }; \
	fi

# Progress: on a terminal ninja's own one-line status; otherwise one "building (n/N)" line per
# tenth of the build (and the first and last), each as the build reaches it.
build: configure
	@if [ -t 1 ]; then cmake --build $(BUILD) -j $(JOBS) $(TARGETS); \
	else cmake --build $(BUILD) -j $(JOBS) $(TARGETS) 2>&1 | scripts/build_progress.sh; fi

run: build
	@$(BUILD)/platform/dem_platform --config $(RUN_CONFIG)

test: build
	@ctest --preset $(PRESET)

bench: build
	@scripts/bench.sh $(BUILD)

# Yosys on the three datapath units for the Virtex-E (rtl/synth.sh; docs/rtl.md).
synth: build
	@rtl/synth.sh $(BUILD)

clean:
	rm -rf build
