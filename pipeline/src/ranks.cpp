#include "dvp/pipeline/ranks.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace dvp::pipeline {

namespace {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx and PMI launchers (srun, MPICH's
// hydra) set PMIX_RANK or PMI_RANK. A process without them is not part of a job.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

// libdvp_mpi.so (mpi_plugin.cpp), beside the dvp executable; loaded once, kept to exit.
struct Plugin {
  int (*start)(int*, int*) = nullptr;
  void (*finish)() = nullptr;
  int (*lengths)(int, int*) = nullptr;
  int (*bytes)(const char*, int, char*, const int*, const int*) = nullptr;
};

template <class F>
void bind(void* lib, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(lib, name));
  if (!f) throw std::runtime_error(fmt::format("libdvp_mpi.so has no {}", name));
}

Plugin load_plugin() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto file = (ec ? std::filesystem::path() : exe.parent_path()) / "libdvp_mpi.so";
  // RTLD_GLOBAL: OpenMPI's own components, which it loads in turn, resolve libmpi's symbols.
  void* lib = ::dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!lib) {
    const char* why = ::dlerror();
    throw std::runtime_error(
        fmt::format("under mpirun, but cannot load {}: {} (built without OpenMPI?)", file.string(),
                    why ? why : "?"));
  }
  Plugin p;
  bind(lib, "dvp_mpi_start", p.start);
  bind(lib, "dvp_mpi_finish", p.finish);
  bind(lib, "dvp_mpi_allgather_lengths", p.lengths);
  bind(lib, "dvp_mpi_allgather_bytes", p.bytes);
  return p;
}

Plugin* plugin = nullptr;

void finish() { plugin->finish(); }

Ranks start() {
  if (!launched_by_mpirun()) return {};
  static Plugin loaded = load_plugin();
  plugin = &loaded;
  Ranks r;
  if (plugin->start(&r.rank, &r.size) != 0) throw std::runtime_error("MPI_Init_thread failed");
  std::atexit(finish);
  return r;
}

}  // namespace

Ranks ranks() {
  static const Ranks r = start();
  return r;
}

bool is_secondary_rank() { return launched_by_mpirun() && ranks().rank != 0; }

std::vector<std::string> allgather(const std::string& mine) {
  const Ranks me = ranks();
  if (me.size == 1) return {mine};
  if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("allgather: a rank's part is over 2 GiB");
  }
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(me.size));
  if (plugin->lengths(length, lengths.data()) != 0)
    throw std::runtime_error("MPI_Allgather failed");
  std::vector<int> offsets(lengths.size());
  long long total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = static_cast<int>(total);
    total += lengths[r];
  }
  if (total > std::numeric_limits<int>::max())
    throw std::runtime_error("allgather: over 2 GiB in all");
  std::string all(static_cast<std::size_t>(total), '\0');
  if (plugin->bytes(mine.data(), length, all.data(), lengths.data(), offsets.data()) != 0) {
    throw std::runtime_error("MPI_Allgatherv failed");
  }
  std::vector<std::string> out;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    out.push_back(
        all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  }
  return out;
}

}  // namespace dvp::pipeline
