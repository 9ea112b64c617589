// hydrobem power-curve as a user runs it (model.md §4): shape of the curve, limits, and annual energy
// checked against an independent integration of the written curve.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

using namespace hydrobem::test;

namespace {

struct Curve {
  std::map<std::string, std::vector<double>> col;
  std::size_t rows = 0;
};

Curve read_curve(const std::string& csv) {
  const auto rows = parse_csv(csv);
  Curve c;
  REQUIRE(rows.size() >= 2);
  for (std::size_t r = 1; r < rows.size(); ++r)
    for (std::size_t k = 0; k < rows[0].size(); ++k)
      c.col[rows[0][k]].push_back(rows[r][k].empty() ? std::nan("") : std::stod(rows[r][k]));
  c.rows = rows.size() - 1;
  return c;
}

const std::string rm1_args = " --rated-power 500e3 --rpm-range 0:11.5 --cut-in 0.5 --cut-out 3.0 --hub-depth 20";

// Rayleigh density written out here (mean ū: σ = ū √(2/π)).
double rayleigh_pdf(double u, double mean) {
  const double s = mean * std::sqrt(2.0 / M_PI);
  return u <= 0 ? 0.0 : u / (s * s) * std::exp(-u * u / (2 * s * s));
}

}  // namespace

TEST_CASE("variable-speed-pitch power curve is continuous - monotone to rated - flat at rated - inside its limits", "[cli][power_curve]") {
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 0:3.5:0.01" + rm1_args);
  REQUIRE(r.exit_code == 0);
  const Curve c = read_curve(r.out);
  REQUIRE(c.rows == 351);
  const auto& u = c.col.at("speed_mps");
  const auto& p = c.col.at("power_W");
  const auto& region = c.col.at("region");
  bool seen_rated = false;
  for (std::size_t i = 0; i < c.rows; ++i) {
    INFO("U = " << u[i]);
    CHECK(c.col.at("limits_held")[i] == 1);
    CHECK(c.col.at("converged")[i] == 1);
    CHECK(c.col.at("rpm")[i] <= 11.5 + 1e-9);
    CHECK(c.col.at("pitch_deg")[i] >= -1e-12);
    CHECK(c.col.at("pitch_deg")[i] <= 45.0 + 1e-12);
    CHECK(p[i] <= 500e3 * 1.001);
    if (u[i] < 0.5 - 1e-9) CHECK(region[i] == 1);
    if (u[i] > 3.0 + 1e-9) CHECK(region[i] == 4);
    if (region[i] == 3) {
      seen_rated = true;
      CHECK(std::fabs(p[i] - 500e3) <= 0.001 * 500e3);
    }
    if (i > 0 && region[i] == 2 && region[i - 1] == 2) {
      CHECK(p[i] >= p[i - 1]);                        // monotone up to rated
      CHECK(p[i] - p[i - 1] < 0.02 * 500e3);          // no jump larger than the slope allows at 0.01 m/s
    }
    if (i > 0 && region[i] == 3 && region[i - 1] == 2) CHECK(std::fabs(p[i] - p[i - 1]) < 0.02 * 500e3);  // joins rated
  }
  CHECK(seen_rated);
}

