// dvp: the one command-line program. Exit codes: 0 success, 1 internal failure (or a
// failed check, e.g. golden drift), 2 bad input (one line on stderr naming the file or
// the option). Everything printed here goes through escape_control: one line, always.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iterator>
#include <new>
#include <string>

#include "commands.hpp"
#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "option_checks.hpp"
#include "scenario_args.hpp"

namespace {

// Under mpirun every rank meets the same error; rank 0 says it for the job.
void print_error(const std::string& line) {
  if (dvp::pipeline::is_secondary_rank()) return;
  fmt::print(stderr, "dvp: {}\n", dvp::escape_control(line));
}

// Every command with its line for `dvp --help`, but the options (CLI11 objects of a
// kilobyte or more each, a sixth of the start-up's page faults) only of the command
// named on the line: all of them for --help-all or a line that names none (so its
// error is the same), none for --help.
void add_commands(CLI::App& app, const std::string& first) {
  using namespace dvp::cli;
  static constexpr const Command* kCommands[] = {
      &kRunCommand,   &kCheckCommand,  &kGoldenCommand, &kRenderCommand,   &kFiguresCommand,
      &kVideoCommand, &kFramesCommand, &kReportCommand, &kGenerateCommand, &kSweepCommand,
      &kTuneCommand,  &kExportCommand, &kImportCommand};
  const bool names_one = std::any_of(std::begin(kCommands), std::end(kCommands),
                                     [&](const Command* c) { return first == c->name; });
  const bool help = first == "--help" || first == "-h";
  for (const Command* c : kCommands) {
    CLI::App* cmd = app.add_subcommand(c->name, c->description);
    if (names_one ? first == c->name : !help) c->add_options(cmd);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Ctrl-C or a kill during `dvp video` or `dvp report` leaves no temporary file.
  dvp::install_temporary_file_cleanup();
  CLI::App app{"dvpsim: leaderless cooperative collision avoidance (desired vs planned)"};
  app.require_subcommand(1);
  dvp::cli::set_examples(
      &app, {"dvp run scenarios/fig1_two_mevs.toml -o run.json", "dvp video run.json -o run.mp4",
             "dvp report -o out/report", "dvp golden check",
             "dvp sweep experiments/quick.toml -o out/quick"});
  app.set_help_all_flag("--help-all");
  app.set_version_flag("--version", "dvp " DVP_VERSION " (run records dvpsim.run/1)");
  try {
    add_commands(app, argc > 1 ? argv[1] : "");
    dvp::cli::require_checked_numbers(app);
  } catch (const std::exception& e) {
    print_error(fmt::format("internal error: {}", e.what()));
    return 1;
  }
  try {
    app.parse(argc, argv);
    dvp::cli::print_tree_used();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    print_error(dvp::cli::parse_error_line(app, e));
    return 2;
  } catch (const dvp::InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const dvp::CheckFailed& e) {
    dvp::cli::print_tree_used();  // which baselines a failed check was against
    print_error(e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user named that cannot be created or read (a file where a folder is
    // needed, no permission): bad input, said in one line.
    print_error(dvp::filesystem_error_line(e));
    return 2;
  } catch (const std::bad_alloc&) {
    // Past a memory limit the machine sets (ulimit -v, a container): the bounds each
    // command keeps to are in docs/scenarios.md#memory.
    print_error(
        "out of memory: the limits and what each command holds within them are in "
        "docs/scenarios.md#memory");
    return 1;
  } catch (const std::exception& e) {
    print_error(fmt::format("internal error: {}", e.what()));
    return 1;
  }
  return 0;
}
