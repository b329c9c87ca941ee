#pragma once
// One file per subcommand (DESIGN.md). Each add_*_command registers its options on the
// app and a callback that does the work; errors are thrown (InputError -> exit 2).
#include <CLI/CLI.hpp>

namespace dvp::cli {

void add_run_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_golden_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_figures_command(CLI::App& app);
void add_video_command(CLI::App& app);
void add_frames_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_import_command(CLI::App& app);

}  // namespace dvp::cli
