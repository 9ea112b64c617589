#pragma once
// AeroDyn v15 blade files (BlSpn, BlTwist, BlChord, BlAFID columns), for `hydrobem import aerodyn` and
// `hydrobem export aerodyn`.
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

// The AeroDyn v15 blade file of `nodes` (BlSpn, BlCrvAC, BlSwpAC, BlCrvAng, BlTwist, BlChord, BlAFID; no
// curvature or sweep), numbers written so that read_aerodyn_blade gives back the same doubles.
std::string aerodyn_blade_text(const std::vector<AeroDynNode>& nodes, const std::string& description);

// BlSpn of a node at radius r on a hub of radius h: the span s (near r − h) with h + s == r exactly, since
// `import aerodyn` places the node at h + s.
double span_reading_back(double hub_radius, double r);

}  // namespace hydrobem::io
