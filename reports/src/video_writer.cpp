// VideoWriter: the temporary file, the rename into place and the clean-up, around the
// encoder of the video plugin (video_plugin.hpp), opened on first use.
#include "dvp/reports/video_writer.hpp"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/plugin.hpp"
#include "video_plugin.hpp"

namespace dvp::reports {
namespace fs = std::filesystem;

namespace {

constexpr const char* kPluginFile = "libdvp_video.so";

const VideoPlugin& plugin() {
  return loaded_plugin<VideoPlugin>(kPluginFile, "video encoding", "dvp_video_plugin",
                                    kVideoPluginAbi);
}

}  // namespace

bool encoder_available(VideoCodec codec) { return plugin().encoder_available(codec); }
std::string libav_versions() { return plugin().versions(); }
void set_libav_logging(bool verbose) { plugin().set_logging(verbose); }

struct VideoWriter::Impl {
  fs::path target;                   // as given (for messages)
  OutputTarget output;               // where the bytes go (links followed)
  std::optional<TemporaryFile> tmp;  // the file being encoded into
  std::unique_ptr<VideoEncoder> encoder;
  int width = 0;
  int height = 0;
  int frames = 0;
  bool finished = false;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(target.string(), what); }
};

VideoWriter::VideoWriter(const fs::path& file, int width, int height, const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.target = file;
  validate(options);
  if (width <= 0 || height <= 0)
    m.fail(fmt::format("cannot encode frames of {}x{} pixels", width, height));
  m.width = width;
  m.height = height;
  const VideoPlugin& codecs = plugin();
  if (!codecs.encoder_available(options.codec)) {
    m.fail(fmt::format(
        "cannot encode: this FFmpeg build has no {} encoder (install libavcodec with {})",
        encoder_name(options.codec), encoder_name(options.codec)));
  }
  // A folder, a missing folder: InputError. A device or FIFO (-o /dev/null) cannot take
  // the muxer's seeks: the video is made in the temporary folder and copied into it.
  m.output = resolve_output(file);
  m.tmp.emplace(m.output.write_through
                    ? fs::temp_directory_path() /
                          fmt::format("dvp-video-{}", temporary_name_for(file).filename().string())
                    : temporary_name_for(m.output.path));
  m.encoder = codecs.open(m.tmp->path().string(), file.string(), width, height, options);
}

VideoWriter::~VideoWriter() = default;
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;

void VideoWriter::push(const image::Image& image) {
  if (!impl_ || impl_->finished) throw std::logic_error("VideoWriter::push after close()");
  Impl& m = *impl_;
  if (image.width != m.width || image.height != m.height ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument(fmt::format("VideoWriter::push: frame is {}x{}, the video is {}x{}",
                                            image.width, image.height, m.width, m.height));
  }
  m.encoder->push(image);
  ++m.frames;
}

void VideoWriter::close() {
  if (!impl_ || impl_->finished) return;
  Impl& m = *impl_;
  try {
    if (m.frames == 0) m.fail("cannot write a video without frames");
    m.encoder->finish();
    m.encoder.reset();
    if (m.output.write_through) {
      copy_bytes_into(m.tmp->path(), m.output.path, m.target);
    } else {
      std::error_code ec;
      if (!m.tmp->commit(m.output.path, ec))
        m.fail(fmt::format("cannot write: rename failed ({})", ec.message()));
    }
    m.tmp.reset();
    m.finished = true;
  } catch (...) {
    // Nothing half-written: drop the temporary file now, not at destruction.
    m.encoder.reset();
    m.tmp.reset();
    m.finished = true;
    throw;
  }
}

int VideoWriter::frames_pushed() const { return impl_ ? impl_->frames : 0; }
int VideoWriter::encoded_width() const { return impl_ ? impl_->width + (impl_->width & 1) : 0; }
int VideoWriter::encoded_height() const { return impl_ ? impl_->height + (impl_->height & 1) : 0; }

}  // namespace dvp::reports
