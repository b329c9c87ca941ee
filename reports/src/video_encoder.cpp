// The video plugin (video_plugin.hpp): RGBA frames -> yuv420p (rgba_to_yuv.hpp) ->
// libx264 (frame threads) or libvpx-vp9 -> MP4 (+faststart) or WebM, with FFmpeg's
// send_frame/receive_packet API, into the file dvp names.
#include <fmt/format.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/avutil.h>
#include <libavutil/opt.h>
}

#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "rgba_to_yuv.hpp"
#include "video_plugin.hpp"

namespace dvp::reports {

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

bool available(VideoCodec codec) {
  return avcodec_find_encoder_by_name(encoder_name(codec)) != nullptr;
}

std::string versions() {
  return fmt::format("FFmpeg {} (libavcodec {}, libavformat {}, libavutil {})", av_version_info(),
                     version_text(avcodec_version()), version_text(avformat_version()),
                     version_text(avutil_version()));
}

}  // namespace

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
    if (cls != nullptr && cls->item_name != nullptr)
      line = std::string(cls->item_name(context)) + ": " + line;
    if (!line.empty()) last_libav_error = escape_control(line);
  }
  if (libav_verbose) av_log_default_callback(context, level, format, args);
}

void install_libav_logging() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(libav_log); });
}

}  // namespace

void set_logging(bool verbose) {
  install_libav_logging();
  libav_verbose = verbose;
  av_log_set_level(verbose ? AV_LOG_INFO : AV_LOG_ERROR);
}

class LibavEncoder final : public VideoEncoder {
 public:
  LibavEncoder(const std::string& file, const std::string& target, int width, int height,
               const VideoOptions& options);
  ~LibavEncoder() override { release(); }
  LibavEncoder(const LibavEncoder&) = delete;
  LibavEncoder& operator=(const LibavEncoder&) = delete;

  void push(const image::Image& image) override;
  void finish() override;

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(target_, what); }
  void check(int ret, const char* doing) const {
    if (ret >= 0) return;
    std::string why = av_error_text(ret);
    if (!last_libav_error.empty()) why += fmt::format(" ({})", last_libav_error);
    last_libav_error.clear();
    fail(fmt::format("{} failed: {}", doing, why));
  }
  void set_up(const std::string& file, int width, int height, const VideoOptions& options);
  void encode(const AVFrame* f);
  void release();

  std::string target_;  // as given (for messages)
  int in_width_ = 0, in_height_ = 0;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* encoder_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  std::int64_t next_pts_ = 0;
  bool file_open_ = false;
};

LibavEncoder::LibavEncoder(const std::string& file, const std::string& target, int width,
                           int height, const VideoOptions& options)
    : target_(target), in_width_(width), in_height_(height) {
  // A constructor that throws runs no destructor: what set_up() allocated before it failed
  // (the muxer, the encoder and its library's state) is freed here.
  try {
    set_up(file, width, height, options);
  } catch (...) {
    release();
    throw;
  }
}

