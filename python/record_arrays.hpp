#pragma once
// A run record seen from Python: the record itself (shared, never copied) and its
// per-step values as numpy arrays, each built once on first access and then handed out
// as the same read-only array (a notebook reading rec.speed in a loop costs nothing).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "dvp/record/record.hpp"

namespace dvp::python {

class Record {
 public:
  explicit Record(record::RunRecord run)
      : run_(std::make_shared<const record::RunRecord>(std::move(run))) {}
  const record::RunRecord& run() const { return *run_; }
  // The array called `name` (see bind_record for the list), built on first use.
  pybind11::object array(const std::string& name);

 private:
  pybind11::object build(const std::string& name);
  std::shared_ptr<const record::RunRecord> run_;
  pybind11::dict cache_;
};

void bind_record(pybind11::module_& m);

}  // namespace dvp::python
