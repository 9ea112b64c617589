// hydrobem polar: the polar toolkit (model.md §2). Each tool is its own file; this one groups them.
#include <vector>

#include "cli_common.hpp"

namespace hydrobem::cli {

Command add_polar(CLI::App& root) {
  CLI::App* pol = root.add_subcommand("polar", "Airfoil polars: XFoil generation, 360° extension, 3-D correction, conversion, summary");
  pol->require_subcommand(1);
  const std::vector<Command> tools = {add_polar_xfoil(*pol), add_polar_extend(*pol), add_polar_correct3d(*pol),
                                      add_polar_convert(*pol), add_polar_info(*pol)};
  return {pol, [tools] {
            for (const auto& t : tools)
              if (t.app->parsed()) return t.run();
            return 2;
          }};
}

}  // namespace hydrobem::cli
