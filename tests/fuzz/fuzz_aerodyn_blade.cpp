// AeroDyn v15 blade files, as `hydrobem import aerodyn` reads them.
#include "harness.hpp"
#include "hydrobem/io/aerodyn_blade.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, "blade.dat", [](const std::string& path) {
    for (const auto& n : io::read_aerodyn_blade(path)) {
      fuzz::require_finite(n.span, "BlSpn");
      fuzz::require_finite(n.twist, "BlTwist");
      fuzz::require_finite(n.chord, "BlChord");
    }
  });
}
