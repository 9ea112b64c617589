#include "hydrobem/io/profile_spec.hpp"

#include "hydrobem/io/text.hpp"

namespace hydrobem::io {

ProfileSpec parse_profile_spec(const std::string& spec) {
  ProfileSpec out;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto value = [&](double& field) {
    if (const auto v = parse_number(arg)) field = *v;
    else out.problem = "expected a number after '" + kind + ":' (got '" + spec + "')";
  };
  if (kind == "uniform" && arg.empty()) out.profile.kind = ProfileKind::uniform;
  else if (kind == "power") out.profile.kind = ProfileKind::power_law, value(out.profile.exponent);
  else if (kind == "log") out.profile.kind = ProfileKind::logarithmic, value(out.profile.roughness_length);
  else if (kind == "table" && !arg.empty()) out.profile.kind = ProfileKind::table, out.table = arg;
  else out.problem = "expected uniform, power:ALPHA, log:Z0 or table:FILE.csv (got '" + spec + "')";
  return out;
}

}  // namespace hydrobem::io
