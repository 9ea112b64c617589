#pragma once
// Pieces every subcommand shares: value lists, model flags, loading a rotor, threads.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace hydrobem::cli {

// "start:stop:step" (inclusive), "a,b,c" or one value. InputError names the option and the rule.
std::vector<double> parse_list(const std::string& text, const std::string& option);

struct ModelFlags {
  bool no_tip_loss = false, no_hub_loss = false, no_wake_rotation = false, no_drag_in_induction = false;
  std::string high_induction = "buhl";
  void add_to(CLI::App& app);
  BemOptions options() const;
};

struct LoadedRotor {
  io::BladeFile file;
  Rotor rotor;
};
LoadedRotor load_rotor(const std::string& path);

// Sets the OpenMP thread count (0: the runtime's default).
void set_threads(int threads);

// Throws InputError("command line", option, ...) unless v is finite and inside [lo, hi].
void require_range(double v, const std::string& option, double lo, double hi);

}  // namespace hydrobem::cli

namespace hydrobem::cli {

// Progress on stderr for long runs: shown with --progress, or on a terminal once a run passes 2 s.
class Progress {
 public:
  Progress(std::string label, std::size_t total, bool forced);
  void update(std::size_t done);
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  bool forced_, shown_ = false, tty_;
  double start_;
};

// A subcommand: its CLI11 parser and what runs it (returns the exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_curve(CLI::App& root);
Command add_loads(CLI::App& root);
Command add_import(CLI::App& root);

}  // namespace hydrobem::cli
