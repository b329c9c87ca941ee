// pipeline::run_batch on one process: results in item order whatever the thread count,
// `done` once per item, and the first failing item's error (by item number), with
// InputError kept as such (exit code 2 in the CLI).
#include "dvp/pipeline/batch.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "dvp/base/error.hpp"

namespace dvp::pipeline {
namespace {

TEST(Batch, ResultsInItemOrderForAnyJobs) {
  for (const int jobs : {1, 2, 5}) {
    std::set<std::size_t> done;
    BatchOptions o;
    o.jobs = jobs;
    const auto out = run_batch(
        40, o, [](std::size_t i) { return std::to_string(i * i); },
        [&](std::size_t i, const std::string& r) {
          EXPECT_TRUE(done.insert(i).second) << "item " << i << " done twice";
          EXPECT_EQ(r, std::to_string(i * i));
        });
    ASSERT_EQ(out.size(), 40u);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], std::to_string(i * i));
    EXPECT_EQ(done.size(), 40u);
  }
  EXPECT_TRUE(run_batch(0, {}, [](std::size_t) { return std::string("x"); }).empty());
}

TEST(Batch, FirstErrorByItemAndItsKind) {
  BatchOptions o;
  o.jobs = 1;  // one thread stops at the first failure: item 3
  auto fails = [](std::size_t i) -> std::string {
    if (i == 3) throw InputError("scenario.toml", "bad lane");
    if (i == 7) throw std::runtime_error("internal");
    return "ok";
  };
  try {
    run_batch(10, o, fails);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "scenario.toml: bad lane");
  }
  auto internal = [](std::size_t i) -> std::string {
    if (i == 2) throw std::runtime_error("internal");
    return "ok";
  };
  EXPECT_THROW(run_batch(5, o, internal), std::runtime_error);
}

TEST(Batch, WorkerCount) {
  EXPECT_EQ(worker_count(3, 10), 3);
  EXPECT_EQ(worker_count(8, 2), 2);
  EXPECT_EQ(worker_count(4, 0), 1);
  EXPECT_GE(worker_count(0, 1000), 1);
}

}  // namespace
}  // namespace dvp::pipeline
