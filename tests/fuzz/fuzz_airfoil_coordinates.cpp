// Airfoil coordinate files given to `polar xfoil --coords`.
#include "harness.hpp"
#include "hydrobem/io/xfoil.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, "airfoil.dat", [](const std::string& path) {
    for (const auto& [x, y] : io::read_airfoil_coordinates(path)) {
      fuzz::require_finite(x, "x");
      fuzz::require_finite(y, "y");
    }
  });
}
