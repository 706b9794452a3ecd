# vkray — the two commands of the README, and a few more.
#   make render   renders scenes/cornell-box.json on lavapipe to out/cornell-box.png
#   make test     builds and runs every test (ctest)
#   make bench    builds and runs the benchmarks: build/bench-results.json (bench/README.md)
BUILD   ?= build
DEVICE  ?= lavapipe
CMAKE   ?= cmake
export MESA_SHADER_CACHE_DIR ?= $(CURDIR)/$(BUILD)/mesa-shader-cache

.PHONY: all deps configure build render test bench clean

all: build

# Installs the Debian packages when one is missing (a quick check otherwise).
deps:
	@scripts/install-deps.sh --check 2>/dev/null || scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt
	@scripts/install-deps.sh --check 2>/dev/null || scripts/install-deps.sh
	$(CMAKE) -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	$(CMAKE) --build $(BUILD)

render: build
	@mkdir -p out
	$(BUILD)/vkray render scenes/cornell-box.json -o out/cornell-box.png --device $(DEVICE)

test: build
	cd $(BUILD) && ctest --output-on-failure --timeout 600 -j $$(nproc)

bench: configure
	$(CMAKE) --build $(BUILD) --target vkray_bench
	$(BUILD)/bench/vkray_bench --json-out $(BUILD)/bench-results.json

clean:
	rm -rf $(BUILD) out
