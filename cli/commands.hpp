#pragma once
// One file per subcommand (docs/design.md#the-command-line). Each defines its Command: the name and
// the line `dvp --help` shows, and add_options, which registers the options, any nested subcommands
// and a callback that does the work; errors are thrown (InputError -> exit 2).
#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string>

namespace dvp::cli {

struct Command {
  const char* name;
  const char* description;
  void (*add_options)(CLI::App* cmd);
};

// The "Examples:" section that ends a command's --help: command lines run from the
// checkout's root, each doing what a first-time user of the command does most often
// (tests/cli/help_examples_test.cpp runs the quick ones).
inline void set_examples(CLI::App* cmd, std::initializer_list<const char*> lines) {
  std::string footer = "\nExamples:";
  for (const char* line : lines) footer += std::string("\n  ") + line;
  cmd->footer(footer);
}

extern const Command kRunCommand;
extern const Command kCheckCommand;
extern const Command kGoldenCommand;
extern const Command kRenderCommand;
extern const Command kFiguresCommand;
extern const Command kVideoCommand;
extern const Command kFramesCommand;
extern const Command kReportCommand;
extern const Command kGenerateCommand;
extern const Command kSweepCommand;
extern const Command kTuneCommand;
extern const Command kExportCommand;
extern const Command kImportCommand;

}  // namespace dvp::cli
