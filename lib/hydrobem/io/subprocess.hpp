#pragma once
// Running an external program (XFoil) safely: found on PATH, in a temporary directory removed however
// the run ends, as the leader of its own process group with a time limit, so that a timeout stops the
// whole tree (xvfb-run, Xvfb, xfoil).
#include <filesystem>
#include <string>
#include <vector>

namespace hydrobem::io {

// The executable `name` on PATH, or "" when there is none.
std::string find_on_path(const std::string& name);

// A fresh directory under the system's temporary directory, removed with its contents on destruction.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

struct ProcessEnd {
  bool ok = false;            // exited with status 0
  bool timed_out = false;     // stopped at the time limit
  bool log_overflow = false;  // stopped because its output passed max_log_bytes
};

// Runs argv (argv[0] a path) in `dir`, stdin from `input`, stdout and stderr to `log`. On timeout or
// log overflow the process group gets SIGTERM, then SIGKILL. Throws std::runtime_error if it cannot start.
ProcessEnd run_process(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                       const std::filesystem::path& input, const std::filesystem::path& log, double timeout_s,
                       std::uintmax_t max_log_bytes = 64u << 20);

}  // namespace hydrobem::io
