// VideoWriter: RGBA frames -> swscale (BT.601 limited range yuv420p) -> libx264 or
// libvpx-vp9 -> MP4 (+faststart) or WebM, with FFmpeg's send_frame/receive_packet API.
#include "dvp/reports/video_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/avutil.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"

namespace dvp::reports {
namespace fs = std::filesystem;

namespace {

std::string av_error_text(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

const char* muxer_name(VideoCodec codec) { return codec == VideoCodec::kH264 ? "mp4" : "webm"; }

std::string version_text(unsigned v) {
  return fmt::format("{}.{}.{}", AV_VERSION_MAJOR(v), AV_VERSION_MINOR(v), AV_VERSION_MICRO(v));
}

}  // namespace

const char* encoder_name(VideoCodec codec) {
  return codec == VideoCodec::kH264 ? "libx264" : "libvpx-vp9";
}
bool encoder_available(VideoCodec codec) {
  return avcodec_find_encoder_by_name(encoder_name(codec)) != nullptr;
}

std::string libav_versions() {
  return fmt::format("FFmpeg {} (libavcodec {}, libavformat {}, libavutil {}, libswscale {})",
                     av_version_info(), version_text(avcodec_version()),
                     version_text(avformat_version()), version_text(avutil_version()),
                     version_text(swscale_version()));
}

const std::vector<std::string>& x264_presets() {
  // x264_preset_names (x264.h), fastest first.
  static const std::vector<std::string> names{"ultrafast", "superfast", "veryfast", "faster", "fast",
                                              "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return names;
}

void validate(const VideoOptions& options) {
  if (options.fps <= 0 || options.fps > 1000) {
    throw InputError("--fps", fmt::format("expected a frame rate in 1..1000, got {}", options.fps));
  }
  const int max_crf = options.codec == VideoCodec::kH264 ? 51 : 63;
  if (options.crf < 0 || options.crf > max_crf) {
    throw InputError("--crf", fmt::format("expected 0..{} for {}, got {}", max_crf,
                                          encoder_name(options.codec), options.crf));
  }
  // Checked for VP9 too: the report encodes both from the same options.
  const auto& presets = x264_presets();
  if (std::find(presets.begin(), presets.end(), options.preset) == presets.end()) {
    throw InputError("--preset", fmt::format("unknown x264 preset '{}' (expected {})", options.preset,
                                             fmt::join(presets, ", ")));
  }
}

namespace {

// libav* and libx264 log on stderr, in several lines per problem (statistics at info
// level, an error and then the list of what was possible). The one-line-error promise
// needs them quiet: by default nothing is printed, and the last error line is kept (per
// thread, the thread that calls the encoder) to explain a failing call in the
// InputError. set_libav_logging(true) (dvp video/report --verbose) prints them again.
std::atomic<bool> libav_verbose{false};
thread_local std::string last_libav_error;

void libav_log(void* context, int level, const char* format, va_list args) {
  if (level <= AV_LOG_ERROR) {
    va_list copy;
    va_copy(copy, args);
    char text[512];
    std::vsnprintf(text, sizeof text, format, copy);
    va_end(copy);
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
    const AVClass* cls = context != nullptr ? *static_cast<AVClass**>(context) : nullptr;
    if (cls != nullptr && cls->item_name != nullptr) line = std::string(cls->item_name(context)) + ": " + line;
    if (!line.empty()) last_libav_error = escape_control(line);
  }
  if (libav_verbose) av_log_default_callback(context, level, format, args);
}

void install_libav_logging() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(libav_log); });
}

}  // namespace

void set_libav_logging(bool verbose) {
  install_libav_logging();
  libav_verbose = verbose;
  av_log_set_level(verbose ? AV_LOG_INFO : AV_LOG_ERROR);
}

