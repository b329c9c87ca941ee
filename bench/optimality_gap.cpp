// The planner's optimality gap: how far from the best cost its Twiddle (II.B) ends, on
// real planning states. Each MEV's planning inputs are sampled from closed-loop runs of
// the shipped use-cases (scenarios/fig*.toml) and of generated scenarios (IV.B.1,
// record::generate_scenario under --seed, the trivial ones skipped as `dvp generate` skips
// them): every k-th step of every MEV still driving, k chosen so that at least --states
// states are drawn. On each state:
//   - plan_update as the loop calls it, timed (--repeat runs, the median), its planned
//     and desired costs;
//   - the reference search (optimality_search.hpp) on the same cost of each mode: --random
//     uniform control sequences, structured candidates (braking straight, brake-and-swerve
//     into each adjacent lane) and Twiddle from the best of them and from the planner's
//     answer; the least cost found is the reference.
// Prints, per mode, the ratio planner cost / reference cost over the states (median, p95,
// worst, the worst five states, the share within 5 %) beside the median time per update;
// --json FILE writes the same numbers and every state's costs.
//   build/bench/dvp_bench_optimality [--states N] [--random N] [--seed S] [--threads T]
//                                    [--repeat R] [--json FILE] [--weights FILE]
#include <fmt/core.h>
#include <sched.h>
#include <sys/utsname.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cpus.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/generate.hpp"  // kTrivialScore only (a header constant: nothing linked)
#include "dvp/record/generate.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"
#include "optimality_search.hpp"
#include "simulation.hpp"

namespace {

using namespace dvp::record;
using namespace dvp::sim;
using dvp::bench::PlanMode;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: {} [--states N] [--random N] [--seed S] [--threads T] [--repeat R] [--json FILE]\n"
    "       [--weights FILE]\n";
constexpr const char* kOptions =
    "  --states N   planning states to sample, at least (default 240)\n"
    "  --random N   uniform control sequences per state and mode (default 100000)\n"
    "  --seed S     generated scenarios' seed and the draws' key (default 1)\n"
    "  --threads T  reference searches in parallel (default: the cores this process may use)\n"
    "  --repeat R   timed plan_update runs per state, the median kept (default 3)\n"
    "  --json FILE  also write the figures and every state's costs as JSON\n"
    "  --weights F  weights and [planner] settings over the shipped ones (a weights.toml-style "
    "file),\n"
    "               under each use-case's own tables, e.g. to compare planner settings\n";

// Draws' purposes (splitmix.hpp keys).
constexpr std::uint64_t kRandomDraw = 1;
// Generated candidates tried at most, and at least this many generated runs kept.
constexpr std::uint64_t kMaxGeneratedCandidates = 400;
constexpr std::size_t kMinGenerated = 6;

struct Source {
  std::string name;
  bool generated = false;
  Scenario scenario;
  std::vector<std::string> mev_ids;
  // Per step, per MEV (scenario order among MEVs): still driving when it plans.
  std::vector<std::vector<bool>> driving;
  long updates = 0;  // MEV updates of driving MEVs
  double score = 0.0;
};

struct Sample {
  std::unique_ptr<dvp::bench::PlanningState> state;
  std::size_t source = 0;
  int step = 0;
  std::size_t mev = 0;
  PlanResult loop;  // what plan() gave in the closed loop
  PlanResult mine;  // plan_update on the copy
  double update_us = 0.0;
  std::array<std::optional<dvp::bench::SearchResult>, 2> search;  // per mode
};

Source source_of(std::string name, bool generated, Scenario scenario, int threads) {
  Source s{std::move(name), generated, std::move(scenario), {}, {}, 0, 0.0};
  std::vector<std::size_t> mev_at;
  for (std::size_t j = 0; j < s.scenario.vehicles.size(); ++j) {
    if (s.scenario.vehicles[j].spec.kind == VehicleKind::kMev) {
      s.mev_ids.push_back(s.scenario.vehicles[j].spec.id);
      mev_at.push_back(j);
    }
  }
  const RunRecord rec = simulate(s.scenario, {threads});
  s.score = rec.outcome.score;
  // record() runs after plan() and before commit(), so a step's `collided` is what its
  // plan saw: a halted MEV is not planned (Simulation::plan_one).
  for (const StepRecord& st : rec.steps) {
    std::vector<bool> d;
    for (const std::size_t j : mev_at) d.push_back(!st.vehicles[j].collided);
    s.updates += std::count(d.begin(), d.end(), true);
    s.driving.push_back(std::move(d));
  }
  return s;
}

bool sampled(int step, int k) { return step % k == k / 2; }

long count_at(const std::vector<Source>& sources, int k) {
  long n = 0;
  for (const Source& s : sources) {
    for (std::size_t t = 0; t < s.driving.size(); ++t) {
      if (sampled(static_cast<int>(t), k))
        n += std::count(s.driving[t].begin(), s.driving[t].end(), true);
    }
  }
  return n;
}

// A whole number in [least, most], or nothing.
std::optional<long long> whole(const std::string& text, long long least, long long most) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || v < least || v > most)
    return std::nullopt;
  return v;
}

