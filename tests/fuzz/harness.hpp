#pragma once
// What every fuzz target asserts (issue 18): a reader given arbitrary bytes returns a value that validates
// (no NaN in what it parsed) or throws InputError naming the file of each problem and the rule; any other
// exception, a crash, a leak or a hang (libFuzzer's -timeout) is a finding. The bytes are written to a file
// and read through the function the CLI calls, so file handling is fuzzed too.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hydrobem/geometry/blade.hpp"
#include "hydrobem/inflow/fluid.hpp"
#include "hydrobem/polar/polar.hpp"

namespace hydrobem::fuzz {

// Writes the input as `name` in a scratch directory made once per process, beside links to the source tree's
// blades/, studies/ and tests/ (so a case or study seed's references resolve; the corpora name them from the
// repository's root), and runs `read` on the file's path. Returns 0, as libFuzzer wants; aborts on a finding.
int run_reader(const std::uint8_t* data, std::size_t size, const std::string& name,
               const std::function<void(const std::string& path)>& read);

// The same for a reader of text rather than of a file (a command-line value).
int run_text(const std::uint8_t* data, std::size_t size, const std::function<void(const std::string& text)>& read);

// Aborts, printing what and where, when a parsed value is NaN (or, for require_finite, infinite).
void require_not_nan(double v, const char* what);
void require_finite(double v, const char* what);
void require_finite(const std::vector<double>& v, const char* what);
void check(const Polar& polar);
void check(const Blade& blade);  // geometry, and each airfoil's polar
void check(const Fluid& fluid, const Site& site);

// A finding that is not a signal: prints it and aborts, so libFuzzer keeps the input.
[[noreturn]] void finding(const std::string& what);

}  // namespace hydrobem::fuzz
