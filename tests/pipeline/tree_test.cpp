// The tree the commands use: found from the current folder upwards, as git finds its
// repository, else the built-in one.
#include "dvp/pipeline/tree.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace dvp::pipeline {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path root = fs::temp_directory_path() / ("dvp_tree_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Scratch() { fs::remove_all(root); }
  void checkout(const fs::path& dir) const {
    fs::create_directories(dir / "golden");
    fs::create_directories(dir / "scenarios");
    std::ofstream(dir / "golden" / "manifest.toml") << "schema = \"dvpsim.golden/1\"\n";
  }
};

TEST(Tree, FoundFromAFolderInsideACheckout) {
  Scratch s;
  const fs::path copy = s.root / "copy";
  s.checkout(copy);
  fs::create_directories(copy / ".git");
  fs::create_directories(copy / "out" / "deep");
  const Tree t = find_tree(copy / "out" / "deep");
  EXPECT_FALSE(t.built_in);
  EXPECT_EQ(t.root, copy);
  EXPECT_EQ(t.manifest(), copy / "golden" / "manifest.toml");
  EXPECT_NE(describe(t).find("found from the current folder"), std::string::npos);
}

TEST(Tree, TheWalkStopsAtARepositoryRoot) {
  Scratch s;
  s.checkout(s.root);                                 // a checkout above ...
  fs::create_directories(s.root / "other" / ".git");  // ... a repository without one
  const Tree t = find_tree(s.root / "other");
  EXPECT_TRUE(t.built_in);
  EXPECT_EQ(t.root, fs::path(DVP_SOURCE_DIR));
  EXPECT_NE(describe(t).find("built in"), std::string::npos);
}

TEST(Tree, AManifestWithoutScenariosIsNotATree) {
  Scratch s;
  fs::create_directories(s.root / "half" / "golden");
  std::ofstream(s.root / "half" / "golden" / "manifest.toml") << "";
  fs::create_directories(s.root / "half" / ".git");
  EXPECT_TRUE(find_tree(s.root / "half").built_in);
}

}  // namespace
}  // namespace dvp::pipeline
