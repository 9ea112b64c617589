#include "hydrobem/optimize/algorithms.hpp"

#include <nlopt.h>

namespace hydrobem {

namespace {

// The algorithm NLopt names `name`, or NLOPT_NUM_ALGORITHMS.
nlopt_algorithm algorithm(const std::string& name) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  return a >= 0 && a < NLOPT_NUM_ALGORITHMS ? static_cast<nlopt_algorithm>(a) : NLOPT_NUM_ALGORITHMS;
}

bool compiled(nlopt_algorithm a) {
  const char* d = nlopt_algorithm_name(a);
  return d && std::string(d).find("NOT COMPILED") == std::string::npos;
}

}  // namespace

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> names;
  for (int i = 0; i < NLOPT_NUM_ALGORITHMS; ++i) {
    const auto a = static_cast<nlopt_algorithm>(i);
    if (const char* s = nlopt_algorithm_to_string(a); s && compiled(a)) names.emplace_back(s);
  }
  return names;
}

bool is_nlopt_algorithm(const std::string& name) {
  const nlopt_algorithm a = algorithm(name);
  return a != NLOPT_NUM_ALGORITHMS && compiled(a);
}

std::string nlopt_algorithm_description(const std::string& name) {
  const nlopt_algorithm a = algorithm(name);
  const char* d = a != NLOPT_NUM_ALGORITHMS ? nlopt_algorithm_name(a) : nullptr;
  return d ? d : "";
}

bool is_local_nlopt_algorithm(const std::string& name) {
  return is_nlopt_algorithm(name) && (name.rfind("LN_", 0) == 0 || name.rfind("LD_", 0) == 0);
}

bool nlopt_takes_inequality_constraints(const std::string& name) {
  const nlopt_algorithm a = algorithm(name);
  if (a == NLOPT_NUM_ALGORITHMS) return false;
  nlopt_opt opt = nlopt_create(a, 1);
  if (!opt) return false;
  const auto zero = [](unsigned, const double*, double*, void*) { return 0.0; };
  const bool ok = nlopt_add_inequality_constraint(opt, zero, nullptr, 0.0) == NLOPT_SUCCESS;
  nlopt_destroy(opt);
  return ok;
}

LocalOptimizer local_optimizer_use(const std::string& name) {
  switch (algorithm(name)) {
    case NLOPT_AUGLAG:
    case NLOPT_AUGLAG_EQ:
    case NLOPT_G_MLSL:
    case NLOPT_G_MLSL_LDS:
      return LocalOptimizer::required;
    case NLOPT_LN_AUGLAG:
    case NLOPT_LD_AUGLAG:
    case NLOPT_LN_AUGLAG_EQ:
    case NLOPT_LD_AUGLAG_EQ:
    case NLOPT_GN_MLSL:
    case NLOPT_GD_MLSL:
    case NLOPT_GN_MLSL_LDS:
    case NLOPT_GD_MLSL_LDS:
      return LocalOptimizer::optional;
    default:
      return LocalOptimizer::none;
  }
}

}  // namespace hydrobem
