// hydrobem tide (issue 20 §1): the series a constituents file makes, its flood and ebb on stderr, and every
// class of bad constituents file exiting 2 with the file, the line and the rule, writing nothing.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/input_files.hpp"
#include "hydrobem/core/constants.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hydrobem::test;

const std::string header = "name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg\n";

}  // namespace

TEST_CASE("tide CLI: the series at every step, flood and ebb about the principal axis, springs and neaps on stderr", "[cli][tide]") {
  const std::string dir = temp_dir("tide-series");
  // M2 and S2 along 30° with a residual along it: springs a_M2 + a_S2 ± the residual, neaps a_M2 − a_S2 ± it.
  write_text(fs::path(dir) / "site.csv", header + "M2,,2.0,0.1,30,45\nS2,30.0,0.7,0.05,30,80\nresidual,,0.1,,30,\n");
  const CliResult r = run_cli("tide site.csv --duration 2592000 --step 300 -o series.csv", dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_csv(slurp(fs::path(dir) / "series.csv"));
  REQUIRE(rows.size() == 1 + 2592000 / 300 + 1);
  const std::vector<std::string> head{"time_s", "u_mps", "v_mps", "speed_mps", "direction_deg", "phase"};
  CHECK(rows[0] == head);
  int flood = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == 6);
    const double t = std::stod(rows[i][0]), u = std::stod(rows[i][1]), v = std::stod(rows[i][2]), speed = std::stod(rows[i][3]);
    CHECK(t == 300.0 * static_cast<double>(i - 1));
    CHECK(speed == Approx(std::hypot(u, v)).epsilon(1e-15));
    const double along = u * std::cos(30.0 * hydrobem::deg) + v * std::sin(30.0 * hydrobem::deg);
    CHECK(rows[i][5] == (along >= 0.0 ? "flood" : "ebb"));
    flood += rows[i][5] == "flood";
    const double direction = std::stod(rows[i][4]);
    CHECK(direction >= 0.0);
    CHECK(direction < 360.0);
    CHECK(std::fabs(std::remainder(direction - std::atan2(v, u) / hydrobem::deg, 360.0)) < 1e-9);
  }
  CHECK(flood > 0);
  // stderr: the axis, each direction's share, peak and half-cycle peaks (two decimals).
  CHECK(r.err.find("principal axis 30.00 deg") != std::string::npos);
  CHECK(r.err.find("flood ") != std::string::npos);
  CHECK(r.err.find("peak 2.80 m/s, half-cycle peaks 1.40 (neaps) to 2.80 m/s (springs)") != std::string::npos);
  CHECK(r.err.find("ebb ") != std::string::npos);
  CHECK(r.err.find("peak 2.60 m/s, half-cycle peaks 1.20 (neaps) to 2.60 m/s (springs)") != std::string::npos);
  // --axis turns the flood's definition: across the flow, the phases split by the minor axes.
  const CliResult across = run_cli("tide site.csv --duration 86400 --axis 120", dir);
  REQUIRE(across.exit_code == 0);
  CHECK(across.err.find("principal axis 120.00 deg (counter-clockwise from east; --axis)") != std::string::npos);
  // A year at 10-minute steps by default.
  const CliResult year = run_cli("tide site.csv -o year.csv", dir);
  REQUIRE(year.exit_code == 0);
  CHECK(parse_csv(slurp(fs::path(dir) / "year.csv")).size() == 1 + 8766 * 6 + 1);
}

