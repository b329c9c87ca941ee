#pragma once
// run.json's steps as text without a JSON tree: the same bytes nlohmann's dump(1) gives
// for the tree record_json.cpp would build (its shortest round-trip numbers, its
// indentation), written straight into a buffer. A step's tree is dozens of small
// allocations per vehicle; this is none once the buffer has grown.
#include <ostream>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"

namespace dvp::record::detail {

// Appends step `st` as the element of /steps it is in the whole document (its first line
// unindented, the rest two levels in). `spec_text` caches each vehicle's spec members
// between calls (a spec rarely changes between steps).
class StepText {
 public:
  void append(std::string& out, const StepRecord& st);

 private:
  std::vector<VehicleSpec> specs_;
  std::vector<std::string> spec_text_;
};

// Writes every step after its separator, as /steps holds them, in chunks of about a
// megabyte. With threads > 1 (0: every core) the chunks of a batch are made at once,
// then written in order, so the bytes are the same for any count.
void write_steps(std::ostream& out, const std::vector<StepRecord>& steps, int threads);

// A double as nlohmann prints it ("null" for NaN and infinities).
void append_number(std::string& out, double v);

}  // namespace dvp::record::detail
