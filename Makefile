# flapsim: the two commands of the quick start, and a few more.
#   make run    install missing Debian packages, build Release, run scenarios/default.toml -> out/
#   make test   install, build Release, run the test suite (unit + fast validation; not `long`)
# Others: make bench | make test-long | make sanitize | make fuzz | make format | make clean
JOBS ?= $(shell nproc)
MAKEFLAGS += --no-print-directory
FLAPSIM := build/release/flapsim

.PHONY: all deps build run test test-long sanitize fuzz bench format clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release > build-configure.log 2>&1 || (cat build-configure.log; exit 1)
	@cmake --build --preset release -j $(JOBS)

run: build
	$(FLAPSIM) run scenarios/default.toml --out out

test: build
	ctest --preset release

test-long: build
	ctest --preset long

sanitize: deps
	@cmake --preset asan > build-configure-asan.log 2>&1 || (cat build-configure-asan.log; exit 1)
	@cmake --build --preset asan -j $(JOBS)
	ctest --preset asan

# libFuzzer harnesses of fuzz/ (clang-14), each run for FUZZ_RUNS executions (fuzz/run.sh).
FUZZ_RUNS ?= 100000
fuzz:
	@bash scripts/install-deps.sh fuzz
	@cmake --preset fuzz > build-configure-fuzz.log 2>&1 || (cat build-configure-fuzz.log; exit 1)
	@cmake --build --preset fuzz -j $(JOBS) --target scenario_fuzz polar_fuzz checkpoint_fuzz
	@bash fuzz/run.sh build/fuzz $(FUZZ_RUNS)

bench: build
	@for b in build/release/bench/*_bench; do echo "== $$b"; $$b --benchmark_counters_tabular=true || exit 1; done

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build out build-configure.log build-configure-asan.log build-configure-fuzz.log
