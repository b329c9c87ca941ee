// `dvp tune SPEC.toml --evaluate POINTS.csv|-` (pipeline/tune_evaluate.hpp): the weight
// sets of a points file or a pipe, scored a batch at a time.
#include <fmt/format.h>
#include <unistd.h>

#include <istream>
#include <sstream>

#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/tune_evaluate.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

// A folder removed with everything in it when this goes out of scope: where --evaluate
// without -o writes the spec's generated scenarios.
struct ScratchFolder {
  fs::path path;
  ~ScratchFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

void evaluate_points(const fs::path& spec_file, TuneEvaluateOptions options,
                     const std::string& points, std::istream& piped_input,
                     const std::function<void(const std::string&)>& print) {
  const TuneSpec spec = load_tune_spec(spec_file);
  if (ranks().size > 1) {
    throw InputError("--evaluate", "scores in one process (use --jobs), not under mpirun");
  }
  const bool piped = points == "-";
  const std::string where = piped ? "-" : points;
  std::istringstream file_lines;
  if (!piped) file_lines.str(read_whole_file(points, "points file"));
  std::istream& in = piped ? piped_input : file_lines;
  ScratchFolder scratch;
  if (options.out_dir.empty()) {
    scratch.path = fs::temp_directory_path() / fmt::format("dvp-evaluate-{}", ::getpid());
    options.out_dir = scratch.path;
  }
  TuneEvaluator evaluator(spec, options);
  std::string line;
  std::size_t line_number = 0;
  if (!std::getline(in, line))
    throw InputError(where, "empty: expected a header line of weight names, then weight sets");
  ++line_number;
  const std::vector<std::string> names = parse_points_header(line, where, spec, options.unit);
  std::vector<std::vector<std::vector<double>>> batches(1);
  std::size_t point = 0, rows = 0;
  bool header_printed = false;
  const auto answer = [&](const std::vector<std::vector<double>>& batch) {
    if (batch.empty()) return;
    const auto scores = evaluator.evaluate(names, batch);
    std::string text = header_printed ? std::string() : evaluation_csv_header();
    header_printed = true;
    for (const auto& s : scores) text += evaluation_csv_row(point++, s);
    print(text);
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      if (piped) {
        answer(batches.back());
        batches.back().clear();
      } else if (!batches.back().empty()) {
        batches.emplace_back();
      }
      continue;
    }
    batches.back().push_back(parse_points_row(line, where, line_number, names, options.unit));
    ++rows;
  }
  if (rows == 0) throw InputError(where, "no weight sets after the header line");
  for (const auto& b : batches) answer(b);
}

}  // namespace dvp::pipeline
