#include "dvp/base/plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <system_error>
#include <vector>

#include "dvp/base/error.hpp"

namespace dvp {

namespace fs = std::filesystem;

void* open_plugin(const std::string& file_name, const std::string& needed_for) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / file_name);
  candidates.push_back(fs::path(DVP_PLUGIN_DIR) / file_name);
  std::string why;
  for (const fs::path& file : candidates) {
    if (!fs::exists(file, ec)) continue;
    // RTLD_LOCAL: the plugin's libraries stay out of the global namespace, so two
    // providers' GL entry points never meet.
    if (void* lib = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) return lib;
    const char* error = ::dlerror();
    throw InputError(file.string(),
                     fmt::format("cannot load this plugin, needed for {}: {}", needed_for,
                                 error != nullptr ? error : "unknown dlopen error"));
  }
  throw InputError(
      candidates.front().string(),
      fmt::format("plugin not found, needed for {} (it is built beside dvp: cmake --build)",
                  needed_for));
}

void* plugin_symbol(void* plugin, const std::string& file_name, const char* symbol) {
  void* address = ::dlsym(plugin, symbol);
  if (address == nullptr) {
    throw InputError(file_name,
                     fmt::format("not a plugin of this dvp build: it has no {}", symbol));
  }
  return address;
}

}  // namespace dvp
