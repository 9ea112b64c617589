#include "cli_run.hpp"

#include <catch2/catch.hpp>

#include "../support/input_files.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <sstream>
#include <sys/wait.h>
#include <termios.h>
#include <thread>
#include <unistd.h>

namespace hydrobem::test {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hydrobem-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string source_path(const std::string& relative) { return (fs::path(HYDROBEM_SOURCE_DIR) / relative).string(); }

CliResult run_cli(const std::string& args, const std::string& cwd) {
  static int counter = 0;
  const fs::path d = temp_dir("cli-run-" + std::to_string(++counter));
  const fs::path out = d / "stdout", err = d / "stderr";
  std::string cmd;
  if (!cwd.empty()) cmd += "cd '" + cwd + "' && ";
  cmd += std::string("'") + HYDROBEM_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove_all(d);
  return r;
}

CliResult run_cli_on_terminal(const std::string& args) {
  static int counter = 0;
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  REQUIRE(master >= 0);
  REQUIRE(::grantpt(master) == 0);
  REQUIRE(::unlockpt(master) == 0);
  const std::string terminal = ::ptsname(master);
  // Held open here too, so the master sees no hang-up before the shell opens the terminal or after it exits.
  const int slave = ::open(terminal.c_str(), O_RDWR | O_NOCTTY);
  REQUIRE(slave >= 0);
  termios mode{};
  REQUIRE(::tcgetattr(slave, &mode) == 0);
  ::cfmakeraw(&mode);
  REQUIRE(::tcsetattr(slave, TCSANOW, &mode) == 0);

  const fs::path d = temp_dir("cli-terminal-" + std::to_string(++counter));
  const fs::path out = d / "stdout";
  const std::string cmd = std::string("'") + HYDROBEM_CLI + "' " + args + " >'" + out.string() + "' 2>'" + terminal + "' </dev/null";
  std::atomic<int> status{-1};
  std::atomic<bool> done{false};
  std::thread child([&] {
    status = std::system(cmd.c_str());
    done = true;
  });
  // Read while the program runs (a terminal buffers a few kB); once it has exited, one more empty poll
  // means everything it wrote has been read.
  CliResult r;
  char buffer[4096];
  for (bool exited = false;;) {
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0 && (p.revents & POLLIN)) {
      const ssize_t n = ::read(master, buffer, sizeof buffer);
      if (n > 0) {
        r.err.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
    }
    if (exited) break;
    exited = done;
  }
  child.join();
  ::close(slave);
  ::close(master);
  r.exit_code = WIFEXITED(status.load()) ? WEXITSTATUS(status.load()) : -1;
  r.out = slurp(out);
  fs::remove_all(d);
  return r;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string f;
    std::istringstream ls(line);
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

std::size_t Table::col(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  return static_cast<std::size_t>(it - header.begin());
}

double Table::number(std::size_t row, const std::string& name) const {
  const std::string& cell = rows.at(row).at(col(name));
  REQUIRE_FALSE(cell.empty());
  return std::stod(cell);
}

Table table(const std::string& csv) {
  auto rows = parse_csv(csv);
  REQUIRE_FALSE(rows.empty());
  Table t;
  t.header = rows.front();
  t.rows.assign(rows.begin() + 1, rows.end());
  for (const auto& r : t.rows) REQUIRE(r.size() == t.header.size());
  return t;
}

std::vector<std::string> dir_listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hydrobem::test