struct VideoWriter::Impl {
  fs::path target;               // as given (for messages)
  OutputTarget output;           // where the bytes go (links followed)
  std::optional<TemporaryFile> tmp;  // the file being encoded into
  VideoOptions options;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int in_width = 0;
  int in_height = 0;
  int out_width = 0;
  int out_height = 0;
  std::vector<std::uint8_t> padded;  // only for odd sizes
  std::int64_t next_pts = 0;
  bool file_open = false;
  bool finished = false;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(target.string(), what); }

  void check(int ret, const char* doing) const {
    if (ret >= 0) return;
    std::string why = av_error_text(ret);
    if (!last_libav_error.empty()) why += fmt::format(" ({})", last_libav_error);
    last_libav_error.clear();
    fail(fmt::format("{} failed: {}", doing, why));
  }

  // Sends `f` (nullptr flushes) and writes every packet the encoder returns.
  void encode(const AVFrame* f) {
    check(avcodec_send_frame(encoder, f), "encoding a frame");
    for (;;) {
      const int ret = avcodec_receive_packet(encoder, packet);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      check(ret, "encoding a frame");
      if (packet->duration == 0) packet->duration = 1;  // one frame, in encoder time base
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing a packet");
    }
  }

  void release() {
    sws_freeContext(sws);
    sws = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (format != nullptr) {
      if (file_open) avio_closep(&format->pb);
      file_open = false;
      avformat_free_context(format);
      format = nullptr;
    }
  }

  ~Impl() {
    release();  // then `tmp` removes the file unless it was committed
  }
};

