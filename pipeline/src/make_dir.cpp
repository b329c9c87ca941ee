#include "make_dir.hpp"

#include <fmt/format.h>

#include <system_error>

#include "dvp/base/error.hpp"

namespace dvp::pipeline {

void make_dir(const std::filesystem::path& dir) {
  std::error_code ec, status_ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, status_ec)) {
    throw InputError(dir.string(), fmt::format("cannot create the output folder: {}",
                                               ec ? ec.message() : "exists and is not a folder"));
  }
}

}  // namespace dvp::pipeline
