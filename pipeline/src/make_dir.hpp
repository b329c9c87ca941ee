#pragma once
// The output folder of a sweep or a tuner, made with its parents.
#include <filesystem>

namespace dvp::pipeline {

// Creates `dir` (and its parents) unless it is a folder already; an InputError naming
// it if it cannot be made or is a file.
void make_dir(const std::filesystem::path& dir);

}  // namespace dvp::pipeline
