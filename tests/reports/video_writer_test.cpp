// VideoWriter: the files are valid to ffprobe, decode back within 35 dB PSNR, are
// deterministic, and errors leave nothing behind.
#include "dvp/reports/video_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "dvp/base/error.hpp"
#include "dvp/reports/draw_ahead.hpp"

namespace fs = std::filesystem;
using dvp::image::Image;
using dvp::reports::VideoCodec;
using dvp::reports::VideoOptions;
using dvp::reports::VideoWriter;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("dvp-video-test-{}-{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A figure-like frame: light background, lane lines, two boxes moving at different
// speeds, a thin diagonal, so motion and edges are both exercised.
Image synthetic_frame(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(235 - (y * 20) / h);
      p[1] = 240;
      p[2] = static_cast<std::uint8_t>(245 - (x * 20) / w);
      p[3] = 255;
      if (y == h / 3 || y == 2 * h / 3) p[0] = p[1] = p[2] = 120;
    }
  }
  auto box = [&](int x0, int y0, int bw, int bh, std::array<std::uint8_t, 3> c) {
    for (int y = std::max(0, y0); y < std::min(h, y0 + bh); ++y) {
      for (int x = std::max(0, x0); x < std::min(w, x0 + bw); ++x) {
        std::uint8_t* p = img.pixel(x, y);
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
      }
    }
  };
  box(10 + 3 * k, h / 6, 40, 20, {200, 40, 40});
  box(w - 60 - k, h / 2, 40, 20, {30, 90, 200});
  for (int i = 0; i < std::min(w, h); ++i) {
    std::uint8_t* p = img.pixel((i + k) % w, i);
    p[0] = p[1] = p[2] = 20;
  }
  return img;
}

void encode(const fs::path& file, int w, int h, int frames, const VideoOptions& options = {}) {
  VideoWriter writer(file, w, h, options);
  for (int k = 0; k < frames; ++k) writer.push(synthetic_frame(w, h, k));
  writer.close();
}

std::map<std::string, std::string> ffprobe(const fs::path& file) {
  const std::string cmd = fmt::format(
      "ffprobe -v error -select_streams v:0 -count_frames "
      "-show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames,duration -show_entries "
      "format=duration,format_name -of default=noprint_wrappers=1 '{}' 2>&1",
      file.string());
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::map<std::string, std::string> out;
  if (!pipe) return out;
  char line[512];
  std::string last_key;
  while (fgets(line, sizeof line, pipe.get()) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq == std::string::npos) continue;
    std::string key = s.substr(0, eq);
    // stream duration comes first, format duration second
    if (key == "duration" && out.count("duration")) key = "format_duration";
    out[key] = s.substr(eq + 1);
  }
  return out;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Both videos were written, and hold the same bytes.
void expect_same_bytes(const fs::path& a, const fs::path& b) {
  const std::string bytes = slurp(a);
  ASSERT_FALSE(bytes.empty()) << a;
  EXPECT_TRUE(bytes == slurp(b)) << a << " and " << b << " differ";
}

// Decodes every frame of `file` back to RGBA through libavcodec + swscale.
std::vector<Image> decode_all(const fs::path& file) {
  std::vector<Image> frames;
  AVFormatContext* fmt_ctx = nullptr;
  if (avformat_open_input(&fmt_ctx, file.c_str(), nullptr, nullptr) < 0) return frames;
  avformat_find_stream_info(fmt_ctx, nullptr);
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(fmt_ctx, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, fmt_ctx->streams[index]->codecpar);
  avcodec_open2(dec, codec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto receive = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      Image img(frame->width, frame->height);
      sws = sws_getCachedContext(sws, frame->width, frame->height,
                                 static_cast<AVPixelFormat>(frame->format), frame->width,
                                 frame->height, AV_PIX_FMT_RGBA, SWS_BICUBIC | SWS_ACCURATE_RND,
                                 nullptr, nullptr, nullptr);
      std::uint8_t* dst[1] = {img.rgba.data()};
      const int stride[1] = {img.width * 4};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      frames.push_back(std::move(img));
    }
  };
  while (av_read_frame(fmt_ctx, pkt) >= 0) {
    if (pkt->stream_index == index) {
      avcodec_send_packet(dec, pkt);
      receive();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  receive();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt_ctx);
  return frames;
}