TEST_CASE("tide CLI: every class of bad constituents file exits 2 naming the file, the line and the rule, writing nothing",
          "[cli][tide]") {
  const std::string dir = temp_dir("tide-bad");
  const struct {
    const char* what;
    std::string text;
    const char* where;
    const char* rule;
  } cases[] = {
      {"empty", "", "line 1", "empty file"},
      {"a wrong header", "name,speed,major,minor,inclination,phase\nM2,,1,0,0,0\n", "line 1", "the header must be"},
      {"an unknown name without a speed", header + "M2,,1,0,0,0\nX9,,0.2,0,0,0\n", "line 3", "'X9' is not a constituent hydrobem knows"},
      {"a name twice", header + "M2,,1,0,0,0\nS2,,0.3,0,0,0\nm2,,0.1,0,0,0\n", "line 4", "named twice (first on line 2)"},
      {"a negative major axis", header + "M2,,-1,0,0,0\n", "line 2", "major_mps must be >= 0"},
      {"a minor axis beyond the major", header + "M2,,1,1.5,0,0\n", "line 2", "|minor_mps| must not exceed major_mps"},
      {"not a number", header + "M2,,1,0,north,0\n", "line 2", "inclination_deg must be a finite number (got 'north')"},
      {"too few fields", header + "M2,,1,0,0\n", "line 2", "expected 6 fields"},
      {"a speed out of range", header + "M2,400,1,0,0,0\n", "line 2", "speed_deg_per_h must lie within (0, 360]"},
      {"a zero speed", header + "M2,0,1,0,0,0\n", "line 2", "speed_deg_per_h must lie within (0, 360]"},
      {"a phase out of range", header + "M2,,1,0,0,720\n", "line 2", "phase_deg must lie within [-360, 360]"},
      {"a missing major axis", header + "M2,,,0,0,0\n", "line 2", "major_mps is required"},
      {"a residual with a phase", header + "M2,,1,0,0,0\nresidual,,0.1,,30,15\n", "line 3", "the residual (mean) current has no phase_deg"},
      {"no rows", header + "\n", "line 2", "no rows"},
      {"a NaN", header + "M2,,nan,0,0,0\n", "line 2", "major_mps must be a finite number"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    write_text(fs::path(dir) / "bad.csv", c.text);
    const CliResult r = run_cli("tide bad.csv -o out.csv", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("bad.csv: " + std::string(c.where) + ": ") != std::string::npos);
    CHECK(r.err.find(c.rule) != std::string::npos);
    CHECK_FALSE(fs::exists(fs::path(dir) / "out.csv"));
  }
  // Bad options: the command line named.
  write_text(fs::path(dir) / "good.csv", header + "M2,,1,0,0,0\n");
  for (const char* option : {"--step 0", "--step 0.1", "--duration -5", "--axis 400"}) {
    INFO(option);
    const CliResult r = run_cli(std::string("tide good.csv -o out.csv ") + option, dir);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("command line: --") != std::string::npos);
    CHECK_FALSE(fs::exists(fs::path(dir) / "out.csv"));
  }
}