VideoWriter::VideoWriter(const fs::path& file, int width, int height, const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  install_libav_logging();
  last_libav_error.clear();
  Impl& m = *impl_;
  m.target = file;
  m.options = options;
  validate(options);
  if (width <= 0 || height <= 0)
    m.fail(fmt::format("cannot encode frames of {}x{} pixels", width, height));
  m.in_width = width;
  m.in_height = height;
  m.out_width = width + (width & 1);
  m.out_height = height + (height & 1);

  const AVCodec* codec = avcodec_find_encoder_by_name(encoder_name(options.codec));
  if (codec == nullptr) {
    m.fail(fmt::format(
        "cannot encode: this FFmpeg build has no {} encoder (install libavcodec with {})",
        encoder_name(options.codec), encoder_name(options.codec)));
  }
  // A folder, a missing folder: InputError. A device or FIFO (-o /dev/null) cannot take
  // the muxer's seeks: the video is made in the temporary folder and copied into it.
  m.output = resolve_output(file);
  m.tmp.emplace(m.output.write_through
                    ? fs::temp_directory_path() / fmt::format("dvp-video-{}", temporary_name_for(file).filename().string())
                    : temporary_name_for(m.output.path));
  const fs::path parent = m.tmp->path().parent_path();

  const std::string tmp_name = m.tmp->path().string();
  // The muxer is named explicitly: the temporary name has no usable extension.
  m.check(avformat_alloc_output_context2(&m.format, nullptr, muxer_name(options.codec),
                                         tmp_name.c_str()),
          "creating the muxer");
  m.format->flags |= AVFMT_FLAG_BITEXACT;  // no library version strings or timestamps

  m.encoder = avcodec_alloc_context3(codec);
  if (m.encoder == nullptr) throw std::bad_alloc();
  AVCodecContext* e = m.encoder;
  e->width = m.out_width;
  e->height = m.out_height;
  e->pix_fmt = AV_PIX_FMT_YUV420P;
  e->time_base = AVRational{1, options.fps};
  e->framerate = AVRational{options.fps, 1};
  e->gop_size = 2 * options.fps;  // a key frame every 2 s keeps seeking in the browser quick
  e->thread_count = 1;            // deterministic output
  e->flags |= AV_CODEC_FLAG_BITEXACT;
  // swscale's default RGB->YUV matrix is BT.601, limited range; say so in the stream.
  e->colorspace = AVCOL_SPC_SMPTE170M;
  e->color_range = AVCOL_RANGE_MPEG;
  e->color_primaries = AVCOL_PRI_BT709;
  e->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (options.codec == VideoCodec::kH264) {
    av_opt_set(e->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set_double(e->priv_data, "crf", options.crf, 0);
  } else {
    e->bit_rate = 0;  // constant quality
    av_opt_set_int(e->priv_data, "crf", options.crf, 0);
    av_opt_set(e->priv_data, "deadline", "good", 0);
    av_opt_set_int(e->priv_data, "cpu-used", 4, 0);
    av_opt_set_int(e->priv_data, "row-mt", 0, 0);
  }
  m.check(avcodec_open2(e, codec, nullptr),
          fmt::format("opening the {} encoder", codec->name).c_str());

  m.stream = avformat_new_stream(m.format, nullptr);
  if (m.stream == nullptr) throw std::bad_alloc();
  m.stream->time_base = e->time_base;
  m.stream->avg_frame_rate = e->framerate;
  m.check(avcodec_parameters_from_context(m.stream->codecpar, e), "copying the codec parameters");

  const int open_ret = avio_open(&m.format->pb, tmp_name.c_str(), AVIO_FLAG_WRITE);
  if (open_ret < 0) {
    m.fail(fmt::format("cannot write: {} (folder '{}')", av_error_text(open_ret), parent.string()));
  }
  m.file_open = true;
  AVDictionary* mux_options = nullptr;
  if (options.codec == VideoCodec::kH264) av_dict_set(&mux_options, "movflags", "+faststart", 0);
  const int header_ret = avformat_write_header(m.format, &mux_options);
  av_dict_free(&mux_options);
  m.check(header_ret, "writing the header");

  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (m.frame == nullptr || m.packet == nullptr) throw std::bad_alloc();
  m.frame->format = e->pix_fmt;
  m.frame->width = e->width;
  m.frame->height = e->height;
  m.check(av_frame_get_buffer(m.frame, 0), "allocating a frame");

  m.sws = sws_getContext(m.out_width, m.out_height, AV_PIX_FMT_RGBA, m.out_width, m.out_height,
                         AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP,
                         nullptr, nullptr, nullptr);
  if (m.sws == nullptr) m.fail("cannot create the RGBA -> yuv420p converter");
  if (m.out_width != m.in_width || m.out_height != m.in_height) {
    m.padded.resize(static_cast<std::size_t>(m.out_width) * m.out_height * 4);
  }
}

VideoWriter::~VideoWriter() = default;
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;

void VideoWriter::push(const render::Image& image) {
  if (!impl_ || impl_->finished) throw std::logic_error("VideoWriter::push after close()");
  Impl& m = *impl_;
  if (image.width != m.in_width || image.height != m.in_height ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument(fmt::format("VideoWriter::push: frame is {}x{}, the video is {}x{}",
                                            image.width, image.height, m.in_width, m.in_height));
  }
  const std::uint8_t* source = image.rgba.data();
  if (!m.padded.empty()) {
    // Repeat the last column and row into the padding.
    const std::size_t in_row = static_cast<std::size_t>(m.in_width) * 4;
    const std::size_t out_row = static_cast<std::size_t>(m.out_width) * 4;
    for (int y = 0; y < m.out_height; ++y) {
      const int sy = std::min(y, m.in_height - 1);
      std::uint8_t* dst = m.padded.data() + out_row * y;
      std::memcpy(dst, image.rgba.data() + in_row * sy, in_row);
      if (m.out_width != m.in_width) std::memcpy(dst + in_row, dst + in_row - 4, 4);
    }
    source = m.padded.data();
  }
  m.check(av_frame_make_writable(m.frame), "preparing a frame");
  const std::uint8_t* planes[1] = {source};
  const int strides[1] = {m.out_width * 4};
  sws_scale(m.sws, planes, strides, 0, m.out_height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  m.encode(m.frame);
}

void VideoWriter::close() {
  if (!impl_ || impl_->finished) return;
  Impl& m = *impl_;
  try {
    if (m.next_pts == 0) m.fail("cannot write a video without frames");
    m.encode(nullptr);
    m.check(av_write_trailer(m.format), "writing the trailer");
    m.check(avio_closep(&m.format->pb), "closing the file");
    m.file_open = false;
    m.release();
    if (m.output.write_through) {
      copy_bytes_into(m.tmp->path(), m.output.path, m.target);
    } else {
      std::error_code ec;
      if (!m.tmp->commit(m.output.path, ec)) m.fail(fmt::format("cannot write: rename failed ({})", ec.message()));
    }
    m.tmp.reset();
    m.finished = true;
  } catch (...) {
    // Nothing half-written: drop the temporary file now, not at destruction.
    m.release();
    m.tmp.reset();
    m.finished = true;
    throw;
  }
}

int VideoWriter::frames_pushed() const { return impl_ ? static_cast<int>(impl_->next_pts) : 0; }
int VideoWriter::encoded_width() const { return impl_ ? impl_->out_width : 0; }
int VideoWriter::encoded_height() const { return impl_ ? impl_->out_height : 0; }

}  // namespace dvp::reports
