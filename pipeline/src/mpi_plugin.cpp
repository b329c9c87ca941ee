// libdvp_mpi.so: the only code that links OpenMPI. ranks.cpp loads it with dlopen when
// mpirun started the process, so a plain `dvp` never loads libmpi and its dependencies
// (milliseconds of dynamic loading on every start: docs/benchmarks.md#figures-the-code-relies-on).
// C linkage, plain types: the boundary is looked up by name.
#include <mpi.h>

extern "C" {

// 0 on success; rank and size of MPI_COMM_WORLD. Only the main thread calls MPI;
// worker threads only simulate.
int dvp_mpi_start(int* rank, int* size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return 1;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

void dvp_mpi_finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

// Every rank's length, into lengths[0..size).
int dvp_mpi_allgather_lengths(int length, int* lengths) {
  return MPI_Allgather(&length, 1, MPI_INT, lengths, 1, MPI_INT, MPI_COMM_WORLD) == MPI_SUCCESS ? 0
                                                                                                : 1;
}

// Every rank's bytes, at offsets[r] in `all`.
int dvp_mpi_allgather_bytes(const char* mine, int length, char* all, const int* lengths,
                            const int* offsets) {
  return MPI_Allgatherv(mine, length, MPI_CHAR, all, lengths, offsets, MPI_CHAR, MPI_COMM_WORLD) ==
                 MPI_SUCCESS
             ? 0
             : 1;
}
}
