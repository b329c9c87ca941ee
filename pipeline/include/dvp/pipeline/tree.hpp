#pragma once
// Which scenarios/ and golden/manifest.toml the commands use: those of the checkout the
// user stands in (found from the current folder upwards, as git finds its repository),
// else the tree dvp was built from. So a copied checkout is checked against its own
// scenarios and baselines without a flag.
#include <filesystem>
#include <string>

namespace dvp::pipeline {

struct Tree {
  std::filesystem::path root;  // holds scenarios/ and golden/manifest.toml
  bool built_in = false;       // none found from the current folder
  std::filesystem::path scenarios_dir() const { return root / "scenarios"; }
  std::filesystem::path manifest() const { return root / "golden" / "manifest.toml"; }
};

// From `start` upwards, the first folder holding both golden/manifest.toml and
// scenarios/; the walk stops after a folder holding .git (a repository's root) or at the
// file system's root. Falls back to the source tree dvp was built from.
Tree find_tree(const std::filesystem::path& start);
Tree find_tree();  // from the current folder

// "tree /path/to/checkout (found from the current folder)" or "... (built in)".
std::string describe(const Tree& tree);

}  // namespace dvp::pipeline
