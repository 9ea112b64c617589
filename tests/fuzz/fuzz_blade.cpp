// Blade files (JSON, with the polars they name) as every steady command loads them: read, then built into
// the solvers' rotor.
#include "harness.hpp"
#include "hydrobem/geometry/rotor.hpp"
#include "hydrobem/io/blade_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, "blade.json", [](const std::string& path) {
    const io::BladeFile bf = io::read_blade_file(path);
    fuzz::check(bf.blade);
    fuzz::check(bf.fluid, bf.site);
    const Rotor rotor = make_rotor(bf.blade);
    for (const auto& e : rotor.elements) {
      fuzz::require_finite(e.r, "element r");
      fuzz::require_finite(e.chord, "element chord");
      fuzz::require_finite(e.twist, "element twist");
    }
  });
}
