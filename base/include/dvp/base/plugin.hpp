#pragma once
// The parts of dvp that pull in large library stacks (the OpenGL provider with Mesa's
// llvmpipe and libLLVM; libavcodec, x264 and libvpx) are plugins, small shared objects
// built beside the dvp executable and opened only by the commands that use them, so
// every other command starts without loading them.
#include <string>

#include "dvp/base/error.hpp"

namespace dvp {

// Opens the plugin `file_name` (e.g. "libdvp_video.so"). It is looked for in the folder
// of the running executable (/proc/self/exe), where the build puts it beside dvp, then
// in the build tree's plugin folder (for the test programs and the Python module, which
// live elsewhere). Throws InputError naming the file when it is missing or cannot be
// loaded; `needed_for` says which option needs it ("--backend gl", "video encoding").
// The handle stays open until exit.
void* open_plugin(const std::string& file_name, const std::string& needed_for);

// The address of `symbol` in a plugin opened by open_plugin; InputError if it is absent
// (a plugin from another build).
void* plugin_symbol(void* plugin, const std::string& file_name, const char* symbol);

// Opens `file_name` and returns the interface its `entry` function gives, checked to be
// of this build (its `abi` field equals `abi`); InputError otherwise.
template <typename Plugin>
const Plugin& load_plugin(const std::string& file_name, const std::string& needed_for,
                          const char* entry, int abi) {
  void* lib = open_plugin(file_name, needed_for);
  using Entry = const Plugin* (*)();
  const auto get = reinterpret_cast<Entry>(plugin_symbol(lib, file_name, entry));
  const Plugin* p = get();
  if (p == nullptr || p->abi != abi) {
    throw InputError(file_name,
                     "not a plugin of this dvp build: its interface version differs (rebuild)");
  }
  return *p;
}

// load_plugin once per process: the first successful load is kept for every later call.
// A failed load throws out of the initialiser, so the next call tries again.
template <typename Plugin>
const Plugin& loaded_plugin(const std::string& file_name, const std::string& needed_for,
                            const char* entry, int abi) {
  static const Plugin& loaded = load_plugin<Plugin>(file_name, needed_for, entry, abi);
  return loaded;
}

}  // namespace dvp
