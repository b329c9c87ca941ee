#include "dvp/pipeline/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "dvp/base/error.hpp"
#include "dvp/base/worker_pool.hpp"
#include "dvp/pipeline/ranks.hpp"

namespace dvp::pipeline {

namespace {

struct ItemError {
  std::size_t item = 0;
  bool input = false;  // an InputError: exit code 2, not 1
  std::string message;
};

ItemError error_of(std::size_t item, const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return {item, true, x.what()};
  } catch (const std::exception& x) {
    return {item, false, x.what()};
  } catch (...) {
    return {item, false, "unknown exception"};
  }
}

[[noreturn]] void throw_error(const ItemError& e) {
  if (e.input) throw InputError(InputError::Relayed{}, e.message);
  throw std::runtime_error(e.message);
}

}  // namespace

int worker_count(int jobs, std::size_t items) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t want = static_cast<std::size_t>(jobs > 0 ? jobs : cores);
  return static_cast<int>(std::max<std::size_t>(1, std::min(want, items)));
}

std::vector<std::string> run_batch(
    std::size_t count, const BatchOptions& options,
    const std::function<std::string(std::size_t)>& work,
    const std::function<void(std::size_t, const std::string&)>& done) {
  const Ranks me = ranks();
  const auto size = static_cast<std::size_t>(me.size);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < count; ++i) {
    if ((options.first + i) % size == static_cast<std::size_t>(me.rank)) mine.push_back(i);
  }
  std::vector<std::string> results(count);
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::optional<ItemError> error;
  // After an error the items left are skipped: the batch throws the first by item number.
  parallel_for(mine.size(), worker_count(options.jobs, mine.size()), [&](int, std::size_t k) {
    if (stop) return;
    const std::size_t i = mine[k];
    try {
      std::string result = work(i);
      std::lock_guard lock(mutex);
      if (done) done(i, result);
      results[i] = std::move(result);
    } catch (...) {
      ItemError e = error_of(i, std::current_exception());
      std::lock_guard lock(mutex);
      if (!error || e.item < error->item) error = std::move(e);
      stop = true;
    }
  });
  if (size == 1) {
    if (error) throw_error(*error);
    return results;
  }
  // Every rank learns every result and every rank's first error.
  nlohmann::json out = nlohmann::json::object();
  if (error) {
    out["error"] = {{"item", error->item}, {"input", error->input}, {"message", error->message}};
  } else {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i : mine) list.push_back(results[i]);
    out["results"] = std::move(list);
  }
  const std::vector<std::string> gathered = allgather(out.dump());
  std::optional<ItemError> first;
  std::vector<nlohmann::json> parts;
  for (const auto& text : gathered) {
    parts.push_back(nlohmann::json::parse(text));
    const auto& part = parts.back();
    if (part.contains("error")) {
      ItemError e{part["error"]["item"].get<std::size_t>(), part["error"]["input"].get<bool>(),
                  part["error"]["message"].get<std::string>()};
      if (!first || e.item < first->item) first = std::move(e);
    }
  }
  if (first) throw_error(*first);
  for (std::size_t r = 0; r < size; ++r) {
    const auto& list = parts[r]["results"];
    std::size_t k = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if ((options.first + i) % size == r) results[i] = list.at(k++).get<std::string>();
    }
  }
  return results;
}

}  // namespace dvp::pipeline
