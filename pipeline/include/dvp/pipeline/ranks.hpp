#pragma once
// The processes of one job: a single process, or the ranks that `mpirun -np K dvp ...`
// started (docs/sweeps.md#threads-and-mpi). MPI is set up on first use, and only when
// the process was started by mpirun, so plain `dvp` never pays for it; it is finalised
// at exit. Without OpenMPI at build time there is always one rank.
#include <string>
#include <vector>

namespace dvp::pipeline {

struct Ranks {
  int rank = 0;
  int size = 1;
  bool primary() const { return rank == 0; }
};

// This process's place in the job ({0, 1} outside mpirun).
Ranks ranks();

// True when this is a rank other than 0 of an MPI job: it prints nothing of its own
// (rank 0 speaks for the job, errors included, since every rank meets the same ones).
bool is_secondary_rank();

// Every rank's `mine`, indexed by rank, on every rank (MPI_Allgatherv); {mine} alone.
std::vector<std::string> allgather(const std::string& mine);

}  // namespace dvp::pipeline
