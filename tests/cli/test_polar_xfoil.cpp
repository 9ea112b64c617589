// `polar xfoil`: XFoil 6.99 driven as a subprocess reproduces the shipped NACA 44xx polars
// (blades/polars/naca44xx/PROVENANCE.md), its JSON loads with hydrobem's reader and works in a blade
// file; bad input exits 2 naming the option or file; a time limit ends in an error, not a hang.
// Tests that need XFoil are skipped, with a warning, where xfoil is not installed.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

#include "../support/input_files.hpp"
#include "cli_run.hpp"
#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/polar_file.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using hydrobem::test::run_cli;
using hydrobem::test::slurp;
using hydrobem::test::source_path;
using hydrobem::test::temp_dir;
using hydrobem::test::write_text;

bool have_xfoil() { return std::system("command -v xfoil >/dev/null 2>&1") == 0; }

#define REQUIRE_XFOIL()                                                                               \
  do {                                                                                                \
    if (!have_xfoil()) {                                                                              \
      WARN("xfoil is not installed (apt-get install xfoil xvfb): skipping this XFoil test");          \
      return;                                                                                         \
    }                                                                                                 \
  } while (false)

struct Agreement {
  std::size_t reference_points = 0, within = 0;
  double max_dcl = 0, max_rel_dcd = 0, max_dcp = 0;  // over the points both sides have
  double fraction() const { return static_cast<double>(within) / static_cast<double>(reference_points); }
};

// |Δcl| ≤ 0.01, |Δcd|/cd ≤ 5 %, |Δcp_min| ≤ 0.05 at matching α; a point missing on either side fails.
Agreement compare(const hydrobem::PolarTable& got, const hydrobem::PolarTable& ref) {
  Agreement a;
  a.reference_points = ref.size();
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (std::size_t j = 0; j < got.size(); ++j) {
      if (std::fabs(got.alpha[j] - ref.alpha[i]) > 1e-9) continue;
      const double dcl = std::fabs(got.cl[j] - ref.cl[i]), dcd = std::fabs(got.cd[j] - ref.cd[i]) / ref.cd[i];
      const double dcp = std::fabs(got.cp_min[j] - ref.cp_min[i]);
      a.max_dcl = std::max(a.max_dcl, dcl);
      a.max_rel_dcd = std::max(a.max_rel_dcd, dcd);
      a.max_dcp = std::max(a.max_dcp, dcp);
      if (dcl <= 0.01 && dcd <= 0.05 && dcp <= 0.05) ++a.within;
    }
  return a;
}

hydrobem::PolarTable reference(const std::string& file) {
  const auto p = hydrobem::io::read_polar(source_path("blades/polars/naca44xx/" + file));
  REQUIRE(p.tables.size() == 1);
  REQUIRE(p.tables[0].has_cp_min());
  return p.tables[0];
}

void check_agreement(const hydrobem::PolarTable& got, const std::string& ref_file) {
  REQUIRE(got.has_cm());
  REQUIRE(got.has_cp_min());
  const Agreement a = compare(got, reference(ref_file));
  INFO(ref_file << ": " << a.within << "/" << a.reference_points << " points within tolerance; max |dcl| "
                << a.max_dcl << ", max |dcd|/cd " << a.max_rel_dcd << ", max |dcp_min| " << a.max_dcp);
  CHECK(a.fraction() >= 0.95);
}

}  // namespace

