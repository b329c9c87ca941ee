#pragma once
// Runs the built `dvp` binary (DVP_BINARY) without a shell, so arguments with spaces or
// control characters reach it as they are; stdout and stderr are captured separately.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace dvp_test {

namespace fs = std::filesystem;

struct DvpResult {
  int code = -1;    // exit code, or -1 if killed by a signal
  int signal = 0;   // the signal that ended it, if any
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// True if `s` holds a C0 control character other than the line feeds ending its lines,
// or DEL.
inline bool has_raw_control(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return (c < 0x20 && c != '\n') || c == 0x7f;
  });
}

// Starts dvp with `args`, stdout and stderr to the given files. Default signal actions;
// an address-space limit (as `ulimit -v`) when `address_space_bytes` is not 0.
inline pid_t spawn_dvp(const std::vector<std::string>& args, const fs::path& out_file,
                       const fs::path& err_file, rlim_t address_space_bytes = 0) {
  std::vector<std::string> argv_text{DVP_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(127);
    ::dup2(out, 1);
    ::dup2(err, 2);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
    if (address_space_bytes != 0) {
      const rlimit limit{address_space_bytes, address_space_bytes};
      if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(127);
    }
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

inline DvpResult wait_dvp(pid_t pid, const fs::path& out_file, const fs::path& err_file) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  DvpResult r;
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return r;
}

inline DvpResult run_dvp(const std::vector<std::string>& args, rlim_t address_space_bytes = 0) {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() / ("dvp-cli-test-" + std::to_string(::getpid()) +
                                                     "-" + std::to_string(counter++));
  const fs::path out = base.string() + ".out", err = base.string() + ".err";
  return wait_dvp(spawn_dvp(args, out, err, address_space_bytes), out, err);
}

// Expects exit 2, nothing on stdout and exactly `line` on stderr.
inline void expect_one_line(const std::vector<std::string>& args, const std::string& line) {
  const DvpResult r = run_dvp(args);
  std::string shown;
  for (const auto& a : args) shown += " " + a;
  EXPECT_EQ(r.code, 2) << "dvp" << shown << "\n" << r.err;
  EXPECT_EQ(r.err, line + "\n") << "dvp" << shown;
  EXPECT_EQ(r.out, "") << "dvp" << shown;
}

// Expects exit 2 and one short line "dvp: ..." on stderr, without raw control characters.
inline void expect_some_line(const std::vector<std::string>& args) {
  const DvpResult r = run_dvp(args);
  std::string shown;
  for (const auto& a : args) shown += " " + a;
  EXPECT_EQ(r.code, 2) << "dvp" << shown << "\n" << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << "dvp" << shown << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("dvp: ", 0), 0u) << r.err;
  EXPECT_FALSE(has_raw_control(r.err)) << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
}

// A fresh, empty folder for one test.
inline fs::path scratch_folder(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("dvp-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace dvp_test
