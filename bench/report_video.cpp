// Review-video throughput and report wall time, side by side in one run:
//
//   A  in memory: render every step (Cairo) and push it straight into the libx264
//      encoder, drawn ahead on a thread of its own (pipeline::write_run_video, the code
//      of `dvp video` and `dvp report`);
//   B  via files: render every step and write PNGs (zlib level 1, as `dvp frames`),
//      then run the ffmpeg command line on them with the same codec settings
//      (libx264, crf 18, preset medium, yuv420p, 25 fps), once single-threaded like A
//      and once with ffmpeg's default threads;
//   C  the wall time of `dvp report` on the built-in suite with --jobs 1 and --jobs 2;
//   D  per x264 preset (medium, the default, and veryfast): dvp's render+encode in
//      memory as `dvp video` runs it (write_run_video, drawn --ahead frames ahead,
//      x264 default threads), the same drawn in turn on the encoding thread (ahead 0),
//      the same frames pre-rendered and pushed (encode alone), and ffmpeg's libx264
//      alone on the same frames pre-rendered as raw yuv420p (default threads),
//      interleaved in each repeat, with frames/s, file sizes and dvp / ffmpeg ratios.
//
//   E  the report's floor: every use-case of the built-in suite drawn as `dvp report`
//      draws its two videos (pipeline::main_video, non_cooperative_video), the frames
//      kept in memory, then encoded alone with the report's settings. The encoding's CPU
//      seconds over the cores is a wall time that no schedule of the report's work can
//      beat while it makes these videos; C's report over it says how close the report
//      comes.
//
//   dvp_bench_reports [SCENARIO.toml|RUN.json] [--size WxH] [--ahead N] [--threads N]
//                     [--repeat N] [--report-repeat N] [--no-report]
//
// --threads: dvp's x264 threads in D (0, the default, is 1.5 per core; ffmpeg keeps its
// default, also 1.5 per core). D also prints each variant's CPU seconds (user + system,
// ffmpeg's as a child): on 2 busy cores the wall time is at least half of them.
//
// Default input: the built-in Fig. 4 scenario (scenarios/fig4*.toml), else the first
// scenario of the suite. Frames are `dvp video`'s (readable marks, HUD) with
// `--camera fit`, which keeps --size (follow would choose the height). Output: one tab-separated
// line per measurement:
//   what  median  best  unit  repeats      (best: highest frames/s, lowest seconds)
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/pipeline/run_video.hpp"
#include "dvp/record/record.hpp"
#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/reports/png_sequence.hpp"
#include "dvp/reports/video_writer.hpp"
#include "dvp/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace dvp;

namespace {

using Clock = std::chrono::steady_clock;

struct Stats {
  double median = 0.0, best = 0.0;
};

// `higher_is_better`: frames/s (best = max); otherwise seconds (best = min).
Stats stats(std::vector<double> v, bool higher_is_better) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0,
          higher_is_better ? v.back() : v.front()};
}

template <class F>
std::vector<double> time_s(int repeat, F&& f) {
  std::vector<double> out;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    f();
    out.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return out;
}

// CPU seconds (user + system) of this process and of its waited-for children (ffmpeg).
double cpu_s() {
  double sum = 0.0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    ::getrusage(who, &u);
    sum += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
  }
  return sum;
}

// Wall seconds of f(), and its CPU seconds added to `cpu`.
template <class F>
double timed(std::vector<double>& cpu, F&& f) {
  const double c0 = cpu_s();
  const double wall = time_s(1, f)[0];
  cpu.push_back(cpu_s() - c0);
  return wall;
}

// CPU seconds of f() alone.
template <class F>
double cpu_seconds_of(F&& f) {
  std::vector<double> cpu;
  timed(cpu, f);
  return cpu.back();
}

// Frames already drawn, encoded alone into `file` (nothing for no frames).
void encode_frames(const fs::path& file, const std::vector<image::Image>& images,
                   const reports::VideoOptions& options) {
  if (images.empty()) return;
  reports::VideoWriter writer(file, images.front().width, images.front().height, options);
  for (const auto& im : images) writer.push(im);
  writer.close();
}

void print(const std::string& what, const Stats& s, const std::string& unit, int repeats) {
  fmt::print("{}\t{:.2f}\t{:.2f}\t{}\t{}\n", what, s.median, s.best, unit, repeats);
  std::fflush(stdout);
}

int run_command(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    fmt::print(stderr, "dvp_bench_reports: command failed ({}): {}\n", rc, cmd);
    std::exit(1);
  }
  return rc;
}