void LibavEncoder::set_up(const std::string& file, int width, int height,
                          const VideoOptions& options) {
  install_libav_logging();
  last_libav_error.clear();
  const AVCodec* codec = avcodec_find_encoder_by_name(encoder_name(options.codec));
  if (codec == nullptr) {
    fail(fmt::format(
        "cannot encode: this FFmpeg build has no {} encoder (install libavcodec with {})",
        encoder_name(options.codec), encoder_name(options.codec)));
  }
  // The muxer is named explicitly: the temporary name has no usable extension.
  check(avformat_alloc_output_context2(&format_, nullptr, muxer_name(options.codec), file.c_str()),
        "creating the muxer");
  format_->flags |= AVFMT_FLAG_BITEXACT;  // no library version strings or timestamps

  encoder_ = avcodec_alloc_context3(codec);
  if (encoder_ == nullptr) throw std::bad_alloc();
  AVCodecContext* e = encoder_;
  e->width = width + (width & 1);
  e->height = height + (height & 1);
  e->pix_fmt = AV_PIX_FMT_YUV420P;
  e->time_base = AVRational{1, options.fps};
  e->framerate = AVRational{options.fps, 1};
  e->gop_size = 2 * options.fps;  // a key frame every 2 s keeps seeking in the browser quick
  // A fixed count of frame threads: deterministic bytes for that count (video_writer.hpp).
  e->thread_count = encoder_threads(options);
  e->thread_type = FF_THREAD_FRAME;
  e->flags |= AV_CODEC_FLAG_BITEXACT;
  // rgba_to_yuv420's matrix is BT.601, limited range; say so in the stream.
  e->colorspace = AVCOL_SPC_SMPTE170M;
  e->color_range = AVCOL_RANGE_MPEG;
  e->color_primaries = AVCOL_PRI_BT709;
  e->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (format_->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (options.codec == VideoCodec::kH264) {
    av_opt_set(e->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set_double(e->priv_data, "crf", options.crf, 0);
    // x264's AVX-512 code makes the bytes depend on what the process did before (two
    // encodes of the same frames in one process differ, whatever the thread count): on a
    // CPU that has it, x264 is held to AVX2, which such a CPU always has.
    if (__builtin_cpu_supports("avx512f")) av_opt_set(e->priv_data, "x264-params", "asm=AVX2", 0);
  } else {
    e->bit_rate = 0;  // constant quality
    av_opt_set_int(e->priv_data, "crf", options.crf, 0);
    av_opt_set(e->priv_data, "deadline", "good", 0);
    av_opt_set_int(e->priv_data, "cpu-used", 4, 0);
    // Tile columns on the threads (fixed by the count); row-mt stays off.
    av_opt_set_int(e->priv_data, "row-mt", 0, 0);
  }
  check(avcodec_open2(e, codec, nullptr),
        fmt::format("opening the {} encoder", codec->name).c_str());

  stream_ = avformat_new_stream(format_, nullptr);
  if (stream_ == nullptr) throw std::bad_alloc();
  stream_->time_base = e->time_base;
  stream_->avg_frame_rate = e->framerate;
  check(avcodec_parameters_from_context(stream_->codecpar, e), "copying the codec parameters");

  const int open_ret = avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE);
  if (open_ret < 0) {
    fail(fmt::format("cannot write: {} (folder '{}')", av_error_text(open_ret),
                     std::filesystem::path(file).parent_path().string()));
  }
  file_open_ = true;
  AVDictionary* mux_options = nullptr;
  if (options.codec == VideoCodec::kH264) av_dict_set(&mux_options, "movflags", "+faststart", 0);
  const int header_ret = avformat_write_header(format_, &mux_options);
  av_dict_free(&mux_options);
  check(header_ret, "writing the header");

  frame_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  if (frame_ == nullptr || packet_ == nullptr) throw std::bad_alloc();
  frame_->format = e->pix_fmt;
  frame_->width = e->width;
  frame_->height = e->height;
  check(av_frame_get_buffer(frame_, 0), "allocating a frame");
}

// Sends `f` (nullptr flushes) and writes every packet the encoder returns.
void LibavEncoder::encode(const AVFrame* f) {
  check(avcodec_send_frame(encoder_, f), "encoding a frame");
  for (;;) {
    const int ret = avcodec_receive_packet(encoder_, packet_);
    if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
    check(ret, "encoding a frame");
    if (packet_->duration == 0) packet_->duration = 1;  // one frame, in encoder time base
    av_packet_rescale_ts(packet_, encoder_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    check(av_interleaved_write_frame(format_, packet_), "writing a packet");
  }
}

void LibavEncoder::push(const image::Image& image) {
  last_libav_error.clear();
  // The encoder may still hold the previous frame's buffer (frame threads): a fresh one
  // then, from libavcodec's pool.
  check(av_frame_make_writable(frame_), "preparing a frame");
  rgba_to_yuv420(image.rgba.data(), in_width_, in_height_,
                 Yuv420Planes{frame_->data[0], frame_->data[1], frame_->data[2],
                              frame_->linesize[0], frame_->linesize[1], frame_->linesize[2]});
  frame_->pts = next_pts_++;
  encode(frame_);
}

void LibavEncoder::finish() {
  last_libav_error.clear();
  encode(nullptr);
  check(av_write_trailer(format_), "writing the trailer");
  check(avio_closep(&format_->pb), "closing the file");
  file_open_ = false;
  release();
}

void LibavEncoder::release() {
  av_frame_free(&frame_);
  av_packet_free(&packet_);
  avcodec_free_context(&encoder_);
  if (format_ != nullptr) {
    if (file_open_) avio_closep(&format_->pb);
    file_open_ = false;
    avformat_free_context(format_);
    format_ = nullptr;
  }
}

namespace {

std::unique_ptr<VideoEncoder> open(const std::string& file, const std::string& target, int width,
                                   int height, const VideoOptions& options) {
  return std::make_unique<LibavEncoder>(file, target, width, height, options);
}

}  // namespace

}  // namespace dvp::reports

extern "C" const dvp::reports::VideoPlugin* dvp_video_plugin() {
  static const dvp::reports::VideoPlugin plugin{dvp::reports::kVideoPluginAbi, dvp::reports::open,
                                                dvp::reports::available, dvp::reports::versions,
                                                dvp::reports::set_logging};
  return &plugin;
}
