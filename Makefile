# The two commands of the README. Each installs what is missing, configures, builds,
# then runs the main job (report) or the whole test suite (test).
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: deps deps-test build report test bench clean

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
	$(BUILD)/bench/dvp_bench_reports

clean:
	rm -rf $(BUILD) out
