#pragma once
// A scenario given as a Python dict, written as the TOML text of a scenario file (the
// shape scenarios.md describes: {"name": ..., "road": {...}, "vehicles": [{...}, ...]}),
// so it is parsed and checked exactly as a file is.
#include <pybind11/pybind11.h>

#include <string>

namespace dvp::python {

// Top-level values first, then each table as [key] and each list of dicts as [[key]];
// deeper values inline. str, int, float, bool, dict, list and tuple only: anything else
// is a TypeError naming its key path.
std::string toml_from_dict(const pybind11::dict& scenario);

}  // namespace dvp::python
