# blockflow: the two commands of a fresh Debian machine (run as root).
#   make demo   installs what is missing, builds, runs the canonical diagram
#   make test   installs what is missing, builds, runs the whole suite
BUILD ?= build
JOBS ?= $(shell nproc)
DEMO ?= diagrams/fig3_smc_leso.yaml

# Debian packages the build needs (found by CMake's find_package).
PACKAGES = cmake ninja-build g++ make libeigen3-dev libsundials-dev libyaml-cpp-dev \
           libgtest-dev libcli11-dev libmuparser-dev libbenchmark-dev gnuplot-nox

.PHONY: all deps configure build demo test bench clean

all: build

deps:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then SUDO=sudo; fi; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	else \
	  echo "all Debian packages present"; \
	fi

configure: deps
	@test -f $(BUILD)/build.ninja || cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/bin/blockflow run $(DEMO) --out out/$(notdir $(basename $(DEMO))).csv
	@echo "wrote out/$(notdir $(basename $(DEMO))).csv"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bin/blockflow_bench --benchmark_counters_tabular=true

clean:
	rm -rf $(BUILD) out
