#pragma once
// Runs many independent pieces of work (simulations, mostly) on every core of this
// process and, under mpirun, on every rank: item i goes to rank i % size, and a rank's
// items are taken by `jobs` threads in turn. Every rank gets every result, in item
// order, so what comes after (tables, the next generation of a tuner) is the same on
// all of them and the same for any jobs or rank count. The sweep, the scenario
// generator's trivial-skipping and the tuner are built on this.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace dvp::pipeline {

struct BatchOptions {
  int jobs = 0;  // threads on this process (0: all cores)
  // Items numbered `first`, `first`+1, ...: rank of item i is (first + i) % size, so
  // consecutive small batches spread over the ranks too.
  std::size_t first = 0;
};

// `work(i)` returns item i's result as text (what travels between ranks) and runs on a
// worker thread; `done(i, result)` runs on the rank that did item i, one call at a time
// (progress, a file per finished item). If any item throws on any rank, every rank
// throws: the first error by item number, as an InputError when it was one.
std::vector<std::string> run_batch(
    std::size_t count, const BatchOptions& options,
    const std::function<std::string(std::size_t)>& work,
    const std::function<void(std::size_t, const std::string&)>& done = {});

// `jobs` as given, or the core count for 0; never more than `items` (at least 1).
int worker_count(int jobs, std::size_t items);

}  // namespace dvp::pipeline