bool same_bytes(const fs::path& a, const fs::path& b) {
  return read_whole_file(a, "video") == read_whole_file(b, "video");
}

fs::path default_input() {
  const auto suite = pipeline::suite_scenarios(DVP_SOURCE_DIR "/scenarios");
  for (const auto& p : suite) {
    if (p.filename().string().rfind("fig4", 0) == 0) return p;
  }
  fmt::print(stderr, "dvp_bench_reports: no scenarios/fig4*.toml; using {}\n",
             suite.front().string());
  return suite.front();
}

// E's sums over the suite, in CPU seconds.
struct ReportFloor {
  int frames = 0;
  double draw_cpu_s = 0.0, main_encode_cpu_s = 0.0, nc_encode_cpu_s = 0.0;
};

ReportFloor report_floor(const fs::path& work) {
  const pipeline::ReportOptions options;  // `dvp report`'s defaults
  ReportFloor floor;
  for (const auto& file : pipeline::suite_scenarios(DVP_SOURCE_DIR "/scenarios")) {
    const record::RunRecord run = sim::simulate(record::load_scenario(file, options.load));
    const record::RunRecord nc =
        sim::simulate(record::load_scenario(file, pipeline::non_cooperative_load(options)));
    for (const bool cooperative : {true, false}) {
      const record::RunRecord& r = cooperative ? run : nc;
      const pipeline::PageVideo v = cooperative ? pipeline::main_video(r, options)
                                                : pipeline::non_cooperative_video(run, options);
      const auto draw = [&](std::size_t s) {
        return render::render_frame(r, static_cast<int>(s), render::frame_at(v.frame, v.shot, s),
                                    options.backend);
      };
      // Timed as the report draws: each frame's buffer freed before the next is drawn.
      // Kept frames would each cost fresh pages, which the report does not pay.
      floor.draw_cpu_s += cpu_seconds_of([&] {
        for (std::size_t s = 0; s < r.steps.size(); ++s) (void)draw(s);
      });
      std::vector<image::Image> images;
      for (std::size_t s = 0; s < r.steps.size(); ++s) images.push_back(draw(s));
      (cooperative ? floor.main_encode_cpu_s : floor.nc_encode_cpu_s) +=
          cpu_seconds_of([&] { encode_frames(work / "floor.mp4", images, v.video); });
      floor.frames += static_cast<int>(images.size());
    }
  }
  return floor;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path input;
  int width = 1280, height = 480, repeat = 3, report_repeat = 3, ahead = reports::kFramesAhead,
      threads = 0;
  bool with_report = true;
  auto usage = [] {
    std::fprintf(
        stderr,
        "usage: dvp_bench_reports [SCENARIO.toml|RUN.json] [--size WxH] [--ahead N] [--threads N] "
        "[--repeat N] [--report-repeat N] [--no-report]\n");
    return 2;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)
        return usage();
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::clamp(std::atoi(argv[++i]), 0, reports::kMaxEncoderThreads);
    } else if (a == "--ahead" && i + 1 < argc) {
      ahead = std::max(0, std::atoi(argv[++i]));
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--report-repeat" && i + 1 < argc) {
      report_repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--no-report") {
      with_report = false;
    } else if (!a.empty() && a[0] != '-') {
      input = a;
    } else {
      return usage();
    }
  }
  try {
    if (input.empty()) input = default_input();
    const record::RunRecord run = input.extension() == ".json"
                                      ? record::read_run(input)
                                      : sim::simulate(record::load_scenario(input));
    const int frames = static_cast<int>(run.steps.size());
    const fs::path work =
        fs::temp_directory_path() / fmt::format("dvp-bench-reports-{}", ::getpid());
    fs::remove_all(work);
    fs::create_directories(work);
    // `dvp video --camera fit --size WxH`'s frames (cli/video.cpp).
    render::FrameOptions frame;
    frame.width_px = width;
    frame.height_px = height;
    frame.readable_marks = true;
    frame.hud = true;
    const render::CameraShot shot = render::camera_shot(run, render::CameraMode::kFit, frame);
    const auto draw = [&](int s) {
      return render::render_frame(run, s,
                                  render::frame_at(frame, shot, static_cast<std::size_t>(s)));
    };
    const auto encode_run = [&](const fs::path& file, const reports::VideoOptions& options,
                                int frames_ahead) {
      pipeline::write_run_video(run, frame, shot, render::Backend::kCairo, file, options,
                                frames_ahead);
    };
    fmt::print(stderr,
               "dvp_bench_reports: {} ({}), {} frames at {}x{}, drawn {} ahead, {} x264 threads, "
               "{} repeats\n",
               run.scenario.name, input.filename().string(), frames, width, height, ahead,
               reports::encoder_threads(reports::VideoOptions{.threads = threads}), repeat);
    fmt::print("what\tmedian\tbest\tunit\trepeats\n");

    // A: render + encode in memory.
    const auto a = time_s(repeat, [&] { encode_run(work / "a.mp4", {}, ahead); });
    std::vector<double> a_fps;
    for (const double t : a) a_fps.push_back(frames / t);
    print("A render+encode in memory (dvp, libx264 1.5 threads per core)", stats(a_fps, true),
          "frames/s", repeat);

    // Render alone, to separate the two costs.
    const auto r = time_s(repeat, [&] {
      for (int s = 0; s < frames; ++s) (void)draw(s);
    });
    std::vector<double> r_fps;
    for (const double t : r) r_fps.push_back(frames / t);
    print("  of which render only (Cairo)", stats(r_fps, true), "frames/s", repeat);

    // B: render + PNG files, then the ffmpeg CLI.
    std::vector<double> png_s, ff1_s, ffn_s, b1_fps, bn_fps;
    for (int i = 0; i < repeat; ++i) {
      fs::remove_all(work / "png");
      const auto t0 = Clock::now();
      reports::PngSequenceWriter seq(work / "png");
      for (int s = 0; s < frames; ++s) seq.push(draw(s));
      seq.finish();
      const double png = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::string base = fmt::format(
          "ffmpeg -v error -y -framerate 25 -i '{}/frame-%05d.png' -c:v libx264 -preset medium "
          "-crf 18 "
          "-pix_fmt yuv420p -movflags +faststart",
          (work / "png").string());
      const auto f1 = time_s(
          1, [&] { run_command(base + " -threads 1 '" + (work / "b1.mp4").string() + "'"); });
      const auto fn =
          time_s(1, [&] { run_command(base + " '" + (work / "bn.mp4").string() + "'"); });
      png_s.push_back(png);
      ff1_s.push_back(f1[0]);
      ffn_s.push_back(fn[0]);
      b1_fps.push_back(frames / (png + f1[0]));
      bn_fps.push_back(frames / (png + fn[0]));
    }
    print("B render+PNG files then ffmpeg CLI -threads 1", stats(b1_fps, true), "frames/s", repeat);
    print("B render+PNG files then ffmpeg CLI (default threads)", stats(bn_fps, true), "frames/s",
          repeat);
    print("  of which render+PNG (level 1)", stats(png_s, false), "s", repeat);
    print("  of which ffmpeg -threads 1", stats(ff1_s, false), "s", repeat);
    print("  of which ffmpeg default threads", stats(ffn_s, false), "s", repeat);

    // D: presets; dvp against ffmpeg's libx264 alone on raw yuv420p.
    {
      std::vector<image::Image> images;
      for (int s = 0; s < frames; ++s) images.push_back(draw(s));
      {
        std::FILE* raw = std::fopen((work / "frames.rgba").c_str(), "wb");
        for (const auto& im : images) std::fwrite(im.rgba.data(), 1, im.rgba.size(), raw);
        std::fclose(raw);
      }
      run_command(fmt::format(
          "ffmpeg -v error -y -f rawvideo -pix_fmt rgba -s {}x{} -i '{}' -f rawvideo -pix_fmt "
          "yuv420p '{}'",
          width, height, (work / "frames.rgba").string(), (work / "frames.yuv").string()));
      for (const std::string preset : {"medium", "veryfast"}) {
        reports::VideoOptions options;
        options.preset = preset;
        options.threads = threads;
        std::vector<double> dvp_fps, serial_fps, enc_fps, ff_fps, ratio, serial_ratio, enc_ratio;
        std::vector<double> d_cpu, d0_cpu, e_cpu, f_cpu;
        for (int i = 0; i < repeat; ++i) {
          const double d = timed(d_cpu, [&] { encode_run(work / "d.mp4", options, ahead); });
          const double d0 = timed(d0_cpu, [&] { encode_run(work / "d0.mp4", options, 0); });
          const double e = timed(e_cpu, [&] { encode_frames(work / "e.mp4", images, options); });
          const double f = timed(f_cpu, [&] {
            run_command(fmt::format(
                "ffmpeg -v error -y -f rawvideo -pix_fmt yuv420p -s {}x{} -framerate 25 -i '{}' "
                "-c:v libx264 -preset {} -crf 18 -movflags +faststart '{}'",
                width, height, (work / "frames.yuv").string(), preset, (work / "f.mp4").string()));
          });
          dvp_fps.push_back(frames / d);
          serial_fps.push_back(frames / d0);
          serial_ratio.push_back(f / d0);
          enc_fps.push_back(frames / e);
          ff_fps.push_back(frames / f);
          ratio.push_back(f / d);
          enc_ratio.push_back(f / e);
        }
        print(fmt::format("D {} dvp render+encode, drawn {} ahead (file {} kB)", preset, ahead,
                          fs::file_size(work / "d.mp4") / 1000),
              stats(dvp_fps, true), "frames/s", repeat);
        // Drawing ahead must not change a byte (draw_ahead.hpp): checked on every run.
        print(fmt::format("D {} dvp render+encode, drawn in turn ({} bytes)", preset,
                          same_bytes(work / "d.mp4", work / "d0.mp4") ? "same" : "DIFFERENT"),
              stats(serial_fps, true), "frames/s", repeat);
        print(fmt::format("D {} dvp encode alone, pre-rendered frames", preset),
              stats(enc_fps, true), "frames/s", repeat);
        print(fmt::format("D {} ffmpeg libx264 alone on raw yuv420p (file {} kB)", preset,
                          fs::file_size(work / "f.mp4") / 1000),
              stats(ff_fps, true), "frames/s", repeat);
        print(fmt::format(
                  "D {} ratio dvp render+encode, drawn {} ahead / ffmpeg alone (target >= 0.8)",
                  preset, ahead),
              stats(ratio, true), "x", repeat);
        print(fmt::format("D {} ratio dvp render+encode, drawn in turn / ffmpeg alone", preset),
              stats(serial_ratio, true), "x", repeat);
        print(fmt::format("D {} ratio dvp encode alone / ffmpeg alone", preset),
              stats(enc_ratio, true), "x", repeat);
        print(fmt::format("D {} CPU dvp render+encode, drawn {} ahead", preset, ahead),
              stats(d_cpu, false), "s CPU", repeat);
        print(fmt::format("D {} CPU dvp render+encode, drawn in turn", preset),
              stats(d0_cpu, false), "s CPU", repeat);
        print(fmt::format("D {} CPU dvp encode alone", preset), stats(e_cpu, false), "s CPU",
              repeat);
        print(fmt::format("D {} CPU ffmpeg alone (its start and raw input included)", preset),
              stats(f_cpu, false), "s CPU", repeat);
      }
    }

    // C: dvp report on the built-in suite, each repeat beside E's floor.
    if (with_report) {
      const double cores = static_cast<double>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
      std::vector<double> main_cpu, nc_cpu, draw_cpu, encode_floor, c1, c2, over_floor;
      int floor_frames = 0;
      for (int i = 0; i < report_repeat; ++i) {
        const ReportFloor f = report_floor(work);
        floor_frames = f.frames;
        main_cpu.push_back(f.main_encode_cpu_s);
        nc_cpu.push_back(f.nc_encode_cpu_s);
        draw_cpu.push_back(f.draw_cpu_s);
        encode_floor.push_back((f.main_encode_cpu_s + f.nc_encode_cpu_s) / cores);
        for (const int jobs : {1, 2}) {
          const double t = time_s(1, [&] {
            run_command(fmt::format("'{}' report -o '{}' --jobs {} > /dev/null 2>&1", DVP_BINARY,
                                    (work / fmt::format("report-j{}", jobs)).string(), jobs));
          })[0];
          (jobs == 1 ? c1 : c2).push_back(t);
          if (jobs == 2) over_floor.push_back(t / encode_floor.back());
        }
      }
      print("C dvp report (built-in suite) --jobs 1", stats(c1, false), "s", report_repeat);
      print("C dvp report (built-in suite) --jobs 2", stats(c2, false), "s", report_repeat);
      print(fmt::format("E report's {} frames drawn alone", floor_frames), stats(draw_cpu, false),
            "s CPU", report_repeat);
      print("E report's main videos encoded alone (medium)", stats(main_cpu, false), "s CPU",
            report_repeat);
      print("E report's non-cooperative videos encoded alone (veryfast)", stats(nc_cpu, false),
            "s CPU", report_repeat);
      print(fmt::format("E floor: the encoding alone over {} cores (target 3 s)", cores),
            stats(encode_floor, false), "s", report_repeat);
      print("E ratio C --jobs 2 / floor", stats(over_floor, false), "x", report_repeat);
    }
    fs::remove_all(work);
  } catch (const std::exception& e) {
    fmt::print(stderr, "dvp_bench_reports: {}\n", e.what());
    return 1;
  }
  return 0;
}
