#pragma once
// A speed histogram of a site: CSV with header speed_mps,probability or speed_mps,hours (normalised).
#include <optional>
#include <string>

#include "hydrobem/inflow/resource.hpp"

namespace hydrobem::io {

Resource read_resource_histogram(const std::string& path);

// A resource as a command line names it: weibull:K,C, rayleigh:MEAN or a histogram file (read as above);
// a malformed spec or a parameter out of range is an InputError of the "command line" naming `option`.
Resource parse_resource_spec(const std::string& spec, const std::string& option);

// power-curve's --resource tide:FILE[,step=S]: the constituents file and the record's step (s, default 600, in
// [60, 86400]);
// nullopt when the spec is not a tide's. A malformed one is an InputError of the "command line" naming `option`.
struct TideSpec {
  std::string file;
  double step = 600.0;
};
std::optional<TideSpec> parse_tide_spec(const std::string& spec, const std::string& option);

// The ranges of a Weibull resource's shape k and scale c (m/s) and of a Rayleigh mean (m/s), in power-curve's
// --resource and a study's resource: beyond them the density under- or overflows and the energy is NaN.
inline constexpr double resource_shape_min = 0.1, resource_shape_max = 20.0;
inline constexpr double resource_speed_min_mps = 0.01, resource_speed_max_mps = 100.0;

}  // namespace hydrobem::io
