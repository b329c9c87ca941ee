#pragma once
// PNG sequences (`dvp frames`): frame-00000.png, frame-00001.png, ... in one folder,
// each written atomically with a fast zlib level (default-level PNG costs ~20x a Cairo
// frame: docs/design.md#known-constraints).
#include <filesystem>
#include <memory>
#include <string>

#include "dvp/base/staged_folder.hpp"
#include "dvp/image/image.hpp"

namespace dvp::reports {

inline constexpr int kFastPngLevel = 1;

// "frame-00042.png"
std::string sequence_file_name(int index);

// The frames go into a staging folder and appear in the target together at finish()
// (staged_folder.hpp): a sequence that fails part-way (a full disk, an error, Ctrl-C)
// leaves the folder as it was, without a partial set.
class PngSequenceWriter {
 public:
  // Creates `folder` (and parents) if needed; throws InputError if it cannot, or if it
  // exists and is not a folder. zlib_level 0..9.
  explicit PngSequenceWriter(std::filesystem::path folder, int zlib_level = kFastPngLevel);
  // Writes the next frame; returns where it will be once finish() is done:
  // folder/frame-NNNNN.png.
  std::filesystem::path push(const image::Image& frame);
  // Call after the last push(): moves the frames into the folder, then removes the
  // frame-NNNNN.png files (that name pattern only, nothing else in the folder) numbered
  // beyond this sequence, left by an earlier, longer one. Returns how many it removed.
  int finish();
  int frames_written() const { return next_; }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  int zlib_level_;
  std::unique_ptr<StagedFolder> staged_;
  int next_ = 0;
};

}  // namespace dvp::reports