double median(std::vector<double> v) { return dvp::bench::quantile(std::move(v), 0.5); }

using dvp::bench::allowed_cpus;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Control blocks as [jerk m/s^3, yaw acceleration rad/s^2] pairs.
nlohmann::json controls_json(const std::vector<Controls>& blocks) {
  nlohmann::json out = nlohmann::json::array();
  for (const Controls& c : blocks) out.push_back({c.jerk, c.yaw_accel});
  return out;
}

// JSON numbers cannot be infinite or NaN.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  const auto t_start = Clock::now();
  long states_wanted = 240, random = 100000;
  std::uint64_t seed = 1;
  int repeat = 3;
  const std::vector<int> cpus = allowed_cpus();
  int threads = std::max<int>(1, static_cast<int>(cpus.size()));
  std::string json_file;
  dvp::record::Parameters parameters;
  std::string command = argv[0];
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool valued = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") {
      fmt::print(kUsage, argv[0]);
      fmt::print(kOptions);
      return 0;
    } else if (a == "--states" && valued) {
      const auto v = whole(argv[++i], 1, 100000);
      ok = v.has_value();
      if (ok) states_wanted = static_cast<long>(*v);
    } else if (a == "--random" && valued) {
      const auto v = whole(argv[++i], 0, 100000000);
      ok = v.has_value();
      if (ok) random = static_cast<long>(*v);
    } else if (a == "--seed" && valued) {
      const auto v = whole(argv[++i], 0, std::numeric_limits<long long>::max());
      ok = v.has_value();
      if (ok) seed = static_cast<std::uint64_t>(*v);
    } else if (a == "--threads" && valued) {
      const auto v = whole(argv[++i], 1, 256);
      ok = v.has_value();
      if (ok) threads = static_cast<int>(*v);
    } else if (a == "--repeat" && valued) {
      const auto v = whole(argv[++i], 1, 1000);
      ok = v.has_value();
      if (ok) repeat = static_cast<int>(*v);
    } else if (a == "--json" && valued) {
      json_file = argv[++i];
    } else if (a == "--weights" && valued) {
      const std::string file = argv[++i];
      try {
        parameters =
            dvp::record::parse_parameters(dvp::read_whole_file(file, "weights"), file, parameters);
      } catch (const std::exception& e) {
        fmt::print(stderr, "{}: {}\n", argv[0], e.what());
        return 2;
      }
    } else {
      ok = false;
    }
    if (!ok) {
      fmt::print(stderr, "{}: bad argument {}{}\n", argv[0], a,
                 a == argv[i] ? "" : std::string(" ") + argv[i]);
      fmt::print(stderr, kUsage, argv[0]);
      return 2;
    }
  }

  utsname uts{};
  uname(&uts);
  const unsigned hw = std::thread::hardware_concurrency();
  fmt::print("optimality gap of the planner's Twiddle on sampled closed-loop planning states\n");
  fmt::print("command: {}\n", command);
  fmt::print("machine: {} ({}), {} cores ({} usable), {} threads\n", uts.machine, cpu_model(), hw,
             cpus.size(), threads);

  // 1. The runs: the use-cases, then generated scenarios until they hold as many MEV
  // updates (at least kMinGenerated runs).
  auto t_phase = Clock::now();
  std::vector<Source> sources;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(DVP_SOURCE_DIR "/scenarios")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("fig", 0) == 0 && e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  long use_case_updates = 0;
  for (const auto& f : files) {
    dvp::record::LoadOptions load;
    load.base = parameters;
    sources.push_back(source_of(f.stem().string(), false, load_scenario(f, load), threads));
    use_case_updates += sources.back().updates;
  }
  long generated_updates = 0;
  std::uint64_t tried = 0, skipped = 0;
  std::size_t generated_runs = 0;
  for (std::uint64_t index = 0;
       index < kMaxGeneratedCandidates &&
       (generated_updates < use_case_updates || generated_runs < kMinGenerated);
       ++index) {
    GeneratedScenario g = generate_scenario(seed, index);
    g.scenario.weights = parameters.weights;
    g.scenario.planner = parameters.planner;
    g.scenario.profile = Profile::kPaper;  // the base parameters replace what the safe profile set
    ++tried;
    Source s = source_of(generated_name(seed, index), true, std::move(g.scenario), threads);
    if (s.score < dvp::pipeline::kTrivialScore) {
      ++skipped;
      continue;
    }
    generated_updates += s.updates;
    ++generated_runs;
    sources.push_back(std::move(s));
  }
  // Every k-th step of every MEV: the largest k that gives at least the states asked for.
  const long all_updates = use_case_updates + generated_updates;
  int k = static_cast<int>(std::max<long>(1, all_updates / states_wanted));
  while (k > 1 && count_at(sources, k) < states_wanted) --k;

  // 2. The states: each run again, the inputs of the sampled MEVs taken after plan() (which
  // applies nothing) and before record() and commit().
  std::vector<Sample> samples;
  long replay_mismatches = 0, context_mismatches = 0;
  for (std::size_t si = 0; si < sources.size(); ++si) {
    const Source& src = sources[si];
    Simulation sim(src.scenario);
    std::vector<CollisionRecord> collisions;
    const int steps = src.scenario.steps();
    for (int t = 0; t <= steps; ++t) {
      sim.prepare();
      sim.plan(threads);
      if (sampled(t, k)) {
        for (std::size_t m = 0; m < src.mev_ids.size(); ++m) {
          if (!src.driving[static_cast<std::size_t>(t)][m]) continue;
          Sample s;
          s.state = std::make_unique<dvp::bench::PlanningState>(sim.plan_input(m));
          s.source = si;
          s.step = t;
          s.mev = m;
          s.loop = sim.result(m);
          samples.push_back(std::move(s));
        }
      }
      sim.record();
      if (t < steps) sim.commit(collisions);
    }
  }
  const double t_runs = seconds_since(t_phase);

  // 3. The planner on each copy, as the loop calls it, timed one state at a time.
  t_phase = Clock::now();
  {
    PlannerScratch scratch;
    for (Sample& s : samples) {
      const PlannerSettings& settings = sources[s.source].scenario.planner;
      std::vector<double> us;
      for (int r = 0; r < repeat; ++r) {
        const auto t0 = Clock::now();
        PlanResult res = plan_update(s.state->input(), settings, scratch);
        us.push_back(1e6 * seconds_since(t0));
        if (r == 0) s.mine = std::move(res);
      }
      s.update_us = median(us);
      if (s.mine.planned.cost != s.loop.planned.cost ||
          s.mine.desired.cost != s.loop.desired.cost || s.mine.evaluations != s.loop.evaluations)
        ++replay_mismatches;
    }
  }
  const double t_planner = seconds_since(t_phase);

  // What Twiddle reaches, per block, over every state and mode: the draws cover 1.25 x it.
  std::vector<double> cover_jerk, cover_yaw;
  for (const Sample& s : samples) {
    const PlannerSettings& settings = sources[s.source].scenario.planner;
    for (const Plan* p : {&s.mine.planned, &s.mine.desired}) {
      for (std::size_t b = 0; b < p->controls.size(); ++b) {
        if (cover_jerk.size() <= b) cover_jerk.resize(b + 1, 0.0), cover_yaw.resize(b + 1, 0.0);
        cover_jerk[b] =
            std::max(cover_jerk[b], 1.25 * std::abs(p->controls[b].jerk / settings.jerk_unit));
        cover_yaw[b] = std::max(
            cover_yaw[b], 1.25 * std::abs(p->controls[b].yaw_accel / settings.yaw_accel_unit));
      }
    }
  }

  // 4. The reference searches, (state, mode) pairs shared out over the threads.
  t_phase = Clock::now();
  struct Task {
    std::size_t sample;
    PlanMode mode;
  };
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    tasks.push_back({i, PlanMode::kPlanned});
    if (!samples[i].state->input().desired_is_planned) tasks.push_back({i, PlanMode::kDesired});
  }
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    dvp::sim::cost::CostScratch scratch;
    for (std::size_t t; (t = next.fetch_add(1)) < tasks.size();) {
      Sample& s = samples[tasks[t].sample];
      const PlanMode mode = tasks[t].mode;
      const PlannerSettings& settings = sources[s.source].scenario.planner;
      const PlanInput& in = s.state->input();
      const auto context = dvp::bench::context_for(in, settings, mode);
      const auto range = dvp::bench::control_range(context, cover_jerk, cover_yaw);
      // Extra starts: both warm starts, and the planner's answer of the other mode (the
      // planner starts each mode from the cheaper of its own and the other's warm start).
      const std::vector<std::vector<Controls>> warm{
          {in.warm_planned.begin(), in.warm_planned.end()},
          {in.warm_desired.begin(), in.warm_desired.end()},
          mode == PlanMode::kPlanned ? s.mine.desired.controls : s.mine.planned.controls};
      dvp::bench::SearchOptions options;
      options.random = random;
      options.key =
          dvp::keyed_bits(seed, {kRandomDraw, tasks[t].sample, static_cast<std::uint64_t>(mode)});
      const Plan& mine = mode == PlanMode::kPlanned ? s.mine.planned : s.mine.desired;
      s.search[static_cast<std::size_t>(mode)] = dvp::bench::reference_search(
          context, settings, mine.controls, warm, range, options, scratch);
      const std::size_t d = ++done;
      if (d * 10 / tasks.size() != (d - 1) * 10 / tasks.size()) {
        fmt::print(stderr, "  reference searches: {}/{} ({:.0f} s)\n", d, tasks.size(),
                   seconds_since(t_phase));
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
  }
  const double t_search = seconds_since(t_phase);

  // 5. The report.
  std::map<std::string, int> per_source;
  long from_use_cases = 0, from_generated = 0;
  for (const Sample& s : samples) {
    ++per_source[sources[s.source].name];
    (sources[s.source].generated ? from_generated : from_use_cases) += 1;
  }
  fmt::print("seed: {} (generated scenarios gen_{}_*, the reference search's draws)\n", seed, seed);
  fmt::print(
      "states: {} = {} from {} use-cases + {} from {} generated runs ({} candidates drawn, {} "
      "trivial skipped); "
      "every k-th step of every MEV still driving, k = {} (steps {} mod k)\n",
      samples.size(), from_use_cases, files.size(), from_generated, generated_runs, tried, skipped,
      k, k / 2);
  for (const Source& src : sources) {
    fmt::print("  {:<34} {} MEVs, {:>4} MEV updates, score {:>8.2f}, {:>3} states\n", src.name,
               src.mev_ids.size(), src.updates, src.score, per_source[src.name]);
  }
  std::vector<double> us, evals;
  for (const Sample& s : samples) {
    us.push_back(s.update_us);
    evals.push_back(s.mine.evaluations);
  }
  const double median_us = median(us), median_evals = median(evals);
  fmt::print(
      "search per state and mode: {} uniform draws; Twiddle (both hints) from the best 20 draws, "
      "the best of each 5000 draws, the best 5 of {} structured candidates and the planner's "
      "answer\n",
      random,
      samples.empty()
          ? 0
          : dvp::bench::structured_candidates(dvp::bench::context_for(samples[0].state->input(),
                                                                      sources[0].scenario.planner,
                                                                      PlanMode::kPlanned))
                .size());
  fmt::print(
      "draw ranges (optimiser units; jerk_unit {} m/s^3, yaw_accel_unit {} rad/s^2), per block, at "
      "least "
      "jerk {} / yaw {} (block 0 more when shorter), covering 1.25 x Twiddle's reach:",
      sources[0].scenario.planner.jerk_unit, sources[0].scenario.planner.yaw_accel_unit,
      dvp::bench::kJerkFloorUnits, dvp::bench::kYawFloorUnits);
  for (std::size_t b = 0; b < cover_jerk.size(); ++b)
    fmt::print(" b{} {:.2f}/{:.2f}", b, cover_jerk[b], cover_yaw[b]);
  fmt::print("\n");
  fmt::print(
      "planner: plan_update (both modes) median {:.0f} us per update, {:.0f} evaluations per "
      "update "
      "({} runs per state, the median); closed-loop replay mismatches: {}\n",
      median_us, median_evals, repeat, replay_mismatches);
  fmt::print(
      "ratio = planner cost / reference cost; where the reference is below {} it is (planner + 1) "
      "/ "
      "(reference + 1) (counted as 'shifted')\n",
      dvp::bench::kShiftBelow);

  nlohmann::json modes = nlohmann::json::object();
  fmt::print("{:<8} {:>6} {:>8} {:>8} {:>9} {:>9} {:>8} {:>9} {:>9} {:>11}\n", "mode", "states",
             "median", "p95", "worst", "within5%", "shifted", "us/update", "ctx_diff",
             "twiddle_fix");
  struct Row {
    double ratio;
    std::size_t sample;
  };
  std::vector<std::pair<std::string, std::vector<Row>>> worst_rows;
  std::vector<std::string> origin_lines;
  for (const PlanMode mode : {PlanMode::kPlanned, PlanMode::kDesired}) {
    std::vector<Row> rows;
    std::vector<double> ratios;
    long shifted = 0, within = 0, ctx_diff = 0, twiddle_fix = 0;
    std::map<std::string, int> origins;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& r = samples[i].search[static_cast<std::size_t>(mode)];
      if (!r) continue;
      const Plan& mine =
          mode == PlanMode::kPlanned ? samples[i].mine.planned : samples[i].mine.desired;
      const double ratio = dvp::bench::gap_ratio(mine.cost, r->cost);
      ratios.push_back(ratio);
      rows.push_back({ratio, i});
      shifted += dvp::bench::shifted_ratio(r->cost);
      within += ratio <= 1.05;
      ctx_diff += r->planner_cost != mine.cost;
      context_mismatches += r->planner_cost != mine.cost;
      // Twiddle restarted from the planner's own answer gains more than 5 %: it had stopped short.
      twiddle_fix += dvp::bench::gap_ratio(mine.cost, r->planner_twiddled) > 1.05;
      ++origins[dvp::bench::to_string(r->origin)];
    }
    std::sort(rows.begin(), rows.end(),
              [](const Row& a, const Row& b) { return a.ratio > b.ratio; });
    const double med = median(ratios), p95 = dvp::bench::quantile(ratios, 0.95),
                 worst = ratios.empty() ? NAN : rows.front().ratio;
    const double share =
        ratios.empty() ? NAN : static_cast<double>(within) / static_cast<double>(ratios.size());
    fmt::print("{:<8} {:>6} {:>8.3f} {:>8.3f} {:>9.3f} {:>8.1f}% {:>8} {:>9.0f} {:>9} {:>11}\n",
               to_string(mode), ratios.size(), med, p95, worst, 100 * share, shifted, median_us,
               ctx_diff, twiddle_fix);
    nlohmann::json worst5 = nlohmann::json::array();
    for (std::size_t w = 0; w < rows.size() && w < 5; ++w) {
      const Sample& s = samples[rows[w].sample];
      const auto& r = *s.search[static_cast<std::size_t>(mode)];
      const Plan& mine = mode == PlanMode::kPlanned ? s.mine.planned : s.mine.desired;
      worst5.push_back({{"scenario", sources[s.source].name},
                        {"step", s.step},
                        {"mev", sources[s.source].mev_ids[s.mev]},
                        {"ratio", rows[w].ratio},
                        {"planner_cost", mine.cost},
                        {"reference_cost", r.cost},
                        {"reference_from", dvp::bench::to_string(r.origin)}});
    }
    worst_rows.emplace_back(
        to_string(mode),
        std::vector<Row>(rows.begin(), rows.begin() + std::min<std::size_t>(5, rows.size())));
    nlohmann::json from = nlohmann::json::object();
    std::string from_text;
    for (const auto& [o, n] : origins) {
      from[o] = n;
      from_text += fmt::format(" {} {}", o, n);
    }
    origin_lines.push_back(fmt::format("  {} reference found by:{}", to_string(mode), from_text));
    modes[to_string(mode)] = {{"states", ratios.size()},
                              {"ratio_median", number(med)},
                              {"ratio_p95", number(p95)},
                              {"ratio_worst", number(worst)},
                              {"within_5_percent", number(share)},
                              {"shifted_ratio_states", shifted},
                              {"median_us_per_update", median_us},
                              {"context_mismatches", ctx_diff},
                              {"planner_answer_improved_5_percent_by_twiddle", twiddle_fix},
                              {"reference_from", from},
                              {"worst5", worst5}};
  }
  fmt::print(
      "  ctx_diff: states where the planner's answer, costed here, differs from the cost "
      "plan_update "
      "returned (0: the same cost, the same context)\n"
      "  twiddle_fix: states where Twiddle restarted from the planner's answer gains more than 5 "
      "%\n");
  for (const std::string& line : origin_lines) fmt::print("{}\n", line);
  for (const auto& [mode, rows] : worst_rows) {
    fmt::print("worst {} states:\n", mode);
    for (const Row& row : rows) {
      const Sample& s = samples[row.sample];
      const auto& r = *s.search[mode == "planned" ? 0 : 1];
      const Plan& mine = mode == "planned" ? s.mine.planned : s.mine.desired;
      fmt::print(
          "  {:>8.3f}  {:<34} step {:>3}  {:<4} planner {:>10.3f}  reference {:>10.3f} ({})\n",
          row.ratio, sources[s.source].name, s.step, sources[s.source].mev_ids[s.mev], mine.cost,
          r.cost, dvp::bench::to_string(r.origin));
    }
  }
  const double wall = seconds_since(t_start);
  fmt::print(
      "wall: {:.1f} s (runs {:.1f} s, planner {:.1f} s, reference searches {:.1f} s on {} "
      "threads)\n",
      wall, t_runs, t_planner, t_search, threads);

  if (!json_file.empty()) {
    nlohmann::json per_state = nlohmann::json::array();
    for (const Sample& s : samples) {
      nlohmann::json e = {{"scenario", sources[s.source].name},
                          {"step", s.step},
                          {"mev", sources[s.source].mev_ids[s.mev]},
                          {"update_us", s.update_us},
                          {"evaluations", s.mine.evaluations}};
      for (const PlanMode mode : {PlanMode::kPlanned, PlanMode::kDesired}) {
        const auto& r = s.search[static_cast<std::size_t>(mode)];
        if (!r) continue;
        const Plan& mine = mode == PlanMode::kPlanned ? s.mine.planned : s.mine.desired;
        e[to_string(mode)] = {{"planner_cost", mine.cost},
                              {"reference_cost", r->cost},
                              {"ratio", dvp::bench::gap_ratio(mine.cost, r->cost)},
                              {"reference_from", dvp::bench::to_string(r->origin)},
                              {"best_random", number(r->best_random)},
                              {"planner_twiddled", number(r->planner_twiddled)},
                              {"search_evaluations", r->evaluations},
                              {"planner_controls", controls_json(mine.controls)},
                              {"reference_controls", controls_json(r->controls)}};
      }
      per_state.push_back(std::move(e));
    }
    nlohmann::json comp = nlohmann::json::object();
    for (const Source& src : sources) {
      comp[src.name] = {{"generated", src.generated},
                        {"mevs", src.mev_ids.size()},
                        {"mev_updates", src.updates},
                        {"score", src.score},
                        {"states", per_source[src.name]}};
    }
    const nlohmann::json out = {
        {"command", command},
        {"machine",
         {{"arch", uts.machine},
          {"cpu", cpu_model()},
          {"cores", hw},
          {"usable_cores", cpus.size()}}},
        {"threads", threads},
        {"seed", seed},
        {"random_per_state_and_mode", random},
        {"ratio_definition",
         fmt::format("planner / reference; (planner + 1) / (reference + 1) where reference < {}",
                     dvp::bench::kShiftBelow)},
        {"states",
         {{"total", samples.size()},
          {"from_use_cases", from_use_cases},
          {"from_generated", from_generated},
          {"every_kth_step", k},
          {"step_offset", k / 2},
          {"generated_candidates_drawn", tried},
          {"generated_trivial_skipped", skipped},
          {"runs", comp}}},
        {"draw_cover_units", {{"jerk", cover_jerk}, {"yaw", cover_yaw}}},
        {"planner",
         {{"median_us_per_update", median_us},
          {"median_evaluations_per_update", median_evals},
          {"repeat", repeat},
          {"closed_loop_replay_mismatches", replay_mismatches}}},
        {"modes", modes},
        {"wall_s",
         {{"total", wall},
          {"runs", t_runs},
          {"planner", t_planner},
          {"reference_searches", t_search}}},
        {"per_state", per_state}};
    std::ofstream(json_file) << out.dump(2) << "\n";
    fmt::print("wrote {}\n", json_file);
  }
  // Either mismatch makes the ratios meaningless: the copies are not the loop's inputs, or
  // context_for does not build the context plan_update builds (planner.cpp builds it
  // another way).
  if (replay_mismatches > 0 || context_mismatches > 0) {
    fmt::print(stderr,
               "{}: {} closed-loop replay and {} context mismatches: the figures are not valid\n",
               argv[0], replay_mismatches, context_mismatches);
    return 1;
  }
  return 0;
}
