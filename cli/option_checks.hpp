#pragma once
// Command-line input is user input (docs/design.md#errors-and-outputs): every number an option
// takes is range-checked with a short message naming what was expected, and every
// parse error becomes one line "dvp: --flag: problem" with exit code 2.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <string>

namespace dvp::cli {

// A whole number in min..max (max defaults to the option type's largest value), written
// in decimal: "--threads: expected a whole number >= 0, got -1".
CLI::Validator whole_number(std::int64_t min, std::int64_t max);
template <class T>
CLI::Validator whole_number(T min) {
  return whole_number(static_cast<std::int64_t>(min),
                      static_cast<std::int64_t>(std::numeric_limits<T>::max()));
}

// A finite number in min..max: "--threshold: expected a finite number in 0..1, got nan".
CLI::Validator finite_number(double min, double max);

// Throws std::logic_error if an option of `app` or of one of its subcommands takes a
// number but has neither validator above: a new option cannot skip the range check.
void require_checked_numbers(CLI::App& app);

// The one line (without the "dvp: " prefix) for a parse error of `app`, e.g.
// "--threads: expected a whole number >= 0, got abc" or
// "--bogus: unexpected argument (see dvp run --help)". Control characters are escaped.
std::string parse_error_line(const CLI::App& app, const CLI::ParseError& error);

}  // namespace dvp::cli
