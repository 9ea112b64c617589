#pragma once
// The NLopt algorithms by name, as NLopt itself spells them without its "NLOPT_" prefix ("LD_SLSQP",
// "G_MLSL_LDS"): the list comes from the linked NLopt (nlopt_algorithm_to_string over its enum), so a
// study file accepts exactly what it can run.
#include <string>
#include <vector>

namespace hydrobem {

// Every algorithm the linked NLopt can run, in NLopt's enum order; those its build left out (its
// description says "NOT COMPILED": StoGO, AGS, Nocedal's L-BFGS in Debian's) are not listed.
std::vector<std::string> nlopt_algorithm_names();

bool is_nlopt_algorithm(const std::string& name);

// NLopt's description of any algorithm it names ("Sequential Quadratic Programming (SQP) (local,
// derivative)"), also of one not compiled in; "" for a name NLopt does not know.
std::string nlopt_algorithm_description(const std::string& name);

// A local algorithm (LN_*, LD_*): what a global or augmented-Lagrangian algorithm may run as its local one.
bool is_local_nlopt_algorithm(const std::string& name);

// Whether NLopt accepts nonlinear inequality constraints g(x) <= 0 with the algorithm (asked of NLopt:
// nlopt_add_inequality_constraint on a trial problem).
bool nlopt_takes_inequality_constraints(const std::string& name);

// How an algorithm uses a local (subsidiary) optimiser: AUGLAG, AUGLAG_EQ, G_MLSL and G_MLSL_LDS must be
// given one; the older *_AUGLAG* and *_MLSL* variants take one or fall back to NLopt's default; the rest
// use none.
enum class LocalOptimizer { none, optional, required };
LocalOptimizer local_optimizer_use(const std::string& name);

}  // namespace hydrobem
