#pragma once
// The JSON files beside a sweep or a tune (sweep.json, cache.json), read whole but with a
// bound on the values they hold: a tree costs up to 80 bytes a value, so 64 MiB of "{},"
// would take 2 GB where the file's own few values per run take far less
// (docs/scenarios.md#memory). A sweep's manifest holds about 5 values per run (at most
// kMaxSweepRuns runs), a tune's cache 2 per entry of at least 50 bytes.
#include <fmt/format.h>

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"

namespace dvp::pipeline {

inline constexpr std::size_t kMaxSideJsonValues = std::size_t{1} << 22;

// Counts a document's values without building it (nlohmann's SAX interface), stopping at
// the first past the bound; a parse error is left to the parse that follows.
class SideJsonCounter {
 public:
  bool null() { return more(); }
  bool boolean(bool) { return more(); }
  bool number_integer(nlohmann::json::number_integer_t) { return more(); }
  bool number_unsigned(nlohmann::json::number_unsigned_t) { return more(); }
  bool number_float(nlohmann::json::number_float_t, const std::string&) { return more(); }
  bool string(std::string&) { return more(); }
  bool binary(nlohmann::json::binary_t&) { return more(); }
  bool start_object(std::size_t) { return more(); }
  bool key(std::string&) { return true; }
  bool end_object() { return true; }
  bool start_array(std::size_t) { return more(); }
  bool end_array() { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    return false;
  }
  bool too_many() const { return values_ > kMaxSideJsonValues; }

 private:
  bool more() { return ++values_ <= kMaxSideJsonValues; }
  std::size_t values_ = 0;
};

// `file`'s JSON (read_whole_file's checks, `what` naming its kind); InputError naming the
// file past kMaxSideJsonValues values, nlohmann's parse_error when it is not JSON.
inline nlohmann::json read_side_json(const std::filesystem::path& file, const char* what) {
  const std::string text = read_whole_file(file, what, kMaxSideJsonBytes);
  SideJsonCounter counter;
  nlohmann::json::sax_parse(text, &counter);
  if (counter.too_many()) {
    throw InputError(file.string(), fmt::format("more than {} JSON values: not a {} dvp writes",
                                                kMaxSideJsonValues, what));
  }
  return nlohmann::json::parse(text);
}

}  // namespace dvp::pipeline
