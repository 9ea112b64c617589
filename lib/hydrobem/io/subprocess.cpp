#include "hydrobem/io/subprocess.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "hydrobem/io/text.hpp"

extern char** environ;

namespace hydrobem::io {

namespace fs = std::filesystem;

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  for (const auto dir : tokens(path ? path : "", ":")) {
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
  }
  return {};
}

TempDir::TempDir(const std::string& prefix) {
  std::string tmpl = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory in " + fs::temp_directory_path().string());
  path = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

ProcessEnd run_process(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& script,
                       const fs::path& log, double timeout_s, std::uintmax_t max_log) {
  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&fa);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  posix_spawn_file_actions_addopen(&fa, 0, script.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD, SIGUSR1}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &fa, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));

  const auto start = std::chrono::steady_clock::now();
  ProcessEnd end;
  for (int tick = 0;; ++tick) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      end.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      return end;
    }
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::error_code ec;
    end.timed_out = t > timeout_s;
    end.log_overflow = tick % 16 == 0 && fs::file_size(log, ec) > max_log;
    if (end.timed_out || end.log_overflow) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // TERM first, and a moment for Xvfb to remove its lock file; then KILL whatever is left.
  ::kill(-pid, SIGTERM);
  bool reaped = false;
  for (int i = 0; i < 30 && ::kill(-pid, 0) == 0; ++i) {
    int status = 0;
    reaped = reaped || ::waitpid(pid, &status, WNOHANG) == pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(-pid, SIGKILL);
  if (!reaped) ::waitpid(pid, nullptr, 0);
  return end;
}

}  // namespace hydrobem::io
