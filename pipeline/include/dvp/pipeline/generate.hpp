#pragma once
// `dvp generate` as a library call: random scenario files (IV.B.1, drawn by
// record::generate_scenario; the ranges are in record/include/dvp/record/generate.hpp), with the
// trivial ones skipped: "Scenarios which resulted in almost no cost overall at the first
// attempt were skipped over, as they would not result in useful learning of cost
// function weights."
//
// Candidates 0, 1, 2, ... under the seed are drawn in order; each is simulated (one
// thread each, `jobs` candidates at a time and, under mpirun, over the ranks: batch.hpp;
// the result does not depend on either) and kept when its outcome score (IV.B.2:
// collision cost + halting cost eq. 7) is at least kTrivialScore. The file of candidate
// i is named gen_<seed>_<i>.toml and its bytes depend on (seed, i) only, so the first
// k files are the same whatever the count.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "dvp/record/generate.hpp"

namespace dvp::pipeline {

// "Almost no cost overall": below 0.5. With the default weights (halting 0.1 per
// (m/s)^2, eq. 7; a collision with an HDV costs 579 x (dv^2 + v_min^2 / 4), eq. 2) a
// score under 0.5 means no collision with an HDV and a total squared speed change of
// under 5 (m/s)^2 over all MEVs, e.g. one MEV easing off by 2 m/s: little for the
// weights to learn from. Measured with the default weights on the first 20 candidates
// of seeds 1 and 2: the trivial ones (nothing in the way, or a small lane change) score
// 0.00-0.26, the others 0.82, 0.92, 1.08, 1.10, 1.12, 1.65, 1.84 and up to 1558 (hard
// braking, collisions); 0.5 sits in that gap, and 17 of the 40 were kept. The shipped
// use-cases score 0.02 (Fig. 1: the collision weights are zeroed and the cooperation
// keeps both MEVs' speed, so by this score it is trivial too), 0.70 (Fig. 2), 8.22
// (Fig. 4), 22.5 (Fig. 3, Fig. 5 offset) and 45.0 (Fig. 5 symmetric).
inline constexpr double kTrivialScore = 0.5;

// Candidates drawn per file asked for, at most, before giving up.
inline constexpr std::uint64_t kMaxCandidatesPerFile = 50;
inline constexpr std::uint64_t kMaxCount = 100000;

struct GenerateOptions {
  std::uint64_t count = 10;
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;
  bool keep_trivial = false;  // write the first `count` candidates without simulating
  record::GeneratorStyle style = record::GeneratorStyle::kDefault;
  int jobs = 0;  // candidates simulated at once (0: all cores)
  // `dvp generate` keeps these at their defaults; tests move them.
  double trivial_score = kTrivialScore;
  std::uint64_t max_candidates_per_file = kMaxCandidatesPerFile;
};

struct GeneratedFile {
  std::filesystem::path file;
  std::uint64_t index = 0;  // the candidate's index under the seed
  bool scored = false;      // false with keep_trivial (not simulated)
  double score = 0.0;
  std::string toml_text;  // the file's bytes (every rank has them; rank 0 writes the file)
};

struct GenerateSummary {
  std::uint64_t written = 0;
  std::uint64_t candidates = 0;  // drawn in all
  std::uint64_t skipped = 0;     // trivial ones
};

// Writes `count` scenario files into out_dir (created if missing; each written
// atomically; under mpirun by rank 0 only), calling `written` after each, in order. InputError for
// a count outside 1..kMaxCount, an out_dir that is not a folder, or when max_candidates_per_file x
// count candidates give fewer than `count` non-trivial ones.
GenerateSummary generate_scenarios(const GenerateOptions& options,
                                   const std::function<void(const GeneratedFile&)>& written);

}  // namespace dvp::pipeline