// power-curve --resource tide: (issue 20 §1): the year's record as each direction's time average, against the
// histogram route a user would take by hand — the `tide` series binned at 0.1 m/s (the method of bins) into
// a speed_mps,hours file — to 0.1 %; flood + ebb is the total; the ebb's speed factor moves the ebb alone.
TEST_CASE("tide CLI: power-curve over a tide's year equals the histogram route of its series, per direction",
          "[cli][tide][power_curve][energy]") {
  const std::string dir = temp_dir("tide-energy");
  write_text(fs::path(dir) / "site.csv", header + "M2,,2.2,0.1,30,45\nS2,,0.8,0.05,30,80\nN2,,0.4,0.02,30,10\nresidual,,0.1,,30,\n");
  const std::string curve = "power-curve " + q(source_path("blades/rm1.json")) + " --speeds 0:4:0.05 --rated-power 500000 -o pc.csv";
  const CliResult tide = run_cli(curve + " --resource tide:site.csv --summary tide.json", dir);
  INFO(tide.err);
  REQUIRE(tide.exit_code == 0);
  const nlohmann::json t = nlohmann::json::parse(slurp(fs::path(dir) / "tide.json"));
  const double total = t["annual_energy_MWh"].get<double>();
  CHECK(t["flood_energy_MWh"].get<double>() + t["ebb_energy_MWh"].get<double>() == Approx(total).epsilon(1e-12));
  CHECK(t["flood_share"].get<double>() + t["ebb_share"].get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(t["record_samples"].get<long>() == 8766 * 6 + 1);
  // The histogram route: hours per 0.1 m/s bin of the same record, at the bins' centres.
  REQUIRE(run_cli("tide site.csv -o series.csv", dir).exit_code == 0);
  const auto rows = parse_csv(slurp(fs::path(dir) / "series.csv"));
  std::map<long, double> hours;
  for (std::size_t i = 1; i < rows.size(); ++i) hours[std::lround(std::stod(rows[i][3]) / 0.1)] += 1.0 / 6.0;
  std::string histogram = "speed_mps,hours\n";
  for (const auto& [bin, h] : hours) histogram += std::to_string(0.1 * static_cast<double>(bin)) + "," + std::to_string(h) + "\n";
  write_text(fs::path(dir) / "binned.csv", histogram);
  const CliResult binned = run_cli(curve + " --resource binned.csv --summary binned.json", dir);
  REQUIRE(binned.exit_code == 0);
  const double by_bins = nlohmann::json::parse(slurp(fs::path(dir) / "binned.json"))["annual_energy_MWh"].get<double>();
  INFO("tide " << total << " MWh, bins " << by_bins << " MWh");
  CHECK(total == Approx(by_bins).epsilon(1e-3));
  CHECK(total > 100.0);
  // A slower ebb: the flood's energy unchanged, the ebb's smaller.
  const CliResult slow = run_cli(curve + " --resource tide:site.csv --ebb-speed-factor 0.8 --summary slow.json", dir);
  REQUIRE(slow.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(slurp(fs::path(dir) / "slow.json"));
  CHECK(s["flood_energy_MWh"].get<double>() == Approx(t["flood_energy_MWh"].get<double>()).epsilon(1e-12));
  CHECK(s["ebb_energy_MWh"].get<double>() < 0.8 * t["ebb_energy_MWh"].get<double>());
  // Each direction's power-weighted speed: for M2 alone along the axis, u = a cos(ωt), the flood's is
  // a (mean of cos³ over its half-cycle)^{1/3} = a (4 / 3π)^{1/3}; a 1/7 power law scales it by U_PWA/U_hub.
  write_text(fs::path(dir) / "m2.csv", header + "M2,,2.0,0,30,0\n");
  const CliResult m2 = run_cli(curve + " --resource tide:m2.csv --summary m2.json", dir);
  REQUIRE(m2.exit_code == 0);
  const nlohmann::json m = nlohmann::json::parse(slurp(fs::path(dir) / "m2.json"));
  // The year holds 705.6 M2 cycles: the part cycle moves the mean cube by at most about 0.6/705, its cube root
  // by a third of that (3e-4).
  CHECK(m["flood_u_pwa_mps"].get<double>() == Approx(2.0 * std::cbrt(4.0 / (3.0 * hydrobem::pi))).epsilon(3e-4));
  CHECK(m["ebb_u_pwa_mps"].get<double>() == Approx(m["flood_u_pwa_mps"].get<double>()).epsilon(3e-4));
  CHECK(m["flood_share"].get<double>() == Approx(0.5).epsilon(1e-3));
  const CliResult sheared = run_cli(curve + " --shear power:7 --resource tide:m2.csv --summary m2s.json", dir);
  REQUIRE(sheared.exit_code == 0);
  const nlohmann::json ms = nlohmann::json::parse(slurp(fs::path(dir) / "m2s.json"));
  CHECK(ms["flood_u_pwa_mps"].get<double>() == Approx(ms["u_pwa_over_hub"].get<double>() * m["flood_u_pwa_mps"].get<double>()).epsilon(1e-12));
  // The factor belongs to a tide; a bad step is the command line's.
  const CliResult stray = run_cli(curve + " --resource rayleigh:1.5 --ebb-speed-factor 0.8", dir);
  CHECK(stray.exit_code == 2);
  CHECK(stray.err.find("--ebb-speed-factor: applies to --resource tide:FILE only") != std::string::npos);
  const CliResult step = run_cli(curve + " --resource tide:site.csv,step=0", dir);
  CHECK(step.exit_code == 2);
  CHECK(step.err.find("command line: --resource: a tide's step=S") != std::string::npos);
  CHECK_FALSE(fs::exists(fs::path(dir) / "pc.csv.tmp"));
}
