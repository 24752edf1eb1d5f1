# Swiftlet's front door. `make` builds into build/ (CLI at build/bin/swiftlet), `make test`
# runs every test (unit, cross builds, QEMU self-test), `make bench` the benchmarks.
# `make check` is the inner loop (DEVELOPERS.md): the unit tests only, PART=core|ports|sim|
# ground|mavlink|ros|tools|firmware|web for one part's; no cross builds, browser or real time.
# PRESET=asan|tsan picks a sanitizer build; SWIFTLET_WERROR=1 turns warnings into errors (CI).
# `make fuzz SECONDS=n` runs every fuzz harness for n seconds; `make firmware` builds the
# ESP32-S3 firmware when an ESP-IDF environment is active.

PRESET ?= dev
BUILD_DIR := $(if $(filter dev,$(PRESET)),build,build-$(PRESET))
CMAKE_FLAGS := $(if $(SWIFTLET_WERROR),-DSWIFTLET_WERROR=ON,)

SECONDS ?= 60
JOBS ?= $(shell nproc)
PORT ?= 8080
DRONE_PORT ?= 14650
VIDEO_PORT ?= 14651

.PHONY: all build test check bench demo deps clean fuzz firmware

all: build

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset $(PRESET) $(CMAKE_FLAGS) >/dev/null
	@cmake --build --preset $(PRESET)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

# Configures only when the build directory is new (ninja re-runs CMake when a CMakeLists
# changes), builds the unit-test programs, runs the unit tests.
check:
	@[ -f $(BUILD_DIR)/build.ninja ] || { scripts/install-deps.sh && cmake --preset $(PRESET) $(CMAKE_FLAGS) >/dev/null; }
	@cmake --build --preset $(PRESET) --target unit_tests$(if $(PART),_$(PART))
	@ctest --preset $(PRESET) -j $(JOBS) --progress \
	  -L '^($(if $(PART),$(PART),core|ports|sim|ground|mavlink|ros|tools|firmware|web))$$'

bench: deps
	@cmake --preset release $(CMAKE_FLAGS) >/dev/null
	@cmake --build --preset release
	@build-release/bin/core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	@scripts/count-instructions.sh build-release/bin/core_step_probe
	@scripts/count-video-instructions.sh build-release/bin/video_probe
	@scripts/count-link-instructions.sh build-release/bin/link_probe

# Every libFuzzer harness for SECONDS each (make fuzz SECONDS=600 for a campaign); findings and
# their reproducers are left in build/fuzz-campaign/.
fuzz: build
	@scripts/fuzz.sh $(SECONDS) build/fuzz-campaign --all build/fuzz-targets.txt

# The CLI only (not the cross builds); PORT, DRONE_PORT and VIDEO_PORT choose the ports.
demo: deps
	@cmake --preset $(PRESET) $(CMAKE_FLAGS) >/dev/null
	@cmake --build --preset $(PRESET) --target swiftlet
	@PORT=$(PORT) DRONE_PORT=$(DRONE_PORT) VIDEO_PORT=$(VIDEO_PORT) scripts/demo.sh build/bin/swiftlet

# The ESP32-S3 firmware with ESP-IDF's own build, when an ESP-IDF environment is active (says so
# and does nothing otherwise); prints the image, IRAM and DRAM sizes.
firmware:
	@scripts/build-firmware.sh

clean:
	rm -rf build build-release build-asan build-tsan