TEST_CASE("polar xfoil: NACA 4415 at Re 1e6 reproduces the shipped XFoil polar", "[cli][xfoil]") {
  REQUIRE_XFOIL();
  const std::string d = temp_dir("xfoil-4415");
  const auto r = run_cli("polar xfoil --naca 4415 --re 1e6 -o '" + d + "/naca4415.json'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto polar = hydrobem::io::read_polar(d + "/naca4415.json");  // hydrobem's own reader
  CHECK(polar.name == "NACA 4415");
  REQUIRE(polar.tables.size() == 1);
  CHECK(polar.tables[0].re == 1e6);
  check_agreement(polar.tables[0], "naca4415_re1.0e6.csv");

  // The metadata: settings and the points left out, per table; the source is the command.
  const auto j = nlohmann::json::parse(slurp(d + "/naca4415.json"));
  CHECK_THAT(j["source"].get<std::string>(), Contains("polar xfoil --naca 4415 --re 1e6 --alpha -10:25:0.5"));
  CHECK(j["xfoil"]["ncrit"] == 9.0);
  CHECK(j["xfoil"]["panels"] == 200);
  REQUIRE(j["xfoil"]["tables"].size() == 1);
  const auto& failed = j["xfoil"]["tables"][0]["failed_alpha_deg"];
  REQUIRE(failed.is_array());
  CHECK(polar.tables[0].size() + failed.size() == 71);  // every requested angle: computed or listed
}

TEST_CASE("polar xfoil: two Reynolds numbers in parallel processes, one table each", "[cli][xfoil]") {
  REQUIRE_XFOIL();
  const std::string d = temp_dir("xfoil-2re");
  const auto r = run_cli("polar xfoil --naca 4415 --re 3e6,1e6 --jobs 2 -o '" + d + "/p.json'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto polar = hydrobem::io::read_polar(d + "/p.json");
  REQUIRE(polar.tables.size() == 2);
  CHECK(polar.tables[0].re == 1e6);  // sorted by Re
  CHECK(polar.tables[1].re == 3e6);
  check_agreement(polar.tables[0], "naca4415_re1.0e6.csv");
  check_agreement(polar.tables[1], "naca4415_re3.0e6.csv");

  // Usable in a blade file: the Bahaj rotor on this polar (extended to 360° when loaded).
  auto blade = nlohmann::json::parse(slurp(source_path("blades/bahaj2007.json")));
  for (auto& s : blade["stations"]) s["airfoil"] = "NACA4415";
  blade["airfoils"] = {{"NACA4415", {{"file", d + "/p.json"}}}};
  write_text(d + "/blade.json", blade.dump(2));
  const auto c = run_cli("curve '" + d + "/blade.json' --speed 1.5 --tsr 3:7:1");
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  const auto rows = hydrobem::test::parse_csv(c.out);
  REQUIRE(rows.size() == 6);
  std::size_t cp_col = 0;
  while (cp_col < rows[0].size() && rows[0][cp_col] != "cp") ++cp_col;
  REQUIRE(cp_col < rows[0].size());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double cp = std::stod(rows[i][cp_col]);
    CHECK(cp > 0.0);
    CHECK(cp < 16.0 / 27.0);
  }
}

TEST_CASE("polar xfoil: a coordinates file gives the same polar as XFoil's NACA command", "[cli][xfoil]") {
  REQUIRE_XFOIL();
  const std::string d = temp_dir("xfoil-coords");
  // NACA 4415 from its defining formulas as XFoil's NACA command builds it (thickness added normal to
  // the chord, blunt trailing edge), 161 cosine-spaced points from the trailing edge over the top and back.
  std::ofstream f(d + "/n4415.dat");
  f << "NACA 4415 by formula\n";
  f.precision(10);
  const double m = 0.04, p = 0.4, t = 0.15;
  for (int i = 0; i <= 160; ++i) {
    const double x = 0.5 * (1.0 + std::cos(hydrobem::pi * i / 80.0));
    const double yt = 5 * t * (0.2969 * std::sqrt(x) - 0.126 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1015 * x * x * x * x);
    const double yc = x < p ? m / (p * p) * (2 * p * x - x * x) : m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
    f << x << " " << yc + (i <= 80 ? yt : -yt) << "\n";
  }
  f.close();
  const auto r = run_cli("polar xfoil --coords '" + d + "/n4415.dat' --re 1e6 --alpha -4:8:2 -o '" + d + "/c.json'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto polar = hydrobem::io::read_polar(d + "/c.json");
  CHECK(polar.name == "n4415");
  const auto ref = reference("naca4415_re1.0e6.csv");
  REQUIRE(polar.tables.size() == 1);
  const auto& got = polar.tables[0];
  CHECK(got.size() == 7);
  for (std::size_t j = 0; j < got.size(); ++j)
    for (std::size_t i = 0; i < ref.size(); ++i)
      if (std::fabs(got.alpha[j] - ref.alpha[i]) < 1e-9) {
        INFO("alpha " << got.alpha[j] / hydrobem::deg);
        CHECK(got.cl[j] == Approx(ref.cl[i]).margin(0.01));
        CHECK(got.cd[j] == Approx(ref.cd[i]).epsilon(0.05));
      }
}

TEST_CASE("polar xfoil: bad input exits 2 naming the option or the file, and writes nothing", "[cli][xfoil][errors]") {
  const std::string d = temp_dir("xfoil-bad");
  const std::string out = " -o '" + d + "/p.json'";
  const auto expect = [&](const std::string& args, const std::string& named) {
    const auto r = run_cli("polar xfoil " + args + out);
    INFO(args << " → " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(named));
    CHECK(!fs::exists(d + "/p.json"));
  };
  expect("--naca 44150 --re 1e6", "--naca");
  expect("--naca abc --re 1e6", "--naca");
  expect("--naca 4015 --re 1e6", "--naca");  // camber without its position
  expect("--re 1e6", "--naca");              // neither --naca nor --coords
  expect("--coords '" + d + "/missing.dat' --re 1e6", "--coords");
  expect("--naca 4415 --re 0", "--re");
  expect("--naca 4415 --re 1e6,1e6", "--re");
  expect("--naca 4415 --re 1e6 --alpha 0:1:0.001", "--alpha");
  expect("--naca 4415 --re 1e6 --panels 1000", "--panels");
  expect("--naca 4415 --re 1e6 --timeout 0", "--timeout");
  expect("--naca 4415 --re 1e6 --jobs 0", "--jobs");
  write_text(d + "/garbage.dat", "my airfoil\n0 0\nthis is not a coordinate\n1 2 3\n");
  expect("--coords '" + d + "/garbage.dat' --re 1e6", "garbage.dat: line 3");
  write_text(d + "/huge.dat", "my airfoil\n1 0\n0.5 1e308\n0 0\n");
  expect("--coords '" + d + "/huge.dat' --re 1e6", "huge.dat: line 3: x and y must lie within [-1000, 1000] (got 0.5 1e+308)");
  write_text(d + "/flat.dat", "flat plate\n1 0\n0.8 0\n0.6 0\n0.4 0\n0.2 0\n0 0\n0.2 0\n0.4 0\n0.6 0\n0.8 0\n1 0\n");
  expect("--coords '" + d + "/flat.dat' --re 1e6", "flat.dat");
}

TEST_CASE("polar xfoil: without xfoil on PATH the error says how to install it", "[cli][xfoil][errors]") {
  const std::string d = temp_dir("xfoil-missing");
  const std::string cmd = std::string("PATH=/nonexistent-hydrobem-test '") + HYDROBEM_CLI +
                          "' polar xfoil --naca 4415 --re 1e6 -o '" + d + "/p.json' 2>'" + d + "/err' </dev/null";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = slurp(d + "/err");
  CHECK_THAT(err, Contains("xfoil"));
  CHECK_THAT(err, Contains("apt-get install xfoil xvfb"));
  CHECK(!fs::exists(d + "/p.json"));
}

TEST_CASE("polar xfoil: a run over its time limit is killed with a clear error, not a hang", "[cli][xfoil][errors]") {
  REQUIRE_XFOIL();
  const std::string d = temp_dir("xfoil-timeout");
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_cli("polar xfoil --naca 4415 --re 1e6,2e6 --timeout 0.001 -o '" + d + "/p.json'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("time limit of 0.001 s"));
  CHECK(seconds < 10.0);
  CHECK(!fs::exists(d + "/p.json"));
}

namespace {

// `polar xfoil` with fake programs first on PATH (written to d/bin as shell scripts); the rest of PATH
// follows unless `only_fakes`. Independent of what is installed.
hydrobem::test::CliResult run_with_fakes(const std::string& d, const std::vector<std::pair<std::string, std::string>>& fakes,
                                         const std::string& env = "", bool only_fakes = false) {
  fs::create_directories(d + "/bin");
  for (const auto& [name, body] : fakes) {
    write_text(d + "/bin/" + name, "#!/bin/sh\n" + body);
    fs::permissions(d + "/bin/" + name, fs::perms::owner_all);
  }
  const std::string path = "PATH='" + d + "/bin'" + (only_fakes ? "" : ":\"$PATH\"");
  const std::string cmd = path + " " + env + " '" + HYDROBEM_CLI + "' polar xfoil --naca 4415 --re 1e6 -o '" + d +
                          "/p.json' >/dev/null 2>'" + d + "/err' </dev/null";
  const int status = std::system(cmd.c_str());
  hydrobem::test::CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(d + "/err");
  return r;
}

// xvfb-run -a -n N xfoil: runs its last argument.
const std::pair<std::string, std::string> fake_xvfb_run{"xvfb-run", "for a; do :; done\nexec \"$a\"\n"};

}  // namespace

TEST_CASE("polar xfoil: X fonts missing under Xvfb: the error names xfonts-base", "[cli][xfoil][errors]") {
  const std::string d = temp_dir("xfoil-no-fonts");
  // What Debian's XFoil prints at PPAR when Xvfb has no core fonts (xvfb installed without recommends).
  const auto r = run_with_fakes(d, {fake_xvfb_run, {"xfoil", "echo ' XFOIL   c>'\n"
                                                            "echo 'X Error of failed request:  BadName (named color or font does not exist)' >&2\n"
                                                            "echo '  Major opcode of failed request:  45 (X_OpenFont)' >&2\n"
                                                            "exit 1\n"}});
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("NACA 4415 at Re = 1000000: XFoil could not open the X fonts it draws with"));
  CHECK_THAT(r.err, Contains("install them with `apt-get install xfonts-base`"));
  CHECK_THAT(r.err, !Contains("stopped before computing any point"));
  CHECK(!fs::exists(d + "/p.json"));
}

TEST_CASE("polar xfoil: a display that cannot be opened or started says what to install", "[cli][xfoil][errors]") {
  const std::string xfoil_no_display = "echo ' XFOIL   c>   Cannot open display...aborting'\nexit 1\n";
  SECTION("no xvfb-run, DISPLAY set to a display that is not there") {
    const std::string d = temp_dir("xfoil-no-display");
    const auto r = run_with_fakes(d, {{"xfoil", xfoil_no_display}}, "DISPLAY=:987", true);
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("could not open the X display DISPLAY=':987'"));
    CHECK_THAT(r.err, Contains("apt-get install xvfb xauth xfonts-base"));
    CHECK(!fs::exists(d + "/p.json"));
  }
  SECTION("under xvfb-run, XFoil cannot open its display") {
    const std::string d = temp_dir("xfoil-xvfb-display");
    const auto r = run_with_fakes(d, {fake_xvfb_run, {"xfoil", xfoil_no_display}});
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("could not open the virtual X display of xvfb-run"));
    CHECK_THAT(r.err, Contains("apt-get install xvfb xauth xfonts-base"));
  }
  SECTION("Xvfb does not start") {
    const std::string d = temp_dir("xfoil-xvfb-fails");
    const auto r = run_with_fakes(d, {{"xvfb-run", "echo 'xvfb-run: error: Xvfb failed to start' >&2\nexit 1\n"},
                                      {"xfoil", "exit 0\n"}});
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("Xvfb failed to start"));
    CHECK_THAT(r.err, Contains("apt-get install xvfb xauth xfonts-base"));
  }
}
