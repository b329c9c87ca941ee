#pragma once
// Runs the built `dvp` with `args` (shell words), or any command line: exit code, stdout
// and stderr. Shared by the pipeline's command-line tests.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace dvp::test {

struct DvpRun {
  int code = -1;
  std::string out;
  std::string err;
};

// `command` (a shell command line) with its stdout and stderr.
inline DvpRun run_command(const std::string& command) {
  static int counter = 0;
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      fmt::format("dvp-pipeline-cli-err-{}-{}", ::getpid(), counter++);
  const std::string cmd = fmt::format("{} 2>'{}'", command, err_file.string());
  DvpRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return r;
}

inline DvpRun run_dvp(const std::string& args) {
  return run_command(fmt::format("'{}' {}", DVP_BINARY, args));
}

#ifdef DVP_MPIRUN
// "mpirun -np 2 ... dvp", to which the test adds dvp's arguments. Two ranks on a machine
// of two cores or fewer need --oversubscribe, and root needs mpirun's explicit consent.
// OpenMPI unloads its components at MPI_Finalize, so LeakSanitizer (make test-sanitize)
// reports their setup allocations as "<unknown module>", which no suppression can name:
// leak detection is off in these processes (ASan's other checks stay on, exit code 86);
// the same dvp code is leak-checked by the tests without MPI.
inline std::string mpirun_two_ranks() {
  return fmt::format("ASAN_OPTIONS=detect_leaks=0:exitcode=86 '{}' -np 2 --oversubscribe{} '{}'",
                     DVP_MPIRUN, ::geteuid() == 0 ? " --allow-run-as-root" : "", DVP_BINARY);
}
#endif

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A CSV table without its last column (results.csv's and progress.csv's wall_s).
inline std::string without_last_column(const std::string& csv) {
  std::string out;
  std::size_t start = 0;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    const std::string line = csv.substr(start, end - start);
    out += line.substr(0, line.rfind(',')) + "\n";
    start = end + 1;
  }
  return out;
}

}  // namespace dvp::test
