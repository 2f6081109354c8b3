// Small helpers shared by the tests that write files.
#pragma once

#include "internal/splitmix64.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace featurelines::testing {

/// A fresh directory per use, removed at the end of its scope. Named after the process and
/// a counter, so test executables running in parallel never share one.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("featurelines_" + prefix + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The tests' own generator (the library's splitmix64), so the fixtures are the same on
/// every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return state_.next(); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double gaussian() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * M_PI * v);
  }

 private:
  detail::SplitMix64 state_;
};

/// The whole content of a file ("" if it cannot be read).
inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

#ifdef FEATURELINES_PROGRAM
/// One run of the program: its exit status (124: timed out; 128 + n: killed by signal n;
/// -1: not exited) and what it printed.
struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
};

/// Runs the program in `dir` (relative names are relative to it) under a time limit, so a
/// hang shows as exit status 124; `redirect` replaces the capture of standard output (e.g.
/// "> /dev/full", then `out` is empty).
inline ProgramRun run_program(const TempDir& dir, const std::string& arguments,
                              int seconds = 120, const std::string& redirect = "") {
  const std::string command = "cd '" + dir.path().string() + "' && timeout -k 5 " +
                              std::to_string(seconds) + " '" + FEATURELINES_PROGRAM + "' " +
                              arguments + " " + (redirect.empty() ? "> out.txt" : redirect) +
                              " 2> err.txt";
  const int status = std::system(command.c_str());
  ProgramRun run;
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  run.out = read_bytes(dir.file("out.txt"));
  run.err = read_bytes(dir.file("err.txt"));
  std::filesystem::remove(dir.file("out.txt"));
  std::filesystem::remove(dir.file("err.txt"));
  return run;
}
#endif

}  // namespace featurelines::testing
