#pragma once
// DIR/cache.json of `dvp tune` (pipeline/tune.hpp): every run's score by scenario and
// weight values, so --resume takes them instead of simulating again, valid only for
// the same inputs and refused when edited.
#include <filesystem>
#include <map>
#include <string>

#include "dvp/pipeline/tune.hpp"

namespace dvp::pipeline::tune_cache {

using Entries = std::map<std::string, std::string>;

// The digest of what a cache is valid for: the same spec text, scenario files, start
// weights, command-line loading and dvp version (generated scenarios follow from the
// spec).
std::string spec_hash(const TuneSpec& spec, const TuneOptions& options);

// The entries of `file`, written for `spec_hash`; InputError naming the file for
// another schema or spec hash, an entry that is not a run's result, or entries that
// do not match their digest.
Entries read_cache(const std::filesystem::path& file, const std::string& spec_hash);

void write_cache(const std::filesystem::path& file, const std::string& spec_hash,
                 const Entries& entries);

}  // namespace dvp::pipeline::tune_cache
