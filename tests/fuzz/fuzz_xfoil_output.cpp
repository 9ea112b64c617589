// XFoil's polar save files, as `polar xfoil` reads what XFoil wrote. Not user input, but bytes from another
// program: a header that is not XFoil's is a std::runtime_error "xfoil: ..." (an XFoil failure, exit 1).
#include <stdexcept>

#include "harness.hpp"
#include "hydrobem/io/xfoil.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_text(data, size, [](const std::string& text) {
    try {
      for (const auto& r : io::parse_polar_save(text)) {
        for (double v : {r.alpha, r.cl, r.cd, r.cm, r.cp_min}) fuzz::require_finite(v, "xfoil row");
        if (!(r.cd > 0.0)) fuzz::finding("a row with cd <= 0 kept");
      }
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).rfind("xfoil: ", 0) != 0) throw;
    }
  });
}