TEST_CASE("annual energy equals an independent integral of the written curve over a Rayleigh resource", "[cli][power_curve][energy]") {
  const std::string dir = temp_dir("pc-energy");
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 0:3:0.05" + rm1_args +
                         " --resource rayleigh:1.5 --summary '" + dir + "/energy.json'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());  // the summary went to the file
  const Curve c = read_curve(r.out);
  std::ifstream in(dir + "/energy.json");
  REQUIRE(in);
  const auto j = nlohmann::json::parse(in);
  // Trapezoid on 30 000 points of the linear interpolant; above 3 m/s (cut-out) the power is zero.
  const auto& u = c.col.at("speed_mps");
  const auto& p = c.col.at("power_W");
  double mean = 0.0;
  const int n = 30000;
  for (int k = 0; k <= n; ++k) {
    const double x = 3.0 * k / n;
    std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x / 0.05), u.size() - 2);
    const double t = (x - u[i]) / (u[i + 1] - u[i]);
    const double w = (k == 0 || k == n ? 0.5 : 1.0) * 3.0 / n;
    mean += w * (p[i] + t * (p[i + 1] - p[i])) * rayleigh_pdf(x, 1.5);
  }
  const double energy_MWh = mean * 8766.0 / 1e6;
  CHECK(j.at("annual_energy_MWh").get<double>() == Approx(energy_MWh).epsilon(1e-3));
  CHECK(j.at("mean_power_W").get<double>() == Approx(mean).epsilon(1e-3));
  CHECK(j.at("capacity_factor").get<double>() == Approx(mean / 500e3).epsilon(1e-3));
  CHECK(j.at("probability_outside_speeds").get<double>() < 1e-12);  // 0..3 m/s plus the parked tail cover it all
  CHECK(j.at("hours_at_rated").get<double>() > 0.0);
}

TEST_CASE("a histogram resource sums power times probability at its speeds", "[cli][power_curve][energy]") {
  const std::string dir = temp_dir("pc-hist");
  {
    std::ofstream f(dir + "/site.csv");
    f << "speed_mps,hours\n1.0,3000\n1.5,4000\n2.5,1766\n";
  }
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 1,1.5,2.5" + rm1_args +
                         " --resource '" + dir + "/site.csv' --summary '" + dir + "/e.json'");
  REQUIRE(r.exit_code == 0);
  const Curve c = read_curve(r.out);
  std::ifstream in(dir + "/e.json");
  const auto j = nlohmann::json::parse(in);
  const auto& p = c.col.at("power_W");
  const double expected_Wh = p[0] * 3000 + p[1] * 4000 + p[2] * 1766;  // the hours sum to 8766
  CHECK(j.at("annual_energy_MWh").get<double>() == Approx(expected_Wh / 1e6).epsilon(1e-9));
  CHECK(j.at("hours_at_rated").get<double>() == Approx(1766.0).epsilon(1e-9));
}

TEST_CASE("variable-speed-stall holds rated power by slowing below the optimum", "[cli][power_curve]") {
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 1:3:0.1 --control variable-speed-stall" + rm1_args);
  REQUIRE(r.exit_code == 0);
  const Curve c = read_curve(r.out);
  const auto& region = c.col.at("region");
  int rated = 0;
  for (std::size_t i = 0; i < c.rows; ++i) {
    CHECK(c.col.at("pitch_deg")[i] == 0.0);
    if (region[i] != 3) continue;
    ++rated;
    CHECK(c.col.at("limits_held")[i] == 1);
    CHECK(std::fabs(c.col.at("power_W")[i] - 500e3) <= 500 + 1e-6);
    CHECK(c.col.at("rpm")[i] < 11.5);  // slowed down into stall
    if (i > 0 && region[i - 1] == 3) CHECK(c.col.at("tsr")[i] < c.col.at("tsr")[i - 1]);
  }
  CHECK(rated > 5);
}

TEST_CASE("fixed-speed without pitch control reports power above rated and says so", "[cli][power_curve]") {
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 1:3:0.5 --control fixed-speed --rpm 11.5 --rated-power 300e3");
  REQUIRE(r.exit_code == 0);
  const Curve c = read_curve(r.out);
  bool flagged = false;
  for (std::size_t i = 0; i < c.rows; ++i) {
    CHECK(c.col.at("rpm")[i] == 11.5);
    if (c.col.at("power_W")[i] > 300e3 * 1.001) {
      CHECK(c.col.at("limits_held")[i] == 0);  // never silently above rated
      CHECK(c.col.at("region")[i] == 3);
      flagged = true;
    }
  }
  CHECK(flagged);
  CHECK_THAT(r.err, Catch::Contains("rated power cannot be held"));
}

