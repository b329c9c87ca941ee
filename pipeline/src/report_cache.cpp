#include "report_cache.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/digest.hpp"
#include "dvp/record/record.hpp"
#include "run_inputs.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCacheFile = "report-cache.json";

// The digest of the file this code was loaded from (the dvp program, or the Python
// module): a rebuild is another binary, whose pictures may differ. Empty if unreadable.
const std::string& binary_digest() {
  static const std::string digest = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&binary_digest), &info) == 0 || !info.dli_fname)
      return std::string();
    return file_digest_hex(info.dli_fname);
  }();
  return digest;
}

std::string scenario_text(const record::Scenario& sc) {
  record::RunRecord head;
  head.scenario = sc;
  return record::to_json_text(head);
}

std::string view_text(const std::optional<record::View>& v) {
  return v ? fmt::format("{} {} {} {}", v->x_min_m, v->x_max_m, v->y_min_m, v->y_max_m) : "none";
}

// Every option that changes a file of the folder or the page (run_report's), by value.
std::string options_text(const ReportOptions& o) {
  const render::FrameOptions& f = o.frame;
  const reports::VideoOptions& v = o.video;
  return fmt::format(
      "frame {}x{} view {} hdv_predictions {} readable {} hud {} trail {} title {}\n"
      "camera {} camera_view {} backend {}\n"
      "video codec {} fps {} crf {} preset {} threads {} webm {}\n"
      "key_frames {} thumbnail {} non_cooperative {} variant {} back {}\n",
      f.width_px, f.height_px, view_text(f.view), f.show_hdv_predictions, f.readable_marks, f.hud,
      f.trail_s, f.show_title, static_cast<int>(o.camera), view_text(o.camera_view),
      static_cast<int>(o.backend), static_cast<int>(v.codec), v.fps, v.crf, v.preset, v.threads,
      o.webm, o.key_frames, o.thumbnail_width_px, o.non_cooperative, o.variant, o.back_label);
}

// The files of a use-case's folder and their sizes, sorted (the cache record aside).
nlohmann::json folder_files(const fs::path& folder) {
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string rel = it->path().lexically_relative(folder).generic_string();
    if (rel != kCacheFile) files.emplace_back(rel, it->file_size(ec));
  }
  std::sort(files.begin(), files.end());
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [rel, size] : files) out.push_back({rel, size});
  return out;
}

}  // namespace

std::string use_case_key(const record::Scenario& scenario, const record::Scenario* non_cooperative,
                         const fs::path& scenario_file, const std::string& stem,
                         const ReportOptions& options,
                         const std::vector<std::pair<std::string, std::string>>& versions) {
  if (binary_digest().empty() || (options.golden && !options.golden_inputs)) return {};
  std::string text = fmt::format("{}\nbinary {}\n", dvp_version(), binary_digest());
  text += scenario_text(scenario);
  text += non_cooperative ? scenario_text(*non_cooperative) : "no non-cooperative run\n";
  text += fmt::format("file {}\nstem {}\n", scenario_file.generic_string(), stem);
  text += options_text(options);
  for (const auto& [name, version] : versions) text += fmt::format("{}: {}\n", name, version);
  text += options.golden ? options.golden_inputs(scenario_file) : "no golden check\n";
  return digest_hex(text);
}

std::optional<UseCaseResult> reused_use_case(const fs::path& out_dir, const std::string& stem,
                                             const std::string& key) {
  if (key.empty()) return std::nullopt;
  const fs::path folder = out_dir / stem;
  std::ifstream in(folder / kCacheFile, std::ios::binary);
  if (!in) return std::nullopt;
  // A cache record that is not as keep_use_case wrote it is no reason to stop: the
  // use-case is made anew.
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    if (j.is_discarded() || j.at("key") != key || j.at("files") != folder_files(folder) ||
        j.at("page") != file_digest_hex(out_dir / (stem + ".html")))
      return std::nullopt;
    UseCaseResult r;
    const auto& e = j.at("index");
    r.index = {e.at("row"),        e.at("moments"),      e.at("has_moments"),
               e.at("collisions"), e.at("lane_changes"), e.at("golden_failed")};
    r.outcome_line = j.at("outcome_line");
    r.reused = true;
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

void keep_use_case(const fs::path& out_dir, const std::string& stem, const std::string& key,
                   const UseCaseResult& result) {
  if (key.empty()) return;
  const reports::IndexEntry& e = result.index;
  const nlohmann::json j{{"key", key},
                         {"files", folder_files(out_dir / stem)},
                         {"page", file_digest_hex(out_dir / (stem + ".html"))},
                         {"index",
                          {{"row", e.row},
                           {"moments", e.moments},
                           {"has_moments", e.has_moments},
                           {"collisions", e.collisions},
                           {"lane_changes", e.lane_changes},
                           {"golden_failed", e.golden_failed}}},
                         {"outcome_line", result.outcome_line}};
  write_file_atomically(out_dir / stem / kCacheFile, j.dump(1) + "\n");
}

}  // namespace dvp::pipeline