// PSNR over R, G, B of the w x h top-left region.
double psnr_rgb(const Image& a, const Image& b, int w, int h) {
  double sse = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double d = double(a.pixel(x, y)[c]) - double(b.pixel(x, y)[c]);
        sse += d * d;
      }
    }
  }
  const double mse = sse / (3.0 * w * h);
  return mse == 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace

TEST(VideoWriter, Mp4IsH264Yuv420pWithRightFrameCountAndDuration) {
  const fs::path dir = fresh_dir("probe");
  const fs::path file = dir / "run.mp4";
  encode(file, 320, 240, 50);
  ASSERT_TRUE(fs::exists(file));
  const auto probe = ffprobe(file);
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "320");
  EXPECT_EQ(probe.at("height"), "240");
  EXPECT_EQ(probe.at("nb_read_frames"), "50");
  EXPECT_NEAR(std::stod(probe.at("duration")), 2.0, 1e-3);  // 50 frames at 25 fps
  EXPECT_NEAR(std::stod(probe.at("format_duration")), 2.0, 1e-3);
  // +faststart: the index (moov) precedes the media data (mdat).
  const std::string bytes = slurp(file);
  ASSERT_NE(bytes.find("moov"), std::string::npos);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  // Nothing but the video is left in the folder (no temporary file).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(VideoWriter, FpsOptionSetsDuration) {
  const fs::path dir = fresh_dir("fps");
  VideoOptions options;
  options.fps = 10;
  encode(dir / "run.mp4", 160, 120, 25, options);
  const auto probe = ffprobe(dir / "run.mp4");
  EXPECT_EQ(probe.at("nb_read_frames"), "25");
  EXPECT_NEAR(std::stod(probe.at("duration")), 2.5, 1e-3);
  fs::remove_all(dir);
}

TEST(VideoWriter, DecodeRoundTripIsAbove35dB) {
  const fs::path dir = fresh_dir("psnr");
  const fs::path file = dir / "run.mp4";
  const int w = 320, h = 240, n = 30;
  encode(file, w, h, n);
  const auto decoded = decode_all(file);
  ASSERT_EQ(static_cast<int>(decoded.size()), n);
  double worst = 1e9;
  for (int k = 0; k < n; ++k)
    worst = std::min(worst, psnr_rgb(synthetic_frame(w, h, k), decoded[k], w, h));
  EXPECT_GE(worst, 35.0) << "worst frame PSNR " << worst << " dB";
  // A wrong frame order would be far worse than 35 dB: frame 0 vs decoded frame 20.
  EXPECT_LT(psnr_rgb(synthetic_frame(w, h, 0), decoded[20], w, h), worst);
  fs::remove_all(dir);
}

TEST(VideoWriter, OddSizesArePaddedToEven) {
  const fs::path dir = fresh_dir("odd");
  const fs::path file = dir / "odd.mp4";
  {
    VideoWriter writer(file, 161, 121);
    EXPECT_EQ(writer.encoded_width(), 162);
    EXPECT_EQ(writer.encoded_height(), 122);
    for (int k = 0; k < 5; ++k) writer.push(synthetic_frame(161, 121, k));
    writer.close();
  }
  const auto probe = ffprobe(file);
  EXPECT_EQ(probe.at("width"), "162");
  EXPECT_EQ(probe.at("height"), "122");
  const auto decoded = decode_all(file);
  ASSERT_EQ(decoded.size(), 5u);
  EXPECT_GE(psnr_rgb(synthetic_frame(161, 121, 4), decoded[4], 161, 121), 35.0);
  fs::remove_all(dir);
}

// 30 frames of 160x96 drawn in turn and drawn 2 ahead (draw_ahead.hpp), each encoded
// into DIR/aheadN.mp4 with `options`: the same bytes.
void expect_drawn_ahead_gives_the_bytes_in_turn(const fs::path& dir, const VideoOptions& options) {
  for (const int ahead : {0, 2}) {
    VideoWriter writer(dir / fmt::format("ahead{}.mp4", ahead), 160, 96, options);
    dvp::reports::draw_ahead(
        30, [](int k) { return synthetic_frame(160, 96, k); },
        [&](int, const Image& frame) { writer.push(frame); }, ahead);
    writer.close();
  }
  expect_same_bytes(dir / "ahead0.mp4", dir / "ahead2.mp4");
}

TEST(VideoWriter, IdenticalInputGivesIdenticalBytes) {
  const fs::path dir = fresh_dir("determinism");
  encode(dir / "a.mp4", 320, 240, 20);
  encode(dir / "b.mp4", 320, 240, 20);
  expect_same_bytes(dir / "a.mp4", dir / "b.mp4");
  fs::remove_all(dir);
}