TEST_CASE("auto design TSR is the maximum of the Cp curve", "[cli][power_curve]") {
  const std::string dir = temp_dir("pc-tsr");
  const auto r = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 1 --rated-power 1e9 --resource rayleigh:1.5 --summary '" + dir + "/e.json'");
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/e.json");
  const double tsr = nlohmann::json::parse(in).at("tsr_design").get<double>();
  // Independent check with curve: Cp at λ* is not below Cp anywhere on a fine scan around it.
  std::ostringstream list;
  list << tsr - 0.3 << ':' << tsr + 0.3 << ":0.01";
  const auto scan = run_cli("curve '" + source_path("blades/rm1.json") + "' --speed 3 --tsr " + list.str());
  std::ostringstream at;
  at.precision(17);
  at << tsr;
  const auto best = run_cli("curve '" + source_path("blades/rm1.json") + "' --speed 3 --tsr " + at.str());
  const double cp_star = std::stod(parse_csv(best.out)[1][5]);
  const auto rows = parse_csv(scan.out);
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(std::stod(rows[i][5]) <= cp_star + 1e-9);
}

TEST_CASE("power-curve rejects inconsistent control settings", "[cli][power_curve][errors]") {
  const std::string b = "power-curve '" + source_path("blades/rm1.json") + "' --speeds 1:2:0.5 --rated-power 5e5";
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {" --control fixed-speed", "--rpm"},
           {" --rpm 10", "--rpm"},
           {" --rpm-range 12:5", "--rpm-range"},
           {" --pitch-range 0", "--pitch-range"},
           {" --resource weibull:2", "--resource"},
           {" --resource rayleigh:-1", "--resource"},
           {" --efficiency 1.5", "--efficiency"},
           {" --tsr-design fast", "--tsr-design"},
           {" --cut-in 2 --cut-out 1", "--cut-out"}}) {
    const auto r = run_cli(b + args);
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(needle));
  }
  const auto no_rated = run_cli("power-curve '" + source_path("blades/rm1.json") + "' --speeds 1");
  CHECK(no_rated.exit_code == 2);
}

TEST_CASE("power-curve: Weibull and Rayleigh parameters whose density overflows exit 2 with the range (issue 18)",
          "[cli][power_curve][errors]") {
  const std::string dir = temp_dir("power-curve-resource-range");
  const std::string b = "power-curve '" + source_path("blades/rm1.json") + "' --speeds 1:2:0.5 --rated-power 5e5 --summary e.json";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {" --resource weibull:1e308,2", "command line: --resource: the Weibull shape K must lie within [0.1, 20] (got 1e+308)"},
           {" --resource weibull:2,1e-300", "command line: --resource: the Weibull scale C (m/s) must lie within [0.01, 100] (got 1e-300)"},
           {" --resource rayleigh:1e308", "command line: --resource: the Rayleigh mean (m/s) must lie within [0.01, 100] (got 1e+308)"}}) {
    const auto r = run_cli(b + args, dir);
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK(hydrobem::test::dir_listing(dir).empty());
  }
}

