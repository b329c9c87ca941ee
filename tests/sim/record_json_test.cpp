#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dvp/base/error.hpp"
#include "dvp/sim/record.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::sim {
namespace {

RunRecord small_run() {
  Scenario sc;
  sc.name = "round-trip";
  sc.title = "a \"quoted\" <title>";
  sc.duration_s = 0.12;
  sc.weights = default_weights();
  sc.view = View{-5, 40, -1, 8.5};
  sc.vehicles.push_back({{"M1", VehicleKind::kMev, 4.0, 1.8}, {0, 1.25, 0, 15, 0, 0}});
  sc.vehicles.push_back({{"H1", VehicleKind::kHdv, 4.0, 1.8}, {22, 1.25, 0, 0, 0, 0}});
  return simulate(sc, {1});
}

std::string error_of(const std::string& text) {
  try {
    parse_run(text, "run.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordJson, RoundTripsExactly) {
  const auto r = small_run();
  const auto text = to_json_text(r);
  const auto back = parse_run(text, "run.json");
  EXPECT_EQ(back, r);
  EXPECT_EQ(to_json_text(back), text);
}

TEST(RecordJson, WritesAtomicallyAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "dvp_record_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "run.json";
  write_run(small_run(), file);
  EXPECT_EQ(read_run(file), small_run());
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "run.json");
}

TEST(RecordJson, WrongSchema) {
  auto text = to_json_text(small_run());
  text.replace(text.find("dvpsim.run/1"), 12, "dvpsim.run/9");
  EXPECT_NE(error_of(text).find("expected \"dvpsim.run/1\""), std::string::npos);
}

TEST(RecordJson, TruncatedFile) {
  const auto text = to_json_text(small_run());
  EXPECT_NE(error_of(text.substr(0, text.size() / 2)).find("not valid JSON"), std::string::npos);
}

TEST(RecordJson, NonNumberNamesTheField) {
  auto text = to_json_text(small_run());
  const auto at = text.find("\"speed\":", text.find("\"steps\""));
  const auto end = text.find(',', at);
  text.replace(at, end - at, "\"speed\":null");
  EXPECT_NE(error_of(text).find("steps[0].vehicles[0].speed: expected a number"), std::string::npos) << error_of(text);
}

TEST(RecordJson, MissingFile) {
  EXPECT_THROW(read_run("/nonexistent/run.json"), InputError);
}

}  // namespace
}  // namespace dvp::sim
