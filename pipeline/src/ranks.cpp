#include "dvp/pipeline/ranks.hpp"

#include <cstdlib>

#ifdef DVP_HAVE_MPI
#include <mpi.h>

#include <limits>
#include <mutex>
#include <stdexcept>
#endif

namespace dvp::pipeline {

#ifdef DVP_HAVE_MPI

namespace {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx and PMI launchers (srun, MPICH's
// hydra) set PMIX_RANK or PMI_RANK. A process without them is not part of a job.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

void finalize() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

Ranks start() {
  if (!launched_by_mpirun()) return {};
  int provided = 0;
  // Only the main thread calls MPI; worker threads only simulate.
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  std::atexit(finalize);
  Ranks r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r.size);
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
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(lengths.size());
  long long total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = static_cast<int>(total);
    total += lengths[r];
  }
  if (total > std::numeric_limits<int>::max()) throw std::runtime_error("allgather: over 2 GiB in all");
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                 MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  }
  return out;
}

#else

Ranks ranks() { return {}; }
bool is_secondary_rank() { return false; }
std::vector<std::string> allgather(const std::string& mine) { return {mine}; }

#endif

}  // namespace dvp::pipeline