// x264's frame threads are deterministic for a fixed thread count (video_writer.hpp):
// the same frames on the same count give the same bytes, whichever count it is and
// however the threads were scheduled (the machine's load differs between the runs).
TEST(VideoWriter, IdenticalInputGivesIdenticalBytesAtEachThreadCount) {
  const fs::path dir = fresh_dir("thread-determinism");
  for (const int threads : {1, 2, 4}) {
    VideoOptions options;
    options.threads = threads;
    options.preset = "veryfast";
    const std::string n = std::to_string(threads);
    encode(dir / ("a" + n + ".mp4"), 320, 240, 40, options);
    encode(dir / ("b" + n + ".mp4"), 320, 240, 40, options);
    expect_same_bytes(dir / ("a" + n + ".mp4"), dir / ("b" + n + ".mp4"));
  }
  // The count is in effect: x264's frame threads change the bitstream.
  EXPECT_FALSE(slurp(dir / "a1.mp4") == slurp(dir / "a4.mp4"));
  fs::remove_all(dir);
}

// The bytes of a video do not depend on what the process encoded before: a report
// encodes many videos in one process (x264's AVX-512 code broke this, video_encoder.cpp).
TEST(VideoWriter, EarlierVideosInTheProcessDoNotChangeTheBytes) {
  const fs::path dir = fresh_dir("process-history");
  encode(dir / "first.mp4", 320, 240, 20);
  encode(dir / "first.mp4", 320, 240, 20);
  VideoOptions options;
  options.preset = "veryfast";
  for (const int threads : {1, 2, 4}) {
    options.threads = threads;
    encode(dir / "other.mp4", 320, 240, 40, options);
    encode(dir / "other.mp4", 320, 240, 40, options);
  }
  options.threads = 3;
  expect_drawn_ahead_gives_the_bytes_in_turn(dir, options);
  fs::remove_all(dir);
}

// Drawing ahead (draw_ahead.hpp) hands the encoder the same frames in the same order as
// drawing in turn, so the bytes are those of the serial path, at a fixed thread count.
TEST(VideoWriter, FramesDrawnAheadGiveTheBytesOfFramesDrawnInTurn) {
  const fs::path dir = fresh_dir("draw-ahead");
  VideoOptions options;
  options.threads = 3;
  options.preset = "veryfast";
  expect_drawn_ahead_gives_the_bytes_in_turn(dir, options);
  fs::remove_all(dir);
}

// A frame that fails to draw (an InputError, as a bad run gives) reaches the caller as
// that error, and the video it was going into leaves no file, temporary or final.
TEST(VideoWriter, DrawingErrorLeavesNoFile) {
  const fs::path dir = fresh_dir("draw-error");
  for (const int ahead : {0, 2}) {
    int pushed = 0;
    try {
      VideoWriter writer(dir / "run.mp4", 96, 64);
      dvp::reports::draw_ahead(
          20,
          [](int k) {
            if (k == 5) throw dvp::InputError("run.json", "step 5: no such frame");
            return synthetic_frame(96, 64, k);
          },
          [&](int, const Image& frame) {
            writer.push(frame);
            ++pushed;
          },
          ahead);
      writer.close();
      FAIL() << "no exception, ahead " << ahead;
    } catch (const dvp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("step 5: no such frame"), std::string::npos) << e.what();
    }
    EXPECT_EQ(pushed, 5) << "ahead " << ahead;
    EXPECT_TRUE(fs::is_empty(dir)) << "ahead " << ahead;
  }
  fs::remove_all(dir);
}

TEST(VideoWriter, WebmVp9IsValid) {
  if (!dvp::reports::encoder_available(VideoCodec::kVp9))
    GTEST_SKIP() << "no libvpx-vp9 in this libavcodec";
  const fs::path dir = fresh_dir("vp9");
  VideoOptions options;
  options.codec = VideoCodec::kVp9;
  options.crf = 30;
  encode(dir / "run.webm", 320, 240, 25, options);
  const auto probe = ffprobe(dir / "run.webm");
  EXPECT_EQ(probe.at("codec_name"), "vp9");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("nb_read_frames"), "25");
  EXPECT_NEAR(std::stod(probe.at("format_duration")), 1.0, 0.05);
  const auto decoded = decode_all(dir / "run.webm");
  ASSERT_EQ(decoded.size(), 25u);
  EXPECT_GE(psnr_rgb(synthetic_frame(320, 240, 12), decoded[12], 320, 240), 35.0);
  fs::remove_all(dir);
}

