#include "dvp/pipeline/tree.hpp"

#include <fmt/format.h>

#include <system_error>

#include "dvp/base/printable.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

Tree find_tree(const fs::path& start) {
  std::error_code ec;
  fs::path dir = fs::absolute(start, ec);
  for (int depth = 0; !ec && !dir.empty() && depth < 256; ++depth) {
    if (fs::is_regular_file(dir / "golden" / "manifest.toml", ec) &&
        fs::is_directory(dir / "scenarios", ec)) {
      return {dir.lexically_normal(), false};
    }
    if (fs::exists(dir / ".git", ec) || dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return {fs::path(DVP_SOURCE_DIR), true};
}

Tree find_tree() {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  return ec ? Tree{fs::path(DVP_SOURCE_DIR), true} : find_tree(cwd);
}

std::string describe(const Tree& tree) {
  return fmt::format("tree {} ({})", escape_control(tree.root.string()),
                     tree.built_in ? "built in" : "found from the current folder");
}

}  // namespace dvp::pipeline
