// Every command's --help ends with examples, and the quick ones do what they say: run
// from a folder that holds the checkout's scenarios, experiments and test data (as the
// checkout's root does), in the order the commands build on each other's outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dvp_process.hpp"

namespace {

namespace fs = std::filesystem;
using dvp_test::run_dvp;

// The names listed under "Subcommands:" in a help text.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool listing = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing && line.empty()) {
      listing = false;
    }
  }
  return names;
}

// The lines under "Examples:", without their indent.
std::vector<std::string> examples(const std::string& help) {
  std::vector<std::string> lines;
  const auto at = help.find("\nExamples:\n");
  if (at == std::string::npos) return lines;
  std::istringstream in(help.substr(at + 11));
  std::string line;
  while (std::getline(in, line) && line.rfind("  ", 0) == 0) lines.push_back(line.substr(2));
  return lines;
}

std::string help_of(const std::vector<std::string>& command) {
  std::vector<std::string> args = command;
  args.push_back("--help");
  const auto r = run_dvp(args);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s = "dvp";
  for (const auto& w : words) s += " " + w;
  return s;
}

TEST(CliHelp, EveryCommandEndsItsHelpWithExamplesOfItself) {
  std::vector<std::vector<std::string>> todo{{}};
  int seen = 0;
  while (!todo.empty()) {
    const std::vector<std::string> command = todo.back();
    todo.pop_back();
    const std::string help = help_of(command);
    const auto lines = examples(help);
    EXPECT_FALSE(lines.empty()) << joined(command) << " --help has no examples";
    for (const auto& line : lines) {
      // A line runs this command (or, for the program, any), perhaps under mpirun.
      const auto at = line.find(joined(command));
      EXPECT_TRUE(at == 0 || (line.rfind("mpirun ", 0) == 0 && at != std::string::npos))
          << joined(command) << ": " << line;
    }
    for (const auto& name : subcommands(help)) {
      auto next = command;
      next.push_back(name);
      todo.push_back(next);
    }
    ++seen;
  }
  EXPECT_GE(seen, 20);  // the program, 13 commands and their 6 nested ones
}

TEST(CliHelp, TheQuickExamplesWork) {
  const fs::path d = dvp_test::scratch_folder("help-examples");
  for (const char* folder : {"scenarios", "experiments", "tests"})
    fs::create_directory_symlink(fs::path(DVP_SOURCE_DIR) / folder, d / folder);
  // Slow ones (report, sweep, tune, figures, golden check and update) and import csv
  // (it needs the user's own CSV) are left to their own tests.
  const std::vector<std::vector<std::string>> quick{
      {"run"},           {"check"},  {"render"},   {"video"},
      {"frames"},        {"export"}, {"generate"}, {"import", "commonroad"},
      {"golden", "diff"}};
  int ran = 0;
  for (const auto& command : quick) {
    for (const auto& line : examples(help_of(command))) {
      const std::string shell =
          "cd '" + d.string() + "' && " + DVP_BINARY + line.substr(3) + " >/dev/null 2>err.txt";
      const int status = std::system(shell.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      // golden diff's example compares a Cairo frame with a GL one: they differ (exit 1).
      const std::set<int> allowed = command[0] == "golden" ? std::set<int>{0, 1} : std::set<int>{0};
      EXPECT_TRUE(allowed.count(code)) << line << ": exit " << code << "\n"
                                       << dvp_test::read_text(d / "err.txt");
      ++ran;
    }
  }
  EXPECT_GE(ran, 17);
  EXPECT_TRUE(fs::exists(d / "diff.png"));
  fs::remove_all(d);
}

}  // namespace
