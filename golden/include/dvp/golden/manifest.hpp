#pragma once
// golden/manifest.toml: which frames are pinned as baselines and how strictly each
// backend is compared (Cairo strict, GL looser: it may differ by a few pixels).
//
//   schema = "dvpsim.golden/1"
//   scenarios_dir = "../scenarios"   # relative to the manifest
//   baselines_dir = "baselines"      # relative to the manifest
//   width_px = 800
//   height_px = 300
//   [backends.cairo]                 # one table per backend: its tolerance
//   threshold = 0.1                  # CompareOptions::threshold
//   include_aa = false
//   max_mismatched_pixels = 0        # and/or max_mismatched_fraction
//   [[entries]]
//   scenario = "fig1_two_mevs.toml"  # a file in scenarios_dir
//   steps = [0, 50, 99]              # frames of the run, and/or
//   figures = [1]                    # the paper's figures drawn from this scenario's run
//   backends = ["cairo", "gl"]
//
// Every (entry, backend, step) is one case with the id "<backend>/<scenario>/step-NNNN"
// (scenario without ".toml") and the baseline
// "<baselines_dir>/<backend>/<scenario>/step-NNNN.png"; every (entry, backend, figure)
// one with the id "<backend>/<scenario>/figure-N" and ".../figure-N.png".
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dvp/golden/compare.hpp"

namespace dvp::golden {

struct Tolerance {
  double threshold = 0.1;
  bool include_aa = false;
  std::optional<std::int64_t> max_mismatched_pixels;
  std::optional<double> max_mismatched_fraction;

  CompareOptions compare_options() const;
  std::string describe() const;  // "threshold 0.1, 0 mismatched pixels"
};

struct ManifestEntry {
  std::string scenario;  // file name in scenarios_dir
  std::vector<int> steps;
  std::vector<int> figures;  // paper figure numbers
  std::vector<std::string> backends;
};

struct GoldenCase {
  std::string id;        // "cairo/fig1_two_mevs/step-0050"
  std::string backend;   // "cairo" | "gl"
  std::string scenario;  // "fig1_two_mevs.toml"
  std::filesystem::path scenario_file;
  int step = 0;                    // the frame's step (when figure == 0)
  int figure = 0;                  // > 0: the paper's figure with this number instead of a frame
  std::filesystem::path baseline;  // absolute or relative to the working folder
  Tolerance tolerance;
};

struct Manifest {
  std::filesystem::path file;
  std::filesystem::path scenarios_dir;
  std::filesystem::path baselines_dir;
  int width_px = 800;
  int height_px = 300;
  std::map<std::string, Tolerance> backends;
  std::vector<ManifestEntry> entries;

  // All cases, in manifest order (entry, then backend, then steps, then figures).
  std::vector<GoldenCase> cases() const;
  // The cases matching any of `selectors`: an exact id, an id prefix ending at a '/'
  // ("cairo", "cairo/fig1_two_mevs") or a scenario name ("fig1_two_mevs"). Empty
  // selectors select everything; a selector matching nothing is an InputError.
  std::vector<GoldenCase> select(const std::vector<std::string>& selectors) const;
  // The cases drawn from `scenario_file` (the same file as the manifest's, wherever it
  // is named from); empty when the manifest does not list it.
  std::vector<GoldenCase> cases_for_file(const std::filesystem::path& scenario_file) const;
  std::filesystem::path versions_file() const { return baselines_dir / "VERSIONS"; }
};

// Backends a manifest may name.
inline constexpr const char* kBackendNames[] = {"cairo", "gl"};

// Throws InputError naming the file (and the key) for any problem: unknown keys, wrong
// types, an unknown backend, a backend without a tolerance, negative steps, duplicate
// cases, a scenario file that does not exist, an entry with neither steps nor figures.
Manifest load_manifest(const std::filesystem::path& file);
// The same from the file's text; `file` names it in errors and anchors relative paths.
Manifest parse_manifest(const std::string& text, const std::filesystem::path& file);

}  // namespace dvp::golden
