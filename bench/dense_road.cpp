// Planner scaling on a dense road: six lanes of N MEVs at 12 m/s in rows
// 14 m apart, two stationary obstacles 40 m ahead of the front row (lanes 1 and 4),
// simulated to the end as `dvp run` does. Prints the wall time per vehicle-update
// (one MEV's planned + desired optimisations, II.A) for each N; with --threads T > 1
// it also runs --threads 1 and checks that both records are identical.
// The machine's speed drifts, so every N is run once per round (--repeat R rounds, default
// 5; a small N is run again until a round has timed it for 0.2 s), with T > 1 each run
// followed by --threads 1 runs, and medians are printed: per N, and of the round-by-round
// ratios to N = 8 (how flat the time per update stays) and between thread counts.
// The cores of a virtual machine need not be equally fast (one can be 40 % slower than
// the other for minutes at a time: docs/benchmarks.md#results), and a lone thread lands on
// either, so the --threads 1 runs are pinned to each core in turn: `speedup` is over the
// fastest core's, and `ideal` what T threads would reach with no loss at all on these
// cores (the sum of each core's single-thread rate over the fastest's; 2.00 on equal cores).
//   build/bench/dvp_bench_dense [--threads T] [--duration S] [--repeat R] [--write DIR] [N...]
// Default N: 2 8 32 128 256. 1022 (+ 2 obstacles: the 1024 vehicles a scenario may
// hold) runs too, but each MEV's cost scratch is sized by its opponents (sim/src/cost/total.hpp).
#include <fmt/core.h>
#include <sched.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cpus.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"

