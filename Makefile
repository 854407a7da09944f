# blockflow: the two commands of a fresh Debian machine (run as root).
#   make demo   installs what is missing, builds, runs the canonical diagram,
#               draws it and plots the run
#   make test   installs what is missing, builds, runs the whole suite
# and two checked builds, each in a directory of its own:
#   make test-sanitize  the whole suite under AddressSanitizer and UBSan (build-sanitize/)
#   make fuzz           runs each fuzzer for FUZZ_SECONDS with libFuzzer (build-fuzz/;
#                       FUZZER=name runs one: loader, overlay, sweep, tune, test_file, csv, series)
# and the paper's reproduction:
#   make paper [TUNE=0] cases 1-3 and the experiments, out/paper/ and docs/RESULTS.md
#   make paper-tests    rewrites the diagram tests of the page's figures from the shipped gains
BUILD ?= build
JOBS ?= $(shell nproc)
DEMO ?= diagrams/fig3_smc_leso.yaml

# Debian packages the build needs (found by CMake's find_package); the
# Python module's (docs/python.md) for Debian's python3, with what its
# tests and examples use.
PACKAGES = cmake ninja-build g++ make libeigen3-dev libsundials-dev libyaml-cpp-dev \
           libgtest-dev libcli11-dev libmuparser-dev libbenchmark-dev gnuplot-nox graphviz \
           pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-matplotlib \
           python3-scipy python3-h5py libmatio-dev libhdf5-dev libopenmpi-dev openmpi-bin
# What `make fuzz` needs besides: clang, and its libFuzzer and sanitizer runtimes.
FUZZ_PACKAGES = clang libclang-rt-14-dev

BUILD_SANITIZE ?= build-sanitize
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 60
# The fuzzers of tests/fuzz (tests/fuzz/README.md), run one after another.
FUZZERS = loader overlay sweep tune test_file csv series
FUZZER ?= $(FUZZERS)
FUZZ_MAX_LEN ?= 8192
FUZZ_TIMEOUT ?= 10
FUZZ_RSS_MB ?= 2048
# A sanitizer report fails the test (or the fuzzer run) that made it.
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
                UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: all deps fuzz-deps configure build demo test test-sanitize fuzz bench paper paper-ship paper-tests clean

all: build

# $(call install-missing,PACKAGES): installs those that are not installed.
define install-missing
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then SUDO=sudo; fi; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	else \
	  echo "all Debian packages present"; \
	fi
endef

deps:
	$(call install-missing,$(PACKAGES))

fuzz-deps:
	$(call install-missing,$(PACKAGES) $(FUZZ_PACKAGES))

configure: deps
	@test -f $(BUILD)/build.ninja || cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: configure
	cmake --build $(BUILD) -j $(JOBS)

DEMO_OUT = out/$(notdir $(basename $(DEMO)))

# Runs the diagram, then draws it (Graphviz) and plots its angles (gnuplot).
demo: build
	@mkdir -p out
	$(BUILD)/bin/blockflow run $(DEMO) --out $(DEMO_OUT).csv
	$(BUILD)/bin/blockflow graph $(DEMO) --out $(DEMO_OUT).svg
	$(BUILD)/bin/blockflow plot $(DEMO_OUT).csv --signal plant.angles --unit deg \
	  --legend roll --legend pitch --legend yaw --ylabel "attitude (deg)" --title "roll, pitch and yaw" \
	  --out $(DEMO_OUT).png
	@echo "the run:     $(DEMO_OUT).csv"
	@echo "the diagram: $(DEMO_OUT).svg"
	@echo "the plot:    $(DEMO_OUT).png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# One table (bench/bench_table.h): name, time, the hand-written loop's time
# and the ratio when measured side by side, and what else each row measured.
# BENCH_ARGS passes Google Benchmark's flags: --benchmark_filter=Fig3, or
# --benchmark_out=out/bench.json --benchmark_out_format=json for a record.
BENCH_ARGS ?=
bench: build
	BLOCKFLOW_CACHE_DIR=$(abspath $(BUILD))/bench-cache $(BUILD)/bin/blockflow_bench $(BENCH_ARGS)

