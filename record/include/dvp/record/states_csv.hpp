#pragma once
// `dvp import csv`: initial states from another tool's log (a plain CSV) as a scenario
// file `dvp run` accepts. Read-only interop: nothing is ever written back to CSV.
//
// The CSV has a header line naming its columns, in any order; blank lines and lines
// starting with '#' are skipped. Columns (SI units, as in scenario files):
//   id      required, unique, not empty
//   kind    required: mev or hdv
//   x       required: m along the road
//   speed   required: m/s along the heading
//   lane    lane index (0 = the lowest y) or
//   y       m across the road; each row gives exactly one of the two (the other empty)
//   heading optional: rad from +x (default 0)
//   mode    optional: cooperative (default) or non_cooperative, MEVs only
//   length_m, width_m  optional: the vehicle's size (defaults 4.0 and 1.8)
// Any other column is refused (a misspelt column would otherwise be silently dropped).
// The road, duration and name are not in the CSV; they come from StatesCsvOptions.
#include <cstddef>
#include <string>

#include "dvp/record/scenario.hpp"

namespace dvp::record {

struct StatesCsvOptions {
  std::string name;  // the scenario's name (the CLI's default: the CSV's file stem)
  int lanes = 3;
  double lane_width_m = 2.5;
  double duration_s = 6.0;
};

struct ConvertedScenario {
  std::string toml_text;  // the scenario file, as written
  Scenario scenario;      // toml_text parsed back by parse_scenario_text
};

// Throws InputError "FILE:LINE: problem" (`where` names the CSV) for a missing or
// unknown column, a row with the wrong number of fields, a number that is not finite or
// outside the scenario limits, an unknown kind or mode, a duplicate id, a lane off the
// road or a row with both or neither of lane and y; and the scenario loader's error for
// what only the whole scenario shows (vehicles overlapping at t = 0).
ConvertedScenario convert_states_csv(const std::string& csv_text, const std::string& where,
                                     const StatesCsvOptions& options);

}  // namespace dvp::record
