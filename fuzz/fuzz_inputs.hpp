#pragma once
// One input through each text or byte loader that the fuzz targets exercise. The
// libFuzzer targets in this folder and tests/fuzz/regressions_test.cpp (which replays
// tests/fuzz_regressions/<target>/ in the normal build) call the same functions.
//
// Bad input must end as dvp::InputError, which is swallowed here. Any other exception
// escapes and any crash, sanitizer report or leak stops the run: each of those is a bug.
#include <filesystem>
#include <string>
#include <string_view>

#include "dvp/base/error.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/sweep.hpp"
#include "dvp/record/commonroad.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/record/states_csv.hpp"

#ifndef DVP_SOURCE_DIR
#error "DVP_SOURCE_DIR must name the source tree (golden_manifest resolves scenarios from it)"
#endif

namespace dvp::fuzz {

// A scenario file (scenarios/*.toml); parsing only, never simulating (too slow per input).
inline void scenario_toml(std::string_view bytes) {
  try {
    (void)record::parse_scenario_text(std::string(bytes), "fuzz.toml");
  } catch (const InputError&) {
  }
}

// A weight file (scenarios/weights.toml) over the built-in defaults.
inline void weights_toml(std::string_view bytes) {
  try {
    (void)record::parse_parameters(std::string(bytes), "fuzz.toml", record::Parameters{});
  } catch (const InputError&) {
  }
}

// A run record (run.json).
inline void run_json(std::string_view bytes) {
  try {
    (void)record::parse_run(std::string(bytes), "fuzz.json");
  } catch (const InputError&) {
  }
}

// PNG bytes (golden baselines, rendered frames).
inline void png_decode(std::string_view bytes) {
  try {
    (void)image::decode_png(bytes, "fuzz.png");
  } catch (const InputError&) {
  }
}

// golden/manifest.toml text, named as the shipped manifest so that its relative
// scenarios_dir and baselines_dir resolve to the repository's folders.
inline void golden_manifest(std::string_view bytes) {
  try {
    (void)golden::parse_manifest(
        std::string(bytes), std::filesystem::path(DVP_SOURCE_DIR) / "golden" / "manifest.toml");
  } catch (const InputError&) {
  }
}

// A CSV of initial states (`dvp import csv`), converted and parsed back.
inline void states_csv(std::string_view bytes) {
  try {
    (void)record::convert_states_csv(std::string(bytes), "fuzz.csv", {"fuzz", 3, 2.5, 6.0});
  } catch (const InputError&) {
  }
}

// A CommonRoad scenario (`dvp import commonroad`), converted and parsed back.
inline void commonroad_xml(std::string_view bytes) {
  try {
    (void)record::import_commonroad(std::string(bytes), "fuzz.xml", {});
  } catch (const InputError&) {
  }
}

// A sweep's run file (DIR/runs/<k>.json, read back by --resume and merge).
inline void sweep_run(std::string_view bytes) {
  try {
    (void)pipeline::parse_sweep_run_file(std::string(bytes), "fuzz.json");
  } catch (const InputError&) {
  }
}

struct Target {
  const char* name;  // fuzz/<name>.cpp, tests/fuzz_regressions/<name>/
  void (*run)(std::string_view bytes);
};

inline constexpr Target kTargets[] = {
    {"scenario_toml", scenario_toml},
    {"weights_toml", weights_toml},
    {"run_json", run_json},
    {"png_decode", png_decode},
    {"golden_manifest", golden_manifest},
    {"states_csv", states_csv},
    {"commonroad_xml", commonroad_xml},
    {"sweep_run", sweep_run},
};

}  // namespace dvp::fuzz