# The paper's reproduction: cases 1-3 and the experiment analogues
# (diagrams/paper/), CSVs and figures in out/paper/, and docs/RESULTS.md with
# its figures in docs/paper/. TUNE=0 uses the shipped tuned gains
# (diagrams/tuned/) instead of tuning the four controllers first (five ABC
# seeds each, into out/paper/tune/; `make paper-ship` then makes them the
# shipped gains: the best seed's overlays to diagrams/tuned/, every seed's
# overlay and history to docs/tuned/).
TUNE ?= 1
paper: build
	$(BUILD)/bin/paper_reproduce --root . --out out/paper --results docs/RESULTS.md \
	  --figures docs/paper $(if $(filter 0,$(TUNE)),,--tune)

paper-ship:
	@test -d out/paper/tune/seed1 || { echo "no out/paper/tune/seed1: run make paper first"; exit 1; }
	cp out/paper/tune/*.params.yaml diagrams/tuned/
	rm -rf docs/tuned && mkdir -p docs/tuned
	cp out/paper/tune/*.params.yaml out/paper/tune/*.history.csv docs/tuned/
	for d in out/paper/tune/seed*; do mkdir -p docs/tuned/$$(basename $$d); \
	  cp $$d/*.params.yaml $$d/*.history.csv docs/tuned/$$(basename $$d)/; done
	# Each overlay's "Use:" comment names where it now is.
	sed -i 's|--params out/paper/tune/seed[0-9]*/|--params diagrams/tuned/|' diagrams/tuned/*.params.yaml
	sed -i 's|--params out/paper/tune/seed[0-9]*/|--params docs/tuned/|' docs/tuned/*.params.yaml
	for d in docs/tuned/seed*; do sed -i "s|--params out/paper/tune/$$(basename $$d)/|--params $$d/|" $$d/*.params.yaml; done

# The diagram tests behind the page's rows (diagrams/tests/paper_*.test.yaml)
# and the case 2 table of tests/diagrams/paper_case2_test.cc, rewritten from
# a run with the shipped gains: after the gains or a paper diagram change.
paper-tests: build
	$(BUILD)/bin/paper_reproduce --root . --out out/paper --results docs/RESULTS.md \
	  --figures docs/paper --tests diagrams/tests

# The whole suite built with -fsanitize=address,undefined (gcc); undefined
# behaviour, a memory error or a leak fails the test where it happens.
test-sanitize: deps
	@test -f $(BUILD_SANITIZE)/build.ninja || cmake -S . -B $(BUILD_SANITIZE) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBLOCKFLOW_SANITIZE=ON
	cmake --build $(BUILD_SANITIZE) -j $(JOBS)
	cd $(BUILD_SANITIZE) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

# Runs each fuzzer of tests/fuzz (FUZZER=name: that one) for FUZZ_SECONDS,
# one after another (tests/fuzz/fuzz.sh): the loader, overlays, sweep, tune
# and test files, the CSV reader of stats and plot. Each corpus grows in
# build-fuzz, seeded with the repository's files of its kind; a failing
# input is written to build-fuzz/crashes/ and fails the target (after the
# other fuzzers have run).
fuzz: fuzz-deps
	@test -f $(BUILD_FUZZ)/build.ninja || cmake -S . -B $(BUILD_FUZZ) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DBLOCKFLOW_FUZZ=ON
	cmake --build $(BUILD_FUZZ) -j $(JOBS) --target $(addsuffix _fuzzer,$(FUZZER))
	@status=0; for name in $(FUZZER); do \
	  $(SANITIZER_ENV) BUILD_FUZZ=$(BUILD_FUZZ) FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_MAX_LEN=$(FUZZ_MAX_LEN) \
	    FUZZ_TIMEOUT=$(FUZZ_TIMEOUT) FUZZ_RSS_MB=$(FUZZ_RSS_MB) sh tests/fuzz/fuzz.sh $$name || status=1; \
	done; exit $$status

clean:
	rm -rf $(BUILD) out
