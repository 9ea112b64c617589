#pragma once
// The quasi-static elastic catenary (model.md §10; MAP++ / Jonkman 2007): a line of unstretched length L,
// submerged weight w per length and axial stiffness EA between an anchor and a fairlead, lying in the
// vertical plane through both, with frictionless seabed contact when the anchor lies on the seabed.
// Unknowns: the fairlead's horizontal and vertical tension H and V, from Newton on the closed forms.
#include <Eigen/Core>

namespace hydrobem {

struct CatenaryLine {
  double length = 0.0;  // L (m)
  double weight = 0.0;  // w (N/m), > 0
  double ea = 0.0;      // EA (N)
  bool seabed = false;  // the anchor lies on the seabed: the line may rest on it
};

// The straight-line strain a catenary may need to reach its fairlead: EA is a small-strain stiffness, and
// ropes break near 10 % strain (polyester, nylon), steel near 2 %. Beyond it the line cannot reach.
inline constexpr double catenary_max_strain = 0.1;

enum class CatenaryStatus { converged, not_converged, overstretched };

struct CatenarySolution {
  CatenaryStatus status = CatenaryStatus::not_converged;
  double h = 0.0, v = 0.0;  // fairlead tension, horizontal (toward the anchor) and vertical (down) (N)
  double anchor_h = 0.0, anchor_v = 0.0;  // the anchor's, pulling toward the fairlead and up (N)
  double laid = 0.0;        // unstretched length on the seabed, L_B (m); 0 suspended
  int iterations = 0;
  double residual = 0.0;    // |(x, z) − (x_F, z_F)| (m) of the returned H, V
  bool converged() const { return status == CatenaryStatus::converged; }
};

// Fairlead at horizontal distance x_f ≥ 0 and height z_f above the anchor. Special cases in closed form:
// a slack line whose hanging part reaches the seabed within x_f of the fairlead (H = 0, the rest lying
// slack), and x_f = 0 (a vertical or folded line).
CatenarySolution solve_catenary(const CatenaryLine& line, double x_f, double z_f);

// The point at unstretched arc length s from the anchor, (x, z) relative to it, of a solution.
Eigen::Vector2d catenary_point(const CatenaryLine& line, const CatenarySolution& sol, double x_f, double s);

// A line between earth points: the solution and its forces on the fairlead and on the anchor (earth frame).
struct CatenaryLoads {
  CatenarySolution solution;
  double span = 0.0;              // x_F (m)
  Eigen::Vector3d along{1, 0, 0};  // horizontal unit vector from the anchor toward the fairlead
  Eigen::Vector3d on_fairlead = Eigen::Vector3d::Zero(), on_anchor = Eigen::Vector3d::Zero();
};
CatenaryLoads catenary_loads(const CatenaryLine& line, const Eigen::Vector3d& anchor, const Eigen::Vector3d& fairlead);

}  // namespace hydrobem