TEST(VideoWriter, MissingFolderIsOneLineInputError) {
  const fs::path dir = fresh_dir("missing");
  const fs::path file = dir / "no-such-folder" / "run.mp4";
  try {
    VideoWriter writer(file, 64, 64);
    FAIL() << "expected InputError";
  } catch (const dvp::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "no-such-folder"));
  fs::remove_all(dir);
}

TEST(VideoWriter, UnwritableTargetIsInputErrorAndNothingIsLeft) {
  const fs::path dir = fresh_dir("unwritable");
  const fs::path file = dir / "taken.mp4";
  // A folder that appears in the way of the file while encoding: the rename at close()
  // must fail cleanly.
  VideoWriter writer(file, 64, 64);
  writer.push(synthetic_frame(64, 64, 0));
  fs::create_directories(file / "child");
  EXPECT_THROW(writer.close(), dvp::InputError);
  // A folder already there is refused before anything is encoded.
  try {
    VideoWriter again(file, 64, 64);
    ADD_FAILURE() << "a folder as the target was accepted";
  } catch (const dvp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
  // Only the blocking folder remains; the temporary file is gone.
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename());
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0], "taken.mp4");
  EXPECT_TRUE(fs::is_directory(file));
  fs::remove_all(dir);
}

// libx264 refuses a frame taller than 16384 pixels when it opens: one line, no file, and
// (under `make test-sanitize`) nothing the muxer or the encoder allocated before it is
// leaked.
TEST(VideoWriter, AnEncoderThatFailsToOpenIsAnInputErrorAndFreesWhatItMade) {
  const fs::path dir = fresh_dir("fails-to-open");
  try {
    VideoWriter writer(dir / "tall.mp4", 16, 20000);
    ADD_FAILURE() << "libx264 opened a 16x20000 frame";
  } catch (const dvp::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind((dir / "tall.mp4").string() + ": opening the libx264 encoder failed: ", 0),
              0u)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(VideoWriter, AbandonedWriterLeavesNothing) {
  const fs::path dir = fresh_dir("abandon");
  {
    VideoWriter writer(dir / "run.mp4", 64, 64);
    writer.push(synthetic_frame(64, 64, 0));
    EXPECT_THROW(writer.push(synthetic_frame(32, 32, 0)), std::invalid_argument);
  }  // destroyed without close()
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(VideoWriter, BadOptionsAreInputErrors) {
  const fs::path dir = fresh_dir("options");
  VideoOptions bad_fps;
  bad_fps.fps = 0;
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 64, 64, bad_fps), dvp::InputError);
  VideoOptions bad_crf;
  bad_crf.crf = 52;
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 64, 64, bad_crf), dvp::InputError);
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 0, 64), dvp::InputError);
  VideoWriter empty(dir / "empty.mp4", 64, 64);
  EXPECT_THROW(empty.close(), dvp::InputError);
  fs::remove_all(dir);
  EXPECT_TRUE(dvp::reports::libav_versions().find("libavcodec") != std::string::npos);
}

namespace {
// Resident set size of this process, from /proc/self/statm (pages -> bytes).
long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}
}  // namespace

TEST(VideoWriter, MemoryStaysBoundedHoweverLongTheRun) {
  const fs::path dir = fresh_dir("memory");
  VideoOptions options;
  options.preset = "ultrafast";
  VideoWriter writer(dir / "long.mp4", 320, 240, options);
  const Image a = synthetic_frame(320, 240, 0);
  const Image b = synthetic_frame(320, 240, 7);
  for (int k = 0; k < 150; ++k) writer.push(k % 2 ? a : b);  // past the encoder's look-ahead
  const long after_warmup = resident_bytes();
  for (int k = 0; k < 600; ++k) writer.push(k % 2 ? a : b);
  const long after_long = resident_bytes();
  writer.close();
  // 600 more frames of 300 KB would be 180 MB if frames were kept; allow 16 MB of noise.
  EXPECT_LT(after_long - after_warmup, 16L << 20)
      << "grew by " << (after_long - after_warmup) << " bytes";
  EXPECT_EQ(writer.frames_pushed(), 750);
  fs::remove_all(dir);
}
