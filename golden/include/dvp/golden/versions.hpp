#pragma once
// golden/baselines/VERSIONS: the versions of the libraries (and the font file) that drew
// the baselines. A failing check compares them with this machine's, because font and
// rasteriser versions move pixels (matplotlib's experience).
//
// Format: TOML, one string per key, e.g.  cairo = "1.16.0"  font_sha256 = "abdc...".
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace dvp::golden {

using Versions = std::map<std::string, std::string>;

// Throws InputError naming the file for a missing file or anything but key = "string".
Versions read_versions(const std::filesystem::path& file);
std::string format_versions(const Versions& versions);
void write_versions(const Versions& versions, const std::filesystem::path& file);

// One line per key whose value differs or that only one side has, e.g.
// "cairo: baselines drawn with 1.16.0, this machine has 1.18.0". Empty when equal.
std::vector<std::string> version_differences(const Versions& baselines, const Versions& machine);

// The lines of version_differences that can move the pixels of a case drawn by `backend`
// ("cairo" | "gl"): Mesa and the GL provider draw only the OpenGL frames.
std::vector<std::string> differences_for_backend(const std::vector<std::string>& differences,
                                                 std::string_view backend);

// Lower-case hex SHA-256 (FIPS 180-4) of bytes or of a file's content (InputError if the
// file cannot be read).
std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& file);

}  // namespace dvp::golden
