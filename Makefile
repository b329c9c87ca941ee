# The two commands of the README. Each installs what is missing, configures, builds,
# then runs the main job (report) or the whole test suite (test).
BUILD ?= build
JOBS ?= $(shell nproc)
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60

.PHONY: deps deps-test deps-fuzz deps-format build report test test-sanitize fuzz bench format format-check clean

deps:
	scripts/install-deps.sh build

deps-test:
	scripts/install-deps.sh test
	cd tests/reports/browser && { [ -f node_modules/playwright-core/package.json ] || PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error; }

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j $(JOBS)

report: build
	$(BUILD)/cli/dvp report -o out/report

test: deps-test build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Every benchmark, each printing its own figures (medians, ratios side by side).
bench: build
	scripts/install-deps.sh bench
	$(BUILD)/bench/dvp_bench_planner --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
	bench/peers/render_side_by_side.sh $(BUILD)
	bench/peers/compare_peers.sh $(BUILD)
	bench/peers/startup_side_by_side.sh $(BUILD)
	$(BUILD)/bench/dvp_bench_reports
	$(BUILD)/bench/dvp_bench_dense 2 8 32 128 256 1022
	$(BUILD)/bench/dvp_bench_dense --threads 2 128
	bench/run_threads.sh $(BUILD)
	bench/report_reuse.sh $(BUILD)
	$(BUILD)/bench/dvp_bench_optimality --json $(BUILD)/optimality_gap.json
	bench/sweep_throughput.sh $(BUILD)
	bench/tune_throughput.sh $(BUILD)
	bench/peak_memory.sh $(BUILD)
	bench/peers/tune_side_by_side.sh $(BUILD)

# The whole ctest suite again, built by gcc with AddressSanitizer (leaks included) and
# UBSan; any report fails its test. Leaks inside third-party libraries only are
# suppressed in tests/sanitizer/lsan.supp. A report exits with code 86, which no test
# expects from dvp (0, 1 or 2), so a finding in a child process fails its test too.
# intercept_tls_get_addr=0: GCC 12's runtime (as LLVM's before 17) takes a dynamic TLS
# block that malloc placed 16 bytes into a page for a glibc <= 2.24 header, records the
# two words before it as a range, and LeakSanitizer's tracer then dies scanning it
# ("Tracer caught signal 11") at the exit of a test that passed; it hit one process in
# about 500 in CI. The cost: dynamic TLS is then not a root of its own. The one piece
# of thread-local state in the plugins, the GL backend's per-thread context
# (gl_backend.cpp), is freed when its thread ends, before the leak check runs.
test-sanitize: deps-test
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDVP_SANITIZE=ON >/dev/null
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target dvp dvp_tests
	cd $(SANITIZE_BUILD) && \
	  ASAN_OPTIONS=detect_leaks=1:exitcode=86:intercept_tls_get_addr=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86 \
	  ctest --output-on-failure -j $(JOBS)

# libFuzzer targets (fuzz/), clang with ASan + UBSan, each run for FUZZ_SECONDS from
# seeds of the shipped files; the run record seeds come from $(BUILD)'s dvp.
fuzz: deps-fuzz
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j $(JOBS) --target dvp
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DDVP_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" >/dev/null
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target dvp_fuzzers
	fuzz/run.sh $(FUZZ_BUILD) $(BUILD)/cli/dvp $(FUZZ_SECONDS)

deps-fuzz:
	scripts/install-deps.sh fuzz

# clang-format 14 with .clang-format over every C++ file of the source folders
# (scripts/format.sh); format-check rewrites nothing, lists the files that differ and
# fails if any does.
deps-format:
	scripts/install-deps.sh format

format: deps-format
	scripts/format.sh

format-check: deps-format
	scripts/format.sh --check

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) out
