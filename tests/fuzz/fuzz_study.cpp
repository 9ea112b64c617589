// Optimisation study files (`optimize`), with the blade, fit and resource files they name.
#include "harness.hpp"
#include "hydrobem/io/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, "study.json", [](const std::string& path) {
    const Study s = io::read_study_file(path);
    fuzz::check(s.blade);
    fuzz::check(s.env.fluid, s.env.site);
  });
}
