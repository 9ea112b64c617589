// hydrobem command-line tool: parse → load → compute → write, one file per subcommand.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli_common.hpp"
#include "hydrobem/core/error.hpp"

namespace hydrobem::cli {
Command add_waves(CLI::App& root);  // cmd_waves.cpp
Command add_tide(CLI::App& root);   // cmd_tide.cpp
}  // namespace hydrobem::cli

int main(int argc, char** argv) {
  using namespace hydrobem;
  CLI::App app{"hydrobem: Blade Element Momentum performance of marine hydrokinetic turbine rotors"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hydrobem 0.1.0");
  const cli::Command commands[] = {cli::add_curve(app), cli::add_loads(app), cli::add_power_curve(app), cli::add_import(app),
                                    cli::add_polar(app), cli::add_simulate(app), cli::add_equilibrium(app), cli::add_waves(app), cli::add_tide(app), cli::add_design(app), cli::add_export(app),
                                    cli::add_optimize(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hydrobem: %s\nRun 'hydrobem --help' or 'hydrobem <command> --help'.\n", e.what());
    return 2;
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const InputError& e) {
    for (const auto& p : e.reported())
      std::fprintf(stderr, "hydrobem: %s%s%s: %s\n", p.file.c_str(), p.where.empty() ? "" : ": ", p.where.c_str(),
                   p.message.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrobem: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
