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

build: configure
	@cmake --build $(BUILD) -j $(JOBS) 2>&1 | { grep -vE '^\[[0-9]+/[0-9]+\] |^ninja: no work to do' || true; }

run: build
	@$(BUILD)/platform/dem_platform --config $(RUN_CONFIG)

test: build
	@ctest --preset $(PRESET)

bench: build
	@scripts/bench.sh $(BUILD)

clean:
	rm -rf build
