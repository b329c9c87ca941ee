// The resume cache of `dvp tune` (tune_cache.hpp).
#include "tune_cache.hpp"

#include <fmt/format.h>

#include <exception>
#include <nlohmann/json.hpp>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/digest.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "run_inputs.hpp"
#include "side_json.hpp"
#include "tune_objective.hpp"

namespace dvp::pipeline::tune_cache {
namespace fs = std::filesystem;

namespace {

// Version 3: with a digest of the entries (version 2: without; version 1: runs keyed by
// the tuned weights' values only).
constexpr const char* kCacheSchema = "dvpsim.tune-cache/3";

// Of the spec hash and every entry, so a result edited by hand is refused on resume.
std::string entries_digest(const std::string& spec_hash, const Entries& entries) {
  return digest_hex(spec_hash + "\n" + nlohmann::json(entries).dump());
}

}  // namespace

std::string spec_hash(const TuneSpec& spec, const TuneOptions& options) {
  std::string inputs = spec.text + "\n--\n" + load_options_text(options.load);
  for (const auto* set : {&spec.training, &spec.validation}) {
    for (const auto& f : set->files)
      inputs +=
          "\n--\n" + f.string() + "\n" + read_whole_file(f, "scenario file", kMaxTomlFileBytes);
  }
  return digest_hex(inputs);
}

Entries read_cache(const fs::path& file, const std::string& spec_hash) {
  try {
    const auto j = read_side_json(file, "tune cache");
    if (j.at("schema") != kCacheSchema) {
      throw InputError(file.string(),
                       fmt::format("schema {}, not {}: written by another dvp version; use a "
                                   "fresh folder or drop --resume",
                                   j.at("schema").dump(), kCacheSchema));
    }
    if (j.at("spec_hash") != spec_hash) {
      throw InputError(file.string(),
                       "tuned with another spec, scenario file, --weights, --set, --max-work "
                       "or dvp version; use a fresh folder or drop --resume");
    }
    auto entries = j.at("entries").get<Entries>();
    for (const auto& [key, value] : entries) {
      if (!tune_objective::parse_score(value))
        throw InputError(file.string(),
                         fmt::format("entry {}: not a run's result: {}", nlohmann::json(key).dump(),
                                     nlohmann::json(value).dump()));
    }
    // A well-formed result edited by hand (a lower score, fewer collisions).
    if (j.at("digest") != entries_digest(spec_hash, entries)) {
      throw InputError(file.string(),
                       "its entries do not match their digest (edited?); use a fresh folder "
                       "or drop --resume");
    }
    return entries;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string(), fmt::format("not a dvp tune cache: {}", e.what()));
  }
}

void write_cache(const fs::path& file, const std::string& spec_hash, const Entries& entries) {
  nlohmann::json j;
  j["schema"] = kCacheSchema;
  j["spec_hash"] = spec_hash;
  j["entries"] = entries;
  j["digest"] = entries_digest(spec_hash, entries);
  write_file_atomically(file, j.dump(1) + "\n");
}

}  // namespace dvp::pipeline::tune_cache
