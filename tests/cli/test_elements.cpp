// --elements and "elements": "stations" on the commands that solve, and the discretisation warning
// for blade files whose stations are few (model.md §2, §3).
#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>

#include "../support/input_files.hpp"
#include "cli_run.hpp"

using Catch::Matchers::Contains;
using hydrobem::test::parse_csv;
using hydrobem::test::run_cli;
using hydrobem::test::temp_dir;
using hydrobem::test::write_text;

namespace {

using hydrobem::test::q;

// blades/bahaj2007.json (9 stations) with its polar path made absolute and its "elements" as given
// (null: no key), written to dir/name.
std::string bahaj_with(const std::string& dir, const std::string& name, const nlohmann::json& elements) {
  auto j = hydrobem::test::shipped_blade_json("bahaj2007.json");
  j.erase("elements");
  if (!elements.is_null()) j["elements"] = elements;
  const std::string path = dir + "/" + name;
  write_text(path, j.dump(2));
  return path;
}

// The cp column of a curve table.
std::vector<double> cp(const std::string& csv) {
  const auto rows = parse_csv(csv);
  REQUIRE(rows.size() >= 2);
  REQUIRE(rows[0][5] == "cp");
  std::vector<double> v;
  for (std::size_t i = 1; i < rows.size(); ++i) v.push_back(std::stod(rows[i][5]));
  return v;
}

const std::string grid = " --speed 1.73 --tsr 4:8:1";

}  // namespace

TEST_CASE("cli: --elements N overrides the stations and equals the same count in the blade file", "[cli][elements]") {
  const std::string d = temp_dir("elements-override");
  const std::string bare = bahaj_with(d, "bare.json", nullptr);
  const std::string in_file = bahaj_with(d, "forty.json", {{"count", 40}, {"spacing", "uniform"}});
  const auto stations = run_cli("curve " + q(bare) + grid + " --elements stations");
  const auto flag = run_cli("curve " + q(bare) + grid + " --elements 40");
  const auto file = run_cli("curve " + q(in_file) + grid);
  REQUIRE(stations.exit_code == 0);
  REQUIRE(flag.exit_code == 0);
  REQUIRE(file.exit_code == 0);
  CHECK(flag.out == file.out);
  // 9 stations as elements lose the outer annuli (the tip station carries no load): Cp rises by
  // several per cent with 40 elements at the peak (TSR 6).
  const auto a = cp(stations.out), b = cp(flag.out);
  REQUIRE(a.size() == 5);
  CHECK(b[2] > a[2] * 1.03);
  // --elements stations overrides a file's elements block.
  const auto back = run_cli("curve " + q(in_file) + grid + " --elements stations");
  REQUIRE(back.exit_code == 0);
  CHECK(back.out == stations.out);
  // Cosine spacing is accepted and differs from uniform.
  const auto cosine = run_cli("curve " + q(bare) + grid + " --elements 40:cosine");
  REQUIRE(cosine.exit_code == 0);
  CHECK(cosine.out != flag.out);
}

TEST_CASE("cli: --elements applies to loads and power-curve", "[cli][elements]") {
  const std::string d = temp_dir("elements-commands");
  const std::string bare = bahaj_with(d, "bare.json", nullptr);
  const auto loads = run_cli("loads " + q(bare) + " --speed 1.73 --tsr 6 --elements 25");
  REQUIRE(loads.exit_code == 0);
  CHECK(parse_csv(loads.out).size() == 1 + 25);
  const auto pc = run_cli("power-curve " + q(bare) + " --speeds 0.5:2:0.5 --rated-power 1e6 --elements 40");
  const auto pc_stations = run_cli("power-curve " + q(bare) + " --speeds 0.5:2:0.5 --rated-power 1e6 --elements stations");
  REQUIRE(pc.exit_code == 0);
  REQUIRE(pc_stations.exit_code == 0);
  CHECK(pc.out != pc_stations.out);
}

TEST_CASE("a few-station blade file without elements gets a warning naming the error and the flag", "[cli][elements]") {
  const std::string d = temp_dir("elements-warning");
  const std::string bare = bahaj_with(d, "bare.json", nullptr);
  for (const std::string& cmd : {"curve " + q(bare) + grid, "loads " + q(bare) + " --speed 1.73 --tsr 6",
                                "power-curve " + q(bare) + " --speeds 1,2 --rated-power 1e6"}) {
    const auto r = run_cli(cmd);
    INFO(cmd);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Contains("bare.json") && Contains("9 stations are the analysis elements") &&
                          Contains("--elements 40:cosine") && Contains("\"elements\": \"stations\""));
  }
  // The warning does not change the output: the same bytes as with the stations stated.
  const auto warned = run_cli("curve " + q(bare) + grid);
  const auto stated = run_cli("curve " + q(bahaj_with(d, "stated.json", "stations")) + grid);
  REQUIRE(stated.exit_code == 0);
  CHECK(stated.err.empty());
  CHECK(stated.out == warned.out);
  // Nor with --elements, nor with an elements block.
  const auto flag = run_cli("curve " + q(bare) + grid + " --elements stations");
  CHECK(flag.err.empty());
  const auto block = run_cli("curve " + q(bahaj_with(d, "block.json", {{"count", 40}})) + grid);
  CHECK(block.err.empty());
}

TEST_CASE("bad --elements values exit 2 naming the option", "[cli][elements][errors]") {
  const std::string bare = bahaj_with(temp_dir("elements-bad"), "bare.json", nullptr);
  for (const char* v : {"0", "-3", "10001", "12.5", "40:chebyshev", "many", "40:", "1e2"}) {
    const auto r = run_cli("curve " + q(bare) + grid + " --elements '" + v + "'");
    INFO(v << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--elements"));
    CHECK(r.out.empty());
  }
}

TEST_CASE("bad \"elements\" in a blade file exit 2 with the JSON pointer /elements", "[cli][elements][errors]") {
  const std::string d = temp_dir("elements-bad-file");
  for (const nlohmann::json& e : {nlohmann::json("station"), nlohmann::json(12), nlohmann::json({{"count", 0}}),
                                  nlohmann::json({{"count", 20}, {"spacing", "log"}}), nlohmann::json::array()}) {
    const std::string path = bahaj_with(d, "bad.json", e);
    const auto r = run_cli("curve " + q(path) + grid);
    INFO(e.dump() << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("bad.json") && Contains("/elements"));
  }
}
