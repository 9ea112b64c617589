// Every input a fuzz target found (tests/fuzz/regressions/TARGET/), read as that target reads it: each must be
// refused with an InputError naming the file. The sanitize stage runs this under ASan and UBSan, which is what
// saw most of them (an out-of-range cast, a read past a buffer); the normal build checks the refusal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "../support/input_files.hpp"
#include "hydrobem/core/error.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/aerodyn_blade.hpp"
#include "hydrobem/io/blade_file.hpp"
#include "hydrobem/io/polar_file.hpp"
#include "hydrobem/io/simulation_case.hpp"
#include "hydrobem/io/study_file.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

struct Reader {
  std::string name;  // the file name the fuzz target gives its input (its extension picks a polar's format)
  std::function<void(const std::string&)> read;
};

const std::map<std::string, Reader>& readers() {
  static const std::map<std::string, Reader> r = {
      {"blade", {"blade.json", [](const std::string& p) { make_rotor(hydrobem::io::read_blade_file(p).blade); }}},
      {"polar_json", {"polar.json", [](const std::string& p) { hydrobem::io::read_polar(p); }}},
      {"polar_csv", {"polar.csv", [](const std::string& p) { hydrobem::io::read_polar(p); }}},
      {"polar_aerodyn", {"polar.dat", [](const std::string& p) { hydrobem::io::read_polar(p); }}},
      {"polar_aerodyn13", {"polar.dat", [](const std::string& p) { hydrobem::io::read_polar(p); }}},
      {"aerodyn_blade", {"blade.dat", [](const std::string& p) { hydrobem::io::read_aerodyn_blade(p); }}},
      {"case", {"case.json", [](const std::string& p) { hydrobem::io::read_simulation_case(p); }}},
      {"study", {"study.json", [](const std::string& p) { hydrobem::io::read_study_file(p); }}},
  };
  return r;
}

}  // namespace

TEST_CASE("fuzz findings: every kept input is refused naming its file", "[io][fuzz]") {
  const fs::path root = fs::path(HYDROBEM_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  int count = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    const auto it = readers().find(dir.path().filename().string());
    REQUIRE(it != readers().end());  // a finding of a target this test does not know yet
    for (const auto& input : fs::directory_iterator(dir.path())) {
      INFO(input.path().string());
      const fs::path copy = hydrobem::test::fresh_dir("fuzz-findings", input.path().filename().string()) / it->second.name;
      fs::copy_file(input.path(), copy);
      const auto o = hydrobem::test::capture([&] { it->second.read(copy.string()); });
      CHECK(o.threw);
      CHECK(o.file == copy.string());
      ++count;
    }
  }
  CHECK(count >= 1);
}

TEST_CASE("fuzz findings: an AeroDyn table count beyond int is refused with its range", "[io][fuzz][polar]") {
  // polar_aerodyn found NumTabs 66666666666666668: the check cast it to int first (undefined, UBSan).
  const fs::path dir = hydrobem::test::fresh_dir("fuzz-findings", "numtabs");
  fs::copy_file(fs::path(HYDROBEM_SOURCE_DIR) / "tests/fuzz/regressions/polar_aerodyn/numtabs_beyond_int.dat", dir / "polar.dat");
  const auto o = hydrobem::test::capture([&] { hydrobem::io::read_polar((dir / "polar.dat").string()); });
  REQUIRE(o.threw);
  CHECK_THAT(o.what, Contains("line 5: NumTabs must be an integer in [1, 1000] (got '66666666666666668')"));
  // The legacy v13 format's table count, the same rule.
  hydrobem::test::write_text(dir / "v13.dat", "title\ntitle\ntitle\n1e300 Number of airfoil tables\n");
  const auto v13 = hydrobem::test::capture([&] { hydrobem::io::read_polar((dir / "v13.dat").string()); });
  REQUIRE(v13.threw);
  CHECK_THAT(v13.what, Contains("line 4: expected the number of airfoil tables (an integer in [1, 1000])"));
}
