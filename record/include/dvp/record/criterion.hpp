#pragma once
// An acceptance criterion as a scenario file declares it (an [[expect]] table) and a run
// record carries it: a kind, the paper's words it stands for, and the fields the kind
// takes. The kinds and their fields are in kCriterionKinds (criterion_kinds.cpp); how
// each is measured on a run is in criteria.hpp.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace dvp::record {

// A field's value: a flag, a number (integers too), a word, or a list of vehicle ids.
using CriterionValue = std::variant<bool, double, std::string, std::vector<std::string>>;

struct Criterion {
  std::string kind;   // "passes", "trajectory", ...
  std::string paper;  // the paper's section and, briefly, what it says
  std::map<std::string, CriterionValue, std::less<>> fields;  // every other key
  // Not empty: a known deviation, what the model does instead. `dvp check` and the tests
  // then expect the criterion to fail, and report it once it holds, so the note is
  // removed when the model is fixed (docs/results/fidelity.md lists them).
  std::string open;

  bool has(std::string_view key) const { return fields.find(key) != fields.end(); }
  // A field's value, or `fallback` when the criterion does not set it (the kind's
  // table guarantees the type of any field it does set).
  double number(std::string_view key, double fallback = 0.0) const;
  bool flag(std::string_view key, bool fallback) const;
  std::string word(std::string_view key) const;
  // A list of ids, or one id in a list: "vehicle" and "vehicles" read alike.
  std::vector<std::string> ids(std::string_view key) const;
  friend bool operator==(const Criterion&, const Criterion&) = default;
};

enum class FieldType {
  kFlag,     // true / false
  kNumber,   // finite
  kInteger,  // a step or a lane, >= 0
  kWord,     // one of FieldSpec::words
  kId,       // a vehicle of the scenario
  kIds,      // a non-empty list of vehicles of the scenario
};

struct FieldSpec {
  const char* key;
  FieldType type;
  bool required = false;
  std::vector<const char*> words = {};  // kWord: the values allowed
  bool mevs_only = false;               // kId, kIds: the vehicles must be MEVs
  bool lane = false;                    // kInteger: a lane of the road
};

struct KindSpec {
  const char* kind;
  const char* summary;  // one line for docs and error messages
  std::vector<FieldSpec> fields;
  bool bounded = false;  // measured against `min` and/or `max`, at least one of them set
};

// Every kind, in the order the docs list them.
const std::vector<KindSpec>& criterion_kinds();
const KindSpec* criterion_kind(std::string_view kind);  // nullptr for an unknown kind
const FieldSpec* criterion_field(const KindSpec& kind, std::string_view key);
// "kind, paper, vehicle, step, ..." for messages.
std::string criterion_keys(const KindSpec& kind);

}  // namespace dvp::record
