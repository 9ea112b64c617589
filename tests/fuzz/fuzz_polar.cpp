// Polar files through read_polar, the one entry of every format (model.md §2). Built once per format:
// HYDROBEM_FUZZ_POLAR_NAME is the input's file name, whose extension (or content, for .dat) picks the reader.
#include "harness.hpp"
#include "hydrobem/io/polar_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrobem;
  return fuzz::run_reader(data, size, HYDROBEM_FUZZ_POLAR_NAME, [](const std::string& path) {
    fuzz::check(io::read_polar(path));
  });
}
