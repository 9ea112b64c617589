#pragma once
// Pieces every subcommand shares: value lists, model flags, loading a rotor, threads.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/inflow/environment.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/blade_file.hpp"

namespace hydrobem::cli {

// InputError("command line", option, rule): a bad option value (exit code 2).
[[noreturn]] void bad(const std::string& option, const std::string& rule);

// An input file's check for CLI11: why it cannot be read ("no such polar file 'x'", a name the system
// refuses), else accepted.
CLI::Validator readable_file(const std::string& what);

// "start:stop:step" (inclusive), "a,b,c" or one value. InputError names the option and the rule.
std::vector<double> parse_list(const std::string& text, const std::string& option);

// A switch given as --NAME or --no-NAME, or not at all (then the blade file's "model" block decides).
struct SwitchFlag {
  bool on = false, off = false;
  std::optional<bool> value() const { return on ? std::optional(true) : off ? std::optional(false) : std::nullopt; }
};

// The steady model's switches (model.md §3). Each flag given overrides the blade file's "model" block,
// whose unstated keys are BemOptions' defaults.
struct ModelFlags {
  SwitchFlag tip_loss, hub_loss, wake_rotation, drag_in_induction;
  std::optional<std::string> high_induction, reynolds;
  void add_to(CLI::App& app);
  // `model` (the blade file's) with the flags given applied.
  BemOptions options(const BemOptions& model) const;
};

// Inflow and site flags shared by curve and loads (model.md §5, §6, §8).
struct InflowFlags {
  std::string shear = "uniform";  // uniform | power:ALPHA | log:Z0 | table:FILE.csv
  std::optional<double> hub_depth, water_depth;
  int azimuths = 16;
  std::optional<std::string> skew;  // pitt-peters | glauert | none; else the blade file's model
  std::optional<double> cavitation_sf;
  void add_to(CLI::App& app);
  void apply(BemOptions& options) const;
  // The blade file's fluid and site, the flags' overrides and the current profile, all checked.
  Environment environment(const io::BladeFile& file) const;
};

struct LoadedRotor {
  io::BladeFile file;
  Rotor rotor;
  BemOptions options;  // the blade file's model with the command line's flags applied
};

// --elements N[:uniform|cosine] | stations, on every command that solves: overrides the blade file's
// "elements" (model.md §2). load() reads the blade file, applies the flag and builds the rotor; when
// neither states the elements and the stations are a coarse discretisation (estimate_discretisation
// beyond discretisation_tolerance), it says so on stderr with the flag that removes the error.
struct RotorFlags {
  std::string elements;  // empty: as the blade file says
  void add_to(CLI::App& app);
  // The flag's elements (nullopt when not given); InputError naming --elements when malformed.
  std::optional<Elements> parsed() const;
  // The options are the blade file's model with `model`'s and `inflow`'s flags applied; they and `speed`
  // (m/s) set the estimate's model and Reynolds number; outputs never depend on the estimate.
  LoadedRotor load(const std::string& path, const ModelFlags& model, const InflowFlags& inflow, double speed) const;

 private:
  std::string command_ = "hydrobem";
};

// Why a cavitation margin cannot be computed for this rotor and site ("" when it can).
std::string cavitation_unavailable_reason(const LoadedRotor& rotor, const Environment& env);

// Sets the OpenMP thread count (0: the runtime's default).
void set_threads(int threads);

// A cell of a CSV row: the shortest exact number, or empty for NaN (unavailable).
void append_cell(std::string& row, double v);

// A duration for a work estimate on stderr: "40 s", "12 min", "3.5 h", "2.1 days".
std::string duration_text(double seconds);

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
  int drawn_ = 0;  // the widest line drawn so far on the terminal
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
Command add_power_curve(CLI::App& root);
Command add_polar(CLI::App& root);
Command add_simulate(CLI::App& root);
Command add_equilibrium(CLI::App& root);  // cmd_equilibrium.cpp
Command add_design(CLI::App& root);
Command add_export(CLI::App& root);
Command add_optimize(CLI::App& root);
// The tools of `hydrobem polar`, each added to the polar group.
Command add_polar_xfoil(CLI::App& polar);
Command add_polar_extend(CLI::App& polar);
Command add_polar_correct3d(CLI::App& polar);
Command add_polar_convert(CLI::App& polar);
Command add_polar_info(CLI::App& polar);

// Reads a polar file (any supported format) and writes one, the format chosen by the output's extension
// (.json, .csv, .dat = AeroDyn AirfoilInfo v1.01); `source` is recorded where the format has room.
void write_polar_file(const std::string& path, const Polar& polar, const std::string& source);

}  // namespace hydrobem::cli