namespace {

using namespace dvp::record;
using namespace dvp::sim;

std::string dense_road_toml(int n, double duration_s) {
  std::string t = fmt::format(
      "name = \"dense_road_{}\"\ntitle = \"{} MEVs on six lanes\"\nduration_s = {}\nseed = 1\n\n"
      "[road]\nlanes = 6\nlane_width_m = 3.0\n",
      n, n, duration_s);
  for (int k = 0; k < n; ++k) {
    t += fmt::format(
        "\n[[vehicles]]\nid = \"M{}\"\nkind = \"mev\"\nlane = {}\nx = {}\nspeed = 12.0\n", k + 1,
        k % 6, -14.0 * (k / 6));
  }
  for (const int lane : {1, 4}) {
    t += fmt::format(
        "\n[[vehicles]]\nid = \"H{}\"\nkind = \"hdv\"\nlane = {}\nx = 40.0\nspeed = 0.0\n", lane,
        lane);
  }
  return t;
}

struct Timed {
  RunRecord record;
  double wall_s = 0.0;
};

Timed timed_run(const Scenario& s, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  Timed r{simulate(s, {threads}), 0.0};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

using dvp::bench::allowed_cpus;

// Runs f() with the calling thread on `cpus` only (a --threads 1 run has no other).
template <typename F>
auto on_cpus(const std::vector<int>& cpus, F&& f) {
  cpu_set_t set, old;
  CPU_ZERO(&set);
  for (const int c : cpus) CPU_SET(c, &set);
  sched_getaffinity(0, sizeof old, &old);
  sched_setaffinity(0, sizeof set, &set);
  auto r = f();
  sched_setaffinity(0, sizeof old, &old);
  return r;
}

// A whole positive integer no greater than `most`, or 0.
int count_of(const std::string& text, int most) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc{} && end == text.data() + text.size() && v > 0 && v <= most ? v : 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : (v[h - 1] + v[h]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, repeat = 5;
  double duration_s = 1.0;
  std::string write_dir;
  std::vector<int> ns;
  constexpr const char* kUsage =
      "usage: {} [--threads T] [--duration S] [--repeat R] [--write DIR] [N...]\n";
  // The 1024 vehicles a scenario may hold, two of them the obstacles.
  constexpr int kMostMevs = 1022;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool valued = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      fmt::print(kUsage, argv[0]);
      return 0;
    } else if (a == "--threads" && valued) {
      threads = count_of(argv[++i], 64);
    } else if (a == "--repeat" && valued) {
      repeat = count_of(argv[++i], 1000);
    } else if (a == "--duration" && valued) {
      duration_s = std::atof(argv[++i]);
    } else if (a == "--write" && valued) {
      write_dir = argv[++i];
    } else {
      ns.push_back(count_of(a, kMostMevs));
    }
    if (threads == 0 || repeat == 0 || !(duration_s > 0.0 && duration_s <= 60.0) ||
        (!ns.empty() && ns.back() == 0)) {
      fmt::print(stderr, "{}: bad argument {} (N: 1 to {} MEVs)\n", argv[0], argv[i], kMostMevs);
      fmt::print(stderr, kUsage, argv[0]);
      return 2;
    }
  }
  if (ns.empty()) ns = {2, 8, 32, 128, 256};
  fmt::print(
      "dense road: six lanes, N MEVs at 12 m/s in rows 14 m apart, 2 stationary obstacles 40 m "
      "ahead, {} s\n",
      duration_s);
  fmt::print("medians of {} rounds; x_N8: time per update over N = 8's in the same round\n",
             repeat);
  fmt::print("{:>6} {:>8} {:>10} {:>12} {:>14} {:>9}{}\n", "N", "threads", "updates", "run_s",
             "ms_per_update", "x_N8",
             threads > 1 ? "  speedup    ideal  identical  (threads 1 ms_per_update by core)" : "");
  const std::vector<int> cpus = allowed_cpus();
  struct Case {
    int n;
    Scenario scenario;
    double updates;
    std::vector<double> per_update_ms, speedup, ideal;
    std::vector<std::vector<double>> one_ms;  // per core, --threads 1
    bool identical = true;
  };
  std::vector<Case> cases;
  for (const int n : ns) {
    const std::string text = dense_road_toml(n, duration_s);
    if (!write_dir.empty()) {
      std::filesystem::create_directories(write_dir);
      std::ofstream(std::filesystem::path(write_dir) / fmt::format("dense_road_{}.toml", n))
          << text;
    }
    LoadOptions options;
    options.max_work = 1e12;  // the benchmark is meant to be big
    Scenario s = parse_scenario_text(text, fmt::format("dense_road_{}", n), options);
    const double updates = static_cast<double>(s.steps() + 1) * n;
    cases.push_back({n,
                     std::move(s),
                     updates,
                     {},
                     {},
                     {},
                     std::vector<std::vector<double>>(cpus.size()),
                     true});
  }
  // Every N once per round, so that the ratios between N (and between thread counts)
  // compare runs made moments apart on a machine whose speed drifts.
  for (int round = 0; round < repeat; ++round) {
    for (Case& c : cases) {
      // Small N runs for milliseconds: a round times it for at least 0.2 s.
      std::vector<double> wall;
      for (double spent = 0.0; spent < 0.2 || wall.empty();) {
        const Timed r = timed_run(c.scenario, threads);
        wall.push_back(r.wall_s);
        spent += r.wall_s;
        if (threads > 1) {
          double fastest = 0.0, rate = 0.0;
          for (std::size_t k = 0; k < cpus.size(); ++k) {
            const Timed one = on_cpus({cpus[k]}, [&] { return timed_run(c.scenario, 1); });
            c.one_ms[k].push_back(1e3 * one.wall_s / c.updates);
            c.identical = c.identical && one.record == r.record;
            fastest = k == 0 ? one.wall_s : std::min(fastest, one.wall_s);
            rate += 1.0 / one.wall_s;
          }
          c.speedup.push_back(fastest / r.wall_s);
          c.ideal.push_back(std::min<double>(threads, rate * fastest));
        }
      }
      c.per_update_ms.push_back(1e3 * median(wall) / c.updates);
    }
  }
  // The flatness the issue asks about: each N's time per update over N = 8's (or the
  // smallest N's), round by round.
  const auto base =
      std::find_if(cases.begin(), cases.end(), [](const Case& c) { return c.n == 8; });
  const Case& ref = base != cases.end() ? *base : cases.front();
  for (const Case& c : cases) {
    std::vector<double> ratio;
    for (int round = 0; round < repeat; ++round) {
      ratio.push_back(c.per_update_ms[static_cast<std::size_t>(round)] /
                      ref.per_update_ms[static_cast<std::size_t>(round)]);
    }
    const double ms = median(c.per_update_ms);
    fmt::print("{:>6} {:>8} {:>10} {:>12.3f} {:>14.4f} {:>9.2f}", c.n, threads, c.updates,
               ms * c.updates / 1e3, ms, median(ratio));
    if (threads > 1) {
      fmt::print("  {:>7.2f}  {:>7.2f}  {:>9}  ", median(c.speedup), median(c.ideal),
                 c.identical ? "yes" : "NO");
      for (std::size_t k = 0; k < cpus.size(); ++k)
        fmt::print(" cpu{} {:.4f}", cpus[k], median(c.one_ms[k]));
    }
    fmt::print("\n");
    if (!c.identical) return 1;
  }
  return 0;
}
