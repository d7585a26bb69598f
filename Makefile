# The two README commands: `make run` and `make test`. Both install what is missing
# (scripts/setup.sh), configure and build the preset, then run. PRESET=sanitize for ASan+UBSan.
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
RUN_CONFIG ?= configs/small.ini

.PHONY: setup configure build run test bench clean
setup:
	@scripts/setup.sh

configure: setup
	@mkdir -p build; if [ ! -f $(BUILD)/CMakeCache.txt ]; then \
	  cmake --preset $(PRESET) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }; \
	fi

# Progress: on a terminal ninja's own one-line status; otherwise one "building (n/N)" line per
# tenth of the build (and the first and last), so a fresh build is not minutes of silence.
build: configure
	@if [ -t 1 ]; then cmake --build $(BUILD) -j $(JOBS); \
	else cmake --build $(BUILD) -j $(JOBS) 2>&1 | scripts/build_progress.awk; fi

run: build
	@$(BUILD)/platform/dem_platform --config $(RUN_CONFIG)

test: build
	@ctest --preset $(PRESET)

bench: build
	@scripts/bench.sh $(BUILD)

clean:
	rm -rf build