// --reference pwa (issue 20 §3): the curve against IEC TS 62600-200's power-weighted speed over the disc. The
// ratio U_PWA/U_hub against the disc integral written out here (RM1: R 10 m, the hub 30 m above the seabed,
// a 1/7 power law; z = R sin φ, Simpson); every row the hub-reference run's at its hub speed; a tide's energy
// the same either way on the same rotor speeds; a uniform current changes only the column names.
TEST_CASE("power-curve --reference pwa tabulates against the power-weighted speed of the profile", "[cli][power_curve][pwa]") {
  const std::string dir = temp_dir("power-curve-pwa");
  const std::string base = "power-curve " + q(source_path("blades/rm1.json")) + " --rated-power 500e3 --rpm-range 0:11.5";
  const double R = 10.0, H = 30.0;
  double s = 0.0;
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const double phi = -0.5 * M_PI + k * M_PI / n, r = std::pow((H + R * std::sin(phi)) / H, 3.0 / 7.0);
    s += (k == 0 || k == n ? 1.0 : k % 2 ? 4.0 : 2.0) * r * std::cos(phi) * std::cos(phi);
  }
  const double ratio = std::cbrt(2.0 * s * (M_PI / n) / 3.0 / M_PI);
  write_text(dir + "/site.csv", "name,speed_deg_per_h,major_mps,minor_mps,inclination_deg,phase_deg\nM2,,2.2,0.1,30,45\nS2,,0.8,0.05,30,80\n");
  const auto pwa = run_cli(base + " --shear power:7 --speeds 0.5:3:0.1 --reference pwa --resource tide:site.csv --summary pwa.json -o pwa.csv", dir);
  INFO(pwa.err);
  REQUIRE(pwa.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/pwa.json"));
  CHECK(j["reference"] == "pwa");
  CHECK(j["u_pwa_over_hub"].get<double>() == Approx(ratio).epsilon(1e-6));  // 1000 bins: 1e-7
  CHECK(ratio < 1.0);
  const Curve c = read_curve(slurp(dir + "/pwa.csv"));
  std::ostringstream hubs;
  hubs.precision(17);
  for (std::size_t i = 0; i < c.rows; ++i) {
    CHECK(c.col.at("u_pwa_mps")[i] == Approx(j["u_pwa_over_hub"].get<double>() * c.col.at("hub_speed_mps")[i]).epsilon(1e-14));
    hubs << (i ? "," : "") << c.col.at("hub_speed_mps")[i];
  }
  // The hub reference at those hub speeds: the same rotor, the same rows, the same tide energy.
  const auto hub = run_cli(base + " --shear power:7 --speeds " + hubs.str() + " --resource tide:site.csv --summary hub.json -o hub.csv", dir);
  REQUIRE(hub.exit_code == 0);
  const Curve h = read_curve(slurp(dir + "/hub.csv"));
  REQUIRE(h.rows == c.rows);
  for (std::size_t i = 0; i < c.rows; ++i) CHECK(h.col.at("power_W")[i] == c.col.at("power_W")[i]);
  const nlohmann::json hj = nlohmann::json::parse(slurp(dir + "/hub.json"));
  CHECK(hj["reference"] == "hub");
  CHECK(hj["annual_energy_MWh"].get<double>() == Approx(j["annual_energy_MWh"].get<double>()).epsilon(1e-9));
  // curve reports the same U_PWA per row.
  const auto curve = run_cli("curve " + q(source_path("blades/rm1.json")) + " --shear power:7 --speed 1,2.5 --tsr 7 -o curve.csv", dir);
  REQUIRE(curve.exit_code == 0);
  const Curve cv = read_curve(slurp(dir + "/curve.csv"));
  for (std::size_t i = 0; i < cv.rows; ++i) CHECK(cv.col.at("u_pwa_mps")[i] == Approx(ratio * cv.col.at("speed_mps")[i]).epsilon(1e-6));
  // Uniform: U_PWA is the hub speed.
  const auto u_hub = run_cli(base + " --speeds 0.5:3:0.5 -o u_hub.csv", dir), u_pwa = run_cli(base + " --speeds 0.5:3:0.5 --reference pwa -o u_pwa.csv", dir);
  REQUIRE(u_hub.exit_code == 0);
  REQUIRE(u_pwa.exit_code == 0);
  const Curve a = read_curve(slurp(dir + "/u_hub.csv")), b = read_curve(slurp(dir + "/u_pwa.csv"));
  CHECK(a.col.at("speed_mps") == b.col.at("u_pwa_mps"));
  CHECK(a.col.at("speed_mps") == b.col.at("hub_speed_mps"));
  CHECK(a.col.at("power_W") == b.col.at("power_W"));
}
