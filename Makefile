# vkray — the two commands of the README, and a few more.
#   make render   installs the render set of Debian packages (scripts/install-deps.sh), builds only
#                 the vkray executable and renders scenes/cornell-box.json on lavapipe to
#                 out/cornell-box.png; DENOISE=1: at 16 spp (or SPP), denoised with Intel Open
#                 Image Denoise, the raw radiance beside it as out/cornell-box.noisy.exr
#   make test     installs the rest (scripts/install-deps.sh --test: GoogleTest, Mitsuba, bpy,
#                 clang, Embree, ...), builds everything, runs every test (ctest), then fuzzes
#                 each importer (make fuzz). WERROR=ON builds with -Werror (CI: .ci/run)
#   make fuzz     builds the importers' libFuzzer targets with clang in build-fuzz/ and runs
#                 each for FUZZ_SECONDS (tests/fuzz/README.md)
#   make bench    builds and runs the benchmarks: build/bench-results.json, its chart
#                 build/bench-results.png and the viewer's frame rates, build/bench-viewer.json
#                 (bench/README.md)
BUILD   ?= build
DEVICE  ?= lavapipe
DENOISE ?=
SPP     ?= 16
CMAKE   ?= cmake
WERROR  ?=
FUZZ_BUILD   ?= $(BUILD)-fuzz
FUZZ_SECONDS ?= 20
export MESA_SHADER_CACHE_DIR ?= $(CURDIR)/$(BUILD)/mesa-shader-cache
export VKRAY_KERNEL_CACHE_DIR ?= $(CURDIR)/$(BUILD)/kernel-cache
# ccache when it is there
LAUNCHER := $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Configures $(BUILD); CMake finds the test packages or leaves the tests and the
# benchmark out, saying so. Rerun by every target: a no-op once configured, and
# it finds GoogleTest and Embree once `make test` has installed them.
CONFIGURE = $(CMAKE) -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) $(if $(WERROR),-DVKRAY_WERROR=$(WERROR))

.PHONY: all deps test-deps configure build render test fuzz bench clean

all: build

# Installs the Debian packages of each set when one is missing (a quick check otherwise).
deps:
	@scripts/install-deps.sh --check 2>/dev/null || scripts/install-deps.sh
test-deps:
	@scripts/install-deps.sh --test --check 2>/dev/null || scripts/install-deps.sh --test

configure: deps
	@$(CONFIGURE)

build: test-deps
	@$(CONFIGURE)
	$(CMAKE) --build $(BUILD)

# Only the executable: no test or benchmark package needed.
render: configure
	$(CMAKE) --build $(BUILD) --target vkray
	@mkdir -p out
	$(BUILD)/vkray render scenes/cornell-box.json -o out/cornell-box.png --device $(DEVICE) \
	  $(if $(DENOISE),--spp $(SPP) --denoise --aov albedo --aov normal)

test: build
	cd $(BUILD) && ctest --output-on-failure --timeout 600 -j $$(nproc)
	@$(MAKE) --no-print-directory fuzz

# A second, small build: only the importers, with clang's ASan, UBSan and libFuzzer.
# Without clang (scripts/install-deps.sh installs it) the fuzzers are skipped, saying so;
# `make test` has then replayed their seeds only (ctest's fuzz_replay.* tests).
fuzz: test-deps
	@if ! command -v clang++ >/dev/null; then \
	  echo "make fuzz: clang++ is missing (scripts/install-deps.sh --test installs clang): not fuzzing;" \
	       "the seeds were replayed by ctest's fuzz_replay.* tests"; exit 0; fi; \
	set -e; \
	$(CMAKE) -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ $(LAUNCHER) \
	  -DVKRAY_FUZZ=ON -DVKRAY_FUZZ_SECONDS=$(FUZZ_SECONDS) -DVKRAY_BUILD_BENCH=OFF >/dev/null; \
	$(CMAKE) --build $(FUZZ_BUILD) --target vkray_fuzzers; \
	cd $(FUZZ_BUILD) && ctest -L fuzz --output-on-failure -j $$(nproc)

bench: test-deps
	@$(CONFIGURE)
	$(CMAKE) --build $(BUILD) --target vkray_bench vkray
	$(BUILD)/bench/vkray_bench --json-out $(BUILD)/bench-results.json
	python3 bench/viewer_fps.py --vkray $(BUILD)/vkray > $(BUILD)/bench-viewer.json
	@cat $(BUILD)/bench-viewer.json
	/usr/bin/python3 bench/plot_results.py $(BUILD)/bench-results.json -o $(BUILD)/bench-results.png

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD) out
