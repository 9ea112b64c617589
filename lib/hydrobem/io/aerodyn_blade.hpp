#pragma once
// AeroDyn v15 blade files (BlSpn, BlTwist, BlChord, BlAFID columns), for `hydrobem import aerodyn`.
#include <string>
#include <vector>

namespace hydrobem::io {

struct AeroDynNode {
  double span = 0.0;   // m from the blade root (BlSpn)
  double twist = 0.0;  // rad (BlTwist)
  double chord = 0.0;  // m (BlChord)
  int airfoil_id = 1;  // 1-based (BlAFID)
  int line = 0;        // 1-based line in the file
};

std::vector<AeroDynNode> read_aerodyn_blade(const std::string& path);

}  // namespace hydrobem::io
