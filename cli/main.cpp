// dvp: the one command-line program. Exit codes: 0 success, 1 internal failure (or a
// failed check, e.g. golden drift), 2 bad input (one line on stderr naming the file).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.hpp"
#include "dvp/base/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dvpsim: leaderless cooperative collision avoidance (desired vs planned)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all");
  dvp::cli::add_run_command(app);
  dvp::cli::add_check_command(app);
  dvp::cli::add_golden_command(app);
  dvp::cli::add_render_command(app);
  dvp::cli::add_figures_command(app);
  dvp::cli::add_video_command(app);
  dvp::cli::add_frames_command(app);
  dvp::cli::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const dvp::InputError& e) {
    fmt::print(stderr, "dvp: {}\n", e.what());
    return 2;
  } catch (const dvp::CheckFailed& e) {
    fmt::print(stderr, "dvp: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "dvp: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
