// The values a command line gives: lists and ranges (--tsr 0.5:12:0.1), current profiles (--shear power:7),
// which say their problem in the result, and resources (--resource weibull:2,1.5, tide:FILE,step=600), which
// throw InputError.
#include "harness.hpp"
#include "hydrobem/io/profile_spec.hpp"
#include "hydrobem/io/resource_file.hpp"
#include "hydrobem/io/value_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_text(data, size, [](const std::string& text) {
    const io::ValueList list = io::parse_value_list(text);
    if (list.problem.empty()) {
      if (list.values.empty()) fuzz::finding("a value list with neither values nor a problem");
      fuzz::require_finite(list.values, "list value");
      if (list.values.size() > 10'000'000) fuzz::finding("more than 10^7 values");
    }
    const io::ProfileSpec spec = io::parse_profile_spec(text);
    if (spec.problem.empty()) {
      fuzz::require_finite(spec.profile.exponent, "power-law exponent");
      fuzz::require_finite(spec.profile.roughness_length, "roughness length");
    }
    // Parametric resources only: any other text names a histogram file, which resource_table fuzzes.
    if (text.rfind("weibull:", 0) == 0 || text.rfind("rayleigh:", 0) == 0) {
      const Resource r = io::parse_resource_spec(text, "--resource");
      fuzz::require_finite(r.shape, "Weibull shape");
      fuzz::require_finite(r.scale, "Weibull scale");
    }
    // A tide's spec names its constituents file (constituent_table fuzzes the file) and a step.
    if (const auto tide = io::parse_tide_spec(text, "--resource")) {
      fuzz::require_finite(tide->step, "tide step");
      if (tide->file.empty()) fuzz::finding("a tide spec without a file");
    }
  });
}
